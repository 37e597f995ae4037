//! `check --simulate`: the virtual test bench of issue 5. For every requirement that a
//! data-producing Part II procedure of the document verifies (an included test whose procedure the
//! compliance matrix lists for it), devices whose true value is a fraction
//! f of the limit are simulated in that procedure's scene with the document's parameters, the
//! procedure's analysis is run on each record, and the procedure's verdict (estimate ≤ limit) gives
//! the pass probability p(f). From p(f) follows the resolution factor r of [`resolution_factor`];
//! r > 2 is an error, 1.25 < r ≤ 2 a warning (code `testability/simulated-resolution`).
//!
//! Every term other than the one under test is at its stated limit (the [`crate::device::Device`]
//! at every stated limit) or at its nominal value where the family module says so.
//!
//! Determinism: trial t of fraction i of requirement family k draws from the ChaCha streams of
//! trial id `k·2^36 + i·2^32 + t` (a procedure with several scenes adds `scene·2^44`), so each
//! (requirement, fraction, trial) has its own streams. Trials run in parallel with rayon and only
//! their count of passes is kept, which is the same for any number of threads.

/// A unit-test document of the benches: the force-rebalance digital gyro with a 0.001 (deg/s)/LSB
/// scale factor that every family's fixtures start from, then `rest` (more of `requirements:`, then
/// `tests:`).
#[cfg(test)]
macro_rules! bench_fixture {
    ($rest:literal) => {
        concat!(
            "\ngyro:\n  mode: force-rebalance\n  output: digital\nrequirements:\n  scale_factor:\n    ranges:\n      - nominal: 0.001 (deg/s)/LSB ± 1000 ppm\n",
            $rest
        )
    };
}

mod alignment;
mod alignment_repeatability;
mod asymmetry;
mod bias;
mod bias_ramp;
mod bias_repeatability;
mod bias_temperature;
mod coverage;
mod drift;
mod input_rate_limits;
mod resolution;
mod scale_factor;
mod scale_factor_sensitivity;
mod scale_factor_tolerance;
mod turn_on;

pub use resolution::{CONFIDENCE, resolution_factor, standard_error};

use std::fmt;
use std::time::Instant;

use rayon::prelude::*;
use serde::Serialize;

use super::testability::{ERROR_FACTOR, WARNING_FACTOR};
use super::{FileReport, Options};
use crate::analysis::allan::AllanError;
use crate::analysis::allan_fit::FitError;
use crate::analysis::misalignment::MisalignmentError;
use crate::analysis::scale_factor::ScaleFactorError;
use crate::analysis::sensitivity::SensitivityError;
use crate::device::DeviceError;
use crate::diagnostic::{self, Diagnostic};
use crate::quantity::{Quantity, format_sig};
use crate::sim::{RunError, SimError};
use crate::spec::{self, Filled, Spec};
use crate::trace;

/// The fractions of the limit at which devices are simulated.
pub const FRACTIONS: [f64; 4] = [0.5, 0.8, 1.25, 2.0];
/// Trials per fraction unless `--trials` says otherwise.
pub const DEFAULT_TRIALS: u32 = 200;
/// The seed unless `--seed` says otherwise.
pub const DEFAULT_SEED: u64 = 1431;
/// Most trials per fraction (the trial index has 32 bits of the stream id).
pub const MAX_TRIALS: u32 = 1 << 24;

/// Most samples one trial of a rate-table procedure may simulate (a document asking for more
/// revolutions is not put on the bench rather than run for hours).
pub const MAX_TRIAL_SAMPLES: f64 = (1u64 << 22) as f64;

/// The code of the bench's findings.
pub const CODE: &str = "testability/simulated-resolution";

/// How many trials, from which seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Settings {
    /// Trials per fraction (1 ..= [`MAX_TRIALS`]).
    pub trials: u32,
    /// The seed of every stream.
    pub seed: u64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            trials: DEFAULT_TRIALS,
            seed: DEFAULT_SEED,
        }
    }
}

/// The bench's result for one requirement. Every field but `seconds` is a function of the
/// document, the settings and the code alone.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SimulationResult {
    /// The requirement's clause ("5.3.3.2.b").
    pub requirement: &'static str,
    /// The procedure that verifies it ("12.11").
    pub procedure: &'static str,
    /// The quantity's symbol or name ("B", "linearity error").
    pub symbol: &'static str,
    /// The limit as written.
    pub limit: String,
    /// The simulated fractions of the limit.
    pub fractions: Vec<f64>,
    /// The estimated pass probability at each fraction.
    pub pass_probability: Vec<f64>,
    /// Its standard error √(p(1 − p)/n).
    pub std_error: Vec<f64>,
    /// The resolution factor, `null` when it exceeds the simulated fractions (r > 2).
    pub resolution_factor: Option<f64>,
    /// Trials per fraction.
    pub trials: u32,
    /// What the simulation modeled and what it reduced.
    pub model: String,
    /// Wall-clock time of this requirement's simulations (the only nondeterministic field).
    pub seconds: f64,
}

