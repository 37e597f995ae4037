//! The drift rate temperature ramp sensitivity DṪ of 5.3.3.1.2.d on the bench: the temperature
//! ramp run of 12.11.3.3.2 as stated, reduced as 12.11.4.3.2 reads.
//!
//! The scene: the gyro mounted as 12.11.3.1 states (orientation, the mounting error drawn per run
//! within its tolerance as the static run draws it), held at the start temperature for the
//! stabilization time, then ramped to the end temperature at the stated rate, recorded throughout
//! (8.3 gives the output after warm-up only, so the whole record is after warm-up). The start
//! temperature is drawn uniformly within its stated ± tolerance, as the DT bench draws its set
//! points; the chamber then ramps at the stated rate to the stated end, and the analysis knows only
//! the stated rate.
//!
//! The device: every stated limit (the [`crate::device::Device`]), DṪ = f × the limit. In particular
//! DT of 5.3.3.1.2.b is at its limit where stated, and its DT·(T − T_start) during the ramp is a
//! bias change like DṪ·Ṫ.
//!
//! Reduction (12.11.4.3.2): the stabilized bias is the mean of the stabilization dwell; during the
//! ramp the bias is averaged over [`WINDOWS`] consecutive windows of equal length; the estimate is
//! the largest |window mean − stabilized bias| divided by the stated ramp rate, passed when it is
//! within the limit. The earth rate and every other constant term cancel in the differences.
//!
//! Assumption: 12.11.4.3.2 states no averaging time. In 8.3 DṪ·Ṫ is a step that lasts the whole
//! ramp, so the window length only trades the white noise of each window mean, N/√w, against the
//! time resolution of the largest change; the maximum over W windows inflates the noise by about
//! √(2 ln W) σ (2.1 σ for W = 10), the rate random walk's change K·√t grows with the time t from
//! the stabilization whatever the window, and the linearly rising DT·ΔT is read at the centre of
//! the last window, ΔT·(1 − 1/(2W)) (5 % short for W = 10). Ten windows of a tenth of the ramp each
//! are the choice; the finding states w and what N, B and K give over it beside DṪ·Ṫ at the limit.
//!
//! As written, 12.11.4.3.2 does not remove DT·ΔT: a device at the DT limit shows DT·ΔT/Ṫ of ramp
//! sensitivity before any DṪ, and the finding states that number beside the limit.
//!
//! Reduced cost: the analysis sees only window means, so the run is simulated at
//! [`SAMPLES_PER_WINDOW`] samples per window (never faster than the stated sample interval). The
//! mean of the white rate noise over a window has variance N²/w at any interval and the white angle
//! noise enters by the window's two end values; the random walk's window means keep their variance
//! to O(1/64); the flicker generator keeps its plateau from 16 samples to the record, so the window
//! means of 64 samples see the flicker term as the stated run would. A Markov term is sampled at
//! least eight times per correlation time (as the static run is).

use std::f64::consts::PI;
use std::sync::Arc;

use rand_distr::{Distribution, StandardUniform};

use super::bias::StaticRun;
use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated};
use crate::check::consistency::read::{quantity, show, values};
use crate::device::{Device, SceneParameters};
use crate::model::Coefficients;
use crate::quantity::{CELSIUS_OFFSET, Quantity, format_sig};
use crate::sim::{Conditions, Orientation, Quantization, Scene, Simulation, TemperatureLeg};
use crate::spec::{BlankValue, Filled, Spec};

const REQUIREMENT: &str = "5.3.3.1.2.d";
const PROCEDURE: &str = "12.11.4.3";
const FAMILY: u64 = 18;

/// Averaging windows over the ramp (the assumption of the module doc).
pub const WINDOWS: usize = 10;
/// Simulated samples per averaging window (at most; fewer where the stated interval is longer).
pub const SAMPLES_PER_WINDOW: f64 = 64.0;

/// One degree per hour in rad/s, for the noise figures of the finding.
const DEG_PER_HOUR: f64 = PI / 180.0 / 3600.0;

