//! The context of `test-procedure.md`: Part II (clauses 9 to 12) for the procedures the document
//! includes, with every "requirements of clause ___" reference computed from the trace.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use serde::Serialize;

use super::sections::{self, DocumentInfo, Item, Placeholders, Section, Stated};
use super::specification::TestRow;
use crate::spec::{Spec, is_computed};
use crate::standard::{Clause, Part, catalog, parent_id};
use crate::trace::{Status, TraceEntry};

/// Everything `test-procedure.md.j2` prints.
#[derive(Debug, Serialize)]
pub struct Context {
    /// The document's identification.
    pub doc: DocumentInfo,
    /// Clauses 9 to 12 that apply to the document.
    pub sections: Vec<Section>,
    /// Writer-added tests with their procedure text.
    pub added_tests: Vec<AddedTestRow>,
    /// The included tests (6.6 and writer-added), for the overview table.
    pub tests: Vec<TestRow>,
}

/// A writer-added test.
#[derive(Debug, Serialize)]
pub struct AddedTestRow {
    /// The writer's id.
    pub id: String,
    /// The writer's title.
    pub title: String,
    /// The writer's procedure text.
    pub procedure: String,
    /// The requirements it verifies, from the trace.
    pub verifies: Vec<String>,
}

/// The 6.6 test methods that a clause-12 clause serves: those of the nearest clause (itself or an
/// enclosing one) that carries out a test method.
fn owners(id: &str) -> Vec<&'static Clause> {
    static BY_PROCEDURE: OnceLock<BTreeMap<&'static str, Vec<&'static Clause>>> = OnceLock::new();
    let by_procedure = BY_PROCEDURE.get_or_init(|| {
        let mut m: BTreeMap<&'static str, Vec<&'static Clause>> = BTreeMap::new();
        for c in &catalog().clauses {
            if let Some(p) = c.procedure.as_deref() {
                m.entry(p).or_default().push(c);
            }
        }
        m
    });
    let mut cur = Some(id);
    while let Some(c) = cur {
        if let Some(tests) = by_procedure.get(c) {
            return tests.clone();
        }
        cur = parent_id(c);
    }
    Vec::new()
}

/// The verified requirements, in matrix order, of the included test methods a clause serves.
pub fn references(spec: &Spec, trace: &[TraceEntry], clause: &str) -> Vec<String> {
    let owners: Vec<&str> = owners(clause)
        .into_iter()
        .filter(|t| spec.includes(&t.id))
        .map(|t| t.id.as_str())
        .collect();
    trace
        .iter()
        .filter(|e| e.status == Status::Verified)
        .filter(|e| e.tests.iter().any(|t| owners.contains(&t.as_str())))
        .map(|e| e.requirement.clone())
        .collect()
}

/// "clause 5.3.1" or "clauses 5.3.1, 5.3.2".
fn clause_list(ids: &[String]) -> String {
    let numbers: Vec<String> = ids.iter().map(|i| sections::number(i)).collect();
    match numbers.len() {
        1 => format!("clause {}", numbers[0]),
        _ => format!("clauses {}", numbers.join(", ")),
    }
}

/// Builds the context of the test procedure.
pub fn context(
    stated: &Stated<'_>,
    trace: &[TraceEntry],
    tests: Vec<TestRow>,
    doc: &DocumentInfo,
    draft: &mut Placeholders,
) -> Context {
    let spec = stated.spec();
    let included = |c: &Clause| owners(&c.id).iter().any(|t| spec.includes(&t.id));
    let sections = sections::sections(
        stated,
        |c| {
            c.part == Part::II
                && (matches!(c.id.as_str(), "9" | "10" | "11")
                    || stated.states(c)
                    || (c.id.starts_with("12.") && included(c)))
        },
        |c| {
            let mut computed = c.blanks.iter().filter(|b| is_computed(c, b)).peekable();
            if computed.peek().is_none() {
                return Vec::new();
            }
            let refs = references(spec, trace, &c.id);
            computed
                .map(|b| Item {
                    name: b.name.clone(),
                    value: if refs.is_empty() {
                        "no stated requirement".to_owned()
                    } else {
                        clause_list(&refs)
                    },
                    filled: !refs.is_empty(),
                    computed: true,
                })
                .collect()
        },
        draft,
    );
    let added_tests = spec
        .additions
        .tests
        .iter()
        .map(|t| AddedTestRow {
            id: t.id.clone(),
            title: t.title.clone(),
            procedure: t.procedure.clone(),
            verifies: tests
                .iter()
                .find(|r| r.id == t.id)
                .map(|r| r.verifies.clone())
                .unwrap_or_default(),
        })
        .collect();
    Context {
        doc: doc.clone(),
        sections,
        added_tests,
        tests,
    }
}
