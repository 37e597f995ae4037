//! `cvgspec simulate resonator`: runs an Annex B resonator scene at a chosen or automatic fidelity
//! and writes the scene's state variables as CSV (or raw little-endian f64 rows).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use crate::device::resonator::{Stated, StatedError, StatedMode, StatedResonator};
use crate::quantity::{Dimension, Quantity, format_sig};
use crate::resonator::Resonator;
use crate::resonator::fidelity::{Choice, Fidelity};
use crate::resonator::mechanization::{LoopGains, Mechanization};
use crate::resonator::products;
use crate::resonator::scenes::{Interrupt, PrimaryOutput, Run, Scene, SceneKind};
use crate::resonator::stimulus::{RateProfile, Vibration};
use crate::spec::Spec;

use super::{EXIT_FINDINGS, EXIT_USAGE};

/// The mechanization (Annex B, B.4–B.9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModeArg {
    OpenLoop,
    ForceRebalance,
    WholeAngle,
}

/// The scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SceneArg {
    RunDown,
    RateStep,
    SinusoidalRate,
    LongPrecession,
    PowerInterrupt,
    Vibration,
}

/// The fidelity, or `auto` for the cheapest whose estimated error meets `--accuracy`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FidelityArg {
    Auto,
    Analytic,
    Averaged,
    Full,
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// A header line, then one row per record.
    Csv,
    /// Rows of little-endian f64 in the CSV's column order, no header.
    Raw,
}

