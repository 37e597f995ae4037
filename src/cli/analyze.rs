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
    TauSet, overlapping_allan_variance_owned, overlapping_allan_variance_segments,
};
use crate::analysis::allan_fit::{DriftCoefficients, FitError};
use crate::analysis::bias::{Orientation, drift_bias};
use crate::analysis::confidence::{NoiseType, variance_interval};
use crate::analysis::misalignment::{PositionOutputs, input_axis_misalignment};
use crate::analysis::psd::{Sided, welch_psd};
use crate::analysis::random_drift::{Method, NoiseIdentifier, NoiseOptions, TermChoice};
use crate::analysis::scale_factor::{RateMeasurement, scale_factor};
use crate::data::csv::{CsvOptions, CsvRows, Kind, Table, read_table};
use crate::data::frames::FrameCounter;
use crate::data::raw::{RawFile, RawFormat, View};
use crate::data::record::{Record, RecordSpec};
use crate::data::{DEFAULT_SAMPLE_BUDGET, Decimal, GapPolicy, ReadError};
use crate::export::{ExportFormat, GyroNoise};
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
        /// Print the gyro noise block a robotics tool reads instead of the table (conventions in
        /// the README).
        #[arg(long, value_enum)]
        export: Option<ExportArg>,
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
    /// The data file (.csv, .tsv).
    data: PathBuf,
    /// Human-readable or JSON output.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    format: OutputFormat,
    /// Largest number of rows or samples to read.
    #[arg(long, default_value_t = DEFAULT_SAMPLE_BUDGET)]
    max_samples: usize,
    /// CSV cell separator: `,`, `;`, `tab` (default: from the header line).
    #[arg(long)]
    delimiter: Option<String>,
    /// Decimal separator of the CSV numbers: `.` or `,` (a decimal comma needs `;` or tab between
    /// cells).
    #[arg(long, default_value = ".")]
    decimal: String,
}

