//! The 5.3.2 scale factor tolerance on the bench: the nominal scale factor's tolerance through the
//! 12.9.3.1 series of [`super::scale_factor`], reduced by the least-squares slope of 12.9.4.1.
//!
//! The device: εK0 = f × the tolerance (its upper half-width relative to the nominal, as
//! [`crate::device`] takes a ± tolerance); gyro noise, bias, asymmetry and the other stated terms
//! at their limits. The asymmetry is kept: a table that turns as far each way enters the slope with
//! it only to second order, a one-sided one to first, and either is what the stated procedure sees.
//! The linearity error stays at its nominal zero. Part I gives it no shape, and its shape alone
//! decides how much of it the least-squares line takes into the slope (an odd deviation, such as the
//! cubic output error of a quadratic εK, moves the slope by a fraction of the residuals; an even one
//! does not move it at all), so any chosen shape would be the bench's result and not the
//! document's. The nominal device is also the one whose scale factor 5.3.2 states: 8.3's straight
//! line through S0(1 + εK0).
//!
//! The estimate: the indicated rate is the output times the nominal S0, so the fitted slope s of
//! indicated against table rate is S0/K̂ for the device's rate per output K̂, and
//! K̂/S0 − 1 = 1/s − 1. A positive deviation is compared with the upper half-width, a negative one
//! with the lower, scaled onto the upper so that the bench's one verdict (estimate ≤ limit) is the
//! tolerance's.

use super::scale_factor::{SeriesTrial, describe, setup};
use super::{Bench, BenchError, Candidate, Trial, not_simulated};
use crate::analysis::scale_factor::ScaleFactorResult;
use crate::check::consistency::read::values;
use crate::quantity::Tolerance;
use crate::spec::{BlankValue, Spec};

const PROCEDURE: &str = "12.9";
const REQUIREMENT: &str = "5.3.2";
const FAMILY: u64 = 4;

/// The estimate in the tolerance's upper half-width (SI of the limit as written: a fraction for ppm
/// or %, the scale factor's unit for an absolute tolerance).
#[derive(Clone, Copy, Debug)]
struct Verdict {
    /// |S0| (SI).
    nominal: f64,
    /// The upper and lower half-widths, absolute (SI of the scale factor).
    upper: f64,
    lower: f64,
    /// The limit's SI per absolute SI of the scale factor (1/|S0| for a relative tolerance).
    to_limit: f64,
}

impl Verdict {
    fn new(t: &Tolerance) -> Verdict {
        let upper = t.plus_si();
        Verdict {
            nominal: t.nominal.si_difference().abs(),
            upper,
            lower: t.minus_si(),
            to_limit: t.plus.si_difference() / upper,
        }
    }

    /// 12.9.4.1: K̂/S0 − 1 = 1/s − 1, as the limit compares it.
    fn read(&self, result: &ScaleFactorResult) -> f64 {
        let deviation = (1.0 / result.scale_factor - 1.0) * self.nominal;
        if deviation >= 0.0 {
            deviation * self.to_limit
        } else if self.lower > 0.0 {
            -deviation * self.upper / self.lower * self.to_limit
        } else {
            f64::INFINITY
        }
    }
}

/// The 5.3.2 bench of `spec`: the first stated scale factor's tolerance, when the document states
/// the 12.9.3.1 rate table.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some(table) = values(spec, "12.9.3.1", "nominal input rate").next() else {
        return Vec::new();
    };
    let Some((filled, tolerance)) =
        values(spec, REQUIREMENT, "scale factor").find_map(|f| match &f.value {
            BlankValue::Tolerance(t) => Some((f, t)),
            _ => None,
        })
    else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let verdict = Verdict::new(tolerance);
    if !(verdict.upper > 0.0 && verdict.nominal > 0.0 && verdict.to_limit.is_finite()) {
        return not(format!(
            "{}: the tolerance has no positive upper half-width about a non-zero nominal",
            filled.path
        ));
    }
    let (rows, series, base) = match setup(spec) {
        Ok(s) => s,
        Err(e) => return not(e.to_string()),
    };
    let model = format!(
        "εK0 = f × the tolerance, gyro noise, bias, asymmetry and the other stated terms at their limits, linearity at nominal; {}",
        describe(&rows)
    );
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.2", "12.9.3.1", "12.9.4.1"],
        symbol: "εK0",
        family: FAMILY,
        filled,
        limit: &tolerance.plus,
        related: vec![(table, "12.9.3.1 rate table")],
        model,
        prepare: Box::new(move |f| {
            let mut c = base.clone();
            c.scale_factor_error = f * base.scale_factor_error;
            Ok(Box::new(SeriesTrial {
                simulation: series.simulation(&c)?,
                series: series.clone(),
                read: move |r: &ScaleFactorResult| Ok::<f64, BenchError>(verdict.read(r)),
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::simulate::{FRACTIONS, NOISE_FREE};
    use crate::quantity::{EARTH_RATE, Tolerance};

    #[test]
    fn the_noise_free_device_reports_its_scale_factor_error() {
        let spec = crate::spec::load("t.yaml", NOISE_FREE.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        let limit = bench.limit.si_difference();
        // 8.3 with εK0 alone among the scale factor terms (this document states no asymmetry or
        // sensitivity): the indicated rate is I/(1 + εK0) at every rate, the zero-rate mean removes
        // the earth rate exactly, and the fitted slope is 1/(1 + εK0). What remains is the
        // misalignment's share of the horizontal earth rate, which turns with the table and does
        // not cancel within a measurement that is not whole turns: at most Θ·Ωe on a point of
        // at least 10 deg/s, i.e. a relative slope error below Θ·Ωe/(10 deg/s) = 4e-7.
        let bound = 1e-3 * EARTH_RATE / 10f64.to_radians();
        for f in FRACTIONS {
            let trial = (bench.prepare)(f).unwrap();
            let estimate = trial.estimate(0, 0).unwrap();
            assert!(
                (estimate - f * limit).abs() <= bound,
                "f = {f}: {estimate} against {}",
                f * limit
            );
        }
    }

    #[test]
    fn a_negative_deviation_is_weighed_against_the_lower_half_width() {
        let result = |s: f64| ScaleFactorResult {
            scale_factor: s,
            intercept: 0.0,
            zero_rate_output: 0.0,
            bias: 0.0,
            rates: Vec::new(),
            residuals: Vec::new(),
            max_linearity_error: 0.0,
            max_linearity_error_of_full_scale: 0.0,
            asymmetry: Vec::new(),
        };
        // +200/−100 ppm: a device 50 ppm low is half-way to its lower bound, so it reads 100 ppm
        // against the upper limit of 200; one 100 ppm high reads 100.
        let v = Verdict::new(&Tolerance::parse("10 (deg/s)/V +200/-100 ppm").unwrap());
        let low = v.read(&result(1.0 / (1.0 - 50e-6)));
        let high = v.read(&result(1.0 / (1.0 + 100e-6)));
        assert!((low - 100e-6).abs() < 1e-12, "{low}");
        assert!((high - 100e-6).abs() < 1e-12, "{high}");
        // An absolute tolerance is read in the scale factor's SI unit.
        let v = Verdict::new(&Tolerance::parse("10 (deg/s)/V ± 0.01 (deg/s)/V").unwrap());
        let read = v.read(&result(1.0 / (1.0 + 500e-6)));
        let expected = 500e-6 * 10f64.to_radians();
        assert!((read / expected - 1.0).abs() < 1e-9, "{read} vs {expected}");
    }
}
