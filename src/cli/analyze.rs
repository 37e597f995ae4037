//! `cvgspec analyze allan|psd|bias|scale-factor|misalignment DATA`: the Part II data reductions
//! (12.9.4, 12.11.4, 12.12.4) on a CSV or raw sample file, printed for a person or as JSON.
//!
//! Samples are converted to SI on entry (rad/s) and every result is printed in the unit named beside
//! it (the quantity module's canonical spelling). Bad data (a NaN, a gap, a non-numeric cell, a record
//! too short) exits 1 with its location; an unreadable file or a bad argument exits 2.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Subcommand, ValueEnum};
use serde::Serialize;

use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::analysis::allan::{
    TauSet, overlapping_allan_variance, overlapping_allan_variance_owned,
};
use crate::analysis::allan_fit::{DriftCoefficients, FitError};
use crate::analysis::bias::{Orientation, drift_bias};
use crate::analysis::confidence::{NoiseType, variance_interval};
use crate::analysis::misalignment::{PositionOutputs, input_axis_misalignment};
use crate::analysis::psd::{Sided, welch_psd};
use crate::analysis::random_drift::{Method, NoiseIdentifier, NoiseOptions, TermChoice};
use crate::analysis::scale_factor::{RateMeasurement, scale_factor};
use crate::data::csv::{CsvTable, parse_csv};
use crate::data::raw::{RawError, RawFormat, read_raw};
use crate::data::{DEFAULT_SAMPLE_BUDGET, Samples, sample_rate_from_times};
use crate::quantity::{Dimension, Quantity, Unit};

/// The settings of the noise identification (`analysis::random_drift::NoiseOptions`).
#[derive(Debug, Args)]
struct NoiseArgs {
    /// The estimator: `wls`, the IEEE 952 weighted fit, or `gls`, generalized least squares with
    /// the joint covariance of the points across τ.
    #[arg(long, value_enum, default_value_t = MethodArg::Wls)]
    method: MethodArg,
    /// Confidence level of the intervals.
    #[arg(long, default_value_t = 0.95)]
    confidence: f64,
    /// Fit exactly these terms, e.g. `N,B,K` (symbols of 5.3.3.2: N, B, K, R, Q); by default the
    /// significance test selects among N, B, K (and R, Q with --ramp, --quantization).
    #[arg(long)]
    terms: Option<String>,
    /// Let the fit consider a rate ramp R (5.3.3.2 d); a record that can ramp).
    #[arg(long)]
    ramp: bool,
    /// Let the fit consider quantization Q (5.3.3.2 e); a digital or angle output).
    #[arg(long)]
    quantization: bool,
    /// One-sided level of the test that drops a term the data do not support.
    #[arg(long, default_value_t = 0.01)]
    significance: f64,
    /// Shortest cluster time the fit reads, e.g. `0.5 s` (default: from the sample interval and
    /// the bandwidth).
    #[arg(long)]
    tau_min: Option<String>,
    /// Longest cluster time the fit reads (default: the whole curve).
    #[arg(long)]
    tau_max: Option<String>,
    /// The gyro's 5.3.11 bandwidth, e.g. `30 Hz`: the fit reads τ ≥ 10/f.
    #[arg(long)]
    bandwidth: Option<String>,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum MethodArg {
    Wls,
    Gls,
}

/// Reduce gyro test data as the Part II results subclauses prescribe.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    #[command(subcommand)]
    analysis: Analysis,
}

