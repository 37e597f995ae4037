//! `cvgspec eval`: the 8.3 model equation at one operating point, each term's contribution, and the
//! exact worst case over stated ranges (with the point where it occurs).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, ValueEnum};
use serde_json::{Value, json};

use super::output_stage::OutputStageArgs;
use super::simulate::quantity;
use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::device::{self, Device, SceneParameters};
use crate::model::text;
use crate::model::{
    Coefficients, EnvironmentRange, Evaluation, ModelError, OutputType, Variable, WorstCase,
    worst_case,
};
use crate::quantity::{Dimension, Range, Unit, format_sig};
use crate::spec::Spec;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Format {
    Human,
    Json,
}

/// Evaluate the 8.3 model equation for explicit coefficients.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// A specification: evaluate the device at every stated limit (--coefficients then override
    /// single terms).
    #[arg(conflicts_with_all = ["output_type", "scale_factor", "reference_voltage"])]
    spec: Option<PathBuf>,
    #[command(flatten)]
    limits: super::LimitsArgs,
    /// The 8.3 coefficients: "DF=1 deg/h, epsK0=300 ppm, ThetaY=0.5 mrad, DT=0.01 deg/h/degC, …"
    /// (required without a specification).
    #[arg(long, required_unless_present = "spec")]
    coefficients: Option<String>,
    #[command(flatten)]
    stage: OutputStageArgs,
    /// Δt between output words of a whole-angle output.
    #[arg(long, default_value = "1s")]
    interval: String,
    /// The operating point: "rate=10 deg/s, temperature=60 degC, accel=1 g, Vp=5 V, …".
    #[arg(long, default_value = "")]
    input: String,
    /// Ranges to take the worst case over: "temperature=-40 .. 85 degC; rate=-100 .. 100 deg/s; accel=-10 .. 10 g".
    #[arg(long)]
    range: Option<String>,
    /// The temperature at which ΔT = 0 [default: the specification's 5.3.2.2.1 reference
    /// temperature, else 25 degC].
    #[arg(long)]
    reference_temperature: Option<String>,
    /// Unit of rate terms.
    #[arg(long, default_value = "deg/h")]
    unit: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "human")]
    format: Format,
}

fn setup(a: &EvalArgs, spec: Option<&Spec>) -> Result<(Coefficients, f64, Unit), Setup> {
    let si = |flag: &str, t: &str, d: Dimension, u: &str| {
        quantity(flag, t, d, u).map(|q| q.si_difference())
    };
    let interval = si("interval", &a.interval, Dimension::TIME, "s")?;
    let mut c = match spec {
        Some(s) => {
            Device::from_spec(s, device::data_interval(s).unwrap_or(interval))
                .map_err(|e| Setup::Findings(e.to_string()))?
                .coefficients
        }
        None => a.stage.ideal_device(interval)?,
    };
    if let Some(t) = &a.coefficients {
        text::apply_coefficients(&mut c, t).map_err(|e| format!("--coefficients: {e}"))?;
    }
    c.validate().map_err(|e| e.to_string())?;
    let reference = match (&a.reference_temperature, spec) {
        (Some(t), _) => quantity("reference-temperature", t, Dimension::TEMPERATURE, "degC")?.si(),
        (None, Some(s)) => SceneParameters::from_spec(s)
            .map_err(|e| Setup::Findings(e.to_string()))?
            .reference_temperature_c
            .map_or(298.15, |t| t + 273.15),
        (None, None) => 298.15,
    };
    let unit =
        Unit::parse_for(&a.unit, Dimension::ANGULAR_RATE).map_err(|e| format!("--unit: {e}"))?;
    Ok((c, reference, unit))
}

/// Why a run could not be set up: a bad argument (exit 2) or a specification that does not
/// describe a device (exit 1).
enum Setup {
    Usage(String),
    Findings(String),
}

impl From<String> for Setup {
    fn from(m: String) -> Setup {
        Setup::Usage(m)
    }
}

