//! Fidelity 3: the second-order equations of the generalized oscillator (B.7) integrated through
//! every carrier cycle.
//!
//! Integrator: an exponential (Magnus) integrator. Over a step h the coefficients are frozen at the
//! step's midpoint and the state (x, y, ẋ, ẏ), augmented with the phasors of the sinusoidal forces
//! (the loop forces at ωr and a vibration at ν), is advanced by the exact matrix exponential. Why:
//! for a lightly damped oscillator the quantity that matters over 10⁶ cycles is the phase, and this
//! propagator has no numerical dissipation or dispersion at all when Ω is constant (the error is
//! roundoff only), while with Ω(t) varying it is the exponential midpoint rule, of order 2, whose
//! error is driven by Ω̇ and not by the carrier frequency. A plain RK4 at the same step loses amplitude
//! by (ωh)⁶/144 and phase by (ωh)⁵/120 per step (`rk4_free` shows it).
//!
//! The x, y equations (B.2 generalized to B.7, per unit mass):
//!   r̈ + (D + 2kΩ·J)·ṙ + (K − k′Ω²·I + kΩ̇·J)·r = f + γ·g,  J = [[0, −1], [1, 0]].

use nalgebra::{SMatrix, Vector4};

use super::envelope::{C, CVec2};
use super::parameters::Resonator;
use super::plant::Plant;
use super::stimulus::{RateProfile, Vibration};

type Aug = SMatrix<f64, 10, 10>;

/// The state matrix A of (x, y, ẋ, ẏ) for rate Ω and angular acceleration Ω̇.
pub fn state_matrix(r: &Resonator, rate: f64, rate_derivative: f64) -> [[f64; 4]; 4] {
    let k = r.angular_gain;
    let kst = r.stiffness();
    let d = r.damping();
    let cen = r.centrifugal_gain * rate * rate;
    let acc = k * rate_derivative;
    let cor = 2.0 * k * rate;
    // Stiffness part S = K − k′Ω²·I + kΩ̇·J and velocity part V = D + 2kΩ·J.
    let s = [
        [kst[0][0] - cen, kst[0][1] - acc],
        [kst[1][0] + acc, kst[1][1] - cen],
    ];
    let v = [[d[0][0], d[0][1] - cor], [d[1][0] + cor, d[1][1]]];
    [
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-s[0][0], -s[0][1], -v[0][0], -v[0][1]],
        [-s[1][0], -s[1][1], -v[1][0], -v[1][1]],
    ]
}

#[derive(Clone, Debug)]
struct StepOperator {
    phi: SMatrix<f64, 4, 4>,
    force_x: SMatrix<f64, 4, 2>,
    force_y: SMatrix<f64, 4, 2>,
    vibration: SMatrix<f64, 4, 2>,
}

/// The full oscillator model: exponential integrator with `steps_per_cycle` steps per reference cycle.
#[derive(Clone, Debug)]
pub struct FullModel {
    resonator: Resonator,
    frame_frequency: f64,
    rate: RateProfile,
    vibration: Option<Vibration>,
    state: Vector4<f64>,
    steps_per_cycle: u32,
    h: f64,
    rotors: Vec<C>,
    n: u64,
    cache: Option<((u64, u64), StepOperator)>,
    /// The osculating envelope at the ends of the last `steps_per_cycle` steps.
    window: Vec<C2>,
}

type C2 = [C; 2];

impl FullModel {
    /// Starts at t = 0 from the oscillation whose envelope in the frame at `frame_frequency` is `z0`;
    /// `steps_per_cycle` is rounded up to a multiple of 4 (the demodulator's taps).
    pub fn new(
        resonator: Resonator,
        frame_frequency: f64,
        rate: RateProfile,
        vibration: Option<Vibration>,
        z0: CVec2,
        steps_per_cycle: u32,
    ) -> FullModel {
        let steps_per_cycle = steps_per_cycle.max(4).div_ceil(4) * 4;
        let h = 2.0 * std::f64::consts::PI / (frame_frequency * f64::from(steps_per_cycle));
        let rotors = (0..steps_per_cycle)
            .map(|j| {
                C::new(
                    0.0,
                    2.0 * std::f64::consts::PI * f64::from(j) / f64::from(steps_per_cycle),
                )
                .exp()
            })
            .collect();
        // At t = 0 the phase is zero: r = Re(Z), ṙ = −ωr·Im(Z) (Z = e^{−iφ}(r − i·ṙ/ωr)).
        let state = Vector4::new(
            z0[0].re,
            z0[1].re,
            -frame_frequency * z0[0].im,
            -frame_frequency * z0[1].im,
        );
        FullModel {
            resonator,
            frame_frequency,
            rate,
            vibration,
            state,
            steps_per_cycle,
            h,
            rotors,
            n: 0,
            cache: None,
            window: vec![z0; steps_per_cycle as usize],
        }
    }

    /// The ideal quadrature demodulator at one instant: Z = e^{−iφ}(r − i·ṙ/ωr).
    pub fn osculating(&self) -> C2 {
        let e = self.rotor(self.n).conj();
        let wr = self.frame_frequency;
        [
            e * C::new(self.state[0], -self.state[2] / wr),
            e * C::new(self.state[1], -self.state[3] / wr),
        ]
    }

    /// The integration step, s.
    pub fn step(&self) -> f64 {
        self.h
    }