#[derive(Debug, Subcommand)]
enum Analysis {
    /// 12.11.4.1.2 b) overlapping Allan deviation, confidence intervals, and the N, B, K (R, Q when
    /// asked) the record supports, with their intervals.
    Allan {
        #[command(flatten)]
        input: SampleInput,
        /// Cluster times: `octave`, `all`, or a list of seconds `T1,T2,...`.
        #[arg(long, default_value = "octave")]
        taus: String,
        #[command(flatten)]
        noise: NoiseArgs,
    },
    /// 12.11.4.1.2 a) Welch power spectral density.
    Psd {
        #[command(flatten)]
        input: SampleInput,
        /// Samples per Welch segment (default: the largest power of two not above M/4).
        #[arg(long)]
        segment: Option<usize>,
        /// One-sided (variance = integral over 0..fs/2) or two-sided density.
        #[arg(long, value_enum, default_value_t = SidedArg::One)]
        sided: SidedArg,
    },
    /// 12.11.4.1.1 bias DF with the earth-rate component removed.
    Bias {
        #[command(flatten)]
        input: SampleInput,
        /// Direction of the input reference axis.
        #[arg(long, value_enum)]
        orientation: OrientationArg,
        /// Latitude of the test site, e.g. `45.2 deg` (a bare number is in degrees).
        #[arg(long, allow_hyphen_values = true)]
        latitude: Option<String>,
    },
    /// 12.9.4.1 scale factor, 12.9.4.2.1 linearity error, 12.9.4.2.2 asymmetry (CSV with `table_rate`
    /// and `output`, rows grouped by `segment` if present).
    ScaleFactor {
        #[command(flatten)]
        file: FileInput,
        /// Unit of the `table_rate` column.
        #[arg(long, default_value = "deg/s")]
        unit: String,
        /// Unit of the `output` column (V, LSB, Hz, ...; `1` for a plain number).
        #[arg(long, default_value = "1")]
        output_unit: String,
    },
    /// 12.12.4.1 misalignment of the IA to the IRA (CSV with `position` 0|90, `direction` +|-,
    /// `output`).
    Misalignment {
        #[command(flatten)]
        file: FileInput,
        /// Table rate magnitude, e.g. `10 deg/s`.
        #[arg(long)]
        table_rate: String,
        /// Scale factor of 12.9.4.1, e.g. `0.01 V/(deg/s)` (or `1` for an indicated-rate output).
        #[arg(long)]
        scale_factor: String,
        /// Unit of the `output` column (default: `--unit` when the scale factor is a plain number,
        /// else the SI unit of the output).
        #[arg(long)]
        output_unit: Option<String>,
        /// Rate unit for a plain-number scale factor's output.
        #[arg(long, default_value = "deg/s")]
        unit: String,
    },
}

#[derive(Debug, Args)]
struct FileInput {
    /// The data file (.csv).
    data: PathBuf,
    /// Human-readable or JSON output.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    format: OutputFormat,
    /// Largest number of rows or samples to read.
    #[arg(long, default_value_t = DEFAULT_SAMPLE_BUDGET)]
    max_samples: usize,
}

