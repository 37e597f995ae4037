//! The 12.9.3.2 scale factor sensitivities on the bench: the temperature change of 5.3.2.2.1 through
//! the 12.9.3.1 series repeated at each 12.9.3.2.1 test temperature, reduced by 12.9.4.3.1, and the
//! acceleration change of 5.3.2.2.2 through the series repeated at each 12.9.3.2.2 tilt of the table
//! axis, reduced by 12.9.4.3.2.
//!
//! Each repetition is the series of [`super::scale_factor`] (its rate runs and its zero-rate run,
//! sampled and reduced as that module says) at one set point, reduced by 12.9.4.1 to its least-squares
//! scale factor. The scale factor is taken as 8.3 writes it, input per output: the fitted slope of
//! indicated rate against input rate is 1/(1 + εK), so its inverse is S/S0 = 1 + εK and its changes
//! are the changes of εK, in units of the nominal scale factor.
//!
//! The device: every stated limit (noise, bias, εK0, asymmetry, the other sensitivity), with the one
//! under test sized from the fraction f: εT = f·limit / X, X the largest excursion of the 5.3.2.2.1
//! range from its reference temperature, and Sa = f·limit / a along every axis, a the 5.3.2.2.2
//! acceleration. Its scale factor then changes by f × the limit across the requirement's range, or at
//! its acceleration.
//!
//! Estimate and verdict: 12.9.4.3.1 and 12.9.4.3.2 give a sensitivity, the largest change of the
//! scale factor over the set points divided by their span (per kelvin of the nominal test
//! temperatures, per m/s² of g·cos θ along the IRA). 5.3.2.2.1 limits a change from the value at its
//! reference temperature across its range, 5.3.2.2.2 a change at its acceleration; the bench compares
//! the sensitivity times X (times a) with the limit. That extrapolates the measured sensitivity
//! linearly to the requirement's range whether or not the set points include the reference
//! temperature and the range ends: a test whose set points span less than the requirement multiplies
//! its scale factor noise and its set point errors by the ratio of the two, and the bench shows the
//! consequence as the spread of the estimate (`testability/scale-factor-temperature-span` and
//! `testability/scale-factor-tilt-acceleration` flag the narrow span analytically).
//!
//! Set points: every trial draws the actual chamber temperature of each test temperature uniformly
//! within its stated tolerance (12.9.3.2.1), and the actual tilt uniformly within the stated tilt
//! tolerance (12.9.3.2.2), once per repetition and held through its series, while the reduction uses
//! the nominal set points. Uniform, because a tolerance bounds the error and says nothing of its
//! distribution; a set point stated without a tolerance is exact.
//!
//! Tilts: with the IRA on the table axis tilted by θ from vertical, the IRA feels g·cos θ; the
//! components across it turn with the table, so their Sa terms average out over whole revolutions
//! and the procedure measures the IRA's Sa (the device has the same along every axis). Above 1 g no
//! tilt reaches the requirement's acceleration: the bench lists the requirement as not simulated, as
//! `testability/scale-factor-tilt-acceleration` warns.
//!
//! Not simulated: the dwell before each repetition (the model has no thermal transient), hysteresis
//! between set points, table rate error and alignment.
//!
//! Streams: repetition k of a trial draws its set point and runs its series (one continuous
//! record) from the trial id of scene k, so no two repetitions of a trial share a stream.

use rand::RngExt;

use super::scale_factor::{Row, Series, rows};
use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, NotSimulated, Trial, scene_id};
use crate::analysis::sensitivity::max_change_sensitivity;
use crate::check::consistency::read::{quantity, range, rounding_si, show, values};
use crate::device::{Device, SceneParameters};
use crate::model::Coefficients;
use crate::quantity::{CELSIUS_OFFSET, Quantity, STANDARD_GRAVITY, format_sig};
use crate::sim::rng::{Stream, generator};
use crate::sim::{Conditions, Simulation};
use crate::spec::{BlankValue, Filled, Spec};

