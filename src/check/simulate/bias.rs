//! The bias DF of 5.3.3.1.1 on the bench: the static run of 12.11.3.1 as stated (record length,
//! sample interval, orientation, latitude, orientation tolerance), reduced by 12.11.4.1.1 (the mean
//! indicated rate less the earth-rate component along the stated IRA direction). The shared
//! [`StaticRun`] is also the run of the repeatability and temperature benches (`bias_*.rs`).
//!
//! The device: every stated limit (the [`Device`]); its DF is f × the bias limit. The true bias is
//! DF, the bias at the start of the run: the rate random walk and the rate ramp start from zero
//! there, so their mean over the run (σ = K·√(T/3), R·T/2) is drift the run adds to the estimate,
//! as are the flicker and Markov terms' run means and any term the mounting excites (Da·g along a
//! vertical IRA, the cross-axis earth rate through ΘX, ΘY).
//!
//! The mounting: each run draws its fixture's error from the orientation tolerance δ of 12.11.3.1,
//! the IRA tilted by r at azimuth a about its stated direction with r = δ·√u and a uniform (the
//! tilt uniform over the disc of radius δ), and simulates that mounting; the analysis removes the
//! earth rate of the stated direction, so the tilt errs by about Ω_E·r times the earth rate's
//! component across the IRA. No stated tolerance: no mounting error.
//!
//! Reduction: 12.11.4.1.1 sees only the mean of the record, so a record of more than
//! [`SAMPLES`] samples is simulated at the interval T/[`SAMPLES`]. The mean of the simulated white
//! rate noise has variance N²/T for any interval; white angle noise enters only by its two end
//! values; the ramp's mean is R·T/2; the random walk's mean has variance K²T/3·(1 + O(1/M)) for M
//! samples; the flicker generator's plateau reaches the record's largest cluster time at any
//! interval, so the slow poles that make the flicker term's run mean are kept. A Markov term is
//! sampled at least eight times per correlation time Tc (up to [`HARD_CAP`] samples): the variance
//! of the mean of its point samples at interval Δ is that of the continuous mean times
//! x·coth x, x = Δ/(2Tc), within 0.2 % for Δ ≤ Tc/8.

use std::f64::consts::TAU;
use std::sync::Arc;

use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardUniform};

use super::{Bench, BenchError, Candidate, Trial, not_simulated};
use crate::analysis::bias::{self as analysis, drift_bias};
use crate::check::consistency::read::quantity;
use crate::device::{Device, SceneParameters};
use crate::model::Coefficients;
use crate::quantity::format_sig;
use crate::sim::rng::{Stream, generator};
use crate::sim::{Conditions, Orientation, Quantization, Scene, Simulation};
use crate::spec::{Filled, Spec};

/// Samples of one simulated static run (at most; fewer when the stated record has fewer).
pub const SAMPLES: f64 = 4096.0;
/// Most samples one simulated static run may need to keep a Markov term exact.
pub const HARD_CAP: f64 = (1u64 << 20) as f64;

const REQUIREMENT: &str = "5.3.3.1.1";
const PROCEDURE: &str = "12.11.4.1.1";
const FAMILY: u64 = 9;

/// The analysis's name of a simulated mounting (the direction of the IRA).
fn analysis_orientation(o: Orientation) -> analysis::Orientation {
    match o {
        Orientation::IraUp => analysis::Orientation::Up,
        Orientation::IraDown => analysis::Orientation::Down,
        Orientation::IraNorth => analysis::Orientation::North,
        Orientation::IraSouth => analysis::Orientation::South,
        Orientation::IraEast | Orientation::YraUp => analysis::Orientation::East,
        Orientation::IraWest | Orientation::XraUp => analysis::Orientation::West,
        Orientation::IraPolar => analysis::Orientation::Polar,
    }
}

/// The stated terms of the device's random drift, K and R said to start from zero.
fn terms(c: &Coefficients) -> String {
    let noise = &c.noise;
    let stated = noise.given_symbols();
    let mut text = if stated.is_empty() {
        "no random drift stated".to_owned()
    } else {
        format!("random drift {} at the stated limits", stated.join(", "))
    };
    if noise.k > 0.0 || noise.r > 0.0 {
        text.push_str(" (K and R from zero at the start of each run)");
    }
    text.push_str(", every other stated term at its limit");
    text
}

