//! Findings about a specification: what is wrong, where, and which clauses of IEEE 1431-2004 say so.
//!
//! Every module that reads a document (`spec`, `trace`, `check`) reports through this one type; the
//! printers (human snippets, JSON) are in `report`.

use serde::Serialize;

/// How serious a finding is. Ordered so that `max` gives the worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Information for the writer; never fails a run.
    Note,
    /// Probably wrong, or rests on an assumption; fails only with `--deny warnings`.
    Warning,
    /// The document contradicts the standard or itself; fails the run.
    Error,
}

impl Severity {
    /// The lowercase word used in every output format.
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Note => "note",
            Severity::Warning => "warning",
            Severity::Error => "error",
        }
    }
}

/// A position in a source file: 1-based line and column counted in characters, plus the byte range
/// of the node so a printer can underline it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize)]
pub struct Location {
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// Byte offset of the start of the node in the source text.
    #[serde(skip)]
    pub byte_start: usize,
    /// Byte length of the node (at least 1 for printing).
    #[serde(skip)]
    pub byte_len: usize,
}

/// Another value that takes part in a finding.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Related {
    /// YAML path of the related value.
    pub path: String,
    /// Where it is.
    #[serde(flatten)]
    pub location: Location,
    /// What it has to do with the finding.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub label: String,
}

/// One finding.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagnostic {
    /// Stable kebab-case code grouped by family: `yaml/…`, `schema/…`, `unit/…`, `trace/…`.
    pub code: &'static str,
    /// How serious it is.
    pub severity: Severity,
    /// One or more sentences for the writer, with the numbers involved.
    pub message: String,
    /// The clauses of IEEE 1431-2004 involved, most specific first.
    pub clauses: Vec<String>,
    /// YAML path of the offending value, where there is one.
    pub path: Option<String>,
    /// Where the offending value is, where known.
    #[serde(flatten)]
    pub location: Option<Location>,
    /// Other values that take part.
    pub related: Vec<Related>,
}

impl Diagnostic {
    /// A finding with no clause, path or location yet; add them with the builder methods.
    pub fn new(code: &'static str, severity: Severity, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            code,
            severity,
            message: message.into(),
            clauses: Vec::new(),
            path: None,
            location: None,
            related: Vec::new(),
        }
    }

    /// An error finding.
    pub fn error(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(code, Severity::Error, message)
    }

    /// A warning finding.
    pub fn warning(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(code, Severity::Warning, message)
    }

    /// Names the clauses involved.
    pub fn clauses<I, S>(mut self, clauses: I) -> Diagnostic
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        for c in clauses {
            let c = c.into();
            if !self.clauses.contains(&c) {
                self.clauses.push(c);
            }
        }
        self
    }

    /// Points at the offending value.
    pub fn at(mut self, path: impl Into<String>, location: Location) -> Diagnostic {
        self.path = Some(path.into());
        self.location = Some(location);
        self
    }

    /// Points at a location that has no YAML path (a syntax error, the whole file).
    pub fn at_location(mut self, location: Location) -> Diagnostic {
        self.location = Some(location);
        self
    }

    /// Adds a related value.
    pub fn related(
        mut self,
        path: impl Into<String>,
        location: Location,
        label: impl Into<String>,
    ) -> Diagnostic {
        self.related.push(Related {
            path: path.into(),
            location,
            label: label.into(),
        });
        self
    }
}

/// Sorts findings into the order every printer uses: by position, then code, then message, so the
/// same document always gives the same output.
pub fn sort(diagnostics: &mut [Diagnostic]) {
    diagnostics.sort_by(|a, b| {
        let pos = |d: &Diagnostic| d.location.map(|l| (l.line, l.column)).unwrap_or((0, 0));
        pos(a)
            .cmp(&pos(b))
            .then_with(|| a.code.cmp(b.code))
            .then_with(|| a.message.cmp(&b.message))
    });
}
