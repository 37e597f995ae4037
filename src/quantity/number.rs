//! Numbers as the writer wrote them, and formatting of computed values.

use std::fmt;

use super::error::QuantityError;

/// A number as the writer wrote it: keeps its text so "0.30" prints as "0.30", not 0.3 or float noise.
#[derive(Clone, Debug, PartialEq)]
pub struct Number {
    pub value: f64,
    pub text: String,
}

impl Number {
    /// Parses a plain decimal with optional sign and exponent ("490", "-0.5", "+.5", "1e-3", "1.5E6").
    /// The Unicode minus sign is accepted and written back as "-". NaN, infinities, hexadecimal and
    /// values that overflow a double are rejected.
    pub fn parse(s: &str) -> Result<Number, QuantityError> {
        let t = s.trim();
        let len = scan(t);
        if len == 0 || len != t.len() {
            return Err(not_a_number(t));
        }
        let text = t.replace('−', "-");
        let value: f64 = text.parse().map_err(|_| QuantityError::NotANumber {
            found: t.to_string(),
        })?;
        if !value.is_finite() {
            return Err(QuantityError::NotFinite {
                found: t.to_string(),
            });
        }
        Ok(Number { value, text })
    }

    /// A number computed rather than written: its text is the shortest that parses back to `value`.
    pub fn from_value(value: f64) -> Number {
        Number {
            value,
            text: format_shortest(value),
        }
    }

    /// The number with its sign flipped, text included ("490" → "-490", "-2" → "2").
    pub fn negated(&self) -> Number {
        let text = match self.text.strip_prefix('-') {
            Some(rest) => rest.to_string(),
            None => format!("-{}", self.text.strip_prefix('+').unwrap_or(&self.text)),
        };
        Number {
            value: -self.value,
            text,
        }
    }
}

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

/// The error for text that is not a number: NaN and infinity words are named as such.
pub(crate) fn not_a_number(t: &str) -> QuantityError {
    let word: String = t
        .trim_start_matches(['+', '-', '−'])
        .chars()
        .take_while(char::is_ascii_alphabetic)
        .collect::<String>()
        .to_ascii_lowercase();
    let found = t.split_whitespace().next().unwrap_or("").to_string();
    if matches!(word.as_str(), "nan" | "inf" | "infinity") {
        QuantityError::NotFinite { found }
    } else {
        QuantityError::NotANumber { found }
    }
}

/// Length in bytes of the longest prefix of `t` that is a decimal number
/// (`[+-−]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?`), or 0.
pub(crate) fn scan(t: &str) -> usize {
    let b = t.as_bytes();
    let mut i = 0;
    if t.starts_with('−') {
        i = '−'.len_utf8();
    } else if matches!(b.first(), Some(b'+' | b'-')) {
        i = 1;
    }
    let int_begin = i;
    while b.get(i).is_some_and(u8::is_ascii_digit) {
        i += 1;
    }
    let mut digits = i - int_begin;
    if b.get(i) == Some(&b'.') && b.get(i + 1) != Some(&b'.') {
        let frac_begin = i + 1;
        let mut j = frac_begin;
        while b.get(j).is_some_and(u8::is_ascii_digit) {
            j += 1;
        }
        digits += j - frac_begin;
        if digits > 0 {
            i = j;
        }
    }
    if digits == 0 {
        return 0;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        let mut j = i + 1;
        if matches!(b.get(j), Some(b'+' | b'-')) {
            j += 1;
        }
        let exp_begin = j;
        while b.get(j).is_some_and(u8::is_ascii_digit) {
            j += 1;
        }
        if j > exp_begin {
            i = j;
        }
    }
    i
}

/// The shortest decimal text that parses back to exactly `v` (Rust's float formatting is shortest
/// round-trip, Steele & White / Ryu style): plain notation for magnitudes from 1e-5 to below 1e16,
/// exponent notation ("1e-7", "2.5e20") outside, so no value prints as a long run of zeros.
pub fn format_shortest(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-5..1e16).contains(&a) || !a.is_finite() {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// `v` rounded to `digits` significant digits (1 to 17), plain where the exponent allows, for output
/// of computed estimates: `format_sig(0.1 + 0.2, 3)` is "0.300", `format_sig(123456.0, 2)` is "1.2e5".
pub fn format_sig(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let digits = digits.clamp(1, 17);
    let sci = format!("{:.*e}", digits - 1, v);
    let exp: i32 = sci
        .rsplit_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    let decimals = digits as i32 - 1 - exp;
    if (-5..16).contains(&exp) && decimals >= 0 {
        format!("{:.*}", decimals as usize, v)
    } else {
        sci
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scan_finds_the_number_prefix() {
        assert_eq!(scan("490 deg/s"), 3);
        assert_eq!(scan("-1.5e-3rad"), 7);
        assert_eq!(scan("5e"), 1);
        assert_eq!(scan(".5"), 2);
        assert_eq!(scan("5."), 2);
        assert_eq!(scan("-40..85"), 3);
        assert_eq!(scan("."), 0);
        assert_eq!(scan("-"), 0);
        assert_eq!(scan("deg"), 0);
    }

    #[test]
    fn format_sig_rounds_to_significant_digits() {
        assert_eq!(format_sig(0.1 + 0.2, 3), "0.300");
        assert_eq!(format_sig(9.996, 3), "10.0");
        assert_eq!(format_sig(123456.0, 2), "1.2e5");
        assert_eq!(format_sig(1.5e-7, 2), "1.5e-7");
        assert_eq!(format_sig(-2.0, 1), "-2");
    }

    #[test]
    fn format_shortest_round_trips() {
        assert_eq!(format_shortest(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(format_shortest(1e-7), "1e-7");
        assert_eq!(format_shortest(490.0), "490");
        assert_eq!(format_shortest(2.5e20), "2.5e20");
    }
}
