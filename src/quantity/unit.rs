//! A unit: its canonical ASCII spelling, its SI factor (and offset for an absolute temperature in degC)
//! and its dimension.

use std::fmt;
use std::str::FromStr;

use super::dimension::Dimension;
use super::error::UnitError;
use super::table::CELSIUS_OFFSET;
use super::{eval, expr, print};

/// The SI prefixes as canonical spellings write them ("u" for micro), with their powers of ten.
const SI_PREFIXES: [(&str, i32); 14] = [
    ("da", 1),
    ("T", 12),
    ("G", 9),
    ("M", 6),
    ("k", 3),
    ("h", 2),
    ("d", -1),
    ("c", -2),
    ("m", -3),
    ("u", -6),
    ("n", -9),
    ("p", -12),
    ("f", -15),
    ("a", -18),
];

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

    /// Whether this unit and `other` are one unit under two SI prefixes ("mrad" and "urad", "mm" and
    /// "cm", "kHz" and "Hz"): both spellings are a prefix (or none) before the same unit, and each
    /// factor is that unit's times its prefix's power of ten.
    pub fn shares_si_base(&self, other: &Unit) -> bool {
        if self.dimension != other.dimension || self.offset != 0.0 || other.offset != 0.0 {
            return false;
        }
        let splits = |u: &Unit| -> Vec<(i32, String)> {
            let mut v = vec![(0, u.canonical.clone())];
            v.extend(SI_PREFIXES.iter().filter_map(|(p, e)| {
                u.canonical
                    .strip_prefix(p)
                    .filter(|rest| !rest.is_empty())
                    .map(|rest| (*e, rest.to_owned()))
            }));
            v
        };
        let prefixed = |u: &Unit, e: i32, base: &Unit| {
            let want = base.factor * 10f64.powi(e);
            (u.factor - want).abs() <= 1e-12 * u.factor.max(want)
        };
        splits(self).iter().any(|(e1, b1)| {
            splits(other).iter().any(|(e2, b2)| {
                b1 == b2
                    && Unit::parse_for(b1, self.dimension)
                        .is_ok_and(|base| prefixed(self, *e1, &base) && prefixed(other, *e2, &base))
            })
        })
    }

    /// The reciprocal unit, 1/u: "LSB/(deg/s)" gives "(deg/s)/LSB", "mV/(deg/s)" gives "(deg/s)/mV".
    /// `None` for an absolute temperature, which has no reciprocal.
    pub fn inverse(&self) -> Option<Unit> {
        if self.offset != 0.0 {
            return None;
        }
        let wrap = |t: &str| {
            if t.contains(['/', '*', ' ', '^']) && !enclosed(t) {
                format!("({t})")
            } else {
                t.to_owned()
            }
        };
        let c = &self.canonical;
        let text = match top_level_slash(c) {
            Some(i) => format!("{}/{}", wrap(&c[i + 1..]), wrap(&c[..i])),
            None => format!("1/{}", wrap(c)),
        };
        let dimension = Dimension::DIMENSIONLESS.checked_div(self.dimension)?;
        let u = Unit::parse(&text)
            .ok()
            .filter(|u| u.dimension == dimension)?;
        let want = 1.0 / self.factor;
        ((u.factor - want).abs() <= 1e-12 * u.factor.max(want)).then_some(u)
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

/// The position of the only "/" outside parentheses, if there is exactly one.
fn top_level_slash(t: &str) -> Option<usize> {
    let mut depth = 0i32;
    let mut found = None;
    for (i, ch) in t.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            '/' if depth == 0 => {
                if found.is_some() {
                    return None;
                }
                found = Some(i);
            }
            _ => {}
        }
    }
    found
}

/// Whether the whole text is one parenthesised group: "(deg/s)" but not "(deg/s)/(V)".
fn enclosed(t: &str) -> bool {
    let mut depth = 0i32;
    for (i, ch) in t.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 && i + 1 < t.len() {
                    return false;
                }
            }
            _ => {}
        }
    }
    t.starts_with('(') && t.ends_with(')')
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inverse_unit_swaps_numerator_and_denominator() {
        let u = |s: &str| Unit::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
        for (a, b) in [
            ("LSB/(deg/s)", "(deg/s)/LSB"),
            ("mV/(deg/s)", "(deg/s)/mV"),
            ("LSB/deg", "deg/LSB"),
            ("Hz", "1/Hz"),
        ] {
            let inv = u(a).inverse().unwrap_or_else(|| panic!("{a}"));
            assert!(inv.same_as(&u(b)), "{a}: {inv}");
            assert_eq!(inv.canonical(), u(b).canonical(), "{a}");
        }
        assert!(u("degC").inverse().is_none());
    }

    #[test]
    fn si_prefixes_of_one_unit_share_their_base() {
        let u = |s: &str| Unit::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
        for (a, b) in [
            ("mrad", "urad"),
            ("mm", "cm"),
            ("kHz", "Hz"),
            ("ms", "s"),
            ("mV", "V"),
        ] {
            assert!(u(a).shares_si_base(&u(b)), "{a} {b}");
            assert!(u(b).shares_si_base(&u(a)), "{b} {a}");
        }
        // Same dimension, but not a prefix of one another.
        for (a, b) in [
            ("arcsec", "urad"),
            ("min", "s"),
            ("h", "s"),
            ("deg/h", "deg/s"),
        ] {
            assert!(!u(a).shares_si_base(&u(b)), "{a} {b}");
        }
    }
}
