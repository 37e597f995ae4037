//! A device exactly at every stated limit: the 8.3 coefficients and the Part II scene parameters a
//! specification states, in SI.
//!
//! This is the document side of the simulator: it reads a bound [`Spec`] and hands the numerical
//! modules plain numbers. Each stated value goes through its writer's unit to SI; a limit the
//! document does not state is not modeled (its coefficient stays zero) and [`Device::modeled`] lists
//! what was.
//!
//! Reading a limit as a coefficient:
//! - a limit with no statistic, or with `maximum`, is the coefficient itself;
//! - a limit stated as `1-sigma` is the 1σ of the coefficient over a population; the device at that
//!   limit is the one-sigma device, so the coefficient is the limit and the statistic is reported
//!   beside it ([`ModeledTerm::statistic`]);
//! - a ± bias limit (5.3.3.1.1) and a ± scale factor tolerance (5.3.2) are taken at their upper
//!   bound (DF = +limit, εK0 = +tolerance / S0);
//! - a sensitivity stated as a change over a stimulus (5.3.2.2.1 ppm over a temperature range,
//!   5.3.2.2.2 ppm at an acceleration, 5.3.3.1.2.a drift change at an acceleration) is that change
//!   divided by the stimulus (for 5.3.2.2.1, the largest excursion of the range from the reference
//!   temperature), along every axis where the model has three (Sa, Da);
//! - the IA misalignment limit of 5.3.4.1 is the angle α between the IA and the IRA; the device
//!   shares it equally between the two axes, ΘX = ΘY = α/√2, so that √(ΘX² + ΘY²) = α (12.12.4.1).
//!
//! Not modeled (limits that are not a coefficient of one device): linearity (5.3.2.1.1, a bound on
//! fit residuals of no stated shape), repeatability, stability and hysteresis (5.3.2.1.3–5,
//! 5.3.3.1.1 repeatability and trend, 5.3.4.2: spreads between runs), and the pickoff-asymmetry
//! sensitivity of 5.3.3.1.2.l (a noise density, not an 8.3 coefficient).

pub mod resonator;

use std::fmt;

use crate::model::{Bandwidth, Coefficients, Markov, ModelError, OutputType};
use crate::quantity::{Quantity, Statistic};
use crate::sim::{Conditions, Orientation, RateRun, TemperatureLeg};
use crate::spec::{BlankValue, Spec};
use crate::standard;

/// Why a specification does not describe a device or a scene.
#[derive(Clone, Debug, PartialEq)]
pub enum DeviceError {
    /// A value the device or scene needs is not stated.
    Missing {
        /// What needs it ("the device", "the drift scene").
        needed_by: &'static str,
        /// The clause and blank name.
        clause: &'static str,
        /// The blank's name.
        blank: &'static str,
        /// The blank's YAML path.
        path: String,
    },
    /// A stated value cannot be used as it is.
    Unusable {
        /// The blank's YAML path.
        path: String,
        /// Why.
        reason: String,
    },
    /// The coefficients do not form a valid 8.3 model.
    Model(ModelError),
}

impl fmt::Display for DeviceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DeviceError::Missing {
                needed_by,
                clause,
                blank,
                path,
            } => write!(
                f,
                "{needed_by} needs {path} ({clause} {blank}), which the specification does not state"
            ),
            DeviceError::Unusable { path, reason } => write!(f, "{path}: {reason}"),
            DeviceError::Model(e) => write!(f, "the stated limits do not form an 8.3 model: {e}"),
        }
    }
}

impl std::error::Error for DeviceError {}

impl From<ModelError> for DeviceError {
    fn from(e: ModelError) -> DeviceError {
        DeviceError::Model(e)
    }
}

/// One coefficient taken from a stated limit.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeledTerm {
    /// The 8.3 symbol ("DF", "εK0", "N", …).
    pub symbol: &'static str,
    /// The clause of the limit.
    pub clause: &'static str,
    /// The YAML path of the stated value.
    pub path: String,
    /// The statistic the limit is stated as, if any.
    pub statistic: Option<Statistic>,
}