    /// The state (x, y, ẋ, ẏ).
    pub fn state(&self) -> [f64; 4] {
        [self.state[0], self.state[1], self.state[2], self.state[3]]
    }

    fn operator(&mut self, rate: f64, rate_derivative: f64) -> StepOperator {
        let key = (rate.to_bits(), rate_derivative.to_bits());
        if let Some((k, op)) = &self.cache
            && *k == key
        {
            return op.clone();
        }
        let a = state_matrix(&self.resonator, rate, rate_derivative);
        let mut m = Aug::zeros();
        for (i, row) in a.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                m[(i, j)] = *v;
            }
        }
        // Phasor oscillators: ẇr = −λ·wi, ẇi = λ·wr for the loop force (two copies, one per axis) and
        // the vibration; each forces its axis through its real part.
        let wr = self.frame_frequency;
        for base in [4, 6] {
            m[(base, base + 1)] = -wr;
            m[(base + 1, base)] = wr;
        }
        m[(2, 4)] = 1.0;
        m[(3, 6)] = 1.0;
        if let Some(v) = &self.vibration {
            let nu = v.angular_frequency();
            m[(8, 9)] = -nu;
            m[(9, 8)] = nu;
            // Re(G·v) = Re(G)·vr − Im(G)·vi.
            m[(2, 8)] = v.force[0].re;
            m[(2, 9)] = -v.force[0].im;
            m[(3, 8)] = v.force[1].re;
            m[(3, 9)] = -v.force[1].im;
        }
        let e = (m * self.h).exp();
        let op = StepOperator {
            phi: e.fixed_view::<4, 4>(0, 0).into_owned(),
            force_x: e.fixed_view::<4, 2>(0, 4).into_owned(),
            force_y: e.fixed_view::<4, 2>(0, 6).into_owned(),
            vibration: e.fixed_view::<4, 2>(0, 8).into_owned(),
        };
        self.cache = Some((key, op.clone()));
        op
    }

    fn rotor(&self, n: u64) -> C {
        self.rotors[(n % u64::from(self.steps_per_cycle)) as usize]
    }
}

impl Plant for FullModel {
    fn advance(&mut self, dt: f64, force: &CVec2) {
        let steps = (dt / self.h).round().max(1.0) as u64;
        for _ in 0..steps {
            let t0 = self.n as f64 * self.h;
            let tm = t0 + 0.5 * self.h;
            let op = self.operator(self.rate.rate(tm), self.rate.rate_derivative(tm));
            let w = self.rotor(self.n);
            // The response to Re(F·w(s)) is the response to Re(w′(s)) with w′(0) = F·w(0).
            let fx = force[0] * w;
            let fy = force[1] * w;
            let mut next = op.phi * self.state
                + op.force_x * nalgebra::Vector2::new(fx.re, fx.im)
                + op.force_y * nalgebra::Vector2::new(fy.re, fy.im);
            if let Some(v) = &self.vibration {
                let p = C::new(0.0, v.angular_frequency() * t0).exp();
                next += op.vibration * nalgebra::Vector2::new(p.re, p.im);
            }
            self.state = next;
            self.n += 1;
            let slot = (self.n % u64::from(self.steps_per_cycle)) as usize;
            self.window[slot] = self.osculating();
        }
    }

    /// The demodulator output. The instantaneous components carry a ripple at about 2ωr (the
    /// counter-rotating part, of relative size ε); a quarter cycle later it has the opposite sign
    /// and half a cycle later the same, so Z = ¾·Z(t) + ½·Z(t − T/4) − ¼·Z(t − T/2) cancels it
    /// while its weights (sum 1, first moment 0) leave the slow envelope without first-order delay.
    fn envelope(&self) -> CVec2 {
        let n = self.window.len() as u64;
        let at = |back: u64| self.window[((self.n + n - back) % n) as usize];
        let (z0, z1, z2) = (at(0), at(n / 4), at(n / 2));
        [
            z0[0] * 0.75 + z1[0] * 0.5 - z2[0] * 0.25,
            z0[1] * 0.75 + z1[1] * 0.5 - z2[1] * 0.25,
        ]
    }

    fn time(&self) -> f64 {
        self.n as f64 * self.h
    }

    fn steps(&self) -> u64 {
        self.n
    }
}

/// A plain fourth-order Runge–Kutta run of the unforced oscillator at constant rate Ω, for
/// comparison with the exponential integrator: returns the state after `steps` steps of `h`.
pub fn rk4_free(r: &Resonator, rate: f64, state: [f64; 4], h: f64, steps: u64) -> [f64; 4] {
    let a = state_matrix(r, rate, 0.0);
    let f = |s: &[f64; 4]| -> [f64; 4] {
        let mut d = [0.0; 4];
        for (i, row) in a.iter().enumerate() {
            d[i] = row.iter().zip(s).map(|(m, v)| m * v).sum();
        }
        d
    };
    let add = |s: &[f64; 4], d: &[f64; 4], c: f64| -> [f64; 4] {
        [
            s[0] + c * d[0],
            s[1] + c * d[1],
            s[2] + c * d[2],
            s[3] + c * d[3],
        ]
    };
    let mut s = state;
    for _ in 0..steps {
        let k1 = f(&s);
        let k2 = f(&add(&s, &k1, 0.5 * h));
        let k3 = f(&add(&s, &k2, 0.5 * h));
        let k4 = f(&add(&s, &k3, h));
        for i in 0..4 {
            s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    s
}
