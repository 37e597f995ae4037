//! Scenes: the stimulus of one Part II data-producing test, as segments of table motion, mounting
//! and temperature, from which the true input (rates on IRA, XRA, YRA, acceleration, temperature)
//! follows by kinematics on a rotating earth.
//!
//! Frames: the local level frame is east, north, up (ENU). A segment mounts the gyro on a table: the
//! gyro's IRA, XRA, YRA are fixed unit vectors in the table frame, the table turns by ψ(t) about its
//! own z axis, and the table base is fixed in ENU. The gyro reference axes are right-handed with
//! XRA × YRA = IRA. The input rate on an axis u is `(ΩE + table rate·z_table)·u` with
//! ΩE = Ωe·(0, cos φ, sin φ) in ENU at latitude φ; the acceleration is the specific force of gravity
//! at rest, `g·up`, resolved on the axes (the reaction to gravity, +g along an upward axis).

use super::SimError;

pub use crate::quantity::{EARTH_RATE, STANDARD_GRAVITY};

type Vector = [f64; 3];

const EAST: Vector = [1.0, 0.0, 0.0];
const NORTH: Vector = [0.0, 1.0, 0.0];
const UP: Vector = [0.0, 0.0, 1.0];

fn neg(v: Vector) -> Vector {
    [-v[0], -v[1], -v[2]]
}

fn dot(a: Vector, b: Vector) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The site and the standard test conditions of 11.1 that a scene needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Conditions {
    /// Latitude φ (rad).
    pub latitude: f64,
    /// Local gravity (m/s²).
    pub gravity: f64,
    /// The temperature at which ΔT = 0: the nominal (calibration) temperature (°C).
    pub reference_temperature_c: f64,
    /// The test temperature, where the scene does not change it (°C).
    pub temperature_c: f64,
}

impl Default for Conditions {
    fn default() -> Conditions {
        Conditions {
            latitude: 0.0,
            gravity: STANDARD_GRAVITY,
            reference_temperature_c: 25.0,
            temperature_c: 25.0,
        }
    }
}

/// 12.11.3.1: the mounting of a static gyro, "[IRA, XRA, YRA] is [vertical, horizontal, polar]".
/// The name gives the axis that points as stated; the other two complete a right-handed set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// IRA up, XRA east, YRA north.
    IraUp,
    /// IRA down, XRA east, YRA south.
    IraDown,
    /// IRA north (horizontal), XRA up, YRA east.
    IraNorth,
    /// IRA south, XRA up, YRA west.
    IraSouth,
    /// IRA east, XRA north, YRA up.
    IraEast,
    /// IRA west, XRA north, YRA down.
    IraWest,
    /// IRA parallel to the earth's axis (elevated by the latitude towards north), XRA east.
    IraPolar,
    /// XRA up, YRA north, IRA west.
    XraUp,
    /// YRA up, XRA north, IRA east.
    YraUp,
}

impl Orientation {
    /// Parses `ira-up`, `ira-down`, `ira-north`, `ira-south`, `ira-east`, `ira-west`, `ira-polar`,
    /// `xra-up`, `yra-up` (also `vertical` for ira-up, `horizontal` for ira-north, `polar`).
    pub fn parse(s: &str) -> Result<Orientation, SimError> {
        Ok(match s {
            "ira-up" | "vertical" => Orientation::IraUp,
            "ira-down" => Orientation::IraDown,
            "ira-north" | "horizontal" => Orientation::IraNorth,
            "ira-south" => Orientation::IraSouth,
            "ira-east" => Orientation::IraEast,
            "ira-west" => Orientation::IraWest,
            "ira-polar" | "polar" => Orientation::IraPolar,
            "xra-up" => Orientation::XraUp,
            "yra-up" => Orientation::YraUp,
            _ => {
                return Err(SimError::UnknownOrientation {
                    found: s.to_string(),
                });
            }
        })
    }

