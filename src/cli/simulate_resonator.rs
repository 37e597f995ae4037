//! `cvgspec simulate resonator`: runs an Annex B resonator scene at a chosen or automatic fidelity
//! and writes the scene's state variables as CSV (or raw little-endian f64 rows).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use crate::quantity::{Dimension, Quantity};
use crate::resonator::Resonator;
use crate::resonator::fidelity::{Choice, Fidelity};
use crate::resonator::mechanization::{LoopGains, Mechanization};
use crate::resonator::scenes::{Interrupt, PrimaryOutput, Run, Scene, SceneKind};
use crate::resonator::stimulus::{RateProfile, Vibration};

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
    /// Mechanization.
    #[arg(long, value_enum, default_value = "whole-angle")]
    pub mode: ModeArg,
    /// Scene.
    #[arg(long, value_enum)]
    pub scene: SceneArg,
    /// Fidelity (auto picks the cheapest whose estimated error meets --accuracy).
    #[arg(long, value_enum, default_value = "auto")]
    pub fidelity: FidelityArg,
    /// Mean natural frequency ω/2π (5.3.12.1).
    #[arg(long, default_value = "10 kHz")]
    pub frequency: String,
    /// Frequency split f1 − f2.
    #[arg(long, default_value = "0 Hz")]
    pub split: String,
    /// Azimuth θω of the ω2 axis from the x pickoff.
    #[arg(long, default_value = "0 deg")]
    pub split_azimuth: String,
    /// Quality factor Q (τ = 2Q/ω); "inf" for no damping.
    #[arg(long, default_value = "1e5")]
    pub quality_factor: String,
    /// Damping mismatch Δ(1/τ) = 1/τ1 − 1/τ2, written as a frequency (1 Hz = 1/s).
    #[arg(long, default_value = "0 Hz")]
    pub damping_mismatch: String,
    /// Azimuth θτ of the τ1 damping axis.
    #[arg(long, default_value = "0 deg")]
    pub damping_azimuth: String,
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
    /// Simulated time (default depends on the scene).
    #[arg(long)]
    pub duration: Option<String>,
    /// Pendulum angle θ0 at t = 0 (whole angle).
    #[arg(long, default_value = "0 deg")]
    pub initial_angle: String,
    /// Start of the power interrupt (default: a third of the duration).
    #[arg(long)]
    pub interrupt_start: Option<String>,
    /// Length of the power interrupt.
    #[arg(long, default_value = "10 ms")]
    pub interrupt_length: String,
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
    /// Bandwidth of every control loop (default: the loop rate / 50).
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

/// Runs `simulate resonator`.
pub fn run(args: ResonatorArgs) -> ExitCode {
    let scene = match build_scene(&args) {
        Ok(s) => s,
        Err(msg) => {
            eprintln!("error: {msg}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let choice = scene.choose();
    let fidelity = match args.fidelity {
        FidelityArg::Auto => choice.picked,
        FidelityArg::Analytic => Fidelity::Analytic,
        FidelityArg::Averaged => Fidelity::Averaged,
        FidelityArg::Full => Fidelity::Full,
    };
    report_choice(
        &scene,
        &choice,
        fidelity,
        args.fidelity == FidelityArg::Auto,
    );
    let run = match scene.run(fidelity) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let bytes = match args.format {
        FormatArg::Csv => csv(&scene, &run).into_bytes(),
        FormatArg::Raw => raw(&scene, &run),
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

fn build_scene(a: &ResonatorArgs) -> Result<Scene, String> {
    let f = quantity("frequency", &a.frequency, Dimension::FREQUENCY)?;
    let split = quantity("split", &a.split, Dimension::FREQUENCY)?;
    let q = number("quality-factor", &a.quality_factor)?;
    let k = number("angular-gain", &a.angular_gain)?;
    let split_azimuth = quantity("split-azimuth", &a.split_azimuth, Dimension::ANGLE)?;
    let mismatch = quantity(
        "damping-mismatch",
        &a.damping_mismatch,
        Dimension::FREQUENCY,
    )?;
    let damping_azimuth = quantity("damping-azimuth", &a.damping_azimuth, Dimension::ANGLE)?;
    let resonator = Resonator::from_frequency_split_q(f, split, q, k)
        .and_then(|r| r.with_split_azimuth(split_azimuth))
        .and_then(|r| r.with_damping_mismatch(mismatch, damping_azimuth))
        .map_err(|e| e.to_string())?;
    let amplitude = quantity("amplitude", &a.amplitude, Dimension::LENGTH)?;
    let cycles = a.cycles_per_update.max(1);
    let loop_rate_hz = f / f64::from(cycles);
    let bandwidth = match &a.loop_bandwidth {
        Some(b) => quantity("loop-bandwidth", b, Dimension::FREQUENCY)?,
        None => loop_rate_hz / 50.0,
    };
    let gains = LoopGains::uniform(bandwidth);
    let mechanization = match a.mode {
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
    let duration = match &a.duration {
        Some(d) => quantity("duration", d, Dimension::TIME)?,
        None => match kind {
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
        SceneKind::RunDown if a.mode != ModeArg::WholeAngle => RateProfile::Constant { rate: 0.0 },
        _ => RateProfile::Constant { rate },
    };
    let interrupt = match kind {
        SceneKind::PowerInterrupt => Some(Interrupt {
            start: match &a.interrupt_start {
                Some(s) => quantity("interrupt-start", s, Dimension::TIME)?,
                None => duration / 3.0,
            },
            length: quantity("interrupt-length", &a.interrupt_length, Dimension::TIME)?,
        }),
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
    Ok(scene)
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

fn columns(scene: &Scene) -> Vec<&'static str> {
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
    c
}

fn row(scene: &Scene, r: &crate::resonator::scenes::Record) -> Vec<f64> {
    let z = r.envelope;
    let p = r.pendulum;
    let mut v = vec![
        r.time, z[0].re, -z[0].im, z[1].re, -z[1].im, p.a, p.q, p.theta, p.phase,
    ];
    if columns(scene).len() > v.len() {
        v.push(r.rate_estimate.unwrap_or(f64::NAN));
    }
    v
}

fn csv(scene: &Scene, run: &Run) -> String {
    let mut s = columns(scene).join(",");
    s.push('\n');
    for r in &run.records {
        let cells: Vec<String> = row(scene, r).iter().map(|v| format!("{v:e}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

fn raw(scene: &Scene, run: &Run) -> Vec<u8> {
    run.records
        .iter()
        .flat_map(|r| row(scene, r))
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
