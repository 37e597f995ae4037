//! IEEE Std 1431-2004 as data: every clause of Part I (3 to 8) and Part II (9 to 12), the blanks a
//! specification writer fills, the Annex C compliance matrix, the acceptance list of 6.2.1, the test
//! classes of 6.1, the model-equation forms of 8.3 and the documented resolutions of the standard's own
//! inconsistencies.
//!
//! The facts live in the YAML files of `src/standard/data/`, embedded at build time and parsed once by
//! [`catalog`]. A clause number, a title or an Annex C row is written there exactly once; everything else
//! (YAML paths, the procedures of Annex C rows, the blanks of shared Part II outlines) is derived by
//! `load` and checked by the tests of this module and of `tests/integration/catalog.rs`.
//!
//! # Where each clause lives in the writer's YAML document
//! - Sections: `document` (blanks of clauses 3 and 9), `gyro` (5.1 and the project's mode and output
//!   choices), `documents` (4), `requirements` (5), `quality` (6 except 6.6), `tests` (6.6 and the
//!   blanks of the clause-12 procedures), `delivery` (7), `notes` (8), `conditions` (11), `project`.
//! - A subclause's node is below its enclosing clause's node, keyed by a short snake_case word from
//!   its title; where that reads better it is one level flatter (5.3.1 is
//!   `requirements.input_rate_limits`, 5.3.3.1.1 is `requirements.drift_rate.bias`).
//! - A `0` segment stands for every item of a list the writer may repeat: input rate ranges,
//!   scale factors per range, applicable documents, the exposure levels of each 5.6.4 environment
//!   (each level names the sets of 5.6.1 to 5.6.3.3 it applies to in `levels.0.applies_to`).
//! - Clause-12 clauses have no node of their own. Their blanks sit below the node of the 6.6 test
//!   method the nearest enclosing procedure carries out (`setup.…` and `results.…` keys): 12.10.3 fills
//!   `tests.input_rate_limits.setup.…`, 12.9.4.2.2 fills `tests.scale_factor_series.errors.asymmetry.
//!   results.requirement`. Where one procedure serves several methods the outermost one holds them
//!   (12.9.3.1 under `tests.scale_factor_series`), unless the data names the methods: the four
//!   blanks of the generic 12.17 outline are repeated under every `tests.environment.<environment>`.
//! - Parameters the standard gives no blank for are project clauses ("X.…", [`Part::Project`]), each
//!   one blank at `project.<name>` (or `gyro.mode` / `gyro.output`).

mod load;
pub mod procedures;

use std::sync::OnceLock;

use serde::{Deserialize, Serialize, Serializer};

use crate::quantity::Dimension;

pub use load::DataError;

/// The part of the catalog a clause belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Part {
    /// Part I, the specification format (clauses 3 to 8).
    #[serde(rename = "I")]
    I,
    /// Part II, the test procedure (clauses 9 to 12).
    #[serde(rename = "II")]
    II,
    /// Parameters this project needs that the standard gives no blank for (ids "X.…").
    #[serde(rename = "project")]
    Project,
}

/// What a clause is, for checks and templates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClauseRole {
    /// A clause that only groups its subclauses.
    Heading,
    /// Clause 3: what the gyro is for.
    Purpose,
    /// Clause 4: a class of applicable documents.
    Document,
    /// A clause-5 requirement the writer states.
    Requirement,
    /// 5.3.12: a reference constant, listed for information and not verified by test.
    ReferenceConstant,
    /// 5.6.4.x: an environment that 5.6.1 to 5.6.3 select from.
    Environment,
    /// Clause 6 (except the 6.6 methods): a quality-assurance provision.
    QualityAssurance,
    /// A 6.6 test method.
    TestMethod,
    /// Clause 7: preparation for delivery.
    Delivery,
    /// Clause 8: notes, ordering data and the model equation.
    Note,
    /// Clauses 9 and 10: overview and description of the test procedure.
    Overview,
    /// 11.1: a standard test condition.
    Condition,
    /// 11.2: standard operating and test equipment.
    Equipment,
    /// A clause-12 procedure or a group of its subclauses.
    Procedure,
    /// A clause-12 "purpose" subclause.
    ProcedurePurpose,
    /// A clause-12 "test equipment" subclause.
    ProcedureEquipment,
    /// A clause-12 "setup and procedure" subclause.
    Setup,
    /// A clause-12 "results" subclause.
    Results,
    /// A parameter of the project part (Part::Project).
    Project,
}

