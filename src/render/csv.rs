//! The compliance matrix as CSV (RFC 4180): a header row and one row per requirement, the same rows
//! as the `trace` of `check --format json`.

use super::compliance::Row;

const HEADER: [&str; 8] = [
    "requirement",
    "title",
    "stated value",
    "tests",
    "procedures",
    "classes",
    "status",
    "reason",
];

/// The matrix as CSV text, CRLF line ends as RFC 4180 prescribes.
pub fn matrix(rows: &[Row]) -> String {
    let mut out = String::new();
    line(&mut out, HEADER.iter().map(|h| (*h).to_owned()));
    for r in rows {
        let status = match serde_json::to_value(r.status) {
            Ok(serde_json::Value::String(s)) => s,
            _ => r.status_words.clone(),
        };
        line(
            &mut out,
            [
                r.requirement.clone(),
                r.title.clone(),
                r.stated.join("; "),
                r.tests.join(" "),
                r.procedures.join(" "),
                r.classes.join(" "),
                status,
                r.reason.clone(),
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

/// Quotes a field that holds a separator, a quote or a line break. A field a spreadsheet would
/// evaluate as a formula (leading `=`, `+`, `@`, or `-` not starting a number) gets a leading `'`
/// so the cell shows the writer's text instead of computing it.
fn field(s: &str) -> String {
    let formula = s.starts_with(['=', '+', '@'])
        || (s.starts_with('-') && s.len() > 1 && !s[1..].starts_with(|c: char| c.is_ascii_digit()));
    let s = if formula {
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
    fn fields_are_quoted_only_when_needed() {
        assert_eq!(field("5.3.1"), "5.3.1");
        assert_eq!(field("a, b"), "\"a, b\"");
        assert_eq!(field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(field("=1+1"), "'=1+1");
        assert_eq!(field("-40 .. 85 degC"), "-40 .. 85 degC");
    }
}
