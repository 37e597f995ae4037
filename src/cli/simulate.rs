//! `cvgspec simulate`: a simulated gyro record from explicit coefficients, in one scene of Part II.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Subcommand, ValueEnum};

use super::output_stage::OutputStageArgs;
use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::check;
use crate::device::{self, Device, SceneParameters};
use crate::diagnostic::Severity;
use crate::model::text::{self, TextError};
use crate::model::{Bandwidth, Coefficients, OutputType, Term};
use crate::quantity::{Dimension, Quantity, Unit};
use crate::sim::{
    Conditions, FlickerMethod, Orientation, Quantization, RateRun, RunError, Sample, Scene,
    Simulation, TemperatureLeg,
};
use crate::spec::{self, Spec};

/// Simulate a gyro record (8.3 model equation in a Part II test scene).
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SimulateArgs {
    #[command(subcommand)]
    command: Option<SimulateCommand>,
    #[command(flatten)]
    run: RunArgs,
}

/// Other simulators (each one variant and one dispatch arm in [`run`]).
#[derive(Debug, Subcommand)]
enum SimulateCommand {
    /// Simulate the Annex B resonator at the fidelity the scene needs.
    Resonator(Box<super::simulate_resonator::ResonatorArgs>),
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum SceneName {
    /// 12.11.3.1 static drift run.
    Drift,
    /// 12.9.3.1 rate-table scale factor series.
    ScaleFactor,
    /// 12.12.3.1 input axis misalignment, positions 0° and 90°, ± rates.
    Misalignment,
    /// 12.11.3.3 temperature steps and ramps.
    Temperature,
    /// 12.9.3.2.2 tilt positions (gravity components).
    Tilt,
    /// 12.5.3 turn-on on a rate table.
    TurnOn,
    /// 12.15.3 sinusoidal table oscillation.
    TransferFunction,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum OutputFormat {
    /// CSV with a header row.
    Csv,
    /// The `rate` column alone as little-endian f64.
    F64le,
    /// The `rate` column alone as little-endian f32.
    F32le,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum QuantizeMode {
    /// Q only as white angle noise (the standard's model).
    WhiteAngle,
    /// Also round the digital or whole-angle output word (residue carried for angle outputs).
    Word,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum FlickerFlag {
    /// A multirate sum of Markov processes: plateau within 0.1 % of 0.664·B from τ = 16 samples to
    /// the longest analysable τ, under one deviate per sample.
    Markov,
    /// Kasdin's fractional differencing: a true 1/f spectrum (for PSD work and τ below 16 samples).
    Kasdin,
}

#[derive(Debug, Args)]
struct RunArgs {
    /// A specification: simulate the device at every stated limit in the scene's stated test
    /// parameters (the flags below override or complete them).
    #[arg(long, conflicts_with_all = ["output_type", "scale_factor", "reference_voltage"])]
    spec: Option<PathBuf>,
    #[command(flatten)]
    limits: super::LimitsArgs,
    /// Random drift coefficients: "N=0.15 deg/sqrt(h), B=0.5 deg/h, K=0.01 deg/h/sqrt(h), R=…, Q=…, qc=…, Tc=…".
    #[arg(long, default_value = "")]
    noise: String,
    /// DF, the bias, e.g. "1 deg/h".
    #[arg(long)]
    bias: Option<String>,
    /// The 5.3.11 bandwidth of a band-limited gyro, e.g. "10 Hz": a second-order low pass with
    /// ζ = 1/√2 (−3 dB at this frequency) that the random drift of the drift scene and the input of
    /// the transfer-function scene pass through.
    #[arg(long)]
    filter: Option<String>,
    /// Other 8.3 coefficients: "ThetaX=0.5 mrad, epsK0=300 ppm, DT=0.01 deg/h/degC, Da=1 deg/h/g, …".
    #[arg(long, default_value = "")]
    coefficients: String,
    #[command(flatten)]
    stage: OutputStageArgs,
    /// Sample rate: "100" or "100Hz"; for whole-angle outputs also the data rate (Δt = 1/rate).
    /// Required (optional only to clap, so that `simulate resonator` does not need it).
    #[arg(long)]
    sample_rate: Option<String>,
    /// Record duration of a drift run or turn-on record: "7200", "7200s" or "2h".
    #[arg(long)]
    duration: Option<String>,
    /// The random seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The trial (ChaCha stream) of the seed.
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// The scene (the Part II test whose stimulus is simulated).
    #[arg(long, value_enum, default_value = "drift")]
    scene: SceneName,
    /// Mounting of a static scene: ira-up, ira-down, ira-north, ira-south, ira-east, ira-west,
    /// ira-polar, xra-up, yra-up [default: ira-up].
    #[arg(long)]
    orientation: Option<String>,
    /// Latitude, e.g. "45 deg" [default: 0 deg].
    #[arg(long)]
    latitude: Option<String>,
    /// Test temperature, e.g. "25 degC" [default: 25 degC].
    #[arg(long)]
    temperature: Option<String>,
    /// Temperature at which ΔT = 0 [default: 25 degC].
    #[arg(long)]
    reference_temperature: Option<String>,
    /// Scale factor rates, signed for direction: "1, -1, 10, -10, 100, -100 deg/s".
    #[arg(long)]
    rates: Option<String>,
    /// Table revolutions per measurement (scale factor, misalignment) [default: 1, or each stated
    /// line's with --spec].
    #[arg(long)]
    revolutions: Option<f64>,
    /// Measurements at each rate (scale factor) [default: 1, or each stated line's with --spec].
    #[arg(long)]
    measurements: Option<u32>,
    /// Zero-rate runs before the rates (scale factor).
    #[arg(long, default_value_t = 1)]
    zero_rate_runs: u32,
    /// Duration of each zero-rate run.
    #[arg(long, default_value = "60s")]
    zero_rate_duration: String,
    /// Table axis tilt from vertical for the scale factor series (12.9.3.2.2).
    #[arg(long, default_value = "0 deg")]
    table_tilt: String,
    /// Tilt positions: "0, 30, 60, 90 deg" (tilt scene).
    #[arg(long)]
    tilts: Option<String>,
    /// Dwell at each tilt position.
    #[arg(long, default_value = "60s")]
    dwell: String,
    /// Table rate (misalignment, turn-on), e.g. "10 deg/s".
    #[arg(long)]
    table_rate: Option<String>,
    /// Temperature profile, legs separated by ';': "dwell 30min; ramp 85 degC at 1 degC/min; step 25 degC for 1h".
    #[arg(long)]
    profile: Option<String>,
    /// Oscillation frequencies: "1, 2, 5, 10 Hz" (transfer function).
    #[arg(long)]
    frequencies: Option<String>,
    /// Oscillation rate amplitude, e.g. "10 deg/s" (transfer function).
    #[arg(long)]
    amplitude: Option<String>,
    /// Periods at each frequency (transfer function).
    #[arg(long, default_value = "10")]
    cycles: f64,
    /// Quantization: Q as white angle noise only, or also round the output word.
    #[arg(long, value_enum, default_value = "white-angle")]
    quantize: QuantizeMode,
    /// How the bias instability B is generated.
    #[arg(long, value_enum, default_value = "markov")]
    flicker: FlickerFlag,
    /// Unit of the rate columns.
    #[arg(long, default_value = "deg/s")]
    unit: String,
    /// Output file (written atomically); standard output if absent.
    #[arg(short = 'o', long)]
    output: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    output_format: OutputFormat,
}

/// A bad argument: its message; exit 2.
struct Usage(String);

impl From<TextError> for Usage {
    fn from(e: TextError) -> Usage {
        Usage(e.to_string())
    }
}

/// Parses a quantity of `dimension`; a bare number takes `default_unit`.
pub(super) fn quantity(
    flag: &str,
    text: &str,
    dimension: Dimension,
    default_unit: &str,
) -> Result<Quantity, String> {
    let t = text.trim();
    let with_unit = if t.parse::<f64>().is_ok() {
        format!("{t} {default_unit}")
    } else {
        t.to_string()
    };
    Quantity::parse_for(&with_unit, dimension).map_err(|e| format!("--{flag}: {e}"))
}

fn si(flag: &str, text: &str, dimension: Dimension, default_unit: &str) -> Result<f64, Usage> {
    quantity(flag, text, dimension, default_unit)
        .map(|q| q.si_difference())
        .map_err(Usage)
}

/// A list "a, b, c unit": items without a unit take the unit of the last item.
fn list(
    flag: &str,
    text: &str,
    dimension: Dimension,
    default_unit: &str,
) -> Result<Vec<f64>, Usage> {
    let parts: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let last_unit = parts
        .last()
        .and_then(|p| {
            p.split_once(char::is_whitespace)
                .map(|(_, u)| u.trim().to_string())
        })
        .unwrap_or_else(|| default_unit.to_string());
    if parts.is_empty() {
        return Err(Usage(format!("--{flag}: the list is empty")));
    }
    parts
        .iter()
        .map(|p| si(flag, p, dimension, &last_unit))
        .collect()
}

fn profile(text: &str) -> Result<Vec<TemperatureLeg>, Usage> {
    let bad = |leg: &str| {
        Usage(format!(
            "--profile: `{leg}` is not `dwell DURATION`, `ramp TEMP at RATE` or `step TEMP for DURATION`"
        ))
    };
    let mut legs = Vec::new();
    for leg in text.split(';').map(str::trim).filter(|s| !s.is_empty()) {
        let (word, rest) = leg
            .split_once(char::is_whitespace)
            .ok_or_else(|| bad(leg))?;
        let celsius = |t: &str| -> Result<f64, Usage> {
            let q = quantity("profile", t, Dimension::TEMPERATURE, "degC").map_err(Usage)?;
            Ok(q.si() - 273.15)
        };
        legs.push(match word {
            "dwell" => TemperatureLeg::Dwell {
                duration: si("profile", rest, Dimension::TIME, "s")?,
            },
            "ramp" => {
                let (to, rate) = rest.split_once(" at ").ok_or_else(|| bad(leg))?;
                TemperatureLeg::Ramp {
                    to_c: celsius(to)?,
                    rate: si("profile", rate, Dimension::TEMPERATURE_RATE, "degC/min")?,
                }
            }
            "step" => {
                let (to, duration) = rest.split_once(" for ").ok_or_else(|| bad(leg))?;
                TemperatureLeg::Step {
                    to_c: celsius(to)?,
                    duration: si("profile", duration, Dimension::TIME, "s")?,
                }
            }
            _ => return Err(bad(leg)),
        });
    }
    Ok(legs)
}

/// Why a run could not be set up: a bad argument (exit 2) or a specification that does not state
/// what the run needs (exit 1).
enum Setup {
    Usage(String),
    Findings(String),
}

impl From<Usage> for Setup {
    fn from(u: Usage) -> Setup {
        Setup::Usage(u.0)
    }
}

/// Where a scene parameter comes from when its flag is absent: the specification (when simulating
/// one), else nothing.
struct Source<'a> {
    /// The specification's stated parameters, when `--spec` is given.
    spec: Option<&'a SceneParameters>,
}

impl Source<'_> {
    /// The flag's value, else the stated one, else an error naming the flag (and, with a
    /// specification, the blank that would state it).
    fn pick<T>(
        &self,
        flag: Option<Result<T, Usage>>,
        stated: impl FnOnce(&SceneParameters) -> Option<T>,
        missing: (&'static str, &'static str, &'static str),
        flag_name: &str,
    ) -> Result<T, Setup> {
        if let Some(v) = flag {
            return Ok(v?);
        }
        match self.spec {
            Some(p) => stated(p).ok_or_else(|| {
                Setup::Findings(format!(
                    "{}; or give --{flag_name}",
                    device::missing(missing.0, missing.1, missing.2)
                ))
            }),
            None => Err(Setup::Usage(format!(
                "--{flag_name} is required for the {} scene",
                missing
                    .0
                    .trim_start_matches("the ")
                    .trim_end_matches(" scene")
            ))),
        }
    }

    /// The flag's value, else the stated one, else `default`.
    fn or<T>(
        &self,
        flag: Option<Result<T, Usage>>,
        stated: impl FnOnce(&SceneParameters) -> Option<T>,
        default: T,
    ) -> Result<T, Usage> {
        match flag {
            Some(v) => v,
            None => Ok(self.spec.and_then(stated).unwrap_or(default)),
        }
    }
}

fn scene(a: &RunArgs, source: &Source) -> Result<Scene, Setup> {
    use Dimension as D;
    let orientation = |scene: &'static str| -> Result<Orientation, Setup> {
        let flag = a
            .orientation
            .as_deref()
            .map(|o| Orientation::parse(o).map_err(|e| Usage(e.to_string())));
        match (flag, source.spec) {
            (Some(f), _) => Ok(f?),
            (None, Some(_)) => source.pick(
                None,
                |p| p.orientation,
                (scene, "12.11.3.1", "orientation"),
                "orientation",
            ),
            (None, None) => Ok(Orientation::IraUp),
        }
    };
    let flag_si = |flag: &'static str, v: &Option<String>, d: Dimension, unit: &'static str| {
        v.as_deref().map(|t| si(flag, t, d, unit))
    };
    let flag_list = |flag: &'static str, v: &Option<String>, d: Dimension, unit: &'static str| {
        v.as_deref().map(|t| list(flag, t, d, unit))
    };
    let revolutions = || source.or(a.revolutions.map(Ok), |p| p.revolutions, 1.0);
    Ok(match a.scene {
        SceneName::Drift => Scene::Drift {
            orientation: orientation("the drift scene")?,
            duration: source.pick(
                flag_si("duration", &a.duration, D::TIME, "s"),
                |p| p.duration,
                ("the drift scene", "12.11.3.1", "record length"),
                "duration",
            )?,
        },
        SceneName::ScaleFactor => Scene::ScaleFactor {
            // Flag rates share --revolutions and --measurements; the stated tabulation keeps each
            // line's unless a flag overrides it.
            runs: source
                .pick(
                    flag_list("rates", &a.rates, D::ANGULAR_RATE, "deg/s").map(|r| {
                        r.map(|rates| {
                            rates
                                .into_iter()
                                .map(|rate| RateRun {
                                    rate,
                                    revolutions: 1.0,
                                    measurements: 1,
                                })
                                .collect::<Vec<_>>()
                        })
                    }),
                    |p| p.rate_runs.clone(),
                    ("the scale-factor scene", "12.9.3.1", "nominal input rate"),
                    "rates",
                )?
                .into_iter()
                .map(|run| RateRun {
                    revolutions: a.revolutions.unwrap_or(run.revolutions),
                    measurements: a.measurements.unwrap_or(run.measurements),
                    ..run
                })
                .collect(),
            zero_rate_runs: a.zero_rate_runs,
            zero_rate_duration: si("zero-rate-duration", &a.zero_rate_duration, D::TIME, "s")?,
            tilt: si("table-tilt", &a.table_tilt, D::ANGLE, "deg")?,
        },
        SceneName::Misalignment => Scene::Misalignment {
            table_rate: source.pick(
                flag_si("table-rate", &a.table_rate, D::ANGULAR_RATE, "deg/s"),
                |p| p.table_rate,
                ("the misalignment scene", "12.12.3.1", "positive table rate"),
                "table-rate",
            )?,
            revolutions: revolutions()?,
        },
        SceneName::Temperature => Scene::Temperature {
            orientation: orientation("the temperature scene")?,
            legs: source.pick(
                a.profile.as_deref().map(profile),
                |p| p.legs.clone(),
                ("the temperature scene", "12.11.3.3.2", "ramp rate"),
                "profile",
            )?,
        },
        SceneName::Tilt => Scene::Tilt {
            tilts: source.pick(
                flag_list("tilts", &a.tilts, D::ANGLE, "deg"),
                |p| p.tilts.clone(),
                (
                    "the tilt scene",
                    "12.9.3.2.2",
                    "table axis angle to vertical",
                ),
                "tilts",
            )?,
            dwell: si("dwell", &a.dwell, D::TIME, "s")?,
        },
        SceneName::TurnOn => Scene::TurnOn {
            table_rate: source.pick(
                flag_si("table-rate", &a.table_rate, D::ANGULAR_RATE, "deg/s"),
                |p| p.table_rate,
                ("the turn-on scene", "12.5.3", "table rate"),
                "table-rate",
            )?,
            duration: required_flag("duration", &a.duration, "turn-on", source)
                .and_then(|t| Ok(si("duration", t, D::TIME, "s")?))?,
        },
        SceneName::TransferFunction => Scene::TransferFunction {
            amplitude: si(
                "amplitude",
                required_flag("amplitude", &a.amplitude, "transfer-function", source)?,
                D::ANGULAR_RATE,
                "deg/s",
            )?,
            frequencies: list(
                "frequencies",
                required_flag("frequencies", &a.frequencies, "transfer-function", source)?,
                D::FREQUENCY,
                "Hz",
            )?,
            cycles: a.cycles,
        },
    })
}

/// A flag the specification has no blank for: required with or without `--spec`.
fn required_flag<'a>(
    flag: &str,
    v: &'a Option<String>,
    scene: &str,
    source: &Source,
) -> Result<&'a str, Setup> {
    v.as_deref().ok_or_else(|| {
        let why = if source.spec.is_some() {
            " (its setup clause states no such parameter)"
        } else {
            ""
        };
        Setup::Usage(format!("--{flag} is required for the {scene} scene{why}"))
    })
}

