//! What a scene applies to the resonator: the input rate Ω(t) about the sensitive axis and a linear
//! vibration acting through the mass-unbalance terms γx·gx, γy·gy of B.7.

use std::f64::consts::PI;

use super::envelope::{C, CVec2};

/// Ω(t), the inertial input rate about the sensitive axis (rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RateProfile {
    /// Ω constant.
    Constant { rate: f64 },
    /// Ω = `before` until `at` (s), then `after`.
    Step { before: f64, after: f64, at: f64 },
    /// Ω = offset + amplitude·sin(2π·frequency·t).
    Sinusoid {
        offset: f64,
        amplitude: f64,
        frequency_hz: f64,
    },
}

impl RateProfile {
    /// Ω(t), rad/s.
    pub fn rate(&self, t: f64) -> f64 {
        match *self {
            RateProfile::Constant { rate } => rate,
            RateProfile::Step { before, after, at } => {
                if t < at {
                    before
                } else {
                    after
                }
            }
            RateProfile::Sinusoid {
                offset,
                amplitude,
                frequency_hz,
            } => offset + amplitude * (2.0 * PI * frequency_hz * t).sin(),
        }
    }

    /// Ω̇(t), rad/s² (zero away from a step; a step's impulse is not represented).
    pub fn rate_derivative(&self, t: f64) -> f64 {
        match *self {
            RateProfile::Sinusoid {
                amplitude,
                frequency_hz,
                ..
            } => {
                let w = 2.0 * PI * frequency_hz;
                amplitude * w * (w * t).cos()
            }
            _ => 0.0,
        }
    }

    /// ∫₀ᵗ Ω dt′, the case angle turned since t = 0 (rad).
    pub fn angle(&self, t: f64) -> f64 {
        match *self {
            RateProfile::Constant { rate } => rate * t,
            RateProfile::Step { before, after, at } => {
                if t < at {
                    before * t
                } else {
                    before * at.max(0.0) + after * (t - at.max(0.0))
                }
            }
            RateProfile::Sinusoid {
                offset,
                amplitude,
                frequency_hz,
            } => {
                let w = 2.0 * PI * frequency_hz;
                offset * t + amplitude * (1.0 - (w * t).cos()) / w
            }
        }
    }

    /// The largest |Ω| the profile reaches.
    pub fn max_rate(&self) -> f64 {
        match *self {
            RateProfile::Constant { rate } => rate.abs(),
            RateProfile::Step { before, after, .. } => before.abs().max(after.abs()),
            RateProfile::Sinusoid {
                offset, amplitude, ..
            } => offset.abs() + amplitude.abs(),
        }
    }

    /// The largest |Ω̇| the profile reaches.
    pub fn max_rate_derivative(&self) -> f64 {
        match *self {
            RateProfile::Sinusoid {
                amplitude,
                frequency_hz,
                ..
            } => (amplitude * 2.0 * PI * frequency_hz).abs(),
            _ => 0.0,
        }
    }

    /// max over t of |Ω(t) − Ω(0)| away from a step: how far the rate wanders from its start, which
    /// bounds Σ Ω̇·Δt over any run (errors driven by Ω̇ telescope instead of adding up).
    pub fn rate_excursion(&self) -> f64 {
        match *self {
            RateProfile::Sinusoid { amplitude, .. } => amplitude.abs(),
            _ => 0.0,
        }
    }

    /// max over t of |Ω̇(t) − Ω̇(0)|: bounds Σ Ω̈·Δt over any run (a sinusoid's Ω̇ = Aν·cos νt
    /// swings by 2Aν).
    pub fn rate_derivative_excursion(&self) -> f64 {
        2.0 * self.max_rate_derivative()
    }

    /// ν (rad/s), the angular frequency of a sinusoidal rate; `None` for the others.
    pub fn angular_frequency(&self) -> Option<f64> {
        match *self {
            RateProfile::Sinusoid { frequency_hz, .. } => Some(2.0 * PI * frequency_hz),
            _ => None,
        }
    }

    /// The largest |Ω̈| the profile reaches.
    pub fn max_rate_second_derivative(&self) -> f64 {
        match *self {
            RateProfile::Sinusoid {
                amplitude,
                frequency_hz,
                ..
            } => (amplitude * (2.0 * PI * frequency_hz).powi(2)).abs(),
            _ => 0.0,
        }
    }
}

/// A linear vibration g(t) = Re(g0·e^{iνt}) along the case axes, acting as the force per unit mass
/// γx·gx, γy·gy of B.7 (the mass-unbalance forcing).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vibration {
    /// ν/2π, the vibration frequency, Hz.
    pub frequency_hz: f64,
    /// γx·gx0 and γy·gy0 as a complex phasor per axis, m/s² per unit mass-unbalance gain.
    pub force: CVec2,
}

impl Vibration {
    /// A vibration of peak acceleration `peak` (m/s²) along the azimuth `azimuth` (rad) with the
    /// mass-unbalance gains γx, γy.
    pub fn along(frequency_hz: f64, peak: f64, azimuth: f64, gamma: [f64; 2]) -> Vibration {
        let (s, c) = azimuth.sin_cos();
        Vibration {
            frequency_hz,
            force: [
                C::new(gamma[0] * peak * c, 0.0),
                C::new(gamma[1] * peak * s, 0.0),
            ],
        }
    }

    /// ν, rad/s.
    pub fn angular_frequency(&self) -> f64 {
        2.0 * PI * self.frequency_hz
    }

    /// The largest force per unit mass either axis sees, m/s².
    pub fn peak_force(&self) -> f64 {
        self.force[0].norm().max(self.force[1].norm())
    }
}
