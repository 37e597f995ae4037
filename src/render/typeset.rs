//! Values as a typeset document prints them: the writer's digits kept, a true minus sign, powers of
//! ten as "1 × 10⁻⁹", units in their symbols ("°/h", "µrad", "(°/h)/g²"), ranges as "−40 °C to
//! +85 °C", tolerances with "±", statistics and enumerations as words ("1σ", "human body model",
//! "−3 dB gain"). The SI values inside are untouched: this is only how the writer's text is shown.

use crate::quantity::{Number, Quantity, Range, Statistic, Tolerance, Unit};
use crate::spec::BlankValue;
use crate::standard::{Blank, BlankKind};

/// A filled blank's value, typeset. A choice of the blank's own list prints as words; open text
/// prints as the writer wrote it.
pub fn value(blank: &Blank, v: &BlankValue) -> String {
    match v {
        BlankValue::Quantity(q) => quantity(q),
        BlankValue::Number(_, text) => number_text(text),
        BlankValue::Range(r) => range(r),
        BlankValue::Tolerance(t) => tolerance(t),
        BlankValue::Statistic(s) => statistic(*s).to_owned(),
        BlankValue::Text(t) if blank.kind == BlankKind::Choice && blank.choices.contains(t) => {
            enumeration(t)
        }
        BlankValue::Text(t) => t.clone(),
    }
}

/// A number from its written text: "−40", "1 × 10⁻⁹", "2.5 × 10⁶"; digits as written.
pub fn number_text(text: &str) -> String {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], Some(&text[i + 1..])),
        None => (text, None),
    };
    let mut out = minus(mantissa);
    if let Some(e) = exponent {
        let e = e.trim_start_matches('+');
        let (sign, digits) = match e.strip_prefix('-') {
            Some(d) => ("⁻", d.trim_start_matches('0')),
            None => ("", e.trim_start_matches('0')),
        };
        let digits = if digits.is_empty() { "0" } else { digits };
        out.push_str(&format!(" × 10{sign}{}", superscript(digits)));
    }
    out
}

/// A number.
pub fn number(n: &Number) -> String {
    number_text(&n.text)
}

/// A quantity: the number, then the unit symbol after a space ("25 °/h", "0.5 µrad"); a plain
/// degree, minute or second of arc follows the number directly ("0.5°").
pub fn quantity(q: &Quantity) -> String {
    with_unit(&number(&q.number), &q.unit)
}

fn with_unit(number: &str, unit: &Unit) -> String {
    if unit.is_one() {
        return number.to_owned();
    }
    let symbol = unit.unicode();
    if matches!(symbol, "°" | "′" | "″") {
        format!("{number}{symbol}")
    } else {
        format!("{number} {symbol}")
    }
}

/// A range: "±490 °/s" when symmetric about zero, "−40 °C to +85 °C" when it spans zero, "10 Hz to
/// 2000 Hz" otherwise.
pub fn range(r: &Range) -> String {
    let (low, high) = (&r.low, &r.high);
    if low.unit == high.unit && low.number.value < 0.0 && low.number.value == -high.number.value {
        let h = number(&high.number);
        return format!("±{}", with_unit(h.trim_start_matches('+'), &high.unit));
    }
    let spans = low.number.value < 0.0 && high.number.value > 0.0;
    let mut h = number(&high.number);
    if spans && !h.starts_with('+') {
        h.insert(0, '+');
    }
    format!(
        "{} to {}",
        with_unit(&number(&low.number), &low.unit),
        with_unit(&h, &high.unit)
    )
}

/// A tolerance: "0 ± 20 °/h", "23 +2/−1 °C", "10 (°/s)/V ± 500 ppm".
pub fn tolerance(t: &Tolerance) -> String {
    let same = t.plus.unit == t.nominal.unit && t.minus.unit == t.nominal.unit;
    let symmetric = t.plus == t.minus;
    let n = number(&t.nominal.number);
    let p = number(&t.plus.number);
    let m = number(&t.minus.number);
    match (same, symmetric) {
        (true, true) => with_unit(&format!("{n} ± {p}"), &t.nominal.unit),
        (true, false) => with_unit(&format!("{n} +{p}/−{m}"), &t.nominal.unit),
        (false, true) => format!("{} ± {}", quantity(&t.nominal), quantity(&t.plus)),
        (false, false) => format!(
            "{} +{}/−{}",
            quantity(&t.nominal),
            quantity(&t.plus),
            quantity(&t.minus)
        ),
    }
}