#[derive(Debug, Args)]
struct SampleInput {
    #[command(flatten)]
    file: FileInput,
    /// File format (default from the extension: .csv, .f64, .f32).
    #[arg(long, value_enum)]
    input_format: Option<InputFormat>,
    /// CSV column holding the samples (default `rate`, else the only numeric column).
    #[arg(long)]
    column: Option<String>,
    /// Sample rate, `100` or `100Hz` (default: from the CSV `time_s` column).
    #[arg(long)]
    sample_rate: Option<String>,
    /// Unit of the samples.
    #[arg(long, default_value = "deg/s")]
    unit: String,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum OutputFormat {
    Human,
    Json,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum InputFormat {
    Csv,
    F64le,
    F32le,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum SidedArg {
    One,
    Two,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum OrientationArg {
    /// IRA vertical, up (`simulate --orientation ira-up`).
    #[value(alias = "ira-up", alias = "vertical")]
    Up,
    /// IRA vertical, down.
    #[value(alias = "ira-down")]
    Down,
    /// IRA horizontal, north.
    #[value(alias = "ira-north", alias = "horizontal")]
    North,
    /// IRA horizontal, south.
    #[value(alias = "ira-south")]
    South,
    /// IRA horizontal, east.
    #[value(alias = "ira-east")]
    East,
    /// IRA horizontal, west.
    #[value(alias = "ira-west")]
    West,
    /// IRA parallel to the earth's axis.
    #[value(alias = "ira-polar")]
    Polar,
}

/// Why a command failed: bad data (exit 1) or a command that could not run (exit 2).
enum Failure {
    Data(String),
    Usage(String),
}

fn data(e: impl std::fmt::Display) -> Failure {
    Failure::Data(e.to_string())
}

fn usage(e: impl std::fmt::Display) -> Failure {
    Failure::Usage(e.to_string())
}

/// Runs `cvgspec analyze`.
pub fn run(args: AnalyzeArgs) -> ExitCode {
    let path = match &args.analysis {
        Analysis::Allan { input, .. }
        | Analysis::Psd { input, .. }
        | Analysis::Bias { input, .. } => &input.file.data,
        Analysis::ScaleFactor { file, .. } | Analysis::Misalignment { file, .. } => &file.data,
    };
    match dispatch(&args.analysis) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(Failure::Data(m)) => {
            eprintln!("error: {}: {m}", path.display());
            ExitCode::from(EXIT_FINDINGS)
        }
        Err(Failure::Usage(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(EXIT_USAGE)
        }
    }
}

fn dispatch(analysis: &Analysis) -> Result<String, Failure> {
    match analysis {
        Analysis::Allan { input, taus, noise } => allan(input, taus, noise),
        Analysis::Psd {
            input,
            segment,
            sided,
        } => psd(input, *segment, *sided),
        Analysis::Bias {
            input,
            orientation,
            latitude,
        } => bias(input, *orientation, latitude.as_deref()),
        Analysis::ScaleFactor {
            file,
            unit,
            output_unit,
        } => scale_factor_cmd(file, unit, output_unit),
        Analysis::Misalignment {
            file,
            table_rate,
            scale_factor,
            output_unit,
            unit,
        } => misalignment(file, table_rate, scale_factor, output_unit.as_deref(), unit),
    }
}

// ---- inputs ---------------------------------------------------------------------------------------

fn unit_for(text: &str, expected: Dimension, what: &str) -> Result<Unit, Failure> {
    Unit::parse_for(text, expected).map_err(|e| usage(format!("{what}: {e}")))
}

fn fixed_unit(text: &str) -> Unit {
    // spellings written in this file; the quantity module's contract accepts each of them
    Unit::parse(text).unwrap_or_else(|_| Unit::one())
}

/// A quantity of the expected dimension; a bare number is taken in `bare` units.
fn quantity_for(text: &str, expected: Dimension, bare: &str, what: &str) -> Result<f64, Failure> {
    if let Ok(v) = text.trim().parse::<f64>() {
        if !v.is_finite() {
            return Err(usage(format!("{what}: `{text}` is not a finite number")));
        }
        return Ok(fixed_unit(bare).to_si(v));
    }
    Quantity::parse_for(text, expected)
        .map(|q| q.si())
        .map_err(|e| usage(format!("{what}: {e}")))
}

fn read_text(path: &Path) -> Result<String, Failure> {
    std::fs::read_to_string(path).map_err(|e| usage(format!("cannot read {}: {e}", path.display())))
}

fn load_csv<'a>(text: &'a str, file: &FileInput) -> Result<CsvTable<'a>, Failure> {
    parse_csv(text, file.max_samples).map_err(data)
}

/// The samples (in their file unit) and the sample rate in Hz.
fn load_samples(input: &SampleInput) -> Result<(Samples, f64), Failure> {
    let (samples, rate) = load_samples_with(input, true)?;
    let rate = rate.ok_or_else(|| usage("no sample rate: pass --sample-rate".to_string()))?;
    Ok((samples, rate))
}

/// The samples and, if given or found (or an error when `need_rate`), the sample rate in Hz.
fn load_samples_with(
    input: &SampleInput,
    need_rate: bool,
) -> Result<(Samples, Option<f64>), Failure> {
    let path = &input.file.data;
    let format = match input.input_format {
        Some(f) => f,
        None => match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => InputFormat::Csv,
            Some("f64") => InputFormat::F64le,
            Some("f32") => InputFormat::F32le,
            _ => {
                return Err(usage(format!(
                    "cannot tell the format of {} from its extension: pass --input-format csv|f64le|f32le",
                    path.display()
                )));
            }
        },
    };
    let given_rate = input
        .sample_rate
        .as_deref()
        .map(|s| quantity_for(s, Dimension::FREQUENCY, "Hz", "--sample-rate"))
        .transpose()?;
    if let Some(r) = given_rate
        && r <= 0.0
    {
        return Err(usage(format!("--sample-rate: {r} Hz is not positive")));
    }
    match format {
        InputFormat::Csv => {
            let text = read_text(path)?;
            let table = load_csv(&text, &input.file)?;
            let column = table.sample_column(input.column.as_deref()).map_err(data)?;
            let samples = table.numbers(&column).map_err(data)?;
            let rate = match given_rate {
                Some(r) => Some(r),
                None if table.has_column("time_s") => {
                    let times = table.numbers("time_s").map_err(data)?;
                    if need_rate {
                        Some(sample_rate_from_times(&times, &table.lines()).map_err(data)?)
                    } else {
                        None
                    }
                }
                None if need_rate => {
                    return Err(usage(
                        "the CSV has no `time_s` column: pass --sample-rate".to_string(),
                    ));
                }
                None => None,
            };
            Ok((Samples::F64(samples), rate))
        }
        InputFormat::F64le | InputFormat::F32le => {
            if need_rate && given_rate.is_none() {
                return Err(usage(
                    "a raw sample file carries no time: pass --sample-rate".to_string(),
                ));
            }
            let raw = if format == InputFormat::F64le {
                RawFormat::F64le
            } else {
                RawFormat::F32le
            };
            let mut f = std::fs::File::open(path)
                .map_err(|e| usage(format!("cannot read {}: {e}", path.display())))?;
            let bytes = f
                .metadata()
                .map_err(|e| usage(format!("cannot read {}: {e}", path.display())))?
                .len();
            let samples =
                read_raw(&mut f, bytes, raw, input.file.max_samples).map_err(|e| match e {
                    RawError::Io(e) => usage(format!("cannot read {}: {e}", path.display())),
                    RawError::Data(d) => data(d),
                })?;
            Ok((samples, given_rate))
        }
    }
}

// ---- output ---------------------------------------------------------------------------------------

#[derive(Serialize)]
struct Value {
    value: f64,
    unit: String,
}

impl Value {
    fn from_si(v: f64, unit: &Unit) -> Value {
        Value {
            value: unit.from_si(v),
            unit: unit.canonical().to_string(),
        }
    }
}

fn json(v: &impl Serialize) -> Result<String, Failure> {
    // every value is finite (the analyses reject non-finite input), so serialization cannot fail
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| data(format!("cannot write JSON: {e}")))
}

