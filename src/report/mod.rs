//! Printers of check reports: human (source snippets, as rustc and cargo print them), JSON, SARIF
//! 2.1.0 (code-scanning annotations) and JUnit XML (CI dashboards). They return text; only the CLI
//! writes it out.

mod junit;
mod sarif;

pub use junit::junit;
pub use sarif::sarif;

use annotate_snippets::{AnnotationKind, Group, Level, Origin, Renderer, Snippet};

use crate::check::FileReport;
use crate::diagnostic::{Diagnostic, Location, Severity};

/// Renders every finding of a file as annotated source snippets.
pub fn human(report: &FileReport, color: bool) -> String {
    let renderer = if color {
        Renderer::styled()
    } else {
        Renderer::plain()
    };
    let mut out = String::new();
    for d in &report.diagnostics {
        out.push_str(&renderer.render(&groups(report, d)));
        out.push_str("\n\n");
    }
    out
}

fn level(s: Severity) -> Level<'static> {
    match s {
        Severity::Error => Level::ERROR,
        Severity::Warning => Level::WARNING,
        Severity::Note => Level::NOTE,
    }
}

/// A byte range inside the text, clamped to character boundaries.
fn span(text: &str, loc: Location) -> std::ops::Range<usize> {
    let mut start = loc.byte_start.min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let mut end = (start + loc.byte_len.max(1)).min(line_end.max(start));
    while !text.is_char_boundary(end) {
        end += 1;
    }
    start..end
}

fn groups<'a>(report: &'a FileReport, d: &'a Diagnostic) -> Vec<Group<'a>> {
    let title = level(d.severity)
        .primary_title(d.message.as_str())
        .id(d.code);
    let mut group = match (&report.source, d.location) {
        (Some(src), Some(loc)) if loc.line > 0 => {
            let mut snippet = Snippet::source(src.text.as_str())
                .path(report.path.as_str())
                .annotation(
                    AnnotationKind::Primary
                        .span(span(&src.text, loc))
                        .label(d.path.as_deref().unwrap_or("")),
                );
            for r in &d.related {
                if r.location.line > 0 {
                    snippet = snippet.annotation(
                        AnnotationKind::Context
                            .span(span(&src.text, r.location))
                            .label(if r.label.is_empty() {
                                r.path.as_str()
                            } else {
                                r.label.as_str()
                            }),
                    );
                }
            }
            title.element(snippet)
        }
        (_, loc) => {
            let mut origin = Origin::path(report.path.as_str());
            if let Some(loc) = loc.filter(|l| l.line > 0) {
                origin = origin.line(loc.line).char_column(loc.column);
            }
            title.element(origin)
        }
    };
    if !d.clauses.is_empty() {
        group = group.element(
            Level::NOTE.message(format!("IEEE 1431-2004 clause {}", d.clauses.join(", "))),
        );
    }
    vec![group]
}

/// A one-line summary of a run.
pub fn summary(reports: &[FileReport]) -> String {
    let count = |s: Severity| {
        reports
            .iter()
            .flat_map(|r| &r.diagnostics)
            .filter(|d| d.severity == s)
            .count()
    };
    let plural = |n: usize, w: &str| format!("{n} {w}{}", if n == 1 { "" } else { "s" });
    format!(
        "{} checked: {}, {}",
        plural(reports.len(), "file"),
        plural(count(Severity::Error), "error"),
        plural(count(Severity::Warning), "warning")
    )
}

/// The JSON report: `{"files": [{"path", "diagnostics", "trace"}]}`.
pub fn json(reports: &[FileReport]) -> String {
    #[derive(serde::Serialize)]
    struct Out<'a> {
        files: &'a [FileReport],
    }
    let mut s = serde_json::to_string_pretty(&Out { files: reports })
        .expect("reports serialize: plain strings, numbers and lists");
    s.push('\n');
    s
}