/// The 12.11.3.1 static run as stated, reduced for 12.11.4.1.1.
pub(super) struct StaticRun {
    /// The device at every stated limit, at the simulated interval.
    pub coefficients: Coefficients,
    /// The site and the reference temperature; the run's temperature is set per run.
    pub conditions: Conditions,
    orientation: Orientation,
    duration: f64,
    /// The simulated sample interval (s).
    interval: f64,
    /// The 12.11.3.1 orientation tolerance (rad), zero where not stated.
    tolerance: f64,
    /// What the run models and reduces.
    pub model: String,
}

impl StaticRun {
    /// The stated run of `spec`, or why it cannot be simulated.
    pub fn from_spec(spec: &Spec) -> Result<StaticRun, BenchError> {
        let record = quantity(spec, "12.11.3.1", "record length").map(|(_, q)| q.si_difference());
        let tau0 = quantity(spec, "12.11.3.1", "sample interval").map(|(_, q)| q.si_difference());
        let (Some(duration), Some(tau0)) = (record, tau0) else {
            return Err(BenchError::Parameter(
                "12.11.3.1 states no record length or no sample interval".to_owned(),
            ));
        };
        if !(duration.is_finite() && duration > 0.0 && tau0.is_finite() && tau0 > 0.0) {
            return Err(BenchError::Parameter(
                "the 12.11.3.1 record length and sample interval must be positive".to_owned(),
            ));
        }
        let stated = (duration / tau0).floor();
        if stated < 1.0 {
            return Err(BenchError::Parameter(format!(
                "a {} s record sampled every {} s has no sample",
                format_sig(duration, 3),
                format_sig(tau0, 3)
            )));
        }
        let tolerance = quantity(spec, "12.11.3.1", "orientation tolerance")
            .map_or(0.0, |(_, q)| q.si_difference().abs());
        if !tolerance.is_finite() {
            return Err(BenchError::Parameter(
                "the 12.11.3.1 orientation tolerance is not finite".to_owned(),
            ));
        }
        let params = SceneParameters::from_spec(spec)?;
        let stated_device = Device::from_spec(spec, tau0)?;
        // The shortest Markov correlation time bounds the interval (eight samples per Tc).
        let markov = stated_device
            .coefficients
            .noise
            .markov
            .iter()
            .filter(|m| m.qc > 0.0)
            .map(|m| m.tc / 8.0)
            .fold(f64::INFINITY, f64::min);
        let interval = (duration / SAMPLES).min(markov).max(tau0);
        let simulated = (duration / interval).round();
        if simulated > HARD_CAP {
            return Err(BenchError::Parameter(format!(
                "keeping its Markov term exact needs {} samples per run; the bench simulates at most {}",
                format_sig(simulated, 2),
                HARD_CAP
            )));
        }
        let device = Device::from_spec(spec, interval)?;
        let orientation = params.orientation.unwrap_or(Orientation::IraUp);
        let reduced = if interval > tau0 {
            format!(
                "simulated every {} s instead of {} s ({} of {} samples)",
                format_sig(interval, 3),
                format_sig(tau0, 3),
                simulated,
                stated
            )
        } else {
            format!("{simulated} samples every {} s", format_sig(tau0, 3))
        };
        let mounting = if tolerance > 0.0 {
            format!(
                "the IRA's mounting error drawn per run within {} mrad",
                format_sig(tolerance * 1e3, 3)
            )
        } else {
            "no mounting error (no orientation tolerance stated)".to_owned()
        };
        let model = format!("{}; {mounting}; {reduced}", terms(&device.coefficients));
        Ok(StaticRun {
            coefficients: device.coefficients,
            conditions: params.conditions(),
            orientation,
            duration,
            interval,
            tolerance,
            model,
        })
    }

    /// The fixture's rotation of one run: the IRA tilted by r = δ·√u towards the azimuth a about
    /// its stated direction (a rotation by r about the axis XRA·cos a + YRA·sin a).
    fn mounting(&self, setup: &mut ChaCha8Rng) -> [f64; 3] {
        let u: f64 = StandardUniform.sample(setup);
        let v: f64 = StandardUniform.sample(setup);
        let a = TAU * v;
        let r = self.tolerance * u.sqrt();
        let [_, x, y] = self.orientation.axes(self.conditions.latitude);
        [0, 1, 2].map(|i| r * (a.cos() * x[i] + a.sin() * y[i]))
    }