// ---- allan ----------------------------------------------------------------------------------------

#[derive(Serialize)]
struct AllanJson {
    samples: usize,
    sample_rate_hz: f64,
    tau_s: Vec<f64>,
    adev: Vec<f64>,
    adev_unit: String,
    terms: Vec<usize>,
    confidence: f64,
    ci_low: Vec<f64>,
    ci_high: Vec<f64>,
    fit: FitJson,
    read_off: FitJson,
    noise: NoiseJson,
}

/// How the coefficients were identified (`analysis::random_drift`).
#[derive(Serialize)]
struct NoiseJson {
    method: &'static str,
    method_description: &'static str,
    terms_fitted: Vec<&'static str>,
    terms_dropped: Vec<DroppedJson>,
    significance: f64,
    tau_min_s: f64,
    tau_max_s: f64,
    tau_rule: String,
}

#[derive(Serialize)]
struct DroppedJson {
    term: &'static str,
    z: f64,
}

#[derive(Serialize)]
#[allow(non_snake_case)] // the standard's symbols
struct FitJson {
    N: Coefficient,
    B: Coefficient,
    K: Coefficient,
    R: Coefficient,
    Q: Coefficient,
}

/// A fitted coefficient with, when the fit gives one, its confidence interval (same unit, at the
/// `confidence` level of the output; see `analysis::random_drift`; an upper bound the data do not
/// give is null).
#[derive(Serialize)]
struct Coefficient {
    value: f64,
    unit: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    ci_low: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ci_high: Option<f64>,
}

impl FitJson {
    /// The coefficients `c` with the intervals `ci` (N, B, K, R, Q order; SI).
    fn new(c: &DriftCoefficients, ci: [Option<(f64, f64)>; 5]) -> FitJson {
        let term = |v: f64, ci: Option<(f64, f64)>, unit: &str| {
            let unit = fixed_unit(unit);
            Coefficient {
                value: unit.from_si(v),
                unit: unit.canonical().to_string(),
                ci_low: ci.map(|c| unit.from_si(c.0)),
                ci_high: ci.map(|c| unit.from_si(c.1)),
            }
        };
        FitJson {
            N: term(c.n, ci[0], "deg/sqrt(h)"),
            B: term(c.b, ci[1], "deg/h"),
            K: term(c.k, ci[2], "(deg/h)/sqrt(h)"),
            R: term(c.r, ci[3], "(deg/h)/h"),
            Q: term(c.q, ci[4], "deg"),
        }
    }
}

fn parse_taus(text: &str) -> Result<TauSet, Failure> {
    match text {
        "octave" => Ok(TauSet::Octave),
        "all" => Ok(TauSet::All),
        list => list
            .split(',')
            .map(|t| quantity_for(t, Dimension::TIME, "s", "--taus"))
            .collect::<Result<Vec<_>, _>>()
            .map(TauSet::Seconds),
    }
}