/// A requirement a procedure verifies but the bench could not simulate, and why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NotSimulated {
    /// The requirement's clause.
    pub requirement: &'static str,
    /// The procedure.
    pub procedure: &'static str,
    /// Why.
    pub reason: String,
}

/// What the bench found in one document.
#[derive(Debug, Default)]
pub struct BenchReport {
    /// One result per simulated requirement, in the order of Part I.
    pub results: Vec<SimulationResult>,
    /// The requirements that could not be simulated.
    pub not_simulated: Vec<NotSimulated>,
    /// `testability/simulated-resolution` findings.
    pub diagnostics: Vec<Diagnostic>,
}

/// A checked file with its bench results.
#[derive(Debug)]
pub struct SimulatedReport {
    /// The findings of `check`, with the bench's added.
    pub report: FileReport,
    /// The bench results (empty when the file could not be bound).
    pub simulation: Vec<SimulationResult>,
    /// The requirements that could not be simulated.
    pub not_simulated: Vec<NotSimulated>,
}

/// Why a requirement could not be put on the bench, or a trial gave no estimate.
#[derive(Debug)]
pub enum BenchError {
    /// The document does not describe the device or the scene.
    Device(DeviceError),
    /// The simulator refused the scene.
    Sim(SimError),
    /// 12.11.4.1.2 b): no Allan variance.
    Allan(AllanError),
    /// 12.11.4.1.2 b): no coefficient fit.
    Fit(FitError),
    /// 12.9.4: no scale factor.
    ScaleFactor(ScaleFactorError),
    /// 12.12.4.1: no misalignment.
    Misalignment(MisalignmentError),
    /// 12.9.4.3: no sensitivity.
    Sensitivity(SensitivityError),
    /// A stated parameter the procedure needs is missing or unusable.
    Parameter(String),
}

impl fmt::Display for BenchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BenchError::Device(e) => write!(f, "{e}"),
            BenchError::Sim(e) => write!(f, "the simulator refused the scene: {e}"),
            BenchError::Allan(e) => write!(f, "{e}"),
            BenchError::Fit(e) => write!(f, "{e}"),
            BenchError::ScaleFactor(e) => write!(f, "{e}"),
            BenchError::Misalignment(e) => write!(f, "{e}"),
            BenchError::Sensitivity(e) => write!(f, "{e}"),
            BenchError::Parameter(s) => write!(f, "{s}"),
        }
    }
}

impl std::error::Error for BenchError {}

macro_rules! from_error {
    ($($variant:ident($t:ty)),*) => {$(
        impl From<$t> for BenchError {
            fn from(e: $t) -> BenchError {
                BenchError::$variant(e)
            }
        }
    )*};
}
from_error!(
    Device(DeviceError),
    Sim(SimError),
    Allan(AllanError),
    Fit(FitError),
    ScaleFactor(ScaleFactorError),
    Misalignment(MisalignmentError),
    Sensitivity(SensitivityError)
);

impl From<RunError<std::convert::Infallible>> for BenchError {
    fn from(e: RunError<std::convert::Infallible>) -> BenchError {
        match e {
            RunError::Sim(e) => BenchError::Sim(e),
            RunError::Sink(never) => match never {},
        }
    }
}

/// The single candidate of a requirement that cannot be put on the bench, for `reason`.
pub(super) fn not_simulated<'a>(
    requirement: &'static str,
    procedure: &'static str,
    reason: String,
) -> Vec<Candidate<'a>> {
    vec![Err(NotSimulated {
        requirement,
        procedure,
        reason,
    })]
}

/// One trial of a device at a fixed fraction of the limit: the procedure's estimate (SI).
pub(super) trait Trial: Sync {
    /// The estimate of the trial whose streams are those of trial id `id` of `seed`.
    fn estimate(&self, seed: u64, id: u64) -> Result<f64, BenchError>;
}

/// A device at fraction f of the limit, ready for its trials.
type Prepare<'a> = Box<dyn Fn(f64) -> Result<Box<dyn Trial + 'a>, BenchError> + 'a>;