fn coefficients(
    a: &RunArgs,
    sample_rate: f64,
    device: Option<Coefficients>,
) -> Result<Coefficients, Usage> {
    let mut c = match device {
        Some(c) => c,
        None => a.stage.ideal_device(1.0 / sample_rate).map_err(Usage)?,
    };
    text::apply_coefficients(&mut c, &a.coefficients)
        .map_err(|e| Usage(format!("--coefficients: {e}")))?;
    text::apply_noise(&mut c, &a.noise).map_err(|e| Usage(format!("--noise: {e}")))?;
    if let Some(b) = &a.bias {
        c.bias = si("bias", b, Dimension::ANGULAR_RATE, "deg/h")?;
    }
    if let Some(f) = &a.filter {
        c.bandwidth = Some(Bandwidth {
            natural_frequency: si("filter", f, Dimension::FREQUENCY, "Hz")?,
            damping: std::f64::consts::FRAC_1_SQRT_2,
        });
    }
    c.validate().map_err(|e| Usage(e.to_string()))?;
    Ok(c)
}

/// Reads and binds a specification; one with errors is refused with its diagnostics (printed to
/// standard error), exit 1; an unreadable file is exit 2.
pub(super) fn load_spec(path: &Path, limits: super::LimitsArgs) -> Result<Spec, ExitCode> {
    let name = path.display().to_string();
    let bytes = fs::read(path).map_err(|e| {
        eprintln!("error: cannot read {name}: {e}");
        ExitCode::from(EXIT_USAGE)
    })?;
    let limits = limits.limits();
    let options = check::Options {
        limits,
        ..check::Options::default()
    };
    let report = check::check(&name, &bytes, options);
    if report.worst() == Some(Severity::Error) {
        eprint!("{}", crate::report::human(&report, false));
        eprintln!("error: {name} has errors; it does not describe a device");
        return Err(ExitCode::from(EXIT_FINDINGS));
    }
    spec::load(&name, &bytes, limits).spec.ok_or_else(|| {
        eprintln!("error: {name} could not be bound");
        ExitCode::from(EXIT_FINDINGS)
    })
}

