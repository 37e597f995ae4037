//! The 5.3.2.1.2 asymmetry on the bench: the 12.9.3.1 series of [`super::scale_factor`] reduced by
//! 12.9.4.2.2, the difference of the positive- and negative-rate scale factors over half the sum of
//! their magnitudes, at one rate the tabulation measures in both directions.
//!
//! Which rate: 12.9.4.2.2 computes the asymmetry at rates the writer names, and the document has no
//! blank for them, so the bench reads it where the tabulation measures it best, as
//! `testability/scale-factor-noise` does: at the magnitude measured both ways with the largest
//! Ω·√T (T the shorter of the two directions' total measurement time), where white rate noise
//! N/√T is smallest relative to Ω. The choice is made once from the design, not per trial, so it
//! does not pick the luckier noise.
//!
//! The device: gyro noise, bias, εK0 and the other stated terms at their limits, linearity at its
//! nominal zero (8.3's quadratic εK is even in the rate, so it would not change the asymmetry), and
//! an asymmetry of f × the limit by the definition of 5.3.2.1.2. 8.3's asymmetry term adds ±A/2 to
//! εK, so the rates per output are S0(1 + εK0 ± A/2) and their difference over their mean is
//! A/(1 + εK0): the device's term is A = f × limit × (1 + εK0). (Sa·g, the one other εK term the
//! level table excites, changes that mean by a relative Sa·g, a few ppm of the asymmetry.)
//!
//! The noise of the estimate is the drift of the ± runs less twice that of the zero-rate run,
//! over the rate; the series is one record, so slow drift (flicker, rate random walk) is as
//! correlated between those runs as their distance in time makes it.

use std::f64::consts::TAU;

use super::scale_factor::{Row, SeriesTrial, describe, setup};
use super::{Bench, BenchError, Candidate, Trial, not_simulated};
use crate::analysis::scale_factor::ScaleFactorResult;
use crate::check::consistency::read::{quantity, values};
use crate::quantity::format_sig;
use crate::spec::Spec;

const PROCEDURE: &str = "12.9";
const REQUIREMENT: &str = "5.3.2.1.2";
const FAMILY: u64 = 6;

/// 12.9.4.2.2: the asymmetry magnitude at `rate`.
fn read_at(result: &ScaleFactorResult, rate: f64) -> Result<f64, BenchError> {
    result
        .asymmetry
        .iter()
        .find(|a| a.rate == rate)
        .map(|a| a.asymmetry.abs())
        .ok_or_else(|| {
            BenchError::Parameter("the series gave no asymmetry at its best rate".to_owned())
        })
}

/// The magnitude (rad/s) measured in both directions with the largest Ω·√T, T the shorter of the
/// two directions' total measurement time; `None` when no magnitude is measured both ways.
fn best_rate(rows: &[Row]) -> Option<f64> {
    let time = |rate: f64| -> f64 {
        rows.iter()
            .filter(|r| r.rate == rate)
            .map(|r| f64::from(r.measurements) * r.revolutions * TAU / rate.abs())
            .sum()
    };
    let score = |w: f64| w * time(w).min(time(-w)).sqrt();
    rows.iter()
        .map(|r| r.rate)
        .filter(|&w| w > 0.0 && time(-w) > 0.0)
        .max_by(|a, b| score(*a).total_cmp(&score(*b)).then(a.total_cmp(b)))
}