/// One requirement on the bench.
pub(super) struct Bench<'a> {
    /// The requirement's clause.
    pub requirement: &'static str,
    /// The procedure ("12.11").
    pub procedure: &'static str,
    /// The clauses the finding names (requirement, setup, results).
    pub clauses: &'static [&'static str],
    /// The symbol or name of the quantity.
    pub symbol: &'static str,
    /// The requirement family's stream index (stable: it fixes the random numbers).
    pub family: u64,
    /// The limit's filled blank (the finding points at it).
    pub filled: &'a Filled,
    /// The limit.
    pub limit: &'a Quantity,
    /// The stated parameters the finding lists as related.
    pub related: Vec<(&'a Filled, &'static str)>,
    /// What is modeled and what is reduced.
    pub model: String,
    /// The device at a fraction of the limit.
    pub prepare: Prepare<'a>,
}

/// A requirement stated and verified, or the reason it cannot be simulated.
pub(super) type Candidate<'a> = Result<Bench<'a>, NotSimulated>;

/// The trial id of trial `trial` of fraction `fraction` of family `family` (see the module doc).
fn trial_id(family: u64, fraction: usize, trial: u32) -> u64 {
    (family << 36) | ((fraction as u64) << 32) | u64::from(trial)
}

/// The trial id of scene `scene` of a procedure with several scenes.
pub(super) fn scene_id(id: u64, scene: usize) -> u64 {
    id | ((scene as u64) << 44)
}

/// Runs one bench: the pass probability at every fraction.
fn run(bench: &Bench, settings: Settings) -> Result<SimulationResult, BenchError> {
    let start = Instant::now();
    let limit = bench.limit.si_difference();
    let family = bench.family;
    let mut p = Vec::with_capacity(FRACTIONS.len());
    for (i, &f) in FRACTIONS.iter().enumerate() {
        let trial = (bench.prepare)(f)?;
        // A trial whose analysis gives no estimate cannot show compliance: it fails.
        let passes = (0..settings.trials)
            .into_par_iter()
            .filter(|&t| {
                trial
                    .estimate(settings.seed, trial_id(family, i, t))
                    .is_ok_and(|e| e <= limit)
            })
            .count();
        p.push(passes as f64 / f64::from(settings.trials));
    }
    Ok(SimulationResult {
        requirement: bench.requirement,
        procedure: bench.procedure,
        symbol: bench.symbol,
        limit: bench.limit.to_string(),
        fractions: FRACTIONS.to_vec(),
        std_error: p
            .iter()
            .map(|&p| standard_error(p, settings.trials))
            .collect(),
        resolution_factor: resolution_factor(&FRACTIONS, &p),
        pass_probability: p,
        trials: settings.trials,
        model: bench.model.clone(),
        seconds: start.elapsed().as_secs_f64(),
    })
}

