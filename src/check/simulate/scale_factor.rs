//! The 12.9 scale factor test series on the bench: the 12.9.3.1 rate table with the document's
//! rates, directions, revolutions and measurements as one continuous record ([`Series`]), shared
//! by the three requirements it verifies (the others in [`super::scale_factor_tolerance`] and
//! [`super::asymmetry`]); here the linearity error of full scale (5.3.2.1.1) reduced by 12.9.4.1 and
//! 12.9.4.2.1.
//!
//! The linearity device: every stated limit, except the asymmetry, held at its nominal zero (its
//! kink at zero rate would add to the residuals). A linearity error has no shape in Part I; the
//! device's is the quadratic εK term of 8.3 (a cubic deviation of the output), sized so that the
//! procedure run on the noise-free device reports exactly f × the limit. Gyro noise, bias and εK0
//! are at their limits; table rate error and mounting alignment are not simulated.
//!
//! The series: the zero table rate measurement that 12.9.3.1 requires (and the document does not
//! size) comes first and lasts as long as the longest line of the tabulation (all its
//! measurements), so that the mean it subtracts is no noisier than the one it corrects (12.9.4.2.2
//! subtracts it from both directions' means); then each line of the
//! tabulation in the document's order, its measurements one after another (revolutions shared
//! equally). It is one simulated record, so the random drift runs on from one measurement to the
//! next as it does on a real table: what 12.9.4 subtracts (a zero-rate mean from a rate mean, a
//! negative-rate scale factor from a positive one) sees drift that is correlated in time.
//!
//! Reduction: only measurement means enter the analysis, so the record is sampled at
//! [`SAMPLES_PER_REVOLUTION`] per revolution of the fastest rate and at least [`MIN_SAMPLES`] per
//! measurement (the mean of the simulated noise over a measurement does not depend on the sample
//! interval for white rate and white angle noise, and the earth-rate components that turn with the
//! table sum to zero over whole revolutions sampled at four or more evenly spaced points per turn).

use std::f64::consts::TAU;

use super::{Bench, BenchError, Candidate, MAX_TRIAL_SAMPLES, Trial, not_simulated};
use crate::analysis::scale_factor::{RateMeasurement, ScaleFactorResult, scale_factor};
use crate::check::consistency::read::{quantity, sibling, values};
use crate::device::{Device, SceneParameters};
use crate::model::{Coefficients, NoiseCoefficients};
use crate::quantity::format_sig;
use crate::sim::{Conditions, Quantization, RateRun, Scene, Simulation};
use crate::spec::{BlankValue, Spec};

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
    pub rate: f64,
    /// Revolutions per measurement.
    pub revolutions: f64,
    /// Measurements at the rate.
    pub measurements: u32,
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

/// The 12.9.3.1 series as one continuous record: the zero-rate measurement, then every row.
#[derive(Clone)]
pub(super) struct Series {
    scene: Scene,
    sample_rate: f64,
    conditions: Conditions,
    /// The table input rate of each segment of the record (rad/s).
    inputs: Vec<f64>,
}

impl Series {
    /// The series of `rows` under `conditions`.
    pub(super) fn new(rows: &[Row], conditions: Conditions) -> Series {
        Series::tilted(rows, conditions, 0.0)
    }