/// The CSV columns of a scene beyond time, rate, output and true rate.
struct Columns {
    output: bool,
    table_rate: bool,
    temperature: bool,
    accel: bool,
    segment: bool,
    position: bool,
}

impl Columns {
    fn of(scene: &Scene, output: &OutputType) -> Columns {
        let table = matches!(
            scene,
            Scene::ScaleFactor { .. }
                | Scene::Misalignment { .. }
                | Scene::TurnOn { .. }
                | Scene::TransferFunction { .. }
        );
        Columns {
            output: output.output_unit().is_some(),
            table_rate: table,
            temperature: matches!(scene, Scene::Temperature { .. } | Scene::ScaleFactor { .. }),
            accel: matches!(scene, Scene::Tilt { .. } | Scene::ScaleFactor { .. }),
            segment: !matches!(scene, Scene::Drift { .. } | Scene::TurnOn { .. }),
            position: matches!(scene, Scene::Misalignment { .. }),
        }
    }

    fn header(&self) -> String {
        let mut h = vec!["time_s".to_string(), "rate".to_string()];
        if self.output {
            h.push("output".to_string());
        }
        h.push("true_rate".to_string());
        if self.table_rate {
            h.push("table_rate".to_string());
        }
        if self.temperature {
            h.push("temperature_c".to_string());
        }
        if self.accel {
            h.push("accel_ms2".to_string());
        }
        if self.segment {
            h.push("segment".to_string());
        }
        if self.position {
            h.push("position".to_string());
            h.push("direction".to_string());
        }
        h.join(",")
    }

