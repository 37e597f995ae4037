//! The 8.3 model equation as an equation: each output form with the inertial input I, the drift
//! rate D and the scale factor error εK it is written in, as MathML for HTML and a linear form for
//! Markdown. The symbols are the standard's (8.3); the layout is this module's.

use super::model::Equation;
use crate::standard::ModelForm;

/// A small expression tree for the equations of 8.3.
enum M {
    /// An identifier ("I", "ε").
    Id(&'static str),
    /// A number.
    Num(&'static str),
    /// An operator or bracket.
    Op(&'static str),
    /// A base with a subscript.
    Sub(Box<M>, &'static str),
    /// A base with a superscript.
    Sup(Box<M>, &'static str),
    /// A function applied by juxtaposition ("sin ΘY").
    Row(Vec<M>),
}

use M::{Id, Num, Op, Row, Sub, Sup};

fn sub(base: &'static str, s: &'static str) -> M {
    Sub(Box::new(Id(base)), s)
}

impl M {
    fn mathml(&self, out: &mut String) {
        match self {
            Id(s) => out.push_str(&format!("<mi>{s}</mi>")),
            Num(s) => out.push_str(&format!("<mn>{s}</mn>")),
            Op(s) => out.push_str(&format!("<mo>{s}</mo>")),
            Sub(b, s) => {
                out.push_str("<msub>");
                b.mathml(out);
                if s.chars().all(|c| c.is_ascii_digit()) {
                    out.push_str(&format!("<mn>{s}</mn>"));
                } else {
                    out.push_str(&format!("<mi>{s}</mi>"));
                }
                out.push_str("</msub>");
            }
            Sup(b, s) => {
                out.push_str("<msup>");
                b.mathml(out);
                out.push_str(&format!("<mn>{s}</mn>"));
                out.push_str("</msup>");
            }
            Row(items) => {
                out.push_str("<mrow>");
                for i in items {
                    i.mathml(out);
                }
                out.push_str("</mrow>");
            }
        }
    }

    fn text(&self, out: &mut String) {
        match self {
            Id(s) | Num(s) => out.push_str(s),
            Op(s) => match *s {
                "=" | "+" | "−" => out.push_str(&format!(" {s} ")),
                "\u{2062}" => out.push('·'),
                other => out.push_str(other),
            },
            Sub(b, s) => {
                b.text(out);
                out.push_str(s);
            }
            Sup(b, s) => {
                b.text(out);
                out.push_str(&super::typeset::superscript(s));
            }
            Row(items) => {
                for i in items {
                    i.text(out);
                }
            }
        }
    }
}

/// Invisible times, printed "·" in the linear form.
const TIMES: &str = "\u{2062}";

/// [I + D][1 + 10⁻⁶ εK]⁻¹, the right-hand side every form shares.
fn common_right() -> Vec<M> {
    vec![
        Op("["),
        Id("I"),
        Op("+"),
        Id("D"),
        Op("]"),
        Op(TIMES),
        Sup(
            Box::new(Row(vec![
                Op("["),
                Num("1"),
                Op("+"),
                Sup(Box::new(Num("10")), "−6"),
                Op(TIMES),
                sub("ε", "K"),
                Op("]"),
            ])),
            "−1",
        ),
    ]
}

fn ratio() -> Vec<M> {
    vec![Op("("), sub("V", "ref"), Op("/"), sub("V", "p"), Op(")")]
}

/// The equation of one output form, then the definitions of I, D and εK.
pub fn equations(form: &ModelForm) -> Vec<Equation> {
    let s0 = || sub("S", "0");
    let mut left = vec![s0(), Op(TIMES)];
    let mut right = common_right();
    match form.output.as_str() {
        "digital" => left.push(sub("V", "d")),
        "frequency" => left.push(Id("F")),
        "ratiometric" => {
            left.extend(ratio());
            left.push(Op(TIMES));
            left.push(sub("V", "o"));
            right.push(Op(TIMES));
            right.push(Op("["));
            right.push(Num("1"));
            right.push(Op("+"));
            right.push(sub("K", "r"));
            right.push(Op(TIMES));
            right.extend(ratio());
            right.push(Op("]"));
        }
        "whole-angle" => {
            left.push(Op("("));
            left.push(Sub(Box::new(Id("Δθ")), "pickoff"));
            left.push(Op("/"));
            left.push(Id("Δt"));
            left.push(Op(")"));
        }
        _ => left.push(sub("V", "o")),
    }
    let mut main = left;
    main.push(Op("="));
    main.extend(right);
    let inertial = vec![
        Id("I"),
        Op("="),
        sub("ω", "IRA"),
        Op("+"),
        sub("ω", "XRA"),
        Op(TIMES),
        Id("sin"),
        Op("\u{2061}"),
        sub("Θ", "Y"),
        Op("−"),
        sub("ω", "YRA"),
        Op(TIMES),
        Id("sin"),
        Op("\u{2061}"),
        sub("Θ", "X"),
    ];
    let drift = vec![
        Id("D"),
        Op("="),
        sub("D", "F"),
        Op("+"),
        sub("D", "R"),
        Op("+"),
        Id("E"),
    ];
    let scale = vec![
        sub("ε", "K"),
        Op("="),
        sub("ε", "K0"),
        Op("+"),
        sub("ε", "T"),
        Op(TIMES),
        Id("ΔT"),
        Op("+"),
        sub("S", "a"),
        Op(TIMES),
        Id("a"),
    ];
    [main, inertial, drift, scale]
        .into_iter()
        .map(|items| {
            let row = Row(items);
            let mut mathml = String::new();
            row.mathml(&mut mathml);
            let mut text = String::new();
            row.text(&mut text);
            Equation {
                text: text.replace('\u{2061}', " "),
                mathml,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn form(output: &str) -> ModelForm {
        ModelForm {
            output: output.into(),
            symbol: String::new(),
            output_unit: String::new(),
            s0_unit: String::new(),
            extra_terms: Vec::new(),
        }
    }

    #[test]
    fn the_analog_form_reads_as_in_8_3() {
        let e = equations(&form("analog"));
        assert_eq!(e[0].text, "S0·Vo = [I + D]·[1 + 10⁻⁶·εK]⁻¹");
        assert_eq!(e[1].text, "I = ωIRA + ωXRA·sin ΘY − ωYRA·sin ΘX");
        assert_eq!(e[3].text, "εK = εK0 + εT·ΔT + Sa·a");
        assert!(
            e[0].mathml
                .starts_with("<mrow><msub><mi>S</mi><mn>0</mn></msub>")
        );
    }

    #[test]
    fn the_ratiometric_form_carries_its_supply_ratio() {
        let e = equations(&form("ratiometric"));
        assert_eq!(
            e[0].text,
            "S0·(Vref/Vp)·Vo = [I + D]·[1 + 10⁻⁶·εK]⁻¹·[1 + Kr·(Vref/Vp)]"
        );
    }
}