/// The ranges of `--range`: `NAME=LOW .. HIGH UNIT` separated by ';'.
fn ranges(text: &str, reference_k: f64) -> Result<Vec<EnvironmentRange>, String> {
    let mut out = Vec::new();
    for item in text.split(';').map(str::trim).filter(|s| !s.is_empty()) {
        let (name, value) = item
            .split_once('=')
            .ok_or_else(|| format!("--range: `{item}` is not NAME=LOW .. HIGH UNIT"))?;
        let (variable, dimension) = match name.trim() {
            "rate" => (Variable::Rate(0), Dimension::ANGULAR_RATE),
            "rate_XRA" => (Variable::Rate(1), Dimension::ANGULAR_RATE),
            "rate_YRA" => (Variable::Rate(2), Dimension::ANGULAR_RATE),
            "temperature" | "delta_T" => (Variable::DeltaTemperature, Dimension::TEMPERATURE),
            "gradient" => (
                Variable::TemperatureGradient,
                Dimension::TEMPERATURE_GRADIENT,
            ),
            "temperature_rate" => (Variable::TemperatureRate, Dimension::TEMPERATURE_RATE),
            "accel" | "accel_IRA" => (Variable::Acceleration(0), Dimension::ACCELERATION),
            "accel_XRA" => (Variable::Acceleration(1), Dimension::ACCELERATION),
            "accel_YRA" => (Variable::Acceleration(2), Dimension::ACCELERATION),
            "aVR" => (
                Variable::VibrationResonance,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "aVdF" => (
                Variable::VibrationDifferenceFrequency,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "aVD" => (
                Variable::VibrationDrive,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "aVP" => (
                Variable::VibrationPickoff,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "aVSR" => (
                Variable::VibrationStructuralResonance,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "aVOF" => (
                Variable::VibrationOperatingFrequency,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "aVBB" => (
                Variable::VibrationBroadband,
                Dimension::ACCELERATION_SPECTRAL_DENSITY,
            ),
            "Vp" => (Variable::SupplyVoltage, Dimension::VOLTAGE),
            other => return Err(format!("--range: unknown input `{other}`")),
        };
        let r = Range::parse_for(value.trim(), dimension)
            .map_err(|e| format!("--range {name}: {e}"))?;
        let (low, high) = if name.trim() == "temperature" {
            (r.low.si() - reference_k, r.high.si() - reference_k)
        } else {
            (r.low.si_difference(), r.high.si_difference())
        };
        out.push(EnvironmentRange {
            variable,
            low,
            high,
        });
    }
    Ok(out)
}

fn value(v: f64, unit: &str) -> Value {
    json!({"value": v, "unit": unit})
}

fn report(c: &Coefficients, e: &Evaluation, wc: Option<&WorstCase>, unit: &Unit) -> Value {
    let output_unit = c.output.output_unit().unwrap_or(unit.canonical());
    let output = if c.output == OutputType::Rate {
        unit.from_si(e.output)
    } else {
        e.output
    };
    let terms: Vec<Value> = e
        .terms
        .iter()
        .map(|t| {
            if t.term.is_scale_factor() {
                json!({"symbol": t.term.symbol(), "value": t.value * 1e6, "unit": "ppm"})
            } else {
                json!({"symbol": t.term.symbol(), "value": unit.from_si(t.value), "unit": unit.canonical()})
            }
        })
        .collect();
    let mut r = json!({
        "output": value(output, output_unit),
        "indicated_rate": value(unit.from_si(e.indicated_rate), unit.canonical()),
        "terms": terms,
    });
    if let Some(w) = wc {
        let corner: Vec<Value> = w
            .corner
            .iter()
            .map(|(v, x)| {
                let (value, unit) = corner_value(*v, *x, unit);
                json!({"input": v.name(), "value": value, "unit": unit})
            })
            .collect();
        r["worst_case"] = json!({
            "error": value(unit.from_si(w.error), unit.canonical()),
            "corner": corner,
        });
        if let Some(side) = w.limit {
            // the asymmetry's jump at I = 0: the extreme is approached from one side, not reached
            r["worst_case"]["limit"] = json!(if side > 0.0 { "I -> 0+" } else { "I -> 0-" });
        }
    }
    r
}

/// A corner coordinate in a readable unit: rates in the report's unit, ΔT in K, the rest in SI.
fn corner_value(v: Variable, x: f64, rate_unit: &Unit) -> (f64, String) {
    match v {
        Variable::Rate(_) => (rate_unit.from_si(x), rate_unit.canonical().to_string()),
        Variable::DeltaTemperature => (x, "K".to_string()),
        Variable::TemperatureGradient => (x, "K/m".to_string()),
        Variable::TemperatureRate => (x, "K/s".to_string()),
        Variable::Acceleration(_) => (x, "m/s^2".to_string()),
        Variable::SupplyVoltage => (x, "V".to_string()),
        _ => (x, "(m/s^2)^2/Hz".to_string()),
    }
}

fn human(r: &Value) -> String {
    let q = |v: &Value| {
        format!(
            "{} {}",
            v["value"]
                .as_f64()
                .map(|x| format_sig(x, 9))
                .unwrap_or_default(),
            v["unit"].as_str().unwrap_or("")
        )
    };
    let mut s = format!("output          {}\n", q(&r["output"]));
    s += &format!("indicated rate  {}\n", q(&r["indicated_rate"]));
    s += "terms:\n";
    for t in r["terms"].as_array().into_iter().flatten() {
        s += &format!("  {:<24} {}\n", t["symbol"].as_str().unwrap_or(""), q(t));
    }
    if let Some(w) = r.get("worst_case") {
        s += &format!("worst-case error {}\n  at", q(&w["error"]));
        for c in w["corner"].as_array().into_iter().flatten() {
            s += &format!(" {}={}", c["input"].as_str().unwrap_or(""), q(c));
        }
        if let Some(l) = w["limit"].as_str() {
            s += &format!(" (the limit as {l})");
        }
        s += "\n";
    }
    s
}

/// Runs `cvgspec eval`.
pub fn run(a: EvalArgs) -> ExitCode {
    let spec = match &a.spec {
        Some(path) => match super::simulate::load_spec(path, a.limits) {
            Ok(s) => Some(s),
            Err(code) => return code,
        },
        None => None,
    };
    let (c, reference, unit) = match setup(&a, spec.as_ref()) {
        Ok(v) => v,
        Err(Setup::Usage(m)) => {
            eprintln!("error: {m}");
            return ExitCode::from(EXIT_USAGE);
        }
        Err(Setup::Findings(m)) => {
            eprintln!("error: {m}");
            return ExitCode::from(EXIT_FINDINGS);
        }
    };
    let prepared = text::inputs(&a.input, reference)
        .map_err(|e| format!("--input: {e}"))
        .and_then(|x| match &a.range {
            Some(t) => ranges(t, reference).map(|r| (x, Some(r))),
            None => Ok((x, None)),
        });
    let (x, rs) = match prepared {
        Ok(v) => v,
        Err(m) => {
            eprintln!("error: {m}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let evaluated = c.evaluate(&x).and_then(|e| match &rs {
        Some(r) => worst_case(&c, &x, r).map(|w| (e, Some(w))),
        None => Ok((e, None)),
    });
    let (e, wc) = match evaluated {
        Ok(v) => v,
        Err(err) => {
            eprintln!("error: {err}");
            // A missing input (Vp of a ratiometric output) is an incomplete command line; anything
            // else (a collapsed scale factor, a non-monotonic inverse) is a finding about the model.
            let code = if matches!(err, ModelError::Missing { .. }) {
                EXIT_USAGE
            } else {
                EXIT_FINDINGS
            };
            return ExitCode::from(code);
        }
    };
    let r = report(&c, &e, wc.as_ref(), &unit);
    match a.format {
        Format::Json => println!("{r:#}"),
        Format::Human => print!("{}", human(&r)),
    }
    ExitCode::SUCCESS
}
