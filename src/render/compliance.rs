//! The context of the compliance matrix: the Annex C rows of this document as the trace derived
//! them, with the value each requirement states.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

use serde::Serialize;

use super::sections::{self, DocumentInfo};
use crate::spec::Spec;
use crate::standard::catalog;
use crate::trace::{Status, TraceEntry};

/// Everything `compliance-matrix.md.j2` prints.
#[derive(Debug, Serialize)]
pub struct Context {
    /// The document's identification.
    pub doc: DocumentInfo,
    /// One row per requirement, in the trace's order.
    pub rows: Vec<Row>,
}

/// One requirement of the matrix.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The requirement's clause (or the writer's id).
    pub requirement: String,
    /// Its title.
    pub title: String,
    /// The values the document states for it (and its subclauses), as written.
    pub stated: Vec<String>,
    /// The 6.6 test methods (or writer-added tests) that verify it.
    pub tests: Vec<String>,
    /// Their clause-12 procedures.
    pub procedures: Vec<String>,
    /// The test classes they run in.
    pub classes: Vec<String>,
    /// The trace status, kebab-case as in `check --format json`.
    pub status: Status,
    /// The status in words.
    pub status_words: String,
    /// The writer's reason for a requirement not applicable (empty otherwise).
    pub reason: String,
}

/// Builds the matrix.
pub fn context(spec: &Spec, trace: &[TraceEntry], doc: &DocumentInfo) -> Context {
    let mut by_row: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    for f in &spec.values {
        if let Some(owner) = row_owner(&f.clause.id) {
            by_row.entry(owner).or_default().push(format!(
                "{}: {}",
                f.blank.name,
                sections::value_text(&f.value)
            ));
        }
    }
    let rows = trace
        .iter()
        .map(|e| Row {
            requirement: e.requirement.clone(),
            title: e.title.clone(),
            stated: stated(spec, e, &by_row),
            tests: e.tests.clone(),
            procedures: e.procedures.clone(),
            classes: e.classes.clone(),
            status: e.status,
            status_words: e.status.words().to_owned(),
            reason: e.reason.clone().unwrap_or_default(),
        })
        .collect();
    Context {
        doc: doc.clone(),
        rows,
    }
}

/// The values of a requirement's own blanks and of its subclauses that have no matrix row of their
/// own; a writer-added requirement states its text.
fn stated(spec: &Spec, e: &TraceEntry, by_row: &BTreeMap<&str, Vec<String>>) -> Vec<String> {
    if e.status == Status::WriterAdded {
        return spec
            .additions
            .requirements
            .iter()
            .filter(|r| r.id == e.requirement)
            .map(|r| r.statement.clone())
            .collect();
    }
    if e.status == Status::NotApplicable {
        return Vec::new();
    }
    by_row
        .get(e.requirement.as_str())
        .cloned()
        .unwrap_or_default()
}

/// The matrix row a clause's values belong to: its own, or that of the nearest enclosing clause
/// that has one (an Annex C row or a trace link).
fn row_owner(id: &str) -> Option<&str> {
    static ROWS: OnceLock<BTreeSet<&'static str>> = OnceLock::new();
    let rows = ROWS.get_or_init(|| {
        let cat = catalog();
        cat.compliance
            .iter()
            .map(|r| r.requirement.as_str())
            .chain(cat.trace_links.iter().map(|l| l.requirement.as_str()))
            .collect()
    });
    let mut cur = Some(id);
    while let Some(c) = cur {
        if rows.contains(c) {
            return Some(c);
        }
        cur = crate::standard::parent_id(c);
    }
    None
}