/// The stated 12.11.3.3.2 run (°C, s, °C/s).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Ramp {
    stabilization: f64,
    start_c: f64,
    minus: f64,
    plus: f64,
    end_c: f64,
    /// The stated ramp rate (magnitude, K/s).
    rate: f64,
}

impl Ramp {
    /// The ramp's duration from the nominal start (s).
    fn duration(&self) -> f64 {
        (self.end_c - self.start_c).abs() / self.rate
    }
}

/// The filled blanks of 12.11.3.3.2: the run, with the start and rate blanks (for the finding).
type Stated<'a> = (Ramp, &'a Filled, &'a Filled, &'a Quantity);

/// The 12.11.3.3.2 run of `spec`, or why it cannot be simulated.
fn stated_ramp(spec: &Spec) -> Result<Stated<'_>, String> {
    let start = values(spec, "12.11.3.3.2", "start temperature").find_map(|f| match &f.value {
        BlankValue::Tolerance(t) => Some((f, t)),
        _ => None,
    });
    let stabilization = quantity(spec, "12.11.3.3.2", "stabilization time");
    let end = quantity(spec, "12.11.3.3.2", "ramp end temperature");
    let rate = quantity(spec, "12.11.3.3.2", "ramp rate");
    let (Some((start_f, start)), Some((_, stabilization)), Some((_, end)), Some((rate_f, rate))) =
        (start, stabilization, end, rate)
    else {
        return Err(
            "12.11.3.3.2 states no temperature ramp (stabilization time, start temperature, end temperature and rate)"
                .to_owned(),
        );
    };
    let ramp = Ramp {
        stabilization: stabilization.si_difference(),
        start_c: start.nominal.si() - CELSIUS_OFFSET,
        minus: start.minus_si(),
        plus: start.plus_si(),
        end_c: end.si() - CELSIUS_OFFSET,
        rate: rate.si_difference().abs(),
    };
    let finite = [
        ramp.stabilization,
        ramp.start_c,
        ramp.minus,
        ramp.plus,
        ramp.end_c,
        ramp.rate,
    ]
    .iter()
    .all(|v| v.is_finite());
    if !(finite && ramp.stabilization > 0.0 && ramp.rate > 0.0) {
        return Err(
            "the 12.11.3.3.2 stabilization time and ramp rate must be positive and finite"
                .to_owned(),
        );
    }
    if ramp.end_c - ramp.start_c <= ramp.plus && ramp.start_c - ramp.end_c <= ramp.minus {
        return Err(
            "the 12.11.3.3.2 end temperature lies within the start temperature's tolerance: no ramp"
                .to_owned(),
        );
    }
    Ok((ramp, start_f, rate_f, rate))
}

/// The ramp run of one trial, reduced by 12.11.4.3.2.
struct RampTrial {
    run: Arc<StaticRun>,
    coefficients: Coefficients,
    orientation: Orientation,
    ramp: Ramp,
    interval: f64,
}

impl Trial for RampTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let (mut setup, rotation) = self.run.setup(seed, id);
        let u: f64 = StandardUniform.sample(&mut setup);
        let r = &self.ramp;
        let start_c = r.start_c - r.minus + (r.minus + r.plus) * u;
        let scene = Scene::Temperature {
            orientation: self.orientation,
            legs: vec![
                TemperatureLeg::Dwell {
                    duration: r.stabilization,
                },
                TemperatureLeg::Ramp {
                    to_c: r.end_c,
                    rate: r.rate,
                },
            ],
        };
        let conditions = Conditions {
            temperature_c: start_c,
            ..self.run.conditions.clone()
        };
        let simulation = Simulation::misaligned(
            &self.coefficients,
            &scene,
            &conditions,
            1.0 / self.interval,
            Quantization::WhiteAngleNoise,
            rotation,
        )?;
        let (mut dwell, mut ramp) = (Vec::new(), Vec::new());
        simulation.run(seed, id, 4096, |chunk| {
            for s in chunk {
                let record = if s.segment == 0 {
                    &mut dwell
                } else {
                    &mut ramp
                };
                record.push(s.rate);
            }
            Ok::<(), std::convert::Infallible>(())
        })?;
        largest_change(&dwell, &ramp)
            .map(|change| change / r.rate)
            .ok_or_else(|| {
                BenchError::Parameter(format!(
                    "the ramp run has {} stabilization and {} ramp samples: fewer than one per window",
                    dwell.len(),
                    ramp.len()
                ))
            })
    }
}