/// A device at every stated limit.
#[derive(Clone, Debug, PartialEq)]
pub struct Device {
    /// The 8.3 coefficients, in SI.
    pub coefficients: Coefficients,
    /// The terms taken from stated limits, in the order of Part I.
    pub modeled: Vec<ModeledTerm>,
}

/// The YAML path of a catalog blank (list indices as the catalog writes them).
fn blank_path(clause: &str, blank: &str) -> String {
    standard::catalog()
        .clause(clause)
        .and_then(|c| c.blanks.iter().find(|b| b.name == blank))
        .map(|b| b.path.clone())
        .unwrap_or_else(|| format!("{clause} {blank}"))
}

/// A stated value: its SI number (a difference for temperatures) and its path.
struct Stated {
    si: f64,
    path: String,
}

/// The value of a blank in SI (difference form, so a temperature sensitivity's per-degC is per K).
fn stated(spec: &Spec, clause: &str, blank: &str) -> Option<Stated> {
    spec.values_of(clause, blank)
        .filter(|f| node_included(spec, f))
        .find_map(as_stated)
}

/// Whether the node that holds a filled blank is included and applicable: the clause's own node,
/// or for a clause-12 clause, which has none, the 6.6 test node its blanks sit under (the
/// 12.11.3.1 record length under `tests.drift_rate_series`).
fn node_included(spec: &Spec, f: &crate::spec::Filled) -> bool {
    crate::spec::layout::clause_at(&f.path).is_some_and(|c| spec.includes(&c.id))
}

fn as_stated(f: &crate::spec::Filled) -> Option<Stated> {
    match &f.value {
        BlankValue::Quantity(q) => Some(Stated {
            si: q.si_difference(),
            path: f.path.clone(),
        }),
        BlankValue::Number(n, _) => Some(Stated {
            si: *n,
            path: f.path.clone(),
        }),
        _ => None,
    }
}

/// A blank's stated value whether or not its clause is selected for a test class: a scene asked for
/// by name takes its procedure's stated parameters.
fn stated_anyway(spec: &Spec, clause: &str, blank: &str) -> Option<Stated> {
    spec.values_of(clause, blank).find_map(as_stated)
}

/// The statistic a clause states its limit as (its blank named `statistic`), if any. A statistic of
/// another quantity of the same clause (the repeatability statistic of 5.3.3.1.1) does not qualify
/// the clause's limit.
fn statistic_of(spec: &Spec, clause: &str) -> Option<Statistic> {
    spec.values_of(clause, "statistic")
        .find_map(|f| match &f.value {
            BlankValue::Statistic(s) => Some(*s),
            _ => None,
        })
}

struct Builder<'a> {
    spec: &'a Spec,
    modeled: Vec<ModeledTerm>,
}

impl Builder<'_> {
    /// Takes a limit as a coefficient: `set` receives its SI value; returns whether it was stated.
    fn take(
        &mut self,
        symbol: &'static str,
        clause: &'static str,
        blank: &str,
        set: impl FnOnce(f64),
    ) -> Option<f64> {
        let s = stated(self.spec, clause, blank)?;
        set(s.si);
        self.modeled.push(ModeledTerm {
            symbol,
            clause,
            path: s.path,
            statistic: statistic_of(self.spec, clause),
        });
        Some(s.si)
    }
}

/// The output type of the document's 8.3 form (`gyro.mode`, `gyro.output`), with the whole-angle
/// interval `interval` (s).
fn output_type(spec: &Spec, interval: f64) -> Result<OutputType, DeviceError> {
    let form = spec.equation_form().ok_or_else(|| DeviceError::Missing {
        needed_by: "the device",
        clause: "X.5.1.output",
        blank: "output type",
        path: "gyro.output".to_owned(),
    })?;
    let reference = spec
        .value_at("project.reference_voltage")
        .and_then(|f| f.value.as_quantity())
        .map(Quantity::si_difference);
    OutputType::from_name(&form.output, reference, 0.0, interval).map_err(|e| {
        DeviceError::Unusable {
            path: "gyro.output".to_owned(),
            reason: e.to_string(),
        }
    })
}

