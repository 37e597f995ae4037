//! Numbers in data cells: a decimal point (the default) or a decimal comma (`--decimal ,`), never a
//! thousands separator. A cell that fails tells what it looks like, so a file written with a
//! locale's decimal comma is an error with its fix, not a wrong number.

use super::DataError;

/// The decimal separator of the numbers in a file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Decimal {
    /// `1.5`.
    #[default]
    Point,
    /// `1,5`.
    Comma,
}

impl Decimal {
    /// The separator character.
    pub fn char(self) -> char {
        match self {
            Decimal::Point => '.',
            Decimal::Comma => ',',
        }
    }
}

/// Why a cell is not a number, before it is located.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CellFault {
    Empty,
    NotANumber,
    DecimalComma,
    ThousandsSeparator,
    NonFinite,
}

impl CellFault {
    /// The located error for `cell` at `line` in `column`.
    pub fn locate(self, line: u64, column: &str, cell: &str) -> DataError {
        let (column, found) = (column.to_string(), cell.to_string());
        match self {
            CellFault::Empty => DataError::MissingCell { line, column },
            CellFault::NotANumber => DataError::NotANumber {
                line,
                column,
                found,
            },
            CellFault::DecimalComma => DataError::DecimalComma {
                line,
                column,
                found,
            },
            CellFault::ThousandsSeparator => DataError::ThousandsSeparator {
                line,
                column,
                found,
            },
            CellFault::NonFinite => DataError::NonFiniteCell {
                line,
                column,
                found,
            },
        }
    }
}

/// The finite number in `cell` (already trimmed), written with `decimal`.
pub fn parse_number(cell: &str, decimal: Decimal) -> Result<f64, CellFault> {
    if cell.is_empty() {
        return Err(CellFault::Empty);
    }
    let parsed = match decimal {
        Decimal::Point => cell.parse::<f64>().ok(),
        Decimal::Comma if cell.contains('.') => None,
        Decimal::Comma => {
            let mut s = cell.to_string();
            if let Some(i) = s.find(',') {
                s.replace_range(i..=i, ".");
            }
            s.parse::<f64>().ok()
        }
    };
    match parsed {
        Some(v) if v.is_finite() => Ok(v),
        Some(_) => Err(CellFault::NonFinite),
        None => Err(diagnose(cell, decimal)),
    }
}

/// What a cell that does not parse looks like: grouped digits (`1,234.5`, `1.234,5`, `1 234`,
/// `1'234`), a decimal comma under the point convention (`1,5`), or no number at all.
fn diagnose(cell: &str, decimal: Decimal) -> CellFault {
    let digits = cell.trim_start_matches(['+', '-']);
    let (mantissa, _) = split_exponent(digits);
    let (int, frac) = match mantissa.rsplit_once(decimal.char()) {
        Some((i, f)) => (i, Some(f)),
        None => (mantissa, None),
    };
    let all_digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let frac_ok = frac.is_none_or(|f| f.is_empty() || all_digits(f));
    for sep in [',', '.', ' ', '\'', '_', '\u{a0}', '\u{202f}'] {
        if sep == decimal.char() || !int.contains(sep) {
            continue;
        }
        let groups: Vec<&str> = int.split(sep).collect();
        let grouped = groups[0].len() <= 3
            && all_digits(groups[0])
            && !groups[0].starts_with('0')
            && groups[1..].iter().all(|g| g.len() == 3 && all_digits(g));
        if grouped && frac_ok {
            // `1,234` under the point convention could be either; `1,5` or `0,25` only a decimal comma
            return CellFault::ThousandsSeparator;
        }
    }
    if decimal == Decimal::Point
        && let Some((i, f)) = mantissa.split_once(',')
        && (i.is_empty() || all_digits(i))
        && all_digits(f)
    {
        return CellFault::DecimalComma;
    }
    CellFault::NotANumber
}

/// The mantissa and exponent parts of a number's text (`1,5e-3` → `1,5`, `-3`).
fn split_exponent(s: &str) -> (&str, Option<&str>) {
    match s.find(['e', 'E']) {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_both_conventions() {
        assert_eq!(parse_number("1.5", Decimal::Point), Ok(1.5));
        assert_eq!(parse_number("-2.5e-3", Decimal::Point), Ok(-2.5e-3));
        assert_eq!(parse_number("1,5", Decimal::Comma), Ok(1.5));
        assert_eq!(parse_number("-0,25e2", Decimal::Comma), Ok(-25.0));
        assert_eq!(parse_number("7", Decimal::Comma), Ok(7.0));
    }

    #[test]
    fn names_what_a_bad_cell_looks_like() {
        use CellFault::*;
        let p = |c| parse_number(c, Decimal::Point).unwrap_err();
        let c = |s| parse_number(s, Decimal::Comma).unwrap_err();
        assert_eq!(p("1,5"), DecimalComma);
        assert_eq!(p("-0,001"), DecimalComma);
        assert_eq!(p("1,234.5"), ThousandsSeparator);
        assert_eq!(p("1,234"), ThousandsSeparator);
        assert_eq!(p("12 345"), ThousandsSeparator);
        assert_eq!(p("1'234.5"), ThousandsSeparator);
        assert_eq!(c("1.234,5"), ThousandsSeparator);
        assert_eq!(c("1.5"), NotANumber);
        assert_eq!(p("abc"), NotANumber);
        assert_eq!(p("1,2,3"), NotANumber);
        assert_eq!(p(""), Empty);
        assert_eq!(p("NaN"), NonFinite);
        assert_eq!(p("inf"), NonFinite);
        assert_eq!(p("1e999"), NonFinite);
    }
}
