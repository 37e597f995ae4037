//! Errors of unit and quantity parsing. Each message is one sentence a specification writer
//! understands; the loader adds the location, the blank and its clause.

use std::error::Error;
use std::fmt;

use super::dimension::Dimension;

/// Why a unit text was rejected.
#[derive(Clone, Debug, PartialEq)]
pub enum UnitError {
    /// A unit name not in the table; `suggestion` is the closest accepted spelling when it is close.
    Unknown {
        found: String,
        suggestion: Option<String>,
    },
    /// The text is not a well-formed unit expression.
    Syntax { found: String, reason: String },
    /// The unit is well formed but of another dimension than the one expected.
    WrongDimension {
        found: String,
        found_dimension: Dimension,
        expected: Dimension,
    },
}

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UnitError::Unknown {
                found,
                suggestion: Some(s),
            } => write!(f, "unknown unit \"{found}\"; did you mean \"{s}\"?"),
            UnitError::Unknown {
                found,
                suggestion: None,
            } => write!(f, "unknown unit \"{found}\""),
            UnitError::Syntax { found, reason } => {
                write!(f, "\"{found}\" is not a valid unit: {reason}")
            }
            UnitError::WrongDimension {
                found,
                found_dimension,
                expected,
            } => write!(
                f,
                "the unit \"{found}\" {}, but {} is expected",
                measures(*found_dimension),
                a_unit_of(*expected)
            ),
        }
    }
}

impl Error for UnitError {}

/// Why a quantity, range, tolerance or statistic text was rejected.
#[derive(Clone, Debug, PartialEq)]
pub enum QuantityError {
    /// The unit part is wrong.
    Unit(UnitError),
    /// The number part is not a decimal number.
    NotANumber { found: String },
    /// The number is NaN or infinite (or overflows a double).
    NotFinite { found: String },
    /// The quantity is of another dimension than the one expected.
    WrongDimension {
        found: String,
        found_dimension: Dimension,
        expected: Dimension,
    },
    /// A relative tolerance (ppm, %) of an absolute temperature in degC.
    RelativeTemperatureTolerance { found: String },
    /// A number without a unit where a dimensioned quantity is expected.
    MissingUnit { found: String, expected: Dimension },
    /// A range whose low end is above its high end.
    Reversed { low: String, high: String },
    /// A tolerance with a negative half-width.
    NegativeTolerance { found: String },
    /// The text does not have the expected shape.
    Syntax {
        found: String,
        expected: &'static str,
    },
    /// A statistic qualifier that is not known; `suggestion` is the closest accepted spelling.
    UnknownStatistic {
        found: String,
        suggestion: Option<String>,
    },
}

impl fmt::Display for QuantityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QuantityError::Unit(e) => e.fmt(f),
            QuantityError::NotANumber { found } => {
                write!(
                    f,
                    "\"{found}\" is not a number (write a decimal like 490, -0.5 or 1e-3)"
                )
            }
            QuantityError::NotFinite { found } => {
                write!(f, "\"{found}\" is not a finite number")
            }
            QuantityError::WrongDimension {
                found,
                found_dimension,
                expected,
            } => write!(
                f,
                "\"{found}\" {}, but {} is expected",
                measures(*found_dimension),
                a_unit_of(*expected)
            ),
            QuantityError::MissingUnit { found, expected } => {
                write!(
                    f,
                    "\"{found}\" has no unit; {} is expected",
                    a_unit_of(*expected)
                )
            }
            QuantityError::RelativeTemperatureTolerance { found } => write!(
                f,
                "the tolerance {found} is relative, which has no meaning for a temperature on the Celsius \
                 scale; give it in degC or K"
            ),
            QuantityError::Reversed { low, high } => write!(
                f,
                "the range is reversed: its low end {low} is above its high end {high}"
            ),
            QuantityError::NegativeTolerance { found } => {
                write!(
                    f,
                    "the tolerance {found} is negative; give its size, the sign is implied"
                )
            }
            QuantityError::Syntax { found, expected } => {
                write!(f, "\"{found}\" is not {expected}")
            }
            QuantityError::UnknownStatistic {
                found,
                suggestion: Some(s),
            } => write!(f, "unknown statistic \"{found}\"; did you mean \"{s}\"?"),
            QuantityError::UnknownStatistic {
                found,
                suggestion: None,
            } => write!(f, "unknown statistic \"{found}\""),
        }
    }
}

/// "measures frequency", or "is a pure number" for the dimensionless.
fn measures(d: Dimension) -> String {
    if d == Dimension::DIMENSIONLESS {
        "is a pure number".to_string()
    } else {
        format!("measures {}", d.name())
    }
}

/// "a unit of angular rate", or "a pure number (ppm, %)" for the dimensionless.
fn a_unit_of(d: Dimension) -> String {
    if d == Dimension::DIMENSIONLESS {
        "a pure number (ppm, %)".to_string()
    } else {
        format!("a unit of {}", d.name())
    }
}

impl Error for QuantityError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            QuantityError::Unit(e) => Some(e),
            _ => None,
        }
    }
}

impl From<UnitError> for QuantityError {
    fn from(e: UnitError) -> Self {
        QuantityError::Unit(e)
    }
}
