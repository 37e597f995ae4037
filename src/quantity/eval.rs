//! Evaluating a unit expression: its SI factor and dimension, computed with the same f64 operations
//! in the same order on every platform.

use super::dimension::Dimension;
use super::error::UnitError;
use super::expr::Node;
use super::table::{self, ATOMS, Kind};

/// The SI factor and dimension of a tree; `gram` reads "g" as the gram instead of standard gravity.
pub(crate) fn evaluate(node: &Node, text: &str, gram: bool) -> Result<(f64, Dimension), UnitError> {
    let overflow = || UnitError::Syntax {
        found: text.to_string(),
        reason: "its exponents are out of range".to_string(),
    };
    let (factor, dimension) = match node {
        Node::One => (1.0, Dimension::DIMENSIONLESS),
        Node::Atom(i) => {
            let a = &ATOMS[*i];
            if gram && a.kind == Kind::GravityOrGram {
                (table::GRAM, Dimension::MASS)
            } else {
                (a.factor, a.dimension)
            }
        }
        Node::Paren(inner) => evaluate(inner, text, gram)?,
        Node::Mul(a, b) => {
            let (fa, da) = evaluate(a, text, gram)?;
            let (fb, db) = evaluate(b, text, gram)?;
            (fa * fb, da.checked_mul(db).ok_or_else(overflow)?)
        }
        Node::Div(a, b) => {
            let (fa, da) = evaluate(a, text, gram)?;
            let (fb, db) = evaluate(b, text, gram)?;
            (fa / fb, da.checked_div(db).ok_or_else(overflow)?)
        }
        Node::Pow(base, halves) => {
            let (f, d) = evaluate(base, text, gram)?;
            (
                pow_halves(f, *halves),
                d.checked_pow_halves(*halves)
                    .ok_or_else(|| UnitError::Syntax {
                        found: text.to_string(),
                        reason: "only whole and half powers of the base dimensions are supported"
                            .to_string(),
                    })?,
            )
        }
        Node::Sqrt(inner) => {
            let (f, d) = evaluate(inner, text, gram)?;
            (
                f.sqrt(),
                d.checked_pow_halves(1).ok_or_else(|| UnitError::Syntax {
                    found: text.to_string(),
                    reason: "only whole and half powers of the base dimensions are supported"
                        .to_string(),
                })?,
            )
        }
    };
    if !(factor.is_finite() && factor > 0.0) {
        return Err(overflow());
    }
    Ok((factor, dimension))
}

/// `x^(halves/2)` by repeated multiplication and one correctly rounded square root, so the result is
/// the same on every platform (`powf` is not required to be correctly rounded).
fn pow_halves(x: f64, halves: i32) -> f64 {
    let n = halves.unsigned_abs();
    let mut r = 1.0;
    for _ in 0..n / 2 {
        r *= x;
    }
    if n % 2 == 1 {
        r *= x.sqrt();
    }
    if halves < 0 { 1.0 / r } else { r }
}

/// Whether the tree is degree Celsius alone (possibly in parentheses): an absolute temperature.
pub(crate) fn is_celsius_alone(node: &Node) -> bool {
    match node {
        Node::Atom(i) => ATOMS[*i].kind == Kind::Celsius,
        Node::Paren(inner) => is_celsius_alone(inner),
        _ => false,
    }
}

/// Whether the tree uses "g" anywhere (so the gram reading may apply).
pub(crate) fn uses_g(node: &Node) -> bool {
    match node {
        Node::One => false,
        Node::Atom(i) => ATOMS[*i].kind == Kind::GravityOrGram,
        Node::Paren(x) | Node::Pow(x, _) | Node::Sqrt(x) => uses_g(x),
        Node::Mul(a, b) | Node::Div(a, b) => uses_g(a) || uses_g(b),
    }
}
