//! `consistency/…`: Part I against itself. Each rule reads the stated limits and the stated
//! environment and reports where they contradict each other.

mod budget;
mod nesting;
mod noise;
mod output;
pub(in crate::check) mod read;
mod restated;

use crate::diagnostic::Diagnostic;
use crate::spec::Spec;

/// Every consistency finding of a specification.
pub fn check(spec: &Spec) -> Vec<Diagnostic> {
    let rules: [fn(&Spec) -> Vec<Diagnostic>; 15] = [
        budget::scale_factor,
        budget::bias,
        nesting::reference_temperature,
        nesting::linearity,
        nesting::angle_storage,
        nesting::activation_time,
        nesting::environments,
        nesting::test_temperatures,
        output::data_rate,
        output::analog_swing,
        output::digital_word,
        output::pulse_rate,
        noise::quantization,
        noise::random_drift,
        restated::check,
    ];
    rules.iter().flat_map(|rule| rule(spec)).collect()
}