    /// Samples of one simulated run.
    pub fn samples(&self) -> f64 {
        (self.duration / self.interval).round()
    }

    /// The setup stream of the run with trial id `id`: its mounting first, then what the caller
    /// draws.
    pub fn setup(&self, seed: u64, id: u64) -> (ChaCha8Rng, [f64; 3]) {
        let mut rng = generator(seed, id, Stream::Setup);
        let rotation = self.mounting(&mut rng);
        (rng, rotation)
    }

    /// 12.11.4.1.1: DF of one run of the device `c` at `temperature_c`, mounted with `rotation`,
    /// its noise from the streams of trial id `id`.
    pub fn bias(
        &self,
        c: &Coefficients,
        temperature_c: f64,
        rotation: [f64; 3],
        seed: u64,
        id: u64,
    ) -> Result<f64, BenchError> {
        let conditions = Conditions {
            temperature_c,
            ..self.conditions.clone()
        };
        let scene = Scene::Drift {
            orientation: self.orientation,
            duration: self.duration,
        };
        let simulation = Simulation::misaligned(
            c,
            &scene,
            &conditions,
            1.0 / self.interval,
            Quantization::WhiteAngleNoise,
            rotation,
        )?;
        let rates = simulation.rates(seed, id)?;
        let df = drift_bias(
            &rates,
            analysis_orientation(self.orientation),
            self.conditions.latitude,
        )
        .map_err(|e| BenchError::Parameter(e.to_string()))?;
        Ok(df.bias)
    }

    /// The stated parameters of the run, for a finding's related locations.
    pub fn related(spec: &Spec) -> Vec<(&Filled, &'static str)> {
        [
            ("record length", "record length"),
            ("sample interval", "sample interval"),
            ("orientation tolerance", "orientation tolerance"),
        ]
        .into_iter()
        .filter_map(|(blank, label)| quantity(spec, "12.11.3.1", blank).map(|(f, _)| (f, label)))
        .collect()
    }
}

/// One static run through 12.11.4.1.1: |DF̂|.
struct BiasTrial {
    run: Arc<StaticRun>,
    coefficients: Coefficients,
}

impl Trial for BiasTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let (_, rotation) = self.run.setup(seed, id);
        let temperature = self.run.conditions.reference_temperature_c;
        Ok(self
            .run
            .bias(&self.coefficients, temperature, rotation, seed, id)?
            .abs())
    }
}

