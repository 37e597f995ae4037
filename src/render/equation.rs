//! The 8.3 model equation as an equation: each output form with the inertial input I, the drift
//! rate D and the scale factor error εK it is written in, as MathML for HTML and a linear form for
//! Markdown. The symbols are the standard's (8.3); the layout is this module's. Also the equations
//! of the clause-12 results reductions (12.9.4.1, 12.11.4.1.2, 12.12.4.1).

use super::model::Equation;
use crate::standard::ModelForm;
use crate::standard::procedures::ResultsEquation;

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
    /// A fraction: numerator over denominator.
    Frac(Box<M>, Box<M>),
    /// A square root.
    Sqrt(Box<M>),
    /// An operator with limits below and above (a sum from k = 1 to M − 2n).
    UnderOver(&'static str, Box<M>, Box<M>),
}

use M::{Frac, Id, Num, Op, Row, Sqrt, Sub, Sup, UnderOver};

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
            Frac(n, d) => {
                out.push_str("<mfrac>");
                n.mathml(out);
                d.mathml(out);
                out.push_str("</mfrac>");
            }
            Sqrt(x) => {
                out.push_str("<msqrt>");
                x.mathml(out);
                out.push_str("</msqrt>");
            }
            UnderOver(op, under, over) => {
                out.push_str(&format!("<munderover><mo>{op}</mo>"));
                under.mathml(out);
                over.mathml(out);
                out.push_str("</munderover>");
            }
        }
    }

    /// One symbol (with its index or power): needs no brackets in a linear fraction.
    fn simple(&self) -> bool {
        match self {
            Id(_) | Num(_) => true,
            Sub(base, _) | Sup(base, _) => matches!(**base, Id(_) | Num(_)),
            _ => false,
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
            Frac(n, d) => {
                for (i, part) in [n, d].into_iter().enumerate() {
                    if i == 1 {
                        out.push('/');
                    }
                    if part.simple() {
                        part.text(out);
                    } else {
                        out.push('(');
                        part.text(out);
                        out.push(')');
                    }
                }
            }
            Sqrt(x) => {
                out.push_str("√(");
                x.text(out);
                out.push(')');
            }
            UnderOver(op, under, over) => {
                out.push_str(op);
                out.push('[');
                under.text(out);
                out.push_str(" … ");
                over.text(out);
                out.push_str("] ");
            }
        }
    }
}

/// An expression tree as an [`Equation`].
fn equation(items: Vec<M>) -> Equation {
    let row = Row(items);
    let mut mathml = String::new();
    row.mathml(&mut mathml);
    let mut text = String::new();
    row.text(&mut text);
    Equation {
        text: text.replace('\u{2061}', " "),
        mathml,
    }
}

fn b(m: M) -> Box<M> {
    Box::new(m)
}

fn sq(m: M) -> M {
    Sup(b(m), "2")
}

/// The equations of a results reduction: 12.9.4.1 the least-squares scale factor (slope,
/// intercept and the residuals 12.9.4.2.1 judges), 12.11.4.1.2 the Allan variance and the fit of
/// the random drift coefficients, 12.12.4.1 the misalignment from the two rate signs.
pub fn results(which: ResultsEquation) -> Vec<Equation> {
    let sum = || Op("∑");
    let om = || sub("Ω", "i");
    let o = || sub("O", "i");
    match which {
        ResultsEquation::LeastSquares => {
            let slope = vec![
                Id("S"),
                Op("="),
                Frac(
                    b(Row(vec![
                        Id("n"),
                        Op(TIMES),
                        sum(),
                        om(),
                        Op(TIMES),
                        o(),
                        Op("−"),
                        sum(),
                        om(),
                        Op(TIMES),
                        sum(),
                        o(),
                    ])),
                    b(Row(vec![
                        Id("n"),
                        Op(TIMES),
                        sum(),
                        sq(om()),
                        Op("−"),
                        sq(Row(vec![Op("("), sum(), om(), Op(")")])),
                    ])),
                ),
            ];
            let intercept = vec![
                Id("b"),
                Op("="),
                Frac(
                    b(Row(vec![
                        sum(),
                        o(),
                        Op("−"),
                        Id("S"),
                        Op(TIMES),
                        sum(),
                        om(),
                    ])),
                    b(Id("n")),
                ),
            ];
            let residual = vec![
                sub("ε", "i"),
                Op("="),
                o(),
                Op("−"),
                Id("S"),
                Op(TIMES),
                om(),
                Op("−"),
                Id("b"),
            ];
            vec![equation(slope), equation(intercept), equation(residual)]
        }
        ResultsEquation::AllanVariance => {
            let theta = |s: &'static str| sub("θ", s);
            let avar = || Row(vec![sq(Id("σ")), Op("("), Id("τ"), Op(")")]);
            let estimate = vec![
                avar(),
                Op("="),
                Frac(
                    b(Num("1")),
                    b(Row(vec![
                        Num("2"),
                        Op(TIMES),
                        sq(Id("τ")),
                        Op(TIMES),
                        Op("("),
                        Id("M"),
                        Op("−"),
                        Num("2"),
                        Id("n"),
                        Op(")"),
                    ])),
                ),
                Op(TIMES),
                UnderOver(
                    "∑",
                    b(Row(vec![Id("k"), Op("="), Num("1")])),
                    b(Row(vec![Id("M"), Op("−"), Num("2"), Id("n")])),
                ),
                sq(Row(vec![
                    Op("("),
                    theta("k+2n"),
                    Op("−"),
                    Num("2"),
                    theta("k+n"),
                    Op("+"),
                    theta("k"),
                    Op(")"),
                ])),
            ];
            let cluster = vec![Id("τ"), Op("="), Id("n"), Op(TIMES), sub("T", "0")];
            let fit = vec![
                avar(),
                Op("="),
                Frac(
                    b(Row(vec![sq(Id("R")), Op(TIMES), sq(Id("τ"))])),
                    b(Num("2")),
                ),
                Op("+"),
                Frac(b(Row(vec![sq(Id("K")), Op(TIMES), Id("τ")])), b(Num("3"))),
                Op("+"),
                sq(Id("B")),
                Op(TIMES),
                Frac(
                    b(Row(vec![
                        Num("2"),
                        Op(TIMES),
                        Id("ln"),
                        Op("\u{2061}"),
                        Num("2"),
                    ])),
                    b(Id("π")),
                ),
                Op("+"),
                Frac(b(sq(Id("N"))), b(Id("τ"))),
                Op("+"),
                Frac(
                    b(Row(vec![Num("3"), Op(TIMES), sq(Id("Q"))])),
                    b(sq(Id("τ"))),
                ),
            ];
            vec![equation(estimate), equation(cluster), equation(fit)]
        }
        ResultsEquation::Misalignment => {
            let delta = vec![
                sub("δ", "1,2"),
                Op("="),
                Frac(
                    b(Row(vec![sub("Ω", "pos"), Op("−"), sub("Ω", "neg")])),
                    b(Row(vec![Num("2"), Op(TIMES), Id("S"), Op(TIMES), Id("θ̇")])),
                ),
            ];
            let alpha = vec![
                Id("α"),
                Op("="),
                Sup(b(Id("sin")), "−1"),
                Op("\u{2061}"),
                Sqrt(b(Row(vec![sq(sub("δ", "1")), Op("+"), sq(sub("δ", "2"))]))),
            ];
            vec![equation(delta), equation(alpha)]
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
        .map(equation)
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
