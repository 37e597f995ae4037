//! The bias repeatability of 5.3.3.1.1 on the bench: the stated number of repetitions (12.11.3.2)
//! of the static run of 12.11.3.1 ([`StaticRun`]), each reduced by 12.11.4.1.1, their spread by
//! 12.11.4.2 in the statistic the limit is stated as.
//!
//! The device: every stated limit; each run turns the gyro on with a bias DF + σ·z (z a standard
//! normal deviate of the run's setup stream) and is remounted (its own mounting error within the
//! 12.11.3.1 tolerance), its noise from its own streams, the rate random walk and the ramp again
//! from zero. σ makes the stated statistic of the device f × the limit:
//! - 1σ (k σ): σ = f·limit / k; the estimate is k times the sample standard deviation (n − 1) of
//!   the n biases;
//! - peak-to-peak (or maximum spread): the device's peak-to-peak is the expected range of n runs,
//!   d2(n)·σ ([`expected_range`]), so σ = f·limit / d2(n); the estimate is the largest minus the
//!   smallest of the n biases.
//!
//! A document that states no number of repetitions gets a `not_simulated` entry.

use std::sync::Arc;

use rand_distr::{Distribution, StandardNormal};

use super::bias::StaticRun;
use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated, scene_id};
use crate::analysis::sensitivity::spread;
use crate::check::consistency::read::{count, quantity, values};
use crate::model::Coefficients;
use crate::quantity::Statistic;
use crate::spec::{BlankValue, Filled, Spec};

const REQUIREMENT: &str = "5.3.3.1.1";
const PROCEDURE: &str = "12.11.4.2";
const FAMILY: u64 = 10;
/// Most repetitions the bench runs per trial.
pub const MAX_REPETITIONS: f64 = 1000.0;

/// Where a repeatability bench finds its statistic and its number of repetitions.
pub(super) struct Stated<'a> {
    /// The requirement clause and the name of its statistic blank.
    pub requirement: &'a str,
    pub statistic: &'a str,
    /// The statistics the requirement offers, for the reason when none is stated.
    pub kinds: &'a str,
    /// The setup clause that states the repetitions, and the results clause that reduces them.
    pub setup: &'a str,
    pub results: &'a str,
    /// The fewest repetitions the reduction can use.
    pub minimum: u32,
}

/// The stated repeatability statistic and number of repetitions (with its filled blank), or why the
/// bench cannot run.
pub(super) fn stated_repetitions<'s>(
    spec: &'s Spec,
    at: Stated<'s>,
) -> Result<(Repeatability, u32, &'s Filled), String> {
    let stated = values(spec, at.requirement, at.statistic).find_map(|f| match &f.value {
        BlankValue::Statistic(s) => Some(*s),
        _ => None,
    });
    let Some(statistic) = stated.and_then(Repeatability::of) else {
        return Err(match stated {
            None => format!(
                "{} states no {} ({})",
                at.requirement, at.statistic, at.kinds
            ),
            Some(s) => format!("a repeatability stated as {s} is not a spread of runs"),
        });
    };
    match count(spec, at.setup, "number of repetitions") {
        None => Err(format!("{} states no number of repetitions", at.setup)),
        Some((f, n))
            if n.fract() == 0.0 && (f64::from(at.minimum)..=MAX_REPETITIONS).contains(&n) =>
        {
            Ok((statistic, n as u32, f))
        }
        Some((_, n)) => Err(format!(
            "{n} repetitions: {} needs a whole number from {} to {MAX_REPETITIONS} on the bench",
            at.results, at.minimum
        )),
    }
}