const PROCEDURE: &str = "12.9";
const TEMPERATURE: &str = "5.3.2.2.1";
const ACCELERATION: &str = "5.3.2.2.2";
const TEMPERATURE_FAMILY: u64 = 7;
const ACCELERATION_FAMILY: u64 = 8;
/// Scenes one trial may have: the scene index has the 20 bits above bit 44 of the trial id.
const MAX_SCENES: usize = 1 << 20;

/// One repetition of the series: the set point the reduction reads and the band the actual one is
/// drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SetPoint {
    /// The nominal set point (°C, or a tilt in rad).
    nominal: f64,
    /// The lowest actual set point the tolerance allows.
    low: f64,
    /// The highest.
    high: f64,
}

impl SetPoint {
    /// The actual set point of the repetition whose first scene has trial id `id`: uniform within
    /// the tolerance.
    fn draw(&self, seed: u64, id: u64) -> f64 {
        if self.low == self.high {
            return self.low;
        }
        let u: f64 = generator(seed, id, Stream::Setup).random();
        self.low + (self.high - self.low) * u
    }
}

/// What the repetitions vary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stimulus {
    /// 12.9.3.2.1: the chamber temperature (°C), held through the series.
    Temperature,
    /// 12.9.3.2.2: the tilt of the table axis from vertical (rad).
    Tilt,
}

impl Stimulus {
    /// The condition 12.9.4.3 reads at a nominal set point: the temperature (°C), or the
    /// acceleration g·cos θ along the IRA on the tilted table axis (m/s²).
    fn abscissa(self, nominal: f64, conditions: &Conditions) -> f64 {
        match self {
            Stimulus::Temperature => nominal,
            Stimulus::Tilt => conditions.gravity * nominal.cos(),
        }
    }
}

/// The series repeated at each set point for one device: one trial's procedure.
struct Repeated {
    coefficients: Coefficients,
    /// The simulation of each repetition at its nominal set point, whose flicker plan the trials'
    /// repetitions reuse (the set point does not change the record's length).
    nominal: Vec<Simulation>,
    rows: Vec<Row>,
    conditions: Conditions,
    stimulus: Stimulus,
    points: Vec<SetPoint>,
    /// The condition 12.9.4.3 divides by at each set point: the nominal temperature (°C), or the
    /// acceleration along the IRA (m/s²).
    abscissa: Vec<f64>,
    /// The requirement's span of the condition that turns the sensitivity into the limited change:
    /// X (K) or a (m/s²).
    lever: f64,
}

impl Repeated {
    /// The conditions and the series at the actual set point `actual`.
    fn series(&self, actual: f64) -> (Conditions, Series) {
        let (conditions, tilt) = match self.stimulus {
            Stimulus::Temperature => (
                Conditions {
                    temperature_c: actual,
                    ..self.conditions.clone()
                },
                0.0,
            ),
            Stimulus::Tilt => (self.conditions.clone(), actual),
        };
        let series = Series::tilted(&self.rows, conditions.clone(), tilt);
        (conditions, series)
    }
}

impl Trial for Repeated {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let mut scale_factors = Vec::with_capacity(self.points.len());
        for (k, p) in self.points.iter().enumerate() {
            let first = scene_id(id, k);
            let (_, series) = self.series(p.draw(seed, first));
            let simulation = series.simulation_like(&self.nominal[k], &self.coefficients)?;
            let result = series.measure(&simulation, seed, first)?;
            // 8.3: S = S0·(1 + εK) is input per output; the fitted slope is S0/S.
            scale_factors.push(1.0 / result.scale_factor);
        }
        Ok(max_change_sensitivity(&self.abscissa, &scale_factors)? * self.lever)
    }
}

/// What both benches take from the document: the rate table, the conditions and the device at every
/// stated limit.
struct Setup {
    rows: Vec<Row>,
    conditions: Conditions,
    coefficients: Coefficients,
    /// Samples of one series.
    samples: f64,
}