/// What kind of value fills a blank.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BlankKind {
    /// One quantity.
    Value,
    /// A low .. high pair of quantities.
    Range,
    /// Nominal ± tolerance (the tolerance possibly in its own unit, ppm or %).
    Tolerance,
    /// A statistic qualifier ("maximum", "1-sigma", "peak-to-peak" …).
    Statistic,
    /// A choice of unit (the blank names the unit that other values use).
    UnitChoice,
    /// A choice among named alternatives (signs, axes, orientations, models).
    Choice,
    /// Free text (a standard, a sequence of operations, a list).
    Text,
    /// A drawing number or figure number.
    DrawingReference,
    /// The clause whose requirement a test result shall meet; the tool can fill it from the trace.
    ClauseReference,
}

/// One blank of a clause: what is written there and where in the writer's YAML document.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Blank {
    /// Short name of the blank ("positive limit").
    pub name: String,
    /// What fills it.
    pub kind: BlankKind,
    /// Canonical ASCII spellings of the bracketed unit alternatives (of the nominal, for a tolerance).
    pub units: Vec<String>,
    /// Tolerance kind only: the alternatives of the tolerance's unit.
    pub tolerance_units: Vec<String>,
    /// The standard offers an open "____" unit alternative: any unit of the right dimension.
    pub open_unit: bool,
    /// Tolerance kind only: the standard offers an open "____" alternative for the tolerance's unit.
    pub open_tolerance_unit: bool,
    /// Statistic, choice and unit-choice alternatives, canonical kebab-case.
    pub choices: Vec<String>,
    /// The standard offers an open "____" alternative among the choices.
    pub open_choice: bool,
    /// Full dot-separated YAML path of the value (`0` segments stand for each item of a list).
    pub path: String,
    /// The dimensions the nominal value may have: those of the unit alternatives (several where the
    /// dimension depends on the output type, as for the scale factor of 5.3.2). An open alternative
    /// takes any unit of one of them. Empty for a plain number or a blank that is not a quantity.
    /// Serialized as their names ("angular rate").
    #[serde(serialize_with = "dimension_names", skip_deserializing)]
    pub dimensions: Vec<Dimension>,
    /// One unit of each kind the nominal may have where the unit alternatives do not show them all
    /// (the data's `dimension_of`; empty otherwise), for messages that list what is accepted.
    pub kinds: Vec<String>,
    /// The writer may state the value as its inverse (5.3.2: "LSB/(deg/s)" for "(deg/s)/LSB"); it is
    /// inverted on load and printed as written.
    pub inverse: bool,
    /// When a release needs the blank filled (the data's `required:`, default `always`).
    #[serde(skip_deserializing)]
    pub required: Required,
    /// Part II clause references only: what the blank refers to (`references.yaml`), which the
    /// renderer fills from the document.
    #[serde(skip_serializing_if = "Option::is_none", skip_deserializing)]
    pub refers: Option<Reference>,
}

/// What a "clause ___" blank of a Part II procedure refers to.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Reference {
    /// The kind of clause the blank asks for.
    pub target: ReferenceTarget,
    /// The clauses that are that target; empty for [`ReferenceTarget::EnvironmentRequirement`],
    /// which takes the Annex C rows of each environmental test method the outline serves.
    pub refers_to: Vec<ReferenceTo>,
}

/// The kind of clause a clause-reference blank asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReferenceTarget {
    /// The requirement a results subclause judges.
    JudgedRequirement,
    /// The requirement of the environment a 12.17 test applies (its Annex C rows).
    EnvironmentRequirement,
    /// Where the temperature of a test is stated.
    TestTemperature,
    /// Where the impedances to be measured are listed.
    Impedances,
    /// Where the power to apply is stated.
    AppliedPower,
    /// Where the input reference axis is defined.
    IraDefinition,
    /// Where the input rate limits are stated.
    InputRateLimits,
    /// Where the conditions between repeated runs are stated.
    RepetitionConditions,
    /// Where the operating environmental limits are stated.
    OperatingLimits,
    /// Where the power interrupt time is stated.
    InterruptTime,
    /// Where the on-off cycles of a life or reliability test are stated.
    OnOffCycles,
    /// Where the operating life that ends a life test is stated.
    LifeCompletion,
}

/// One clause a reference names: a catalog clause, or a lettered item of one ("5.3.3.1.1 b)")
/// that is stated when one of its `keys` is filled.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ReferenceTo {
    /// The catalog clause.
    pub clause: String,
    /// The item letter within it, empty for the whole clause.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub item: String,
    /// The blank keys (relative to the clause's node) that state the item; empty: any blank or
    /// the clause's own node.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub keys: Vec<String>,
}

