//! The specification (Part I, clauses 3 to 8) as a document tree: the filled clauses, the tables
//! of 6.1, 6.2.1 and 6.6, the 8.3 model equation with its stated coefficients, the project
//! parameters inside the clauses they serve, and the requirements the writer added.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use super::model::{self, Block, Document, Inline, Kind, Row, Table};
use super::sections::{self, Stated};
use super::{control, equation, typeset, writer_text};
use crate::spec::Spec;
use crate::standard::{Clause, ClauseRole, Part, catalog};
use crate::trace::TraceEntry;

/// An included test method (6.6) or a writer-added test, with what the trace says it verifies.
#[derive(Clone, Debug)]
pub struct TestRow {
    /// Its clause (or the writer's id).
    pub id: String,
    /// Its title.
    pub title: String,
    /// The clause-12 procedure that carries it out (None for a writer-added test).
    pub procedure: Option<String>,
    /// The test classes it runs in.
    pub classes: Vec<String>,
    /// The requirements it verifies, from the trace.
    pub verifies: Vec<String>,
}

impl TestRow {
    /// The link to the test: its 6.6 row in the specification, or the writer's test in the
    /// test procedure.
    pub fn reference(&self) -> model::Ref {
        match self.procedure {
            Some(_) => model::clause_ref(&self.id),
            None => model::Ref {
                document: Kind::TestProcedure,
                anchor: model::anchor(&self.id),
                text: self.id.clone(),
            },
        }
    }
}

/// Builds the specification.
pub fn document(stated: &Stated<'_>, tests: &[TestRow], draft: bool) -> Document {
    let spec = stated.spec();
    let mut clauses = sections::tree(
        stated,
        |c| {
            c.part == Part::I
                && (!c.id.contains('.') || stated.states(c))
                && (c.role != ClauseRole::TestMethod || stated.remarks(&c.id).is_some())
        },
        |c| extra(stated, tests, c),
    );
    add_writer_requirements(spec, tests, &mut clauses);
    Document {
        kind: Kind::Specification,
        title: title(spec),
        control: control::control(spec, "Part I", Some(stated)),
        draft,
        landscape: false,
        clauses,
    }
}

/// The document title (X.document.title, or a neutral one).
pub fn title(spec: &Spec) -> String {
    spec.text_at("document.title")
        .map(str::to_owned)
        .filter(|t| !t.trim().is_empty())
        .unwrap_or_else(|| "Gyro specification".to_owned())
}

/// The content a Part I clause carries beyond its own blanks.
fn extra(stated: &Stated<'_>, tests: &[TestRow], c: &Clause) -> Vec<Block> {
    let spec = stated.spec();
    let mut out = Vec::new();
    match c.id.as_str() {
        "6" => out.push(Block::words(super::limits::decision_rule_sentence(spec))),
        "6.1" => out.push(classes_table(tests)),
        "6.2.1" => out.extend(acceptance_list(tests)),
        "6.6" => out.push(tests_table(tests, true)),
        "8.3" => out.extend(model_equation(spec)),
        _ => {}
    }
    out.extend(project_parameters(stated, &c.id));
    out
}

/// 6.1: the classes the document's tests run in.
fn classes_table(tests: &[TestRow]) -> Block {
    let rows = catalog()
        .test_classes
        .iter()
        .filter(|k| tests.iter().any(|t| t.classes.contains(&k.id)))
        .map(|k| Row {
            anchor: None,
            cells: vec![
                vec![Inline::text(k.title.clone())],
                vec![Inline::Ref(model::clause_ref(&k.clause))],
            ],
        })
        .collect();
    Block::Table(Table {
        header: vec!["Class of tests".into(), "Clause".into()],
        rows,
    })
}

/// 6.2.1: the tests every gyro passes (those in the acceptance class), in document order.
fn acceptance_list(tests: &[TestRow]) -> Vec<Block> {
    let items: Vec<Vec<Block>> = tests
        .iter()
        .filter(|t| t.classes.iter().any(|c| c == "acceptance"))
        .map(|t| {
            vec![Block::paragraph(vec![
                Inline::Ref(t.reference()),
                Inline::text(format!(" {}", t.title)),
            ])]
        })
        .collect();
    if items.is_empty() {
        return vec![Block::words(
            "No test of this specification is in the acceptance class.",
        )];
    }
    vec![Block::List {
        ordered: true,
        items,
    }]
}

