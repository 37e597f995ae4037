//! A range of values: "-40 .. 85 degC", "-40 to 85 degC", "±490 deg/s" (symmetric).

use std::fmt;
use std::str::FromStr;

use super::dimension::Dimension;
use super::error::QuantityError;
use super::number::Number;
use super::unit::Unit;
use super::value::{self, Explicit, Quantity};

/// A closed range `low .. high`; a missing unit on one end is the other end's.
#[derive(Clone, Debug, PartialEq)]
pub struct Range {
    pub low: Quantity,
    pub high: Quantity,
}

const RANGE_SHAPE: &str = "a range like \"-40 .. 85 degC\", \"-40 to 85 degC\" or \"±490 deg/s\"";

impl Range {
    /// Parses "-40 .. 85 degC", "-40 degC .. 85 degC", "-40 to 85 degC", "±490 deg/s", "+-490 deg/s".
    pub fn parse(s: &str) -> Result<Range, QuantityError> {
        Self::parse_impl(s, None)
    }

    /// Like [`Range::parse`]; both ends must be of dimension `expected`.
    pub fn parse_for(s: &str, expected: Dimension) -> Result<Range, QuantityError> {
        Self::parse_impl(s, Some(expected))
    }

    fn parse_impl(s: &str, expected: Option<Dimension>) -> Result<Range, QuantityError> {
        let t = s.trim();
        if let Some(rest) = strip_plus_minus(t) {
            let (number, unit_text) = value::split(rest)?;
            if number.value < 0.0 {
                return Err(QuantityError::Syntax {
                    found: t.to_string(),
                    expected: RANGE_SHAPE,
                });
            }
            let unit = resolve(unit_text, expected, t)?;
            return Self::from_numbers(number.negated(), number, unit);
        }
        let Some((low_text, high_text)) = split_range(t) else {
            return Err(QuantityError::Syntax {
                found: t.to_string(),
                expected: RANGE_SHAPE,
            });
        };
        let (low_number, low_unit) = value::split(low_text)?;
        let (high_number, high_unit) = value::split(high_text)?;
        let (low_unit, high_unit) = match (low_unit.is_empty(), high_unit.is_empty()) {
            (true, false) => (high_unit, high_unit),
            (false, true) => (low_unit, low_unit),
            _ => (low_unit, high_unit),
        };
        let low = Quantity {
            number: low_number,
            unit: resolve(low_unit, expected, low_text)?,
        };
        let high = Quantity {
            number: high_number,
            unit: resolve(high_unit, expected, high_text)?,
        };
        Self::from_quantities(low, high)
    }

    /// The equivalent of the mapping form `{min: -40, max: 85, unit: degC}`.
    pub fn from_parts(min: f64, max: f64, unit: &str) -> Result<Range, QuantityError> {
        Self::from_numbers(value::finite(min)?, value::finite(max)?, Unit::parse(unit)?)
    }

    /// Like [`Range::from_parts`]; the unit must be of dimension `expected`.
    pub fn from_parts_for(
        min: f64,
        max: f64,
        unit: &str,
        expected: Dimension,
    ) -> Result<Range, QuantityError> {
        let low = value::finite(min)?;
        let high = value::finite(max)?;
        let unit = value::unit_for(
            unit,
            expected,
            &format!("{} .. {} {unit}", low.text, high.text),
        )?;
        Self::from_numbers(low, high, unit)
    }

    /// Both ends in one unit.
    pub fn from_numbers(low: Number, high: Number, unit: Unit) -> Result<Range, QuantityError> {
        Self::from_quantities(
            Quantity {
                number: low,
                unit: unit.clone(),
            },
            Quantity { number: high, unit },
        )
    }

    /// Checks that both ends are of one dimension, finite, and in order.
    pub fn from_quantities(low: Quantity, high: Quantity) -> Result<Range, QuantityError> {
        for q in [&low, &high] {
            if !q.value().is_finite() {
                return Err(QuantityError::NotFinite {
                    found: q.number.text.clone(),
                });
            }
        }
        if low.dimension() != high.dimension() {
            return Err(QuantityError::WrongDimension {
                found: high.to_string(),
                found_dimension: high.dimension(),
                expected: low.dimension(),
            });
        }
        if low.si() > high.si() {
            return Err(QuantityError::Reversed {
                low: low.to_string(),
                high: high.to_string(),
            });
        }
        Ok(Range { low, high })
    }

    pub fn dimension(&self) -> Dimension {
        self.low.dimension()
    }

    /// Whether `q` (of the same dimension) lies within the range, ends included, compared in SI.
    pub fn contains(&self, q: &Quantity) -> bool {
        q.dimension() == self.dimension() && self.low.si() <= q.si() && q.si() <= self.high.si()
    }
}

/// The rest after a leading "±", "+-" or "+/-".
pub(crate) fn strip_plus_minus(t: &str) -> Option<&str> {
    ["±", "+/-", "+-"]
        .iter()
        .find_map(|p| t.strip_prefix(p))
        .map(str::trim_start)
}

/// Splits at ".." (or "…") or at the word "to".
fn split_range(t: &str) -> Option<(&str, &str)> {
    if let Some(i) = t.find("..") {
        return Some((&t[..i], &t[i + 2..]));
    }
    if let Some(i) = t.find('…') {
        return Some((&t[..i], &t[i + '…'.len_utf8()..]));
    }
    let mut offset = 0;
    for word in t.split_inclusive(char::is_whitespace) {
        if word.trim_end().eq_ignore_ascii_case("to") && offset > 0 {
            return Some((&t[..offset], &t[offset + word.len()..]));
        }
        offset += word.len();
    }
    None
}

fn resolve(
    unit_text: &str,
    expected: Option<Dimension>,
    whole: &str,
) -> Result<Unit, QuantityError> {
    match expected {
        Some(d) => value::unit_for(unit_text, d, whole),
        None if unit_text.is_empty() => Ok(Unit::one()),
        None => Ok(Unit::parse(unit_text)?),
    }
}

impl fmt::Display for Range {
    /// "-40 .. 85 degC" when both ends share a unit, "-40 degC .. 358.15 K" otherwise.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.low.unit == self.high.unit {
            write!(f, "{} .. {}", self.low.number, self.high)
        } else {
            write!(f, "{} .. {}", Explicit(&self.low), Explicit(&self.high))
        }
    }
}

impl FromStr for Range {
    type Err = QuantityError;

    fn from_str(s: &str) -> Result<Range, QuantityError> {
        Range::parse(s)
    }
}
