//! SARIF 2.1.0 (OASIS Static Analysis Results Interchange Format): one run, the registry as the
//! driver's rules, one result per diagnostic. Code-scanning services show each result as an
//! annotation at its line.

use serde_json::{Value, json};

use crate::check::FileReport;
use crate::check::rules::{RULES, Rule};
use crate::diagnostic::{Diagnostic, Severity};

/// The schema every SARIF 2.1.0 log names.
const SCHEMA: &str = "https://json.schemastore.org/sarif-2.1.0.json";

/// The SARIF log of a run: `tool.driver.rules` is the whole registry (with the clauses each rule
/// enforces in its properties), `results` one entry per diagnostic, in file then position order.
pub fn sarif(reports: &[FileReport]) -> String {
    let results: Vec<Value> = reports
        .iter()
        .flat_map(|r| r.diagnostics.iter().map(move |d| result(&r.path, d)))
        .collect();
    let log = json!({
        "$schema": SCHEMA,
        "version": "2.1.0",
        "runs": [{
            "tool": {
                "driver": {
                    "name": "cvgspec",
                    "version": env!("CARGO_PKG_VERSION"),
                    "rules": RULES.iter().map(rule).collect::<Vec<_>>(),
                }
            },
            "columnKind": "unicodeCodePoints",
            "results": results,
        }]
    });
    let mut s = serde_json::to_string_pretty(&log).expect("a JSON value serializes");
    s.push('\n');
    s
}

/// A SARIF level (3.27.10): the three severities map one to one.
fn level(s: Severity) -> &'static str {
    match s {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Note => "note",
    }
}

/// The registry's clause text ("6.6", "Annex C", "" for file-format rules) as a list.
fn clause_list(clauses: &str) -> Vec<&str> {
    clauses
        .split(',')
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .collect()
}

/// A reportingDescriptor (3.49) for one registry rule.
fn rule(r: &Rule) -> Value {
    json!({
        "id": r.code,
        "shortDescription": { "text": r.summary },
        "defaultConfiguration": { "level": level(r.severity) },
        "properties": { "clauses": clause_list(r.clauses) },
    })
}

/// A result (3.27). A finding about the whole file (no line) is placed at line 1, column 1, so that
/// services that need a region still show it.
fn result(path: &str, d: &Diagnostic) -> Value {
    let (line, column) = d
        .location
        .filter(|l| l.line > 0)
        .map_or((1, 1), |l| (l.line, l.column.max(1)));
    let mut v = json!({
        "ruleId": d.code,
        "level": level(d.severity),
        "message": { "text": d.message },
        "locations": [{
            "physicalLocation": {
                "artifactLocation": { "uri": uri(path) },
                "region": { "startLine": line, "startColumn": column },
            }
        }],
        "properties": { "clauses": d.clauses, "path": d.path },
    });
    if let Some(i) = RULES.iter().position(|r| r.code == d.code) {
        v["ruleIndex"] = json!(i);
    }
    v
}

/// A path as a URI reference (RFC 3986): forward slashes, and every byte outside the unreserved
/// set and `/` percent-encoded. An absolute path becomes a `file://` URI; a relative one stays
/// relative to the directory the run started in (the repository root in CI).
fn uri(path: &str) -> String {
    let p = path.replace('\\', "/");
    let mut out = String::with_capacity(p.len());
    for b in p.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~' | b'/') {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    if p.starts_with('/') {
        format!("file://{out}")
    } else {
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_become_uri_references() {
        assert_eq!(uri("specs/a b.yaml"), "specs/a%20b.yaml");
        assert_eq!(uri("/tmp/x#1.yaml"), "file:///tmp/x%231.yaml");
        assert_eq!(uri("dir\\spec.yaml"), "dir/spec.yaml");
        assert_eq!(uri("é.yaml"), "%C3%A9.yaml");
    }

    #[test]
    fn registry_clauses_become_lists() {
        assert_eq!(clause_list(""), Vec::<&str>::new());
        assert_eq!(clause_list("Annex C"), vec!["Annex C"]);
        assert_eq!(clause_list("6.6, 6.2.1"), vec!["6.6", "6.2.1"]);
    }
}