/// A statistic in words: "maximum", "1σ", "peak-to-peak", "maximum spread".
pub fn statistic(s: Statistic) -> &'static str {
    match s {
        Statistic::Maximum => "maximum",
        Statistic::Minimum => "minimum",
        Statistic::Typical => "typical",
        Statistic::Mean => "mean",
        Statistic::OneSigma => "1σ",
        Statistic::TwoSigma => "2σ",
        Statistic::ThreeSigma => "3σ",
        Statistic::PeakToPeak => "peak-to-peak",
        Statistic::Rms => "rms",
        Statistic::MaximumSpread => "maximum spread",
    }
}

/// A kebab-case choice as words: "human-body-model" → "human body model", "minus-3-db-gain" →
/// "−3 dB gain", "minus-90-deg-phase" → "−90° phase", "plus-minus" → "±", axis names in capitals.
pub fn enumeration(choice: &str) -> String {
    let words: Vec<&str> = choice.split('-').collect();
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < words.len() {
        let w = words[i];
        let next = words.get(i + 1).copied();
        match (w, next) {
            ("plus", Some("minus")) => {
                out.push("±".to_owned());
                i += 1;
            }
            ("minus", Some(n)) if n.parse::<f64>().is_ok() => {
                out.push(format!("−{n}"));
                i += 1;
            }
            ("deg", _)
                if out
                    .last()
                    .is_some_and(|p| p.ends_with(|c: char| c.is_ascii_digit())) =>
            {
                if let Some(p) = out.last_mut() {
                    p.push('°');
                }
            }
            ("db", _) => out.push("dB".to_owned()),
            ("ira" | "xra" | "yra" | "esd" | "emi", _) => out.push(w.to_ascii_uppercase()),
            ("non", Some(n)) => {
                out.push(format!("non-{n}"));
                i += 1;
            }
            _ => out.push(w.to_owned()),
        }
        i += 1;
    }
    out.join(" ")
}

/// The text with an ASCII hyphen-minus before a digit or a decimal point turned into a minus sign.
fn minus(text: &str) -> String {
    match text.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => text.to_owned(),
    }
}

/// Digits and a minus sign as superscripts ("−6" → "⁻⁶").
pub fn superscript(digits: &str) -> String {
    digits
        .chars()
        .map(|c| match c {
            '−' | '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_digits_with_a_true_minus_and_powers_of_ten() {
        assert_eq!(number_text("-40"), "−40");
        assert_eq!(number_text("0.30"), "0.30");
        assert_eq!(number_text("1e-9"), "1 × 10⁻⁹");
        assert_eq!(number_text("2.5E6"), "2.5 × 10⁶");
        assert_eq!(number_text("-1.5e+03"), "−1.5 × 10³");
    }

    #[test]
    fn quantities_ranges_and_tolerances_print_as_typeset() {
        let q = Quantity::parse("25 deg/h").unwrap();
        assert_eq!(quantity(&q), "25 °/h");
        assert_eq!(quantity(&Quantity::parse("5 urad").unwrap()), "5 µrad");
        assert_eq!(quantity(&Quantity::parse("1e-9 s").unwrap()), "1 × 10⁻⁹ s");
        assert_eq!(
            range(&Range::parse("-40 .. 85 degC").unwrap()),
            "−40 °C to +85 °C"
        );
        assert_eq!(range(&Range::parse("±490 deg/s").unwrap()), "±490 °/s");
        assert_eq!(
            range(&Range::parse("10 .. 2000 Hz").unwrap()),
            "10 Hz to 2000 Hz"
        );
        assert_eq!(
            tolerance(&Tolerance::parse("0 ± 20 deg/h").unwrap()),
            "0 ± 20 °/h"
        );
        assert_eq!(
            tolerance(&Tolerance::parse("23 +2/-1 degC").unwrap()),
            "23 +2/−1 °C"
        );
    }

    #[test]
    fn enumerations_read_as_words() {
        assert_eq!(enumeration("human-body-model"), "human body model");
        assert_eq!(enumeration("minus-3-db-gain"), "−3 dB gain");
        assert_eq!(enumeration("minus-90-deg-phase"), "−90° phase");
        assert_eq!(enumeration("plus-minus"), "±");
        assert_eq!(
            enumeration("inertial-measurement-unit"),
            "inertial measurement unit"
        );
        assert_eq!(
            enumeration("survival-non-operating"),
            "survival non-operating"
        );
        assert_eq!(enumeration("ira"), "IRA");
        assert_eq!(statistic(Statistic::OneSigma), "1σ");
    }
}