#[derive(Debug, Args)]
struct SampleInput {
    #[command(flatten)]
    file: FileInput,
    /// File format (default from the extension: .csv, .tsv, .f64, .f32).
    #[arg(long, value_enum)]
    input_format: Option<InputFormat>,
    /// CSV column holding the samples (default `rate`, else the only numeric column).
    #[arg(long)]
    column: Option<String>,
    /// Sample rate, `100` or `100Hz` (default: from the CSV time channel).
    #[arg(long)]
    sample_rate: Option<String>,
    /// CSV time channel giving the sample rate (default `time_s`, else `time`); it must increase.
    #[arg(long)]
    time_column: Option<String>,
    /// CSV frame counter channel: a dropped or repeated frame is an error unless --gaps says else.
    #[arg(long)]
    frame_counter: Option<String>,
    /// The count at which the frame counter wraps to 0 (e.g. 65536 for 16 bits).
    #[arg(long, requires = "frame_counter")]
    frame_modulus: Option<u64>,
    /// At dropped frames: `error`, `split` (reduce the gap-free segments together) or `fill`
    /// (interpolate linearly); repeated frames are dropped by split and fill.
    #[arg(long, value_enum, default_value_t = GapsArg::Error, requires = "frame_counter")]
    gaps: GapsArg,
    /// Unit of the samples (default: the unit in the column's header, e.g. `rate [deg/s]`, else deg/s).
    #[arg(long)]
    unit: Option<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum ExportArg {
    /// Kalibr imu.yaml gyro keys (continuous-time densities).
    Kalibr,
    /// OpenVINS kalibr_imu_chain.yaml gyro keys (continuous-time densities).
    Openvins,
    /// ORB-SLAM3 settings IMU.NoiseGyro, IMU.GyroWalk (continuous-time densities).
    #[value(name = "orb-slam3")]
    OrbSlam3,
    /// Gazebo SDF imu angular_velocity noise (per-sample stddev).
    Gazebo,
}

impl From<ExportArg> for ExportFormat {
    fn from(a: ExportArg) -> ExportFormat {
        match a {
            ExportArg::Kalibr => ExportFormat::Kalibr,
            ExportArg::Openvins => ExportFormat::OpenVins,
            ExportArg::OrbSlam3 => ExportFormat::OrbSlam3,
            ExportArg::Gazebo => ExportFormat::Gazebo,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum GapsArg {
    Error,
    Split,
    Fill,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum OutputFormat {
    Human,
    Json,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum InputFormat {
    Csv,
    Tsv,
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
        Analysis::Allan {
            input,
            taus,
            noise,
            export,
        } => allan(input, taus, noise, *export),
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

/// The CSV options of the command line.
fn csv_options(file: &FileInput, tsv: bool) -> Result<CsvOptions, Failure> {
    let delimiter = match file.delimiter.as_deref() {
        None if tsv => Some(b'\t'),
        None => None,
        Some("tab" | "\\t" | "\t") => Some(b'\t'),
        Some(d) if d.len() == 1 && d != "\"" => Some(d.as_bytes()[0]),
        Some(d) => {
            return Err(usage(format!(
                "--delimiter: `{d}` is not one character (or `tab`)"
            )));
        }
    };
    let decimal = match file.decimal.as_str() {
        "." => Decimal::Point,
        "," => Decimal::Comma,
        d => return Err(usage(format!("--decimal: `{d}` is not `.` or `,`"))),
    };
    Ok(CsvOptions {
        delimiter,
        decimal,
        budget: file.max_samples,
    })
}

/// A data reader's failure: the file could not be read (exit 2) or holds bad data (exit 1).
fn read_failure(path: &Path) -> impl Fn(ReadError) -> Failure + '_ {
    move |e| match e {
        ReadError::Io(e) => usage(format!("cannot read {}: {e}", path.display())),
        ReadError::Data(d) => data(d),
    }
}

/// The CSV rows of a file.
fn open_csv(file: &FileInput, tsv: bool) -> Result<CsvRows, Failure> {
    CsvRows::open(&file.data, csv_options(file, tsv)?).map_err(read_failure(&file.data))
}

/// A table's columns (`wanted`: name, kind, optional).
fn load_table(file: &FileInput, wanted: &[(&str, Kind, bool)]) -> Result<Table, Failure> {
    let tsv = file.data.extension().is_some_and(|e| e == "tsv");
    read_table(open_csv(file, tsv)?, wanted).map_err(data)
}

/// The samples of a record as read, and the sample rate in Hz when given or found.
struct Loaded {
    source: Source,
    rate_hz: Option<f64>,
    /// The unit of the samples: --unit, else the header's, else deg/s.
    unit: Unit,
}

enum Source {
    /// A CSV record (the rate channel and its gap-free segments).
    Csv(Record),
    /// A mapped raw file.
    Raw(RawFile),
}

impl Loaded {
    fn len(&self) -> usize {
        match &self.source {
            Source::Csv(r) => r.rate.len(),
            Source::Raw(r) => r.len(),
        }
    }

    /// The samples in the file's unit as one f64 buffer (gaps, if split, simply joined).
    fn into_f64(self) -> Vec<f64> {
        match self.source {
            Source::Csv(r) => r.rate,
            Source::Raw(r) => r.to_f64(),
        }
    }
}

/// The samples and the sample rate in Hz (an error without one).
fn load_samples(input: &SampleInput) -> Result<(Loaded, f64), Failure> {
    let loaded = load_samples_with(input, true)?;
    let rate = loaded
        .rate_hz
        .ok_or_else(|| usage("no sample rate: pass --sample-rate".to_string()))?;
    Ok((loaded, rate))
}

/// The samples and, if given or found (or an error when `need_rate`), the sample rate in Hz.
fn load_samples_with(input: &SampleInput, need_rate: bool) -> Result<Loaded, Failure> {
    let path = &input.file.data;
    let format = match input.input_format {
        Some(f) => f,
        None => match path.extension().and_then(|e| e.to_str()) {
            Some("csv" | "txt") => InputFormat::Csv,
            Some("tsv") => InputFormat::Tsv,
            Some("f64") => InputFormat::F64le,
            Some("f32") => InputFormat::F32le,
            _ => {
                return Err(usage(format!(
                    "cannot tell the format of {} from its extension: pass --input-format csv|tsv|f64le|f32le",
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
    let explicit_unit = input
        .unit
        .as_deref()
        .map(|u| unit_for(u, Dimension::ANGULAR_RATE, "--unit"))
        .transpose()?;
    match format {
        InputFormat::Csv | InputFormat::Tsv => {
            let rows = open_csv(&input.file, format == InputFormat::Tsv)?;
            let has_time = input.time_column.is_some()
                || ["time_s", "time"]
                    .iter()
                    .any(|t| rows.header().find(t).is_some());
            if need_rate && given_rate.is_none() && !has_time {
                return Err(usage(
                    "the CSV has no `time_s` or `time` column: pass --sample-rate or --time-column"
                        .to_string(),
                ));
            }
            let spec = RecordSpec {
                rate: input.column.clone(),
                time: (input.time_column.is_some() || (need_rate && given_rate.is_none()))
                    .then(|| input.time_column.clone()),
                frames: input.frame_counter.as_ref().map(|c| FrameCounter {
                    column: c.clone(),
                    modulus: input.frame_modulus,
                    policy: match input.gaps {
                        GapsArg::Error => GapPolicy::Error,
                        GapsArg::Split => GapPolicy::Split,
                        GapsArg::Fill => GapPolicy::Fill,
                    },
                }),
            };
            let record = Record::read(rows, &spec).map_err(read_failure(path))?;
            if record.filled + record.repeated > 0 || record.segments.len() > 1 {
                eprintln!(
                    "note: {}: {} dropped frame(s) filled, {} repeated frame(s) dropped, {} gap-free segment(s)",
                    path.display(),
                    record.filled,
                    record.repeated,
                    record.segments.len()
                );
            }
            let rate_hz = match (given_rate, record.sample_rate()) {
                (Some(r), _) => Some(r),
                (None, Some(r)) => Some(r.map_err(data)?),
                (None, None) => None,
            };
            let unit = sample_unit(explicit_unit, record.unit.as_deref(), &record.rate_column)?;
            Ok(Loaded {
                source: Source::Csv(record),
                rate_hz,
                unit,
            })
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
            let file =
                RawFile::open(path, raw, input.file.max_samples).map_err(read_failure(path))?;
            Ok(Loaded {
                source: Source::Raw(file),
                rate_hz: given_rate,
                unit: sample_unit(explicit_unit, None, "")?,
            })
        }
    }
}

/// The unit of the samples: `--unit` (which must agree with a unit in the header), else the
/// header's, else deg/s.
fn sample_unit(
    explicit: Option<Unit>,
    header: Option<&str>,
    column: &str,
) -> Result<Unit, Failure> {
    let from_header = header
        .map(|h| {
            Unit::parse_for(h, Dimension::ANGULAR_RATE)
                .map_err(|e| data(format!("column `{column}`: unit `{h}`: {e}")))
        })
        .transpose()?;
    match (explicit, from_header) {
        (Some(e), Some(h)) if e.si_factor() != h.si_factor() => Err(usage(format!(
            "--unit {} disagrees with the unit `{}` in the header of `{column}`",
            e.canonical(),
            h.canonical()
        ))),
        (Some(u), _) | (None, Some(u)) => Ok(u),
        (None, None) => Ok(fixed_unit("deg/s")),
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
    /// Why a value is zero: said, never left for a reader to take as a measurement.
    #[serde(skip_serializing_if = "Option::is_none")]
    note: Option<&'static str>,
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
                note: (v == 0.0).then_some(ZERO_TERM),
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

/// The note on a zero coefficient.
const ZERO_TERM: &str = "zero: the fit resolves no such term in this record";

impl AllanJson {
    /// Every number is finite, or the command fails naming the first that is not (JSON would
    /// otherwise hold `null` where a number belongs).
    fn check_finite(&self) -> Result<(), Failure> {
        let series = [
            ("adev", &self.adev),
            ("ci_low", &self.ci_low),
            ("ci_high", &self.ci_high),
        ];
        for (name, values) in series {
            if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(data(format!(
                    "{name} at tau = {} s is {v}: not a number that can be reported",
                    self.tau_s[i]
                )));
            }
        }
        for (fit, which) in [(&self.fit, "fit"), (&self.read_off, "read-off")] {
            for (name, c) in fit.terms() {
                for v in [Some(c.value), c.ci_low, c.ci_high].into_iter().flatten() {
                    if !v.is_finite() {
                        return Err(data(format!(
                            "the {which} gives {name} = {v}: not a number that can be reported"
                        )));
                    }
                }
            }
        }
        Ok(())
    }
}

impl FitJson {
    fn terms(&self) -> [(&'static str, &Coefficient); 5] {
        [
            ("N", &self.N),
            ("B", &self.B),
            ("K", &self.K),
            ("R", &self.R),
            ("Q", &self.Q),
        ]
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

fn allan(
    input: &SampleInput,
    taus: &str,
    args: &NoiseArgs,
    export: Option<ExportArg>,
) -> Result<String, Failure> {
    let taus = parse_taus(taus)?;
    let confidence = args.confidence;
    if !(confidence > 0.0 && confidence < 1.0) {
        return Err(usage(format!(
            "--confidence: {confidence} is not between 0 and 1"
        )));
    }
    let options = noise_options(args)?;
    let (loaded, rate_hz) = load_samples(input)?;
    let unit = loaded.unit.clone();
    // σ² is homogeneous of degree 2: compute in the file's unit, then scale; the record (widened
    // to f64 from a mapped f32 file) becomes the work buffer itself; a record split at dropped
    // frames pools its segments
    let tau0 = 1.0 / rate_hz;
    let avar = match &loaded.source {
        Source::Csv(r) if r.segments.len() > 1 => {
            overlapping_allan_variance_segments(&r.rate, &r.segments, tau0, &taus)
        }
        _ => overlapping_allan_variance_owned(loaded.into_f64(), tau0, &taus),
    }
    .map_err(data)?;
    let k2 = unit.si_factor() * unit.si_factor();
    let mut avar = avar;
    for p in &mut avar.points {
        let file_unit = p.avar;
        p.avar *= k2;
        if !p.avar.is_finite() || (file_unit != 0.0 && p.avar < f64::MIN_POSITIVE) {
            return Err(data(format!(
                "at tau = {} s the Allan variance in SI, {file_unit:e} ({}) x {k2:e}, is outside the normal f64 range: give the samples in a unit nearer their size",
                p.tau,
                unit.canonical()
            )));
        }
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
    out.check_finite()?;
    if let Some(format) = export {
        let noise = GyroNoise {
            noise_density: fit.n,
            random_walk: fit.k,
            sample_rate: rate_hz,
        };
        return crate::export::export(&noise, format.into()).map_err(data);
    }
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
            "  {name} = {:.6e} {}{ci}   (read-off {:.6e}){}",
            f.value,
            f.unit,
            r.value,
            f.note.map(|n| format!("   [{n}]")).unwrap_or_default()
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
    let (loaded, rate_hz) = load_samples(input)?;
    let unit = loaded.unit.clone();
    let sided = match sided {
        SidedArg::One => Sided::One,
        SidedArg::Two => Sided::Two,
    };
    let p = match &loaded.source {
        Source::Csv(r) if r.segments.len() > 1 => {
            return Err(usage(
                "a Welch PSD needs one uniform record: read dropped frames with --gaps fill, not split"
                    .to_string(),
            ));
        }
        Source::Csv(r) => welch_psd(&r.rate, rate_hz, segment, sided),
        Source::Raw(raw) => match raw.view() {
            View::F64(v) => welch_psd(&v, rate_hz, segment, sided),
            View::F32(v) => welch_psd(&v, rate_hz, segment, sided),
        },
    }
    .map_err(data)?;
    let psd_unit = fixed_unit("(deg/h)^2/Hz");
    // the PSD is homogeneous of degree 2 in the samples
    let k2 = unit.si_factor() * unit.si_factor();
    let out = PsdJson {
        samples: loaded.len(),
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
    let loaded = load_samples_with(input, false)?;
    let k = loaded.unit.si_factor();
    let mut si = loaded.into_f64();
    for v in &mut si {
        *v *= k;
    }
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
    let mut table = load_table(
        file,
        &[
            ("table_rate", Kind::Number, false),
            ("output", Kind::Number, false),
            ("segment", Kind::Text, true),
        ],
    )?;
    let outputs = table.numbers.pop().unwrap_or_default();
    let rates = table.numbers.pop().unwrap_or_default();
    let (rates, outputs) = if !table.texts[0].is_empty() {
        let seg: Vec<&str> = table.texts[0].iter().map(String::as_str).collect();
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
    let table = load_table(
        file,
        &[
            ("position", Kind::Text, false),
            ("direction", Kind::Text, false),
            ("output", Kind::Number, false),
        ],
    )?;
    let (position, direction) = (&table.texts[0], &table.texts[1]);
    let output = &table.numbers[0];
    let lines = &table.lines;
    let mut groups: [[Vec<f64>; 2]; 2] = Default::default();
    for (i, ((p, d), o)) in position.iter().zip(direction).zip(output).enumerate() {
        let pi = match p.as_str() {
            "0" => 0,
            "90" => 1,
            other => {
                return Err(data(format!(
                    "line {}, column `position`: `{other}` is not 0 or 90",
                    lines[i]
                )));
            }
        };
        let di = match d.as_str() {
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
