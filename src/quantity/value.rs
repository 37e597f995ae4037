//! A quantity: a number in the writer's unit, computed with in SI.

use std::fmt;
use std::str::FromStr;

use super::dimension::Dimension;
use super::error::{QuantityError, UnitError};
use super::number::{self, Number};
use super::unit::Unit;

/// A value with its unit, in the writer's unit (`value()`) and SI (`si()`).
#[derive(Clone, Debug, PartialEq)]
pub struct Quantity {
    pub number: Number,
    pub unit: Unit,
}

/// What a compact quantity text looks like, for syntax errors.
const QUANTITY_SHAPE: &str = "a number followed by a unit, like \"490 deg/s\"";

impl Quantity {
    /// Parses "490 deg/s", "0.15 deg/sqrt(h)", "1e-3 rad/s", "85°C". A number alone is dimensionless
    /// (unit "1").
    pub fn parse(s: &str) -> Result<Quantity, QuantityError> {
        let (number, unit_text) = split(s)?;
        let unit = if unit_text.is_empty() {
            Unit::one()
        } else {
            Unit::parse(unit_text)?
        };
        Ok(Quantity { number, unit })
    }

    /// Like [`Quantity::parse`], and the quantity must be of dimension `expected` ("g" then reads as the
    /// gram where a mass is expected).
    pub fn parse_for(s: &str, expected: Dimension) -> Result<Quantity, QuantityError> {
        let (number, unit_text) = split(s)?;
        let unit = unit_for(unit_text, expected, s)?;
        Ok(Quantity { number, unit })
    }

    /// The equivalent of the mapping form `{value: 490, unit: deg/s}`: a value and a unit text.
    pub fn from_parts(value: f64, unit: &str) -> Result<Quantity, QuantityError> {
        Ok(Quantity {
            number: finite(value)?,
            unit: Unit::parse(unit)?,
        })
    }

    /// The mapping form with the number as the writer wrote it (a YAML scalar's text, so "0.30" keeps
    /// its digits): `Number::parse` the text, then this checks the unit against `expected`.
    pub fn from_number_for(
        number: Number,
        unit: &str,
        expected: Dimension,
    ) -> Result<Quantity, QuantityError> {
        let unit = unit_for(unit, expected, &format!("{} {unit}", number.text))?;
        Ok(Quantity { number, unit })
    }

    /// Like [`Quantity::from_parts`], and the quantity must be of dimension `expected`.
    pub fn from_parts_for(
        value: f64,
        unit: &str,
        expected: Dimension,
    ) -> Result<Quantity, QuantityError> {
        let number = finite(value)?;
        let unit = unit_for(unit, expected, &format!("{} {unit}", number.text))?;
        Ok(Quantity { number, unit })
    }

    /// A computed quantity; the number's text is the shortest that parses back to `value`.
    pub fn new(value: f64, unit: Unit) -> Quantity {
        Quantity {
            number: Number::from_value(value),
            unit,
        }
    }

    /// A quantity given in SI, expressed in `unit` (for output of computed values in the writer's unit).
    pub fn from_si(v_si: f64, unit: Unit) -> Quantity {
        let value = unit.from_si(v_si);
        Quantity::new(value, unit)
    }

    /// The value in SI; an absolute temperature in degC converts to kelvin (+273.15).
    pub fn si(&self) -> f64 {
        self.unit.to_si(self.number.value)
    }

    /// The value in SI as a difference or coefficient: linear only (20 degC of difference is 20 K).
    pub fn si_difference(&self) -> f64 {
        self.number.value * self.unit.si_factor()
    }

    /// The value in the writer's unit.
    pub fn value(&self) -> f64 {
        self.number.value
    }

    pub fn dimension(&self) -> Dimension {
        self.unit.dimension()
    }

    /// The same quantity expressed in `unit` (through SI; absolute for degC), or a
    /// [`QuantityError::WrongDimension`] when `unit` measures something else.
    pub fn to_unit(&self, unit: &Unit) -> Result<Quantity, QuantityError> {
        if unit.dimension() != self.dimension() {
            return Err(QuantityError::WrongDimension {
                found: self.to_string(),
                found_dimension: self.dimension(),
                expected: unit.dimension(),
            });
        }
        Ok(Quantity::from_si(self.si(), unit.clone()))
    }
}

impl fmt::Display for Quantity {
    /// "490 deg/s": the number as written and the canonical unit; a pure number prints alone.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.unit.is_one() {
            write!(f, "{}", self.number)
        } else {
            write!(f, "{} {}", self.number, self.unit)
        }
    }
}

/// Writes a quantity with its unit always spelled out, "1" included, for compound texts (ranges,
/// tolerances) where a bare number would take its unit from the other parts when read back.
pub(crate) struct Explicit<'a>(pub &'a Quantity);

impl fmt::Display for Explicit<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.0.number, self.0.unit)
    }
}

/// A number, rejecting NaN and infinities.
pub(crate) fn finite(value: f64) -> Result<Number, QuantityError> {
    if value.is_finite() {
        Ok(Number::from_value(value))
    } else {
        Err(QuantityError::NotFinite {
            found: format!("{value}"),
        })
    }
}

/// Splits "490 deg/s" into its number and its (trimmed, possibly empty) unit text.
pub(crate) fn split(s: &str) -> Result<(Number, &str), QuantityError> {
    let (number, rest) = split_prefix(s)?;
    Ok((number, rest.trim()))
}

/// Splits the leading number off `s`, returning it and the text after it (not trimmed).
pub(crate) fn split_prefix(s: &str) -> Result<(Number, &str), QuantityError> {
    let t = s.trim();
    if t.is_empty() {
        return Err(QuantityError::Syntax {
            found: t.to_string(),
            expected: QUANTITY_SHAPE,
        });
    }
    let len = number::scan(t);
    if len == 0 {
        return Err(number::not_a_number(t));
    }
    let rest = &t[len..];
    // "0x1F", "1,5", "1.2.3": the number continues in a way no unit can start.
    if rest.starts_with(|c: char| c.is_ascii_digit() || matches!(c, 'x' | 'X' | ',' | '.' | '_')) {
        let found = t.split_whitespace().next().unwrap_or(t).to_string();
        return Err(QuantityError::NotANumber { found });
    }
    let number = Number::parse(&t[..len])?;
    Ok((number, rest))
}

/// Parses a unit text that must be of dimension `expected`; an empty text is a missing unit unless a
/// pure number is expected. `whole` is the quantity text, for messages.
pub(crate) fn unit_for(
    unit_text: &str,
    expected: Dimension,
    whole: &str,
) -> Result<Unit, QuantityError> {
    if unit_text.is_empty() {
        return if expected == Dimension::DIMENSIONLESS {
            Ok(Unit::one())
        } else {
            Err(QuantityError::MissingUnit {
                found: whole.trim().to_string(),
                expected,
            })
        };
    }
    Unit::parse_for(unit_text, expected).map_err(|e| match e {
        UnitError::WrongDimension {
            found_dimension,
            expected,
            ..
        } => QuantityError::WrongDimension {
            found: whole.trim().to_string(),
            found_dimension,
            expected,
        },
        other => QuantityError::Unit(other),
    })
}

impl FromStr for Quantity {
    type Err = QuantityError;

    fn from_str(s: &str) -> Result<Quantity, QuantityError> {
        Quantity::parse(s)
    }
}
