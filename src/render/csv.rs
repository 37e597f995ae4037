//! The compliance matrix as CSV (RFC 4180): a header row and one row per requirement, the same
//! rows as the matrix document, with the supplier's columns empty. Every cell a spreadsheet could
//! take for a formula (a leading `=`, `+`, `-`, `@`, TAB or CR) is prefixed with `'`, so the cell
//! shows the text instead of computing it; the tool writes no bare numbers, so none is exempt.

use super::compliance::{MatrixRow, SUPPLIER_COLUMNS, status_text};

const HEADER: [&str; 9] = [
    "requirement",
    "title",
    "stated value",
    "verification",
    "tests",
    "procedures",
    "classes",
    "status",
    "status text",
];

/// The matrix as CSV text, CRLF line ends as RFC 4180 prescribes.
pub fn matrix(rows: &[MatrixRow]) -> String {
    let mut out = String::new();
    line(
        &mut out,
        HEADER
            .iter()
            .chain(SUPPLIER_COLUMNS.iter())
            .map(|h| (*h).to_owned()),
    );
    for r in rows {
        let status = match serde_json::to_value(r.status) {
            Ok(serde_json::Value::String(s)) => s,
            _ => r.status.words().to_owned(),
        };
        line(
            &mut out,
            [
                r.requirement.clone(),
                r.title.clone(),
                r.stated.join("; "),
                r.verification.clone(),
                r.tests.join(" "),
                r.procedures.join(" "),
                r.classes.join(" "),
                status,
                status_text(r),
                String::new(),
                String::new(),
                String::new(),
            ],
        );
    }
    out
}

fn line(out: &mut String, fields: impl IntoIterator<Item = String>) {
    for (i, f) in fields.into_iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str(&field(&f));
    }
    out.push_str("\r\n");
}

/// Neutralises a formula-looking cell, then quotes a field that holds a separator, a quote or a
/// line break.
fn field(s: &str) -> String {
    let s = if s.starts_with(['=', '+', '-', '@', '\t', '\r']) {
        format!("'{s}")
    } else {
        s.to_owned()
    };
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::field;

    #[test]
    fn fields_are_quoted_only_when_needed_and_formulas_neutralised() {
        assert_eq!(field("5.3.1"), "5.3.1");
        assert_eq!(field("a, b"), "\"a, b\"");
        assert_eq!(field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(field("=1+1"), "'=1+1");
        assert_eq!(field("-1+cmd|' /C calc'!A0"), "'-1+cmd|' /C calc'!A0");
        assert_eq!(field("\tx"), "'\tx");
        assert_eq!(field("−40 °C to +85 °C"), "−40 °C to +85 °C");
    }
}