    /// 12.9.3.2.2: the series with the table axis tilted from vertical by `tilt` (rad), the
    /// zero-rate measurement on the tilted table at rest.
    pub(super) fn tilted(rows: &[Row], conditions: Conditions, tilt: f64) -> Series {
        let runs: Vec<RateRun> = rows
            .iter()
            .map(|r| RateRun {
                rate: r.rate,
                revolutions: r.revolutions,
                measurements: r.measurements,
            })
            .collect();
        // The zero-rate run: as long as the longest line, so that the mean it subtracts is no
        // noisier than the mean of any rate it corrects.
        let longest = runs
            .iter()
            .map(|r| r.measurement_duration() * f64::from(r.measurements))
            .fold(0.0, f64::max);
        let shortest = runs
            .iter()
            .map(RateRun::measurement_duration)
            .fold(f64::INFINITY, f64::min);
        let fastest = rows.iter().fold(0.0f64, |m, r| m.max(r.rate.abs()));
        let sample_rate = (SAMPLES_PER_REVOLUTION * fastest / TAU).max(MIN_SAMPLES / shortest);
        let mut inputs = vec![0.0];
        for r in rows {
            inputs.extend(std::iter::repeat_n(r.rate, r.measurements as usize));
        }
        Series {
            scene: Scene::ScaleFactor {
                runs,
                zero_rate_runs: 1,
                zero_rate_duration: longest,
                tilt,
            },
            sample_rate,
            conditions,
            inputs,
        }
    }

    /// The samples of one trial of the series.
    pub(super) fn samples(&self) -> f64 {
        let Scene::ScaleFactor {
            runs,
            zero_rate_duration,
            ..
        } = &self.scene
        else {
            return 0.0;
        };
        runs.iter()
            .map(|r| {
                (r.measurement_duration() * self.sample_rate).round() * f64::from(r.measurements)
            })
            .sum::<f64>()
            + (zero_rate_duration * self.sample_rate).round()
    }

    /// The sample interval of the record (s): a whole-angle output's data interval.
    pub(super) fn interval(&self) -> f64 {
        1.0 / self.sample_rate
    }

    /// The simulation of the series for a device with coefficients `c`.
    pub(super) fn simulation(&self, c: &Coefficients) -> Result<Simulation, BenchError> {
        Ok(Simulation::new(
            c,
            &self.scene,
            &self.conditions,
            self.sample_rate,
            Quantization::WhiteAngleNoise,
        )?)
    }

    /// The simulation of the series for a device with coefficients `c` that reuses the flicker
    /// plan of `planned`, a simulation of a record of the same length.
    pub(super) fn simulation_like(
        &self,
        planned: &Simulation,
        c: &Coefficients,
    ) -> Result<Simulation, BenchError> {
        Ok(planned.alike(c, &self.scene, &self.conditions)?)
    }

    /// One trial of the series through 12.9.4: the mean indicated rate of each measurement
    /// against its table rate.
    pub(super) fn measure(
        &self,
        simulation: &Simulation,
        seed: u64,
        id: u64,
    ) -> Result<ScaleFactorResult, BenchError> {
        let mut sums = vec![(0.0f64, 0usize); self.inputs.len()];
        simulation.run(seed, id, 4096, |chunk| {
            for s in chunk {
                if let Some(sum) = sums.get_mut(s.segment as usize) {
                    sum.0 += s.rate;
                    sum.1 += 1;
                }
            }
            Ok::<(), std::convert::Infallible>(())
        })?;
        let points: Vec<RateMeasurement> = sums
            .iter()
            .zip(&self.inputs)
            .filter(|((_, n), _)| *n > 0)
            .map(|((s, n), &input)| RateMeasurement {
                input_rate: input,
                output: s / *n as f64,
            })
            .collect();
        Ok(scale_factor(&points)?)
    }
}

/// The rows, the series and the device at every stated limit of a document that states the
/// 12.9.3.1 tabulation: what each 12.9 bench starts from.
pub(super) fn setup(spec: &Spec) -> Result<(Vec<Row>, Series, Coefficients), BenchError> {
    let rows = rows(spec)?;
    if rows.len() < 2 {
        return Err(BenchError::Parameter(
            "12.9.3.1 states fewer than two input rates".to_owned(),
        ));
    }
    let params = SceneParameters::from_spec(spec)?;
    let series = Series::new(&rows, params.conditions());
    if series.samples() > MAX_TRIAL_SAMPLES {
        return Err(BenchError::Parameter(format!(
            "the rate table needs {} samples per trial at {} per revolution of its fastest rate; the bench simulates at most {}",
            format_sig(series.samples(), 2),
            SAMPLES_PER_REVOLUTION,
            MAX_TRIAL_SAMPLES
        )));
    }
    let device = Device::from_spec(spec, series.interval())?;
    Ok((rows, series, device.coefficients))
}

