//! Physical dimensions as exponent vectors over a fixed set of base dimensions.
//!
//! Exponents are stored in half-units so that the noise coefficients of IEEE 1431-2004 5.3.3.2
//! (angle random walk in °/√h, rate random walk in (°/h)/√h) and noise densities per √Hz are exact.

use std::fmt;

/// Number of base dimensions.
const BASES: usize = 8;

/// Names of the base dimensions, in storage order, as used in a dimension formula.
const BASE_NAMES: [&str; BASES] = [
    "length",
    "mass",
    "time",
    "current",
    "temperature",
    "angle",
    "count",
    "level",
];

/// Order in which base dimensions appear in a formula: angle first, as gyro units read ("angle·time^-1").
const FORMULA_ORDER: [usize; BASES] = [5, 0, 1, 2, 3, 4, 6, 7];

/// A physical dimension: exponents of the base dimensions length (m), mass (kg), time (s), current (A),
/// temperature (K), angle (rad), count (LSB, pulse) and level (dB), in half-units.
///
/// Angle is a base dimension of its own so that an angular rate (deg/s) is never taken for a frequency
/// (Hz); count is one so that a digital scale factor ((deg/h)/LSB) is not an angular rate; level is one so
/// that a logarithmic quantity in dB is never mixed with a ratio in ppm or %.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Dimension {
    halves: [i8; BASES],
}

/// A dimension from whole exponents of length, mass, time, current, temperature, angle and count.
const fn whole(l: i8, m: i8, t: i8, i: i8, k: i8, a: i8, n: i8) -> Dimension {
    Dimension {
        halves: [2 * l, 2 * m, 2 * t, 2 * i, 2 * k, 2 * a, 2 * n, 0],
    }
}

/// A dimension from half-unit exponents of angle and time (the noise coefficients).
const fn angle_time_halves(a: i8, t: i8) -> Dimension {
    Dimension {
        halves: [0, 0, t, 0, 0, a, 0, 0],
    }
}

impl Dimension {
    /// A pure number: ratio, ppm, %.
    pub const DIMENSIONLESS: Dimension = whole(0, 0, 0, 0, 0, 0, 0);
    /// Angle (rad, deg, arcsec).
    pub const ANGLE: Dimension = whole(0, 0, 0, 0, 0, 1, 0);
    /// Angular rate (deg/s, deg/h, rad/s).
    pub const ANGULAR_RATE: Dimension = whole(0, 0, -1, 0, 0, 1, 0);
    /// Angular acceleration (rad/s^2); also the dimension of a drift trend in (deg/h)/h.
    pub const ANGULAR_ACCELERATION: Dimension = whole(0, 0, -2, 0, 0, 1, 0);
    /// Angle random walk coefficient N of 5.3.3.2 a) (deg/sqrt(h)); also a rate noise density
    /// ((deg/h)/sqrt(Hz)).
    pub const ANGLE_RANDOM_WALK: Dimension = angle_time_halves(2, -1);
    /// Rate random walk coefficient K of 5.3.3.2 c) ((deg/h)/sqrt(h)).
    pub const RATE_RANDOM_WALK: Dimension = angle_time_halves(2, -3);
    /// Time (s, min, h, days, years).
    pub const TIME: Dimension = whole(0, 0, 1, 0, 0, 0, 0);
    /// Frequency (Hz).
    pub const FREQUENCY: Dimension = whole(0, 0, -1, 0, 0, 0, 0);
    /// Thermodynamic temperature or temperature difference (K, degC).
    pub const TEMPERATURE: Dimension = whole(0, 0, 0, 0, 1, 0, 0);
    /// Length (m, mm, um).
    pub const LENGTH: Dimension = whole(1, 0, 0, 0, 0, 0, 0);
    /// Area (m^2).
    pub const AREA: Dimension = whole(2, 0, 0, 0, 0, 0, 0);
    /// Volume (m^3, L).
    pub const VOLUME: Dimension = whole(3, 0, 0, 0, 0, 0, 0);
    /// Mass (kg, g where a mass is expected).
    pub const MASS: Dimension = whole(0, 1, 0, 0, 0, 0, 0);
    /// Velocity (m/s).
    pub const VELOCITY: Dimension = whole(1, 0, -1, 0, 0, 0, 0);
    /// Acceleration (m/s^2, g).
    pub const ACCELERATION: Dimension = whole(1, 0, -2, 0, 0, 0, 0);
    /// Electric current (A).
    pub const CURRENT: Dimension = whole(0, 0, 0, 1, 0, 0, 0);
    /// Voltage (V).
    pub const VOLTAGE: Dimension = whole(2, 1, -3, -1, 0, 0, 0);
    /// Electric resistance (ohm).
    pub const RESISTANCE: Dimension = whole(2, 1, -3, -2, 0, 0, 0);
    /// Power (W).
    pub const POWER: Dimension = whole(2, 1, -3, 0, 0, 0, 0);
    /// Energy (J, eV).
    pub const ENERGY: Dimension = whole(2, 1, -2, 0, 0, 0, 0);
    /// Pressure (Pa).
    pub const PRESSURE: Dimension = whole(-1, 1, -2, 0, 0, 0, 0);
    /// Irradiance (W/m^2), as in the solar radiation environment.
    pub const IRRADIANCE: Dimension = whole(0, 1, -3, 0, 0, 0, 0);
    /// Density (kg/m^3).
    pub const DENSITY: Dimension = whole(-3, 1, 0, 0, 0, 0, 0);
    /// Volume flow, the dimension of a leak rate (cm^3/s).
    pub const VOLUME_FLOW: Dimension = whole(3, 0, -1, 0, 0, 0, 0);
    /// Absorbed radiation dose (J/kg, Gy, rd(Si)).
    pub const ABSORBED_DOSE: Dimension = whole(2, 0, -2, 0, 0, 0, 0);
    /// Absorbed dose rate ((J/kg)/s, rd(Si)/s).
    pub const DOSE_RATE: Dimension = whole(2, 0, -3, 0, 0, 0, 0);
    /// Particle fluence (1/cm^2).
    pub const FLUENCE: Dimension = whole(-2, 0, 0, 0, 0, 0, 0);
    /// Magnetic flux density (T, mT, G).
    pub const MAGNETIC_FLUX_DENSITY: Dimension = whole(0, 1, -2, -1, 0, 0, 0);
    /// Temperature gradient (degC/m), the input of the drift sensitivity of 5.3.3.1.2 c).
    pub const TEMPERATURE_GRADIENT: Dimension = whole(-1, 0, 0, 0, 1, 0, 0);
    /// Rate of temperature change (degC/s), the input of the drift sensitivity of 5.3.3.1.2 d).
    pub const TEMPERATURE_RATE: Dimension = whole(0, 0, -1, 0, 1, 0, 0);
    /// Acceleration power spectral density ((m/s^2)^2/Hz, g^2/Hz), the random vibration input of
    /// 5.3.3.1.2 f) to k). Dimensionally equal to an absorbed dose rate.
    pub const ACCELERATION_SPECTRAL_DENSITY: Dimension = whole(2, 0, -3, 0, 0, 0, 0);
    /// Acceleration noise density ((m/s^2)/sqrt(Hz)), the broadband input of 5.3.3.1.2 l).
    pub const ACCELERATION_NOISE_DENSITY: Dimension = Dimension {
        halves: [2, 0, -3, 0, 0, 0, 0, 0],
    };
    /// A digital count (LSB, pulse).
    pub const COUNT: Dimension = whole(0, 0, 0, 0, 0, 0, 1);
    /// A logarithmic level (dB).
    pub const LEVEL: Dimension = Dimension {
        halves: [0, 0, 0, 0, 0, 0, 0, 2],
    };

