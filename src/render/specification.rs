//! The context of `specification.md`: Part I (clauses 3 to 8) as the writer's specification.

use serde::Serialize;

use std::collections::BTreeMap;

use super::sections::{self, DocumentInfo, Placeholders, Section, Stated};
use crate::spec::Spec;
use crate::standard::{ClauseRole, Part, catalog};
use crate::trace::TraceEntry;

/// Everything `specification.md.j2` prints.
#[derive(Debug, Serialize)]
pub struct Context {
    /// The document's identification.
    pub doc: DocumentInfo,
    /// X.5.1.mode as written (empty when not stated).
    pub mode: String,
    /// X.5.1.output as written (empty when not stated).
    pub output: String,
    /// Clauses 3 to 8 that the document states, with their enclosing clauses.
    pub sections: Vec<Section>,
    /// The parameters this project adds to the standard's blanks ("X.…"), where stated.
    pub project: Vec<Section>,
    /// 6.1: the classes of tests.
    pub test_classes: Vec<TestClassRow>,
    /// 6.6: the test methods the document includes.
    pub tests: Vec<TestRow>,
    /// Requirements the writer added beyond clause 5.
    pub added_requirements: Vec<AddedRow>,
    /// 8.3: the form of the model equation for the document's mode and output
    /// ([`Spec::equation_form`], as check and eval use), if one matches.
    pub model: Option<ModelRow>,
}

/// 6.1: a class of tests.
#[derive(Debug, Serialize)]
pub struct TestClassRow {
    /// Kebab-case id.
    pub id: String,
    /// The standard's title.
    pub title: String,
    /// Its clause.
    pub clause: String,
}

/// An included test method (6.6) or a writer-added test.
#[derive(Clone, Debug, Serialize)]
pub struct TestRow {
    /// Its clause (or the writer's id).
    pub id: String,
    /// Its title.
    pub title: String,
    /// The clause-12 procedure that carries it out (empty for a writer-added test).
    pub procedure: String,
    /// The test classes it runs in.
    pub classes: Vec<String>,
    /// The requirements it verifies, from the trace.
    pub verifies: Vec<String>,
}

/// A writer-added requirement.
#[derive(Debug, Serialize)]
pub struct AddedRow {
    /// The writer's id.
    pub id: String,
    /// The writer's title.
    pub title: String,
    /// The writer's statement.
    pub statement: String,
}

/// 8.3: the model equation form that applies.
#[derive(Debug, Serialize)]
pub struct ModelRow {
    /// The form's name: the output type it is written for ("whole-angle" also serves whole-angle
    /// mode and incremental-angle outputs).
    pub output: String,
    /// The symbol of the gyro output.
    pub symbol: String,
    /// The unit of the gyro output.
    pub output_unit: String,
    /// The unit of the nominal scale factor S0.
    pub s0_unit: String,
    /// Terms beyond the common ones.
    pub extra_terms: Vec<String>,
    /// The coefficients the document states: the 5.3 values that appear in the equation.
    pub coefficients: Vec<Coefficient>,
}

/// A stated coefficient of the model equation.
#[derive(Debug, Serialize)]
pub struct Coefficient {
    /// The requirement clause that states it.
    pub clause: String,
    /// The clause title.
    pub title: String,
    /// The value as written.
    pub value: String,
}

/// The requirements whose values are coefficients of the 8.3 equation: S0 (5.3.2), the drift
/// rate terms (5.3.3.x) and the acceleration sensitivities (5.3.4.x).
const COEFFICIENT_CLAUSES: [&str; 3] = ["5.3.2", "5.3.3", "5.3.4"];

