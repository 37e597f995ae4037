//! 12.9.4 Scale factor test series results: the least-squares scale factor after zero-rate correction
//! (12.9.4.1), the linearity error as the residuals of that fit (12.9.4.2.1) and the asymmetry of
//! positive and negative inputs (12.9.4.2.2), from the measurements of 12.9.3.1.

use std::fmt;

use super::compensated::mean;
use super::line::fit_line;

/// One measurement of 12.9.3.1: the table input rate (rad/s) and the mean gyro output over it (output
/// units: V, LSB, Hz, or rad/s for an indicated rate).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateMeasurement {
    pub input_rate: f64,
    pub output: f64,
}

/// The asymmetry at one input-rate magnitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Asymmetry {
    /// |Ω|, rad/s.
    pub rate: f64,
    /// (|S+| − |S−|) / ((|S+| + |S−|)/2), dimensionless.
    pub asymmetry: f64,
}

/// The results of 12.9.4.1, 12.9.4.2.1 and 12.9.4.2.2.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaleFactorResult {
    /// S: the slope of the least-squares line of zero-rate-corrected output against input (output per
    /// rad/s).
    pub scale_factor: f64,
    /// The intercept of that line (output units; near zero after the correction).
    pub intercept: f64,
    /// The mean output of the zero-rate measurements (earth rate and bias), output units.
    pub zero_rate_output: f64,
    /// The zero-rate output as an equivalent input rate, rad/s.
    pub bias: f64,
    /// Input rates of the points of the fit, rad/s, in input order.
    pub rates: Vec<f64>,
    /// 12.9.4.2.1 linearity error at each fitted point: its deviation from the line as an input rate,
    /// rad/s.
    pub residuals: Vec<f64>,
    /// The residual of largest magnitude, rad/s.
    pub max_linearity_error: f64,
    /// That residual relative to the largest input rate magnitude (full scale), dimensionless.
    pub max_linearity_error_of_full_scale: f64,
    /// 12.9.4.2.2 asymmetry at each rate measured in both directions, increasing |Ω|.
    pub asymmetry: Vec<Asymmetry>,
}

impl ScaleFactorResult {
    /// The asymmetry of largest magnitude (with its sign), if any rate was measured both ways.
    pub fn max_asymmetry(&self) -> Option<f64> {
        self.asymmetry
            .iter()
            .map(|a| a.asymmetry)
            .max_by(|a, b| a.abs().total_cmp(&b.abs()))
    }
}

/// Why the scale factor could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ScaleFactorError {
    /// No measurement at zero table rate (12.9.3.1 requires one to remove earth rate and drift).
    NoZeroRate,
    /// Fewer than two distinct non-zero input rates.
    TooFewRates { distinct: usize },
    /// A measurement is not finite.
    NonFinite { index: usize },
    /// The fitted slope is zero: the output does not follow the input.
    ZeroSlope,
}

impl fmt::Display for ScaleFactorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScaleFactorError::NoZeroRate => write!(
                f,
                "no measurement at zero table rate: 12.9.4.1 corrects the data with one"
            ),
            ScaleFactorError::TooFewRates { distinct } => write!(
                f,
                "{distinct} distinct non-zero input rate(s): a least-squares scale factor needs at least 2"
            ),
            ScaleFactorError::NonFinite { index } => {
                write!(f, "measurement {index} is not a finite number")
            }
            ScaleFactorError::ZeroSlope => {
                write!(
                    f,
                    "the fitted scale factor is zero: the output does not follow the input rate"
                )
            }
        }
    }
}

impl std::error::Error for ScaleFactorError {}

/// 12.9.4.1 / 12.9.4.2.1 / 12.9.4.2.2 from measurements; zero-rate measurements correct the others and
/// are not points of the fit.
pub fn scale_factor(points: &[RateMeasurement]) -> Result<ScaleFactorResult, ScaleFactorError> {
    if let Some(index) = points
        .iter()
        .position(|p| !(p.input_rate.is_finite() && p.output.is_finite()))
    {
        return Err(ScaleFactorError::NonFinite { index });
    }
    let zero: Vec<f64> = points
        .iter()
        .filter(|p| p.input_rate == 0.0)
        .map(|p| p.output)
        .collect();
    if zero.is_empty() {
        return Err(ScaleFactorError::NoZeroRate);
    }
    let zero_rate_output = mean(&zero);
    let fitted: Vec<&RateMeasurement> = points.iter().filter(|p| p.input_rate != 0.0).collect();
    let rates: Vec<f64> = fitted.iter().map(|p| p.input_rate).collect();
    let corrected: Vec<f64> = fitted.iter().map(|p| p.output - zero_rate_output).collect();
    let mut distinct = rates.clone();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    if distinct.len() < 2 {
        return Err(ScaleFactorError::TooFewRates {
            distinct: distinct.len(),
        });
    }
    let line = fit_line(&rates, &corrected).ok_or(ScaleFactorError::TooFewRates {
        distinct: distinct.len(),
    })?;
    let s = line.slope;
    if s == 0.0 || !s.is_finite() {
        return Err(ScaleFactorError::ZeroSlope);
    }
    let residuals: Vec<f64> = rates
        .iter()
        .zip(&corrected)
        .map(|(&x, &y)| (y - s.mul_add(x, line.intercept)) / s)
        .collect();
    let max_linearity_error = residuals
        .iter()
        .copied()
        .max_by(|a, b| a.abs().total_cmp(&b.abs()))
        .unwrap_or(0.0);
    let full_scale = rates.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    let asymmetry = asymmetries(&rates, &corrected);
    Ok(ScaleFactorResult {
        scale_factor: s,
        intercept: line.intercept,
        zero_rate_output,
        bias: zero_rate_output / s,
        rates,
        residuals,
        max_linearity_error,
        max_linearity_error_of_full_scale: max_linearity_error / full_scale,
        asymmetry,
    })
}

/// 12.9.4.2.2 at each |Ω| measured in both directions: S± is the mean corrected output at ±Ω over ±Ω.
fn asymmetries(rates: &[f64], corrected: &[f64]) -> Vec<Asymmetry> {
    let mut magnitudes: Vec<f64> = rates.iter().filter(|r| **r > 0.0).copied().collect();
    magnitudes.sort_by(f64::total_cmp);
    magnitudes.dedup();
    let mean_at = |rate: f64| {
        let ys: Vec<f64> = rates
            .iter()
            .zip(corrected)
            .filter(|(r, _)| **r == rate)
            .map(|(_, y)| *y)
            .collect();
        (!ys.is_empty()).then(|| mean(&ys))
    };
    magnitudes
        .into_iter()
        .filter_map(|w| {
            let sp = (mean_at(w)? / w).abs();
            let sn = (mean_at(-w)? / -w).abs();
            Some(Asymmetry {
                rate: w,
                asymmetry: (sp - sn) / ((sp + sn) / 2.0),
            })
        })
        .collect()
}