fn setup(spec: &Spec) -> Result<Setup, BenchError> {
    let rows = rows(spec)?;
    if rows.len() < 2 {
        return Err(BenchError::Parameter(
            "12.9.3.1 states fewer than two input rates".to_owned(),
        ));
    }
    let conditions = SceneParameters::from_spec(spec)?.conditions();
    let series = Series::tilted(&rows, conditions.clone(), 0.0);
    // A whole-angle output's word interval only converts output to rate: the record's.
    let device = Device::from_spec(spec, series.interval())?;
    Ok(Setup {
        samples: series.samples(),
        rows,
        conditions,
        coefficients: device.coefficients,
    })
}

/// The parts of a sensitivity bench that differ between temperature and acceleration.
struct Plan<'a> {
    requirement: &'static str,
    clauses: &'static [&'static str],
    symbol: &'static str,
    family: u64,
    filled: &'a Filled,
    related: Vec<(&'a Filled, &'static str)>,
    stimulus: Stimulus,
    points: Vec<SetPoint>,
    lever: f64,
    /// Sets the sensitivity under test of a device from the change it makes across the lever.
    size: fn(&mut Coefficients, f64, f64),
    /// What is modeled, after the series' description.
    model: String,
}

fn not<'a>(requirement: &'static str, reason: String) -> Candidate<'a> {
    Err(NotSimulated {
        requirement,
        procedure: PROCEDURE,
        reason,
    })
}

/// The bench of a plan, or why it cannot run.
fn bench<'a>(spec: &'a Spec, limit: &'a Quantity, plan: Plan<'a>) -> Candidate<'a> {
    let requirement = plan.requirement;
    let Setup {
        rows,
        conditions,
        coefficients,
        samples,
    } = match setup(spec) {
        Ok(s) => s,
        Err(e) => return not(requirement, e.to_string()),
    };
    let n = plan.points.len();
    if n as f64 * samples > MAX_TRIAL_SAMPLES {
        return not(
            requirement,
            format!(
                "{n} repetitions of the rate table need {} samples per trial; the bench simulates at most {}",
                format_sig(n as f64 * samples, 2),
                MAX_TRIAL_SAMPLES
            ),
        );
    }
    if n > MAX_SCENES {
        return not(
            requirement,
            format!("{n} repetitions exceed the {MAX_SCENES} scenes of a trial"),
        );
    }
    let target = limit.si_difference();
    let model = format!(
        "the 12.9.3.1 series of {} rate runs and a zero-rate run repeated at {n} set points; {}",
        rows.len(),
        plan.model
    );
    let Plan {
        stimulus,
        points,
        lever,
        size,
        ..
    } = plan;
    let abscissa: Vec<f64> = points
        .iter()
        .map(|p| stimulus.abscissa(p.nominal, &conditions))
        .collect();
    Ok(Bench {
        requirement,
        procedure: PROCEDURE,
        clauses: plan.clauses,
        symbol: plan.symbol,
        family: plan.family,
        filled: plan.filled,
        limit,
        related: plan.related,
        model,
        prepare: Box::new(move |f| {
            let mut c = coefficients.clone();
            size(&mut c, f * target, lever);
            let mut repeated = Repeated {
                coefficients: c,
                nominal: Vec::new(),
                rows: rows.clone(),
                conditions: conditions.clone(),
                stimulus,
                points: points.clone(),
                abscissa: abscissa.clone(),
                lever,
            };
            // The simulator's refusal of a repetition stops the bench here rather than failing
            // every trial.
            repeated.nominal = repeated
                .points
                .iter()
                .map(|p| {
                    repeated
                        .series(p.nominal)
                        .1
                        .simulation(&repeated.coefficients)
                })
                .collect::<Result<_, _>>()?;
            Ok(Box::new(repeated) as Box<dyn Trial>)
        }),
    })
}

