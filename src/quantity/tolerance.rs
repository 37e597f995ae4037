//! A nominal value with a tolerance: "0 ± 20 deg/h", "23 +2/-1 degC", "10 (deg/s)/V ± 500 ppm".
//!
//! The tolerance is either of the nominal's dimension (an absolute half-width, a temperature tolerance
//! being a difference) or a pure number (ppm, %: relative to the nominal), as in the scale factor blank
//! of IEEE 1431-2004 5.3.2, "[(°/s)/V, …] ± [ppm, %, …]".

use std::fmt;
use std::str::FromStr;

use super::dimension::Dimension;
use super::error::QuantityError;
use super::number::Number;
use super::range::strip_plus_minus;
use super::unit::Unit;
use super::value::{self, Explicit, Quantity};

/// Nominal, plus and minus half-widths (both non-negative; `minus` is the size below nominal).
#[derive(Clone, Debug, PartialEq)]
pub struct Tolerance {
    pub nominal: Quantity,
    pub plus: Quantity,
    pub minus: Quantity,
    /// Where this tolerance was computed from the writer's inverse (see [`Tolerance::inverse`]):
    /// the tolerance as written, which is what prints.
    pub written: Option<Box<Tolerance>>,
}

const TOLERANCE_SHAPE: &str = "a nominal value with a tolerance, like \"0 ± 20 deg/h\", \"23 +2/-1 degC\" or \"10 (deg/s)/V ± 500 ppm\"";

impl Tolerance {
    /// Parses "N ± T unit", "N unit ± T unit", "N +P/-M unit" ("+-" and "+/-" stand for "±"). A
    /// missing unit is taken from the other parts: the tolerance's from the nominal and the other
    /// half-width, the nominal's from the tolerance.
    pub fn parse(s: &str) -> Result<Tolerance, QuantityError> {
        Self::parse_impl(s, None)
    }

    /// Like [`Tolerance::parse`]; the nominal must be of dimension `nominal_dimension` and the
    /// tolerance of that dimension or a pure number (ppm, %).
    pub fn parse_for(s: &str, nominal_dimension: Dimension) -> Result<Tolerance, QuantityError> {
        Self::parse_impl(s, Some(nominal_dimension))
    }

    fn parse_impl(s: &str, expected: Option<Dimension>) -> Result<Tolerance, QuantityError> {
        let t = s.trim();
        let syntax = || QuantityError::Syntax {
            found: t.to_string(),
            expected: TOLERANCE_SHAPE,
        };
        let (nominal_number, after_number) = value::split_prefix(t)?;
        let Some(op) = after_number.find(['±', '+']) else {
            return Err(syntax());
        };
        let nominal_unit_text = after_number[..op].trim();
        let operator = &after_number[op..];
        let (plus_text, minus_text) = if let Some(rest) = strip_plus_minus(operator) {
            (rest, rest)
        } else {
            let rest = &operator[1..];
            let slash = minus_slash(rest).ok_or_else(syntax)?;
            let minus = rest[slash + 1..].trim_start();
            let minus = minus
                .strip_prefix('-')
                .or_else(|| minus.strip_prefix('−'))
                .ok_or_else(syntax)?;
            (&rest[..slash], minus)
        };
        let (plus_number, plus_unit) = value::split(plus_text)?;
        let (minus_number, minus_unit) = value::split(minus_text)?;
        for n in [&plus_number, &minus_number] {
            if n.value < 0.0 {
                return Err(QuantityError::NegativeTolerance {
                    found: n.text.clone(),
                });
            }
        }
        let plus_unit = [plus_unit, minus_unit, nominal_unit_text]
            .into_iter()
            .find(|u| !u.is_empty())
            .unwrap_or("");
        let minus_unit = if minus_unit.is_empty() {
            plus_unit
        } else {
            minus_unit
        };
        let nominal_whole = t[..t.len() - operator.len()].trim();
        let nominal_unit = match expected {
            Some(d) if nominal_unit_text.is_empty() => {
                // Inherited from the tolerance; a relative tolerance (ppm, %) gives no unit to inherit.
                value::unit_for(plus_unit, d, nominal_whole).map_err(|e| match e {
                    QuantityError::WrongDimension { .. } => QuantityError::MissingUnit {
                        found: nominal_whole.to_string(),
                        expected: d,
                    },
                    other => other,
                })?
            }
            Some(d) => value::unit_for(nominal_unit_text, d, nominal_whole)?,
            None if nominal_unit_text.is_empty() => parse_unit(plus_unit)?,
            None => parse_unit(nominal_unit_text)?,
        };
        let plus = tolerance_unit(plus_unit, &nominal_unit, expected, plus_text.trim())?;
        let minus = tolerance_unit(minus_unit, &nominal_unit, expected, minus_text.trim())?;
        Self::from_quantities(
            Quantity {
                number: nominal_number,
                unit: nominal_unit,
            },
            Quantity {
                number: plus_number,
                unit: plus,
            },
            Quantity {
                number: minus_number,
                unit: minus,
            },
        )
    }

