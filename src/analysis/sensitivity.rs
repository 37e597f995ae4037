//! Repeatability, stability and sensitivities of repeated results: 12.9.4.2.3 / 12.9.4.2.4 (scale
//! factor repeatability and stability), 12.11.4.2 (bias repeatability), 12.9.4.3.1 / 12.9.4.3.2 (scale
//! factor temperature and acceleration sensitivity), 12.11.4.3.1 (bias temperature sensitivity) and
//! 12.11.4.3.2 (temperature ramp drift rate).

use std::fmt;

use super::compensated::{CompensatedSum, mean};
use super::line::fit_line;

/// The spread of repeated results.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    pub mean: f64,
    /// Sample standard deviation (n − 1), the 1σ repeatability.
    pub std_dev: f64,
    /// Largest minus smallest, the maximum spread (stability).
    pub max_spread: f64,
}

/// Why a sensitivity could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum SensitivityError {
    /// Fewer results than the computation needs.
    TooFewResults { found: usize, minimum: usize },
    /// The condition (temperature, acceleration, ramp rate) does not vary or is zero.
    NoConditionRange,
    /// A value is not finite.
    NonFinite { index: usize },
}

impl fmt::Display for SensitivityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SensitivityError::TooFewResults { found, minimum } => {
                write!(f, "{found} result(s) given; this needs at least {minimum}")
            }
            SensitivityError::NoConditionRange => {
                write!(
                    f,
                    "the test condition does not vary, so no sensitivity follows"
                )
            }
            SensitivityError::NonFinite { index } => {
                write!(f, "value {index} is not a finite number")
            }
        }
    }
}

impl std::error::Error for SensitivityError {}

fn check(values: &[f64], minimum: usize) -> Result<(), SensitivityError> {
    if values.len() < minimum {
        return Err(SensitivityError::TooFewResults {
            found: values.len(),
            minimum,
        });
    }
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SensitivityError::NonFinite { index }),
        None => Ok(()),
    }
}

fn range(values: &[f64]) -> f64 {
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}

/// 12.9.4.2.3, 12.9.4.2.4, 12.11.4.2 the spread of repeated results (at least two).
pub fn spread(values: &[f64]) -> Result<Spread, SensitivityError> {
    check(values, 2)?;
    let m = mean(values);
    let mut ss = CompensatedSum::default();
    for v in values {
        ss.add_product(v - m, v - m);
    }
    Ok(Spread {
        mean: m,
        std_dev: (ss.value() / (values.len() - 1) as f64).sqrt(),
        max_spread: range(values),
    })
}

/// 12.9.4.3.1 / 12.9.4.3.2 the largest change of a result over the condition range divided by that
/// range (e.g. scale factor per °C or per m/s²).
pub fn max_change_sensitivity(condition: &[f64], result: &[f64]) -> Result<f64, SensitivityError> {
    check(condition, 2)?;
    check(result, condition.len())?;
    let span = range(condition);
    if span.is_nan() || span <= 0.0 {
        return Err(SensitivityError::NoConditionRange);
    }
    Ok(range(&result[..condition.len()]) / span)
}

/// 12.11.4.3.1 the slope of the least-squares line of bias against temperature.
pub fn least_squares_sensitivity(
    condition: &[f64],
    result: &[f64],
) -> Result<f64, SensitivityError> {
    check(condition, 2)?;
    check(result, condition.len())?;
    fit_line(condition, &result[..condition.len()])
        .map(|l| l.slope)
        .ok_or(SensitivityError::NoConditionRange)
}

/// 12.11.4.3.2 the largest change of bias during a temperature ramp divided by the ramp rate
/// (e.g. (rad/s) per (K/s)).
pub fn ramp_drift_rate(bias: &[f64], ramp_rate: f64) -> Result<f64, SensitivityError> {
    check(bias, 2)?;
    if !(ramp_rate.is_finite() && ramp_rate != 0.0) {
        return Err(SensitivityError::NoConditionRange);
    }
    Ok(range(bias) / ramp_rate.abs())
}
