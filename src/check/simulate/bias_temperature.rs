//! The drift rate temperature sensitivity DT of 5.3.3.1.2.b on the bench: the static run of
//! 12.11.3.1 ([`StaticRun`]) at the first and every additional temperature of 12.11.3.3.1, each
//! reduced by 12.11.4.1.1, DT̂ the least-squares slope of bias over the set-point temperatures
//! (12.11.4.3.1).
//!
//! The device: every stated limit, DT = f × the limit (8.3: DT·ΔT from the reference temperature
//! of 5.3.2.2.1, 25 °C where none is stated); the scale factor temperature sensitivity εT also acts
//! on the earth rate and the bias at each temperature, as 8.3 has it.
//!
//! Each temperature is its own run, stabilized (constant temperature, nothing of the transition
//! simulated) and mounted anew, its noise from its own streams: what 12.11.4.3.1 sees is one bias
//! per temperature. The set-point tolerance is drawn: each run's temperature is uniform within its
//! stated ± tolerance, while the slope is fitted against the set points, as the analysis knows only
//! those.

use std::sync::Arc;

use rand_distr::{Distribution, StandardUniform};

use super::bias::StaticRun;
use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated, scene_id};
use crate::analysis::sensitivity::least_squares_sensitivity;
use crate::check::consistency::read::{quantity, values};
use crate::model::Coefficients;
use crate::quantity::format_sig;
use crate::spec::{BlankValue, Filled, Spec};

const REQUIREMENT: &str = "5.3.3.1.2.b";
const PROCEDURE: &str = "12.11.4.3";
const FAMILY: u64 = 11;

/// One 12.11.3.3.1 temperature: the set point and its tolerance below and above (°C).
#[derive(Clone, Copy, Debug, PartialEq)]
struct SetPoint {
    nominal_c: f64,
    minus: f64,
    plus: f64,
}

/// The 12.11.3.3.1 temperatures of `spec`, the first one first, with the first one's filled blank.
fn set_points(spec: &Spec) -> (Option<&Filled>, Vec<SetPoint>) {
    let mut first = None;
    let mut out = Vec::new();
    for blank in ["first stabilization temperature", "additional temperature"] {
        for f in values(spec, "12.11.3.3.1", blank) {
            if let BlankValue::Tolerance(t) = &f.value {
                first.get_or_insert(f);
                out.push(SetPoint {
                    nominal_c: t.nominal.si() - 273.15,
                    minus: t.minus_si(),
                    plus: t.plus_si(),
                });
            }
        }
    }
    (first, out)
}

/// One trial: a run at each temperature, the slope of their biases.
struct TemperatureTrial {
    run: Arc<StaticRun>,
    coefficients: Coefficients,
    points: Vec<SetPoint>,
}

impl Trial for TemperatureTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let biases = self
            .points
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let id = scene_id(id, k);
                let (mut setup, rotation) = self.run.setup(seed, id);
                let u: f64 = StandardUniform.sample(&mut setup);
                let actual = p.nominal_c - p.minus + (p.minus + p.plus) * u;
                self.run
                    .bias(&self.coefficients, actual, rotation, seed, id)
            })
            .collect::<Result<Vec<f64>, BenchError>>()?;
        let nominal: Vec<f64> = self.points.iter().map(|p| p.nominal_c).collect();
        least_squares_sensitivity(&nominal, &biases)
            .map(f64::abs)
            .map_err(|e| BenchError::Parameter(e.to_string()))
    }
}

/// The DT bench of `spec`, when 5.3.3.1.2.b states a limit (not simulated without the temperatures
/// of 12.11.3.3.1).
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) = quantity(spec, REQUIREMENT, "temperature sensitivity")
        .filter(|(_, q)| q.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let (first, points) = set_points(spec);
    let Some(first) = first else {
        return not("12.11.3.3.1 states no test temperatures".to_owned());
    };
    if points
        .iter()
        .any(|p| !(p.nominal_c.is_finite() && p.minus.is_finite() && p.plus.is_finite()))
    {
        return not("a 12.11.3.3.1 temperature is not finite".to_owned());
    }
    let lowest = points
        .iter()
        .map(|p| p.nominal_c)
        .fold(f64::INFINITY, f64::min);
    let highest = points
        .iter()
        .map(|p| p.nominal_c)
        .fold(f64::NEG_INFINITY, f64::max);
    if highest <= lowest {
        return not(
            "12.11.3.3.1 states fewer than two different temperatures: no slope".to_owned(),
        );
    }
    let run = match StaticRun::from_spec(spec) {
        Ok(run) => Arc::new(run),
        Err(e) => return not(e.to_string()),
    };
    if run.samples() * points.len() as f64 > MAX_TRIAL_SAMPLES {
        return not(format!(
            "{} runs of {} samples exceed the {} samples of one trial",
            points.len(),
            run.samples(),
            MAX_TRIAL_SAMPLES
        ));
    }
    let dt = limit.si_difference();
    let model = format!(
        "DT = f × the limit; one stabilized run at each of {} temperatures ({} to {} °C), each drawn within its set-point tolerance and mounted anew; {}",
        points.len(),
        format_sig(lowest, 3),
        format_sig(highest, 3),
        run.model
    );
    let mut related = vec![(first, "12.11.3.3.1 temperatures")];
    related.extend(StaticRun::related(spec));
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.3.1.2.b", "12.11.3.3.1", "12.11.4.3.1"],
        symbol: "DT",
        family: FAMILY,
        filled,
        limit,
        related,
        model,
        prepare: Box::new(move |f| {
            let mut coefficients = run.coefficients.clone();
            coefficients.drift_temperature = f * dt;
            Ok(Box::new(TemperatureTrial {
                run: Arc::clone(&run),
                coefficients,
                points: points.clone(),
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXACT: &str = bench_fixture!(
        "  drift_rate:
    bias:
      limit: 10 deg/h
    environmental:
      temperature:
        limit: 0.2 (deg/h)/degC
tests:
  drift_rate_series:
    bias:
      classes: [acceptance]
      sensitivities:
        classes: [acceptance]
        setup:
          temperature:
            first: 25 degC ± 0 degC
            additional:
              - -40 degC ± 0 degC
              - 70 degC ± 0 degC
    setup:
      orientation: vertical
      duration: 0.1 h
      sample_interval: 1 s
project:
  latitude: 45 deg
"
    );

    #[test]
    fn the_noise_free_device_reports_its_temperature_sensitivity() {
        let spec = crate::spec::load("t.yaml", EXACT.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        let limit = bench.limit.si_difference();
        for f in [0.5, 2.0] {
            let estimate = (bench.prepare)(f).unwrap().estimate(0, 0).unwrap();
            // 8.3: each run indicates (I + DF + DT·ΔT)/(1 + εK0) with εK0 = 1000 ppm and no εT
            // stated, so the slope over the exact set points is DT/1.001, to rounding.
            let expected = f * limit / 1.001;
            assert!(
                (estimate / expected - 1.0).abs() < 1e-9,
                "f = {f}: {estimate} against {expected}"
            );
        }
    }
}