    /// The equivalent of the mapping form
    /// `{nominal: 0, plus: 20, minus: 20, unit: deg/h, tolerance_unit: ppm}`; without a
    /// `tolerance_unit` the tolerance is in the nominal's unit.
    pub fn from_parts(
        nominal: f64,
        plus: f64,
        minus: f64,
        unit: &str,
        tolerance_unit: Option<&str>,
    ) -> Result<Tolerance, QuantityError> {
        Self::from_parts_impl(nominal, plus, minus, unit, tolerance_unit, None)
    }

    /// Like [`Tolerance::from_parts`]; the nominal must be of dimension `nominal_dimension`.
    pub fn from_parts_for(
        nominal: f64,
        plus: f64,
        minus: f64,
        unit: &str,
        tolerance_unit: Option<&str>,
        nominal_dimension: Dimension,
    ) -> Result<Tolerance, QuantityError> {
        Self::from_parts_impl(
            nominal,
            plus,
            minus,
            unit,
            tolerance_unit,
            Some(nominal_dimension),
        )
    }

    fn from_parts_impl(
        nominal: f64,
        plus: f64,
        minus: f64,
        unit: &str,
        tolerance_unit: Option<&str>,
        expected: Option<Dimension>,
    ) -> Result<Tolerance, QuantityError> {
        let nominal = value::finite(nominal)?;
        let plus = value::finite(plus)?;
        let minus = value::finite(minus)?;
        let whole = format!("{} {unit}", nominal.text);
        let nominal_unit = match expected {
            Some(d) => value::unit_for(unit, d, &whole)?,
            None => parse_unit(unit)?,
        };
        let tol_unit = tolerance_unit.unwrap_or(unit);
        let tol = tolerance_unit_of(tol_unit, &nominal_unit, expected, &whole)?;
        Self::from_numbers(nominal, plus, minus, nominal_unit, Some(tol))
    }

    /// From numbers and units; `tolerance_unit` defaults to the nominal's.
    pub fn from_numbers(
        nominal: Number,
        plus: Number,
        minus: Number,
        unit: Unit,
        tolerance_unit: Option<Unit>,
    ) -> Result<Tolerance, QuantityError> {
        let tol = tolerance_unit.unwrap_or_else(|| unit.clone());
        Self::from_quantities(
            Quantity {
                number: nominal,
                unit,
            },
            Quantity {
                number: plus,
                unit: tol.clone(),
            },
            Quantity {
                number: minus,
                unit: tol,
            },
        )
    }

    /// Checks finiteness, non-negative half-widths, and that each half-width is of the nominal's
    /// dimension or relative (a pure number against a dimensioned, non-absolute-temperature nominal).
    pub fn from_quantities(
        nominal: Quantity,
        plus: Quantity,
        minus: Quantity,
    ) -> Result<Tolerance, QuantityError> {
        for q in [&nominal, &plus, &minus] {
            if !q.value().is_finite() {
                return Err(QuantityError::NotFinite {
                    found: q.number.text.clone(),
                });
            }
        }
        for q in [&plus, &minus] {
            if q.value() < 0.0 {
                return Err(QuantityError::NegativeTolerance {
                    found: q.to_string(),
                });
            }
            check_tolerance_dimension(q.unit.dimension(), &nominal.unit, &q.to_string())?;
        }
        Ok(Tolerance {
            nominal,
            plus,
            minus,
            written: None,
        })
    }

