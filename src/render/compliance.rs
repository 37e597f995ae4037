//! The compliance matrix as a document: one row per Annex C row the document states and per
//! writer-added requirement, with the value stated, how it is verified, the tests and procedures,
//! the classes, its status in the specification, and the supplier's columns left to answer.
//! "Verified" is not a status here: a specification assigns tests; only a test report verifies.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

use serde::Serialize;

use super::model::{self, Block, Document, Inline, Kind, Row, Table};
use super::sections::Stated;
use super::specification::{self, class_title};
use super::{control, limits, typeset};
use crate::spec::{Basis, Filled, Spec};
use crate::standard::catalog;
use crate::trace::{Status, TraceEntry};

/// How a requirement stands in the specification.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MatrixStatus {
    /// An included test verifies it once run.
    TestAssigned,
    /// Annex C names test methods for it, but the specification includes none.
    NoTestIncluded,
    /// Annex C has no test method for it.
    NoTestMethod,
    /// The writer marked it not applicable.
    NotApplicable,
    /// Its clause is present but states no value and no text.
    NotStated,
    /// The writer added it beyond the standard.
    WriterAdded,
    /// Verified by analysis or inspection, as the writer states: no test is needed.
    NoTestNeeded,
    /// Its figure rests on characterization, not on production test: out of the acceptance class.
    Characterization,
}

impl MatrixStatus {
    /// The words printed.
    pub fn words(self) -> &'static str {
        match self {
            MatrixStatus::TestAssigned => "test assigned",
            MatrixStatus::NoTestIncluded => "no test included",
            MatrixStatus::NoTestMethod => "no test method",
            MatrixStatus::NotApplicable => "not applicable",
            MatrixStatus::NotStated => "not stated",
            MatrixStatus::WriterAdded => "writer-added",
            MatrixStatus::NoTestNeeded => "no test needed",
            MatrixStatus::Characterization => "by characterization, not in acceptance",
        }
    }
}

/// One row of the matrix, as the document and the CSV print it.
#[derive(Clone, Debug)]
pub struct MatrixRow {
    /// The requirement's clause (or the writer's id).
    pub requirement: String,
    /// Its title.
    pub title: String,
    /// The values stated for it, typeset.
    pub stated: Vec<String>,
    /// How it is verified: test, analysis, inspection, demonstration (the writer's `verification`,
    /// else from its tests; empty where nothing verifies it), and its own decision rule.
    pub verification: String,
    /// The tests that verify it.
    pub tests: Vec<String>,
    /// Their clause-12 procedures.
    pub procedures: Vec<String>,
    /// The classes they run in.
    pub classes: Vec<String>,
    /// Its status.
    pub status: MatrixStatus,
    /// The writer's reason, for a requirement not applicable.
    pub reason: String,
}

/// The supplier's columns, left empty for the supplier to answer.
pub const SUPPLIER_COLUMNS: [&str; 3] = [
    "Compliance (comply / partial / non-comply)",
    "Deviation reference",
    "Supplier remarks",
];

/// The rows of the matrix.
pub fn rows(stated: &Stated<'_>, trace: &[TraceEntry]) -> Vec<MatrixRow> {
    let spec = stated.spec();
    let written: BTreeMap<&str, &str> = spec
        .additions
        .requirements
        .iter()
        .map(|r| (r.id.as_str(), r.statement.as_str()))
        .collect();
    let mut by_row: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    let mut qualified: BTreeMap<&str, Vec<&Filled>> = BTreeMap::new();
    for f in &spec.values {
        if let Some(owner) = row_owner(&f.clause.id) {
            let words = limits::words(f);
            by_row.entry(owner).or_default().push(format!(
                "{}: {}{}{}",
                f.blank.name,
                words.before,
                typeset::value(f.blank, &f.value),
                words.after
            ));
            if f.qualifiers.is_some() {
                qualified.entry(owner).or_default().push(f);
            }
        }
    }
    trace
        .iter()
        .map(|e| {
            let values = stated_values(&written, e, &by_row);
            let below = format!("{}.", e.requirement);
            // The clause and those below it are one run of the ordered clause map.
            let has_text = spec
                .clauses
                .range(e.requirement.clone()..)
                .take_while(|(id, _)| **id == e.requirement || id.starts_with(&below))
                .any(|(_, n)| n.remarks.as_deref().is_some_and(|r| !r.trim().is_empty()));
            let own: &[&Filled] = qualified
                .get(e.requirement.as_str())
                .map_or(&[], Vec::as_slice);
            let characterized = own
                .iter()
                .any(|f| f.basis() == Some(Basis::Characterization));
            let status = match e.status {
                Status::NotApplicable => MatrixStatus::NotApplicable,
                Status::WriterAdded => MatrixStatus::WriterAdded,
                _ if values.is_empty() && !has_text && states_nothing(spec, &e.requirement) => {
                    MatrixStatus::NotStated
                }
                _ if characterized => MatrixStatus::Characterization,
                Status::Verified => MatrixStatus::TestAssigned,
                Status::NotVerified => MatrixStatus::NoTestIncluded,
                Status::NoTestMethod => MatrixStatus::NoTestMethod,
                Status::NoTestNeeded => MatrixStatus::NoTestNeeded,
            };
            let mut stated_ways: Vec<&'static str> = Vec::new();
            for v in own.iter().filter_map(|f| f.verification()) {
                if !stated_ways.contains(&v.word()) {
                    stated_ways.push(v.word());
                }
            }
            let mut verification = if status == MatrixStatus::NotStated {
                String::new()
            } else if !stated_ways.is_empty() {
                stated_ways.join(", ")
            } else if e.tests.is_empty() {
                String::new()
            } else if e.tests.iter().all(|t| t == "6.6.1") {
                "inspection".to_owned()
            } else {
                "test".to_owned()
            };
            let mut rules: Vec<String> = Vec::new();
            for f in own {
                if let Some(r) = f.qualifiers.as_ref().and_then(|q| q.decision.as_ref()) {
                    let name = limits::rule_name(Some(r));
                    if !rules.contains(&name) {
                        rules.push(name);
                    }
                }
            }
            if !rules.is_empty() && !verification.is_empty() {
                verification.push_str(&format!("; {}", rules.join("; ")));
            }
            let mut classes = e.classes.clone();
            if characterized {
                classes.retain(|c| c != "acceptance");
            }
            MatrixRow {
                requirement: e.requirement.clone(),
                title: e.title.clone(),
                stated: values,
                verification,
                tests: e.tests.clone(),
                procedures: e.procedures.clone(),
                classes,
                status,
                reason: e.reason.clone().unwrap_or_default(),
            }
        })
        .collect()
}