/// The noise options of the command line.
fn noise_options(args: &NoiseArgs) -> Result<NoiseOptions, Failure> {
    let mut o = NoiseOptions::new(args.ramp, args.quantization);
    o.method = match args.method {
        MethodArg::Wls => Method::Wls,
        MethodArg::Gls => Method::Gls,
    };
    o.confidence = args.confidence;
    o.significance = args.significance;
    if let Some(list) = &args.terms {
        let terms = list
            .split(',')
            .map(|t| {
                let t = t.trim();
                [
                    NoiseType::AngleRandomWalk,
                    NoiseType::BiasInstability,
                    NoiseType::RateRandomWalk,
                    NoiseType::RateRamp,
                    NoiseType::Quantization,
                ]
                .into_iter()
                .find(|n| n.symbol() == t)
                .ok_or_else(|| {
                    usage(format!(
                        "--terms: expected a list of N, B, K, R, Q, found `{t}`"
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        o.terms = TermChoice::Fixed(terms);
    }
    let time = |t: &Option<String>, flag| {
        t.as_deref()
            .map(|t| quantity_for(t, Dimension::TIME, "s", flag))
            .transpose()
    };
    o.tau_min = time(&args.tau_min, "--tau-min")?;
    o.tau_max = time(&args.tau_max, "--tau-max")?;
    o.bandwidth = args
        .bandwidth
        .as_deref()
        .map(|t| quantity_for(t, Dimension::FREQUENCY, "Hz", "--bandwidth"))
        .transpose()?;
    Ok(o)
}

fn allan(input: &SampleInput, taus: &str, args: &NoiseArgs) -> Result<String, Failure> {
    let unit = unit_for(&input.unit, Dimension::ANGULAR_RATE, "--unit")?;
    let taus = parse_taus(taus)?;
    let confidence = args.confidence;
    if !(confidence > 0.0 && confidence < 1.0) {
        return Err(usage(format!(
            "--confidence: {confidence} is not between 0 and 1"
        )));
    }
    let options = noise_options(args)?;
    let (samples, rate_hz) = load_samples(input)?;
    // σ² is homogeneous of degree 2: compute in the file's unit, then scale; an f64 record becomes
    // the work buffer itself, an f32 record (half the memory) is widened into one
    let avar = match samples {
        Samples::F64(v) => overlapping_allan_variance_owned(v, 1.0 / rate_hz, &taus),
        Samples::F32(v) => overlapping_allan_variance(&v, 1.0 / rate_hz, &taus),
    }
    .map_err(data)?;
    let k2 = unit.si_factor() * unit.si_factor();
    let mut avar = avar;
    for p in &mut avar.points {
        p.avar *= k2;
    }
    let adev_unit = fixed_unit("deg/h");
    let identified = match NoiseIdentifier::new(options.clone()).identify(&avar) {
        Ok(id) => Some(id),
        // a constant record: every σ² is exactly zero, and so is every coefficient
        Err(FitError::NoVariance) => None,
        Err(e) => return Err(usage(e)),
    };
    let zero = DriftCoefficients {
        n: 0.0,
        b: 0.0,
        k: 0.0,
        r: 0.0,
        q: 0.0,
    };
    let (fit, read_off, edfs, intervals) = match &identified {
        Some(f) => (f.fit, f.read_off, f.edf.clone(), f.intervals),
        None => (zero, zero, vec![1.0; avar.points.len()], [None; 5]),
    };
    let noise = NoiseJson {
        method: options.method.name(),
        method_description: options.method.description(),
        terms_fitted: identified
            .iter()
            .flat_map(|f| f.terms.iter().map(|t| t.symbol()))
            .collect(),
        terms_dropped: identified
            .iter()
            .flat_map(|f| {
                f.dropped.iter().map(|d| DroppedJson {
                    term: d.term.symbol(),
                    z: d.z,
                })
            })
            .collect(),
        significance: options.significance,
        tau_min_s: identified.as_ref().map_or(0.0, |f| f.tau_range.0),
        tau_max_s: identified.as_ref().map_or(0.0, |f| {
            f.tau_range.1.min(avar.points.last().map_or(0.0, |p| p.tau))
        }),
        tau_rule: identified.as_ref().map_or_else(
            || "no variance to fit".to_owned(),
            |f| f.tau_rule.to_string(),
        ),
    };
    let mut ci_low = Vec::new();
    let mut ci_high = Vec::new();
    for (p, nu) in avar.points.iter().zip(&edfs) {
        let (lo, hi) = variance_interval(p.avar, *nu, confidence).map_err(usage)?;
        ci_low.push(adev_unit.from_si(lo.sqrt()));
        ci_high.push(adev_unit.from_si(hi.sqrt()));
    }
    let out = AllanJson {
        samples: avar.samples,
        sample_rate_hz: rate_hz,
        tau_s: avar.points.iter().map(|p| p.tau).collect(),
        adev: avar
            .points
            .iter()
            .map(|p| adev_unit.from_si(p.adev()))
            .collect(),
        adev_unit: adev_unit.canonical().to_string(),
        terms: avar.points.iter().map(|p| p.terms).collect(),
        confidence,
        ci_low,
        ci_high,
        fit: FitJson::new(&fit, intervals),
        read_off: FitJson::new(&read_off, [None; 5]),
        noise,
    };
    if input.file.format == OutputFormat::Json {
        return json(&out);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "overlapping Allan deviation (12.11.4.1.2 b)): {} samples at {} Hz",
        out.samples, out.sample_rate_hz
    );
    let _ = writeln!(
        s,
        "{:>14} {:>14} {:>12} {:>14} {:>14}",
        "tau [s]",
        format!("adev [{}]", out.adev_unit),
        "terms",
        format!("{:.0}% low", confidence * 100.0),
        format!("{:.0}% high", confidence * 100.0)
    );
    for i in 0..out.tau_s.len() {
        let _ = writeln!(
            s,
            "{:>14.6e} {:>14.6e} {:>12} {:>14.6e} {:>14.6e}",
            out.tau_s[i], out.adev[i], out.terms[i], out.ci_low[i], out.ci_high[i]
        );
    }
    let n = &out.noise;
    let _ = writeln!(s, "fit ({}): {}", n.method, n.method_description);
    let _ = writeln!(
        s,
        "  tau {:.6e} s .. {:.6e} s ({})",
        n.tau_min_s, n.tau_max_s, n.tau_rule
    );
    let dropped: Vec<String> = n
        .terms_dropped
        .iter()
        .map(|d| format!("{} (z = {:.2})", d.term, d.z))
        .collect();
    let _ = writeln!(
        s,
        "  terms fitted: {}; dropped at the {} % significance level: {}",
        if n.terms_fitted.is_empty() {
            "none".to_owned()
        } else {
            n.terms_fitted.join(", ")
        },
        n.significance * 100.0,
        if dropped.is_empty() {
            "none".to_owned()
        } else {
            dropped.join(", ")
        }
    );
    for (name, f, r) in [
        ("N", &out.fit.N, &out.read_off.N),
        ("B", &out.fit.B, &out.read_off.B),
        ("K", &out.fit.K, &out.read_off.K),
        ("R", &out.fit.R, &out.read_off.R),
        ("Q", &out.fit.Q, &out.read_off.Q),
    ] {
        let ci = match (f.ci_low, f.ci_high) {
            (Some(lo), Some(hi)) => format!("   {:.0}% [{lo:.6e}, {hi:.6e}]", confidence * 100.0),
            _ => String::new(),
        };
        let _ = writeln!(
            s,
            "  {name} = {:.6e} {}{ci}   (read-off {:.6e})",
            f.value, f.unit, r.value
        );
    }
    Ok(s)
}

// ---- psd ------------------------------------------------------------------------------------------

#[derive(Serialize)]
struct PsdJson {
    samples: usize,
    sample_rate_hz: f64,
    segment_len: usize,
    segments: usize,
    freq_hz: Vec<f64>,
    psd: Vec<f64>,
    psd_unit: String,
    sided: &'static str,
}

fn psd(input: &SampleInput, segment: Option<usize>, sided: SidedArg) -> Result<String, Failure> {
    let unit = unit_for(&input.unit, Dimension::ANGULAR_RATE, "--unit")?;
    let (samples, rate_hz) = load_samples(input)?;
    let sided = match sided {
        SidedArg::One => Sided::One,
        SidedArg::Two => Sided::Two,
    };
    let p = match &samples {
        Samples::F64(v) => welch_psd(v, rate_hz, segment, sided),
        Samples::F32(v) => welch_psd(v, rate_hz, segment, sided),
    }
    .map_err(data)?;
    let psd_unit = fixed_unit("(deg/h)^2/Hz");
    // the PSD is homogeneous of degree 2 in the samples
    let k2 = unit.si_factor() * unit.si_factor();
    let out = PsdJson {
        samples: samples.len(),
        sample_rate_hz: rate_hz,
        segment_len: p.segment_len,
        segments: p.segments,
        psd: p.psd.iter().map(|v| psd_unit.from_si(v * k2)).collect(),
        freq_hz: p.freq_hz,
        psd_unit: psd_unit.canonical().to_string(),
        sided: p.sided.name(),
    };
    if input.file.format == OutputFormat::Json {
        return json(&out);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Welch PSD (12.11.4.1.2 a)), {}-sided, Hann window, {} segments of {} samples",
        out.sided, out.segments, out.segment_len
    );
    let _ = writeln!(
        s,
        "{:>14} {:>22}",
        "freq [Hz]",
        format!("psd [{}]", out.psd_unit)
    );
    for (f, v) in out.freq_hz.iter().zip(&out.psd) {
        let _ = writeln!(s, "{f:>14.6e} {v:>22.6e}");
    }
    Ok(s)
}

// ---- bias -----------------------------------------------------------------------------------------

#[derive(Serialize)]
struct BiasJson {
    bias: Value,
    earth_rate_removed: Value,
}

fn bias(
    input: &SampleInput,
    orientation: OrientationArg,
    latitude: Option<&str>,
) -> Result<String, Failure> {
    let unit = unit_for(&input.unit, Dimension::ANGULAR_RATE, "--unit")?;
    let orientation = match orientation {
        OrientationArg::Up => Orientation::Up,
        OrientationArg::Down => Orientation::Down,
        OrientationArg::North => Orientation::North,
        OrientationArg::South => Orientation::South,
        OrientationArg::East => Orientation::East,
        OrientationArg::West => Orientation::West,
        OrientationArg::Polar => Orientation::Polar,
    };
    let needs_latitude = matches!(
        orientation,
        Orientation::Up | Orientation::Down | Orientation::North | Orientation::South
    );
    let latitude = match latitude {
        Some(l) => quantity_for(l, Dimension::ANGLE, "deg", "--latitude")?,
        None if needs_latitude => {
            return Err(usage(
                "--latitude is needed for an up, down, north or south orientation".to_string(),
            ));
        }
        None => 0.0,
    };
    let (samples, _) = load_samples_with(input, false)?;
    let k = unit.si_factor();
    let si = samples.to_f64_scaled(k);
    let b = drift_bias(&si, orientation, latitude).map_err(data)?;
    let out_unit = fixed_unit("deg/h");
    let out = BiasJson {
        bias: Value::from_si(b.bias, &out_unit),
        earth_rate_removed: Value::from_si(b.earth_rate_removed, &out_unit),
    };
    if input.file.format == OutputFormat::Json {
        return json(&out);
    }
    Ok(format!(
        "bias DF (12.11.4.1.1): {:.6e} {}\nearth rate removed: {:.6e} {}\n",
        out.bias.value, out.bias.unit, out.earth_rate_removed.value, out.earth_rate_removed.unit
    ))
}

// ---- scale factor ---------------------------------------------------------------------------------

#[derive(Serialize)]
struct ScaleFactorJson {
    scale_factor: Value,
    bias: Value,
    zero_rate_output: Value,
    linearity: LinearityJson,
    asymmetry: AsymmetryJson,
}

#[derive(Serialize)]
struct LinearityJson {
    max: Value,
    max_of_full_scale: Value,
    rates: Vec<f64>,
    residuals: Vec<f64>,
    unit: String,
}

#[derive(Serialize)]
struct AsymmetryJson {
    max: Option<Value>,
    rates: Vec<f64>,
    values: Vec<f64>,
    rate_unit: String,
    unit: String,
}

/// Means of `values` per group, in order of first appearance.
fn group_means(keys: &[&str], values: &[f64]) -> Vec<f64> {
    let mut order: Vec<&str> = Vec::new();
    let mut sums: Vec<(crate::analysis::compensated::CompensatedSum, usize)> = Vec::new();
    for (k, v) in keys.iter().zip(values) {
        let i = match order.iter().position(|o| o == k) {
            Some(i) => i,
            None => {
                order.push(k);
                sums.push(Default::default());
                order.len() - 1
            }
        };
        sums[i].0.add(*v);
        sums[i].1 += 1;
    }
    sums.iter().map(|(s, n)| s.value() / *n as f64).collect()
}

fn scale_factor_cmd(file: &FileInput, unit: &str, output_unit: &str) -> Result<String, Failure> {
    let rate_unit = unit_for(unit, Dimension::ANGULAR_RATE, "--unit")?;
    let out_unit = Unit::parse(output_unit).map_err(|e| usage(format!("--output-unit: {e}")))?;
    let text = read_text(&file.data)?;
    let table = load_csv(&text, file)?;
    let rates = table.numbers("table_rate").map_err(data)?;
    let outputs = table.numbers("output").map_err(data)?;
    let (rates, outputs) = if table.has_column("segment") {
        let seg = table.texts("segment").map_err(data)?;
        (group_means(&seg, &rates), group_means(&seg, &outputs))
    } else {
        (rates, outputs)
    };
    let points: Vec<RateMeasurement> = rates
        .iter()
        .zip(&outputs)
        .map(|(&r, &o)| RateMeasurement {
            input_rate: rate_unit.to_si(r),
            output: out_unit.to_si(o),
        })
        .collect();
    let r = scale_factor(&points).map_err(data)?;
    let numerator = match out_unit.canonical() {
        c if c.contains(['/', ' ', '*']) => format!("({c})"),
        c => c.to_string(),
    };
    let sf_unit = Unit::parse(&format!("{numerator}/({})", rate_unit.canonical()))
        .map_err(|e| usage(format!("--output-unit: {e}")))?;
    let bias_unit = fixed_unit("deg/h");
    let ppm = fixed_unit("ppm");
    let out = ScaleFactorJson {
        scale_factor: Value::from_si(r.scale_factor, &sf_unit),
        bias: Value::from_si(r.bias, &bias_unit),
        zero_rate_output: Value::from_si(r.zero_rate_output, &out_unit),
        linearity: LinearityJson {
            max: Value::from_si(r.max_linearity_error, &rate_unit),
            max_of_full_scale: Value::from_si(r.max_linearity_error_of_full_scale, &ppm),
            rates: r.rates.iter().map(|v| rate_unit.from_si(*v)).collect(),
            residuals: r.residuals.iter().map(|v| rate_unit.from_si(*v)).collect(),
            unit: rate_unit.canonical().to_string(),
        },
        asymmetry: AsymmetryJson {
            max: r.max_asymmetry().map(|a| Value::from_si(a, &ppm)),
            rates: r
                .asymmetry
                .iter()
                .map(|a| rate_unit.from_si(a.rate))
                .collect(),
            values: r
                .asymmetry
                .iter()
                .map(|a| ppm.from_si(a.asymmetry))
                .collect(),
            rate_unit: rate_unit.canonical().to_string(),
            unit: ppm.canonical().to_string(),
        },
    };
    if file.format == OutputFormat::Json {
        return json(&out);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "scale factor (12.9.4.1): {:.9e} {}",
        out.scale_factor.value, out.scale_factor.unit
    );
    let _ = writeln!(
        s,
        "zero-rate output: {:.6e} {} (bias {:.6e} {})",
        out.zero_rate_output.value, out.zero_rate_output.unit, out.bias.value, out.bias.unit
    );
    let _ = writeln!(
        s,
        "linearity error (12.9.4.2.1): max {:.6e} {} = {:.3} ppm of full scale",
        out.linearity.max.value, out.linearity.max.unit, out.linearity.max_of_full_scale.value
    );
    match &out.asymmetry.max {
        Some(a) => {
            let _ = writeln!(s, "asymmetry (12.9.4.2.2): max {:.3} {}", a.value, a.unit);
        }
        None => {
            let _ = writeln!(
                s,
                "asymmetry (12.9.4.2.2): no rate was measured in both directions"
            );
        }
    }
    Ok(s)
}

// ---- misalignment ---------------------------------------------------------------------------------

#[derive(Serialize)]
struct MisalignmentJson {
    delta1: Value,
    delta2: Value,
    alpha: Value,
}

fn misalignment(
    file: &FileInput,
    table_rate: &str,
    scale_factor: &str,
    output_unit: Option<&str>,
    unit: &str,
) -> Result<String, Failure> {
    let theta_dot =
        quantity_for(table_rate, Dimension::ANGULAR_RATE, "rad/s", "--table-rate")?.abs();
    let (s_si, plain) = match scale_factor.trim().parse::<f64>() {
        Ok(v) => (v, true),
        Err(_) => {
            let q =
                Quantity::parse(scale_factor).map_err(|e| usage(format!("--scale-factor: {e}")))?;
            (q.si(), q.dimension() == Dimension::DIMENSIONLESS)
        }
    };
    let out_unit = match output_unit {
        Some(u) => Unit::parse(u).map_err(|e| usage(format!("--output-unit: {e}")))?,
        None if plain => unit_for(unit, Dimension::ANGULAR_RATE, "--unit")?,
        None => Unit::one(),
    };
    let text = read_text(&file.data)?;
    let table = load_csv(&text, file)?;
    let position = table.texts("position").map_err(data)?;
    let direction = table.texts("direction").map_err(data)?;
    let output = table.numbers("output").map_err(data)?;
    let lines = table.lines();
    let mut groups: [[Vec<f64>; 2]; 2] = Default::default();
    for (i, ((p, d), o)) in position.iter().zip(&direction).zip(&output).enumerate() {
        let pi = match *p {
            "0" => 0,
            "90" => 1,
            other => {
                return Err(data(format!(
                    "line {}, column `position`: `{other}` is not 0 or 90",
                    lines[i]
                )));
            }
        };
        let di = match *d {
            "+" => 0,
            "-" => 1,
            other => {
                return Err(data(format!(
                    "line {}, column `direction`: `{other}` is not + or -",
                    lines[i]
                )));
            }
        };
        groups[pi][di].push(out_unit.to_si(*o));
    }
    let mean = |v: &Vec<f64>, name: &str| -> Result<f64, Failure> {
        if v.is_empty() {
            return Err(data(format!(
                "no rows for {name} (12.12.3.1 needs all four runs)"
            )));
        }
        Ok(crate::analysis::compensated::sum(v.iter().copied()) / v.len() as f64)
    };
    let initial = PositionOutputs {
        positive: mean(&groups[0][0], "position 0, direction +")?,
        negative: mean(&groups[0][1], "position 0, direction -")?,
    };
    let rotated = PositionOutputs {
        positive: mean(&groups[1][0], "position 90, direction +")?,
        negative: mean(&groups[1][1], "position 90, direction -")?,
    };
    let m = input_axis_misalignment(initial, rotated, s_si, theta_dot).map_err(data)?;
    let mrad = fixed_unit("mrad");
    let out = MisalignmentJson {
        delta1: Value::from_si(m.delta1, &mrad),
        delta2: Value::from_si(m.delta2, &mrad),
        alpha: Value::from_si(m.alpha, &mrad),
    };
    if file.format == OutputFormat::Json {
        return json(&out);
    }
    Ok(format!(
        "misalignment (12.12.4.1): delta1 = {:.6} {u}, delta2 = {:.6} {u}, alpha = {:.6} {u}\n",
        out.delta1.value,
        out.delta2.value,
        out.alpha.value,
        u = out.alpha.unit
    ))
}