fn list(v: &[f64], digits: usize) -> String {
    v.iter()
        .map(|x| format_sig(*x, digits))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The finding for a result whose resolution factor exceeds the warning factor.
fn judge(bench: &Bench, result: &SimulationResult, settings: Settings) -> Option<Diagnostic> {
    let se = result.std_error.iter().copied().fold(0.0, f64::max);
    let message = format!(
        "{} limit {} ({}, line {}) simulated through the {} procedure as stated ({}): devices at {} × the limit pass with p = {} (standard error ≤ {}, {} trials, seed {})",
        bench.symbol,
        bench.limit,
        bench.filled.clause.id,
        bench.filled.location.line,
        bench.procedure,
        bench.model,
        list(&result.fractions, 3),
        list(&result.pass_probability, 3),
        format_sig(se, 2),
        settings.trials,
        settings.seed,
    );
    let d = match result.resolution_factor {
        None => Diagnostic::error(
            CODE,
            format!(
                "{message}: resolution factor r > {ERROR_FACTOR} (the procedure cannot tell half the limit from twice it with {} % confidence)",
                100.0 * CONFIDENCE
            ),
        ),
        Some(r) if r > ERROR_FACTOR => Diagnostic::error(
            CODE,
            format!(
                "{message}: resolution factor r = {} > {ERROR_FACTOR}",
                format_sig(r, 3)
            ),
        ),
        Some(r) if r > WARNING_FACTOR => Diagnostic::warning(
            CODE,
            format!(
                "{message}: resolution factor r = {} > {WARNING_FACTOR}",
                format_sig(r, 3)
            ),
        ),
        Some(_) => return None,
    };
    let mut d = d
        .clauses(bench.clauses.iter().copied())
        .at(bench.filled.path.clone(), bench.filled.location);
    for (f, label) in &bench.related {
        d = d.related(f.path.clone(), f.location, *label);
    }
    Some(d)
}

/// Every requirement of `spec` that a data-producing procedure verifies, on the bench.
pub fn bench(spec: &Spec, settings: Settings) -> BenchReport {
    let settings = Settings {
        trials: settings.trials.clamp(1, MAX_TRIALS),
        ..settings
    };
    let mut out = BenchReport::default();
    let (trace, _) = trace::trace(spec);
    // Only what an included test verifies through the bench's procedure (the compliance matrix).
    let verified = |requirement: &str, procedure: &str| {
        trace.iter().any(|t| {
            t.requirement == requirement
                && t.procedures.iter().any(|p| {
                    p == procedure
                        || p.strip_prefix(procedure)
                            .is_some_and(|rest| rest.starts_with('.'))
                })
        })
    };
    let candidates = drift::benches(spec)
        .into_iter()
        .chain(scale_factor_tolerance::benches(spec))
        .chain(scale_factor::benches(spec))
        .chain(asymmetry::benches(spec))
        .chain(scale_factor_sensitivity::benches(spec))
        .chain(alignment::benches(spec))
        .chain(alignment_repeatability::benches(spec))
        .chain(turn_on::benches(spec))
        .chain(bias::benches(spec))
        .chain(bias_repeatability::benches(spec))
        .chain(bias_temperature::benches(spec))
        .chain(input_rate_limits::benches(spec))
        .chain(bias_ramp::benches(spec))
        .filter(|c| match c {
            Ok(b) => verified(b.requirement, b.procedure),
            Err(n) => verified(n.requirement, n.procedure),
        });
    for candidate in candidates {
        let bench = match candidate {
            Ok(b) => b,
            Err(n) => {
                out.not_simulated.push(n);
                continue;
            }
        };
        match run(&bench, settings) {
            Ok(result) => {
                out.diagnostics.extend(judge(&bench, &result, settings));
                out.results.push(result);
            }
            Err(e) => out.not_simulated.push(NotSimulated {
                requirement: bench.requirement,
                procedure: bench.procedure,
                reason: e.to_string(),
            }),
        }
    }
    let benched: Vec<&str> = out
        .results
        .iter()
        .map(|r| r.requirement)
        .chain(out.not_simulated.iter().map(|n| n.requirement))
        .collect();
    let uncovered = coverage::uncovered(spec, &trace, &benched);
    out.not_simulated.extend(uncovered);
    out
}

/// `check` of one file's bytes with the bench's findings and results added.
pub fn check(path: &str, bytes: &[u8], options: Options, settings: Settings) -> SimulatedReport {
    let mut report = super::check(path, bytes, options);
    let Some(spec) = spec::load(path, bytes, options.limits).spec else {
        return SimulatedReport {
            report,
            simulation: Vec::new(),
            not_simulated: Vec::new(),
        };
    };
    let bench = bench(&spec, settings);
    report.diagnostics.extend(bench.diagnostics);
    diagnostic::sort(&mut report.diagnostics);
    SimulatedReport {
        report,
        simulation: bench.results,
        not_simulated: bench.not_simulated,
    }
}

/// A document without random drift limits: its simulated devices are noise free, so every trial
/// gives the procedure's systematic result.
#[cfg(test)]
pub(super) const NOISE_FREE: &str = bench_fixture!(
    "    errors:
      linearity:
        of_full_scale: 300 ppm
  input_axis_alignment:
    misalignment:
      limit: 1000 urad
tests:
  scale_factor_series:
    errors:
      linearity:
        classes: [acceptance]
    setup:
      rates:
        - {input_rate: 300 deg/s, direction: positive, revolutions: 30, measurements: 3}
        - {input_rate: 100 deg/s, direction: positive, revolutions: 10, measurements: 3}
        - {input_rate: 10 deg/s, direction: positive, revolutions: 1, measurements: 3}
        - {input_rate: 10 deg/s, direction: negative, revolutions: 1, measurements: 3}
        - {input_rate: 100 deg/s, direction: negative, revolutions: 10, measurements: 3}
        - {input_rate: 300 deg/s, direction: negative, revolutions: 30, measurements: 3}
  alignment_series:
    misalignment:
      classes: [acceptance]
    setup:
      table_rate: 0.1745 rad/s ± 0.00002 rad/s
      revolutions: 10
project:
  latitude: 45 deg
"
);