/// The bias bench of `spec`, when 5.3.3.1.1 states a bias limit and 12.11.3.1 sets up the run
/// (states its record length or sample interval).
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some((filled, limit)) =
        quantity(spec, REQUIREMENT, "bias").filter(|(_, q)| q.si_difference() != 0.0)
    else {
        return Vec::new();
    };
    if StaticRun::related(spec).is_empty() {
        return Vec::new();
    }
    let run = match StaticRun::from_spec(spec) {
        Ok(run) => Arc::new(run),
        Err(e) => {
            return not_simulated(REQUIREMENT, PROCEDURE, e.to_string());
        }
    };
    let df = limit.si_difference().abs();
    let model = format!("DF = f × the limit; {}", run.model);
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.3.1.1", "12.11.3.1", "12.11.4.1.1"],
        symbol: "DF",
        family: FAMILY,
        filled,
        limit,
        related: StaticRun::related(spec),
        model,
        prepare: Box::new(move |f| {
            let mut coefficients = run.coefficients.clone();
            coefficients.bias = f * df;
            Ok(Box::new(BiasTrial {
                run: Arc::clone(&run),
                coefficients,
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;

    const RUN: &str = bench_fixture!(
        "  drift_rate:
    bias:
      limit: 1 deg/h
      sign: plus-minus
tests:
  drift_rate_series:
    bias:
      classes: [acceptance]
    setup:
      axis: ira
      orientation: horizontal
      alignment: 10 mrad
      duration: 1 h
      sample_interval: 0.1 s
project:
  latitude: 30 deg
"
    );

    const NOISY: &str = bench_fixture!(
        "  drift_rate:
    bias:
      limit: 1 deg/h
    random:
      angle_random_walk:
        limit: 2 deg/sqrt(h)
      rate_random_walk:
        limit: 1 (deg/h)/sqrt(h)
tests:
  drift_rate_series:
    bias:
      classes: [acceptance]
    random_drift:
      angle_random_walk:
        classes: [acceptance]
      rate_random_walk:
        classes: [acceptance]
    setup:
      orientation: vertical
      duration: 4 h
      sample_interval: 0.1 s
project:
  latitude: 45 deg
"
    );

    #[test]
    fn the_thinned_run_has_the_spread_of_the_stated_one() {
        let spec = crate::spec::load("t.yaml", NOISY.as_bytes(), Default::default())
            .spec
            .unwrap();
        let run = StaticRun::from_spec(&spec).unwrap();
        let m = run.samples();
        assert_eq!(m, SAMPLES);
        let c = &run.coefficients;
        let dt = run.interval;
        let t = run.conditions.reference_temperature_c;
        // The mean of M samples of white noise of variance N²/Δ, and of the random walk
        // r(n) = Σ_{i≤n} K·√Δ·w(i) (noise.rs): Σ_n r(n)/M weighs w(i) by (M − i + 1)/M, so its
        // variance is K²Δ·(M + 1)(2M + 1)/(6M), K²T/3 to O(1/M). Both pass through 1/(1 + εK0).
        let (n, k) = (c.noise.n, c.noise.k);
        let variance = (n * n / (m * dt) + k * k * dt * (m + 1.0) * (2.0 * m + 1.0) / (6.0 * m))
            / 1.001f64.powi(2);
        let trials = 1000;
        let estimates: Vec<f64> = (0..trials)
            .map(|id| run.bias(c, t, [0.0; 3], 3, id).unwrap())
            .collect();
        let mean = estimates.iter().sum::<f64>() / trials as f64;
        let sample =
            estimates.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (trials - 1) as f64;
        // The estimates are Gaussian: their sample variance has a relative standard error of
        // √(2/999) = 4.5 % and their mean a standard error of √(variance/1000); four of each.
        assert!(
            (sample / variance - 1.0).abs() < 4.0 * (2.0 / 999.0f64).sqrt(),
            "{sample} against {variance}"
        );
        assert!((mean - c.bias / 1.001).abs() < 4.0 * (variance / 1000.0).sqrt());
    }

    #[test]
    fn the_noise_free_device_reports_its_bias_and_the_mounting_error() {
        let spec = crate::spec::load("t.yaml", RUN.as_bytes(), Default::default())
            .spec
            .unwrap();
        let run = StaticRun::from_spec(&spec).unwrap();
        // 1 h / 4096 samples = 0.879 s > 0.1 s: thinned.
        assert!((run.interval - 3600.0 / SAMPLES).abs() < 1e-12);
        let mut c = run.coefficients.clone();
        c.bias = 1e-6;
        let t = run.conditions.reference_temperature_c;
        // 8.3: the indicated rate is (I + DF)/(1 + εK0) with εK0 = +1000 ppm; the analysis removes
        // the stated IRA-north earth rate Ω_E·cos φ.
        let earth = analysis::EARTH_RATE * 30f64.to_radians().cos();
        let exact = (earth + 1e-6) / 1.001 - earth;
        let flat = run.bias(&c, t, [0.0; 3], 0, 0).unwrap();
        assert!((flat - exact).abs() < 1e-15, "{flat} against {exact}");
        // A 10 mrad tilt of the IRA-north axis towards up (a rotation about east, the YRA of that
        // mounting) adds Ω_E·(cos φ·cos r + sin φ·sin r) − Ω_E·cos φ to the input, exactly.
        let r = 0.01;
        let (s, co) = 30f64.to_radians().sin_cos();
        let tilted = run.bias(&c, t, [r, 0.0, 0.0], 0, 0).unwrap();
        let input = analysis::EARTH_RATE * (co * r.cos() + s * r.sin());
        let expected = (input + 1e-6) / 1.001 - earth;
        assert!(
            (tilted - expected).abs() < 1e-15,
            "{tilted} against {expected}"
        );
        // The drawn tilt never exceeds the tolerance (r = δ·√u with u < 1, up to rounding) and
        // turns about an axis perpendicular to the IRA.
        let [ira, _, _] = Orientation::IraNorth.axes(30f64.to_radians());
        for id in 0..64 {
            let (_, rotation) = run.setup(7, id);
            let norm = rotation.iter().map(|v| v * v).sum::<f64>().sqrt();
            let along: f64 = (0..3).map(|i| rotation[i] * ira[i]).sum();
            assert!(
                norm <= 0.01 * (1.0 + 1e-12) && along.abs() < 1e-18,
                "{rotation:?}"
            );
        }
    }
}
