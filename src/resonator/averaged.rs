//! Fidelity 2: the averaged slow-variable equations (Annex B, B.4; see `envelope`), stepped at the
//! loop rate by their exact propagator with the input rate frozen at each step's midpoint.

use super::envelope::{self, C, CMat2, CVec2, Inputs, Propagator};
use super::parameters::Resonator;
use super::plant::Plant;
use super::stimulus::{RateProfile, Vibration};

/// The averaged model of a resonator under a rate profile and an optional vibration.
#[derive(Clone, Debug)]
pub struct AveragedModel {
    resonator: Resonator,
    frame_frequency: f64,
    rate: RateProfile,
    vibration: Option<Vibration>,
    z: CVec2,
    t: f64,
    steps: u64,
    cache: Option<(Inputs, f64, Propagator)>,
}

impl AveragedModel {
    /// Starts at t = 0 from the envelope `z0` in a frame turning at `frame_frequency` (rad/s).
    pub fn new(
        resonator: Resonator,
        frame_frequency: f64,
        rate: RateProfile,
        vibration: Option<Vibration>,
        z0: CVec2,
    ) -> AveragedModel {
        AveragedModel {
            resonator,
            frame_frequency,
            rate,
            vibration,
            z: z0,
            t: 0.0,
            steps: 0,
            cache: None,
        }
    }

    fn propagator(&mut self, u: Inputs, h: f64) -> Propagator {
        if let Some((cu, ch, p)) = &self.cache
            && *cu == u
            && *ch == h
        {
            return *p;
        }
        let n = envelope::averaged_matrix(&self.resonator, self.frame_frequency, &u);
        let p = Propagator::new(&n, h);
        self.cache = Some((u, h, p));
        p
    }
}

/// X with (iμ·I − N)·X = g, or `None` when iμ is an eigenvalue of N.
fn solve(n: &CMat2, mu: f64, g: &CVec2) -> Option<CVec2> {
    let i = C::new(0.0, mu);
    let m = [[i - n[0][0], -n[0][1]], [-n[1][0], i - n[1][1]]];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let scale = m[0][0]
        .norm()
        .max(m[1][1].norm())
        .max(m[0][1].norm())
        .max(m[1][0].norm());
    if det.norm() <= 1e-14 * scale * scale {
        return None;
    }
    Some([
        (m[1][1] * g[0] - m[0][1] * g[1]) / det,
        (m[0][0] * g[1] - m[1][0] * g[0]) / det,
    ])
}

impl Plant for AveragedModel {
    fn advance(&mut self, dt: f64, force: &CVec2) {
        let tm = self.t + 0.5 * dt;
        let u = Inputs {
            rate: self.rate.rate(tm),
            rate_derivative: self.rate.rate_derivative(tm),
        };
        let p = self.propagator(u, dt);
        let g = envelope::forcing(self.frame_frequency, force);
        let mut z = p.apply(&self.z, &g);
        if let Some(v) = &self.vibration {
            // Only the co-rotating part of the vibration survives the averaging; in the turning frame
            // its forcing gv·e^{iμt} rotates at μ = ν − ωr, which is taken exactly: the particular
            // solution X·e^{iμt} with (iμ·I − N)·X = gv(t0) gives Z(t0 + h) = E·(Z − X) + X·e^{iμh}
            // (added to the held loop force's response by linearity).
            let mu = v.angular_frequency() - self.frame_frequency;
            let rot = C::new(0.0, mu * self.t).exp();
            let gv = envelope::forcing(self.frame_frequency, &[v.force[0] * rot, v.force[1] * rot]);
            let n = envelope::averaged_matrix(&self.resonator, self.frame_frequency, &u);
            match solve(&n, mu, &gv) {
                Some(x) => {
                    let ex = p.apply(&x, &[C::new(0.0, 0.0); 2]);
                    let turn = C::new(0.0, mu * dt).exp();
                    z = [z[0] - ex[0] + x[0] * turn, z[1] - ex[1] + x[1] * turn];
                }
                // Exactly resonant with an undamped mode: hold the forcing at the step's middle.
                None => {
                    let mid = C::new(0.0, 0.5 * mu * dt).exp();
                    let r = p.apply(&[C::new(0.0, 0.0); 2], &[gv[0] * mid, gv[1] * mid]);
                    z = [z[0] + r[0], z[1] + r[1]];
                }
            }
        }
        self.z = z;
        self.t += dt;
        self.steps += 1;
    }

    fn envelope(&self) -> CVec2 {
        self.z
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn steps(&self) -> u64 {
        self.steps
    }
}