    fn row(&self, s: &Sample, unit: &Unit, out: &mut dyn Write) -> io::Result<()> {
        write!(out, "{},{}", s.time_s, unit.from_si(s.rate))?;
        if self.output {
            write!(out, ",{}", s.output)?;
        }
        write!(out, ",{}", unit.from_si(s.true_rate))?;
        if self.table_rate {
            write!(out, ",{}", unit.from_si(s.table_rate))?;
        }
        if self.temperature {
            write!(out, ",{}", s.temperature_c)?;
        }
        if self.accel {
            write!(out, ",{}", s.accel_ms2)?;
        }
        if self.segment {
            write!(out, ",{}", s.segment)?;
        }
        if self.position {
            write!(
                out,
                ",{},{}",
                s.position.unwrap_or(0),
                s.direction.unwrap_or('+')
            )?;
        }
        writeln!(out)
    }
}

/// Writes to `path` through a temporary file in the same directory, renamed into place when
/// complete; on failure the temporary file is removed and `path` is untouched.
pub(super) fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<(), String>,
) -> Result<(), String> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| format!("{}: not a file name", path.display()))?;
    let temp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let file = fs::File::create(&temp)
            .map_err(|e| format!("cannot create {}: {e}", temp.display()))?;
        let mut w = BufWriter::new(file);
        write(&mut w)?;
        let file = w
            .into_inner()
            .map_err(|e| format!("cannot write {}: {}", path.display(), e.error()))?;
        file.sync_all()
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        fs::rename(&temp, path).map_err(|e| format!("cannot write {}: {e}", path.display()))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&temp);
    }
    result
}

