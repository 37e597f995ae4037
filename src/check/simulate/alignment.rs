//! The 12.12 misalignment test on the bench: the IA misalignment α of 5.3.4.1 through the two fixture
//! positions and ± table rates of 12.12.3.1, reduced by 12.12.4.1. The device has every stated limit;
//! its misalignment is f·α, shared equally between ΘX and ΘY as [`crate::device`] shares it.
//!
//! The mean indicated rate of each (position, direction) enters 12.12.4.1 with the nominal scale
//! factor (the indicated rate is the output over the nominal S0, so S = 1 in rate units); the 12.9
//! scale factor error of a few ppm changes α̂ by as little. The fixture and mounting alignment are not
//! simulated: `testability/misalignment-fixture` weighs them analytically.
//!
//! Reduction: only segment means enter the analysis, so the run is sampled at
//! [`SAMPLES_PER_REVOLUTION`] samples per table revolution. The mean of the simulated white rate noise
//! over a segment has variance N²/T for any sample interval, white angle noise contributes its two end
//! values alone, and the earth-rate components that turn with the table average to zero over whole
//! revolutions sampled at four or more evenly spaced points per turn.

use std::f64::consts::{SQRT_2, TAU};

use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated};
use crate::analysis::misalignment::{Misalignment, PositionOutputs, input_axis_misalignment};
use crate::check::consistency::read::{count, quantity, values};
use crate::device::{Device, SceneParameters};
use crate::model::Coefficients;
use crate::quantity::format_sig;
use crate::sim::{Conditions, Quantization, Scene, Simulation};
use crate::spec::{BlankValue, Filled, Spec};

/// Samples per table revolution of the simulated run.
pub const SAMPLES_PER_REVOLUTION: f64 = 4.0;

const PROCEDURE: &str = "12.12";
const REQUIREMENT: &str = "5.3.4.1";
const FAMILY: u64 = 5;

/// 12.12.4.1: δ1, δ2 and α of one run of `simulation` (the 12.12.3.1 scene at `table_rate`), its
/// noise from the streams of trial id `id`.
pub(super) fn measure(
    simulation: &Simulation,
    table_rate: f64,
    seed: u64,
    id: u64,
) -> Result<Misalignment, BenchError> {
    // [position 0, 90] × [positive, negative]: sum and count of the indicated rate.
    let mut sums = [[(0.0f64, 0usize); 2]; 2];
    simulation.run(seed, id, 4096, |chunk| {
        for s in chunk {
            let p = usize::from(s.position == Some(90));
            let d = usize::from(s.direction == Some('-'));
            sums[p][d].0 += s.rate;
            sums[p][d].1 += 1;
        }
        Ok::<(), std::convert::Infallible>(())
    })?;
    let mean = |(s, n): (f64, usize)| s / n.max(1) as f64;
    let position = |p: [(f64, usize); 2]| PositionOutputs {
        positive: mean(p[0]),
        negative: mean(p[1]),
    };
    Ok(input_axis_misalignment(
        position(sums[0]),
        position(sums[1]),
        1.0,
        table_rate,
    )?)
}

/// One run of both positions through 12.12.4.1.
struct AlignmentTrial {
    simulation: Simulation,
    table_rate: f64,
}

impl Trial for AlignmentTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        Ok(measure(&self.simulation, self.table_rate, seed, id)?.alpha)
    }
}

/// The 12.12.3.1 positive table rate (the nominal of a toleranced value).
fn table_rate(spec: &Spec) -> Option<(&Filled, f64)> {
    values(spec, "12.12.3.1", "positive table rate").find_map(|f| match &f.value {
        BlankValue::Tolerance(t) => Some((f, t.nominal.si_difference())),
        BlankValue::Quantity(q) => Some((f, q.si_difference())),
        _ => None,
    })
}

/// The 12.12.3.1 run as stated: the device at every stated limit in the two positions and ± table
/// rates, sampled [`SAMPLES_PER_REVOLUTION`] times per revolution.
pub(super) struct AlignmentRun<'a> {
    /// The device at every stated limit, at the simulated interval.
    pub coefficients: Coefficients,
    pub conditions: Conditions,
    pub scene: Scene,
    /// The simulated sample rate (Hz).
    pub sample_rate: f64,
    /// The positive table rate θ̇ (rad/s).
    pub table_rate: f64,
    /// Samples of one run (four segments).
    pub samples: f64,
    /// The stated table rate and revolutions, for a finding's related locations.
    pub related: Vec<(&'a Filled, &'static str)>,
}

