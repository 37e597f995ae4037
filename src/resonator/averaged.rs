//! Fidelity 2: the averaged slow-variable equations (Annex B, B.4; see `envelope`), stepped at the
//! loop rate by their exact propagator with the input rate frozen at each step's midpoint.

use super::envelope::{self, C, CVec2, Inputs, Propagator};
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

impl Plant for AveragedModel {
    fn advance(&mut self, dt: f64, force: &CVec2) {
        let tm = self.t + 0.5 * dt;
        let u = Inputs {
            rate: self.rate.rate(tm),
            rate_derivative: self.rate.rate_derivative(tm),
        };
        let p = self.propagator(u, dt);
        let mut f = *force;
        if let Some(v) = &self.vibration {
            // Only the part of the vibration near the reference frequency survives the averaging;
            // in the turning frame its phasor rotates at ν − ωr.
            let rot = C::new(0.0, (v.angular_frequency() - self.frame_frequency) * tm).exp();
            f[0] += v.force[0] * rot;
            f[1] += v.force[1] * rot;
        }
        let g = envelope::forcing(self.frame_frequency, &f);
        self.z = p.apply(&self.z, &g);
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
