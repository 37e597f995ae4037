//! Printing a unit expression: the canonical ASCII spelling (atoms' canonical names, `*`, `^n`,
//! `^n/2`, `sqrt(...)`, the writer's parentheses kept) and the typographic notation for documents.

use super::expr::Node;
use super::table::ATOMS;

/// Prints the canonical ASCII spelling of a tree.
pub(crate) fn canonical(node: &Node) -> String {
    let mut out = String::new();
    write_canonical(node, &mut out);
    out
}

fn write_canonical(node: &Node, out: &mut String) {
    match node {
        Node::One => out.push('1'),
        Node::Atom(i) => out.push_str(ATOMS[*i].canonical),
        Node::Paren(inner) => {
            out.push('(');
            write_canonical(inner, out);
            out.push(')');
        }
        Node::Mul(a, b) => {
            write_canonical(a, out);
            out.push('*');
            write_canonical(b, out);
        }
        Node::Div(a, b) => {
            write_canonical(a, out);
            out.push('/');
            write_canonical(b, out);
        }
        Node::Pow(base, halves) => {
            write_canonical(base, out);
            if halves % 2 == 0 {
                out.push_str(&format!("^{}", halves / 2));
            } else {
                out.push_str(&format!("^{halves}/2"));
            }
        }
        Node::Sqrt(inner) => {
            out.push_str("sqrt(");
            match inner.as_ref() {
                Node::Paren(x) => write_canonical(x, out),
                x => write_canonical(x, out),
            }
            out.push(')');
        }
    }
}

/// Prints the tree in typographic notation: "°/√h", "(°/h)/√Hz", "m/s²", "µrad", "°C", "MΩ", "m·s⁻²".
/// It reads back as a unit of the same factor and dimension.
pub(crate) fn unicode(node: &Node) -> String {
    let mut out = String::new();
    write_unicode(node, &mut out);
    out
}

fn write_unicode(node: &Node, out: &mut String) {
    match node {
        Node::One => out.push('1'),
        Node::Atom(i) => out.push_str(ATOMS[*i].unicode()),
        Node::Paren(inner) => {
            out.push('(');
            write_unicode(inner, out);
            out.push(')');
        }
        Node::Mul(a, b) => {
            write_unicode(a, out);
            out.push('·');
            write_unicode(b, out);
        }
        Node::Div(a, b) => {
            write_unicode(a, out);
            out.push('/');
            write_unicode(b, out);
        }
        Node::Pow(base, halves) => {
            // A root raised to a power is parenthesized so that "√" cannot take the exponent.
            let root = matches!(base.as_ref(), Node::Sqrt(_));
            if root {
                out.push('(');
            }
            write_unicode(base, out);
            if root {
                out.push(')');
            }
            if halves % 2 == 0 {
                out.extend(superscript(halves / 2));
            } else {
                out.push_str(&format!("^{halves}/2"));
            }
        }
        Node::Sqrt(inner) => {
            out.push('√');
            match inner.as_ref() {
                Node::Atom(_) | Node::One | Node::Paren(_) => write_unicode(inner, out),
                x => {
                    out.push('(');
                    write_unicode(x, out);
                    out.push(')');
                }
            }
        }
    }
}

/// An integer in superscript characters: -2 → "⁻²".
fn superscript(n: i32) -> impl Iterator<Item = char> {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let sign = (n < 0).then_some('⁻');
    let digits: Vec<char> = n
        .unsigned_abs()
        .to_string()
        .bytes()
        .map(|b| DIGITS[usize::from(b - b'0')])
        .collect();
    sign.into_iter().chain(digits)
}