    /// The tolerance of the reciprocal 1/x, remembering this one as written: IEEE 1431-2004 5.3.2
    /// lets the scale factor be stated as the inverse of its 8.3 form ("16384 LSB/(deg/s)" for
    /// "(deg/s)/LSB"). x in [n − m, n + p] gives 1/x in [1/(n + p), 1/(n − m)] around 1/n, so a
    /// relative ±t on x becomes −t/(1 + t), +t/(1 − t) on 1/x. A relative tolerance stays in its
    /// unit (ppm, %); an absolute one is given in the reciprocal unit. `None` where the range of x
    /// reaches zero (1/x has no finite bound) or the unit has no reciprocal (degC).
    pub fn inverse(&self) -> Option<Tolerance> {
        let unit = self.nominal.unit.inverse()?;
        let n = self.nominal.si_difference();
        let (low, high) = (n - self.minus_si(), n + self.plus_si());
        if !(low * n > 0.0 && high * n > 0.0) {
            return None;
        }
        let s0 = 1.0 / n;
        // 1/x is decreasing: the upper end of x gives the lower end of 1/x.
        let (plus, minus) = (1.0 / low - s0, s0 - 1.0 / high);
        let half_width = |abs_si: f64, written: &Quantity| -> Quantity {
            if self.is_relative() {
                Quantity::new(
                    abs_si / s0.abs() / written.unit.si_factor(),
                    written.unit.clone(),
                )
            } else {
                Quantity::new(abs_si / unit.si_factor(), unit.clone())
            }
        };
        let mut inverse = Self::from_quantities(
            Quantity::new(s0 / unit.si_factor(), unit.clone()),
            half_width(plus, &self.minus),
            half_width(minus, &self.plus),
        )
        .ok()?;
        inverse.written = Some(Box::new(self.clone()));
        Some(inverse)
    }

    /// The tolerance as the writer wrote it: this one, or the inverse it was computed from.
    pub fn as_written(&self) -> &Tolerance {
        self.written.as_deref().unwrap_or(self)
    }

    /// Whether the half-widths are relative to the nominal (ppm, % of a dimensioned nominal).
    pub fn is_relative(&self) -> bool {
        is_relative(self.plus.dimension(), &self.nominal.unit)
    }

    /// The upper half-width in SI, absolute: a relative tolerance is taken of the nominal's magnitude.
    pub fn plus_si(&self) -> f64 {
        self.half_width_si(&self.plus)
    }

    /// The lower half-width in SI, absolute (non-negative).
    pub fn minus_si(&self) -> f64 {
        self.half_width_si(&self.minus)
    }

    fn half_width_si(&self, q: &Quantity) -> f64 {
        if is_relative(q.dimension(), &self.nominal.unit) {
            q.si_difference() * self.nominal.si_difference().abs()
        } else {
            q.si_difference()
        }
    }

    /// The lowest and highest values allowed, in SI (absolute, so degC nominals come out in K).
    pub fn bounds_si(&self) -> (f64, f64) {
        let n = self.nominal.si();
        (n - self.minus_si(), n + self.plus_si())
    }
}

fn is_relative(tolerance: Dimension, nominal: &Unit) -> bool {
    tolerance == Dimension::DIMENSIONLESS && nominal.dimension() != Dimension::DIMENSIONLESS
}

fn check_tolerance_dimension(
    tolerance: Dimension,
    nominal: &Unit,
    found: &str,
) -> Result<(), QuantityError> {
    if tolerance == nominal.dimension() {
        Ok(())
    } else if is_relative(tolerance, nominal) {
        if nominal.is_absolute_temperature() {
            Err(QuantityError::RelativeTemperatureTolerance {
                found: found.to_string(),
            })
        } else {
            Ok(())
        }
    } else {
        Err(QuantityError::WrongDimension {
            found: found.to_string(),
            found_dimension: tolerance,
            expected: nominal.dimension(),
        })
    }
}

fn parse_unit(text: &str) -> Result<Unit, QuantityError> {
    if text.is_empty() {
        Ok(Unit::one())
    } else {
        Ok(Unit::parse(text)?)
    }
}

/// The tolerance's unit from its text: of the nominal's dimension where one is expected (so "g"
/// resolves like the nominal's), else as written. `part` is the half-width's text, for messages.
fn tolerance_unit(
    text: &str,
    nominal: &Unit,
    expected: Option<Dimension>,
    part: &str,
) -> Result<Unit, QuantityError> {
    if text.is_empty() {
        return Ok(nominal.clone());
    }
    tolerance_unit_of(text, nominal, expected, part)
}

fn tolerance_unit_of(
    text: &str,
    nominal: &Unit,
    expected: Option<Dimension>,
    whole: &str,
) -> Result<Unit, QuantityError> {
    let unit = match expected {
        Some(d) => Unit::parse_for(text, d).or_else(|_| Unit::parse(text))?,
        None => Unit::parse(text)?,
    };
    check_tolerance_dimension(unit.dimension(), nominal, whole)?;
    Ok(unit)
}