    /// IRA, XRA, YRA as unit vectors in ENU.
    pub fn axes(self, latitude: f64) -> [Vector; 3] {
        let (s, c) = latitude.sin_cos();
        match self {
            Orientation::IraUp => [UP, EAST, NORTH],
            Orientation::IraDown => [neg(UP), EAST, neg(NORTH)],
            Orientation::IraNorth => [NORTH, UP, EAST],
            Orientation::IraSouth => [neg(NORTH), UP, neg(EAST)],
            Orientation::IraEast => [EAST, NORTH, UP],
            Orientation::IraWest => [neg(EAST), NORTH, neg(UP)],
            Orientation::IraPolar => [[0.0, c, s], EAST, [0.0, s, -c]],
            Orientation::XraUp => [neg(EAST), UP, NORTH],
            Orientation::YraUp => [EAST, NORTH, UP],
        }
    }
}

/// How the table turns during a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TableMotion {
    /// At rest.
    Still,
    /// A constant rate (rad/s, signed about the table axis).
    Rate(f64),
    /// A sinusoidal rate `amplitude·sin(2π·frequency·t)` (rad/s, Hz), 12.15.
    Sinusoid { amplitude: f64, frequency: f64 },
}

/// The temperature during a segment: `start_c + rate·t`, held at `end_c` once reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TemperatureCourse {
    /// Temperature at the start of the segment (°C).
    pub start_c: f64,
    /// Rate of change (°C/s).
    pub rate: f64,
}

/// One stretch of a scene with a single mounting, table motion and temperature course.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// Duration (s).
    pub duration: f64,
    /// IRA, XRA, YRA as unit vectors in the table frame (table axis = z).
    pub mount: [Vector; 3],
    /// The table frame's x, y, z axes in ENU (the table base; z is the table rotation axis).
    pub table: [Vector; 3],
    /// The table's motion.
    pub motion: TableMotion,
    /// The temperature course.
    pub temperature: TemperatureCourse,
    /// The misalignment test's fixture position (0 or 90 °), where the scene has one.
    pub position: Option<u16>,
}

/// The true stimulus at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stimulus {
    /// ωIRA, ωXRA, ωYRA (rad/s).
    pub omega: Vector,
    /// Specific force along IRA, XRA, YRA (m/s²).
    pub acceleration: Vector,
    /// The table rate about its axis (rad/s).
    pub table_rate: f64,
    /// Temperature (°C).
    pub temperature_c: f64,
    /// Time rate of change of temperature (°C/s = K/s).
    pub temperature_rate: f64,
}

impl Segment {
    /// True when the stimulus does not change within the segment.
    pub fn is_constant(&self) -> bool {
        self.motion == TableMotion::Still && self.temperature.rate == 0.0
    }

    /// The direction of the table rate, where the table turns at a constant rate.
    pub fn direction(&self) -> Option<char> {
        match self.motion {
            TableMotion::Rate(r) if r > 0.0 => Some('+'),
            TableMotion::Rate(r) if r < 0.0 => Some('-'),
            _ => None,
        }
    }

    /// The stimulus at time `t` (s) from the start of the segment.
    pub fn stimulus(&self, t: f64, conditions: &Conditions) -> Stimulus {
        let (psi, table_rate) = match self.motion {
            TableMotion::Still => (0.0, 0.0),
            TableMotion::Rate(r) => (r * t, r),
            TableMotion::Sinusoid {
                amplitude,
                frequency,
            } => {
                let w = std::f64::consts::TAU * frequency;
                (
                    amplitude / w * (1.0 - (w * t).cos()),
                    amplitude * (w * t).sin(),
                )
            }
        };
        let (s, c) = psi.sin_cos();
        let (sl, cl) = conditions.latitude.sin_cos();
        let earth = [0.0, EARTH_RATE * cl, EARTH_RATE * sl];
        let gravity = [0.0, 0.0, conditions.gravity];
        let mut omega = [0.0; 3];
        let mut acceleration = [0.0; 3];
        for (i, m) in self.mount.iter().enumerate() {
            // The axis turned by ψ about the table z axis, then expressed in ENU.
            let turned = [c * m[0] - s * m[1], s * m[0] + c * m[1], m[2]];
            let enu = [
                self.table[0][0] * turned[0]
                    + self.table[1][0] * turned[1]
                    + self.table[2][0] * turned[2],
                self.table[0][1] * turned[0]
                    + self.table[1][1] * turned[1]
                    + self.table[2][1] * turned[2],
                self.table[0][2] * turned[0]
                    + self.table[1][2] * turned[1]
                    + self.table[2][2] * turned[2],
            ];
            omega[i] = dot(earth, enu) + table_rate * m[2];
            acceleration[i] = dot(gravity, enu);
        }
        let temperature_c = self.temperature.start_c + self.temperature.rate * t;
        Stimulus {
            omega,
            acceleration,
            table_rate,
            temperature_c,
            temperature_rate: self.temperature.rate,
        }
    }
}

