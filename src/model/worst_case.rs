//! The worst case of the 8.3 model equation over an environment: the corners of the stated ranges.
//!
//! Along any one input other than ωIRA, with the others fixed, the indicated rate is a
//! linear-fractional function `(a + b·v)/(c + d·v)` (for the broadband term, monotone in √v), so it is
//! monotone on each range wherever `1 + εK > 0`, and the error (indicated rate − ωIRA) with it; a
//! function monotone in each coordinate separately reaches its maximum and minimum over a box at
//! vertices, so the corners are exact, not a heuristic. Along ωIRA the error is
//! `(ω + D)/(1 + εK(ω)) − ω ≈ D − εK0·ω − nonlinearity·ω³` (asymmetry jumps at zero): a range of ωIRA
//! that spans zero is split at zero, and the stationary points `±√(−εK0/(3·nonlinearity))` of that
//! first-order error are added when they fall inside the range.

use super::{Coefficients, Inputs, ModelError};

/// Most ranged variables a worst case enumerates (2^16 corners).
pub const MAX_RANGED_VARIABLES: usize = 16;

/// An input of the model equation that an environment may range over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variable {
    /// ωIRA, ωXRA or ωYRA (index 0, 1, 2), rad/s.
    Rate(usize),
    /// ΔT, K.
    DeltaTemperature,
    /// ∇T, K/m.
    TemperatureGradient,
    /// Ṫ, K/s.
    TemperatureRate,
    /// Acceleration along IRA, XRA or YRA (index 0, 1, 2), m/s².
    Acceleration(usize),
    /// aVR.
    VibrationResonance,
    /// aVΔF.
    VibrationDifferenceFrequency,
    /// aVD.
    VibrationDrive,
    /// aVP.
    VibrationPickoff,
    /// aVSR.
    VibrationStructuralResonance,
    /// aVOF.
    VibrationOperatingFrequency,
    /// aVBB.
    VibrationBroadband,
    /// Vp, V.
    SupplyVoltage,
}

impl Variable {
    /// A short name for messages and reports.
    pub fn name(self) -> &'static str {
        match self {
            Variable::Rate(0) => "ωIRA",
            Variable::Rate(1) => "ωXRA",
            Variable::Rate(_) => "ωYRA",
            Variable::DeltaTemperature => "ΔT",
            Variable::TemperatureGradient => "∇T",
            Variable::TemperatureRate => "Ṫ",
            Variable::Acceleration(0) => "a(IRA)",
            Variable::Acceleration(1) => "a(XRA)",
            Variable::Acceleration(_) => "a(YRA)",
            Variable::VibrationResonance => "aVR",
            Variable::VibrationDifferenceFrequency => "aVΔF",
            Variable::VibrationDrive => "aVD",
            Variable::VibrationPickoff => "aVP",
            Variable::VibrationStructuralResonance => "aVSR",
            Variable::VibrationOperatingFrequency => "aVOF",
            Variable::VibrationBroadband => "aVBB",
            Variable::SupplyVoltage => "Vp",
        }
    }

    fn set(self, x: &mut Inputs, v: f64) {
        match self {
            Variable::Rate(i) => x.omega[i.min(2)] = v,
            Variable::DeltaTemperature => x.delta_temperature = v,
            Variable::TemperatureGradient => x.temperature_gradient = v,
            Variable::TemperatureRate => x.temperature_rate = v,
            Variable::Acceleration(i) => x.acceleration[i.min(2)] = v,
            Variable::VibrationResonance => x.vibration.resonance = v,
            Variable::VibrationDifferenceFrequency => x.vibration.difference_frequency = v,
            Variable::VibrationDrive => x.vibration.drive = v,
            Variable::VibrationPickoff => x.vibration.pickoff = v,
            Variable::VibrationStructuralResonance => x.vibration.structural_resonance = v,
            Variable::VibrationOperatingFrequency => x.vibration.operating_frequency = v,
            Variable::VibrationBroadband => x.vibration.broadband = v,
            Variable::SupplyVoltage => x.supply_voltage = Some(v),
        }
    }
}

/// One stated range of an environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentRange {
    /// The input the range applies to.
    pub variable: Variable,
    /// Low end (SI).
    pub low: f64,
    /// High end (SI).
    pub high: f64,
}

/// The extreme output error over an environment and the corner that produces it.
#[derive(Clone, Debug, PartialEq)]
pub struct WorstCase {
    /// The indicated rate minus the true ωIRA at the worst corner (rad/s); its magnitude is the largest.
    pub error: f64,
    /// The value of each ranged variable at that corner, in the order the ranges were given.
    pub corner: Vec<(Variable, f64)>,
}

/// The largest |indicated rate − ωIRA| over the corners of `ranges`, the other inputs taken from
/// `base` (with `base.random_drift` as given, normally zero).
pub fn worst_case(
    coefficients: &Coefficients,
    base: &Inputs,
    ranges: &[EnvironmentRange],
) -> Result<WorstCase, ModelError> {
    if ranges.len() > MAX_RANGED_VARIABLES {
        return Err(ModelError::TooManyRanges {
            found: ranges.len(),
            max: MAX_RANGED_VARIABLES,
        });
    }
    let mut axes: Vec<(Variable, Vec<f64>)> = Vec::with_capacity(ranges.len());
    for r in ranges {
        if !(r.low.is_finite() && r.high.is_finite() && r.low <= r.high) {
            return Err(ModelError::BadRange {
                variable: r.variable.name(),
                low: r.low,
                high: r.high,
            });
        }
        let mut points = vec![r.low, r.high];
        if r.variable == Variable::Rate(0) {
            if r.low < 0.0 && r.high > 0.0 {
                points.push(0.0);
            }
            let ratio =
                -coefficients.scale_factor_error / (3.0 * coefficients.scale_factor_nonlinearity);
            if ratio.is_finite() && ratio > 0.0 {
                let w = ratio.sqrt();
                points.extend([-w, w].into_iter().filter(|v| (r.low..=r.high).contains(v)));
            }
        }
        points.sort_by(f64::total_cmp);
        points.dedup();
        axes.push((r.variable, points));
    }
    let corners: usize = axes.iter().map(|a| a.1.len()).product();
    let mut best: Option<WorstCase> = None;
    let mut x = base.clone();
    for index in 0..corners {
        let mut rest = index;
        let mut corner = Vec::with_capacity(axes.len());
        for (variable, points) in &axes {
            let v = points[rest % points.len()];
            rest /= points.len();
            variable.set(&mut x, v);
            corner.push((*variable, v));
        }
        let output = coefficients.output(&x)?;
        let error = coefficients.indicated_rate(output, &x)? - x.omega[0];
        if best.as_ref().is_none_or(|b| error.abs() > b.error.abs()) {
            best = Some(WorstCase { error, corner });
        }
    }
    // `corners` is at least 1 (the empty product), so `best` is always set.
    best.ok_or(ModelError::Missing {
        what: "a corner of the environment",
    })
}