    /// The dimensions that have a name of their own, for messages.
    const NAMED: [(Dimension, &'static str); 33] = [
        (Self::DIMENSIONLESS, "dimensionless"),
        (Self::ANGLE, "angle"),
        (Self::ANGULAR_RATE, "angular rate"),
        (Self::ANGULAR_ACCELERATION, "angular acceleration"),
        (Self::TIME, "time"),
        (Self::FREQUENCY, "frequency"),
        (Self::TEMPERATURE, "temperature"),
        (Self::LENGTH, "length"),
        (Self::AREA, "area"),
        (Self::VOLUME, "volume"),
        (Self::MASS, "mass"),
        (Self::VELOCITY, "velocity"),
        (Self::ACCELERATION, "acceleration"),
        (Self::CURRENT, "electric current"),
        (Self::VOLTAGE, "voltage"),
        (Self::RESISTANCE, "resistance"),
        (Self::POWER, "power"),
        (Self::ENERGY, "energy"),
        (Self::PRESSURE, "pressure"),
        (Self::IRRADIANCE, "irradiance"),
        (Self::DENSITY, "density"),
        (Self::VOLUME_FLOW, "volume flow (leak rate)"),
        (Self::ABSORBED_DOSE, "absorbed dose"),
        (
            Self::DOSE_RATE,
            "absorbed dose rate or acceleration spectral density",
        ),
        (Self::FLUENCE, "fluence"),
        (Self::MAGNETIC_FLUX_DENSITY, "magnetic flux density"),
        (Self::COUNT, "count"),
        (Self::LEVEL, "level (dB)"),
        (Self::TEMPERATURE_GRADIENT, "temperature gradient"),
        (Self::TEMPERATURE_RATE, "temperature rate"),
        (
            Self::ACCELERATION_NOISE_DENSITY,
            "acceleration noise density",
        ),
        (Self::ANGLE_RANDOM_WALK, "angle·time^-1/2"),
        (Self::RATE_RANDOM_WALK, "angle·time^-3/2"),
    ];

    /// The dimension's name ("angular rate"); else a quotient of two named dimensions ("angular rate
    /// per voltage" for a scale factor in (deg/s)/V, "inverse temperature" for ppm/degC); else its
    /// formula over the base dimensions ("angle·length^-2·time^2").
    pub fn name(&self) -> String {
        if let Some(name) = Self::named(*self) {
            return name.to_string();
        }
        for (numerator, n) in QUOTIENT_NUMERATORS {
            let Some(denominator) = numerator.checked_div(*self) else {
                continue;
            };
            if let Some((_, d)) = QUOTIENT_DENOMINATORS
                .iter()
                .find(|(d, _)| *d == denominator)
            {
                return if n.is_empty() {
                    format!("inverse {d}")
                } else {
                    format!("{n} per {d}")
                };
            }
        }
        self.formula()
    }

    fn named(d: Dimension) -> Option<&'static str> {
        Self::NAMED
            .iter()
            .find(|(n, _)| *n == d)
            .map(|(_, name)| *name)
    }