/// The table base frame of a table whose axis is tilted from vertical by `tilt` (rad) towards north
/// (about the east axis): x east, y and z turned.
fn tilted_table(tilt: f64) -> [Vector; 3] {
    let (s, c) = tilt.sin_cos();
    [EAST, [0.0, c, -s], [0.0, s, c]]
}

/// The table frame coinciding with ENU.
const LEVEL_TABLE: [Vector; 3] = [EAST, NORTH, UP];

/// IRA along the table axis (12.9.3.1, 12.5.3, 12.15.3), XRA along table x.
const IRA_ON_TABLE_AXIS: [Vector; 3] = [UP, EAST, NORTH];

fn constant(start_c: f64) -> TemperatureCourse {
    TemperatureCourse { start_c, rate: 0.0 }
}

/// One step of a temperature profile (12.11.3.3.1, 12.11.3.3.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TemperatureLeg {
    /// Hold the current temperature for a duration (s).
    Dwell { duration: f64 },
    /// Ramp to a temperature (°C) at a rate (°C/s, magnitude).
    Ramp { to_c: f64, rate: f64 },
    /// Step to a temperature (°C) and hold it for a duration (s).
    Step { to_c: f64, duration: f64 },
}

/// One line of the 12.9.3.1 tabulation: a signed input rate (the sign is the direction, rad/s),
/// measured `measurements` times in a row, each over `revolutions` table turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateRun {
    /// The table rate (rad/s, signed).
    pub rate: f64,
    /// Table revolutions per measurement.
    pub revolutions: f64,
    /// Measurements at the rate.
    pub measurements: u32,
}

impl RateRun {
    /// The duration of one measurement (s).
    pub fn measurement_duration(&self) -> f64 {
        self.revolutions * std::f64::consts::TAU / self.rate.abs()
    }
}

/// The stimulus of one Part II test.
#[derive(Clone, Debug, PartialEq)]
pub enum Scene {
    /// 12.11.3.1: a static drift run.
    Drift {
        orientation: Orientation,
        duration: f64,
    },
    /// 12.9.3.1 (with 12.9.3.2.1 temperature and 12.9.3.2.2 table tilt): the scale factor series
    /// as one continuous record on a rate table with the IRA along the table axis: zero-rate runs of
    /// `zero_rate_duration` first, then each line of the tabulation in order, one segment per
    /// measurement. One record means one random drift process throughout, so drift is correlated
    /// between the runs as it is on a real table (12.9.4.2.2 subtracts runs from one another).
    ScaleFactor {
        runs: Vec<RateRun>,
        zero_rate_runs: u32,
        zero_rate_duration: f64,
        tilt: f64,
    },
    /// 12.11.3.3: temperature steps and ramps with a static mounting, starting at the conditions'
    /// test temperature.
    Temperature {
        orientation: Orientation,
        legs: Vec<TemperatureLeg>,
    },
    /// 12.9.3.2.2 / 12.11.3.3.3: static positions with the IRA tilted from vertical by each angle
    /// (rad, towards north), each held for `dwell` (s).
    Tilt { tilts: Vec<f64>, dwell: f64 },
    /// 12.12.3.1: IRA perpendicular to a vertical table axis; position 0 has XRA along the positive
    /// table axis, position 90 YRA; at each, `table_rate` positive then negative for `revolutions`.
    Misalignment { table_rate: f64, revolutions: f64 },
    /// 12.5.3: IRA along the table axis at `table_rate`, power applied at t = 0, recorded for `duration`.
    TurnOn { table_rate: f64, duration: f64 },
    /// 12.15.3: IRA along the table axis, the table oscillated at each frequency (Hz) with rate
    /// amplitude `amplitude` (rad/s) for `cycles` periods.
    TransferFunction {
        amplitude: f64,
        frequencies: Vec<f64>,
        cycles: f64,
    },
}

