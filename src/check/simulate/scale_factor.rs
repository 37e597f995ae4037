//! The 12.9 scale factor test series on the bench: the linearity error of full scale (5.3.2.1.1)
//! through the rate table of 12.9.3.1 with the document's rates, directions, revolutions and
//! measurements, reduced by 12.9.4.1 and 12.9.4.2.1.
//!
//! The device: every stated limit, except the asymmetry, held at its nominal zero (its kink at zero
//! rate would add to the residuals). A linearity error has no shape in Part I; the device's is the
//! quadratic εK term of 8.3 (a cubic deviation of the output), sized so that the procedure run on the
//! noise-free device reports exactly f × the limit. Gyro noise, bias and εK0 are at their limits;
//! table rate error and mounting alignment are not simulated.
//!
//! Not on the bench: the asymmetry of 5.3.2.1.2. Its noise is the difference of drift between the
//! ± runs and the zero-rate run, which a continuous series correlates; the rate runs here are
//! separate simulations (the scale factor scene has one revolution count for all rates), which would
//! overstate that noise.
//!
//! The scenes: each stated rate is one continuous run of its measurements (revolutions shared equally),
//! the rates are separate runs with their own streams, and the zero table rate measurement that 12.9.3.1
//! requires (and the document does not size) lasts as long as the longest rate measurement.
//!
//! Reduction: only measurement means enter the analysis, so each run is sampled at
//! [`SAMPLES_PER_REVOLUTION`] per table revolution and at least [`MIN_SAMPLES`] per measurement (the
//! mean of the simulated noise over a measurement does not depend on the sample interval for white
//! rate and white angle noise, and the earth-rate components that turn with the table sum to zero over
//! whole revolutions sampled at four or more evenly spaced points per turn).

use std::f64::consts::TAU;

use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, NotSimulated, Trial, scene_id};
use crate::analysis::scale_factor::{RateMeasurement, ScaleFactorResult, scale_factor};
use crate::check::consistency::read::{quantity, sibling, values};
use crate::device::{Device, SceneParameters};
use crate::model::{Coefficients, NoiseCoefficients};
use crate::quantity::format_sig;
use crate::sim::{Conditions, Quantization, RunError, Scene, Simulation};
use crate::spec::{BlankValue, Filled, Spec};

/// Samples per table revolution of a simulated rate run.
pub const SAMPLES_PER_REVOLUTION: f64 = 4.0;
/// Fewest samples per measurement.
pub const MIN_SAMPLES: f64 = 16.0;

const PROCEDURE: &str = "12.9";
const REQUIREMENT: &str = "5.3.2.1.1";
const FAMILY: u64 = 3;

/// One row of the 12.9.3.1 table.
#[derive(Clone, Copy, Debug)]
pub(super) struct Row {
    /// Signed input rate (rad/s).
    rate: f64,
    /// Revolutions per measurement.
    revolutions: f64,
    /// Measurements at the rate.
    measurements: u32,
}

/// The 12.9.3.1 rows of `spec`.
pub(super) fn rows(spec: &Spec) -> Result<Vec<Row>, BenchError> {
    let mut out = Vec::new();
    for f in values(spec, "12.9.3.1", "nominal input rate") {
        let Some(q) = f.value.as_quantity() else {
            continue;
        };
        let number = |key: &str| {
            spec.value_at(&sibling(&f.path, key))
                .and_then(|v| match &v.value {
                    BlankValue::Number(n, _) => Some(*n),
                    BlankValue::Quantity(q) => Some(q.si_difference()),
                    _ => None,
                })
        };
        let sign = match spec.text_at(&sibling(&f.path, "direction")) {
            Some("negative") => -1.0,
            _ => 1.0,
        };
        let m = number("measurements").unwrap_or(1.0);
        if !(m >= 1.0 && m.fract() == 0.0 && m <= 1e6) {
            return Err(BenchError::Parameter(format!(
                "{}: the number of measurements is not a whole number from 1 to 10^6",
                sibling(&f.path, "measurements")
            )));
        }
        let total = number("revolutions").unwrap_or(m);
        let rate = sign * q.si_difference().abs();
        if !(rate.is_finite() && rate != 0.0 && total.is_finite() && total > 0.0) {
            return Err(BenchError::Parameter(format!(
                "{}: a rate run needs a non-zero rate and a positive number of revolutions",
                f.path
            )));
        }
        out.push(Row {
            rate,
            revolutions: total / m,
            measurements: m as u32,
        });
    }
    Ok(out)
}

/// The runs of the series: one per row, then the zero-rate measurement, each with its sample rate.
pub(super) struct Series {
    pub(super) scenes: Vec<(Scene, f64)>,
    conditions: Conditions,
}