/// The expected range of `n` independent standard normal deviates, d2(n) = ∫ [1 − Φ(x)ⁿ −
/// (1 − Φ(x))ⁿ] dx (Tippett, Biometrika 17, 1925; the d2 constant of control-chart tables), by
/// Simpson's rule on [−12, 12] with Φ accumulated by Simpson's rule from the normal density.
pub fn expected_range(n: u32) -> f64 {
    const STEPS: usize = 24_000;
    const LOW: f64 = -12.0;
    let h = 24.0 / STEPS as f64;
    let density = |x: f64| (-0.5 * x * x).exp() / (std::f64::consts::TAU).sqrt();
    // Φ at every grid point: Simpson over each pair of half steps.
    let mut cdf = Vec::with_capacity(STEPS + 1);
    let mut phi = 0.0f64;
    cdf.push(phi);
    for i in 0..STEPS {
        let a = LOW + i as f64 * h;
        phi += h / 6.0 * (density(a) + 4.0 * density(a + 0.5 * h) + density(a + h));
        cdf.push(phi);
    }
    let integrand = |p: f64| 1.0 - p.powi(n as i32) - (1.0 - p).powi(n as i32);
    let mut sum = integrand(cdf[0]) + integrand(cdf[STEPS]);
    for (i, p) in cdf.iter().enumerate().take(STEPS).skip(1) {
        sum += if i % 2 == 1 { 4.0 } else { 2.0 } * integrand(*p);
    }
    sum * h / 3.0
}

/// The statistic a repeatability is stated as, as the bench runs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Repeatability {
    /// k σ: k times the sample standard deviation.
    Sigma(f64),
    /// The largest minus the smallest bias.
    Range,
}

impl Repeatability {
    pub fn of(statistic: Statistic) -> Option<Repeatability> {
        Some(match statistic {
            Statistic::OneSigma => Repeatability::Sigma(1.0),
            Statistic::TwoSigma => Repeatability::Sigma(2.0),
            Statistic::ThreeSigma => Repeatability::Sigma(3.0),
            Statistic::PeakToPeak | Statistic::MaximumSpread => Repeatability::Range,
            _ => return None,
        })
    }

    /// σ of the turn-on bias of a device whose statistic over `n` runs is `value`.
    pub fn sigma(self, value: f64, n: u32) -> f64 {
        match self {
            Repeatability::Sigma(k) => value / k,
            Repeatability::Range => value / expected_range(n),
        }
    }

    /// 12.11.4.2: the statistic of the biases.
    pub fn estimate(self, biases: &[f64]) -> Result<f64, BenchError> {
        let s = spread(biases).map_err(|e| BenchError::Parameter(e.to_string()))?;
        Ok(match self {
            Repeatability::Sigma(k) => k * s.std_dev,
            Repeatability::Range => s.max_spread,
        })
    }
}

/// One trial: n runs, each turned on and mounted anew.
struct RepeatabilityTrial {
    run: Arc<StaticRun>,
    coefficients: Coefficients,
    sigma: f64,
    repetitions: u32,
    statistic: Repeatability,
}

impl Trial for RepeatabilityTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let temperature = self.run.conditions.reference_temperature_c;
        let mut c = self.coefficients.clone();
        let biases = (0..self.repetitions as usize)
            .map(|j| {
                let id = scene_id(id, j);
                let (mut setup, rotation) = self.run.setup(seed, id);
                let z: f64 = StandardNormal.sample(&mut setup);
                c.bias = self.coefficients.bias + self.sigma * z;
                self.run.bias(&c, temperature, rotation, seed, id)
            })
            .collect::<Result<Vec<f64>, BenchError>>()?;
        self.statistic.estimate(&biases)
    }
}