/// 12.11.4.3.2: the largest |mean of a ramp window − mean of the stabilization| over the
/// [`WINDOWS`] consecutive windows of `ramp` (window k holds samples ⌊k·n/W⌋ to ⌊(k+1)·n/W⌋);
/// `None` without a stabilization sample or with fewer ramp samples than windows.
fn largest_change(dwell: &[f64], ramp: &[f64]) -> Option<f64> {
    if dwell.is_empty() || ramp.len() < WINDOWS {
        return None;
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let stabilized = mean(dwell);
    let n = ramp.len();
    (0..WINDOWS)
        .map(|k| (mean(&ramp[k * n / WINDOWS..(k + 1) * n / WINDOWS]) - stabilized).abs())
        .reduce(f64::max)
}

/// The DṪ bench of `spec`, when 5.3.3.1.2.d states a limit (not simulated without the 12.11.3.3.2
/// ramp, or without the 12.11.3.1 run that sets up its mounting and sample interval).
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) = quantity(spec, REQUIREMENT, "temperature ramp sensitivity") else {
        return Vec::new();
    };
    let not = |reason: String| not_simulated(REQUIREMENT, PROCEDURE, reason);
    let rate_limit = limit.si_difference();
    if !(rate_limit.is_finite() && rate_limit > 0.0) {
        return not("a ramp sensitivity limit of zero has no fractions to simulate".to_owned());
    }
    let (ramp, start_f, rate_f, rate_q) = match stated_ramp(spec) {
        Ok(stated) => stated,
        Err(reason) => return not(reason),
    };
    let run = match StaticRun::from_spec(spec) {
        Ok(run) => Arc::new(run),
        Err(e) => return not(e.to_string()),
    };
    let Some((_, tau0)) = quantity(spec, "12.11.3.1", "sample interval") else {
        return not("12.11.3.1 states no sample interval".to_owned());
    };
    let tau0 = tau0.si_difference();
    let orientation = match SceneParameters::from_spec(spec) {
        Ok(p) => p.orientation.unwrap_or(Orientation::IraUp),
        Err(e) => return not(e.to_string()),
    };
    // The shortest ramp (from the start tolerance's far end) still needs one sample per window.
    let shortest = ((ramp.end_c - ramp.start_c).abs() - ramp.minus.max(ramp.plus)) / ramp.rate;
    let window = ramp.duration() / WINDOWS as f64;
    if tau0 * WINDOWS as f64 > shortest {
        return not(format!(
            "the 12.11.3.1 sample interval {} s is longer than one of the {WINDOWS} averaging windows of the {} s ramp",
            format_sig(tau0, 3),
            format_sig(shortest, 3)
        ));
    }
    let stated_device = match Device::from_spec(spec, tau0) {
        Ok(d) => d,
        Err(e) => return not(e.to_string()),
    };
    let markov = stated_device
        .coefficients
        .noise
        .markov
        .iter()
        .filter(|m| m.qc > 0.0)
        .map(|m| m.tc / 8.0)
        .fold(f64::INFINITY, f64::min);
    let interval = (window / SAMPLES_PER_WINDOW).min(markov).max(tau0);
    let longest = ramp.stabilization + ramp.duration() + ramp.minus.max(ramp.plus) / ramp.rate;
    let samples = (longest / interval).ceil();
    if samples > MAX_TRIAL_SAMPLES {
        return not(format!(
            "the ramp run needs {} samples; one trial simulates at most {}",
            format_sig(samples, 2),
            MAX_TRIAL_SAMPLES
        ));
    }
    if ramp.stabilization < interval {
        return not(format!(
            "the {} s stabilization is shorter than one simulated sample ({} s)",
            format_sig(ramp.stabilization, 3),
            format_sig(interval, 3)
        ));
    }
    let device = match Device::from_spec(spec, interval) {
        Ok(d) => d,
        Err(e) => return not(e.to_string()),
    };
    let noise = &device.coefficients.noise;
    let rate_text = rate_q.to_string();
    // What the stated white noise and rate random walk give over the windows (the assumption).
    let mut spread = Vec::new();
    if noise.n > 0.0 {
        spread.push(format!(
            "N/√w = {} deg/h per window",
            format_sig(noise.n / window.sqrt() / DEG_PER_HOUR, 2)
        ));
    }
    if noise.b > 0.0 {
        // The flicker floor of the Allan deviation of 12.11.4.1.2 b): √(2 ln 2/π)·B = 0.664·B.
        spread.push(format!(
            "the flicker floor 0.664·B = {} deg/h",
            format_sig(0.664 * noise.b / DEG_PER_HOUR, 2)
        ));
    }
    if noise.k > 0.0 {
        spread.push(format!(
            "K·√T = {} deg/h over the ramp",
            format_sig(noise.k * ramp.duration().sqrt() / DEG_PER_HOUR, 2)
        ));
    }
    let spread = if spread.is_empty() {
        String::new()
    } else {
        format!(": {}", spread.join(", "))
    };
    let mut model = format!(
        "DṪ = f × the limit (DṪ·Ṫ = {} deg/h at the limit); {} min at the start temperature (drawn within {} to {} °C), then ramped to {} °C at {rate_text} ({} min); the bias averaged over {WINDOWS} windows of {} s, an assumed averaging time (12.11.4.3.2 states none){spread}; its largest change from the stabilization mean divided by {rate_text}; every other stated term at its limit; simulated every {} s ({} samples)",
        format_sig(rate_limit * ramp.rate / DEG_PER_HOUR, 3),
        format_sig(ramp.stabilization / 60.0, 3),
        format_sig(ramp.start_c - ramp.minus, 3),
        format_sig(ramp.start_c + ramp.plus, 3),
        format_sig(ramp.end_c, 3),
        format_sig(ramp.duration() / 60.0, 3),
        format_sig(window, 3),
        format_sig(interval, 3),
        format_sig(
            ((ramp.stabilization + ramp.duration()) / interval).round(),
            3
        ),
    );
    let dt = device.coefficients.drift_temperature;
    let mut related = vec![(start_f, "12.11.3.3.2 ramp"), (rate_f, "ramp rate")];
    if dt != 0.0
        && let Some((dt_f, dt_q)) = quantity(spec, "5.3.3.1.2.b", "temperature sensitivity")
    {
        let swing = (ramp.end_c - ramp.start_c).abs();
        let charged = dt.abs() * swing / ramp.rate;
        // In the limit's unit; whole numbers above 1000 in full (1875, not 1.87e3).
        let shown = charged / limit.unit.si_factor();
        let shown = if (1e3..1e15).contains(&shown) {
            format!("{shown:.0} {}", limit.unit)
        } else {
            show(charged, &limit.unit)
        };
        model.push_str(&format!(
            "; 12.11.4.3.2 as written does not remove DT·ΔT: the DT limit {dt_q} over the {} °C ramp at {rate_text} alone charges {shown} to the ramp sensitivity, {} × its limit {limit}",
            format_sig(swing, 3),
            format_sig(charged / rate_limit, 3),
        ));
        related.push((dt_f, "5.3.3.1.2.b DT"));
    }
    related.extend(StaticRun::related(spec));
    let coefficients = device.coefficients;
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.3.1.2.d", "12.11.3.3.2", "12.11.4.3.2"],
        symbol: "DṪ",
        family: FAMILY,
        filled,
        limit,
        related,
        model,
        prepare: Box::new(move |f| {
            let mut coefficients = coefficients.clone();
            coefficients.drift_temperature_rate = f * rate_limit;
            Ok(Box::new(RampTrial {
                run: Arc::clone(&run),
                coefficients,
                orientation,
                ramp,
                interval,
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A noise-free gyro on a 1 h stabilization and a 50 min ramp from 25 to 75 °C at 1 °C/min.
    const EXACT: &str = bench_fixture!(
        "  drift_rate:
    environmental:
      temperature_ramp:
        limit: 100 (deg/h)/(degC/s)
tests:
  drift_rate_series:
    bias:
      sensitivities:
        classes: [qualification]
        setup:
          ramp:
            stabilization: 60 min
            start: 25 degC ± 0 degC
            end: 75 degC
            rate: 1 degC/min
    setup:
      orientation: vertical
      duration: 1 h
      sample_interval: 1 s
project:
  latitude: 45 deg
"
    );

    fn bench_of(text: &str) -> (Spec, f64) {
        let spec = crate::spec::load("t.yaml", text.as_bytes(), Default::default())
            .spec
            .unwrap();
        let limit = quantity(&spec, REQUIREMENT, "temperature ramp sensitivity")
            .unwrap()
            .1
            .si_difference();
        (spec, limit)
    }

    #[test]
    fn the_noise_free_device_reports_its_ramp_sensitivity() {
        let (spec, limit) = bench_of(EXACT);
        let bench = benches(&spec).pop().unwrap().unwrap();
        for f in [0.5, 2.0] {
            let estimate = (bench.prepare)(f).unwrap().estimate(0, 0).unwrap();
            // 8.3: the indicated rate is (I + DF + DṪ·Ṫ)/(1 + εK0) with εK0 = 1000 ppm; the earth
            // rate cancels in the change, DṪ·Ṫ is the same in every window, so the estimate is
            // DṪ/1.001 to rounding.
            let expected = f * limit / 1.001;
            assert!(
                (estimate / expected - 1.0).abs() < 1e-9,
                "f = {f}: {estimate} against {expected}"
            );
        }
    }

    #[test]
    fn the_literal_reduction_charges_dt_times_the_swing_to_the_ramp_rate() {
        let text = EXACT.replace(
            "    environmental:\n",
            "    environmental:\n      temperature:\n        limit: 0.25 (deg/h)/degC\n",
        );
        let (spec, limit) = bench_of(&text);
        let bench = benches(&spec).pop().unwrap().unwrap();
        assert!(
            bench.model.contains("does not remove DT·ΔT")
                && bench.model.contains(
                    "charges 750 (deg/h)/(degC/s) to the ramp sensitivity, 7.50 × its limit"
                ),
            "{}",
            bench.model
        );
        let estimate = (bench.prepare)(1.0).unwrap().estimate(0, 0).unwrap();
        // The last window's mean temperature lies ΔT·(1 − 1/(2W)) above the start, to within one
        // sample's ramp (1 °C/min × the simulated interval, 3000 s/640 = 4.7 s: 0.08 °C) of the
        // window's discrete sample times; divided by Ṫ = 1/60 °C/s and by 1 + εK0 = 1.001.
        let dt = 0.25 * DEG_PER_HOUR;
        let rate = 1.0 / 60.0;
        let swing = 50.0 * (1.0 - 0.5 / WINDOWS as f64);
        let expected = (limit + dt * swing / rate) / 1.001;
        let tolerance = dt * (3000.0 / 640.0 * rate) / rate / 1.001;
        assert!(
            (estimate - expected).abs() <= tolerance,
            "{estimate} against {expected} ± {tolerance}"
        );
    }

    #[test]
    fn the_largest_change_is_read_over_ten_windows() {
        // A step of 3 in the fourth window's samples only: its mean moves by 3·(2/4) = 1.5.
        let mut ramp = vec![1.0; 40];
        ramp[12] = 4.0;
        ramp[13] = 4.0;
        assert_eq!(largest_change(&[1.0, 1.0], &ramp), Some(1.5));
        assert_eq!(largest_change(&[], &ramp), None);
        assert_eq!(largest_change(&[1.0], &ramp[..9]), None);
    }
}