impl ReferenceTo {
    /// The clause as printed: "5.3.2", "5.3.3.1.1 b)", "5.3.3.2 a)".
    pub fn number(&self) -> String {
        let base = match self.clause.rsplit_once('.') {
            Some((head, l)) if l.len() == 1 && l.as_bytes()[0].is_ascii_lowercase() => {
                format!("{head} {l})")
            }
            _ => self.clause.clone(),
        };
        if self.item.is_empty() {
            base
        } else {
            format!("{base} {})", self.item)
        }
    }
}

/// When a release needs a blank filled: the standard's own conditions on its blanks, as data.
/// Serialized as the data writes it: `always`, `one-of:<group>`, `if-stated`, `when:<condition>`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Required {
    /// Every release fills it (the clause is included and applicable).
    #[default]
    Always,
    /// At least one blank of the clause's group of this name ("and/or" in the standard, as the
    /// "of full scale and/or of output" of 5.3.2.1.1).
    OneOf(String),
    /// Only where the writer states the feature: once another `if-stated` blank of the clause under
    /// the same node is filled (the trend of 5.3.3.1.1 a), which the standard lets the writer leave
    /// out), and never for a project parameter, which only serves the checks that read it.
    IfStated,
    /// Only where the condition holds.
    When(Condition),
}

/// The condition of a [`Required::When`] blank.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Condition {
    /// A choice blank of the document (`gyro.mode`, `gyro.output`) is one of these choices
    /// (`when:gyro.output=incremental-angle|frequency`).
    Is { path: String, choices: Vec<String> },
    /// A choice blank of the document is none of these choices (`when:gyro.output!=analog|ratiometric`).
    IsNot { path: String, choices: Vec<String> },
    /// One of these requirements is included and applicable (`when:stated:5.3.3.1.2.d`): a test's
    /// setup blank that serves only the requirements it judges.
    Stated(Vec<String>),
}

impl std::fmt::Display for Required {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Required::Always => f.write_str("always"),
            Required::OneOf(group) => write!(f, "one-of:{group}"),
            Required::IfStated => f.write_str("if-stated"),
            Required::When(c) => write!(f, "when:{c}"),
        }
    }
}

impl std::fmt::Display for Condition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Condition::Is { path, choices } => write!(f, "{path}={}", choices.join("|")),
            Condition::IsNot { path, choices } => write!(f, "{path}!={}", choices.join("|")),
            Condition::Stated(ids) => write!(f, "stated:{}", ids.join("|")),
        }
    }
}

impl std::str::FromStr for Required {
    type Err = String;

    /// Parses the data's `required:` text.
    fn from_str(text: &str) -> Result<Required, String> {
        let list = |s: &str| -> Vec<String> { s.split('|').map(str::to_owned).collect() };
        match text {
            "always" => return Ok(Required::Always),
            "if-stated" => return Ok(Required::IfStated),
            _ => {}
        }
        if let Some(group) = text.strip_prefix("one-of:")
            && !group.is_empty()
        {
            return Ok(Required::OneOf(group.to_owned()));
        }
        let Some(condition) = text.strip_prefix("when:") else {
            return Err(format!(
                "`required: {text}` is not always, one-of:<group>, if-stated or when:<condition>"
            ));
        };
        let condition = if let Some(ids) = condition.strip_prefix("stated:") {
            Condition::Stated(list(ids))
        } else if let Some((path, choices)) = condition.split_once("!=") {
            Condition::IsNot {
                path: path.to_owned(),
                choices: list(choices),
            }
        } else if let Some((path, choices)) = condition.split_once('=') {
            Condition::Is {
                path: path.to_owned(),
                choices: list(choices),
            }
        } else {
            return Err(format!(
                "`when:{condition}` is not <path>=<choices>, <path>!=<choices> or stated:<clauses>"
            ));
        };
        Ok(Required::When(condition))
    }
}

impl Serialize for Required {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

fn dimension_names<S: Serializer>(d: &[Dimension], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(d.iter().map(Dimension::name))
}

/// One clause of the standard (or of the project part).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Clause {
    /// "5.3.1", "5.3.3.1.2.a", "12.9.4.2.2", "X.5.3.11.bandwidth".
    pub id: String,
    /// The standard's title; for lettered items their short subject.
    pub title: String,
    /// Part I, Part II or the project part.
    pub part: Part,
    /// What the clause is.
    pub role: ClauseRole,
    /// The YAML node that holds this clause, None where the clause has no node of its own.
    pub path: Option<String>,
    /// The blanks the writer fills.
    pub blanks: Vec<Blank>,
    /// 6.6 test methods only: the clause-12 procedure that carries the method out.
    pub procedure: Option<String>,
    /// One line, in this project's words, on what the writer states here.
    pub summary: String,
    /// Part I: this project's sentence stating the requirement with its filled values (the data's
    /// `sentence:`), checked against the clause's blanks when the catalog loads.
    #[serde(skip)]
    pub sentence: Option<Sentence>,
}