/// 5.3.2.2.1 through 12.9.3.2.1, when the limit is stated.
fn temperature(spec: &Spec) -> Option<Candidate<'_>> {
    let (filled, limit) = quantity(spec, TEMPERATURE, "scale factor change")
        .filter(|(_, q)| q.si_difference() > 0.0)?;
    let (Some((range_filled, r)), Some((reference_filled, reference))) = (
        range(spec, TEMPERATURE, "temperature range"),
        quantity(spec, TEMPERATURE, "reference temperature"),
    ) else {
        return Some(not(
            TEMPERATURE,
            "5.3.2.2.1 states no temperature range or no reference temperature to refer the change to"
                .to_owned(),
        ));
    };
    let t0 = reference.si();
    let excursion = (r.high.si() - t0).abs().max((r.low.si() - t0).abs());
    if !(excursion.is_finite() && excursion > 0.0) {
        return Some(not(
            TEMPERATURE,
            "the 5.3.2.2.1 range does not extend from its reference temperature".to_owned(),
        ));
    }
    let stated: Vec<&Filled> = values(spec, "12.9.3.2.1", "test temperature").collect();
    let points: Vec<SetPoint> = stated
        .iter()
        .filter_map(|f| match &f.value {
            BlankValue::Tolerance(t) => {
                let (low, high) = t.bounds_si();
                Some(SetPoint {
                    nominal: t.nominal.si() - CELSIUS_OFFSET,
                    low: low - CELSIUS_OFFSET,
                    high: high - CELSIUS_OFFSET,
                })
            }
            BlankValue::Quantity(q) => {
                let c = q.si() - CELSIUS_OFFSET;
                Some(SetPoint {
                    nominal: c,
                    low: c,
                    high: c,
                })
            }
            _ => None,
        })
        .filter(|p| p.nominal.is_finite() && p.low.is_finite() && p.high.is_finite())
        .collect();
    let span = spread(&points.iter().map(|p| p.nominal).collect::<Vec<_>>());
    if points.len() < 2 || span <= 0.0 {
        return Some(not(
            TEMPERATURE,
            "12.9.3.2.1 states fewer than two different test temperatures: 12.9.4.3.1 divides a scale factor change by a temperature range".to_owned(),
        ));
    }
    let unit = &r.low.unit;
    let model = format!(
        "every stated term at its limit but εT = f × the limit / {} (the largest excursion of the 5.3.2.2.1 range from its reference temperature); each chamber temperature drawn uniformly within its tolerance once per trial; the 12.9.4.3.1 sensitivity over the test temperatures' span of {} times {}; the dwell's thermal transient, table rate error and alignment not simulated",
        show(excursion, unit),
        show(span, unit),
        show(excursion, unit),
    );
    let mut related = vec![
        (reference_filled, "5.3.2.2.1 reference temperature"),
        (range_filled, "5.3.2.2.1 temperature range"),
    ];
    related.extend(stated.first().map(|f| (*f, "12.9.3.2.1 test temperatures")));
    Some(bench(
        spec,
        limit,
        Plan {
            requirement: TEMPERATURE,
            clauses: &["5.3.2.2.1", "12.9.3.2.1", "12.9.4.3.1"],
            symbol: "εT·ΔT",
            family: TEMPERATURE_FAMILY,
            filled,
            related,
            stimulus: Stimulus::Temperature,
            points,
            lever: excursion,
            size: |c, change, x| c.scale_factor_temperature = change / x,
            model,
        },
    ))
}