/// The 5.3.2.1.2 bench of `spec`, when the asymmetry limit and the 12.9.3.1 rate table are stated.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some(table) = values(spec, "12.9.3.1", "nominal input rate").next() else {
        return Vec::new();
    };
    let Some((filled, limit)) =
        quantity(spec, REQUIREMENT, "asymmetry limit").filter(|(_, v)| v.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let (rows, series, base) = match setup(spec) {
        Ok(s) => s,
        Err(e) => return not(e.to_string()),
    };
    let Some(rate) = best_rate(&rows) else {
        return not(
            "12.9.3.1 measures no input rate in both directions, which 12.9.4.2.2 compares"
                .to_owned(),
        );
    };
    // The best rate as the writer wrote it.
    let written = values(spec, "12.9.3.1", "nominal input rate")
        .filter_map(|f| f.value.as_quantity())
        .find(|q| q.si_difference().abs() == rate)
        .map_or_else(
            || format!("{} rad/s", format_sig(rate, 3)),
            ToString::to_string,
        );
    let target = limit.si_difference();
    let model = format!(
        "gyro noise, bias, εK0 and the other stated terms at their limits, linearity at nominal, an asymmetry of f × the limit between the ± scale factors, read at {written} (the rate measured both ways with the least white noise); {}",
        describe(&rows)
    );
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.2.1.2", "12.9.3.1", "12.9.4.2.2"],
        symbol: "asymmetry",
        family: FAMILY,
        filled,
        limit,
        related: vec![(table, "12.9.3.1 rate table")],
        model,
        prepare: Box::new(move |f| {
            let mut c = base.clone();
            c.scale_factor_asymmetry = f * target * (1.0 + base.scale_factor_error);
            Ok(Box::new(SeriesTrial {
                simulation: series.simulation(&c)?,
                series: series.clone(),
                read: move |r: &ScaleFactorResult| read_at(r, rate),
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::simulate::FRACTIONS;
    use crate::quantity::EARTH_RATE;

    /// No noise, no misalignment: a bias, εK0 and the asymmetry on a symmetric table.
    const QUIET: &str = bench_fixture!(
        "    errors:
      asymmetry:
        limit: 300 ppm
  drift_rate:
    bias:
      limit: 10 deg/h
tests:
  scale_factor_series:
    errors:
      asymmetry:
        classes: [acceptance]
    setup:
      rates:
        - {input_rate: 100 deg/s, direction: positive, revolutions: 10, measurements: 3}
        - {input_rate: 10 deg/s, direction: positive, revolutions: 1, measurements: 3}
        - {input_rate: 10 deg/s, direction: negative, revolutions: 1, measurements: 3}
        - {input_rate: 100 deg/s, direction: negative, revolutions: 10, measurements: 3}
project:
  latitude: 45 deg
"
    );

    #[test]
    fn the_noise_free_device_reports_its_asymmetry() {
        let spec = crate::spec::load("t.yaml", QUIET.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        let limit = bench.limit.si_difference();
        // With g± = 1/(1 + εK0 ± A/2), the zero-rate run (the earth rate E on the IRA is positive,
        // so it has g+) leaves the corrected outputs Ω·g+ and −Ω·g− + (E + D)(g− − g+); 12.9.4.2.2
        // then gives A/(1 + εK0) = f × limit times (1 − (E + D)/Ω)/(1 − (E + D)A/(2Ω(1 + εK0))),
        // a relative error below (E + D)/Ω at the rate it is read at, 100 deg/s (the best: ten
        // times the rate over ten times the time of 10 deg/s). Rounding adds about 1e-15 on means
        // of order 1, i.e. 1e-11 of an asymmetry of order 1e-4: 1e-9 covers it.
        let e_plus_d = EARTH_RATE * 45f64.to_radians().sin() + 10f64.to_radians() / 3600.0;
        let bound = e_plus_d / 100f64.to_radians() + 1e-9;
        for f in FRACTIONS {
            let trial = (bench.prepare)(f).unwrap();
            let estimate = trial.estimate(0, 0).unwrap();
            assert!(
                (estimate / (f * limit) - 1.0).abs() <= bound,
                "f = {f}: {estimate} against {}",
                f * limit
            );
        }
    }

    #[test]
    fn the_best_rate_has_the_largest_rate_times_root_time_both_ways() {
        let row = |rate: f64, revolutions: f64, measurements: u32| Row {
            rate,
            revolutions,
            measurements,
        };
        // 1 rad/s both ways for 2π·10 s each (score √(20π)), 2 rad/s for 2π/2 s one way and 2π s
        // the other (score 2·√π, the shorter direction counts), 3 rad/s one way only.
        let rows = [
            row(1.0, 5.0, 2),
            row(-1.0, 10.0, 1),
            row(2.0, 1.0, 1),
            row(-2.0, 2.0, 1),
            row(3.0, 100.0, 1),
        ];
        assert_eq!(best_rate(&rows), Some(1.0));
        assert_eq!(best_rate(&rows[2..]), Some(2.0));
        assert_eq!(best_rate(&rows[4..]), None);
    }

    #[test]
    fn a_one_sided_table_is_not_simulated() {
        let one_sided = QUIET.replace("direction: negative", "direction: positive");
        let spec = crate::spec::load("t.yaml", one_sided.as_bytes(), Default::default())
            .spec
            .unwrap();
        let Err(n) = benches(&spec).pop().unwrap() else {
            panic!("a one-sided table is put on the bench");
        };
        assert!(
            n.reason.contains("no input rate in both directions"),
            "{}",
            n.reason
        );
    }
}
