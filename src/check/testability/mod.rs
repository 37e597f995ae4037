//! `testability/…`: each Part II procedure, as the writer parameterized it, against the Part I limit it
//! verifies. The common measure is the resolution factor r of the virtual test bench: the
//! smallest r such that a device at limit/r passes and a device at limit·r fails, each with
//! probability at least 95 %. r > 2 is an error, 1.25 < r ≤ 2 a warning.

mod alignment;
mod drift;
mod linearity;
mod reliability;
mod scale_factor;
mod transfer;
mod turn_on;

use crate::diagnostic::Diagnostic;
use crate::quantity::format_sig;
use crate::spec::Spec;

/// Above this resolution factor the procedure cannot tell half the limit from twice it: an error.
pub const ERROR_FACTOR: f64 = 2.0;
/// Above this resolution factor the procedure resolves the limit only coarsely: a warning.
pub const WARNING_FACTOR: f64 = 1.25;

/// Every testability finding of a specification.
pub fn check(spec: &Spec) -> Vec<Diagnostic> {
    let rules: [fn(&Spec) -> Vec<Diagnostic>; 15] = [
        drift::earth_rate,
        drift::bias_wander,
        drift::record_length,
        drift::sample_rate,
        alignment::fixture,
        reliability::demonstration,
        scale_factor::rate_limits,
        scale_factor::temperature_span,
        scale_factor::tilt_acceleration,
        scale_factor::table,
        scale_factor::measurement_noise,
        linearity::asymmetry_residual,
        transfer::frequencies,
        turn_on::table_rate,
        turn_on::tolerance,
    ];
    rules.iter().flat_map(|rule| rule(spec)).collect()
}

/// The resolution factor of a measurement with a systematic error of at most `error` on a value with
/// limit `limit`: a device at limit/r passes for certain when limit/r + error ≤ limit, one at limit·r
/// fails when limit·r − error > limit; the first is the binding one, r = limit/(limit − error).
pub fn systematic_resolution(error: f64, limit: f64) -> f64 {
    if error >= limit {
        f64::INFINITY
    } else {
        limit / (limit - error)
    }
}

/// The finding for a resolution factor, if it is above the warning factor.
pub fn judge(code: &'static str, r: f64, message: String) -> Option<Diagnostic> {
    let text = |r: f64| {
        if r.is_finite() {
            format_sig(r, 3)
        } else {
            "unbounded".to_owned()
        }
    };
    if r > ERROR_FACTOR {
        Some(Diagnostic::error(
            code,
            format!(
                "{message}: resolution factor r = {} > {ERROR_FACTOR} (the test cannot tell half the limit from twice it)",
                text(r)
            ),
        ))
    } else if r > WARNING_FACTOR {
        Some(Diagnostic::warning(
            code,
            format!(
                "{message}: resolution factor r = {} > {WARNING_FACTOR}",
                text(r)
            ),
        ))
    } else {
        None
    }
}
