//! The 5.3.1 input rate limits on the bench through 12.10: the 12.9.3.1 series of
//! [`super::scale_factor`] with the input rate limits among its rates (12.10.3), reduced by the
//! least-squares fit of 12.9.4.1 and its residuals (12.9.4.2.1) with the limit points included, and
//! judged against the linearity limits of 5.3.2.1.1 (12.10.4).
//!
//! The device: its output stops following the input beyond its true input rate limits, modeled as
//! saturation: the indicated rate is clipped at the device's limits. A closed-loop gyro runs out of
//! rebalance authority, an open-loop one out of pickoff or demodulator range, a digital output out
//! of its word: in each the output holds at its largest value while the input goes on. Every other
//! stated term is at its limit except the linearity error, which is the verdict's own quantity and is
//! held at its nominal zero (a device at the linearity limit passes 12.10.4 half the time whatever its
//! rate limits). The saturation level is the limit itself; the scale factor error moves the real
//! level by εK0 × the limit, far inside the margin of at least 20 % that separates each simulated
//! device's limit from the stated one.
//!
//! The fraction: the bench's verdict is "pass at f < 1, fail at f > 1", and a rate limit is a
//! capability, which a device has too little of when its true limit is below the stated one. So the
//! device at fraction f saturates at the stated limits divided by f: at f = 2 it stops following at
//! half the stated limit and must fail; at f = 0.5 it follows to twice the stated limit. The
//! simulated fractions are symmetric under inversion, so the simulated devices' true limits are
//! 2, 1.25, 0.8 and 0.5 × the stated limits.
//!
//! The verdict: 12.10.4 judges the linearity error of the fit against 5.3.2.1.1, here the limit of
//! full scale where the document states one, and the limit of output only where it states nothing
//! else. What the limit points add to the series shows at full scale, and a limit of output is
//! decided at the slowest rates of the tabulation, by their noise and by the asymmetry's even
//! residual there: failing it is the 5.3.2.1.1 requirement's finding, not the rate limits'. The
//! trial reports the stated positive limit times the linearity error over its limit, which is at
//! most the stated limit exactly when the verdict passes.
//!
//! Reduction: as in [`super::scale_factor`], only measurement means enter the fit, so the record is
//! sampled a few times per revolution. Clipping acts on samples, and it changes their mean only for a
//! sample whose noise reaches the margin between the table rate and the device's limit (at least
//! 0.2 × the limit at every simulated fraction); a document whose gyro noise at the bench's sample
//! interval comes within five standard deviations of it is listed, not run.

use std::sync::Arc;

use super::scale_factor::{Row, Series, describe};
use super::{Bench, BenchError, Candidate, FRACTIONS, MAX_TRIAL_SAMPLES, Trial, not_simulated};
use crate::analysis::scale_factor::{RateMeasurement, ScaleFactorResult, scale_factor};
use crate::check::consistency::read::{quantity, values};
use crate::device::{Device, SceneParameters};
use crate::model::NoiseCoefficients;
use crate::quantity::{Quantity, format_sig};
use crate::sim::Simulation;
use crate::spec::{Filled, Spec};

const PROCEDURE: &str = "12.10";
const REQUIREMENT: &str = "5.3.1";
const FAMILY: u64 = 16;

/// Two rates are the same table point when they differ by less than this relative amount (unit
/// conversion round-off only).
const SAME_RATE: f64 = 1e-9;

/// How many standard deviations of a sample's noise must fit in the [`margin`].
const NOISE_SIGMAS: f64 = 5.0;

/// The smallest distance between a simulated device's limit and the stated one, relative to the
/// stated one: min |1/f − 1| over the fractions (0.2, at f = 1.25).
fn margin() -> f64 {
    FRACTIONS
        .iter()
        .map(|f| (1.0 / f - 1.0).abs())
        .fold(f64::INFINITY, f64::min)
}