impl<'a> AlignmentRun<'a> {
    /// The stated run of `spec`: `None` when 12.12.3.1 states neither a table rate nor a number of
    /// revolutions, else the run or why it cannot be simulated.
    pub fn from_spec(spec: &'a Spec) -> Option<Result<AlignmentRun<'a>, String>> {
        let revolutions = count(spec, "12.12.3.1", "number of revolutions");
        if table_rate(spec).is_none() && revolutions.is_none() {
            return None;
        }
        Some(Self::stated(spec, revolutions))
    }

    fn stated(
        spec: &'a Spec,
        revolutions: Option<(&'a Filled, f64)>,
    ) -> Result<AlignmentRun<'a>, String> {
        let Some((rate_filled, rate)) = table_rate(spec).filter(|(_, r)| r.is_finite() && *r > 0.0)
        else {
            return Err("12.12.3.1 states no positive table rate".to_owned());
        };
        let turns = match revolutions {
            Some((_, n)) if n.is_finite() && n > 0.0 => n,
            _ => return Err("12.12.3.1 states no positive number of revolutions".to_owned()),
        };
        // Two positions × two directions of `turns` revolutions each.
        let samples = 4.0 * (SAMPLES_PER_REVOLUTION * turns).round();
        if samples > MAX_TRIAL_SAMPLES {
            return Err(format!(
                "{turns} revolutions need {} samples per trial at {} per revolution; the bench simulates at most {}",
                format_sig(samples, 2),
                SAMPLES_PER_REVOLUTION,
                MAX_TRIAL_SAMPLES
            ));
        }
        let sample_rate = SAMPLES_PER_REVOLUTION * rate / TAU;
        let params = SceneParameters::from_spec(spec).map_err(|e| e.to_string())?;
        let device = Device::from_spec(spec, 1.0 / sample_rate).map_err(|e| e.to_string())?;
        let mut related = vec![(rate_filled, "positive table rate")];
        if let Some((f, _)) = revolutions {
            related.push((f, "number of revolutions"));
        }
        Ok(AlignmentRun {
            coefficients: device.coefficients,
            conditions: params.conditions(),
            scene: Scene::Misalignment {
                table_rate: rate,
                revolutions: turns,
            },
            sample_rate,
            table_rate: rate,
            samples,
            related,
        })
    }

    /// The run's simulation of the device `c`.
    pub fn simulation(&self, c: &Coefficients) -> Result<Simulation, BenchError> {
        Ok(Simulation::new(
            c,
            &self.scene,
            &self.conditions,
            self.sample_rate,
            Quantization::WhiteAngleNoise,
        )?)
    }
}

/// The misalignment bench of `spec`, when 5.3.4.1 is stated and the 12.12.3.1 run set up (its table
/// rate or revolutions stated).
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) =
        quantity(spec, REQUIREMENT, "misalignment").filter(|(_, q)| q.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    let run = match AlignmentRun::from_spec(spec) {
        None => return Vec::new(),
        Some(Err(reason)) => return not_simulated(REQUIREMENT, PROCEDURE, reason),
        Some(Ok(run)) => run,
    };
    let alpha = limit.si_difference();
    let model = format!(
        "every stated term at its limit, ΘX = ΘY = f·α/√2; sampled {} times per revolution; fixture alignment not simulated",
        SAMPLES_PER_REVOLUTION
    );
    let related = run.related.clone();
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.4.1", "12.12.3.1", "12.12.4.1"],
        symbol: "IA misalignment",
        family: FAMILY,
        filled,
        limit,
        related,
        model,
        prepare: Box::new(move |f| {
            let mut c = run.coefficients.clone();
            c.misalignment_x = f * alpha / SQRT_2;
            c.misalignment_y = f * alpha / SQRT_2;
            Ok(Box::new(AlignmentTrial {
                simulation: run.simulation(&c)?,
                table_rate: run.table_rate,
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::simulate::{FRACTIONS, NOISE_FREE};

    #[test]
    fn the_noise_free_device_reports_its_misalignment() {
        let spec = crate::spec::load("t.yaml", NOISE_FREE.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        let alpha = bench.limit.si_difference();
        // 8.3: the indicated rate is (I + D)/(1 + εK) with the stated εK0 = +1000 ppm, so
        // 12.12.4.1 sees δ = Θ/(1 + εK0) in each position; the earth-rate terms that turn with the
        // table sum to zero over the whole revolutions. What is left is asin's second order,
        // α̂/sin α̂ − 1 ≤ α̂²/6, and rounding.
        for f in FRACTIONS {
            let trial = (bench.prepare)(f).unwrap();
            let estimate = trial.estimate(0, 0).unwrap();
            let expected = f * alpha / 1.001;
            let tolerance = expected * expected / 6.0 + 1e-12;
            assert!(
                (estimate / expected - 1.0).abs() <= tolerance,
                "f = {f}: {estimate} against {expected}"
            );
        }
    }
}