enum Failure {
    Usage(String),
    /// Writing the record failed.
    Io(io::Error),
    Findings(String),
}

fn write_record(
    sim: &Simulation,
    a: &RunArgs,
    unit: &Unit,
    out: &mut dyn Write,
) -> Result<(), Failure> {
    let columns = Columns::of(sim.scene(), &sim.coefficients().output);
    let format = a.output_format;
    if format == OutputFormat::Csv {
        writeln!(out, "{}", columns.header()).map_err(Failure::Io)?;
    }
    let result = sim.run(a.seed, a.trial, 8192, |chunk| -> io::Result<()> {
        match format {
            OutputFormat::Csv => {
                for s in chunk {
                    columns.row(s, unit, out)?;
                }
            }
            OutputFormat::F64le => {
                for s in chunk {
                    out.write_all(&unit.from_si(s.rate).to_le_bytes())?;
                }
            }
            OutputFormat::F32le => {
                for s in chunk {
                    out.write_all(&(unit.from_si(s.rate) as f32).to_le_bytes())?;
                }
            }
        }
        Ok(())
    });
    match result {
        Ok(()) => out.flush().map_err(Failure::Io),
        Err(RunError::Sim(e)) => Err(Failure::Findings(e.to_string())),
        Err(RunError::Sink(e)) => Err(Failure::Io(e)),
    }
}