/// The repeatability bench of `spec`, when 5.3.3.1.1 states a repeatability limit and 12.11.3.1
/// sets up the run.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) =
        quantity(spec, REQUIREMENT, "bias repeatability").filter(|(_, q)| q.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    if StaticRun::related(spec).is_empty() {
        return Vec::new();
    }
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let (statistic, n, repetitions) = match stated_repetitions(
        spec,
        Stated {
            requirement: REQUIREMENT,
            statistic: "repeatability statistic",
            kinds: "peak-to-peak or 1σ",
            setup: "12.11.3.2",
            results: "12.11.4.2",
            minimum: 2,
        },
    ) {
        Ok(stated) => stated,
        Err(reason) => return not(reason),
    };
    let run = match StaticRun::from_spec(spec) {
        Ok(run) => Arc::new(run),
        Err(e) => return not(e.to_string()),
    };
    if run.samples() * f64::from(n) > MAX_TRIAL_SAMPLES {
        return not(format!(
            "{n} runs of {} samples exceed the {} samples of one trial",
            run.samples(),
            MAX_TRIAL_SAMPLES
        ));
    }
    let value = limit.si_difference();
    let definition = match statistic {
        Repeatability::Sigma(_) => "σ".to_owned(),
        Repeatability::Range => format!(
            "d2({n})·σ = {}·σ, the expected range of {n} runs",
            crate::quantity::format_sig(expected_range(n), 4)
        ),
    };
    let model = format!(
        "{n} runs, each turned on with the bias DF + σ·z and remounted, the stated statistic {definition} at f × the limit; {}",
        run.model
    );
    let mut related = StaticRun::related(spec);
    related.push((repetitions, "number of repetitions"));
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.3.1.1", "12.11.3.2", "12.11.4.2"],
        symbol: "bias repeatability",
        family: FAMILY,
        filled,
        limit,
        related,
        model,
        prepare: Box::new(move |f| {
            Ok(Box::new(RepeatabilityTrial {
                coefficients: run.coefficients.clone(),
                run: Arc::clone(&run),
                sigma: statistic.sigma(f * value, n),
                repetitions: n,
                statistic,
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;

    const PEAK_TO_PEAK: &str = bench_fixture!(
        "  drift_rate:
    bias:
      limit: 10 deg/h
      repeatability:
        limit: 1 deg/h
        statistic: peak-to-peak
tests:
  drift_rate_series:
    bias:
      classes: [acceptance]
      repeatability:
        classes: [acceptance]
        setup:
          repetitions: 5
    setup:
      orientation: vertical
      duration: 0.1 h
      sample_interval: 1 s
project:
  latitude: 45 deg
"
    );

    #[test]
    fn a_peak_to_peak_device_has_its_expected_range() {
        let spec = crate::spec::load("t.yaml", PEAK_TO_PEAK.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        assert!(bench.model.contains("d2(5)·σ = 2.326·σ"), "{}", bench.model);
        let limit = bench.limit.si_difference();
        let trials = 400u32;
        for f in [0.5, 2.0] {
            let trial = (bench.prepare)(f).unwrap();
            let mean = (0..trials)
                .map(|t| trial.estimate(11, u64::from(t)).unwrap())
                .sum::<f64>()
                / f64::from(trials);
            // The noise-free runs show the turn-on biases divided by 1 + εK0 (1000 ppm), so the
            // mean range is f·limit/1.001. The range of 5 normal deviates has a standard deviation
            // of 0.864σ (the d3 constant), so the mean of 400 ranges has a standard error of
            // 0.0432σ = 1.9 % of d2(5)·σ; four of them bound it.
            let expected = f * limit / 1.001;
            assert!(
                (mean / expected - 1.0).abs() < 4.0 * 0.864 / 20.0 / 2.326,
                "f = {f}: {mean} against {expected}"
            );
        }
    }

    #[test]
    fn expected_ranges_match_the_exact_value_and_the_tables() {
        // d2(2) = 2/√π exactly; d2(5) = 2.326, d2(6) = 2.534, d2(10) = 3.078 to the tables' four
        // digits (half a unit in the last digit).
        assert!((expected_range(2) - 2.0 / std::f64::consts::PI.sqrt()).abs() < 1e-9);
        for (n, d2) in [(5, 2.326), (6, 2.534), (10, 3.078)] {
            assert!((expected_range(n) - d2).abs() <= 5e-4, "d2({n})");
        }
    }

    #[test]
    fn the_statistics_size_the_turn_on_spread() {
        let range = Repeatability::of(Statistic::PeakToPeak).unwrap();
        assert_eq!(range, Repeatability::Range);
        assert!((range.sigma(2.0, 2) - 2.0 / expected_range(2)).abs() < 1e-15);
        assert_eq!(
            Repeatability::of(Statistic::OneSigma)
                .unwrap()
                .sigma(3.0, 6),
            3.0
        );
        assert_eq!(Repeatability::of(Statistic::Maximum), None);
        // 1σ: the sample standard deviation of 1, 2, 3 is 1; the range is 2.
        let biases = [1.0, 2.0, 3.0];
        assert_eq!(Repeatability::Sigma(1.0).estimate(&biases).unwrap(), 1.0);
        assert_eq!(Repeatability::Range.estimate(&biases).unwrap(), 2.0);
    }
}
