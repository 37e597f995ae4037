//! Resonator parameters of the generalized two-dimensional oscillator (IEEE 1431-2004 Annex B, B.7).
//!
//! The two natural frequencies ω1, ω2 enter through their squares: ω² = (ω1² + ω2²)/2 and
//! ω·Δω = (ω1² − ω2²)/2, so that the x and y stiffnesses are ωx² = ω² − ωΔω cos 2θω (B.10) and
//! ωy² = ω² + ωΔω cos 2θω (B.12) with θω the azimuth of the ω2 axis. The damping follows the same
//! pattern with rates: 1/τ = (1/τ1 + 1/τ2)/2, Δ(1/τ) = 1/τ1 − 1/τ2, 1/τx = 1/τ + ½Δ(1/τ) cos 2θτ
//! (B.17) and 1/τy = 1/τ − ½Δ(1/τ) cos 2θτ (B.12), θτ the azimuth of the τ1 axis.

use std::fmt;

/// The generalized two-dimensional oscillator of Annex B (B.7), all in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resonator {
    /// ω, mean natural frequency (of the squares), rad/s.
    pub omega: f64,
    /// Δω, frequency split defined by ω·Δω = (ω1² − ω2²)/2, rad/s.
    pub delta_omega: f64,
    /// θω, azimuth of the ω2 normal-mode axis from the x pickoff axis, rad.
    pub theta_omega: f64,
    /// 1/τ, mean damping rate (τ = 2Q/ω is the amplitude decay time), 1/s. Zero for no damping.
    pub inverse_tau: f64,
    /// Δ(1/τ) = 1/τ1 − 1/τ2, damping-rate difference, 1/s.
    pub delta_inverse_tau: f64,
    /// θτ, azimuth of the τ1 principal damping axis from the x pickoff axis, rad.
    pub theta_tau: f64,
    /// k, angular gain (B.1): the orbit turns by −k times the case angle.
    pub angular_gain: f64,
    /// k′, multiplier of the centrifugal terms of B.2 (usually neglected: 0).
    pub centrifugal_gain: f64,
}

/// Why a set of resonator parameters cannot describe an oscillator.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterError {
    /// A parameter is NaN or infinite where a finite value is needed.
    NotFinite { name: &'static str, value: f64 },
    /// A parameter must be strictly positive.
    NotPositive { name: &'static str, value: f64 },
    /// The split is so large that one of the two natural frequencies would not be real.
    SplitTooLarge { split_hz: f64, frequency_hz: f64 },
    /// The damping difference would make one principal damping rate negative.
    DampingMismatchTooLarge {
        delta_inverse_tau: f64,
        inverse_tau: f64,
    },
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParameterError::NotFinite { name, value } => {
                write!(f, "the {name} must be a finite number, but it is {value}")
            }
            ParameterError::NotPositive { name, value } => {
                write!(f, "the {name} must be greater than zero, but it is {value}")
            }
            ParameterError::SplitTooLarge {
                split_hz,
                frequency_hz,
            } => write!(
                f,
                "a frequency split of {split_hz} Hz cannot belong to a resonator of mean frequency \
                 {frequency_hz} Hz: it must be less than twice the mean frequency in magnitude"
            ),
            ParameterError::DampingMismatchTooLarge {
                delta_inverse_tau,
                inverse_tau,
            } => write!(
                f,
                "a damping mismatch Δ(1/τ) of {delta_inverse_tau} 1/s exceeds twice the mean damping \
                 rate 1/τ = {inverse_tau} 1/s, which would make one mode gain energy"
            ),
        }
    }
}

impl std::error::Error for ParameterError {}

fn finite(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParameterError::NotFinite { name, value })
    }
}

impl Resonator {
    /// A resonator from the quantities a specification states: mean frequency ω/2π (Hz), the split
    /// f1 − f2 (Hz), the quality factor Q (τ = 2Q/ω; `f64::INFINITY` for an undamped resonator) and
    /// the angular gain k. The split is turned into the Δω of B.7: with ω1 − ω2 = 2π·split and
    /// ω1² + ω2² = 2ω², ω·Δω = (ω1² − ω2²)/2 gives Δω = 2π·split·√(1 − (2π·split)²/(4ω²)).
    pub fn from_frequency_split_q(
        frequency_hz: f64,
        split_hz: f64,
        quality_factor: f64,
        angular_gain: f64,
    ) -> Result<Resonator, ParameterError> {
        let f = finite("mean frequency", frequency_hz)?;
        if f <= 0.0 {
            return Err(ParameterError::NotPositive {
                name: "mean frequency",
                value: f,
            });
        }
        let split = finite("frequency split", split_hz)?;
        if split.abs() >= 2.0 * f {
            return Err(ParameterError::SplitTooLarge {
                split_hz: split,
                frequency_hz: f,
            });
        }
        if quality_factor.is_nan() {
            return Err(ParameterError::NotFinite {
                name: "quality factor",
                value: quality_factor,
            });
        }
        if quality_factor <= 0.0 {
            return Err(ParameterError::NotPositive {
                name: "quality factor",
                value: quality_factor,
            });
        }
        let k = finite("angular gain", angular_gain)?;
        if k <= 0.0 {
            return Err(ParameterError::NotPositive {
                name: "angular gain",
                value: k,
            });
        }
        let omega = 2.0 * std::f64::consts::PI * f;
        let s = 2.0 * std::f64::consts::PI * split;
        let delta_omega = s * (1.0 - s * s / (4.0 * omega * omega)).sqrt();
        Ok(Resonator {
            omega,
            delta_omega,
            theta_omega: 0.0,
            inverse_tau: omega / (2.0 * quality_factor),
            delta_inverse_tau: 0.0,
            theta_tau: 0.0,
            angular_gain: k,
            centrifugal_gain: 0.0,
        })
    }