fn modeled(sim: &Simulation) -> String {
    let mut terms: Vec<&str> = sim.modeled().iter().map(|t| t.symbol()).collect();
    if sim.models_bandwidth() {
        terms.push("bandwidth");
    }
    if sim.modeled().contains(&Term::RandomDrift) {
        let n = &sim.coefficients().noise;
        let flicker = match (sim.flicker_method(), sim.flicker_plateau()) {
            (Some(method), Some((lo, hi))) => {
                format!("B ({} flicker, plateau m = {lo}..{hi})", method.name())
            }
            _ => "B".to_string(),
        };
        let parts: Vec<&str> = [
            (n.n > 0.0, "N"),
            (n.b > 0.0, flicker.as_str()),
            (n.k > 0.0, "K"),
            (n.r != 0.0, "R"),
            (n.q > 0.0, "Q"),
            (!n.markov.is_empty(), "Markov"),
        ]
        .into_iter()
        .filter_map(|(on, s)| on.then_some(s))
        .collect();
        return format!("{} (DR: {})", terms.join(", "), parts.join(", "));
    }
    terms.join(", ")
}

/// The simulation of a run: from the flags alone, or from a specification completed by the flags.
fn prepare(a: &RunArgs, spec: Option<&Spec>) -> Result<(Simulation, Unit, Option<Device>), Setup> {
    let params = match spec {
        Some(s) => Some(SceneParameters::from_spec(s).map_err(|e| Setup::Findings(e.to_string()))?),
        None => None,
    };
    let source = Source {
        spec: params.as_ref(),
    };
    let drift = matches!(a.scene, SceneName::Drift);
    let sample_rate = source.pick(
        a.sample_rate
            .as_deref()
            .map(|t| si("sample-rate", t, Dimension::FREQUENCY, "Hz")),
        |p| {
            spec.filter(|_| drift)
                .and_then(SceneParameters::drift_sample_rate)
                .or(p.sample_rate)
        },
        if drift {
            ("the drift scene", "12.11.3.1", "sample interval")
        } else {
            ("the scene", "X.5.5.6.data_rate", "data rate")
        },
        "sample-rate",
    )?;
    let device = match spec {
        Some(s) => Some(
            Device::from_spec(s, 1.0 / sample_rate).map_err(|e| Setup::Findings(e.to_string()))?,
        ),
        None => None,
    };
    let c = coefficients(
        a,
        sample_rate,
        device.as_ref().map(|d| d.coefficients.clone()),
    )?;
    let unit = Unit::parse_for(&a.unit, Dimension::ANGULAR_RATE)
        .map_err(|e| Usage(format!("--unit: {e}")))?;
    let flag_si = |flag: &'static str, v: &Option<String>, d: Dimension, unit: &'static str| {
        v.as_deref().map(|t| si(flag, t, d, unit))
    };
    let latitude_flag = flag_si("latitude", &a.latitude, Dimension::ANGLE, "deg");
    // The earth rate a drift run sees depends on the site: a specification must state it.
    let latitude = if drift && spec.is_some() {
        source.pick(
            latitude_flag,
            |p| p.latitude,
            ("the drift scene", "X.11.latitude", "latitude"),
            "latitude",
        )?
    } else {
        source.or(latitude_flag, |p| p.latitude, 0.0)?
    };
    let celsius = |flag: &'static str, t: &Option<String>| {
        t.as_deref().map(|t| {
            quantity(flag, t, Dimension::TEMPERATURE, "degC")
                .map(|q| q.si() - 273.15)
                .map_err(Usage)
        })
    };
    let conditions = Conditions {
        latitude,
        temperature_c: source.or(
            celsius("temperature", &a.temperature),
            |p| {
                p.start_temperature_c
                    .filter(|_| matches!(a.scene, SceneName::Temperature))
            },
            25.0,
        )?,
        reference_temperature_c: source.or(
            celsius("reference-temperature", &a.reference_temperature),
            |p| p.reference_temperature_c,
            25.0,
        )?,
        ..Conditions::default()
    };
    let quantization = match a.quantize {
        QuantizeMode::WhiteAngle => Quantization::WhiteAngleNoise,
        QuantizeMode::Word => Quantization::OutputWord,
    };
    let sim = Simulation::new(
        &c,
        &scene(a, &source)?,
        &conditions,
        sample_rate,
        quantization,
    )
    .and_then(|sim| {
        sim.with_flicker(match a.flicker {
            FlickerFlag::Markov => FlickerMethod::MarkovSum,
            FlickerFlag::Kasdin => FlickerMethod::Kasdin,
        })
    })
    .map_err(|e| Usage(e.to_string()))?;
    Ok((sim, unit, device))
}

