//! `cvgspec catalog`: prints the IEEE 1431-2004 catalog (clauses, blanks, Annex C) or its notes.

use std::fmt::Write as _;
use std::io::Write as _;
use std::process::ExitCode;

use clap::{Args, ValueEnum};
use serde::Serialize;

use crate::standard::{Blank, BlankKind, Catalog, Note, Required, catalog};

/// Output format of `cvgspec catalog`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// A readable indented outline.
    #[default]
    Human,
    /// One JSON object.
    Json,
}

/// Print the IEEE 1431-2004 catalog: every clause with its blanks, kinds, units and YAML paths, and
/// the Annex C compliance matrix.
#[derive(Debug, Args)]
pub struct CatalogArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Human)]
    pub format: Format,
    /// Print the standard's inconsistencies and how cvgspec resolves them instead of the catalog.
    #[arg(long)]
    pub notes: bool,
}

#[derive(Serialize)]
struct NotesJson<'a> {
    notes: &'a [Note],
}

/// Runs `cvgspec catalog`.
pub fn run(args: &CatalogArgs) -> ExitCode {
    let cat = catalog();
    let text = match (args.notes, args.format) {
        (false, Format::Human) => outline(cat),
        (true, Format::Human) => notes(&cat.notes),
        (false, Format::Json) => json(cat),
        (true, Format::Json) => json(&NotesJson { notes: &cat.notes }),
    };
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that closed the pipe early (`| head`) is not an error.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(_) => ExitCode::from(super::EXIT_USAGE),
    }
}

fn json<T: Serialize>(value: &T) -> String {
    // The catalog types serialize to plain JSON objects; serde_json cannot fail on them.
    let mut s = serde_json::to_string_pretty(value).unwrap_or_default();
    s.push('\n');
    s
}

fn kind_name(kind: BlankKind) -> &'static str {
    match kind {
        BlankKind::Value => "value",
        BlankKind::Range => "range",
        BlankKind::Tolerance => "tolerance",
        BlankKind::Statistic => "statistic",
        BlankKind::UnitChoice => "unit-choice",
        BlankKind::Choice => "choice",
        BlankKind::Text => "text",
        BlankKind::DrawingReference => "drawing-reference",
        BlankKind::ClauseReference => "clause-reference",
    }
}

fn alternatives(list: &[String], open: bool) -> String {
    let mut items: Vec<&str> = list.iter().map(String::as_str).collect();
    if open {
        items.push("____");
    }
    items.join(", ")
}

fn blank_line(b: &Blank) -> String {
    let mut s = format!("{} ({}", b.name, kind_name(b.kind));
    if !b.units.is_empty() || b.open_unit {
        let _ = write!(s, "; [{}]", alternatives(&b.units, b.open_unit));
    }
    if !b.tolerance_units.is_empty() || b.open_tolerance_unit {
        let _ = write!(
            s,
            " ± [{}]",
            alternatives(&b.tolerance_units, b.open_tolerance_unit)
        );
    }
    if !b.choices.is_empty() || b.open_choice {
        let _ = write!(s, "; {{{}}}", alternatives(&b.choices, b.open_choice));
    }
    let _ = write!(s, ") {}", b.path);
    if b.required != Required::Always {
        let _ = write!(s, "  release: {}", b.required);
    }
    s
}

/// The human outline: clauses indented by depth, then Annex C and the short lists.
fn outline(cat: &Catalog) -> String {
    let mut s = format!("{}\n", cat.standard);
    let mut part = None;
    for c in &cat.clauses {
        if part != Some(c.part) {
            part = Some(c.part);
            let heading = match c.part {
                crate::standard::Part::I => "Part I — Specification format",
                crate::standard::Part::II => "Part II — Test procedure",
                crate::standard::Part::Project => "Project parameters (not part of the standard)",
            };
            let _ = writeln!(s, "\n{heading}");
        }
        let depth = if c.id.starts_with("X.") {
            0
        } else {
            c.id.matches('.').count()
        };
        let indent = "  ".repeat(depth + 1);
        let _ = write!(s, "{indent}{} {}", c.id, c.title);
        if let Some(p) = &c.path {
            let _ = write!(s, "  [{p}]");
        }
        if let Some(p) = &c.procedure {
            let _ = write!(s, "  -> {p}");
        }
        s.push('\n');
        for b in &c.blanks {
            let _ = writeln!(s, "{indent}    - {}", blank_line(b));
        }
    }
    let _ = writeln!(s, "\nAnnex C — Compliance matrix");
    for r in &cat.compliance {
        if r.tests.is_empty() {
            let _ = writeln!(s, "  {}  N/A", r.requirement);
        } else {
            let _ = writeln!(
                s,
                "  {}  {}  ({})",
                r.requirement,
                r.tests.join(", "),
                r.procedures.join(", ")
            );
        }
    }
    let _ = writeln!(s, "\nTrace links added to Annex C (see --notes)");
    for l in &cat.trace_links {
        let _ = writeln!(
            s,
            "  {}  {}  ({})",
            l.requirement,
            l.tests.join(", "),
            l.procedures.join(", ")
        );
    }
    let _ = writeln!(
        s,
        "\n6.2.1 — Usual acceptance tests\n  {}",
        cat.acceptance_tests.join(", ")
    );
    let _ = writeln!(s, "\n6.1 — Test classes");
    for t in &cat.test_classes {
        let _ = writeln!(s, "  {} ({}) {}", t.id, t.clause, t.title);
    }
    let _ = writeln!(s, "\n8.3 — Model equation forms");
    for m in &cat.model_forms {
        let _ = writeln!(
            s,
            "  {}: output {} [{}], S0 [{}]{}",
            m.output,
            m.symbol,
            m.output_unit,
            m.s0_unit,
            if m.extra_terms.is_empty() {
                String::new()
            } else {
                format!(", with {}", m.extra_terms.join(", "))
            }
        );
    }
    s
}

/// The human list of notes.
fn notes(notes: &[Note]) -> String {
    let mut s = String::new();
    for (i, n) in notes.iter().enumerate() {
        let _ = writeln!(
            s,
            "{}. [{}]\n   Issue: {}\n   Resolution: {}\n",
            i + 1,
            n.clauses.join(", "),
            n.issue,
            n.resolution
        );
    }
    s
}
