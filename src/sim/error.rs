//! Errors of the simulator.

use std::fmt;

use crate::model::ModelError;

/// Why a simulation could not be built or run.
#[derive(Debug)]
pub enum SimError {
    /// The model equation rejected the coefficients or an input.
    Model(ModelError),
    /// A scene or simulation parameter is out of range.
    Invalid { what: &'static str },
    /// An orientation name is not known.
    UnknownOrientation { found: String },
    /// The sample rate is not positive and finite.
    SampleRate { found: f64 },
    /// The record would have no samples.
    Empty,
    /// Rounding of the output word was asked for an output type that has no word.
    NoOutputWord { output: &'static str },
    /// The FFT of the flicker generator failed (a length mismatch; not expected).
    Fft,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Model(e) => e.fmt(f),
            SimError::Invalid { what } => f.write_str(what),
            SimError::UnknownOrientation { found } => write!(
                f,
                "unknown orientation `{found}`; expected ira-up, ira-down, ira-north, ira-south, ira-east, ira-west, ira-polar, xra-up or yra-up"
            ),
            SimError::SampleRate { found } => {
                write!(f, "the sample rate must be positive, found {found} Hz")
            }
            SimError::Empty => {
                f.write_str("the record has no samples: round(duration × sample rate) is 0")
            }
            SimError::NoOutputWord { output } => write!(
                f,
                "an {output} output has no digital word to round; rounding applies to digital and whole-angle outputs"
            ),
            SimError::Fft => {
                f.write_str("internal error: the flicker FFT was given buffers of the wrong length")
            }
        }
    }
}

impl std::error::Error for SimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SimError::Model(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ModelError> for SimError {
    fn from(e: ModelError) -> SimError {
        SimError::Model(e)
    }
}