/// 6.6 (and clause 10 of the test procedure): each included test method, its procedure, classes
/// and what it verifies. In the specification (`rows_are_targets`) each row is the anchor of its
/// test method, so references to 6.6 subclauses land on it; elsewhere the test links there.
pub fn tests_table(tests: &[TestRow], rows_are_targets: bool) -> Block {
    let rows = tests
        .iter()
        .map(|t| Row {
            anchor: rows_are_targets.then(|| t.reference().anchor),
            cells: vec![
                if rows_are_targets {
                    vec![Inline::text(t.id.clone())]
                } else {
                    vec![Inline::Ref(t.reference())]
                },
                vec![Inline::text(t.title.clone())],
                match &t.procedure {
                    Some(p) => vec![Inline::Ref(model::clause_ref(p))],
                    None => vec![Inline::Ref(t.reference())],
                },
                vec![Inline::text(
                    t.classes
                        .iter()
                        .map(|c| class_title(c))
                        .collect::<Vec<_>>()
                        .join(", "),
                )],
                refs(&t.verifies),
            ],
        })
        .collect();
    Block::Table(Table {
        header: vec![
            "Test method".into(),
            "Title".into(),
            "Procedure".into(),
            "Classes".into(),
            "Verifies".into(),
        ],
        rows,
    })
}

/// A class's title in lower case ("acceptance tests").
pub fn class_title(id: &str) -> String {
    catalog()
        .test_classes
        .iter()
        .find(|c| c.id == id)
        .map_or_else(|| id.to_owned(), |c| c.title.to_lowercase())
}

/// Links to clauses, comma-separated.
pub fn refs(ids: &[String]) -> Vec<Inline> {
    let mut out = Vec::new();
    for (i, id) in ids.iter().enumerate() {
        if i > 0 {
            out.push(Inline::text(", "));
        }
        out.push(Inline::Ref(model::clause_ref(id)));
    }
    out
}

/// 8.3: the form of the model equation for the document's mode and output, as equations, and the
/// coefficients the document states.
fn model_equation(spec: &Spec) -> Vec<Block> {
    let Some(form) = spec.equation_form() else {
        return vec![Block::words(
            "No form of the model equation matches the operating mode and output type this specification states.",
        )];
    };
    let mut out = vec![Block::paragraph(vec![
        Inline::text(format!(
            "The gyro's output follows the {} form of the model equation, chosen by its operating mode and output type; S0 is in ",
            typeset::enumeration(&form.output)
        )),
        Inline::Value(unit_symbol(&form.s0_unit)),
        Inline::text(" and the output in "),
        Inline::Value(unit_symbol(&form.output_unit)),
        Inline::text(":"),
    ])];
    out.extend(equation::equations(form).into_iter().map(Block::Equation));
    let rows: Vec<Row> = coefficients(spec)
        .into_iter()
        .map(|(clause, name, value)| Row {
            anchor: None,
            cells: vec![
                vec![Inline::Ref(model::clause_ref(&clause))],
                vec![Inline::text(name)],
                vec![Inline::Value(value)],
            ],
        })
        .collect();
    if !rows.is_empty() {
        out.push(Block::words(
            "The coefficients of the equation that this specification states:",
        ));
        out.push(Block::Table(Table {
            header: vec!["Clause".into(), "Coefficient".into(), "Value".into()],
            rows,
        }));
    }
    out
}

fn unit_symbol(canonical: &str) -> String {
    crate::quantity::Unit::parse(canonical)
        .map(|u| u.unicode().to_owned())
        .unwrap_or_else(|_| canonical.to_owned())
}

/// The requirements whose values are coefficients of the 8.3 equation: S0 (5.3.2), the drift
/// rate terms (5.3.3.x) and the acceleration sensitivities (5.3.4.x).
const COEFFICIENT_CLAUSES: [&str; 3] = ["5.3.2", "5.3.3", "5.3.4"];

fn coefficients(spec: &Spec) -> Vec<(String, String, String)> {
    spec.values
        .iter()
        .filter(|f| {
            COEFFICIENT_CLAUSES
                .iter()
                .any(|c| f.clause.id == *c || f.clause.id.starts_with(&format!("{c}.")))
                && spec.includes(&f.clause.id)
                && f.blank.kind != crate::standard::BlankKind::Text
        })
        .map(|f| {
            (
                f.clause.id.clone(),
                f.blank.name.clone(),
                typeset::value(f.blank, &f.value),
            )
        })
        .collect()
}

/// The project parameters ("X.<clause>.<name>") that serve `clause`, where stated and where they
/// apply to the gyro's output type, each with what it means.
pub fn project_parameters(stated: &Stated<'_>, clause: &str) -> Vec<Block> {
    let spec = stated.spec();
    let output = spec.text_at("gyro.output").unwrap_or_default();
    static BY_SERVED: OnceLock<BTreeMap<&'static str, Vec<&'static Clause>>> = OnceLock::new();
    let by_served = BY_SERVED.get_or_init(|| {
        let mut m: BTreeMap<&'static str, Vec<&'static Clause>> = BTreeMap::new();
        for c in catalog().clauses.iter().filter(|c| c.part == Part::Project) {
            if let Some(served) = serves(&c.id) {
                m.entry(served).or_default().push(c);
            }
        }
        m
    });
    by_served
        .get(clause)
        .into_iter()
        .flatten()
        .filter(|c| applies_to_output(&c.id, output))
        .flat_map(|c| {
            stated.filled(&c.id).iter().map(move |f| {
                Block::paragraph(vec![
                    Inline::Emphasis(vec![Inline::text(c.title.clone())]),
                    Inline::text(
                        " (a parameter of this specification beyond the standard's blanks): ",
                    ),
                    Inline::value(f.blank, &f.value),
                    Inline::text(format!(". {}", c.summary)),
                ])
            })
        })
        .collect()
}

