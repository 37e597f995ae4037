//! 5.3.4.2 IA misalignment repeatability on the bench: the 12.12.3.1 run ([`AlignmentRun`]) once
//! and then the number of times 12.12.3.2 states, every run reduced by 12.12.4.1, the runs compared
//! by 12.12.4.2 in the statistic the limit is stated as.
//!
//! Reduction. 12.12.4.2 has the repeated angles agree with the first run's within the 5.3.4.2 limit,
//! and 5.3.4.2 states that limit as a statistic of the runs (maximum spread or kσ). The bench
//! computes the statistic over all N = 1 + n runs, the first included: the largest minus the
//! smallest angle for a maximum spread (when it is within the limit, so is every repeated angle's
//! distance from the first), k times the sample standard deviation (N − 1) for kσ. It does so per
//! angle, δ1 and δ2 of 12.12.4.1 (Θy and −Θx of 8.3), and judges the larger of the two: 12.12.4.2
//! compares the misalignment angles, and α = asin √(δ1² + δ2²) alone would not see the
//! misalignment turn about the IRA between runs.
//!
//! The device: every stated limit, its nominal ΘX, ΘY those of the 5.3.4.1 limit (shared equally,
//! as [`crate::device`] shares it, zero without one). Each run moves ΘX and ΘY by independent
//! σ·z (z standard normal deviates of the run's setup stream; remounting and turn-on change the
//! misalignment about its nominal value), with σ such that the stated statistic of each angle is
//! f × the limit:
//! - kσ: σ = f·limit / k;
//! - maximum spread: the device's spread is the expected range of the N runs, d2(N)·σ
//!   ([`expected_range`]), so σ = f·limit / d2(N).
//!
//! The mounting: 12.12.3.2 repeats all of 12.12.3.1, mounting included, and 5.3.4.2 names
//! remounting among the conditions between runs. Each of a run's two positions is mounted with the
//! IRA off perpendicular to the table axis by ε uniform within ± the stated perpendicularity
//! (12.12.3.1). That tilt makes the IRA sense the table rate exactly as a misalignment does, so it
//! adds ε to the position's angle (δ1 or δ2) and is simulated as part of Θy (Θx) of that run. No
//! stated perpendicularity: no mounting error. The project's fixture alignment is the same in every
//! run and drops out of a spread; it is not simulated.
//!
//! Each run is the alignment bench's run (sampled [`super::alignment::SAMPLES_PER_REVOLUTION`]
//! times per revolution, see there), with its noise from its own streams. A document that states no
//! number of repetitions or no statistic gets a `not_simulated` entry.

use std::sync::Arc;

use rand_distr::{Distribution, StandardNormal, StandardUniform};

use super::alignment::{AlignmentRun, SAMPLES_PER_REVOLUTION, measure};
use super::bias_repeatability::{Repeatability, Stated, expected_range, stated_repetitions};
use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated, scene_id};
use crate::check::consistency::read::quantity;
use crate::model::Coefficients;
use crate::quantity::format_sig;
use crate::sim::Simulation;
use crate::sim::rng::{Stream, generator};
use crate::spec::Spec;

const REQUIREMENT: &str = "5.3.4.2";
const PROCEDURE: &str = "12.12.4.2";
const FAMILY: u64 = 12;

/// One trial: the first run and its repetitions, each mounted and turned on anew.
struct RepeatabilityTrial<'a> {
    run: Arc<AlignmentRun<'a>>,
    /// The nominal run's simulation, whose plan every run reuses.
    nominal: Simulation,
    /// σ of each angle's change from run to run (rad).
    sigma: f64,
    /// The 12.12.3.1 perpendicularity (rad), zero where not stated.
    perpendicularity: f64,
    /// Runs, the first included.
    runs: u32,
    statistic: Repeatability,
}