/// Simulate the resonator of Annex B (two-dimensional oscillator with its control loops).
#[derive(Debug, Args)]
pub struct ResonatorArgs {
    /// A specification: take the resonator from it (5.3.12 reference constants, X.5.1 quality factor
    /// and mode, 5.3.8 run-down time, 5.3.11 bandwidth, 5.3.7.3 interruption); flags override.
    #[arg(long)]
    pub spec: Option<PathBuf>,
    #[command(flatten)]
    pub limits: super::LimitsArgs,
    /// Mechanization [default: the specification's mode, else whole-angle].
    #[arg(long, value_enum)]
    pub mode: Option<ModeArg>,
    /// Scene.
    #[arg(long, value_enum)]
    pub scene: SceneArg,
    /// Fidelity (auto picks the cheapest whose estimated error meets --accuracy).
    #[arg(long, value_enum, default_value = "auto")]
    pub fidelity: FidelityArg,
    /// Mean natural frequency ω/2π [default: the mean of the 5.3.12.1 drive and 5.3.12.2 sense
    /// frequencies, else 10 kHz].
    #[arg(long)]
    pub frequency: Option<String>,
    /// Frequency split f1 − f2 [default: sense − drive frequency (5.3.12), else 0 Hz].
    #[arg(long)]
    pub split: Option<String>,
    /// Azimuth θω of the ω2 axis from the x pickoff.
    #[arg(long, default_value = "0 deg")]
    pub split_azimuth: String,
    /// Quality factor Q (τ = 2Q/ω); "inf" for no damping [default: X.5.1.quality_factor, else 1e5].
    #[arg(long)]
    pub quality_factor: Option<String>,
    /// Damping mismatch Δ(1/τ) = 1/τ1 − 1/τ2, written as a frequency (1 Hz = 1/s) [default:
    /// X.5.3.12.damping_mismatch × 1/τ, else 0 Hz].
    #[arg(long)]
    pub damping_mismatch: Option<String>,
    /// Azimuth θτ of the τ1 damping axis [default: 45 deg with a stated damping mismatch, else 0 deg].
    #[arg(long)]
    pub damping_azimuth: Option<String>,
    /// Angle between the drive and pickoff axes (5.3.12.4): when known, the output gains the
    /// standing wave's angle from the drive axis, θ·separation/90°.
    #[arg(long)]
    pub pickoff_orientation: Option<String>,
    /// Angular gain k (B.1).
    #[arg(long, default_value = "1")]
    pub angular_gain: String,
    /// Vibration amplitude held by the loops (cx0 or a0); in open loop the drive is sized for it.
    #[arg(long, default_value = "1 um")]
    pub amplitude: String,
    /// Input rate: the constant rate, the step's size, or the sinusoid's amplitude.
    #[arg(long, default_value = "10 deg/s")]
    pub rate: String,
    /// Frequency of the sinusoidal rate.
    #[arg(long, default_value = "10 Hz")]
    pub rate_frequency: String,
    /// Time of the rate step (default: a tenth of the duration).
    #[arg(long)]
    pub step_time: Option<String>,
    /// Simulated time (default depends on the scene; a run-down lasts the 5.3.8 run-down time).
    #[arg(long)]
    pub duration: Option<String>,
    /// Pendulum angle θ0 at t = 0 (whole angle).
    #[arg(long, default_value = "0 deg")]
    pub initial_angle: String,
    /// Start of the power interrupt (default: a third of the duration).
    #[arg(long)]
    pub interrupt_start: Option<String>,
    /// Length of the power interrupt [default: the 5.3.7.3 interruption time, else 10 ms].
    #[arg(long)]
    pub interrupt_length: Option<String>,
    /// Vibration frequency: "drive", "difference" (|f1 − f2|) or a frequency.
    #[arg(long, default_value = "drive")]
    pub vibration_frequency: String,
    /// Peak vibration acceleration.
    #[arg(long, default_value = "1 g")]
    pub vibration_amplitude: String,
    /// Azimuth of the vibration in the x, y plane.
    #[arg(long, default_value = "0 deg")]
    pub vibration_azimuth: String,
    /// Mass-unbalance gain γ (the same for x and y), dimensionless.
    #[arg(long, default_value = "1e-3")]
    pub mass_unbalance: String,
    /// Bandwidth of every control loop [default: in force rebalance, the loop whose −3 dB rate
    /// bandwidth is the specification's X.5.3.11 bandwidth; else the loop rate / 50].
    #[arg(long)]
    pub loop_bandwidth: Option<String>,
    /// Carrier cycles per loop update.
    #[arg(long, default_value_t = 4)]
    pub cycles_per_update: u32,
    /// Integration steps per carrier cycle (full fidelity).
    #[arg(long, default_value_t = 16)]
    pub steps_per_cycle: u32,
    /// Most output records (rows).
    #[arg(long, default_value_t = 2000)]
    pub records: u64,
    /// Accuracy needed on the scene's primary output (amplitude, angle or rate), with its unit.
    /// With --fidelity auto the exit code is 1 when no fidelity's estimated error meets it (the
    /// run still uses the most accurate one).
    #[arg(long)]
    pub accuracy: Option<String>,
    /// Output file ("-" for standard output).
    #[arg(long, short, default_value = "-")]
    pub output: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: FormatArg,
}

/// Why a run cannot start: bad arguments (exit 2) or a specification that does not give the
/// resonator (exit 1, like a specification with errors).
enum Setup {
    Usage(String),
    Findings(String),
}

impl From<String> for Setup {
    fn from(s: String) -> Setup {
        Setup::Usage(s)
    }
}

/// What the scene needs beside itself: the wave-angle factor of a known pickoff orientation, and
/// where each parameter came from (printed before the run).
struct Setting {
    scene: Scene,
    /// separation/90°: the standing wave's angle from the drive axis per radian of θ (5.3.12.4).
    wave_angle_per_theta: Option<f64>,
    sources: Vec<String>,
}