/// The output data interval of the document (1 / `project.data_rate`), if stated.
pub fn data_interval(spec: &Spec) -> Option<f64> {
    spec.value_at("project.data_rate")
        .and_then(|f| f.value.as_quantity())
        .map(|q| 1.0 / q.si_difference())
        .filter(|d| d.is_finite() && *d > 0.0)
}

impl Device {
    /// The device at every stated limit of `spec`. `interval` is Δt between output words, used by the
    /// whole-angle form (8.3) only.
    pub fn from_spec(spec: &Spec, interval: f64) -> Result<Device, DeviceError> {
        let output = output_type(spec, interval)?;
        // 5.3.2: S0 and its tolerance.
        let sf_path = blank_path("5.3.2", "scale factor");
        let tolerance = spec
            .values_of("5.3.2", "scale factor")
            .find_map(|f| match &f.value {
                BlankValue::Tolerance(t) => Some((t.clone(), f.path.clone())),
                _ => None,
            });
        let mut modeled = Vec::new();
        let mut c = match (&output, tolerance) {
            (OutputType::Rate, _) => Coefficients::ideal(output, 1.0),
            (_, None) => {
                return Err(DeviceError::Missing {
                    needed_by: "the device",
                    clause: "5.3.2",
                    blank: "scale factor",
                    path: sf_path,
                });
            }
            (_, Some((t, path))) => {
                let s0 = t.nominal.si_difference();
                if !(s0.is_finite() && s0 != 0.0) {
                    return Err(DeviceError::Unusable {
                        path,
                        reason: "the nominal scale factor is zero".to_owned(),
                    });
                }
                let mut c = Coefficients::ideal(output, s0);
                modeled.push(ModeledTerm {
                    symbol: "S0",
                    clause: "5.3.2",
                    path: path.clone(),
                    statistic: None,
                });
                // 8.3: εK0 is the relative deviation of the scale factor at nominal conditions.
                c.scale_factor_error = t.plus_si() / s0.abs();
                modeled.push(ModeledTerm {
                    symbol: "εK0",
                    clause: "5.3.2",
                    path,
                    statistic: None,
                });
                c
            }
        };
        let mut b = Builder { spec, modeled };

        // 5.3.2.1.2 asymmetry: the difference of the ± scale factors relative to their mean.
        b.take("asymmetry", "5.3.2.1.2", "asymmetry limit", |v| {
            c.scale_factor_asymmetry = v
        });
        // 5.3.2.2.1 εT: the change over the largest excursion from the reference temperature.
        if let Some(change) = stated(spec, "5.3.2.2.1", "scale factor change") {
            let reference = stated(spec, "5.3.2.2.1", "reference temperature");
            let range = spec
                .values_of("5.3.2.2.1", "temperature range")
                .find_map(|f| match &f.value {
                    BlankValue::Range(r) => Some(r.clone()),
                    _ => None,
                });
            let reference_k = spec
                .values_of("5.3.2.2.1", "reference temperature")
                .find_map(|f| f.value.as_quantity().map(Quantity::si));
            match (reference_k, range) {
                (Some(t0), Some(r)) => {
                    let excursion = (r.high.si() - t0).abs().max((r.low.si() - t0).abs());
                    if excursion > 0.0 {
                        c.scale_factor_temperature = change.si / excursion;
                        b.modeled.push(ModeledTerm {
                            symbol: "εT",
                            clause: "5.3.2.2.1",
                            path: change.path,
                            statistic: None,
                        });
                    }
                }
                _ => {
                    return Err(DeviceError::Missing {
                        needed_by: "εT of the device",
                        clause: "5.3.2.2.1",
                        blank: if reference.is_none() {
                            "reference temperature"
                        } else {
                            "temperature range"
                        },
                        path: blank_path(
                            "5.3.2.2.1",
                            if reference.is_none() {
                                "reference temperature"
                            } else {
                                "temperature range"
                            },
                        ),
                    });
                }
            }
        }
        // 5.3.2.2.2 Sa: change per unit acceleration.
        if let Some(a) = stated(spec, "5.3.2.2.2", "acceleration").filter(|a| a.si != 0.0) {
            b.take("Sa", "5.3.2.2.2", "scale factor change", |v| {
                c.scale_factor_acceleration = [v / a.si; 3]
            });
        }
        // 5.3.3.1.1 DF.
        b.take("DF", "5.3.3.1.1", "bias", |v| c.bias = v.abs());
        // 5.3.3.1.2.a Da: drift change per unit acceleration.
        if let Some(a) = stated(spec, "5.3.3.1.2.a", "acceleration").filter(|a| a.si != 0.0) {
            b.take("Da", "5.3.3.1.2.a", "drift rate change", |v| {
                c.drift_acceleration = [v / a.si; 3]
            });
        }
        b.take("DT", "5.3.3.1.2.b", "temperature sensitivity", |v| {
            c.drift_temperature = v
        });
        b.take(
            "D∇T",
            "5.3.3.1.2.c",
            "temperature gradient sensitivity",
            |v| c.drift_temperature_gradient = v,
        );
        b.take("DṪ", "5.3.3.1.2.d", "temperature ramp sensitivity", |v| {
            c.drift_temperature_rate = v
        });
        let vibration = "vibration sensitivity";
        b.take("Dc", "5.3.3.1.2.f", vibration, |v| c.vibration.coning = v);
        b.take("DΔF", "5.3.3.1.2.g", vibration, |v| {
            c.vibration.difference_frequency = v
        });
        b.take("DD", "5.3.3.1.2.h", vibration, |v| c.vibration.drive = v);
        b.take("DP", "5.3.3.1.2.i", vibration, |v| c.vibration.pickoff = v);
        b.take("DSR", "5.3.3.1.2.j", vibration, |v| {
            c.vibration.structural_resonance = v
        });
        b.take("DRI", "5.3.3.1.2.k", vibration, |v| {
            c.vibration.cross_axis = v
        });
        // 5.3.3.2.a–e: the Allan-variance coefficients.
        b.take("N", "5.3.3.2.a", "N", |v| c.noise.n = v);
        b.take("B", "5.3.3.2.b", "B", |v| c.noise.b = v);
        b.take("K", "5.3.3.2.c", "K", |v| c.noise.k = v);
        b.take("R", "5.3.3.2.d", "R", |v| c.noise.r = v);
        b.take("Q", "5.3.3.2.e", "Q", |v| c.noise.q = v);
        // 5.3.3.2.f Markov noise: both blanks are needed.
        if let (Some(qc), Some(tc)) = (
            stated(spec, "5.3.3.2.f", "amplitude coefficient qc"),
            stated(spec, "5.3.3.2.f", "time constant Tc"),
        ) {
            c.noise.markov.push(Markov {
                qc: qc.si,
                tc: tc.si,
            });
            b.modeled.push(ModeledTerm {
                symbol: "DRM",
                clause: "5.3.3.2.f",
                path: qc.path,
                statistic: None,
            });
        }
        // 5.3.4.1: α shared equally between ΘX and ΘY.
        b.take("ΘX, ΘY", "5.3.4.1", "misalignment", |v| {
            c.misalignment_x = v / std::f64::consts::SQRT_2;
            c.misalignment_y = v / std::f64::consts::SQRT_2;
        });
        // 5.3.11 bandwidth (project.bandwidth): a second-order response with ζ = 1/√2 has both its
        // −3 dB gain point and its −90° phase point at fn, so either definition gives fn = bandwidth.
        if let Some((f, q)) = spec
            .value_at("project.bandwidth")
            .and_then(|f| f.value.as_quantity().map(|q| (f, q)))
        {
            c.bandwidth = Some(Bandwidth {
                natural_frequency: q.si_difference(),
                damping: std::f64::consts::FRAC_1_SQRT_2,
            });
            b.modeled.push(ModeledTerm {
                symbol: "bandwidth",
                clause: "5.3.11",
                path: f.path.clone(),
                statistic: None,
            });
        }
        c.validate()?;
        Ok(Device {
            coefficients: c,
            modeled: b.modeled,
        })
    }
}