impl Series {
    fn new(rows: &[Row], conditions: Conditions) -> Series {
        Series::tilted(rows, conditions, 0.0)
    }

    /// 12.9.3.2.2: the series with the table axis tilted from vertical by `tilt` (rad), the
    /// zero-rate measurement on the tilted table at rest.
    pub(super) fn tilted(rows: &[Row], conditions: Conditions, tilt: f64) -> Series {
        let duration = |r: &Row| r.revolutions * TAU / r.rate.abs();
        let longest = rows.iter().map(duration).fold(0.0, f64::max);
        let mut scenes: Vec<(Scene, f64)> = rows
            .iter()
            .map(|r| {
                let rate =
                    (SAMPLES_PER_REVOLUTION * r.rate.abs() / TAU).max(MIN_SAMPLES / duration(r));
                let scene = Scene::ScaleFactor {
                    rates: vec![r.rate],
                    revolutions: r.revolutions,
                    measurements: r.measurements,
                    zero_rate_runs: 0,
                    zero_rate_duration: 0.0,
                    tilt,
                };
                (scene, rate)
            })
            .collect();
        // The mounting of the rate runs without the rotation.
        scenes.push((
            Scene::Tilt {
                tilts: vec![tilt],
                dwell: longest,
            },
            MIN_SAMPLES / longest,
        ));
        Series { scenes, conditions }
    }

    /// The samples of one trial of the series.
    pub(super) fn samples(&self) -> f64 {
        self.scenes
            .iter()
            .map(|(scene, rate)| match scene {
                Scene::ScaleFactor {
                    rates,
                    revolutions,
                    measurements,
                    ..
                } => {
                    let each = revolutions * TAU / rates[0].abs();
                    (each * rate).round() * f64::from(*measurements)
                }
                Scene::Tilt { dwell, .. } => (dwell * rate).round(),
                _ => 0.0,
            })
            .sum()
    }

    pub(super) fn simulations(&self, c: &Coefficients) -> Result<Vec<Simulation>, BenchError> {
        self.scenes
            .iter()
            .map(|(scene, rate)| {
                Simulation::new(
                    c,
                    scene,
                    &self.conditions,
                    *rate,
                    Quantization::WhiteAngleNoise,
                )
                .map_err(BenchError::from)
            })
            .collect()
    }
}

/// The measurements of one trial of the series through 12.9.4.
pub(super) fn measure(
    simulations: &[Simulation],
    rows: &[Row],
    seed: u64,
    id: u64,
) -> Result<ScaleFactorResult, BenchError> {
    let mut points = Vec::new();
    for (j, sim) in simulations.iter().enumerate() {
        let input = rows.get(j).map_or(0.0, |r| r.rate);
        // The mean indicated rate of each segment (one segment per measurement).
        let mut sums: Vec<(f64, usize)> = Vec::new();
        sim.run(seed, scene_id(id, j), 4096, |chunk| {
            for s in chunk {
                let k = s.segment as usize;
                if sums.len() <= k {
                    sums.resize(k + 1, (0.0, 0));
                }
                sums[k].0 += s.rate;
                sums[k].1 += 1;
            }
            Ok::<(), std::convert::Infallible>(())
        })
        .map_err(|e| match e {
            RunError::Sim(e) => BenchError::Sim(e),
            RunError::Sink(never) => match never {},
        })?;
        points.extend(
            sums.iter()
                .filter(|(_, n)| *n > 0)
                .map(|(s, n)| RateMeasurement {
                    input_rate: input,
                    output: s / *n as f64,
                }),
        );
    }
    Ok(scale_factor(&points)?)
}

/// The coefficient whose noise-free device the procedure reports at a linearity error of `target`:
/// the reported error is proportional to the quadratic εK coefficient to first order, so two
/// proportional corrections from a trial value land on it to second order in the (ppm-sized)
/// coefficient.
fn size(
    base: &Coefficients,
    series: &Series,
    rows: &[Row],
    start: f64,
    target: f64,
) -> Result<f64, BenchError> {
    let mut quiet = base.clone();
    quiet.noise = NoiseCoefficients::default();
    let mut v = start;
    for _ in 0..2 {
        quiet.scale_factor_nonlinearity = v;
        let reported = read(&measure(&series.simulations(&quiet)?, rows, 0, 0)?);
        if !(reported.is_finite() && reported > 0.0) {
            return Err(BenchError::Parameter(
                "the rate table does not show the linearity error of the noise-free device"
                    .to_owned(),
            ));
        }
        v *= target / reported;
    }
    Ok(v)
}

/// 12.9.4.2.1: the largest residual relative to full scale, as a magnitude.
fn read(result: &ScaleFactorResult) -> f64 {
    result.max_linearity_error_of_full_scale.abs()
}