/// Runs `simulate resonator`.
pub fn run(args: ResonatorArgs) -> ExitCode {
    let spec = match &args.spec {
        Some(p) => match super::simulate::load_spec(p, args.limits) {
            Ok(s) => Some(s),
            Err(code) => return code,
        },
        None => None,
    };
    let setting = match build_scene(&args, spec.as_ref()) {
        Ok(s) => s,
        Err(Setup::Usage(msg)) => {
            eprintln!("error: {msg}");
            return ExitCode::from(EXIT_USAGE);
        }
        Err(Setup::Findings(msg)) => {
            eprintln!("error: {msg}");
            return ExitCode::from(EXIT_FINDINGS);
        }
    };
    for s in &setting.sources {
        eprintln!("{s}");
    }
    let scene = &setting.scene;
    let choice = scene.choose();
    let fidelity = match args.fidelity {
        FidelityArg::Auto => choice.picked,
        FidelityArg::Analytic => Fidelity::Analytic,
        FidelityArg::Averaged => Fidelity::Averaged,
        FidelityArg::Full => Fidelity::Full,
    };
    report_choice(scene, &choice, fidelity, args.fidelity == FidelityArg::Auto);
    let run = match scene.run(fidelity) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let bytes = match args.format {
        FormatArg::Csv => csv(&setting, &run).into_bytes(),
        FormatArg::Raw => raw(&setting, &run),
    };
    if let Err(e) = write_output(&args.output, &bytes) {
        eprintln!("error: cannot write {}: {e}", args.output.display());
        return ExitCode::from(EXIT_USAGE);
    }
    eprintln!("{} steps, {} records", run.steps, run.records.len());
    if choice.meets || args.fidelity != FidelityArg::Auto {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(EXIT_FINDINGS)
    }
}

fn quantity(name: &str, text: &str, dim: Dimension) -> Result<f64, String> {
    Quantity::parse_for(text, dim)
        .map(|q| q.si())
        .map_err(|e| format!("--{name} {text:?}: {e}"))
}

fn number(name: &str, text: &str) -> Result<f64, String> {
    let t = text.trim();
    if t.eq_ignore_ascii_case("inf") || t.eq_ignore_ascii_case("infinity") {
        return Ok(f64::INFINITY);
    }
    quantity(name, t, Dimension::DIMENSIONLESS)
}

/// The specification's file name and the located form of a [`StatedError`].
fn located(spec_path: &Option<PathBuf>, e: &StatedError) -> Setup {
    let file = spec_path
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    let at = match e.location() {
        Some(l) => format!("{file}:{}:{}", l.line, l.column),
        None => file,
    };
    let hint = match e {
        StatedError::Missing { clause, .. } => match *clause {
            "5.3.12.1" => " (or give --frequency)",
            "X.5.1.quality_factor" => " (or give --quality-factor)",
            "X.5.1.mode" => " (or give --mode)",
            _ => "",
        },
        StatedError::Parameters { .. } => "",
    };
    Setup::Findings(format!("{at}: {e}{hint}"))
}

/// Where a value came from, for the report: "5.3.12.1, line 290".
fn source(clause: &str, s: &Stated) -> String {
    format!("{clause}, line {}", s.at.location.line)
}

/// A flag's value, else the specification's, else the default, noting where it came from.
struct Pick<'a> {
    sources: &'a mut Vec<String>,
}

impl Pick<'_> {
    fn note(&mut self, what: &str, value: String, from: String) {
        self.sources.push(format!("  {what} {value} ({from})"));
    }
}