/// Whether the document fills no blank of the requirement's clause or of any clause below it.
fn states_nothing(spec: &Spec, requirement: &str) -> bool {
    let below = format!("{requirement}.");
    !spec
        .values
        .iter()
        .any(|f| f.clause.id == requirement || f.clause.id.starts_with(&below))
}

/// Builds the matrix document.
pub fn document(stated: &Stated<'_>, rows: &[MatrixRow], draft: bool) -> Document {
    let spec = stated.spec();
    let writer_tests: BTreeSet<&str> = spec.additions.tests.iter().map(|t| t.id.as_str()).collect();
    let table = Table {
        header: [
            "Requirement",
            "Title",
            "Stated value",
            "Verification",
            "Tests",
            "Procedures",
            "Classes",
            "Status",
        ]
        .into_iter()
        .chain(SUPPLIER_COLUMNS)
        .map(str::to_owned)
        .collect(),
        rows: rows
            .iter()
            .map(|r| Row {
                anchor: Some(format!("row-{}", model::anchor(&r.requirement))),
                cells: [
                    vec![Inline::Ref(model::clause_ref(&r.requirement))],
                    vec![Inline::text(r.title.clone())],
                    join(r.stated.iter().map(|s| Inline::Value(s.clone())), "; "),
                    vec![Inline::text(r.verification.clone())],
                    join(
                        r.tests
                            .iter()
                            .map(|t| Inline::Ref(test_ref(&writer_tests, t))),
                        ", ",
                    ),
                    specification::refs(&r.procedures),
                    vec![Inline::text(
                        r.classes
                            .iter()
                            .map(|c| class_title(c))
                            .collect::<Vec<_>>()
                            .join(", "),
                    )],
                    vec![Inline::text(status_text(r))],
                    Vec::new(),
                    Vec::new(),
                    Vec::new(),
                ]
                .to_vec(),
            })
            .collect(),
    };
    let clause = model::Clause {
        id: "matrix".to_owned(),
        number: String::new(),
        title: "Requirements and the tests that verify them".to_owned(),
        anchor: "matrix".to_owned(),
        applicable: true,
        blocks: vec![
            Block::words(
                "The specification assigns each requirement its tests; the last three columns are for the supplier to answer.",
            ),
            Block::words(format!(
                "Decision rule (ISO/IEC 17025 7.1.3): {}, unless a row names its own.",
                limits::rule_name(spec.decision_rule.as_ref())
            )),
            Block::Table(table),
        ],
        children: Vec::new(),
    };
    Document {
        kind: Kind::ComplianceMatrix,
        title: format!("{}: compliance matrix", specification::title(spec)),
        control: control::control(spec, "Annex C", None),
        draft,
        landscape: true,
        clauses: vec![clause],
    }
}

/// "not applicable: the writer's reason", or the status words.
pub fn status_text(r: &MatrixRow) -> String {
    if r.reason.is_empty() {
        r.status.words().to_owned()
    } else {
        format!("{}: {}", r.status.words(), r.reason)
    }
}

/// A test's link: a 6.6 method's row in the specification, a writer-added test in the procedure.
fn test_ref(writer_tests: &BTreeSet<&str>, id: &str) -> model::Ref {
    if writer_tests.contains(id) {
        model::Ref {
            document: Kind::TestProcedure,
            anchor: model::anchor(id),
            text: id.to_owned(),
        }
    } else {
        model::clause_ref(id)
    }
}

fn join(items: impl Iterator<Item = Inline>, sep: &str) -> Vec<Inline> {
    let mut out = Vec::new();
    for (i, item) in items.enumerate() {
        if i > 0 {
            out.push(Inline::text(sep));
        }
        out.push(item);
    }
    out
}

/// The values of a requirement's own blanks and of its subclauses that have no matrix row of their
/// own; a writer-added requirement states its text.
fn stated_values(
    written: &BTreeMap<&str, &str>,
    e: &TraceEntry,
    by_row: &BTreeMap<&str, Vec<String>>,
) -> Vec<String> {
    if e.status == Status::WriterAdded {
        return written
            .get(e.requirement.as_str())
            .map(|statement| (*statement).to_owned())
            .into_iter()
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
