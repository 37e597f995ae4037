//! The context of `test-procedure.md`: Part II (clauses 9 to 12) for the procedures the document
//! includes, with every "requirements of clause ___" reference computed from the trace.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use serde::Serialize;

use super::sections::{self, DocumentInfo, Item, Placeholders, Section, Stated};
use super::specification::TestRow;
use crate::spec::{Spec, is_computed};
use crate::standard::{Blank, Clause, Part, catalog, parent_id};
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

/// The test method a blank of a clause-12 clause belongs to when the data repeats the blank under
/// the node of each method the clause serves (the 12.17 outline, under every
/// `tests.environment.<environment>`): the serving method whose node path is the longest prefix of
/// the blank's path. None when the blank has one copy, which then serves every method of the clause.
pub fn serving_test(clause: &Clause, blank: &Blank) -> Option<&'static Clause> {
    if clause
        .blanks
        .iter()
        .filter(|b| b.name == blank.name)
        .count()
        < 2
    {
        return None;
    }
    owners(&clause.id)
        .into_iter()
        .filter(|t| {
            t.path
                .as_deref()
                .and_then(|p| blank.path.strip_prefix(p))
                .is_some_and(|rest| rest.starts_with('.'))
        })
        .max_by_key(|t| t.path.as_deref().map_or(0, str::len))
}

/// The verified requirements, in matrix order, of the given test methods (those the document
/// includes).
fn verified_by(spec: &Spec, trace: &[TraceEntry], tests: &[&Clause]) -> Vec<String> {
    let included: Vec<&str> = tests
        .iter()
        .filter(|t| spec.includes(&t.id))
        .map(|t| t.id.as_str())
        .collect();
    trace
        .iter()
        .filter(|e| e.status == Status::Verified)
        .filter(|e| e.tests.iter().any(|t| included.contains(&t.as_str())))
        .map(|e| e.requirement.clone())
        .collect()
}

/// The verified requirements, in matrix order, of the included test methods a clause serves.
pub fn references(spec: &Spec, trace: &[TraceEntry], clause: &str) -> Vec<String> {
    verified_by(spec, trace, &owners(clause))
}

/// The computed "requirements of clause ___" items of a clause-12 clause: one per computed blank,
/// listing what the trace says the test method of that blank verifies. A blank held by one method
/// of several (the 12.17 outline) names that method and lists only its requirements, and is left
/// out when the document does not include the method.
fn computed_items(spec: &Spec, trace: &[TraceEntry], c: &Clause) -> Vec<Item> {
    let mut shared: Option<Vec<String>> = None;
    let mut items = Vec::new();
    for b in c.blanks.iter().filter(|b| is_computed(c, b)) {
        let (name, refs) = match serving_test(c, b) {
            Some(t) if !spec.includes(&t.id) => continue,
            Some(t) => (
                format!("{} ({} {})", b.name, t.id, t.title),
                verified_by(spec, trace, &[t]),
            ),
            None => (
                b.name.clone(),
                shared
                    .get_or_insert_with(|| references(spec, trace, &c.id))
                    .clone(),
            ),
        };
        items.push(Item {
            name,
            value: if refs.is_empty() {
                "no stated requirement".to_owned()
            } else {
                clause_list(&refs)
            },
            filled: !refs.is_empty(),
            computed: true,
        });
    }
    items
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
        |c| computed_items(spec, trace, c),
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