/// The rate noise of one sample of interval `tau` (s), as the Allan deviation of the white terms
/// at τ = `tau`, √(N²/τ + 3Q²/τ²) (12.11.4.1.2 b): the terms that dominate at the shortest τ,
/// of the order of a sample's own deviation.
fn sample_noise(noise: &NoiseCoefficients, tau: f64) -> f64 {
    (noise.n.powi(2) / tau + 3.0 * (noise.q / tau).powi(2)).sqrt()
}

/// The outermost stated input rate limits (5.3.1: one positive and one negative blank per range).
/// A document that states one direction only states it for both.
struct RateLimits<'a> {
    /// The largest positive limit's blank and value (the negative one's when no positive is stated).
    positive: (&'a Filled, &'a Quantity),
    /// The negative limit of largest magnitude, when stated besides a positive one.
    negative: Option<(&'a Filled, &'a Quantity)>,
}

impl<'a> RateLimits<'a> {
    fn of(spec: &'a Spec) -> Option<RateLimits<'a>> {
        let outermost = |blank: &'static str| {
            values(spec, REQUIREMENT, blank)
                .filter_map(|f| f.value.as_quantity().map(|q| (f, q)))
                .filter(|(_, q)| q.si_difference().is_finite() && q.si_difference() != 0.0)
                .max_by(|a, b| {
                    a.1.si_difference()
                        .abs()
                        .total_cmp(&b.1.si_difference().abs())
                })
        };
        match (outermost("positive limit"), outermost("negative limit")) {
            (Some(positive), negative) => Some(RateLimits { positive, negative }),
            (None, Some(negative)) => Some(RateLimits {
                positive: negative,
                negative: None,
            }),
            (None, None) => None,
        }
    }

    /// The magnitude of the positive limit (rad/s).
    fn positive(&self) -> f64 {
        self.positive.1.si_difference().abs()
    }

    /// The magnitude of the negative limit (rad/s).
    fn negative(&self) -> f64 {
        self.negative
            .map_or_else(|| self.positive(), |(_, q)| q.si_difference().abs())
    }
}

/// 12.10.3: the 12.9.3.1 rows with a point at each input rate limit the tabulation does not
/// already measure, appended after the stated rows. An added point is measured like the fastest
/// stated row of its direction (the fastest of all when none is): as many measurements, each as
/// long. Returns the rows and the added rates.
fn with_limit_points(stated: &[Row], limits: [f64; 2]) -> (Vec<Row>, Vec<f64>) {
    let mut rows = stated.to_vec();
    let mut added = Vec::new();
    for limit in limits {
        if stated
            .iter()
            .any(|r| (r.rate - limit).abs() <= SAME_RATE * limit.abs())
        {
            continue;
        }
        let fastest = |rows: &mut dyn Iterator<Item = &Row>| {
            rows.max_by(|a, b| a.rate.abs().total_cmp(&b.rate.abs()))
                .copied()
        };
        let like = fastest(&mut stated.iter().filter(|r| r.rate.signum() == limit.signum()))
            .or_else(|| fastest(&mut stated.iter()));
        if let Some(like) = like {
            rows.push(Row {
                rate: limit,
                revolutions: like.revolutions * limit.abs() / like.rate.abs(),
                measurements: like.measurements,
            });
            added.push(limit);
        }
    }
    (rows, added)
}

/// The 5.3.2.1.1 limit the 12.10.4 verdict applies (a fraction).
#[derive(Clone, Copy, Debug)]
enum Verdict {
    /// The largest residual relative to full scale.
    OfFullScale(f64),
    /// The largest residual relative to its point's input rate.
    OfOutput(f64),
}

impl Verdict {
    /// 12.9.4.2.1 against 5.3.2.1.1: the linearity error over its limit.
    fn ratio(self, result: &ScaleFactorResult) -> f64 {
        match self {
            Verdict::OfFullScale(limit) => result.max_linearity_error_of_full_scale.abs() / limit,
            Verdict::OfOutput(limit) => {
                result
                    .rates
                    .iter()
                    .zip(&result.residuals)
                    .map(|(rate, residual)| (residual / rate).abs())
                    .fold(0.0, f64::max)
                    / limit
            }
        }
    }
}