/// One trial of the series.
struct SeriesTrial {
    simulations: Vec<Simulation>,
    rows: Vec<Row>,
}

impl Trial for SeriesTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        Ok(read(&measure(&self.simulations, &self.rows, seed, id)?))
    }
}

/// The 12.9 bench of `spec`: the linearity error of full scale, where stated, when the document
/// states the 12.9.3.1 rate table.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let rate_fills: Vec<&Filled> = values(spec, "12.9.3.1", "nominal input rate").collect();
    let Some((filled, limit)) = quantity(spec, REQUIREMENT, "linearity error of full scale")
        .filter(|(_, v)| v.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    if rate_fills.is_empty() {
        return Vec::new();
    }
    let setup = || -> Result<(Vec<Row>, Series, Coefficients), BenchError> {
        let rows = rows(spec)?;
        if rows.len() < 2 {
            return Err(BenchError::Parameter(
                "12.9.3.1 states fewer than two input rates".to_owned(),
            ));
        }
        let params = SceneParameters::from_spec(spec)?;
        let conditions = params.conditions();
        let series = Series::new(&rows, conditions);
        if series.samples() > MAX_TRIAL_SAMPLES {
            return Err(BenchError::Parameter(format!(
                "the rate table needs {} samples per trial at {} per revolution; the bench simulates at most {}",
                format_sig(series.samples(), 2),
                SAMPLES_PER_REVOLUTION,
                MAX_TRIAL_SAMPLES
            )));
        }
        // A whole-angle output's word interval only converts output to rate: the shortest run's.
        let interval = series
            .scenes
            .iter()
            .map(|(_, r)| 1.0 / r)
            .fold(f64::INFINITY, f64::min);
        let device = Device::from_spec(spec, interval)?;
        let mut base = device.coefficients;
        // Held at nominal: the asymmetry's kink at zero rate would add to the fit residuals.
        base.scale_factor_asymmetry = 0.0;
        Ok((rows, series, base))
    };
    let (rows, series, base) = match setup() {
        Ok(s) => s,
        Err(e) => {
            return vec![Err(NotSimulated {
                requirement: REQUIREMENT,
                procedure: PROCEDURE,
                reason: e.to_string(),
            })];
        }
    };
    let full_scale = rows.iter().fold(0.0f64, |m, r| m.max(r.rate.abs()));
    let target = limit.si_difference();
    // A trial value of the right order: a quadratic εK of target/full-scale² leaves residuals of
    // that order at full scale.
    let start = target / (full_scale * full_scale);
    let model = format!(
        "gyro noise, bias and εK0 at their limits, asymmetry at nominal, a quadratic εK sized so that the noise-free series reports f × the limit; {} rate runs sampled {} times per revolution (at least {} per measurement), a zero-rate run as long as the longest measurement; table rate error and alignment not simulated",
        rows.len(),
        SAMPLES_PER_REVOLUTION,
        MIN_SAMPLES,
    );
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.2.1.1", "12.9.3.1", "12.9.4.2.1"],
        symbol: "linearity error",
        family: FAMILY,
        filled,
        limit,
        related: vec![(rate_fills[0], "12.9.3.1 rate table")],
        model,
        prepare: Box::new(move |f| {
            let v = size(&base, &series, &rows, start, f * target)?;
            let mut c = base.clone();
            c.scale_factor_nonlinearity = v;
            Ok(Box::new(SeriesTrial {
                simulations: series.simulations(&c)?,
                rows: rows.clone(),
            }) as Box<dyn Trial>)
        }),
    })]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::simulate::{FRACTIONS, NOISE_FREE};

    #[test]
    fn the_noise_free_device_reports_the_sized_linearity_error() {
        let spec = crate::spec::load("t.yaml", NOISE_FREE.as_bytes(), Default::default())
            .spec
            .unwrap();
        let bench = benches(&spec).pop().unwrap().unwrap();
        let limit = bench.limit.si_difference();
        for f in FRACTIONS {
            let trial = (bench.prepare)(f).unwrap();
            let estimate = trial.estimate(0, 0).unwrap();
            // The reported error departs from proportionality in the coefficient by a relative
            // O(εK at full scale); each proportional correction multiplies the departure by that,
            // so two leave O(εK_fs²). The largest fit residual of a cubic over these rates is more
            // than a tenth of εK_fs (in units of full scale), so εK_fs < 10·f·limit.
            let tolerance = (10.0 * f * limit).powi(2);
            assert!(
                (estimate / (f * limit) - 1.0).abs() <= tolerance,
                "f = {f}: {estimate} against {}",
                f * limit
            );
        }
    }
}