/// A clause's requirement as one sentence of this project's wording, with references to the
/// clause's blanks where the writer's values go.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sentence {
    /// The parts in reading order.
    pub parts: Vec<SentencePart>,
}

/// A part of a [`Sentence`].
#[derive(Clone, Debug, PartialEq)]
pub enum SentencePart {
    /// Words of the sentence.
    Text(String),
    /// The value of the clause's blank at this index of [`Clause::blanks`] (`{key}` in the data).
    Blank(usize),
    /// Text and blanks left out when none of its blanks has a value (`[ … ]` in the data).
    Optional(Vec<SentencePart>),
    /// Text and blanks printed when one of its blanks has a value, else the words that say what
    /// holds without them (`[ … | … ]` in the data: "with no trend stated, …").
    Alternative {
        /// The part with blanks.
        parts: Vec<SentencePart>,
        /// The words printed instead when none of them is filled.
        otherwise: String,
    },
}

/// One row of Annex C.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ComplianceRow {
    /// The clause-5 requirement ("5.5.10").
    pub requirement: String,
    /// Its 6.6 test methods as printed (plain misprints corrected); empty for an N/A row.
    pub tests: Vec<String>,
    /// Derived: the clause-12 procedure of each test, in the same order.
    pub procedures: Vec<String>,
}

/// A requirement-to-test link the trace adds to Annex C, as a note's resolution.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TraceLink {
    /// The clause-5 requirement (a lettered item or a clause Annex C leaves without this test).
    pub requirement: String,
    /// The 6.6 test methods that also verify it.
    pub tests: Vec<String>,
    /// Derived: the clause-12 procedure of each test.
    pub procedures: Vec<String>,
    /// The first clause of the note that explains the link.
    pub note: String,
}

/// An inconsistency of the standard and how this project resolves it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Note {
    /// The clauses involved.
    pub clauses: Vec<String>,
    /// What the standard says that does not fit together.
    pub issue: String,
    /// What cvgspec does about it.
    pub resolution: String,
}

/// 6.1: a class of tests (acceptance, sample, qualification, reliability).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TestClass {
    /// Kebab-case id used in specifications ("acceptance").
    pub id: String,
    /// The standard's title.
    pub title: String,
    /// The clause that describes the class.
    pub clause: String,
}

/// 8.3: one form of the model equation, chosen by the output type.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelForm {
    /// The output type ("analog", "digital", "frequency", "ratiometric", "whole-angle").
    pub output: String,
    /// The symbol of the gyro output in the equation ("Vo", "Vd", "F", "Vo", "dtheta_pickoff/dt").
    pub symbol: String,
    /// The unit of the gyro output (canonical ASCII).
    pub output_unit: String,
    /// The unit 8.3 gives for the nominal scale factor S0 (canonical ASCII).
    pub s0_unit: String,
    /// Extra terms of this form beyond the common [I + D][1 + 1e-6 εK]^-1 ("Kr", "Vref", "Vp").
    pub extra_terms: Vec<String>,
}

/// IEEE Std 1431-2004 as data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Catalog {
    /// "IEEE 1431-2004".
    pub standard: String,
    /// Document order: Part I (3 to 8), Part II (9 to 12), then the project part.
    pub clauses: Vec<Clause>,
    /// Annex C, one entry per printed row, in the printed order.
    pub compliance: Vec<ComplianceRow>,
    /// 6.2.1: the test methods usually run at acceptance.
    pub acceptance_tests: Vec<String>,
    /// 6.1 (and 6.2.2): the classes of tests.
    pub test_classes: Vec<TestClass>,
    /// 8.3: the forms of the model equation.
    pub model_forms: Vec<ModelForm>,
    /// The standard's own inconsistencies and their resolutions.
    pub notes: Vec<Note>,
    /// Links the trace adds to Annex C to apply those resolutions.
    pub trace_links: Vec<TraceLink>,
    /// Clauses 11 and 12 as procedures a technician can run (`procedures.yaml`).
    #[serde(skip)]
    pub procedures: procedures::Procedures,
    /// Position of each clause in `clauses` by id, built once with the catalog: `clause` is called
    /// for every clause by the trace and the renderer.
    #[serde(skip)]
    index: std::collections::HashMap<String, usize>,
}

