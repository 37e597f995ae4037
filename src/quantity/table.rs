//! The closed table of unit atoms: every name a unit expression may use, its accepted spellings, its
//! SI factor and its dimension. Prefixed units are listed one by one (no general prefix rule), so "min"
//! is only the minute, "mm" only the millimetre, "ms" only the millisecond and "Mohm" only the megaohm.
//!
//! Sources of the factors: SI Brochure, 9th edition (BIPM 2019), tables 8 and 9 for the non-SI units
//! accepted with the SI (minute, hour, day, degree, litre, electronvolt, whose value 1.602176634e-19 J
//! is exact since 2019); NIST SP 811 (2008), appendix B, for gauss (1e-4 T), bar, standard atmosphere
//! (101325 Pa) and rad (0.01 Gy); the 3rd CGPM (1901) for standard gravity g_n = 9.80665 m/s^2; the
//! IAU Julian year (365.25 d) for year, and a twelfth of it for month.

use std::f64::consts::PI;

use super::dimension::Dimension as D;

/// How an atom behaves beyond its factor.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Kind {
    /// A plain multiple of SI.
    Linear,
    /// Degree Celsius: absolute (offset 273.15 K) when it is the whole unit, linear in a compound.
    Celsius,
    /// "g": standard gravity, or the gram where a mass is expected.
    GravityOrGram,
}

/// One unit atom.
#[derive(Debug)]
pub(crate) struct Atom {
    /// The canonical ASCII spelling.
    pub canonical: &'static str,
    /// Other accepted spellings (ASCII and Unicode).
    pub aliases: &'static [&'static str],
    /// The SI value of one unit (for Celsius, of one kelvin-sized degree).
    pub factor: f64,
    pub dimension: D,
    pub kind: Kind,
}

const fn atom(
    canonical: &'static str,
    aliases: &'static [&'static str],
    factor: f64,
    dimension: D,
) -> Atom {
    Atom {
        canonical,
        aliases,
        factor,
        dimension,
        kind: Kind::Linear,
    }
}

impl Atom {
    /// The typographic spelling: the first non-ASCII alias ("°", "µrad", "°C", "Ω"), else the
    /// canonical one.
    pub fn unicode(&self) -> &'static str {
        self.aliases
            .iter()
            .find(|a| !a.is_ascii())
            .copied()
            .unwrap_or(self.canonical)
    }
}

/// Standard gravity, 3rd CGPM (1901).
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Earth's nominal mean angular velocity, 7.292115e-5 rad/s (IERS Conventions 2010, Table 1.1; the
/// WGS 84 value is the same).
pub const EARTH_RATE: f64 = 7.292_115e-5;
/// One gram in kilograms.
pub(crate) const GRAM: f64 = 1e-3;
/// Offset of the Celsius scale: 0 degC = 273.15 K (SI Brochure, 9th edition, 2.3.1).
pub(crate) const CELSIUS_OFFSET: f64 = 273.15;

const DEGREE: f64 = PI / 180.0;
const JULIAN_YEAR: f64 = 365.25 * 86400.0;