/// The clause a project parameter serves: "X.5.5.6.word_length" → "5.5.6"; None for the document's
/// own parameters (title, revision, date, control) and the mode and output, which the
/// identification block prints.
pub fn serves(id: &str) -> Option<&str> {
    let rest = id.strip_prefix("X.")?;
    let (clause, _) = rest.rsplit_once('.')?;
    if clause == "document" || id == "X.5.1.mode" || id == "X.5.1.output" {
        return None;
    }
    Some(clause)
}

/// Whether a project parameter means something for this output type: a word length only for a
/// digital word, an output swing only for an analog (or ratiometric) voltage.
fn applies_to_output(id: &str, output: &str) -> bool {
    match id {
        "X.5.5.6.word_length" => matches!(output, "digital" | "incremental-angle" | ""),
        "X.5.5.6.output_swing" => matches!(output, "analog" | "ratiometric" | ""),
        _ => true,
    }
}

/// The requirements the writer added, as clauses of their own after clause 5's.
fn add_writer_requirements(spec: &Spec, tests: &[TestRow], clauses: &mut [model::Clause]) {
    if spec.additions.requirements.is_empty() {
        return;
    }
    let verifying: BTreeMap<&str, Vec<&TestRow>> = {
        let mut m: BTreeMap<&str, Vec<&TestRow>> = BTreeMap::new();
        for t in tests {
            for r in &t.verifies {
                m.entry(r.as_str()).or_default().push(t);
            }
        }
        m
    };
    let children: Vec<model::Clause> = spec
        .additions
        .requirements
        .iter()
        .map(|r| {
            let mut blocks = vec![Block::Writer {
                field: "statement".to_owned(),
                blocks: writer_text::blocks(&r.statement),
            }];
            if let Some(ts) = verifying.get(r.id.as_str()) {
                let mut inlines = vec![Inline::text("Tested by ")];
                for (i, t) in ts.iter().enumerate() {
                    if i > 0 {
                        inlines.push(Inline::text(", "));
                    }
                    inlines.push(Inline::Ref(t.reference()));
                    inlines.push(Inline::text(format!(" {}", t.title)));
                }
                inlines.push(Inline::text("."));
                blocks.push(Block::paragraph(inlines));
            }
            model::Clause {
                id: r.id.clone(),
                number: r.id.clone(),
                title: r.title.clone(),
                anchor: model::anchor(&r.id),
                applicable: true,
                blocks,
                children: Vec::new(),
            }
        })
        .collect();
    let added = model::Clause {
        id: "5.added".to_owned(),
        number: String::new(),
        title: "Requirements added by the writer".to_owned(),
        anchor: "requirements-added".to_owned(),
        applicable: true,
        blocks: Vec::new(),
        children,
    };
    if let Some(five) = clauses.iter_mut().find(|c| c.id == "5") {
        five.children.push(added);
    }
}

/// The applicable 6.6 test methods of the document and its writer-added tests, with what the
/// trace says they verify, in the catalog's order.
pub fn included_tests(spec: &Spec, trace: &[TraceEntry]) -> Vec<TestRow> {
    let mut verifies: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    for e in trace {
        for t in &e.tests {
            verifies
                .entry(t.as_str())
                .or_default()
                .push(e.requirement.clone());
        }
    }
    let of = |id: &str| verifies.get(id).cloned().unwrap_or_default();
    let stated = |id: &str| {
        let mut cur = crate::standard::parent_id(id);
        while let Some(c) = cur {
            if spec.clauses.get(c).is_some_and(|n| !n.applicable) {
                return false;
            }
            cur = crate::standard::parent_id(c);
        }
        true
    };
    let order: BTreeMap<&str, usize> = catalog()
        .clauses
        .iter()
        .enumerate()
        .map(|(i, c)| (c.id.as_str(), i))
        .collect();
    let mut rows: Vec<TestRow> = spec
        .clauses
        .values()
        .filter(|n| n.clause.role == ClauseRole::TestMethod && spec.includes(&n.clause.id))
        .filter(|n| stated(&n.clause.id))
        .map(|n| TestRow {
            id: n.clause.id.clone(),
            title: n.clause.title.clone(),
            procedure: n.clause.procedure.clone(),
            classes: n.classes.iter().map(|(c, _)| c.clone()).collect(),
            verifies: of(&n.clause.id),
        })
        .collect();
    rows.sort_by_key(|r| order.get(r.id.as_str()).copied());
    rows.extend(spec.additions.tests.iter().map(|t| TestRow {
        id: t.id.clone(),
        title: t.title.clone(),
        procedure: None,
        classes: t.classes.iter().map(|(c, _)| c.clone()).collect(),
        verifies: of(&t.id),
    }));
    rows
}
