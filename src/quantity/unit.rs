//! A unit: its canonical ASCII spelling, its SI factor (and offset for an absolute temperature in degC)
//! and its dimension.

use std::fmt;
use std::str::FromStr;

use super::dimension::Dimension;
use super::error::UnitError;
use super::table::CELSIUS_OFFSET;
use super::{eval, expr, print};

/// A unit, as the writer wrote it (canonical spelling) with what is needed to compute in SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    canonical: String,
    unicode: String,
    factor: f64,
    offset: f64,
    dimension: Dimension,
}

impl Unit {
    /// Parses any accepted spelling, ASCII or Unicode ("deg/s", "°/√h", "(deg/h)/((m/s^2)^2/Hz)").
    /// "g" is standard gravity here; see [`Unit::parse_for`].
    pub fn parse(s: &str) -> Result<Unit, UnitError> {
        let node = expr::parse(s)?;
        Self::from_node(&node, s, false)
    }

    /// Like [`Unit::parse`], but resolves spellings whose meaning depends on the dimension expected
    /// ("g" is standard gravity for an acceleration, the gram for a mass), and fails with
    /// [`UnitError::WrongDimension`] when the unit is not of the expected dimension.
    pub fn parse_for(s: &str, expected: Dimension) -> Result<Unit, UnitError> {
        let node = expr::parse(s)?;
        let unit = Self::from_node(&node, s, false)?;
        if unit.dimension == expected {
            return Ok(unit);
        }
        if eval::uses_g(&node)
            && let Ok(gram) = Self::from_node(&node, s, true)
            && gram.dimension == expected
        {
            return Ok(gram);
        }
        Err(UnitError::WrongDimension {
            found: unit.canonical,
            found_dimension: unit.dimension,
            expected,
        })
    }

    fn from_node(node: &expr::Node, text: &str, gram: bool) -> Result<Unit, UnitError> {
        let (factor, dimension) = eval::evaluate(node, text, gram)?;
        Ok(Unit {
            canonical: print::canonical(node),
            unicode: print::unicode(node),
            factor,
            offset: if eval::is_celsius_alone(node) {
                CELSIUS_OFFSET
            } else {
                0.0
            },
            dimension,
        })
    }

    /// The unit of a pure number, spelled "1".
    pub fn one() -> Unit {
        Unit {
            canonical: "1".to_string(),
            unicode: "1".to_string(),
            factor: 1.0,
            offset: 0.0,
            dimension: Dimension::DIMENSIONLESS,
        }
    }

    /// The canonical ASCII spelling: "deg/s", "deg/sqrt(h)", "(deg/h)/sqrt(Hz)", "degC", "ppm", "%".
    /// The gram and standard gravity are both spelled "g": read a canonical spelling back with
    /// [`Unit::parse_for`] and the dimension to get the same unit.
    pub fn canonical(&self) -> &str {
        &self.canonical
    }

    /// The unit in typographic notation, for rendered documents: "°/√h", "(°/h)/√Hz", "m/s²", "µrad".
    /// Parsing it gives a unit of the same factor and dimension.
    pub fn unicode(&self) -> &str {
        &self.unicode
    }

    pub fn dimension(&self) -> Dimension {
        self.dimension
    }

    /// The SI value of `v` in this unit; an absolute degC converts with its offset (v + 273.15 K).
    pub fn to_si(&self, v: f64) -> f64 {
        v * self.factor + self.offset
    }

    /// The value in this unit of the SI value `v_si` (the inverse of [`Unit::to_si`]).
    pub fn from_si(&self, v_si: f64) -> f64 {
        (v_si - self.offset) / self.factor
    }

    /// The linear factor to SI, for differences and coefficients (1 for degC: a difference of 1 degC is
    /// 1 K).
    pub fn si_factor(&self) -> f64 {
        self.factor
    }

    /// Whether `other` is the same unit however it was written ("deg/s/V" and "(°/s)/V", "(deg/h)/g"
    /// and "deg/(h*g)"): same dimension, same offset, and factors equal to 1e-12 relative. The
    /// tolerance covers the rounding of a few dozen multiplications and divisions (each at most half
    /// an ulp, 1.1e-16) while distinct units of one dimension in the table differ by far more (mbar
    /// and hPa are one unit; the closest distinct pair, atm and bar, differ by 1.3e-2).
    pub fn same_as(&self, other: &Unit) -> bool {
        self.dimension == other.dimension
            && self.offset == other.offset
            && (self.factor - other.factor).abs() <= 1e-12 * self.factor.max(other.factor)
    }

    /// Whether this is an absolute temperature on the Celsius scale (degC alone).
    pub fn is_absolute_temperature(&self) -> bool {
        self.offset != 0.0
    }

    /// Whether this unit is the bare number unit "1".
    pub fn is_one(&self) -> bool {
        self.canonical == "1"
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.canonical)
    }
}

impl FromStr for Unit {
    type Err = UnitError;

    fn from_str(s: &str) -> Result<Unit, UnitError> {
        Unit::parse(s)
    }
}
