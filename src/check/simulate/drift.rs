//! The 12.11 drift run on the bench: N, B, K, R and Q of 5.3.3.2.a–e through the static run of
//! 12.11.3.1 with the document's record length, orientation and latitude, reduced by the overlapping
//! Allan variance and the noise identification `analyze allan` runs (12.11.4.1.2 b),
//! `analysis::random_drift`), with the settings the document implies: N, B, K fitted as a fixed set
//! (every stated coefficient is read), R only when 5.3.3.2 d) is stated, Q only when 5.3.3.2 e) is
//! stated and the output is not analog, and the τ range from the 5.3.11 bandwidth when stated. The device
//! has every stated limit (the bias and the other noise terms too); the coefficient under test is f ×
//! its limit.
//!
//! Reduction: a record of more than [`MAX_SAMPLES`] samples is simulated at D·τ0 (D a power of
//! two) and the fit reads the octave cluster times from D·τ0 up (or from where the identification's
//! τ range starts on the stated record, 16·τ0 or 10/f of the bandwidth, if that is longer). This is
//! exact for N and Q (white rate and white angle noise at D·τ0 are the D-sample means of those at
//! τ0) and for R, and holds for B and K at every τ ≫ D·τ0 where they matter. What it loses is the
//! cluster times below D·τ0, so D stops growing once D·τ0 would pass an eighth of the τ where angle
//! random walk stops dominating (three octaves of white-noise region stay for the fit to read N
//! from) or, when Q is stated and dominates at the stated interval, an eighth of the τ below which
//! it dominates, unless the record would then exceed [`HARD_CAP`] samples.

use std::sync::Arc;

use super::{Bench, BenchError, Candidate, NotSimulated, Trial};
use crate::analysis::allan::{TauSet, overlapping_allan_variance_owned};
use crate::analysis::allan_fit::DriftCoefficients;
use crate::analysis::random_drift::{NoiseIdentifier, NoiseOptions, TermChoice};
use crate::check::consistency::read::quantity;
use crate::device::{Device, SceneParameters};
use crate::model::{Coefficients, OutputType};
use crate::quantity::format_sig;
use crate::sim::{Conditions, Orientation, Quantization, Scene, Simulation};
use crate::spec::Spec;

/// Samples of one simulated drift record above which the record is thinned, as far as the
/// white-noise region allows.
pub const MAX_SAMPLES: usize = 1 << 14;

/// Samples of one simulated drift record above which it is thinned whatever it loses.
pub const HARD_CAP: f64 = (1u64 << 20) as f64;

/// The cluster time below which angle random walk dominates the Allan variance of the device:
/// where N²/τ meets the flicker floor (0.664·B)² or the rate random walk K²τ/3 (12.11.4.1.2 b),
/// IEEE 952 Annex C slopes), the nearer of the two; unbounded when N is the only term or absent.
fn white_region(c: &Coefficients) -> f64 {
    let noise = &c.noise;
    let n2 = noise.n * noise.n;
    if n2 == 0.0 {
        return f64::INFINITY;
    }
    let floor = 0.664 * noise.b;
    let mut tau = f64::INFINITY;
    if floor > 0.0 {
        tau = tau.min(n2 / (floor * floor));
    }
    if noise.k > 0.0 {
        tau = tau.min(3f64.sqrt() * noise.n / noise.k);
    }
    tau
}

/// The cluster time below which quantization noise dominates the Allan variance of the device: where
/// 3Q²/τ² meets N²/τ (τ = 3Q²/N²), the flicker floor (τ = √3·Q / 0.664·B) or K²τ/3
/// (τ = (9Q²/K²)^⅓) (12.11.4.1.2 b)), the nearest; unbounded when Q is the only term, zero without Q.
/// When it lies below the stated sample interval, no cluster time of the record shows Q.
fn quantization_region(c: &Coefficients) -> f64 {
    let noise = &c.noise;
    if noise.q == 0.0 {
        return 0.0;
    }
    let q2 = noise.q * noise.q;
    let mut tau = f64::INFINITY;
    if noise.n > 0.0 {
        tau = tau.min(3.0 * q2 / (noise.n * noise.n));
    }
    if noise.b > 0.0 {
        tau = tau.min(3f64.sqrt() * noise.q / (0.664 * noise.b));
    }
    if noise.k > 0.0 {
        tau = tau.min((9.0 * q2 / (noise.k * noise.k)).cbrt());
    }
    tau
}