fn build_scene(a: &ResonatorArgs, spec: Option<&Spec>) -> Result<Setting, Setup> {
    let stated = spec.map(StatedResonator::of);
    let mut sources = Vec::new();
    if let Some(p) = &a.spec {
        sources.push(format!("resonator of {}:", p.display()));
    }
    let mut pick = Pick {
        sources: &mut sources,
    };
    let missing = |needed_for: &'static str, clause: &'static str| -> Setup {
        let spec = spec.expect("only called with a specification");
        located(
            &a.spec,
            &crate::device::resonator::missing(spec, needed_for, clause),
        )
    };
    // X.5.1.mode: the mechanization (B.4–B.9).
    let mode = match (a.mode, &stated) {
        (Some(m), _) => m,
        (None, None) => ModeArg::WholeAngle,
        (None, Some(st)) => {
            let (m, at) = st
                .mode
                .ok_or_else(|| missing("the mechanization (B.4–B.9)", "X.5.1.mode"))?;
            let m = match m {
                StatedMode::OpenLoop => ModeArg::OpenLoop,
                StatedMode::ForceRebalance => ModeArg::ForceRebalance,
                StatedMode::WholeAngle => ModeArg::WholeAngle,
            };
            pick.note(
                "mechanization",
                at.value_text(),
                format!("X.5.1.mode, line {}", at.location.line),
            );
            m
        }
    };
    // 5.3.12.1, 5.3.12.2: the mean frequency and the split of B.7.
    let from_spec = stated.as_ref().and_then(|st| st.frequency_and_split());
    let f = match (&a.frequency, from_spec) {
        (Some(t), _) => quantity("frequency", t, Dimension::FREQUENCY)?,
        (None, Some((f, _))) => {
            let st = stated
                .as_ref()
                .expect("a stated frequency has a specification");
            let mut from = source("5.3.12.1", &st.drive_frequency.expect("stated"));
            if let Some(s) = &st.sense_frequency {
                from.push_str(&format!(", mean with {}", source("5.3.12.2", s)));
            }
            pick.note("mean frequency", format!("{} Hz", format_sig(f, 10)), from);
            f
        }
        (None, None) if stated.is_some() => {
            return Err(missing("the mean natural frequency", "5.3.12.1"));
        }
        (None, None) => 10e3,
    };
    let split = match (&a.split, from_spec) {
        (Some(t), _) => quantity("split", t, Dimension::FREQUENCY)?,
        (None, Some((_, s))) => {
            let st = stated.as_ref().expect("a stated split has a specification");
            if st.sense_frequency.is_some() {
                pick.note(
                    "split f1 − f2",
                    format!("{} Hz", format_sig(s, 6)),
                    "5.3.12.2 sense − 5.3.12.1 drive frequency".to_owned(),
                );
            }
            s
        }
        (None, None) => 0.0,
    };
    let q = match (
        &a.quality_factor,
        stated.as_ref().and_then(|s| s.quality_factor),
    ) {
        (Some(t), _) => number("quality-factor", t)?,
        (None, Some(q)) => {
            pick.note(
                "quality factor",
                q.at.value_text(),
                source("X.5.1.quality_factor", &q),
            );
            q.value
        }
        (None, None) if stated.is_some() => {
            return Err(missing("the damping time τ = 2Q/ω", "X.5.1.quality_factor"));
        }
        (None, None) => 1e5,
    };
    let k = number("angular-gain", &a.angular_gain)?;
    let split_azimuth = quantity("split-azimuth", &a.split_azimuth, Dimension::ANGLE)?;
    let inverse_tau = 2.0 * std::f64::consts::PI * f / (2.0 * q);
    let stated_mismatch = stated.as_ref().and_then(|s| s.damping_mismatch);
    let mismatch = match (&a.damping_mismatch, stated_mismatch) {
        (Some(t), _) => quantity("damping-mismatch", t, Dimension::FREQUENCY)?,
        (None, Some(m)) => {
            let d = m.value * inverse_tau;
            pick.note(
                "damping mismatch Δ(1/τ)",
                format!(
                    "{} 1/s = {} × 1/τ, its axis at θτ = 45 deg unless --damping-azimuth (B.15's worst case)",
                    format_sig(d, 4),
                    m.at.value_text()
                ),
                source("X.5.3.12.damping_mismatch", &m),
            );
            d
        }
        (None, None) => 0.0,
    };
    let damping_azimuth = match (&a.damping_azimuth, stated_mismatch) {
        (Some(t), _) => quantity("damping-azimuth", t, Dimension::ANGLE)?,
        // B.15: at 45° from the drive axis the whole mismatch is a bias (the worst case).
        (None, Some(_)) => std::f64::consts::FRAC_PI_4,
        (None, None) => 0.0,
    };
    let resonator = Resonator::from_frequency_split_q(f, split, q, k)
        .and_then(|r| r.with_split_azimuth(split_azimuth))
        .and_then(|r| r.with_damping_mismatch(mismatch, damping_azimuth))
        .map_err(|e| e.to_string())?;
    let separation = match (
        &a.pickoff_orientation,
        stated.as_ref().and_then(|s| s.pickoff_orientation),
    ) {
        (Some(t), _) => Some(quantity("pickoff-orientation", t, Dimension::ANGLE)?),
        (None, Some(s)) => {
            pick.note(
                "drive-pickoff separation",
                s.at.value_text(),
                source("5.3.12.4", &s),
            );
            Some(s.value)
        }
        (None, None) => None,
    };
    if let Some(s) = separation
        && !(s.is_finite() && s > 0.0)
    {
        return Err(Setup::Usage(format!(
            "the drive-pickoff separation must be greater than zero, but it is {s} rad"
        )));
    }
    let amplitude = quantity("amplitude", &a.amplitude, Dimension::LENGTH)?;
    let cycles = a.cycles_per_update.max(1);
    let loop_rate_hz = f / f64::from(cycles);
    let stated_bandwidth = stated.as_ref().and_then(|s| s.bandwidth);
    let gains = match (&a.loop_bandwidth, stated_bandwidth, mode) {
        (Some(b), _, _) => LoopGains::uniform(quantity("loop-bandwidth", b, Dimension::FREQUENCY)?),
        (None, Some(b), ModeArg::ForceRebalance) => {
            let st = stated
                .as_ref()
                .expect("a stated bandwidth has a specification");
            if st.bandwidth_definition == Some("minus-90-deg-phase") {
                return Err(Setup::Findings(format!(
                    "the bandwidth {} ({}) is a −90° phase bandwidth, which the PI rebalance loop \
                     of B.8 (ζ = 1/√2, with its zero) never reaches; give --loop-bandwidth",
                    b.at.value_text(),
                    source("X.5.3.11.bandwidth", &b)
                )));
            }
            let rate =
                products::rebalance_gains_for_bandwidth(&resonator, b.value).map_err(|e| {
                    Setup::Findings(format!("{}: {e}", source("X.5.3.11.bandwidth", &b)))
                })?;
            let loop_hz = rate.integral.sqrt() / (2.0 * std::f64::consts::PI);
            pick.note(
                "loop bandwidth",
                format!(
                    "{} Hz, for a −3 dB rate bandwidth of {}",
                    format_sig(loop_hz, 6),
                    b.at.value_text()
                ),
                source("X.5.3.11.bandwidth", &b),
            );
            LoopGains::uniform(loop_hz)
        }
        _ => LoopGains::uniform(loop_rate_hz / 50.0),
    };
    let bandwidth = gains.quadrature.integral.sqrt() / (2.0 * std::f64::consts::PI);
    let mechanization = match mode {
        ModeArg::OpenLoop => {
            // Force the x mode at its natural frequency with fx0 = 2ωx·cx0/τx so cx0 = amplitude (B.20).
            let wx = resonator.omega_x_squared().sqrt();
            Mechanization::OpenLoop {
                forcing_frequency: wx,
                force: 2.0 * wx * amplitude * resonator.inverse_tau_x(),
            }
        }
        ModeArg::ForceRebalance => Mechanization::ForceRebalance { amplitude, gains },
        ModeArg::WholeAngle => Mechanization::WholeAngle { amplitude, gains },
    };
    let kind = match a.scene {
        SceneArg::RunDown => SceneKind::RunDown,
        SceneArg::RateStep => SceneKind::RateStep,
        SceneArg::SinusoidalRate => SceneKind::SinusoidalRate,
        SceneArg::LongPrecession => SceneKind::LongPrecession,
        SceneArg::PowerInterrupt => SceneKind::PowerInterrupt,
        SceneArg::Vibration => SceneKind::Vibration,
    };
    let rate = quantity("rate", &a.rate, Dimension::ANGULAR_RATE)?;
    let rate_frequency = quantity("rate-frequency", &a.rate_frequency, Dimension::FREQUENCY)?;
    let settle = 10.0 / (2.0 * std::f64::consts::PI * bandwidth);
    let stated_run_down = stated.as_ref().and_then(|s| s.run_down_time);
    let duration = match (&a.duration, kind, stated_run_down) {
        (Some(d), _, _) => quantity("duration", d, Dimension::TIME)?,
        (None, SceneKind::RunDown, Some(t)) => {
            pick.note("duration", t.at.value_text(), source("5.3.8", &t));
            t.value
        }
        (None, _, _) => match kind {
            SceneKind::RunDown => 3.0 * resonator.tau().min(1200.0),
            SceneKind::SinusoidalRate => (10.0 / rate_frequency).max(2.0 * settle),
            SceneKind::LongPrecession => 1e6 / f,
            _ => 2.0 * settle,
        },
    };
    // The step is put on the loop-update grid so that every fidelity takes it at the same instant.
    let loop_interval = f64::from(cycles) * 2.0 * std::f64::consts::PI
        / mechanization.reference_frequency(&resonator);
    let step_time = match &a.step_time {
        Some(t) => quantity("step-time", t, Dimension::TIME)?,
        None => 0.1 * duration,
    };
    let step_time = (step_time / loop_interval).round() * loop_interval;
    let rate_profile = match kind {
        SceneKind::RateStep => RateProfile::Step {
            before: 0.0,
            after: rate,
            at: step_time,
        },
        SceneKind::SinusoidalRate => RateProfile::Sinusoid {
            offset: 0.0,
            amplitude: rate,
            frequency_hz: rate_frequency,
        },
        SceneKind::RunDown if mode != ModeArg::WholeAngle => RateProfile::Constant { rate: 0.0 },
        _ => RateProfile::Constant { rate },
    };
    let interrupt = match kind {
        SceneKind::PowerInterrupt => {
            let length = match (
                &a.interrupt_length,
                stated.as_ref().and_then(|s| s.interruption),
            ) {
                (Some(t), _) => quantity("interrupt-length", t, Dimension::TIME)?,
                (None, Some(t)) => {
                    pick.note("interruption", t.at.value_text(), source("5.3.7.3", &t));
                    t.value
                }
                (None, None) => 10e-3,
            };
            Some(Interrupt {
                start: match &a.interrupt_start {
                    Some(s) => quantity("interrupt-start", s, Dimension::TIME)?,
                    None => duration / 3.0,
                },
                length,
            })
        }
        _ => None,
    };
    let vibration = match kind {
        SceneKind::Vibration => {
            let nu = match a.vibration_frequency.trim() {
                "drive" => {
                    mechanization.reference_frequency(&resonator) / (2.0 * std::f64::consts::PI)
                }
                "difference" => (resonator.delta_omega / (2.0 * std::f64::consts::PI)).abs(),
                other => quantity("vibration-frequency", other, Dimension::FREQUENCY)?,
            };
            let peak = quantity(
                "vibration-amplitude",
                &a.vibration_amplitude,
                Dimension::ACCELERATION,
            )?;
            let az = quantity("vibration-azimuth", &a.vibration_azimuth, Dimension::ANGLE)?;
            let gamma = number("mass-unbalance", &a.mass_unbalance)?;
            Some(Vibration::along(nu, peak, az, [gamma, gamma]))
        }
        _ => None,
    };
    let mut scene = Scene {
        kind,
        resonator,
        mechanization,
        rate: rate_profile,
        duration,
        initial_angle: quantity("initial-angle", &a.initial_angle, Dimension::ANGLE)?,
        interrupt,
        vibration,
        cycles_per_update: cycles,
        steps_per_cycle: a.steps_per_cycle,
        updates_per_record: 1,
        accuracy: 1.0,
    };
    scene.updates_per_record =
        (scene.updates().div_ceil(a.records.max(1))).clamp(1, u64::from(u32::MAX)) as u32;
    scene.accuracy = match (&a.accuracy, scene.primary()) {
        (Some(t), PrimaryOutput::Amplitude) => quantity("accuracy", t, Dimension::LENGTH)?,
        (Some(t), PrimaryOutput::Angle) => quantity("accuracy", t, Dimension::ANGLE)?,
        (Some(t), PrimaryOutput::RateEstimate) => quantity("accuracy", t, Dimension::ANGULAR_RATE)?,
        // Defaults: 1e-4 of the amplitude, 1 µrad of angle, 1e-3 of the rate.
        (None, PrimaryOutput::Amplitude) => 1e-4 * amplitude,
        (None, PrimaryOutput::Angle) => 1e-6,
        (None, PrimaryOutput::RateEstimate) => 1e-3 * rate.abs().max(1e-9),
    };
    scene.validate().map_err(|e| e.to_string())?;
    Ok(Setting {
        scene,
        wave_angle_per_theta: separation.map(|s| s / std::f64::consts::FRAC_PI_2),
        sources,
    })
}