/// 5.3.2.2.2 through 12.9.3.2.2, when the limit and its acceleration are stated.
fn acceleration(spec: &Spec) -> Option<Candidate<'_>> {
    let (filled, limit) = quantity(spec, ACCELERATION, "scale factor change")
        .filter(|(_, q)| q.si_difference() > 0.0)?;
    let Some((acceleration_filled, a)) =
        quantity(spec, ACCELERATION, "acceleration").filter(|(_, a)| a.si_difference() > 0.0)
    else {
        return Some(not(
            ACCELERATION,
            "5.3.2.2.2 states no positive acceleration for the change".to_owned(),
        ));
    };
    // The criterion of testability/scale-factor-tilt-acceleration: beyond 1 g even within the
    // acceleration's rounding.
    let needed = a.si_difference() - rounding_si(a);
    if needed > STANDARD_GRAVITY {
        return Some(not(
            ACCELERATION,
            format!(
                "the acceleration {a} of 5.3.2.2.2 exceeds the 1 g ({} m/s^2) that a tilt of the table axis puts along the IRA (12.9.3.2.2): it needs a centrifuge (testability/scale-factor-tilt-acceleration)",
                format_sig(STANDARD_GRAVITY, 4)
            ),
        ));
    }
    let stated: Vec<(&Filled, f64)> = values(spec, "12.9.3.2.2", "table axis angle to vertical")
        .filter_map(|f| f.value.as_quantity().map(|q| (f, q.si_difference())))
        .filter(|(_, t)| t.is_finite())
        .collect();
    let stated_tolerance = quantity(spec, "12.9.3.2.2", "tilt tolerance")
        .filter(|(_, q)| q.si_difference().is_finite());
    let tolerance = stated_tolerance.map_or(0.0, |(_, q)| q.si_difference().abs());
    let points: Vec<SetPoint> = stated
        .iter()
        .map(|&(_, t)| SetPoint {
            nominal: t,
            low: t - tolerance,
            high: t + tolerance,
        })
        .collect();
    // Tilts of equal cos θ (90° and 270°) give one acceleration, up to the rounding of cos.
    let cosines: Vec<f64> = points.iter().map(|p| p.nominal.cos()).collect();
    let span = spread(&cosines);
    if points.len() < 2 || span <= 1e-9 {
        return Some(not(
            ACCELERATION,
            "12.9.3.2.2 states fewer than two tilts with different accelerations g·cos θ along the IRA: 12.9.4.3.2 divides a scale factor change by an acceleration range".to_owned(),
        ));
    }
    let drawn = match stated_tolerance {
        Some((_, q)) => {
            format!("each tilt drawn uniformly within ±{q} of its nominal once per trial")
        }
        None => "the tilts exact (no tolerance stated)".to_owned(),
    };
    let model = format!(
        "every stated term at its limit but Sa = f × the limit / {a} along each axis (the tilted table measures the IRA's; the components across it turn with the table); {drawn}; the 12.9.4.3.2 sensitivity over g·cos θ spanning {} g times {a}; table rate error and alignment not simulated",
        format_sig(span, 3),
    );
    let mut related = vec![(acceleration_filled, "5.3.2.2.2 acceleration")];
    related.extend(stated.first().map(|(f, _)| (*f, "12.9.3.2.2 tilts")));
    Some(bench(
        spec,
        limit,
        Plan {
            requirement: ACCELERATION,
            clauses: &["5.3.2.2.2", "12.9.3.2.2", "12.9.4.3.2"],
            symbol: "Sa·a",
            family: ACCELERATION_FAMILY,
            filled,
            related,
            stimulus: Stimulus::Tilt,
            points,
            lever: a.si_difference(),
            size: |c, change, a| c.scale_factor_acceleration = [change / a; 3],
            model,
        },
    ))
}

/// Largest minus smallest.
fn spread(v: &[f64]) -> f64 {
    let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = v.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}