    /// The same resonator with the split axis at azimuth θω (rad).
    pub fn with_split_azimuth(mut self, theta_omega: f64) -> Result<Resonator, ParameterError> {
        self.theta_omega = finite("split azimuth", theta_omega)?;
        Ok(self)
    }

    /// The same resonator with a damping mismatch Δ(1/τ) = 1/τ1 − 1/τ2 (1/s) whose τ1 axis is at
    /// azimuth θτ (rad). Both principal damping rates 1/τ ± ½Δ(1/τ) must stay non-negative.
    pub fn with_damping_mismatch(
        mut self,
        delta_inverse_tau: f64,
        theta_tau: f64,
    ) -> Result<Resonator, ParameterError> {
        let d = finite("damping mismatch", delta_inverse_tau)?;
        if d.abs() > 2.0 * self.inverse_tau {
            return Err(ParameterError::DampingMismatchTooLarge {
                delta_inverse_tau: d,
                inverse_tau: self.inverse_tau,
            });
        }
        self.delta_inverse_tau = d;
        self.theta_tau = finite("damping azimuth", theta_tau)?;
        Ok(self)
    }

    /// τ = 2Q/ω, the mean amplitude decay time (s); infinite for an undamped resonator.
    pub fn tau(&self) -> f64 {
        1.0 / self.inverse_tau
    }

    /// Q = ωτ/2.
    pub fn quality_factor(&self) -> f64 {
        self.omega / (2.0 * self.inverse_tau)
    }

    /// ω1 and ω2 (rad/s), the two natural frequencies: ω1,2² = ω² ± ωΔω.
    pub fn natural_frequencies(&self) -> (f64, f64) {
        let w2 = self.omega * self.omega;
        let d = self.omega * self.delta_omega;
        ((w2 + d).sqrt(), (w2 - d).sqrt())
    }

    /// ωx² = ω² − ωΔω cos 2θω (B.10), rad²/s².
    pub fn omega_x_squared(&self) -> f64 {
        self.omega * self.omega - self.omega * self.delta_omega * (2.0 * self.theta_omega).cos()
    }

    /// ωy² = ω² + ωΔω cos 2θω (B.12), rad²/s².
    pub fn omega_y_squared(&self) -> f64 {
        self.omega * self.omega + self.omega * self.delta_omega * (2.0 * self.theta_omega).cos()
    }

    /// 1/τx = 1/τ + ½Δ(1/τ) cos 2θτ (B.17), 1/s.
    pub fn inverse_tau_x(&self) -> f64 {
        self.inverse_tau + 0.5 * self.delta_inverse_tau * (2.0 * self.theta_tau).cos()
    }

    /// 1/τy = 1/τ − ½Δ(1/τ) cos 2θτ (B.12), 1/s.
    pub fn inverse_tau_y(&self) -> f64 {
        self.inverse_tau - 0.5 * self.delta_inverse_tau * (2.0 * self.theta_tau).cos()
    }

    /// Stiffness matrix K of B.7 (per unit mass): ω²·I − ωΔω·[[cos 2θω, sin 2θω], [sin 2θω, −cos 2θω]].
    pub fn stiffness(&self) -> [[f64; 2]; 2] {
        let (s, c) = (2.0 * self.theta_omega).sin_cos();
        let w2 = self.omega * self.omega;
        let d = self.omega * self.delta_omega;
        [[w2 - d * c, -d * s], [-d * s, w2 + d * c]]
    }

    /// Damping matrix D of B.7: (2/τ)·I + Δ(1/τ)·[[cos 2θτ, sin 2θτ], [sin 2θτ, −cos 2θτ]].
    pub fn damping(&self) -> [[f64; 2]; 2] {
        let (s, c) = (2.0 * self.theta_tau).sin_cos();
        let m = 2.0 * self.inverse_tau;
        let d = self.delta_inverse_tau;
        [[m + d * c, d * s], [d * s, m - d * c]]
    }

    /// The first-order averaging parameter ε: the largest of the slow rates |Δω|, 1/τ, |Δ(1/τ)| and
    /// k|Ω| (for the largest input rate of a scene) relative to ω. The method of averaging (Annex B,
    /// B.4, References [B4]–[B6]) drops terms of relative size ε.
    pub fn averaging_parameter(&self, max_rate: f64) -> f64 {
        let rates = [
            self.delta_omega.abs(),
            self.inverse_tau,
            self.delta_inverse_tau.abs(),
            self.angular_gain * max_rate.abs(),
        ];
        rates.iter().fold(0.0_f64, |m, r| m.max(*r)) / self.omega
    }
}