/// The scene parameters a specification states for a Part II test, in SI; `None` where not stated.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneParameters {
    /// 12.11.3.1 axis and orientation of a static run.
    pub orientation: Option<Orientation>,
    /// `project.latitude` (rad).
    pub latitude: Option<f64>,
    /// 12.11.3.1 record length (s).
    pub duration: Option<f64>,
    /// The sample rate (Hz): 1 / 12.11.3.1 sample interval for the drift run, else
    /// `project.data_rate`.
    pub sample_rate: Option<f64>,
    /// The 12.9.3.1 tabulation: each input rate signed by direction (rad/s), with its revolutions
    /// per measurement (the stated total shared by its measurements) and its measurements.
    pub rate_runs: Option<Vec<RateRun>>,
    /// 12.12.3.1 revolutions at each table rate.
    pub revolutions: Option<f64>,
    /// Table rate (rad/s): 12.12.3.1 positive table rate, 12.5.3 table rate.
    pub table_rate: Option<f64>,
    /// 12.11.3.3.2: stabilize at the start temperature, then ramp to the end temperature.
    pub legs: Option<Vec<TemperatureLeg>>,
    /// The start temperature of the legs (°C).
    pub start_temperature_c: Option<f64>,
    /// 5.3.2.2.1 reference temperature (°C), the temperature of ΔT = 0.
    pub reference_temperature_c: Option<f64>,
    /// 12.9.3.2.2 table axis angles to vertical (rad).
    pub tilts: Option<Vec<f64>>,
}

