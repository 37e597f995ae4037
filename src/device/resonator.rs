//! The resonator a specification states: the reference constants of 5.3.12, the requirements of
//! 5.3.3.1.1, 5.3.7.3, 5.3.8 and 5.3.11, and the project parameters the Annex B dynamics need
//! (quality factor, damping mismatch, mode), each value with where the writer put it. This is the
//! bridge from a bound [`Spec`] to [`Resonator`] for `simulate resonator --spec` and for the
//! `consistency/resonator-…` checks.

use std::fmt;

use crate::diagnostic::Location;
use crate::resonator::parameters::{ParameterError, Resonator};
use crate::spec::{BlankValue, Filled, Spec};

/// One stated value in SI units (a fraction for a percentage, rad for an angle) and its source.
#[derive(Clone, Copy, Debug)]
pub struct Stated<'a> {
    pub value: f64,
    pub at: &'a Filled,
}

/// The mechanization a document states (`gyro.mode`, X.5.1.mode; Annex B, B.4–B.9).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatedMode {
    OpenLoop,
    ForceRebalance,
    WholeAngle,
}

/// Everything a specification states about its resonator. Values of clauses marked
/// `applicable: false` are left out.
#[derive(Clone, Debug)]
pub struct StatedResonator<'a> {
    /// X.5.1.mode.
    pub mode: Option<(StatedMode, &'a Filled)>,
    /// 5.3.12.1 nominal drive frequency, Hz.
    pub drive_frequency: Option<Stated<'a>>,
    /// 5.3.12.2 nominal sense frequency, Hz.
    pub sense_frequency: Option<Stated<'a>>,
    /// 5.3.12.4 angle between the drive and pickoff axes, rad.
    pub pickoff_orientation: Option<Stated<'a>>,
    /// X.5.1.quality_factor, Q.
    pub quality_factor: Option<Stated<'a>>,
    /// X.5.3.12.damping_mismatch: τ·Δ(1/τ), the damping-rate difference over the mean rate.
    pub damping_mismatch: Option<Stated<'a>>,
    /// 5.3.8 run-down time, s.
    pub run_down_time: Option<Stated<'a>>,
    /// X.5.3.8.threshold, as a fraction of the operating amplitude.
    pub run_down_threshold: Option<Stated<'a>>,
    /// X.5.3.11.bandwidth, Hz.
    pub bandwidth: Option<Stated<'a>>,
    /// X.5.3.11.bandwidth_definition ("minus-3-db-gain" or "minus-90-deg-phase").
    pub bandwidth_definition: Option<&'a str>,
    /// 5.3.7.3 interruption time, s.
    pub interruption: Option<Stated<'a>>,
    /// 5.3.7.3 angle error across the interruption, rad.
    pub interrupt_angle_error: Option<Stated<'a>>,
    /// 5.3.3.1.1 bias limit, rad/s.
    pub bias_limit: Option<Stated<'a>>,
    /// 5.3.3.1 compensation of the systematic drift ("not-compensated", "internal", "external").
    pub compensation: Option<&'a str>,
}

/// Why a specification does not give a resonator.
#[derive(Clone, Debug, PartialEq)]
pub enum StatedError {
    /// A value the use needs is not stated (or its clause is marked not applicable).
    Missing {
        /// What needs it ("the mean natural frequency").
        needed_for: &'static str,
        /// The clause ("5.3.12.1") and its title.
        clause: &'static str,
        title: &'static str,
        /// The YAML path of the value.
        path: String,
        /// Where it belongs: the empty key, else the nearest enclosing node present.
        location: Option<Location>,
    },
    /// The stated values do not form an oscillator.
    Parameters {
        error: ParameterError,
        location: Option<Location>,
    },
}

impl StatedError {
    /// Where in the document the problem is, when known.
    pub fn location(&self) -> Option<Location> {
        match self {
            StatedError::Missing { location, .. } | StatedError::Parameters { location, .. } => {
                *location
            }
        }
    }
}

impl fmt::Display for StatedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StatedError::Missing {
                needed_for,
                clause,
                title,
                path,
                ..
            } => write!(
                f,
                "{needed_for} needs {path} ({clause} {title}), which the specification does not state"
            ),
            StatedError::Parameters { error, .. } => {
                write!(f, "the stated resonator is not an oscillator: {error}")
            }
        }
    }
}

impl std::error::Error for StatedError {}

/// The first applicable filled value of a clause's blank, in SI (a bare number as written).
fn value<'a>(spec: &'a Spec, clause: &'a str, blank: &'a str) -> Option<Stated<'a>> {
    let at = spec.values_of(clause, blank).next()?;
    if !spec.clauses.get(clause).is_none_or(|n| n.applicable) {
        return None;
    }
    let value = match &at.value {
        BlankValue::Quantity(q) => q.si(),
        BlankValue::Number(v, _) => *v,
        _ => return None,
    };
    Some(Stated { value, at })
}

fn text<'a>(spec: &'a Spec, clause: &'a str, blank: &'a str) -> Option<&'a str> {
    if !spec.clauses.get(clause).is_none_or(|n| n.applicable) {
        return None;
    }
    spec.values_of(clause, blank)
        .next()
        .and_then(|f| f.value.as_text())
}

