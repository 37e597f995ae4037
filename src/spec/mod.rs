//! The writer's specification: a YAML document bound to the catalog of IEEE 1431-2004.
//!
//! The document's shape is the catalog's (see `layout`): every clause the writer includes is a node,
//! every blank a value of its kind. Binding keeps each value's location, so every later finding
//! points at a line and column.

mod additions;
mod bind;
mod fill;
pub mod layout;
mod load;
pub mod node;
pub mod qualifiers;
mod required;

use std::collections::BTreeMap;

pub use additions::{AddedRequirement, AddedTest, Additions, AdditionsSchema, Link};
pub use bind::is_test as is_test_clause;
pub use fill::{BlankValue, is_computed};
pub use load::Limits;
pub use qualifiers::{
    Basis, ConditionValue, DecisionRule, GuardBand, LimitCondition, Qualifiers, Scope, Sense,
    StatedRule, Verification,
};
pub use required::{Need, holds};

use crate::diagnostic::{Diagnostic, Location};
use crate::quantity::Quantity;
use crate::standard::{Blank, Clause};

/// The file a specification came from, kept for printing source snippets.
#[derive(Clone, Debug)]
pub struct SourceFile {
    /// The path as the user gave it.
    pub path: String,
    /// The decoded text.
    pub text: String,
}

/// A specification bound to the catalog.
#[derive(Debug)]
pub struct Spec {
    /// Every clause node present, by clause id (the first node when a clause's node repeats in a
    /// list), in catalog order of ids.
    pub clauses: BTreeMap<String, ClauseNode>,
    /// Every blank the writer filled, in document order.
    pub values: Vec<Filled>,
    /// Blanks of included clauses that are still empty (a draft may have them; a release may not).
    pub empty: Vec<EmptyBlank>,
    /// The writer-added requirements and tests.
    pub additions: Additions,
    /// The decision rule of `quality.decision_rule` (ISO/IEC 17025:2017 7.1.3); `None` is simple
    /// acceptance.
    pub decision_rule: Option<StatedRule>,
}

/// A clause node that is present in the document.
#[derive(Debug)]
pub struct ClauseNode {
    /// The clause.
    pub clause: &'static Clause,
    /// Its concrete YAML path.
    pub path: String,
    /// Where its key is.
    pub location: Location,
    /// False when the writer marked it (or a parent) `applicable: false`.
    pub applicable: bool,
    /// The writer's reason for not applying it.
    pub reason: Option<String>,
    /// The writer's remarks on the clause, printed in the clause's section.
    pub remarks: Option<String>,
    /// Test classes the writer gave on this node (tests only), with their locations.
    pub classes: Vec<(String, Location)>,
    /// Extra requirements this test verifies (`verifies:` on a standard test node).
    pub verifies: Vec<Link>,
    /// The writer's own procedure for this test (tests only), printed beside the standard one.
    pub procedure: Option<String>,
    /// True when the writer's procedure replaces the standard one (`replaces_standard: true`).
    pub replaces_standard: bool,
}

/// A filled blank.
#[derive(Debug)]
pub struct Filled {
    /// The clause the blank belongs to.
    pub clause: &'static Clause,
    /// The blank.
    pub blank: &'static Blank,
    /// Its concrete path (list indices filled in).
    pub path: String,
    /// Where the value is.
    pub location: Location,
    /// The value.
    pub value: BlankValue,
    /// Its qualifiers, where the writer used the qualified form (typical, one-sided limits,
    /// statistic, conditions, verification, basis, decision rule).
    pub qualifiers: Option<Qualifiers>,
}

impl Filled {
    /// How the requirement is verified where the writer said so.
    pub fn verification(&self) -> Option<Verification> {
        self.qualifiers.as_ref().and_then(|q| q.verification)
    }

    /// What the figure rests on where the writer said so.
    pub fn basis(&self) -> Option<Basis> {
        self.qualifiers.as_ref().and_then(|q| q.basis)
    }

    /// The decision rule that applies to this value: its own, else the document's, else simple
    /// acceptance (`None`).
    pub fn decision_rule<'a>(&'a self, spec: &'a Spec) -> Option<&'a StatedRule> {
        self.qualifiers
            .as_ref()
            .and_then(|q| q.decision.as_ref())
            .or(spec.decision_rule.as_ref())
    }

