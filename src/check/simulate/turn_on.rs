//! The 12.5 turn-on time test on the bench: the turn-on time of 5.3.6.1 through the table rate of
//! 12.5.3 and the indicated rate tolerance of 12.5.4.
//!
//! The device: every stated limit, and the 8.3 turn-on transient, a bias excess b0·e^(−t/τc) from the
//! application of power. Part I does not give its shape, so the bench assumes that the excess starts
//! at ten times the stated accuracy A and decays so that the noise-free indicated rate, bias DF
//! included, enters ±A around the input rate at f × the turn-on time limit T:
//! τc = f·T / ln(10·A / (A − |DF|)). The record runs for 4·T at the output data rate
//! (`project.data_rate`, X.5.5.6), each sample one output word or reading.
//!
//! The procedure's estimate: the indicated rate is read as the mean over consecutive windows of
//! T/10 (12.5 gives no averaging time; this one resolves the turn-on time to a tenth of the limit),
//! and the turn-on time is the end of the first reading from which every reading stays within the
//! 12.5.4 tolerance (A where 12.5.4 states none) of the known input rate (the table rate and the
//! earth rate along the IRA); the verdict is estimate ≤ T.

use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated};
use crate::check::consistency::read::quantity;
use crate::device::{Device, SceneParameters};
use crate::model::{Coefficients, TurnOnTransient};
use crate::quantity::{Dimension, format_sig};
use crate::sim::{Quantization, Scene, Simulation};
use crate::spec::Spec;

const PROCEDURE: &str = "12.5";
const REQUIREMENT: &str = "5.3.6.1";
const FAMILY: u64 = 15;
/// The transient's initial excess over the accuracy (an assumption: Part I gives no shape).
pub const INITIAL_EXCESS: f64 = 10.0;
/// The record length in turn-on time limits.
pub const RECORD_LIMITS: f64 = 4.0;
/// The averaging time of one indicated rate reading, in turn-on time limits (an assumption: 12.5
/// does not say; a tenth of the limit resolves the turn-on time to 10 %).
pub const READING: f64 = 0.1;

/// One record from power on through 12.5.4.
struct TurnOnTrial {
    simulation: Simulation,
    tolerance: f64,
    /// Samples per indicated rate reading.
    window: usize,
}

impl Trial for TurnOnTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        // readings: the mean error of each window; the estimate is the end of the first reading
        // after the last one outside the tolerance
        let (mut sum, mut count) = (0.0, 0usize);
        let mut settled = None;
        let mut last_out = true;
        self.simulation.run(seed, id, 4096, |chunk| {
            for s in chunk {
                sum += s.rate - s.true_rate;
                count += 1;
                if count == self.window {
                    let out = (sum / count as f64).abs() > self.tolerance;
                    if out {
                        settled = None;
                    } else if settled.is_none() {
                        settled = Some(s.time_s);
                    }
                    last_out = out;
                    (sum, count) = (0.0, 0);
                }
            }
            Ok::<(), std::convert::Infallible>(())
        })?;
        match settled {
            Some(t) if !last_out => Ok(t),
            _ => Err(BenchError::Parameter(
                "the indicated rate is outside the tolerance at the end of the record".to_owned(),
            )),
        }
    }
}

/// The turn-on bench of `spec`, when 5.3.6.1 states a turn-on time and the 12.5 test is included.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) =
        quantity(spec, REQUIREMENT, "turn-on time").filter(|(_, q)| q.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let Some((accuracy_filled, accuracy)) = quantity(spec, REQUIREMENT, "output accuracy") else {
        return not("5.3.6.1 states no output accuracy".to_owned());
    };
    // a relative accuracy is relative to the stated input rate
    let input = quantity(spec, REQUIREMENT, "input rate").map(|(_, q)| q.si_difference());
    let accuracy = if accuracy.dimension() == Dimension::DIMENSIONLESS {
        match input {
            Some(rate) if rate != 0.0 => (accuracy.si_difference() * rate).abs(),
            _ => {
                return not(
                    "5.3.6.1 gives the accuracy relative to an input rate of zero".to_owned(),
                );
            }
        }
    } else {
        accuracy.si_difference().abs()
    };
    let tolerance = quantity(spec, "12.5.4", "indicated rate tolerance");
    let data_rate = quantity(spec, "X.5.5.6.data_rate", "data rate");
    let Some((rate_filled, data_rate)) = data_rate.filter(|(_, q)| q.si_difference() > 0.0) else {
        return not(
            "no output data rate is stated (X.5.5.6.data_rate): the turn-on record needs one"
                .to_owned(),
        );
    };
    let sample_rate = data_rate.si_difference();
    let t = limit.si_difference();
    let duration = RECORD_LIMITS * t;
    let samples = (duration * sample_rate).round();
    let window = ((READING * t * sample_rate).round() as usize).max(1);
    if samples > MAX_TRIAL_SAMPLES {
        return not(format!(
            "a {} s record at {} Hz has {} samples per trial; the bench simulates at most {}",
            format_sig(duration, 3),
            format_sig(sample_rate, 3),
            format_sig(samples, 2),
            MAX_TRIAL_SAMPLES
        ));
    }
    let setup = SceneParameters::from_spec(spec)
        .map_err(BenchError::from)
        .and_then(|p| Ok((p, Device::from_spec(spec, 1.0 / sample_rate)?)));
    let (params, device) = match setup {
        Ok(s) => s,
        Err(e) => return not(e.to_string()),
    };
    let coefficients: Coefficients = device.coefficients;
    let bias = coefficients.bias.abs();
    if bias >= accuracy {
        return not(format!(
            "the bias limit {} rad/s is not inside the turn-on accuracy {} rad/s: no device at the limits settles",
            format_sig(bias, 3),
            format_sig(accuracy, 3)
        ));
    }
    let table_rate = quantity(spec, "12.5.3", "table rate")
        .map(|(_, q)| q.si_difference())
        .or(input)
        .unwrap_or(0.0);
    let tolerance_si = tolerance.map_or(accuracy, |(_, q)| q.si_difference().abs());
    let scene = Scene::TurnOn {
        table_rate,
        duration,
    };
    let conditions = params.conditions();
    let mut related = vec![
        (accuracy_filled, "output accuracy"),
        (rate_filled, "data rate"),
    ];
    if let Some((f, _)) = tolerance {
        related.push((f, "indicated rate tolerance"));
    }
    let model = format!(
        "every stated term at its limit and a bias excess from {INITIAL_EXCESS} × the accuracy decaying so that the noise-free output meets it at f × the limit (an assumed shape); {} samples at the data rate over {RECORD_LIMITS} × the limit, read as means of {window} samples ({READING} × the limit)",
        samples
    );
    let decades = (INITIAL_EXCESS * accuracy / (accuracy - bias)).ln();
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.6.1", "12.5.3", "12.5.4"],
        symbol: "turn-on time",
        family: FAMILY,
        filled,
        limit,
        related,
        model,
        prepare: Box::new(move |f| {
            let mut c = coefficients.clone();
            c.bias = bias;
            c.turn_on = Some(TurnOnTransient {
                turn_on_time: 0.0,
                bias_step: INITIAL_EXCESS * accuracy,
                time_constant: f * t / decades,
            });
            let simulation = Simulation::new(
                &c,
                &scene,
                &conditions,
                sample_rate,
                Quantization::WhiteAngleNoise,
            )?;
            Ok(Box::new(TurnOnTrial {
                simulation,
                tolerance: tolerance_si,
                window,
            }) as Box<dyn Trial>)
        }),
    })]
}