impl RepeatabilityTrial<'_> {
    /// 12.12.4.1 δ1 and δ2 of run `j` of the trial with id `id`.
    fn angles(
        &self,
        c: &mut Coefficients,
        seed: u64,
        id: u64,
        j: usize,
    ) -> Result<[f64; 2], BenchError> {
        let id = scene_id(id, j);
        let mut setup = generator(seed, id, Stream::Setup);
        let zx: f64 = StandardNormal.sample(&mut setup);
        let zy: f64 = StandardNormal.sample(&mut setup);
        let mut tilt = || {
            let u: f64 = StandardUniform.sample(&mut setup);
            self.perpendicularity * (2.0 * u - 1.0)
        };
        let (tilt_initial, tilt_rotated) = (tilt(), tilt());
        let nominal = &self.run.coefficients;
        // δ1 = Θy and δ2 = −Θx (12.12.4.1): each position's tilt enters its own angle.
        c.misalignment_y = nominal.misalignment_y + self.sigma * zy + tilt_initial;
        c.misalignment_x = nominal.misalignment_x + self.sigma * zx - tilt_rotated;
        let simulation = self
            .nominal
            .alike(c, &self.run.scene, &self.run.conditions)?;
        let m = measure(&simulation, self.run.table_rate, seed, id)?;
        Ok([m.delta1, m.delta2])
    }
}

impl Trial for RepeatabilityTrial<'_> {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let mut c = self.run.coefficients.clone();
        let mut delta1 = Vec::with_capacity(self.runs as usize);
        let mut delta2 = Vec::with_capacity(self.runs as usize);
        for j in 0..self.runs as usize {
            let [d1, d2] = self.angles(&mut c, seed, id, j)?;
            delta1.push(d1);
            delta2.push(d2);
        }
        Ok(self
            .statistic
            .estimate(&delta1)?
            .max(self.statistic.estimate(&delta2)?))
    }
}