fn report_choice(scene: &Scene, choice: &Choice, fidelity: Fidelity, auto: bool) {
    eprintln!(
        "scene {} ({}), primary output {}, accuracy {:.3e}",
        scene.kind.name(),
        scene.mechanization.name(),
        scene.primary().name(),
        scene.accuracy
    );
    for e in &choice.estimates {
        if e.available {
            eprintln!(
                "  {:9} estimated error {:.3e}, cost {:.3e} steps",
                e.fidelity.name(),
                e.error(),
                e.cost
            );
            for t in &e.terms {
                eprintln!("      {:.3e}  {}", t.value, t.name);
            }
        } else {
            eprintln!("  {:9} no closed form for this scene", e.fidelity.name());
        }
    }
    if auto {
        eprintln!("{choice}");
    } else {
        eprintln!(
            "running the {} fidelity as asked (auto would pick {})",
            fidelity.name(),
            choice.picked.name()
        );
    }
}

fn columns(setting: &Setting) -> Vec<&'static str> {
    let scene = &setting.scene;
    let mut c = vec![
        "time_s",
        "cx_m",
        "sx_m",
        "cy_m",
        "sy_m",
        "a_m",
        "q_m",
        "theta_rad",
        "phi_prime_rad",
    ];
    if scene.primary() == PrimaryOutput::RateEstimate
        || matches!(
            scene.mechanization,
            Mechanization::ForceRebalance { .. } | Mechanization::OpenLoop { .. }
        )
    {
        c.push("rate_estimate_rad_per_s");
    }
    if setting.wave_angle_per_theta.is_some() {
        c.push("wave_angle_rad");
    }
    c
}