    /// The dimension as a product of base dimensions with exponents: "angle·time^-1/2".
    pub fn formula(&self) -> String {
        let parts: Vec<String> = FORMULA_ORDER
            .iter()
            .filter(|&&i| self.halves[i] != 0)
            .map(|&i| format!("{}{}", BASE_NAMES[i], exponent_suffix(self.halves[i])))
            .collect();
        if parts.is_empty() {
            "dimensionless".to_string()
        } else {
            parts.join("·")
        }
    }

    /// The product of two dimensions, or `None` when an exponent leaves the representable range.
    pub fn checked_mul(self, other: Dimension) -> Option<Dimension> {
        self.combine(other, 1)
    }

    /// The quotient of two dimensions, or `None` when an exponent leaves the representable range.
    pub fn checked_div(self, other: Dimension) -> Option<Dimension> {
        self.combine(other, -1)
    }

    /// This dimension raised to `halves / 2`, or `None` when a result is not a whole number of
    /// half-units (a quarter power) or leaves the representable range.
    pub fn checked_pow_halves(self, halves: i32) -> Option<Dimension> {
        let mut out = [0i8; BASES];
        for (o, &h) in out.iter_mut().zip(self.halves.iter()) {
            let doubled = i32::from(h) * halves;
            if doubled % 2 != 0 {
                return None;
            }
            *o = i8::try_from(doubled / 2).ok()?;
        }
        Some(Dimension { halves: out })
    }

    fn combine(self, other: Dimension, sign: i8) -> Option<Dimension> {
        let mut out = [0i8; BASES];
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.halves[i].checked_add(other.halves[i].checked_mul(sign)?)?;
        }
        Some(Dimension { halves: out })
    }
}

/// Numerators of the sensitivities and scale factors the standard names, in order of preference (a gyro
/// output is first an angular rate); the empty name is a pure number ("inverse temperature").
const QUOTIENT_NUMERATORS: [(Dimension, &str); 7] = [
    (Dimension::ANGULAR_RATE, "angular rate"),
    (Dimension::ANGLE, "angle"),
    (Dimension::ANGLE_RANDOM_WALK, "angle random walk"),
    (Dimension::DIMENSIONLESS, ""),
    (Dimension::COUNT, "count"),
    (Dimension::VOLTAGE, "voltage"),
    (Dimension::FREQUENCY, "frequency"),
];

/// Denominators of those quotients: the inputs a gyro is sensitive to, and its output quantities.
const QUOTIENT_DENOMINATORS: [(Dimension, &str); 16] = [
    (Dimension::VOLTAGE, "voltage"),
    (Dimension::FREQUENCY, "frequency"),
    (Dimension::COUNT, "count"),
    (Dimension::TEMPERATURE, "temperature"),
    (Dimension::TEMPERATURE_GRADIENT, "temperature gradient"),
    (Dimension::TEMPERATURE_RATE, "temperature rate"),
    (Dimension::ACCELERATION, "acceleration"),
    (
        Dimension::ACCELERATION_SPECTRAL_DENSITY,
        "acceleration spectral density",
    ),
    (
        Dimension::ACCELERATION_NOISE_DENSITY,
        "acceleration noise density",
    ),
    (Dimension::ANGULAR_RATE, "angular rate"),
    (Dimension::ANGLE, "angle"),
    (Dimension::TIME, "time"),
    (Dimension::LENGTH, "length"),
    (Dimension::CURRENT, "electric current"),
    (Dimension::MAGNETIC_FLUX_DENSITY, "magnetic flux density"),
    (Dimension::PRESSURE, "pressure"),
];

/// "^-1/2", "^2", "" for an exponent given in half-units.
fn exponent_suffix(halves: i8) -> String {
    match halves {
        2 => String::new(),
        h if h % 2 == 0 => format!("^{}", h / 2),
        h => format!("^{h}/2"),
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}
