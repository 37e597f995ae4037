//! The gyro simulator: scenes (the stimulus of one Part II test), the random drift processes of 8.3,
//! and a run that evaluates the model equation at every sample.
//!
//! A simulation models only what its scene excites: a coefficient enters the run when it is given
//! (non-zero) and the scene's stimulus makes its term non-zero somewhere; [`Simulation::modeled`]
//! reports the terms that were modeled.

mod bandwidth;
mod error;
pub mod flicker;
pub mod markov_flicker;
mod noise;
pub mod rng;
mod scene;
mod simulator;

pub use error::SimError;
pub use noise::{FlickerDesign, RandomDrift};
pub use scene::{
    Conditions, EARTH_RATE, Orientation, RateRun, STANDARD_GRAVITY, Scene, Segment, Stimulus,
    TableMotion, TemperatureCourse, TemperatureLeg,
};
pub use simulator::{FlickerMethod, Quantization, RunError, Sample, Simulation};