    /// The value as the writer wrote it, with its unit ("0.2 s", "-40 .. 85 degC").
    pub fn value_text(&self) -> String {
        match &self.value {
            BlankValue::Quantity(q) => q.to_string(),
            BlankValue::Number(_, t) | BlankValue::Text(t) => t.clone(),
            BlankValue::Range(r) => r.to_string(),
            BlankValue::Tolerance(t) => t.to_string(),
            BlankValue::Statistic(s) => s.canonical().to_owned(),
        }
    }
}

/// A blank of an included clause that has no value.
#[derive(Debug)]
pub struct EmptyBlank {
    /// The clause the blank belongs to.
    pub clause: &'static Clause,
    /// The blank.
    pub blank: &'static Blank,
    /// Its concrete path.
    pub path: String,
    /// Where the value belongs: the key when it is written empty, else the enclosing node.
    pub location: Location,
    /// Whether a release needs it filled ([`Spec::release_needs`]), set once the whole document
    /// is bound (a condition may read a value bound after this blank).
    pub(crate) needed: bool,
}

impl EmptyBlank {
    /// Whether leaving this blank empty is allowed even in a release: the catalog's `required` does
    /// not ask for it here (a project parameter, an optional group the writer leaves out, one of an
    /// "and/or" group another fills, a blank whose condition does not hold).
    pub fn is_optional(&self) -> bool {
        !self.needed
    }
}

/// The result of loading: the bound document, if the file could be parsed, and every finding.
#[derive(Debug)]
pub struct Loaded {
    /// The source, if it could be read as text.
    pub source: Option<SourceFile>,
    /// The document, if it parsed as YAML.
    pub spec: Option<Spec>,
    /// Every finding of loading and binding.
    pub diagnostics: Vec<Diagnostic>,
}

/// Loads a specification from its bytes. Never fails: problems are diagnostics.
pub fn load(path: &str, bytes: &[u8], limits: Limits) -> Loaded {
    match load::parse(bytes, limits) {
        Err(d) => Loaded {
            source: std::str::from_utf8(bytes).ok().map(|t| SourceFile {
                path: path.to_owned(),
                text: t.to_owned(),
            }),
            spec: None,
            diagnostics: vec![*d],
        },
        Ok((text, root)) => {
            let (mut spec, diagnostics) = bind::bind(&root);
            let needed: Vec<bool> = spec
                .empty
                .iter()
                .map(|e| spec.release_needs(e).is_some())
                .collect();
            for (e, n) in spec.empty.iter_mut().zip(needed) {
                e.needed = n;
            }
            Loaded {
                source: Some(SourceFile {
                    path: path.to_owned(),
                    text,
                }),
                spec: Some(spec),
                diagnostics,
            }
        }
    }
}

impl Spec {
    /// The filled value at a concrete path.
    pub fn value_at(&self, path: &str) -> Option<&Filled> {
        self.values.iter().find(|f| f.path == path)
    }

    /// Every filled value of a clause's blank (several where it sits in a list), by blank name.
    pub fn values_of<'a>(
        &'a self,
        clause: &'a str,
        blank: &'a str,
    ) -> impl Iterator<Item = &'a Filled> + 'a {
        self.values
            .iter()
            .filter(move |f| f.clause.id == clause && f.blank.name == blank)
    }

    /// The first quantity filled for a clause's blank.
    pub fn quantity(&self, clause: &str, blank: &str) -> Option<&Quantity> {
        self.values
            .iter()
            .filter(|f| f.clause.id == clause && f.blank.name == blank)
            .find_map(|f| f.value.as_quantity())
    }

    /// Whether a clause is present and applicable.
    pub fn includes(&self, clause: &str) -> bool {
        self.clauses.get(clause).is_some_and(|c| c.applicable)
    }

    /// The 8.3 equation form of the document's mode and output (`gyro.mode`, `gyro.output`); an
    /// output stated without a mode is taken as not whole-angle.
    pub fn equation_form(&self) -> Option<&'static crate::standard::ModelForm> {
        let output = self.text_at("gyro.output")?;
        let mode = self.text_at("gyro.mode").unwrap_or("");
        crate::standard::catalog().equation_form(mode, output)
    }

    /// The text of a choice or text blank at a concrete path ("gyro.mode").
    pub fn text_at(&self, path: &str) -> Option<&str> {
        self.value_at(path).and_then(|f| f.value.as_text())
    }
}
