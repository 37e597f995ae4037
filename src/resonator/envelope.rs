//! The averaged (slow-variable) equations of the two-dimensional oscillator (Annex B, B.4 and B.7),
//! in complex-envelope form, and their exact propagator over a step with frozen coefficients.
//!
//! Method of averaging (Annex B, B.4; Lynch, "Vibratory gyro analysis by the method of averaging",
//! Reference [B6]): with reference phase φ (φ̇ = ωr), write x = cx cos φ + sx sin φ and
//! ẋ = ωr(−cx sin φ + sx cos φ), and likewise for y. The complex amplitudes Zx = cx − i·sx,
//! Zy = cy − i·sy then obey, after averaging over one cycle and dropping terms of relative size ε²,
//!
//!   Ż = N·Z + g,  N = i·P/(2ωr) − V/2,  g = −i·F/(2ωr),
//!
//! where ωr = φ̇ is the frame (reference) frequency, P = K − ωr²·I − k′Ω²·I + kΩ̇·J with
//! K = ω²·I − ωΔω·Mω (stiffness mismatch, centrifugal and angular-acceleration terms),
//! V = D + 2kΩ·J (damping matrix of B.7 and Coriolis), J = [[0, −1], [1, 0]],
//! Mω = [[cos 2θω, sin 2θω], [sin 2θω, −cos 2θω]] and the applied force per unit mass is
//! f = Re(F·e^{iφ}). The derivation is stated in this crate's docs because B.7 and B.8 are not
//! legible in the seed text.

use nalgebra::Complex;

use super::parameters::Resonator;

/// A complex number.
pub type C = Complex<f64>;
/// A complex 2-vector: the envelope (Zx, Zy) or a force phasor (Fx, Fy).
pub type CVec2 = [C; 2];
/// A complex 2×2 matrix.
pub type CMat2 = [[C; 2]; 2];

/// What drives the slow dynamics during a step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Ω, input rate about the sensitive axis, rad/s.
    pub rate: f64,
    /// Ω̇, angular acceleration, rad/s².
    pub rate_derivative: f64,
}

/// The matrix N of the averaged equations in a frame turning at the reference frequency ωr
/// (rad/s): P then also holds (ω² − ωr²)·I and the divisor is ωr.
pub fn averaged_matrix(r: &Resonator, frame_frequency: f64, u: &Inputs) -> CMat2 {
    let i = C::new(0.0, 1.0);
    let k = r.angular_gain;
    let wr = frame_frequency;
    let kst = r.stiffness();
    let d = r.damping();
    let acc = k * u.rate_derivative;
    let cen = r.centrifugal_gain * u.rate * u.rate;
    // P = K − ωr²·I − k′Ω²·I + kΩ̇·J.
    let p = [
        [kst[0][0] - wr * wr - cen, kst[0][1] - acc],
        [kst[1][0] + acc, kst[1][1] - wr * wr - cen],
    ];
    // V = D + 2kΩ·J.
    let kr = 2.0 * k * u.rate;
    let v = [[d[0][0], d[0][1] - kr], [d[1][0] + kr, d[1][1]]];
    let mut n = [[C::new(0.0, 0.0); 2]; 2];
    for a in 0..2 {
        for b in 0..2 {
            n[a][b] = i * (p[a][b] / (2.0 * wr)) - v[a][b] * 0.5;
        }
    }
    n
}

/// g = −i·F/(2ωr): the slow-equation forcing of a force phasor F (f = Re(F·e^{iφ})).
pub fn forcing(frame_frequency: f64, force: &CVec2) -> CVec2 {
    let s = C::new(0.0, -0.5 / frame_frequency);
    [s * force[0], s * force[1]]
}

/// The propagator of Ż = N·Z + g over a step h with N and g frozen: Z(h) = E·Z(0) + G·g, with
/// E = e^{Nh} and G = ∫₀ʰ e^{Ns} ds, both in closed form for a 2×2 matrix (Cayley–Hamilton: with
/// N = λ̄·I + A, A² = μ²·I).
#[derive(Clone, Copy, Debug)]
pub struct Propagator {
    pub exp: CMat2,
    pub integral: CMat2,
}