/// The YAML path of the blank a scene needs, for an error naming it.
pub fn missing(needed_by: &'static str, clause: &'static str, blank: &'static str) -> DeviceError {
    DeviceError::Missing {
        needed_by,
        clause,
        blank,
        path: blank_path(clause, blank),
    }
}

fn choice<'a>(spec: &'a Spec, clause: &'a str, blank: &'a str) -> Option<&'a str> {
    spec.values_of(clause, blank)
        .find_map(|f| f.value.as_text())
}

/// 12.11.3.1: the axis oriented and its orientation, as a mounting.
fn orientation(spec: &Spec) -> Result<Option<Orientation>, DeviceError> {
    let Some(o) = choice(spec, "12.11.3.1", "orientation") else {
        return Ok(None);
    };
    let axis = choice(spec, "12.11.3.1", "axis oriented").unwrap_or("ira");
    let name = match (axis, o) {
        ("ira", "vertical") => "ira-up",
        ("ira", "horizontal") => "ira-north",
        ("ira", "polar") => "ira-polar",
        ("xra", "vertical") => "xra-up",
        ("yra", "vertical") => "yra-up",
        _ => {
            return Err(DeviceError::Unusable {
                path: blank_path("12.11.3.1", "orientation"),
                reason: format!(
                    "the {axis} {o} orientation is not a mounting the simulator knows (ira vertical, horizontal or polar; xra or yra vertical)"
                ),
            });
        }
    };
    Orientation::parse(name)
        .map(Some)
        .map_err(|e| DeviceError::Unusable {
            path: blank_path("12.11.3.1", "orientation"),
            reason: e.to_string(),
        })
}

/// 12.9.3.1: the tabulation, rates signed by direction; a line without revolutions turns once per
/// measurement, one without measurements is measured once.
fn rate_runs(spec: &Spec) -> Result<Option<Vec<RateRun>>, DeviceError> {
    let rates: Vec<_> = spec.values_of("12.9.3.1", "nominal input rate").collect();
    if rates.is_empty() {
        return Ok(None);
    }
    let mut out = Vec::new();
    for f in rates {
        let Some(q) = f.value.as_quantity() else {
            continue;
        };
        // The list item's path: ….rates.<i>.input_rate → its siblings.
        let item = f.path.trim_end_matches(".input_rate");
        let sign = match spec.text_at(&format!("{item}.direction")) {
            Some("negative") => -1.0,
            _ => 1.0,
        };
        let number = |key: &str| {
            spec.value_at(&format!("{item}.{key}"))
                .and_then(|v| match &v.value {
                    BlankValue::Number(n, _) => Some(*n),
                    BlankValue::Quantity(q) => Some(q.si_difference()),
                    _ => None,
                })
        };
        let m = number("measurements").unwrap_or(1.0);
        if !(m >= 1.0 && m.fract() == 0.0 && m <= f64::from(u32::MAX)) {
            return Err(DeviceError::Unusable {
                path: format!("{item}.measurements"),
                reason: "not a positive whole number".to_owned(),
            });
        }
        out.push(RateRun {
            rate: sign * q.si_difference().abs(),
            // The total revolutions at a rate are shared by its measurements.
            revolutions: number("revolutions").map_or(1.0, |r| r / m),
            measurements: m as u32,
        });
    }
    Ok(Some(out))
}