/// The coefficient whose noise-free device the procedure reports at a linearity error of `target`:
/// the reported error is proportional to the quadratic εK coefficient to first order, so two
/// proportional corrections from a trial value land on it to second order in the (ppm-sized)
/// coefficient.
fn size(base: &Coefficients, series: &Series, start: f64, target: f64) -> Result<f64, BenchError> {
    let mut quiet = base.clone();
    quiet.noise = NoiseCoefficients::default();
    let mut v = start;
    for _ in 0..2 {
        quiet.scale_factor_nonlinearity = v;
        let reported = read(&series.measure(&series.simulation(&quiet)?, 0, 0)?);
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

/// The series as the finding describes it.
pub(super) fn describe(rows: &[Row]) -> String {
    format!(
        "{} rate runs after a zero-rate run as long as the longest of them, one continuous record sampled {} times per revolution of the fastest rate (at least {} per measurement); table rate error and alignment not simulated",
        rows.len(),
        SAMPLES_PER_REVOLUTION,
        MIN_SAMPLES,
    )
}

/// One trial of the series: the device's simulation, its 12.9.4 results read by `read`.
pub(super) struct SeriesTrial<F> {
    /// The series.
    pub series: Series,
    /// The device's simulation.
    pub simulation: Simulation,
    /// The estimate from the 12.9.4 results.
    pub read: F,
}

impl<F: Fn(&ScaleFactorResult) -> Result<f64, BenchError> + Sync> Trial for SeriesTrial<F> {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        (self.read)(&self.series.measure(&self.simulation, seed, id)?)
    }
}

/// The 12.9 bench of `spec`: the linearity error of full scale, where stated, when the document
/// states the 12.9.3.1 rate table.
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let Some(table) = values(spec, "12.9.3.1", "nominal input rate").next() else {
        return Vec::new();
    };
    let Some((filled, limit)) = quantity(spec, REQUIREMENT, "linearity error of full scale")
        .filter(|(_, v)| v.si_difference() > 0.0)
    else {
        return Vec::new();
    };
    let (rows, series, mut base) = match setup(spec) {
        Ok(s) => s,
        Err(e) => {
            return not_simulated(REQUIREMENT, PROCEDURE, e.to_string());
        }
    };
    // Held at nominal: the asymmetry's kink at zero rate would add to the fit residuals.
    base.scale_factor_asymmetry = 0.0;
    let full_scale = rows.iter().fold(0.0f64, |m, r| m.max(r.rate.abs()));
    let target = limit.si_difference();
    // A trial value of the right order: a quadratic εK of target/full-scale² leaves residuals of
    // that order at full scale.
    let start = target / (full_scale * full_scale);
    let model = format!(
        "gyro noise, bias and εK0 at their limits, asymmetry at nominal, a quadratic εK sized so that the noise-free series reports f × the limit; {}",
        describe(&rows)
    );
    vec![Ok(Bench {
        requirement: REQUIREMENT,
        procedure: PROCEDURE,
        clauses: &["5.3.2.1.1", "12.9.3.1", "12.9.4.2.1"],
        symbol: "linearity error",
        family: FAMILY,
        filled,
        limit,
        related: vec![(table, "12.9.3.1 rate table")],
        model,
        prepare: Box::new(move |f| {
            let mut c = base.clone();
            c.scale_factor_nonlinearity = size(&base, &series, start, f * target)?;
            Ok(Box::new(SeriesTrial {
                simulation: series.simulation(&c)?,
                series: series.clone(),
                read: |r: &ScaleFactorResult| Ok(read(r)),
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