const PROCEDURE: &str = "12.11";

/// The coefficients 12.11.4.1.2 b) fits and a bench verifies: clause, symbol, stream family, and
/// how to scale the device's coefficient and read the fitted one.
struct Coefficient {
    clause: &'static str,
    symbol: &'static str,
    clauses: &'static [&'static str],
    family: u64,
    scale: fn(&mut Coefficients, f64),
    read: fn(&DriftCoefficients) -> f64,
}

const COEFFICIENTS: [Coefficient; 5] = [
    Coefficient {
        clause: "5.3.3.2.a",
        symbol: "N",
        clauses: &["5.3.3.2.a", "12.11.3.1", "12.11.4.1.2"],
        family: 0,
        scale: |c, f| c.noise.n *= f,
        read: |d| d.n,
    },
    Coefficient {
        clause: "5.3.3.2.b",
        symbol: "B",
        clauses: &["5.3.3.2.b", "12.11.3.1", "12.11.4.1.2"],
        family: 1,
        scale: |c, f| c.noise.b *= f,
        read: |d| d.b,
    },
    Coefficient {
        clause: "5.3.3.2.c",
        symbol: "K",
        clauses: &["5.3.3.2.c", "12.11.3.1", "12.11.4.1.2"],
        family: 2,
        scale: |c, f| c.noise.k *= f,
        read: |d| d.k,
    },
    Coefficient {
        clause: "5.3.3.2.d",
        symbol: "R",
        clauses: &["5.3.3.2.d", "12.11.3.1", "12.11.4.1.2"],
        family: 13,
        scale: |c, f| c.noise.r *= f,
        read: |d| d.r,
    },
    Coefficient {
        clause: "5.3.3.2.e",
        symbol: "Q",
        clauses: &["5.3.3.2.e", "12.11.3.1", "12.11.4.1.2"],
        family: 14,
        scale: |c, f| c.noise.q *= f,
        read: |d| d.q,
    },
];

/// The stated drift run, reduced: the device at every limit, the scene and the simulated interval.
struct DriftRun {
    coefficients: Coefficients,
    scene: Scene,
    conditions: Conditions,
    /// The simulated sample interval D·τ0 (s).
    interval: f64,
    /// What the simulation models and reduces.
    model: String,
    /// The reduction, shared by every trial of every fraction (one record layout).
    identifier: Arc<NoiseIdentifier>,
}

impl DriftRun {
    fn from_spec(
        spec: &Spec,
        record: f64,
        tau0: f64,
        ramp: bool,
        quantization: bool,
    ) -> Result<DriftRun, BenchError> {
        if !(record.is_finite() && record > 0.0 && tau0.is_finite() && tau0 > 0.0) {
            return Err(BenchError::Parameter(
                "the 12.11.3.1 record length and sample interval must be positive".to_owned(),
            ));
        }
        let stated = (record / tau0).floor();
        if stated < 8.0 {
            return Err(BenchError::Parameter(format!(
                "a {} s record sampled every {} s has fewer than 8 samples: no Allan variance",
                format_sig(record, 3),
                format_sig(tau0, 3)
            )));
        }
        let params = SceneParameters::from_spec(spec)?;
        let stated_device = Device::from_spec(spec, tau0)?.coefficients;
        // the region N is read in keeps three octaves, and so does the region Q is read in where the
        // stated interval shows any of it
        let q_region = quantization_region(&stated_device);
        let region = if q_region > tau0 {
            q_region.min(white_region(&stated_device))
        } else {
            white_region(&stated_device)
        };
        let keep = region / 8.0;
        let mut d = 1.0f64;
        while stated / d > MAX_SAMPLES as f64 && (2.0 * d * tau0 <= keep || stated / d > HARD_CAP) {
            d *= 2.0;
        }
        let interval = d * tau0;
        let device = Device::from_spec(spec, interval)?;
        let conditions = params.conditions();
        let scene = Scene::Drift {
            orientation: params.orientation.unwrap_or(Orientation::IraUp),
            duration: record,
        };
        let simulated = (stated / d).floor();
        let reduced = if d > 1.0 {
            format!(
                "; simulated every {} s instead of {} s ({} of {} samples), the fit reading τ ≥ {} s",
                format_sig(interval, 3),
                format_sig(tau0, 3),
                simulated,
                stated,
                format_sig(interval, 3)
            )
        } else {
            String::new()
        };
        let analog = matches!(device.coefficients.output, OutputType::Analog);
        // a verification reads every stated coefficient, so the stated terms are fitted as a fixed
        // set (`--terms`): R only when 5.3.3.2 d) is stated, Q only when e) is and the output is
        // not analog
        let mut options = NoiseOptions::new(ramp, quantization && !analog);
        options.terms = TermChoice::Fixed(options.terms.terms().to_vec());
        options.bandwidth = device
            .coefficients
            .bandwidth
            .as_ref()
            .map(|b| b.natural_frequency);
        // the τ range counts from the stated interval, as `analyze allan` of the stated record would
        options.sample_interval = Some(tau0);
        let model = format!(
            "random drift {} at the stated limits, the one under test at f × its limit{reduced}",
            device.coefficients.noise.given_symbols().join(", ")
        );
        Ok(DriftRun {
            coefficients: device.coefficients,
            scene,
            conditions,
            interval,
            model,
            identifier: Arc::new(NoiseIdentifier::new(options)),
        })
    }
}