fn row(setting: &Setting, r: &crate::resonator::scenes::Record) -> Vec<f64> {
    let z = r.envelope;
    let p = r.pendulum;
    let mut v = vec![
        r.time, z[0].re, -z[0].im, z[1].re, -z[1].im, p.a, p.q, p.theta, p.phase,
    ];
    if columns(setting).contains(&"rate_estimate_rad_per_s") {
        v.push(r.rate_estimate.unwrap_or(f64::NAN));
    }
    // 5.3.12.4: the x and y of B.7 are the drive and pickoff axes, 90° apart in θ; a standing
    // wave whose axes are `separation` apart on the structure turns by separation/90° per unit θ.
    if let Some(per_theta) = setting.wave_angle_per_theta {
        v.push(p.theta * per_theta);
    }
    v
}

fn csv(setting: &Setting, run: &Run) -> String {
    let mut s = columns(setting).join(",");
    s.push('\n');
    for r in &run.records {
        let cells: Vec<String> = row(setting, r).iter().map(|v| format!("{v:e}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

fn raw(setting: &Setting, run: &Run) -> Vec<u8> {
    run.records
        .iter()
        .flat_map(|r| row(setting, r))
        .flat_map(|v| v.to_le_bytes())
        .collect()
}

/// Writes atomically: a temporary file beside the target, then a rename.
fn write_output(path: &std::path::Path, bytes: &[u8]) -> std::io::Result<()> {
    if path.as_os_str() == "-" {
        let mut out = std::io::stdout().lock();
        return match out.write_all(bytes).and_then(|_| out.flush()) {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            other => other,
        };
    }
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}