fn require(ok: bool, what: &'static str) -> Result<(), SimError> {
    if ok {
        Ok(())
    } else {
        Err(SimError::Invalid { what })
    }
}

fn positive(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

impl Scene {
    /// The name of the scene as `--scene` spells it.
    pub fn name(&self) -> &'static str {
        match self {
            Scene::Drift { .. } => "drift",
            Scene::ScaleFactor { .. } => "scale-factor",
            Scene::Temperature { .. } => "temperature",
            Scene::Tilt { .. } => "tilt",
            Scene::Misalignment { .. } => "misalignment",
            Scene::TurnOn { .. } => "turn-on",
            Scene::TransferFunction { .. } => "transfer-function",
        }
    }

    /// The scene's segments.
    pub fn segments(&self, conditions: &Conditions) -> Result<Vec<Segment>, SimError> {
        let t0 = conditions.temperature_c;
        let fixed = |mount: [Vector; 3], table: [Vector; 3], motion, duration, position| Segment {
            duration,
            mount,
            table,
            motion,
            temperature: constant(t0),
            position,
        };
        let turn = |rate: f64, revolutions: f64| revolutions * std::f64::consts::TAU / rate.abs();
        Ok(match self {
            Scene::Drift {
                orientation,
                duration,
            } => {
                require(
                    positive(*duration),
                    "the drift run duration must be positive",
                )?;
                vec![fixed(
                    orientation.axes(conditions.latitude),
                    LEVEL_TABLE,
                    TableMotion::Still,
                    *duration,
                    None,
                )]
            }
            Scene::ScaleFactor {
                runs,
                zero_rate_runs,
                zero_rate_duration,
                tilt,
            } => {
                require(
                    !runs.is_empty(),
                    "a scale factor series needs at least one rate",
                )?;
                require(
                    runs.iter().all(|r| r.rate.is_finite() && r.rate != 0.0),
                    "scale factor rates must be finite and non-zero (zero-rate runs are given separately)",
                )?;
                require(
                    runs.iter().all(|r| positive(r.revolutions)),
                    "the number of revolutions must be positive",
                )?;
                require(
                    runs.iter().all(|r| r.measurements > 0),
                    "at least one measurement per rate is needed",
                )?;
                require(
                    *zero_rate_runs == 0 || positive(*zero_rate_duration),
                    "the zero-rate run duration must be positive",
                )?;
                require(tilt.is_finite(), "the table tilt must be finite")?;
                let table = tilted_table(*tilt);
                let mut segments: Vec<Segment> = (0..*zero_rate_runs)
                    .map(|_| {
                        fixed(
                            IRA_ON_TABLE_AXIS,
                            table,
                            TableMotion::Still,
                            *zero_rate_duration,
                            None,
                        )
                    })
                    .collect();
                for run in runs {
                    for _ in 0..run.measurements {
                        segments.push(fixed(
                            IRA_ON_TABLE_AXIS,
                            table,
                            TableMotion::Rate(run.rate),
                            run.measurement_duration(),
                            None,
                        ));
                    }
                }
                segments
            }
            Scene::Temperature { orientation, legs } => {
                require(
                    !legs.is_empty(),
                    "a temperature profile needs at least one leg",
                )?;
                let axes = orientation.axes(conditions.latitude);
                let mut temp = t0;
                let mut segments = Vec::new();
                for leg in legs {
                    match *leg {
                        TemperatureLeg::Dwell { duration } => {
                            require(positive(duration), "a dwell must be positive")?;
                            segments.push(Segment {
                                temperature: constant(temp),
                                ..fixed(axes, LEVEL_TABLE, TableMotion::Still, duration, None)
                            });
                        }
                        TemperatureLeg::Step { to_c, duration } => {
                            require(to_c.is_finite(), "a temperature step must be finite")?;
                            require(positive(duration), "a step's dwell must be positive")?;
                            temp = to_c;
                            segments.push(Segment {
                                temperature: constant(temp),
                                ..fixed(axes, LEVEL_TABLE, TableMotion::Still, duration, None)
                            });
                        }
                        TemperatureLeg::Ramp { to_c, rate } => {
                            require(
                                to_c.is_finite() && to_c != temp,
                                "a ramp must change the temperature",
                            )?;
                            require(positive(rate), "a ramp rate must be positive")?;
                            let signed = if to_c > temp { rate } else { -rate };
                            segments.push(Segment {
                                temperature: TemperatureCourse {
                                    start_c: temp,
                                    rate: signed,
                                },
                                ..fixed(
                                    axes,
                                    LEVEL_TABLE,
                                    TableMotion::Still,
                                    (to_c - temp).abs() / rate,
                                    None,
                                )
                            });
                            temp = to_c;
                        }
                    }
                }
                segments
            }
            Scene::Tilt { tilts, dwell } => {
                require(!tilts.is_empty(), "a tilt test needs at least one position")?;
                require(tilts.iter().all(|t| t.is_finite()), "tilts must be finite")?;
                require(positive(*dwell), "the dwell at each tilt must be positive")?;
                tilts
                    .iter()
                    .map(|&t| {
                        fixed(
                            IRA_ON_TABLE_AXIS,
                            tilted_table(t),
                            TableMotion::Still,
                            *dwell,
                            None,
                        )
                    })
                    .collect()
            }
            Scene::Misalignment {
                table_rate,
                revolutions,
            } => {
                require(
                    positive(*table_rate),
                    "the misalignment table rate must be positive",
                )?;
                require(
                    positive(*revolutions),
                    "the number of revolutions must be positive",
                )?;
                // Position 0: IRA = x, XRA = z (table axis), YRA = −y; position 90: IRA = x,
                // XRA = y, YRA = z. Both satisfy XRA × YRA = IRA.
                let positions: [(u16, [Vector; 3]); 2] =
                    [(0, [EAST, UP, neg(NORTH)]), (90, [EAST, NORTH, UP])];
                let mut segments = Vec::new();
                for (position, mount) in positions {
                    for rate in [*table_rate, -*table_rate] {
                        segments.push(fixed(
                            mount,
                            LEVEL_TABLE,
                            TableMotion::Rate(rate),
                            turn(rate, *revolutions),
                            Some(position),
                        ));
                    }
                }
                segments
            }
            Scene::TurnOn {
                table_rate,
                duration,
            } => {
                require(
                    table_rate.is_finite(),
                    "the turn-on table rate must be finite",
                )?;
                require(
                    positive(*duration),
                    "the turn-on record duration must be positive",
                )?;
                let motion = if *table_rate == 0.0 {
                    TableMotion::Still
                } else {
                    TableMotion::Rate(*table_rate)
                };
                vec![fixed(
                    IRA_ON_TABLE_AXIS,
                    LEVEL_TABLE,
                    motion,
                    *duration,
                    None,
                )]
            }
            Scene::TransferFunction {
                amplitude,
                frequencies,
                cycles,
            } => {
                require(
                    positive(*amplitude),
                    "the oscillation amplitude must be positive",
                )?;
                require(
                    !frequencies.is_empty(),
                    "a transfer function test needs at least one frequency",
                )?;
                require(
                    frequencies.iter().all(|f| positive(*f)),
                    "frequencies must be positive",
                )?;
                require(positive(*cycles), "the number of cycles must be positive")?;
                frequencies
                    .iter()
                    .map(|&f| {
                        fixed(
                            IRA_ON_TABLE_AXIS,
                            LEVEL_TABLE,
                            TableMotion::Sinusoid {
                                amplitude: *amplitude,
                                frequency: f,
                            },
                            cycles / f,
                            None,
                        )
                    })
                    .collect()
            }
        })
    }
}