impl SceneParameters {
    /// What `spec` states for its Part II scenes.
    pub fn from_spec(spec: &Spec) -> Result<SceneParameters, DeviceError> {
        let mut p = SceneParameters {
            orientation: orientation(spec)?,
            latitude: spec
                .value_at("project.latitude")
                .and_then(|f| f.value.as_quantity())
                .map(Quantity::si_difference),
            duration: stated(spec, "12.11.3.1", "record length").map(|s| s.si),
            sample_rate: data_interval(spec).map(|d| 1.0 / d),
            reference_temperature_c: spec
                .values_of("5.3.2.2.1", "reference temperature")
                .find_map(|f| f.value.as_quantity())
                .map(|q| q.si() - 273.15),
            ..SceneParameters::default()
        };
        let tilts: Vec<f64> = spec
            .values_of("12.9.3.2.2", "table axis angle to vertical")
            .filter_map(|f| f.value.as_quantity().map(Quantity::si_difference))
            .collect();
        if !tilts.is_empty() {
            p.tilts = Some(tilts);
        }
        p.rate_runs = rate_runs(spec)?;
        if let Some(q) = spec
            .values_of("12.12.3.1", "positive table rate")
            .find_map(|f| match &f.value {
                BlankValue::Tolerance(t) => Some(t.nominal.si_difference()),
                BlankValue::Quantity(q) => Some(q.si_difference()),
                _ => None,
            })
        {
            p.table_rate = Some(q);
            p.revolutions = stated(spec, "12.12.3.1", "number of revolutions").map(|s| s.si);
        } else if let Some(s) = stated(spec, "12.5.3", "table rate") {
            p.table_rate = Some(s.si);
        }
        // 12.11.3.3.2: stabilize at the start, then ramp to the end.
        let start = spec
            .values_of("12.11.3.3.2", "start temperature")
            .find_map(|f| match &f.value {
                BlankValue::Tolerance(t) => Some(t.nominal.si() - 273.15),
                _ => None,
            });
        let end = spec
            .values_of("12.11.3.3.2", "ramp end temperature")
            .find_map(|f| f.value.as_quantity())
            .map(|q| q.si() - 273.15);
        // The ramp's parameters are taken as stated even when 12.11.3.3.2 is not selected for a
        // test class (the examples state them under sensitivities without classing the ramp):
        // `--scene temperature` asks for this procedure by name.
        let rate = stated_anyway(spec, "12.11.3.3.2", "ramp rate");
        let dwell = stated_anyway(spec, "12.11.3.3.2", "stabilization time");
        if let (Some(start), Some(end), Some(rate), Some(dwell)) = (start, end, rate, dwell) {
            p.start_temperature_c = Some(start);
            p.legs = Some(vec![
                TemperatureLeg::Dwell { duration: dwell.si },
                TemperatureLeg::Ramp {
                    to_c: end,
                    rate: rate.si.abs(),
                },
            ]);
        }
        Ok(p)
    }

    /// The conditions of a static test at the stated latitude, run at the reference temperature
    /// (ΔT = 0; 25 °C where none is stated).
    pub fn conditions(&self) -> Conditions {
        let reference = self.reference_temperature_c.unwrap_or(25.0);
        Conditions {
            latitude: self.latitude.unwrap_or(0.0),
            reference_temperature_c: reference,
            temperature_c: reference,
            ..Conditions::default()
        }
    }

    /// The drift run's sample rate: 1 / 12.11.3.1 sample interval where stated.
    pub fn drift_sample_rate(spec: &Spec) -> Option<f64> {
        stated(spec, "12.11.3.1", "sample interval")
            .map(|s| 1.0 / s.si)
            .filter(|r| r.is_finite() && *r > 0.0)
    }
}