/// The table. Order matters only for did-you-mean ties (earlier wins).
pub(crate) static ATOMS: &[Atom] = &[
    // dimensionless ratios
    atom("ppm", &[], 1e-6, D::DIMENSIONLESS),
    atom("%", &["percent"], 1e-2, D::DIMENSIONLESS),
    atom("ppb", &[], 1e-9, D::DIMENSIONLESS),
    // angle
    atom("rad", &["radian", "radians"], 1.0, D::ANGLE),
    atom("mrad", &[], 1e-3, D::ANGLE),
    atom("urad", &["µrad", "μrad"], 1e-6, D::ANGLE),
    atom("deg", &["°", "º", "degree", "degrees"], DEGREE, D::ANGLE),
    atom("arcmin", &["′", "'"], DEGREE / 60.0, D::ANGLE),
    atom("arcsec", &["″", "\"", "''", "”"], DEGREE / 3600.0, D::ANGLE),
    // time
    atom("s", &["sec", "secs", "second", "seconds"], 1.0, D::TIME),
    atom("ms", &["msec"], 1e-3, D::TIME),
    atom("us", &["µs", "μs", "usec"], 1e-6, D::TIME),
    atom("ns", &[], 1e-9, D::TIME),
    atom("min", &["mins", "minute", "minutes"], 60.0, D::TIME),
    atom("h", &["hr", "hrs", "hour", "hours"], 3600.0, D::TIME),
    atom("days", &["d", "day"], 86400.0, D::TIME),
    atom("months", &["month"], JULIAN_YEAR / 12.0, D::TIME),
    atom("years", &["year", "yr", "yrs"], JULIAN_YEAR, D::TIME),
    // frequency
    atom("Hz", &[], 1.0, D::FREQUENCY),
    atom("mHz", &[], 1e-3, D::FREQUENCY),
    atom("kHz", &[], 1e3, D::FREQUENCY),
    atom("MHz", &[], 1e6, D::FREQUENCY),
    // temperature
    atom("K", &["kelvin"], 1.0, D::TEMPERATURE),
    Atom {
        canonical: "degC",
        aliases: &["°C", "ºC", "℃"],
        factor: 1.0,
        dimension: D::TEMPERATURE,
        kind: Kind::Celsius,
    },
    // length, area, volume
    atom("m", &["metre", "meter", "metres", "meters"], 1.0, D::LENGTH),
    atom("km", &[], 1e3, D::LENGTH),
    atom("cm", &[], 1e-2, D::LENGTH),
    atom("mm", &[], 1e-3, D::LENGTH),
    atom("um", &["µm", "μm"], 1e-6, D::LENGTH),
    atom("nm", &[], 1e-9, D::LENGTH),
    atom("L", &["l", "litre", "liter"], 1e-3, D::VOLUME),
    atom("mL", &["ml"], 1e-6, D::VOLUME),
    // mass and acceleration
    atom("kg", &[], 1.0, D::MASS),
    Atom {
        canonical: "g",
        aliases: &[],
        factor: STANDARD_GRAVITY,
        dimension: D::ACCELERATION,
        kind: Kind::GravityOrGram,
    },
    // electricity
    atom("A", &[], 1.0, D::CURRENT),
    atom("mA", &[], 1e-3, D::CURRENT),
    atom("uA", &["µA", "μA"], 1e-6, D::CURRENT),
    atom("nA", &[], 1e-9, D::CURRENT),
    atom("V", &["volt", "volts"], 1.0, D::VOLTAGE),
    atom("kV", &[], 1e3, D::VOLTAGE),
    atom("mV", &[], 1e-3, D::VOLTAGE),
    atom("uV", &["µV", "μV"], 1e-6, D::VOLTAGE),
    atom("ohm", &["ohms", "Ω", "Ω"], 1.0, D::RESISTANCE),
    atom("kohm", &["kΩ", "kΩ"], 1e3, D::RESISTANCE),
    atom(
        "Mohm",
        &["MΩ", "MΩ", "megohm", "megohms"],
        1e6,
        D::RESISTANCE,
    ),
    // power and energy
    atom("W", &["watt", "watts"], 1.0, D::POWER),
    atom("kW", &[], 1e3, D::POWER),
    atom("mW", &[], 1e-3, D::POWER),
    atom("uW", &["µW", "μW"], 1e-6, D::POWER),
    atom("J", &[], 1.0, D::ENERGY),
    atom("eV", &[], 1.602176634e-19, D::ENERGY),
    atom("keV", &[], 1.602176634e-16, D::ENERGY),
    atom("MeV", &[], 1.602176634e-13, D::ENERGY),
    // pressure
    atom("Pa", &[], 1.0, D::PRESSURE),
    atom("hPa", &[], 1e2, D::PRESSURE),
    atom("kPa", &[], 1e3, D::PRESSURE),
    atom("MPa", &[], 1e6, D::PRESSURE),
    atom("bar", &[], 1e5, D::PRESSURE),
    atom("mbar", &[], 1e2, D::PRESSURE),
    atom("atm", &[], 101325.0, D::PRESSURE),
    // magnetic flux density
    atom("T", &["tesla"], 1.0, D::MAGNETIC_FLUX_DENSITY),
    atom("mT", &[], 1e-3, D::MAGNETIC_FLUX_DENSITY),
    atom("uT", &["µT", "μT"], 1e-6, D::MAGNETIC_FLUX_DENSITY),
    atom("nT", &[], 1e-9, D::MAGNETIC_FLUX_DENSITY),
    atom("G", &["gauss"], 1e-4, D::MAGNETIC_FLUX_DENSITY),
    // radiation: absorbed dose in silicon
    atom("Gy", &["gray"], 1.0, D::ABSORBED_DOSE),
    atom("rd(Si)", &["rad(Si)"], 1e-2, D::ABSORBED_DOSE),
    atom("krd(Si)", &["krad(Si)"], 10.0, D::ABSORBED_DOSE),
    // level
    atom("dB", &[], 1.0, D::LEVEL),
    // digital counts
    atom("LSB", &["LSBs", "lsb"], 1.0, D::COUNT),
    atom("pulse", &["pulses"], 1.0, D::COUNT),
    atom("count", &["counts"], 1.0, D::COUNT),
];

/// Words that are not units but are one short step from one, with the spelling meant ("C" alone is the
/// coulomb elsewhere; here it is almost always a degree Celsius missing its degree sign).
pub(crate) static HINTS: &[(&str, &str)] = &[("C", "degC"), ("degreesC", "degC"), ("degF", "degC")];

/// The index of the atom spelled `s` (canonical or alias), exactly.
pub(crate) fn lookup(s: &str) -> Option<usize> {
    ATOMS
        .iter()
        .position(|a| a.canonical == s || a.aliases.contains(&s))
}

/// Every accepted spelling with the canonical spelling it stands for, in table order.
pub(crate) fn spellings() -> impl Iterator<Item = (&'static str, &'static str)> + Clone {
    ATOMS.iter().flat_map(|a| {
        std::iter::once((a.canonical, a.canonical))
            .chain(a.aliases.iter().map(|s| (*s, a.canonical)))
    })
}

/// Whether an atom that ends a word may be followed by "(Si)" (the dose units are spelled with it).
pub(crate) fn takes_material_suffix(word: &str) -> bool {
    matches!(word, "rd" | "rad" | "krd" | "krad")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_spelling_is_unique() {
        let all: Vec<&str> = spellings().map(|(s, _)| s).collect();
        for (i, s) in all.iter().enumerate() {
            assert!(!all[i + 1..].contains(s), "{s} is spelled twice");
        }
    }
}