/// The index of the "/" that separates "+P" from "-M": a "/" whose next non-blank character is a
/// minus sign (no unit expression has a "/" followed by "-").
fn minus_slash(rest: &str) -> Option<usize> {
    rest.char_indices()
        .filter(|&(_, c)| c == '/')
        .find(|&(i, _)| rest[i + 1..].trim_start().starts_with(['-', '−']))
        .map(|(i, _)| i)
}

impl fmt::Display for Tolerance {
    /// "0 ± 20 deg/h" and "23 +2/-1 degC" when all parts share one unit; otherwise each part with its
    /// own: "10 (deg/s)/V ± 500 ppm", "23 degC +2 degC/-1 K".
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(w) = &self.written {
            return w.fmt(f);
        }
        let same = self.plus.unit == self.nominal.unit && self.minus.unit == self.nominal.unit;
        let symmetric = self.plus == self.minus;
        match (same, symmetric) {
            (true, true) => write!(f, "{} ± {}", self.nominal.number, self.plus),
            (true, false) => write!(
                f,
                "{} +{}/-{}",
                self.nominal.number, self.plus.number, self.minus
            ),
            (false, true) => write!(f, "{} ± {}", Explicit(&self.nominal), Explicit(&self.plus)),
            (false, false) => write!(
                f,
                "{} +{}/-{}",
                Explicit(&self.nominal),
                Explicit(&self.plus),
                Explicit(&self.minus)
            ),
        }
    }
}

impl FromStr for Tolerance {
    type Err = QuantityError;

    fn from_str(s: &str) -> Result<Tolerance, QuantityError> {
        Tolerance::parse(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative difference, for comparing hand-computed bounds.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
    }

    #[test]
    fn a_relative_tolerance_on_the_inverse_is_asymmetric_on_the_scale_factor() {
        // ±2 % on 1/S0 = 16384 LSB/(deg/s): S0 = 1/16384 (deg/s)/LSB, and by hand
        // S0 runs from 1/(16384·1.02) to 1/(16384·0.98), i.e. −0.02/1.02 = −1.9608 % and
        // +0.02/0.98 = +2.0408 % of S0.
        let t = Tolerance::parse("16384 LSB/(deg/s) ± 2 %").unwrap_or_else(|e| panic!("{e}"));
        let inv = t.inverse().expect("finite");
        assert_eq!(inv.nominal.unit.canonical(), "(deg/s)/LSB");
        assert!(close(inv.nominal.value(), 1.0 / 16384.0));
        assert!(close(inv.plus.value(), 100.0 * 0.02 / 0.98), "{}", inv.plus);
        assert!(
            close(inv.minus.value(), 100.0 * 0.02 / 1.02),
            "{}",
            inv.minus
        );
        assert_eq!(inv.plus.unit.canonical(), "%");
        let (lo, hi) = inv.bounds_si();
        let deg = std::f64::consts::PI / 180.0;
        assert!(close(lo, deg / (16384.0 * 1.02)) && close(hi, deg / (16384.0 * 0.98)));
        // Printed as written.
        assert_eq!(inv.to_string(), "16384 LSB/(deg/s) ± 2 %");
    }

    #[test]
    fn an_absolute_tolerance_on_the_inverse_takes_the_reciprocal_unit() {
        // 7 ± 0.5 mV/(deg/s): S0 = 1/7 (deg/s)/mV within [1/7.5, 1/6.5].
        let t = Tolerance::parse("7 mV/(deg/s) ± 0.5 mV/(deg/s)").unwrap_or_else(|e| panic!("{e}"));
        let inv = t.inverse().expect("finite");
        assert_eq!(inv.nominal.unit.canonical(), "(deg/s)/mV");
        assert!(close(inv.nominal.value(), 1.0 / 7.0));
        assert!(close(inv.plus.value(), 1.0 / 6.5 - 1.0 / 7.0));
        assert!(close(inv.minus.value(), 1.0 / 7.0 - 1.0 / 7.5));
    }

    #[test]
    fn a_range_through_zero_has_no_inverse() {
        let t = Tolerance::parse("1 LSB/(deg/s) ± 100 %").unwrap_or_else(|e| panic!("{e}"));
        assert!(t.inverse().is_none());
    }
}