/// The 12.9.3.2 benches of `spec`: 5.3.2.2.1 and 5.3.2.2.2 where their limits are stated.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    temperature(spec)
        .into_iter()
        .chain(acceleration(spec))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::simulate::FRACTIONS;

    /// A noise-free device with εK0, asymmetry and bias at their limits, exact set points (no
    /// tolerance) at the ends of the 5.3.2.2.1 range, and tilts of 0, 90 and 180 deg.
    const NOISE_FREE: &str = bench_fixture!(
        "    errors:
      asymmetry:
        limit: 1000 ppm
    sensitivities:
      temperature:
        limit: 300 ppm
        reference_temperature: 25 degC
        range: -40 .. 85 degC
      acceleration:
        limit: 50 ppm
        acceleration: 9.8 m/s^2
  drift_rate:
    bias:
      limit: 10 deg/h
tests:
  scale_factor_series:
    sensitivities:
      temperature:
        classes: [acceptance]
        setup:
          temperatures: [-40 degC ± 0 degC, 25 degC ± 0 degC, 85 degC ± 0 degC]
      acceleration:
        classes: [acceptance]
        setup:
          tilts: [0 deg, 90 deg, 180 deg]
    setup:
      rates:
        - {input_rate: 300 deg/s, direction: positive, revolutions: 30, measurements: 3}
        - {input_rate: 10 deg/s, direction: positive, revolutions: 1, measurements: 3}
        - {input_rate: 10 deg/s, direction: negative, revolutions: 1, measurements: 3}
        - {input_rate: 300 deg/s, direction: negative, revolutions: 30, measurements: 3}
project:
  latitude: 45 deg
"
    );

    fn load(text: &str) -> Spec {
        crate::spec::load("t.yaml", text.as_bytes(), Default::default())
            .spec
            .unwrap()
    }

    #[test]
    fn the_noise_free_device_reports_f_times_the_limit() {
        let spec = load(NOISE_FREE);
        let benches = benches(&spec);
        assert_eq!(benches.len(), 2);
        for bench in benches {
            let bench = bench.unwrap();
            let limit = bench.limit.si_difference();
            for f in FRACTIONS {
                let estimate = (bench.prepare)(f).unwrap().estimate(0, 0).unwrap();
                // 1/slope of a symmetric rate table is (1 + εK) − A²/(4(1 + εK)) with the
                // asymmetry A = 1000 ppm, so a change of εK reads (1 + A²/4) times too large
                // (2.5e-7). The 90 deg tilt's cross-axis Sa·g·cos ψ shifts its point only by
                // (Sa·g)²/2 < 1e-8, and it is neither extreme. Rounding of the means of order 1 over
                // some 10^3 samples (1e-13), differenced to changes of order 1e-4, adds < 1e-8.
                let relative = 1e-6;
                // The earth rate and bias on the IRA, Ωe·sin φ ± DF, are divided by 1 + εK ± A/2 in
                // the ± runs: each slope is off by (Ωe + DF)·A·ΣΩ/(2ΣΩ²) over the rates Ω. That is
                // common to all temperatures (it cancels) but changes sign between the tilts of 0
                // and 180 deg: the change over the points is off by at most twice it, and the
                // estimate by that times lever/span (at most 1 here: 65/125 °C, 9.8 m/s² / 2 g).
                let rates = [300f64.to_radians(), 10f64.to_radians()];
                let bias = (10.0f64 / 3600.0).to_radians();
                let systematic = (crate::sim::EARTH_RATE + bias) * 1e-3 * rates.iter().sum::<f64>()
                    / rates.iter().map(|r| r * r).sum::<f64>();
                assert!(
                    (estimate - f * limit).abs() <= relative * f * limit + systematic,
                    "{} f = {f}: {estimate} against {}",
                    bench.requirement,
                    f * limit
                );
            }
        }
    }

    #[test]
    fn set_point_errors_are_drawn_within_the_tolerance_and_reproducible() {
        let text = NOISE_FREE.replace(
            "temperatures: [-40 degC ± 0 degC, 25 degC ± 0 degC, 85 degC ± 0 degC]",
            "temperatures: [-40 degC ± 1 degC, 85 degC ± 1 degC]",
        );
        let spec = load(&text);
        let bench = benches(&spec).into_iter().next().unwrap().unwrap();
        assert_eq!(bench.requirement, TEMPERATURE);
        let limit = bench.limit.si_difference();
        let trial = (bench.prepare)(1.0).unwrap();
        let estimates: Vec<f64> = (0..20).map(|id| trial.estimate(5, id).unwrap()).collect();
        for e in &estimates {
            // The two actual temperatures are each off by at most 1 °C: the measured change over
            // the nominal 125 °C span is off by at most 2/125, plus the 1e-6 of the exact case.
            assert!((e / limit - 1.0).abs() <= 2.0 / 125.0 + 1e-6, "{e}");
        }
        // Continuous uniform draws: twenty equal estimates would mean no draw at all.
        assert!(
            estimates
                .iter()
                .any(|e| (e - estimates[0]).abs() > 1e-9 * limit)
        );
        assert_eq!(trial.estimate(5, 3).unwrap(), estimates[3]);
    }
}