/// The repeatability bench of `spec`, when 5.3.4.2 states a positive limit.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) = quantity(spec, REQUIREMENT, "misalignment repeatability")
        .filter(|(_, q)| q.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let (statistic, n, repetitions) = match stated_repetitions(
        spec,
        Stated {
            requirement: REQUIREMENT,
            statistic: "statistic",
            kinds: "maximum spread or 1σ",
            setup: "12.12.3.2",
            results: "12.12.4.2",
            minimum: 1,
        },
    ) {
        Ok(stated) => stated,
        Err(reason) => return not(reason),
    };
    let runs = n + 1;
    let run = match AlignmentRun::from_spec(spec) {
        None => {
            return not("12.12.3.1 states no table rate or revolutions to repeat".to_owned());
        }
        Some(Err(reason)) => return not(reason),
        Some(Ok(run)) => run,
    };
    if run.samples * f64::from(runs) > MAX_TRIAL_SAMPLES {
        return not(format!(
            "{runs} runs of {} samples exceed the {} samples of one trial",
            run.samples, MAX_TRIAL_SAMPLES
        ));
    }
    let mounting = quantity(spec, "12.12.3.1", "IRA perpendicularity to the table axis");
    let perpendicularity = mounting.map_or(0.0, |(_, q)| q.si_difference().abs());
    if !perpendicularity.is_finite() {
        return not("the 12.12.3.1 perpendicularity is not finite".to_owned());
    }
    let value = limit.si_difference();
    let definition = match statistic {
        Repeatability::Sigma(_) => "σ".to_owned(),
        Repeatability::Range => format!(
            "d2({runs})·σ = {}·σ, the expected range of {runs} runs",
            format_sig(expected_range(runs), 4)
        ),
    };
    let mounted = if perpendicularity > 0.0 {
        format!(
            "each position mounted within ±{} mrad of perpendicular",
            format_sig(perpendicularity * 1e3, 3)
        )
    } else {
        "no mounting error (no perpendicularity stated)".to_owned()
    };
    let repeated = if n == 1 {
        "1 repetition".to_owned()
    } else {
        format!("{n} repetitions")
    };
    let model = format!(
        "{runs} runs (12.12.3.1 and {repeated}), ΘX and ΘY each moved per run by σ·z about the 5.3.4.1 nominal, the stated statistic {definition} of δ1 and of δ2 at f × the limit, the larger judged; {mounted}; every other stated term at its limit; sampled {SAMPLES_PER_REVOLUTION} times per revolution; fixture alignment not simulated"
    );
    let mut related = run.related.clone();
    if let Some((f, _)) = mounting {
        related.push((f, "IRA perpendicularity to the table axis"));
    }
    related.push((repetitions, "number of repetitions"));
    let run = Arc::new(run);
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.4.2", "12.12.3.2", "12.12.4.2"],
        symbol: "misalignment repeatability",
        family: FAMILY,
        filled,
        limit,
        related,
        model,
        prepare: Box::new(move |f| {
            Ok(Box::new(RepeatabilityTrial {
                nominal: run.simulation(&run.coefficients)?,
                run: Arc::clone(&run),
                sigma: statistic.sigma(f * value, runs),
                perpendicularity,
                runs,
                statistic,
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAXIMUM_SPREAD: &str = bench_fixture!(
        "  input_axis_alignment:
    misalignment:
      limit: 1000 urad
    repeatability:
      limit: 200 urad
      statistic: maximum-spread
tests:
  alignment_series:
    misalignment:
      classes: [acceptance]
    repeatability:
      classes: [qualification]
      setup:
        repetitions: 10
    setup:
      table_rate: 0.1745 rad/s ± 0.00002 rad/s
      revolutions: 2
project:
  latitude: 45 deg
"
    );

    #[test]
    fn a_maximum_spread_device_has_the_expected_range_of_its_runs() {
        let spec = crate::spec::load("t.yaml", MAXIMUM_SPREAD.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        assert!(
            bench.model.contains("d2(11)·σ = 3.173·σ"),
            "{}",
            bench.model
        );
        assert!(bench.model.contains("no mounting error"), "{}", bench.model);
        let run = Arc::new(AlignmentRun::from_spec(&spec).unwrap().unwrap());
        let limit = bench.limit.si_difference();
        let trials = 400u64;
        for f in [0.5, 2.0] {
            let trial = RepeatabilityTrial {
                nominal: run.simulation(&run.coefficients).unwrap(),
                run: Arc::clone(&run),
                sigma: Repeatability::Range.sigma(f * limit, 11),
                perpendicularity: 0.0,
                runs: 11,
                statistic: Repeatability::Range,
            };
            let mut c = run.coefficients.clone();
            let mut sum = 0.0;
            for t in 0..trials {
                let angles: Vec<[f64; 2]> = (0..11)
                    .map(|j| trial.angles(&mut c, 3, t, j).unwrap())
                    .collect();
                for axis in 0..2 {
                    let v: Vec<f64> = angles.iter().map(|a| a[axis]).collect();
                    sum += Repeatability::Range.estimate(&v).unwrap();
                }
            }
            let mean = sum / (2 * trials) as f64;
            // The noise-free runs show sin Θ/(1 + εK0) (εK0 = 1000 ppm), so each angle's range has
            // the mean f·limit/1.001. The range of 11 normal deviates has a standard deviation of
            // 0.787σ (the d3 constant) against its mean 3.173σ, so the mean of 800 independent
            // ranges (two angles of 400 trials) has a standard error of 0.88 %; four bound it.
            let expected = f * limit / 1.001;
            let bound = 4.0 * 0.787 / 3.173 / 800f64.sqrt();
            assert!(
                (mean / expected - 1.0).abs() < bound,
                "f = {f}: {mean} against {expected}"
            );
        }
    }

    #[test]
    fn a_mounting_tilt_enters_its_own_position_alone() {
        let spec = crate::spec::load("t.yaml", MAXIMUM_SPREAD.as_bytes(), Default::default())
            .spec
            .unwrap();
        let run = Arc::new(AlignmentRun::from_spec(&spec).unwrap().unwrap());
        let trial = RepeatabilityTrial {
            nominal: run.simulation(&run.coefficients).unwrap(),
            run: Arc::clone(&run),
            sigma: 0.0,
            perpendicularity: 1e-4,
            runs: 2,
            statistic: Repeatability::Range,
        };
        let mut c = run.coefficients.clone();
        // σ = 0: each angle is the nominal Θ/√2 of the 1000 urad limit, over 1 + εK0, moved by its
        // position's tilt, which lies within ±0.1 mrad.
        let nominal = 1e-3 / std::f64::consts::SQRT_2 / 1.001;
        let mut moved = [false; 2];
        for j in 0..20 {
            let [d1, d2] = trial.angles(&mut c, 1, 0, j).unwrap();
            for (i, d) in [d1, -d2].into_iter().enumerate() {
                // The earth-rate terms sum to zero over whole revolutions; what is left is asin's
                // second order and rounding, far below a micro-radian.
                let tilt = d - nominal;
                assert!(tilt.abs() <= 1e-4 * (1.0 + 1e-3) + 1e-9, "{j}: {d}");
                moved[i] |= tilt.abs() > 1e-6;
            }
        }
        assert_eq!(moved, [true, true]);
    }
}