impl Propagator {
    pub fn new(n: &CMat2, h: f64) -> Propagator {
        let lam = (n[0][0] + n[1][1]) * 0.5;
        let a = [[n[0][0] - lam, n[0][1]], [n[1][0], n[1][1] - lam]];
        let mu = (a[0][0] * a[0][0] + a[0][1] * a[1][0]).sqrt();
        let e_lam = (lam * h).exp();
        let (cosh, sinh_over_mu) = if (mu * h).norm() < 1e-4 {
            let m2 = mu * mu * h * h;
            (
                C::new(1.0, 0.0) + m2 * 0.5 + m2 * m2 / 24.0,
                (C::new(1.0, 0.0) + m2 / 6.0 + m2 * m2 / 120.0) * h,
            )
        } else {
            ((mu * h).cosh(), (mu * h).sinh() / mu)
        };
        // ∫₀ʰ e^{λ̄s}cosh(μs) ds = (M0(λ̄+μ) + M0(λ̄−μ))/2 and ∫₀ʰ e^{λ̄s} sinh(μs)/μ ds is the divided
        // difference (M0(λ̄+μ) − M0(λ̄−μ))/(2μ), taken by its series in μ² when μh is small.
        let (i_cosh, i_sinh) = if (mu * h).norm() < 1e-3 {
            let m1 = moment(lam, h, 1);
            let m3 = moment(lam, h, 3);
            let m2 = moment(lam, h, 2);
            (
                moment(lam, h, 0) + mu * mu * m2 * 0.5,
                m1 + mu * mu * m3 / 6.0,
            )
        } else {
            let p = moment(lam + mu, h, 0);
            let q = moment(lam - mu, h, 0);
            ((p + q) * 0.5, (p - q) / (mu * 2.0))
        };
        let mut exp = [[C::new(0.0, 0.0); 2]; 2];
        let mut integral = [[C::new(0.0, 0.0); 2]; 2];
        for r in 0..2 {
            for c in 0..2 {
                let id = if r == c {
                    C::new(1.0, 0.0)
                } else {
                    C::new(0.0, 0.0)
                };
                exp[r][c] = e_lam * (id * cosh + a[r][c] * sinh_over_mu);
                integral[r][c] = id * i_cosh + a[r][c] * i_sinh;
            }
        }
        Propagator { exp, integral }
    }

    /// Advances Z over the step with forcing g held.
    pub fn apply(&self, z: &CVec2, g: &CVec2) -> CVec2 {
        let e = &self.exp;
        let s = &self.integral;
        [
            e[0][0] * z[0] + e[0][1] * z[1] + s[0][0] * g[0] + s[0][1] * g[1],
            e[1][0] * z[0] + e[1][1] * z[1] + s[1][0] * g[0] + s[1][1] * g[1],
        ]
    }
}

/// Mₘ(z) = ∫₀ʰ sᵐ e^{zs} ds: by its power series when |zh| < 1, else by the downward-stable
/// recurrence Mₘ = (hᵐe^{zh} − m·Mₘ₋₁)/z from M₀ = (e^{zh} − 1)/z.
fn moment(z: C, h: f64, m: u32) -> C {
    let w = z * h;
    if w.norm() < 1.0 {
        // hᵐ⁺¹ Σₙ wⁿ/(n!(m+n+1)); 25 terms bring the remainder below 1/25! relative.
        let mut term = C::new(1.0, 0.0);
        let mut sum = C::new(0.0, 0.0);
        for n in 0..25u32 {
            if n > 0 {
                term = term * w / f64::from(n);
            }
            sum += term / f64::from(m + n + 1);
        }
        sum * h.powi(m as i32 + 1)
    } else {
        let e = w.exp();
        let mut acc = (e - 1.0) / z;
        for j in 1..=m {
            acc = (e * h.powi(j as i32) - acc * f64::from(j)) / z;
        }
        acc
    }
}

/// The pendulum variables of Figure B.2 (a, q, θ, φ′) from the envelope Z (B.4, B.6): the envelope of
/// an orbit is Z = e^{iφ′}·R(θ)·(a, −i·q), so Zx² + Zy² = e^{2iφ′}(a² − q²),
/// |Zx|² − |Zy|² = (a² − q²) cos 2θ and 2·Re(Z̄x·Zy) = (a² − q²) sin 2θ.
/// `previous_theta` (rad) picks the branch of θ (defined modulo π) nearest to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pendulum {
    /// a, principal amplitude (≥ 0).
    pub a: f64,
    /// q, quadrature amplitude (signed).
    pub q: f64,
    /// θ, pendulum angle from the x axis, rad (continuous across calls).
    pub theta: f64,
    /// φ′, pendulum phase relative to the reference phase, rad (in (−π, π]).
    pub phase: f64,
}

impl Pendulum {
    pub fn from_envelope(z: &CVec2, previous_theta: f64) -> Pendulum {
        let (zx, zy) = (z[0], z[1]);
        let r = zx.norm_sqr() - zy.norm_sqr();
        let s = 2.0 * (zx.conj() * zy).re;
        let mut theta = 0.5 * s.atan2(r);
        // θ is defined modulo π: take the branch nearest the previous angle.
        let turns = ((previous_theta - theta) / std::f64::consts::PI).round();
        theta += turns * std::f64::consts::PI;
        let (st, ct) = theta.sin_cos();
        // R(−θ)·Z = e^{iφ′}(a, −i·q).
        let principal = zx * ct + zy * st;
        let minor = -zx * st + zy * ct;
        let a = principal.norm();
        let phase = principal.arg();
        let q = (C::new(0.0, 1.0) * (-C::new(0.0, phase)).exp() * minor).re;
        Pendulum { a, q, theta, phase }
    }

    /// The envelope of this orbit: Z = e^{iφ′}·R(θ)·(a, −i·q).
    pub fn envelope(&self) -> CVec2 {
        let (st, ct) = self.theta.sin_cos();
        let e = C::new(0.0, self.phase).exp();
        let p = C::new(self.a, 0.0);
        let m = C::new(0.0, -self.q);
        [e * (p * ct - m * st), e * (p * st + m * ct)]
    }
}
