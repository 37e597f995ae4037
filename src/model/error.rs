//! Errors of the model equation.

use std::fmt;

/// Why the model equation could not be evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A coefficient or input is NaN or infinite.
    NotFinite { what: &'static str, value: f64 },
    /// A quantity that must be positive (and finite) is not.
    NotPositive { what: &'static str, value: f64 },
    /// A noise coefficient is negative.
    Negative { what: &'static str, value: f64 },
    /// A needed value is missing.
    Missing { what: &'static str },
    /// An output type name is not one of the 8.3 forms.
    UnknownOutputType { found: String },
    /// `1 + εK` is zero or negative, so the output is undefined.
    ScaleFactorCollapsed { epsilon: f64 },
    /// The inverse did not converge (scale factor nonlinearity so large the output is not monotonic).
    InverseDiverged { output: f64 },
    /// A worst-case evaluation was asked for more ranged variables than it will enumerate corners of.
    TooManyRanges { found: usize, max: usize },
    /// A range's low end is above its high end, or is not finite.
    BadRange {
        variable: &'static str,
        low: f64,
        high: f64,
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::NotFinite { what, value } => {
                write!(f, "{what} must be a finite number, found {value}")
            }
            ModelError::NotPositive { what, value } => {
                write!(f, "{what} must be positive, found {value}")
            }
            ModelError::Negative { what, value } => {
                write!(f, "{what} must not be negative, found {value}")
            }
            ModelError::Missing { what } => write!(f, "{what} is required but was not given"),
            ModelError::UnknownOutputType { found } => write!(
                f,
                "unknown output type `{found}`; expected analog, digital, frequency, ratiometric, whole-angle, incremental-angle or rate"
            ),
            ModelError::ScaleFactorCollapsed { epsilon } => write!(
                f,
                "the scale factor error εK = {epsilon} makes 1 + εK zero or negative (8.3), so the output is undefined"
            ),
            ModelError::InverseDiverged { output } => write!(
                f,
                "no input rate gives the output {output}: the scale factor nonlinearity makes the model equation non-monotonic there"
            ),
            ModelError::TooManyRanges { found, max } => write!(
                f,
                "a worst case over {found} ranged variables would enumerate 2^{found} corners; at most {max} are allowed"
            ),
            ModelError::BadRange {
                variable,
                low,
                high,
            } => write!(
                f,
                "the range of {variable} must be finite with low ≤ high, found {low} .. {high}"
            ),
        }
    }
}

impl std::error::Error for ModelError {}
