//! `cvgspec check`: loading, binding, traceability and the release rules, gathered into one report
//! per file.

pub mod consistency;
mod limits;
mod resonator;
pub mod rules;
pub mod simulate;
pub mod testability;

use serde::Serialize;

use crate::diagnostic::{self, Diagnostic, Severity};
use crate::spec::{self, Limits, Loaded, SourceFile};
use crate::trace::{self, TraceEntry};

/// How strict a check is.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    /// A release: every empty blank of an included, applicable clause is an error.
    pub release: bool,
    /// Loader budgets.
    pub limits: Limits,
}

/// The findings and the trace of one file.
#[derive(Debug, Serialize)]
pub struct FileReport {
    /// The path as given.
    pub path: String,
    /// Every finding, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
    /// The compliance matrix (empty when the file could not be bound).
    pub trace: Vec<TraceEntry>,
    /// The decision rule and every value stated in the qualified form, with its qualifiers.
    pub limits: limits::StatedLimits,
    /// The source, for printing snippets.
    #[serde(skip)]
    pub source: Option<SourceFile>,
}

impl FileReport {
    /// The worst severity found, if any.
    pub fn worst(&self) -> Option<Severity> {
        self.diagnostics.iter().map(|d| d.severity).max()
    }
}

/// Whether a finding stops `render`: without `--draft`, every error of the release check; with it,
/// only the errors that leave the document unreadable or its trace broken (yaml/, schema/, unit/,
/// trace/), not the analytic rules' findings about the stated values (consistency/, testability/),
/// which a draft may still carry.
pub fn stops_render(d: &Diagnostic, draft: bool) -> bool {
    d.severity == Severity::Error
        && !(draft && (d.code.starts_with("consistency/") || d.code.starts_with("testability/")))
}

/// Checks one file's bytes.
pub fn check(path: &str, bytes: &[u8], options: Options) -> FileReport {
    check_spec(path, bytes, options).0
}

/// Checks one file's bytes and keeps the bound specification (when the file binds), so `render`
/// writes from the very specification the check judged, loaded once.
pub fn check_spec(path: &str, bytes: &[u8], options: Options) -> (FileReport, Option<spec::Spec>) {
    let Loaded {
        source,
        spec,
        mut diagnostics,
    } = spec::load(path, bytes, options.limits);
    let mut trace_entries = Vec::new();
    let mut stated_limits = limits::StatedLimits::default();
    if let Some(spec) = &spec {
        let (entries, trace_diags) = trace::trace(spec);
        trace_entries = entries;
        diagnostics.extend(trace_diags);
        diagnostics.extend(resonator::check(spec));
        diagnostics.extend(consistency::check(spec));
        diagnostics.extend(testability::check(spec));
        if options.release {
            diagnostics.extend(rules::empty_blanks(spec));
            diagnostics.extend(limits::typical_only(spec));
        }
        stated_limits = limits::report(spec);
    }
    diagnostic::sort(&mut diagnostics);
    let report = FileReport {
        path: path.to_owned(),
        diagnostics,
        trace: trace_entries,
        limits: stated_limits,
        source,
    };
    (report, spec)
}