/// One trial: the series run once, its indicated rate clipped at the device's limits.
struct SaturationTrial {
    simulation: Arc<Simulation>,
    /// The device's positive and negative limits (rad/s, magnitudes).
    positive: f64,
    negative: f64,
    verdict: Verdict,
    /// The stated positive limit (rad/s): the scale of the estimate.
    stated: f64,
}

impl SaturationTrial {
    /// 12.10.3 through 12.9.4: the mean clipped indicated rate of each measurement against its table
    /// rate.
    fn measure(&self, seed: u64, id: u64) -> Result<ScaleFactorResult, BenchError> {
        // Per segment: sum of the clipped indicated rate, samples, table rate.
        let mut sums: Vec<(f64, usize, f64)> = Vec::new();
        self.simulation.run(seed, id, 4096, |chunk| {
            for s in chunk {
                let segment = s.segment as usize;
                if sums.len() <= segment {
                    sums.resize(segment + 1, (0.0, 0, s.table_rate));
                }
                let sum = &mut sums[segment];
                sum.0 += s.rate.clamp(-self.negative, self.positive);
                sum.1 += 1;
                sum.2 = s.table_rate;
            }
            Ok::<(), std::convert::Infallible>(())
        })?;
        let points: Vec<RateMeasurement> = sums
            .iter()
            .filter(|(_, n, _)| *n > 0)
            .map(|&(s, n, input_rate)| RateMeasurement {
                input_rate,
                output: s / n as f64,
            })
            .collect();
        Ok(scale_factor(&points)?)
    }
}

impl Trial for SaturationTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        Ok(self.stated * self.verdict.ratio(&self.measure(seed, id)?))
    }
}

