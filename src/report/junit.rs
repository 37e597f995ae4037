//! JUnit XML for CI dashboards: one `<testsuite>` per file, one `<testcase>` "load and schema" for
//! the findings tied to no requirement, and one `<testcase>` per row of the compliance matrix (Annex
//! C) carrying the findings about that requirement.

use std::fmt::Write as _;

use crate::check::FileReport;
use crate::diagnostic::{Diagnostic, Severity};
use crate::trace::{Status, TraceEntry};

/// The name of the test case that carries loading, schema and other findings tied to no requirement.
pub const LOAD_AND_SCHEMA: &str = "load and schema";

/// The JUnit report of a run. A test case fails when one of its findings is at least `fail_at`
/// (`Error` by default, `Warning` with `--deny warnings`), so the dashboard agrees with the exit
/// code; findings below it are listed in the case's `<system-out>`. A requirement marked not
/// applicable is a skipped case.
pub fn junit(reports: &[FileReport], fail_at: Severity) -> String {
    let suites: Vec<Suite> = reports.iter().map(|r| suite(r, fail_at)).collect();
    let tests: usize = suites.iter().map(|s| s.cases.len()).sum();
    let failures: usize = suites.iter().map(Suite::failures).sum();
    let skipped: usize = suites.iter().map(Suite::skipped).sum();
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<testsuites name=\"cvgspec check\" tests=\"{tests}\" failures=\"{failures}\" errors=\"0\" skipped=\"{skipped}\">"
    );
    for (report, s) in reports.iter().zip(&suites) {
        let _ = writeln!(
            out,
            "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{}\">",
            escape(&report.path),
            s.cases.len(),
            s.failures(),
            s.skipped()
        );
        for case in &s.cases {
            write_case(&mut out, &report.path, case, fail_at);
        }
        out.push_str("  </testsuite>\n");
    }
    out.push_str("</testsuites>\n");
    out
}

struct Case<'a> {
    name: String,
    findings: Vec<&'a Diagnostic>,
    skipped: Option<String>,
    failed: bool,
}

struct Suite<'a> {
    cases: Vec<Case<'a>>,
}

impl Suite<'_> {
    fn failures(&self) -> usize {
        self.cases.iter().filter(|c| c.failed).count()
    }
    fn skipped(&self) -> usize {
        self.cases.iter().filter(|c| c.skipped.is_some()).count()
    }
}

fn suite(report: &FileReport, fail_at: Severity) -> Suite<'_> {
    let mut cases = vec![Case {
        name: LOAD_AND_SCHEMA.to_owned(),
        findings: Vec::new(),
        skipped: None,
        failed: false,
    }];
    for e in &report.trace {
        cases.push(Case {
            name: case_name(e),
            findings: Vec::new(),
            skipped: (e.status == Status::NotApplicable).then(|| {
                e.reason.as_deref().map_or_else(
                    || "not applicable".to_owned(),
                    |r| format!("not applicable: {r}"),
                )
            }),
            failed: false,
        });
    }
    for d in &report.diagnostics {
        // The first clause the finding names that is a requirement of the matrix; else the file.
        let i = d
            .clauses
            .iter()
            .find_map(|c| report.trace.iter().position(|e| &e.requirement == c))
            .map_or(0, |i| i + 1);
        cases[i].findings.push(d);
    }
    for c in &mut cases {
        c.failed = c.findings.iter().any(|d| d.severity >= fail_at);
        if c.failed {
            c.skipped = None;
        }
    }
    Suite { cases }
}

fn case_name(e: &TraceEntry) -> String {
    if e.title.is_empty() {
        e.requirement.clone()
    } else {
        format!("{} {}", e.requirement, e.title)
    }
}

fn write_case(out: &mut String, path: &str, case: &Case, fail_at: Severity) {
    let _ = write!(
        out,
        "    <testcase name=\"{}\" classname=\"{}\"",
        escape(&case.name),
        escape(path)
    );
    if case.findings.is_empty() && case.skipped.is_none() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    let (failing, other): (Vec<&Diagnostic>, Vec<&Diagnostic>) =
        case.findings.iter().partition(|d| d.severity >= fail_at);
    if let Some(first) = failing.first() {
        let _ = writeln!(
            out,
            "      <failure message=\"{}\" type=\"{}\">{}</failure>",
            escape(&first.message),
            escape(first.code),
            escape(&lines(path, &failing))
        );
    }
    if let Some(reason) = &case.skipped {
        let _ = writeln!(out, "      <skipped message=\"{}\"/>", escape(reason));
    }
    if !other.is_empty() {
        let _ = writeln!(
            out,
            "      <system-out>{}</system-out>",
            escape(&lines(path, &other))
        );
    }
    out.push_str("    </testcase>\n");
}

/// One line per finding, in the `file:line:column: severity[code]: message` form compilers use.
fn lines(path: &str, findings: &[&Diagnostic]) -> String {
    let mut s = String::new();
    for d in findings {
        let at = d
            .location
            .filter(|l| l.line > 0)
            .map_or_else(String::new, |l| format!(":{}:{}", l.line, l.column));
        let clauses = if d.clauses.is_empty() {
            String::new()
        } else {
            format!(" (IEEE 1431-2004 {})", d.clauses.join(", "))
        };
        let _ = writeln!(
            s,
            "{path}{at}: {}[{}]: {}{clauses}",
            d.severity.as_str(),
            d.code,
            d.message
        );
    }
    s
}

/// Text for an XML 1.0 attribute or element: the five markup characters as entities, and characters
/// XML 1.0 forbids (C0 controls other than tab, newline and carriage return; U+FFFE, U+FFFF) as
/// U+FFFD, since they cannot be written even as character references.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if c < ' ' || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::escape;

    #[test]
    fn markup_and_forbidden_characters_are_escaped() {
        assert_eq!(escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&apos;");
        assert_eq!(escape("x\u{1}y\u{FFFF}"), "x\u{FFFD}y\u{FFFD}");
        assert_eq!(escape("tab\tnl\n"), "tab\tnl\n");
    }
}