/// Builds the context of the specification.
pub fn context(
    stated: &Stated<'_>,
    tests: Vec<TestRow>,
    doc: &DocumentInfo,
    draft: &mut Placeholders,
) -> Context {
    let spec = stated.spec();
    let cat = catalog();
    let text = |p: &str| spec.text_at(p).unwrap_or_default().to_owned();
    let sections = sections::sections(
        stated,
        |c| c.part == Part::I && (!c.id.contains('.') || stated.states(c)),
        |_| Vec::new(),
        draft,
    );
    let project = sections::sections(
        stated,
        |c| c.part == Part::Project && stated.states(c),
        |_| Vec::new(),
        draft,
    );
    let mode = text("gyro.mode");
    let output = text("gyro.output");
    // The form check and eval use (8.3; `Spec::equation_form`), so the three agree.
    let model = spec.equation_form().map(|m| ModelRow {
        output: m.output.clone(),
        symbol: m.symbol.clone(),
        output_unit: m.output_unit.clone(),
        s0_unit: m.s0_unit.clone(),
        extra_terms: m.extra_terms.clone(),
        coefficients: coefficients(spec),
    });
    Context {
        doc: doc.clone(),
        mode,
        output,
        sections,
        project,
        test_classes: cat
            .test_classes
            .iter()
            .map(|t| TestClassRow {
                id: t.id.clone(),
                title: t.title.clone(),
                clause: t.clause.clone(),
            })
            .collect(),
        tests,
        added_requirements: spec
            .additions
            .requirements
            .iter()
            .map(|r| AddedRow {
                id: r.id.clone(),
                title: r.title.clone(),
                statement: r.statement.clone(),
            })
            .collect(),
        model,
    }
}

/// The applicable 6.6 test methods of the document and its writer-added tests, with what the
/// trace says they verify.
pub fn included_tests(spec: &Spec, trace: &[TraceEntry]) -> Vec<TestRow> {
    let verifies = |id: &str| -> Vec<String> {
        trace
            .iter()
            .filter(|e| e.tests.iter().any(|t| t == id))
            .map(|e| e.requirement.clone())
            .collect()
    };
    let mut rows: Vec<TestRow> = spec
        .clauses
        .values()
        .filter(|n| n.clause.role == ClauseRole::TestMethod && spec.includes(&n.clause.id))
        .filter(|n| sections_applicable(spec, &n.clause.id))
        .map(|n| TestRow {
            id: n.clause.id.clone(),
            title: n.clause.title.clone(),
            procedure: n.clause.procedure.clone().unwrap_or_default(),
            classes: n.classes.iter().map(|(c, _)| c.clone()).collect(),
            verifies: verifies(&n.clause.id),
        })
        .collect();
    // The map is ordered by id text; the catalog's order is the document's ("6.6.9" before "6.6.10").
    let order: BTreeMap<&str, usize> = catalog()
        .clauses
        .iter()
        .enumerate()
        .map(|(i, c)| (c.id.as_str(), i))
        .collect();
    rows.sort_by_key(|r| order.get(r.id.as_str()).copied());
    rows.extend(spec.additions.tests.iter().map(|t| TestRow {
        id: t.id.clone(),
        title: t.title.clone(),
        procedure: String::new(),
        classes: t.classes.iter().map(|(c, _)| c.clone()).collect(),
        verifies: verifies(&t.id),
    }));
    rows
}

/// Whether no enclosing clause of `id` is marked not applicable.
fn sections_applicable(spec: &Spec, id: &str) -> bool {
    let mut cur = crate::standard::parent_id(id);
    while let Some(c) = cur {
        if spec.clauses.get(c).is_some_and(|n| !n.applicable) {
            return false;
        }
        cur = crate::standard::parent_id(c);
    }
    true
}

fn coefficients(spec: &Spec) -> Vec<Coefficient> {
    spec.values
        .iter()
        .filter(|f| {
            COEFFICIENT_CLAUSES
                .iter()
                .any(|c| f.clause.id == *c || f.clause.id.starts_with(&format!("{c}.")))
                && spec.includes(&f.clause.id)
        })
        .map(|f| Coefficient {
            clause: sections::number(&f.clause.id),
            title: f.clause.title.clone(),
            value: format!("{}: {}", f.blank.name, sections::value_text(&f.value)),
        })
        .collect()
}
