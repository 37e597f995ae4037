//! The test procedure (Part II, clauses 9 to 12) as a document tree: the procedures of the tests
//! the document includes, with every "clause ___" reference filled with what it asks for, and the
//! tests the writer added.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use super::model::{self, Block, Document, Inline, Kind};
use super::sections::{self, Stated};
use super::specification::{self, TestRow};
use super::{control, steps, writer_text};
use crate::standard::{Blank, Clause, Part, catalog, parent_id};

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

/// Builds the test procedure.
pub fn document(stated: &Stated<'_>, tests: &[TestRow], draft: bool) -> Document {
    let spec = stated.spec();
    let included = |c: &Clause| owners(&c.id).iter().any(|t| spec.includes(&t.id));
    let mut clauses = sections::tree(
        stated,
        |c| {
            c.part == Part::II
                && (matches!(c.id.as_str(), "9" | "10" | "11")
                    || stated.states(c)
                    || (c.id.starts_with("12.") && included(c)))
        },
        |c| extra(stated, tests, c),
    );
    if !spec.additions.tests.is_empty() {
        clauses.push(writer_tests(stated, tests));
    }
    Document {
        kind: Kind::TestProcedure,
        title: format!("{}: test procedure", specification::title(spec)),
        control: control::control(spec, "Part II", None),
        draft,
        landscape: false,
        clauses,
    }
}

fn extra(stated: &Stated<'_>, tests: &[TestRow], c: &Clause) -> Vec<Block> {
    let mut out = Vec::new();
    if c.id == "10" {
        out.push(Block::words(
            "The tests of this procedure and the requirements each one verifies:",
        ));
        out.push(specification::tests_table(tests, false));
    }
    out.extend(steps::writer_procedures(stated, &c.id));
    out.extend(specification::project_parameters(stated, &c.id));
    out
}

/// The tests the writer added, each with its procedure and the requirements it verifies.
fn writer_tests(stated: &Stated<'_>, tests: &[TestRow]) -> model::Clause {
    let spec = stated.spec();
    let rows: BTreeMap<&str, &TestRow> = tests
        .iter()
        .filter(|r| r.procedure.is_none())
        .map(|r| (r.id.as_str(), r))
        .collect();
    let children = spec
        .additions
        .tests
        .iter()
        .map(|t| {
            let verifies = rows
                .get(t.id.as_str())
                .map(|r| r.verifies.clone())
                .unwrap_or_default();
            let mut blocks = vec![Block::Writer {
                field: "procedure".to_owned(),
                blocks: writer_text::blocks(&t.procedure),
            }];
            let mut judged = vec![Inline::text("The results shall meet the requirements of ")];
            if verifies.is_empty() {
                judged = vec![Inline::text(
                    "This test verifies no requirement that this specification states",
                )];
            } else {
                judged.extend(specification::refs(&verifies));
            }
            judged.push(Inline::text("."));
            blocks.push(Block::paragraph(judged));
            model::Clause {
                id: t.id.clone(),
                number: t.id.clone(),
                title: t.title.clone(),
                anchor: model::anchor(&t.id),
                applicable: true,
                blocks,
                children: Vec::new(),
            }
        })
        .collect();
    model::Clause {
        id: "12.added".to_owned(),
        number: String::new(),
        title: "Tests added by the writer".to_owned(),
        anchor: "tests-added".to_owned(),
        applicable: true,
        blocks: Vec::new(),
        children,
    }
}