/// The 12.10 bench of `spec`, when 5.3.1 states an input rate limit.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some(limits) = RateLimits::of(spec) else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let Some(table) = values(spec, "12.9.3.1", "nominal input rate").next() else {
        return not(
            "12.10.3 runs the 12.9.3.1 tabulation, and the document states none".to_owned(),
        );
    };
    let linearity = |blank: &'static str| {
        quantity(spec, "5.3.2.1.1", blank).filter(|(_, q)| q.si_difference() > 0.0)
    };
    // Of full scale where stated: see the module doc for why not of output as well.
    let (linearity, verdict, judged) = match (
        linearity("linearity error of full scale"),
        linearity("linearity error of output"),
    ) {
        (Some((f, q)), _) => (f, Verdict::OfFullScale(q.si_difference()), "of full scale"),
        (None, Some((f, q))) => (f, Verdict::OfOutput(q.si_difference()), "of output"),
        (None, None) => {
            return not(
                "12.10.4 judges the linearity error against 5.3.2.1.1, which states no linearity limit"
                    .to_owned(),
            );
        }
    };
    let stated = match super::scale_factor::rows(spec) {
        Ok(rows) => rows,
        Err(e) => return not(e.to_string()),
    };
    let (positive, negative) = (limits.positive(), limits.negative());
    let (rows, added) = with_limit_points(&stated, [positive, -negative]);
    let unit = &limits.positive.1.unit;
    let in_unit = |si: f64| format!("{} {unit}", format_sig(unit.from_si(si), 3));
    let prepared = (|| {
        if rows.len() < 2 {
            return Err(BenchError::Parameter(
                "12.9.3.1 states fewer than two input rates".to_owned(),
            ));
        }
        let params = SceneParameters::from_spec(spec)?;
        let series = Series::new(&rows, params.conditions());
        if series.samples() > MAX_TRIAL_SAMPLES {
            return Err(BenchError::Parameter(format!(
                "the rate table with the limit points needs {} samples per trial; the bench simulates at most {}",
                format_sig(series.samples(), 2),
                MAX_TRIAL_SAMPLES
            )));
        }
        let mut c = Device::from_spec(spec, series.interval())?.coefficients;
        // The verdict's own quantity, at its nominal zero.
        c.scale_factor_nonlinearity = 0.0;
        let noise = sample_noise(&c.noise, series.interval());
        let margin = margin() * positive.min(negative);
        if NOISE_SIGMAS * noise > margin {
            return Err(BenchError::Parameter(format!(
                "the gyro's noise at the bench's sample interval of {} s ({}, times {NOISE_SIGMAS}) reaches the {} between the table and a simulated device's limit, where clipping would change the measurement means",
                format_sig(series.interval(), 3),
                in_unit(noise),
                in_unit(margin)
            )));
        }
        Ok(Arc::new(series.simulation(&c)?))
    })();
    let simulation = match prepared {
        Ok(s) => s,
        Err(e) => return not(e.to_string()),
    };
    let added = if added.is_empty() {
        "the tabulation measures both limits".to_owned()
    } else {
        format!(
            "12.10.3 adds the limit points {} the tabulation lacks",
            added
                .iter()
                .map(|r| in_unit(*r))
                .collect::<Vec<_>>()
                .join(" and ")
        )
    };
    let model = format!(
        "output saturating at the stated limits ÷ f, every other stated term at its limit, linearity at nominal; the linearity error {judged} of the 12.9.4.1 fit with the limits included against 5.3.2.1.1; {added}; {}",
        describe(&rows)
    );
    let mut related: Vec<(&Filled, &'static str)> = Vec::new();
    if let Some((f, _)) = limits.negative {
        related.push((f, "negative input rate limit"));
    }
    related.push((linearity, "5.3.2.1.1 linearity limit"));
    related.push((table, "12.9.3.1 rate table"));
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.1", "12.10.3", "12.10.4", "5.3.2.1.1"],
        symbol: "input rate",
        family: FAMILY,
        filled: limits.positive.0,
        limit: limits.positive.1,
        related,
        model,
        prepare: Box::new(move |f| {
            Ok(Box::new(SaturationTrial {
                simulation: Arc::clone(&simulation),
                positive: positive / f,
                negative: negative / f,
                verdict,
                stated: positive,
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::simulate::{FRACTIONS, NOISE_FREE};
    use crate::quantity::EARTH_RATE;

    /// [`NOISE_FREE`] with ±300 deg/s input rate limits verified by 12.10.
    fn document() -> String {
        NOISE_FREE
            .replacen(
                "requirements:\n",
                "requirements:\n  input_rate_limits:\n    ranges:\n      - {positive: 300 deg/s, negative: -300 deg/s}\n",
                1,
            )
            .replacen(
                "tests:\n",
                "tests:\n  input_rate_limits:\n    classes: [acceptance]\n",
                1,
            )
    }

    /// The largest residual of full scale of the least-squares line through `(x, y)` (closed
    /// form: slope and intercept from the normal equations), residuals in input units.
    fn linearity_of_full_scale(points: &[(f64, f64)]) -> (f64, f64) {
        let n = points.len() as f64;
        let (sx, sy) = points
            .iter()
            .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
        let (mx, my) = (sx / n, sy / n);
        let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
        let sxx: f64 = points.iter().map(|(x, _)| (x - mx).powi(2)).sum();
        let slope = sxy / sxx;
        let intercept = my - slope * mx;
        let full_scale = points.iter().fold(0.0f64, |m, (x, _)| m.max(x.abs()));
        let worst = points
            .iter()
            .map(|(x, y)| ((y - slope * x - intercept) / slope).abs())
            .fold(0.0, f64::max);
        (worst / full_scale, slope)
    }

    #[test]
    fn the_noise_free_device_saturates_at_the_stated_limits_over_f() {
        let text = document();
        let spec = crate::spec::load("t.yaml", text.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        assert!(bench.model.contains("the tabulation measures both limits"));
        let stated = bench.limit.si_difference();
        let linearity = 300e-6;
        let e = Device::from_spec(&spec, 1.0)
            .unwrap()
            .coefficients
            .scale_factor_error;
        let rates: Vec<f64> = [300.0, 100.0, 10.0, -10.0, -100.0, -300.0]
            .iter()
            .flat_map(|r: &f64| [r.to_radians(); 3])
            .collect();
        for f in FRACTIONS {
            // 8.3 with εK0 alone among this document's scale factor terms: the indicated rate is
            // I/(1 + εK0), held at the device's limit stated/f beyond it.
            let clip = stated / f;
            let points: Vec<(f64, f64)> = rates
                .iter()
                .map(|&x| (x, (x / (1.0 + e)).clamp(-clip, clip)))
                .collect();
            let (expected, slope) = linearity_of_full_scale(&points);
            // What the closed form leaves out moves each corrected point by at most the earth rate
            // (the zero-rate mean, earth rate and misalignment, subtracted from a clipped point that
            // does not contain it); a least-squares residual moves by at most (1 + √n) times the
            // largest change of a point (I − H is a projection, each row of H has norm ≤ 1), over
            // the slope in input units and over full scale.
            let n = rates.len() as f64;
            let tolerance = (1.0 + n.sqrt()) * EARTH_RATE / (slope * 300f64.to_radians());
            let trial = (bench.prepare)(f).unwrap();
            let reported = trial.estimate(0, 0).unwrap() / stated * linearity;
            assert!(
                (reported - expected).abs() <= tolerance,
                "f = {f}: {reported} against {expected} ± {tolerance}"
            );
            // The verdict's direction: a device stopping short of the stated limits fails.
            assert_eq!(reported <= linearity, f < 1.0, "f = {f}: {reported}");
        }
    }

    #[test]
    fn noise_that_clipping_would_bias_is_listed_not_run() {
        assert!((margin() - 0.2).abs() < 1e-15);
        // 1000 deg/√h is 16.7 deg/√s; sampled at 4 per turn of 300 deg/s (0.3 s) a sample's noise
        // is 16.7/√0.3 = 30.4 deg/s, five times which exceeds the 60 deg/s margin at 300 deg/s.
        let text = document().replacen(
            "requirements:\n",
            "requirements:\n  drift_rate:\n    random:\n      angle_random_walk:\n        limit: 1000 deg/sqrt(h)\n",
            1,
        );
        let spec = crate::spec::load("t.yaml", text.as_bytes(), Default::default())
            .spec
            .unwrap();
        let listed = benches(&spec).pop().unwrap().err().expect("listed");
        assert!(
            listed
                .reason
                .contains("(30.4 deg/s, times 5) reaches the 60.0 deg/s between"),
            "{}",
            listed.reason
        );
        // A thousandth of that noise is run.
        let text = text.replace("limit: 1000 deg/sqrt(h)", "limit: 1 deg/sqrt(h)");
        let spec = crate::spec::load("t.yaml", text.as_bytes(), Default::default())
            .spec
            .unwrap();
        assert!(benches(&spec).pop().unwrap().is_ok());
    }

    #[test]
    fn limit_points_the_tabulation_lacks_are_added() {
        let row = |rate: f64, revolutions: f64| Row {
            rate,
            revolutions,
            measurements: 2,
        };
        let stated = [row(2.0, 4.0), row(1.0, 1.0), row(-1.0, 1.0)];
        let (rows, added) = with_limit_points(&stated, [2.0, -3.0]);
        // +2 is measured; −3 is not, and is measured like −1, the fastest negative row: each
        // measurement as long (revolutions in proportion to the rate), as many measurements.
        assert_eq!(added, [-3.0]);
        assert_eq!(rows.len(), 4);
        let last = rows[3];
        assert_eq!(
            (last.rate, last.revolutions, last.measurements),
            (-3.0, 3.0, 2)
        );
    }
}
