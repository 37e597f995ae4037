//! 8.3 Model equation: the relationship between the input rotation rate and the output of a
//! single-axis CVG, for every output type of 8.3, forward ([`Coefficients::evaluate`]) and inverse
//! ([`Coefficients::rate_estimate`]), and the worst case over an environment's stated ranges
//! ([`worst_case`]).
//!
//! Everything here is SI: rates in rad/s, angles in rad, temperatures in K (differences), accelerations
//! in m/s², vibration levels in (m/s²)²/Hz, scale factor errors as plain fractions (1 ppm = 1e-6).
//! Conversion from the writer's units is the job of the `quantity` module at the edge.

mod coefficients;
mod equation;
mod error;
mod inputs;
pub mod text;
mod worst_case;

pub use coefficients::{
    AngleHarmonic, Bandwidth, Coefficients, Markov, NoiseCoefficients, OutputType, TurnOnTransient,
    VibrationSensitivities,
};
pub use equation::{Contribution, Evaluation, OperatingPoint, Term};
pub use error::ModelError;
pub use inputs::{BroadbandScaling, Inputs, VibrationLevels};
pub use worst_case::{EnvironmentRange, MAX_RANGED_VARIABLES, Variable, WorstCase, worst_case};