/// Runs `cvgspec simulate`.
pub fn run(args: SimulateArgs) -> ExitCode {
    if let Some(command) = args.command {
        return match command {
            SimulateCommand::Resonator(r) => super::simulate_resonator::run(*r),
        };
    }
    let a = args.run;
    let spec = match &a.spec {
        Some(path) => match load_spec(path, a.limits) {
            Ok(s) => Some(s),
            Err(code) => return code,
        },
        None => None,
    };
    let prepared = prepare(&a, spec.as_ref());
    let (sim, unit, device) = match prepared {
        Ok(p) => p,
        Err(Setup::Usage(m)) => {
            eprintln!("error: {m}");
            return ExitCode::from(EXIT_USAGE);
        }
        Err(Setup::Findings(m)) => {
            eprintln!("error: {m}");
            return ExitCode::from(EXIT_FINDINGS);
        }
    };
    if let (Some(d), Some(path)) = (&device, &a.spec) {
        let terms: Vec<String> = d
            .modeled
            .iter()
            .map(|t| match t.statistic {
                Some(st) => format!("{} ({}, {})", t.symbol, t.clause, st.canonical()),
                None => format!("{} ({})", t.symbol, t.clause),
            })
            .collect();
        eprintln!(
            "device at the stated limits of {}: {}",
            path.display(),
            terms.join(", ")
        );
    }
    let summary = format!(
        "{} scene, {} samples; modeled: {}",
        sim.scene().name(),
        sim.samples(),
        modeled(&sim)
    );
    let result = match &a.output {
        Some(path) => {
            let mut failure = None;
            let written = write_atomically(path, |w| {
                write_record(&sim, &a, &unit, w).map_err(|f| {
                    let m = match &f {
                        Failure::Usage(m) | Failure::Findings(m) => m.clone(),
                        Failure::Io(e) => format!("cannot write {}: {e}", path.display()),
                    };
                    failure = Some(f);
                    m
                })
            });
            match (written, failure) {
                (Ok(()), _) => {
                    println!("wrote {}: {summary}", path.display());
                    Ok(())
                }
                (Err(m), Some(Failure::Findings(_))) => Err(Failure::Findings(m)),
                (Err(m), _) => Err(Failure::Usage(m)),
            }
        }
        None => {
            eprintln!("{summary}");
            let stdout = io::stdout();
            let mut lock = BufWriter::new(stdout.lock());
            match write_record(&sim, &a, &unit, &mut lock) {
                // A closed pipe (`| head`) is not an error.
                Err(Failure::Io(e)) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
                other => other,
            }
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(EXIT_USAGE)
        }
        Err(Failure::Io(e)) => {
            eprintln!("error: cannot write the record: {e}");
            ExitCode::from(EXIT_USAGE)
        }
        Err(Failure::Findings(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(EXIT_FINDINGS)
        }
    }
}