/// The catalog, parsed once from the embedded data.
pub fn catalog() -> &'static Catalog {
    static CATALOG: OnceLock<Catalog> = OnceLock::new();
    // The embedded data is part of the program; `tests::embedded_data_loads` proves it parses, so a
    // failure here is a build defect, not a user error.
    CATALOG.get_or_init(|| load::embedded().expect("embedded IEEE 1431 catalog data is valid"))
}

impl Catalog {
    /// The clause with this id.
    pub fn clause(&self, id: &str) -> Option<&Clause> {
        self.index.get(id).map(|&i| &self.clauses[i])
    }

    /// The clause whose node is at `path`.
    pub fn by_path(&self, path: &str) -> Option<&Clause> {
        self.clauses
            .iter()
            .find(|c| c.path.as_deref() == Some(path))
    }

    /// The blank at `path` and its clause.
    pub fn blank_by_path(&self, path: &str) -> Option<(&Clause, &Blank)> {
        self.clauses
            .iter()
            .find_map(|c| c.blanks.iter().find(|b| b.path == path).map(|b| (c, b)))
    }

    /// The direct subclauses of `id`, in document order.
    pub fn children<'a>(&'a self, id: &'a str) -> impl Iterator<Item = &'a Clause> + 'a {
        self.clauses
            .iter()
            .filter(move |c| parent_id(&c.id) == Some(id))
    }

    /// The test methods that verify a requirement: its Annex C row, then the trace links.
    pub fn tests_for<'a>(&'a self, requirement: &'a str) -> impl Iterator<Item = &'a str> + 'a {
        let row = self.compliance_for(requirement).into_iter();
        let links = self
            .trace_links
            .iter()
            .filter(move |l| l.requirement == requirement);
        row.flat_map(|r| r.tests.iter())
            .chain(links.flat_map(|l| l.tests.iter()))
            .map(String::as_str)
    }

    /// The Annex C row of a clause-5 requirement.
    pub fn compliance_for(&self, requirement: &str) -> Option<&ComplianceRow> {
        self.compliance
            .iter()
            .find(|r| r.requirement == requirement)
    }

    /// The clause-12 procedure that carries out a 6.6 test method.
    pub fn procedure_of(&self, test_method: &str) -> Option<&Clause> {
        self.clause(test_method)?
            .procedure
            .as_deref()
            .and_then(|p| self.clause(p))
    }

    /// The 8.3 model equation form for an operating mode and an output type (the `gyro.mode` and
    /// `gyro.output` choices). Whole-angle mode always takes the whole-angle form. Otherwise the
    /// output decides; an incremental-angle (pulse) output also takes the whole-angle form, because
    /// each pulse is a fixed angle and the device delivers a count per data interval, which is that
    /// form's Δθ/Δt with S0 in angle per pulse (the frequency form would describe the pulse rate
    /// instead and lose the count's unit).
    pub fn equation_form(&self, mode: &str, output: &str) -> Option<&ModelForm> {
        let form = if mode == "whole-angle" || output == "incremental-angle" {
            "whole-angle"
        } else {
            output
        };
        self.model_forms.iter().find(|f| f.output == form)
    }

    /// The 6.6 test methods a clause-12 procedure carries out.
    pub fn tests_of<'a>(&'a self, procedure: &'a str) -> impl Iterator<Item = &'a Clause> + 'a {
        self.clauses
            .iter()
            .filter(move |c| c.procedure.as_deref() == Some(procedure))
    }
}

/// The id of the enclosing clause: "5.3.1" → "5.3", "5.3.3.1.2.a" → "5.3.3.1.2", "5" → None.
/// Project ids ("X.5.3.11.bandwidth") have no parent.
pub fn parent_id(id: &str) -> Option<&str> {
    if id.starts_with("X.") {
        return None;
    }
    id.rfind('.').map(|i| &id[..i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_data_loads() {
        let catalog = load::embedded().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(catalog.standard, "IEEE 1431-2004");
    }

    #[test]
    fn parent_ids() {
        assert_eq!(parent_id("5.3.1"), Some("5.3"));
        assert_eq!(parent_id("5.3.3.1.2.a"), Some("5.3.3.1.2"));
        assert_eq!(parent_id("5"), None);
        assert_eq!(parent_id("X.5.3.11.bandwidth"), None);
    }
}