impl<'a> StatedResonator<'a> {
    /// What `spec` states about its resonator.
    pub fn of(spec: &'a Spec) -> StatedResonator<'a> {
        let mode = spec.value_at("gyro.mode").and_then(|f| {
            let m = match f.value.as_text()? {
                "open-loop" => StatedMode::OpenLoop,
                "force-rebalance" => StatedMode::ForceRebalance,
                "whole-angle" => StatedMode::WholeAngle,
                _ => return None,
            };
            Some((m, f))
        });
        StatedResonator {
            mode,
            drive_frequency: value(spec, "5.3.12.1", "nominal drive frequency"),
            sense_frequency: value(spec, "5.3.12.2", "nominal sense frequency"),
            pickoff_orientation: value(spec, "5.3.12.4", "drive-pickoff separation"),
            quality_factor: value(spec, "X.5.1.quality_factor", "quality factor"),
            damping_mismatch: value(spec, "X.5.3.12.damping_mismatch", "damping mismatch"),
            run_down_time: value(spec, "5.3.8", "run-down time"),
            run_down_threshold: value(spec, "X.5.3.8.threshold", "run-down threshold"),
            bandwidth: value(spec, "X.5.3.11.bandwidth", "bandwidth"),
            bandwidth_definition: text(
                spec,
                "X.5.3.11.bandwidth_definition",
                "bandwidth definition",
            ),
            interruption: value(spec, "5.3.7.3", "interruption time"),
            interrupt_angle_error: value(spec, "5.3.7.3", "angle error"),
            bias_limit: value(spec, "5.3.3.1.1", "bias"),
            compensation: text(spec, "5.3.3.1", "compensation"),
        }
    }

    /// The mean natural frequency and the split f1 − f2 (Hz) of B.7 from the drive (x) and sense (y)
    /// frequencies: the sense mode is the y mode, ωy² − ωx² = 2ωΔω (B.10, B.12), so a sense
    /// frequency above the drive frequency is a positive split; without a sense frequency the modes
    /// are taken as matched. `None` without a drive frequency.
    pub fn frequency_and_split(&self) -> Option<(f64, f64)> {
        let drive = self.drive_frequency?.value;
        Some(match self.sense_frequency {
            Some(s) => ((drive + s.value) / 2.0, s.value - drive),
            None => (drive, 0.0),
        })
    }

    /// The damping mismatch Δ(1/τ) (1/s) for mean damping rate `inverse_tau`, zero when not stated.
    pub fn delta_inverse_tau(&self, inverse_tau: f64) -> f64 {
        self.damping_mismatch.map_or(0.0, |m| m.value * inverse_tau)
    }

    /// The stated resonator with angular gain k: drive and sense frequencies, Q and the damping
    /// mismatch (its axis at θτ = 45° from the drive axis, where B.15 makes it a bias; the split
    /// axes are the drive and pickoff axes, θω = 0, as 5.3.12.1 and 5.3.12.2 name the modes by them).
    pub fn resonator(&self, spec: &Spec, angular_gain: f64) -> Result<Resonator, StatedError> {
        let (f, split) = self
            .frequency_and_split()
            .ok_or_else(|| missing(spec, "the mean natural frequency", "5.3.12.1"))?;
        let q = self
            .quality_factor
            .ok_or_else(|| missing(spec, "the damping time τ = 2Q/ω", "X.5.1.quality_factor"))?;
        let at = |s: Option<Stated>| s.map(|s| s.at.location);
        let r = Resonator::from_frequency_split_q(f, split, q.value, angular_gain).map_err(
            |error| StatedError::Parameters {
                error,
                location: at(self.sense_frequency).or(at(self.drive_frequency)),
            },
        )?;
        let mismatch = self.delta_inverse_tau(r.inverse_tau);
        r.with_damping_mismatch(mismatch, std::f64::consts::FRAC_PI_4)
            .map_err(|error| StatedError::Parameters {
                error,
                location: at(self.damping_mismatch),
            })
    }
}

/// The error for a value of `clause` that `needed_for` needs and the document does not state,
/// located at the empty key when the writer left one, else at the nearest enclosing node present.
pub fn missing(spec: &Spec, needed_for: &'static str, clause: &'static str) -> StatedError {
    let c = crate::standard::catalog().clause(clause);
    let path = c
        .and_then(|c| c.blanks.first())
        .map(|b| b.path.clone())
        .unwrap_or_default();
    let title = c.map_or("", |c| c.title.as_str());
    let location = spec
        .empty
        .iter()
        .find(|e| e.clause.id == clause)
        .map(|e| e.location)
        .or_else(|| {
            let mut p = path.as_str();
            while let Some(i) = p.rfind('.') {
                p = &p[..i];
                if let Some(n) = spec.clauses.values().find(|n| n.path == p) {
                    return Some(n.location);
                }
                // A block that is no clause (`project`): the first value written in it.
                let inside = format!("{p}.");
                if let Some(v) = spec.values.iter().find(|v| v.path.starts_with(&inside)) {
                    return Some(v.location);
                }
            }
            None
        });
    StatedError::Missing {
        needed_for,
        clause,
        title,
        path,
        location,
    }
}