/// One drift record through 12.11.4.1.2 b).
struct DriftTrial {
    simulation: Simulation,
    interval: f64,
    identifier: Arc<NoiseIdentifier>,
    read: fn(&DriftCoefficients) -> f64,
}

impl Trial for DriftTrial {
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError> {
        let rates = self.simulation.rates(seed, id)?;
        let avar = overlapping_allan_variance_owned(rates, self.interval, &TauSet::Octave)?;
        let fit = self.identifier.identify(&avar)?;
        Ok((self.read)(&fit.fit))
    }
}

/// The drift benches of `spec`: one per stated N, B, K when the document sets up the 12.11.3.1 run
/// (states its record length or sample interval).
pub(super) fn benches(spec: &Spec) -> Vec<Candidate<'_>> {
    let record = quantity(spec, "12.11.3.1", "record length");
    let interval = quantity(spec, "12.11.3.1", "sample interval");
    if record.is_none() && interval.is_none() {
        return Vec::new();
    }
    let stated: Vec<_> = COEFFICIENTS
        .iter()
        .filter_map(|c| {
            quantity(spec, c.clause, c.symbol)
                .filter(|(_, q)| q.si_difference() > 0.0)
                .map(|(f, q)| (c, f, q))
        })
        .collect();
    if stated.is_empty() {
        return Vec::new();
    }
    let is_stated = |symbol| stated.iter().any(|(c, _, _)| c.symbol == symbol);
    let (ramp, quantization) = (is_stated("R"), is_stated("Q"));
    let run = match (record, interval) {
        (Some((_, t)), Some((_, tau0))) => DriftRun::from_spec(
            spec,
            t.si_difference(),
            tau0.si_difference(),
            ramp,
            quantization,
        ),
        _ => Err(BenchError::Parameter(
            "12.11.3.1 states no record length or no sample interval".to_owned(),
        )),
    };
    let run = match run {
        Ok(run) => std::rc::Rc::new(run),
        Err(e) => {
            return stated
                .into_iter()
                .map(|(c, _, _)| {
                    Err(NotSimulated {
                        requirement: c.clause,
                        procedure: PROCEDURE,
                        reason: e.to_string(),
                    })
                })
                .collect();
        }
    };
    let related: Vec<_> = [(record, "record length"), (interval, "sample interval")]
        .into_iter()
        .filter_map(|(q, label)| q.map(|(f, _)| (f, label)))
        .collect();
    stated
        .into_iter()
        .map(|(c, filled, limit)| {
            let run = std::rc::Rc::clone(&run);
            let scale = c.scale;
            let read = c.read;
            Ok(Bench {
                requirement: c.clause,
                procedure: PROCEDURE,
                clauses: c.clauses,
                symbol: c.symbol,
                family: c.family,
                filled,
                limit,
                related: related.clone(),
                model: run.model.clone(),
                prepare: Box::new(move |f| {
                    let mut coefficients = run.coefficients.clone();
                    scale(&mut coefficients, f);
                    let simulation = Simulation::new(
                        &coefficients,
                        &run.scene,
                        &run.conditions,
                        1.0 / run.interval,
                        Quantization::WhiteAngleNoise,
                    )?;
                    Ok(Box::new(DriftTrial {
                        simulation,
                        interval: run.interval,
                        identifier: Arc::clone(&run.identifier),
                        read,
                    }) as Box<dyn Trial>)
                }),
            })
        })
        .collect()
}
