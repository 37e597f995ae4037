//! Builds the [`Catalog`] from the embedded YAML data: derives every YAML path from the short keys of
//! the data, expands the blanks of Part II procedures under the test methods they serve, derives the
//! procedures of the Annex C rows, and rejects data that does not hold together.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

use serde::Deserialize;

use crate::quantity::{Dimension, Unit, UnitError};

use super::{
    Blank, BlankKind, Catalog, Clause, ClauseRole, ComplianceRow, Condition, ModelForm, Note, Part,
    Reference, ReferenceTarget, ReferenceTo, Required, Sentence, SentencePart, TestClass,
    TraceLink, parent_id,
};

/// Keys the specification loader handles on every clause node; no blank may use them.
pub const RESERVED_KEYS: [&str; 5] = ["applicable", "reason", "classes", "verifies", "remarks"];

/// The data files as build.rs wrote them in JSON (from `data/*.yaml`), in the order their clauses
/// appear in the catalog.
macro_rules! data {
    ($name:literal) => {
        (
            concat!($name, ".yaml"),
            include_str!(concat!(env!("OUT_DIR"), "/", $name, ".json")),
        )
    };
}
const CLAUSE_FILES: [(&str, &str); 3] = [data!("part1"), data!("part2"), data!("project")];
const ANNEX_C: (&str, &str) = data!("annex_c");
const LISTS: (&str, &str) = data!("lists");
const NOTES: (&str, &str) = data!("notes");
const TRACE: (&str, &str) = data!("trace");
const REFERENCES: (&str, &str) = data!("references");
const PROCEDURES: (&str, &str) = data!("procedures");

/// A defect of the catalog data.
#[derive(Debug, Clone, PartialEq)]
pub enum DataError {
    /// A data file is not valid YAML for its type.
    Parse { file: String, message: String },
    /// Two clauses have the same id.
    DuplicateId { id: String },
    /// A clause's enclosing clause is not in the catalog (or comes after it).
    MissingParent { id: String },
    /// A clause gives a relative key but no enclosing clause has a node.
    NoParentPath { id: String },
    /// A clause gives both a key and a path, or a blank both or neither.
    PathSpec { id: String, reason: String },
    /// A path is not dot-separated snake_case segments (or list indices).
    MalformedPath { id: String, path: String },
    /// A blank uses a key the specification loader reserves.
    ReservedKey { id: String, path: String },
    /// Two clauses or two blanks share a path.
    DuplicatePath { path: String },
    /// A blank path does not lie below the node it belongs to.
    OutsideNode {
        id: String,
        path: String,
        node: String,
    },
    /// A reference to a clause that does not exist or is of the wrong kind.
    BadReference {
        id: String,
        reference: String,
        reason: String,
    },
    /// A Part II clause has blanks but serves no test method and gives no absolute paths.
    NoTestNode { id: String },
    /// A blank's `required:` does not parse or names what the catalog does not hold.
    Required {
        id: String,
        blank: String,
        reason: String,
    },
    /// A unit of a blank does not parse, or is not of the blank's dimension.
    Unit {
        id: String,
        blank: String,
        error: UnitError,
    },
}

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DataError::Parse { file, message } => write!(f, "catalog data {file}: {message}"),
            DataError::DuplicateId { id } => write!(f, "clause {id} appears twice"),
            DataError::MissingParent { id } => {
                write!(
                    f,
                    "clause {id} comes before (or without) its enclosing clause"
                )
            }
            DataError::NoParentPath { id } => {
                write!(
                    f,
                    "clause {id} has a key but no enclosing clause has a node"
                )
            }
            DataError::PathSpec { id, reason } => write!(f, "clause {id}: {reason}"),
            DataError::MalformedPath { id, path } => {
                write!(
                    f,
                    "clause {id}: path \"{path}\" is not dot-separated snake_case keys"
                )
            }
            DataError::ReservedKey { id, path } => {
                write!(f, "clause {id}: blank path \"{path}\" uses a reserved key")
            }
            DataError::DuplicatePath { path } => write!(f, "path \"{path}\" is used twice"),
            DataError::OutsideNode { id, path, node } => {
                write!(
                    f,
                    "clause {id}: blank \"{path}\" does not lie below node \"{node}\""
                )
            }
            DataError::BadReference {
                id,
                reference,
                reason,
            } => write!(f, "clause {id}: reference {reference}: {reason}"),
            DataError::NoTestNode { id } => write!(
                f,
                "clause {id} has blanks but carries out no test method to hold them"
            ),
            DataError::Unit { id, blank, error } => {
                write!(f, "clause {id}, blank \"{blank}\": {error}")
            }
            DataError::Required { id, blank, reason } => {
                write!(f, "clause {id}, blank \"{blank}\": {reason}")
            }
        }
    }
}

impl std::error::Error for DataError {}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ClauseFile {
    clauses: Vec<RawClause>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawClause {
    id: String,
    title: String,
    role: ClauseRole,
    /// Node key relative to the nearest enclosing clause that has a node.
    #[serde(default)]
    key: Option<String>,
    /// Absolute node path (top-level sections).
    #[serde(default)]
    path: Option<String>,
    #[serde(default)]
    summary: Option<String>,
    /// Part I: the requirement as a sentence, `{key}` naming a blank by its key (or path) and
    /// `[ … ]` enclosing words dropped when none of their blanks is filled.
    #[serde(default)]
    sentence: Option<String>,
    #[serde(default)]
    procedure: Option<String>,
    /// Part II: the test methods whose nodes hold this clause's blanks ("6.6.17.*" = every
    /// subclause of 6.6.17). Default: the test methods of the nearest enclosing procedure.
    #[serde(default)]
    under: Vec<String>,
    #[serde(default)]
    blanks: Vec<RawBlank>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBlank {
    name: String,
    kind: BlankKind,
    /// Relative to the clause's node (or, in Part II, to each test node that holds the clause).
    #[serde(default)]
    key: Option<String>,
    /// Absolute, for clauses without a node of their own.
    #[serde(default)]
    path: Option<String>,
    #[serde(default)]
    units: Vec<String>,
    #[serde(default)]
    tolerance_units: Vec<String>,
    /// Units whose dimensions the blank admits, where the alternatives alone are ambiguous ("g" is
    /// gravity unless `dimension_of: [kg]` says the blank is a mass) or incomplete.
    #[serde(default)]
    dimension_of: Vec<String>,
    #[serde(default)]
    open_unit: bool,
    #[serde(default)]
    open_tolerance_unit: bool,
    #[serde(default)]
    choices: Vec<String>,
    #[serde(default)]
    open_choice: bool,
    /// The writer may state the value as its inverse (see [`Blank::inverse`]).
    #[serde(default)]
    inverse: bool,
    /// When a release needs the blank (see [`Required`]); default `always`, and `if-stated` for a
    /// project parameter under `project`.
    #[serde(default)]
    required: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AnnexFile {
    rows: Vec<RawRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRow {
    requirement: String,
    #[serde(default)]
    tests: Vec<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ListsFile {
    standard: String,
    acceptance_tests: Vec<String>,
    test_classes: Vec<TestClass>,
    model_forms: Vec<ModelForm>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TraceFile {
    links: Vec<RawLink>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLink {
    requirement: String,
    tests: Vec<String>,
    note: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NotesFile {
    notes: Vec<Note>,
}

/// Reads one data file: the embedded data is JSON (build.rs wrote it from the YAML), data given
/// by a test is YAML; both go into the same types and through the same checks.
pub(super) fn parse<T: for<'de> Deserialize<'de>>(
    (file, text): (&str, &str),
) -> Result<T, DataError> {
    let error = |message: String| DataError::Parse {
        file: file.to_string(),
        message,
    };
    if text.starts_with('{') {
        serde_json::from_str(text).map_err(|e| error(e.to_string()))
    } else {
        serde_saphyr::from_str(text).map_err(|e| error(e.to_string()))
    }
}

/// Parses and checks the embedded data.
pub fn embedded() -> Result<Catalog, DataError> {
    let mut catalog = from_sources(&CLAUSE_FILES, ANNEX_C, LISTS, NOTES, TRACE, REFERENCES)?;
    catalog.procedures = super::procedures::parse(PROCEDURES.0, PROCEDURES.1, &catalog)?;
    Ok(catalog)
}

/// Parses and checks catalog data given as (file name, text) pairs.
fn from_sources(
    clause_files: &[(&str, &str)],
    annex: (&str, &str),
    lists: (&str, &str),
    notes: (&str, &str),
    trace: (&str, &str),
    references: (&str, &str),
) -> Result<Catalog, DataError> {
    let mut raw = Vec::new();
    for &file in clause_files {
        raw.extend(parse::<ClauseFile>(file)?.clauses);
    }
    let annex: AnnexFile = parse(annex)?;
    let lists: ListsFile = parse(lists)?;
    let notes: NotesFile = parse(notes)?;
    let trace: TraceFile = parse(trace)?;
    let references: ReferencesFile = parse(references)?;
    let mut catalog = build(raw, annex.rows, lists, notes.notes, trace.links)?;
    attach_references(&mut catalog, references.references)?;
    Ok(catalog)
}

/// `references.yaml`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ReferencesFile {
    references: Vec<RawReference>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawReference {
    clause: String,
    key: String,
    target: ReferenceTarget,
    refers_to: Vec<RawReferenceTo>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RawReferenceTo {
    Clause(String),
    Item {
        clause: String,
        item: String,
        keys: Vec<String>,
    },
}

/// Puts each entry of `references.yaml` on its blank: every Part II clause-reference blank needs
/// exactly one, naming clauses the catalog has.
fn attach_references(catalog: &mut Catalog, raw: Vec<RawReference>) -> Result<(), DataError> {
    let mut by_blank: BTreeMap<(String, String), Reference> = BTreeMap::new();
    for r in raw {
        let refers_to: Vec<ReferenceTo> = r
            .refers_to
            .into_iter()
            .map(|t| match t {
                RawReferenceTo::Clause(clause) => ReferenceTo {
                    clause,
                    item: String::new(),
                    keys: Vec::new(),
                },
                RawReferenceTo::Item { clause, item, keys } => ReferenceTo { clause, item, keys },
            })
            .collect();
        for t in &refers_to {
            if catalog.clause(&t.clause).is_none() {
                return Err(DataError::BadReference {
                    id: r.clause.clone(),
                    reference: t.clause.clone(),
                    reason: "references.yaml names a clause the catalog does not have".into(),
                });
            }
        }
        let key = (r.clause.clone(), r.key.clone());
        let reference = Reference {
            target: r.target,
            refers_to,
        };
        if by_blank.insert(key, reference).is_some() {
            return Err(DataError::BadReference {
                id: r.clause,
                reference: r.key,
                reason: "references.yaml lists the blank twice".into(),
            });
        }
    }
    let mut used: BTreeSet<(String, String)> = BTreeSet::new();
    for c in &mut catalog.clauses {
        if c.part != Part::II {
            continue;
        }
        let holders: Vec<String> = c
            .blanks
            .iter()
            .filter(|b| b.kind == BlankKind::ClauseReference)
            .map(|b| b.path.clone())
            .collect();
        for b in c
            .blanks
            .iter_mut()
            .filter(|b| b.kind == BlankKind::ClauseReference)
        {
            let found = by_blank
                .iter()
                .find(|((id, key), _)| *id == c.id && b.path.ends_with(&format!(".{key}")));
            match found {
                Some((k, r)) => {
                    b.refers = Some(r.clone());
                    used.insert(k.clone());
                }
                None => {
                    return Err(DataError::BadReference {
                        id: c.id.clone(),
                        reference: b.path.clone(),
                        reason: format!(
                            "references.yaml does not say what this clause reference refers to (blanks: {})",
                            holders.join(", ")
                        ),
                    });
                }
            }
        }
    }
    if let Some(((id, key), _)) = by_blank.iter().find(|(k, _)| !used.contains(*k)) {
        return Err(DataError::BadReference {
            id: id.clone(),
            reference: key.clone(),
            reason: "references.yaml names a blank the clause does not have".into(),
        });
    }
    Ok(())
}

fn part_of(id: &str) -> Part {
    match id.split('.').next().and_then(|s| s.parse::<u32>().ok()) {
        Some(n) if n >= 9 => Part::II,
        Some(_) => Part::I,
        None => Part::Project,
    }
}

fn well_formed(path: &str) -> bool {
    !path.is_empty()
        && path.split('.').all(|seg| {
            let mut chars = seg.chars();
            match chars.next() {
                Some(c) if c.is_ascii_lowercase() => {
                    chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
                }
                Some(c) if c.is_ascii_digit() => chars.all(|c| c.is_ascii_digit()),
                _ => false,
            }
        })
}

/// Lower-cases the first letter of a title unless the first word is an acronym ("ESD").
fn lower_first(title: &str) -> String {
    let mut chars = title.chars();
    match (chars.next(), chars.next()) {
        (Some(a), Some(b)) if !b.is_uppercase() => a
            .to_lowercase()
            .chain(title[a.len_utf8()..].chars())
            .collect(),
        _ => title.to_string(),
    }
}

/// "the leak test", "the polarity test", "the drift rate test series".
fn test_phrase(subject: &str) -> String {
    let subject = lower_first(subject);
    if ["test", "tests", "series"]
        .iter()
        .any(|end| subject.ends_with(end))
    {
        format!("the {subject}")
    } else {
        format!("the {subject} test")
    }
}

/// The summary of a clause whose role says what it holds (headings, test methods, procedure
/// subclauses); other roles carry a summary in the data.
fn default_summary(
    role: ClauseRole,
    title: &str,
    parent: Option<(&str, ClauseRole)>,
) -> Option<String> {
    let subject = parent.map_or(title, |(t, _)| t);
    Some(match role {
        ClauseRole::Heading => format!("Groups the subclauses on {}.", lower_first(title)),
        ClauseRole::TestMethod => match parent {
            Some((p, ClauseRole::TestMethod)) => format!(
                "Includes the test method \"{title}\" of {} and names the test classes it runs in.",
                lower_first(p)
            ),
            _ => format!(
                "Includes the test method \"{title}\" and names the test classes it runs in."
            ),
        },
        ClauseRole::Procedure => format!(
            "Procedure for {}; its subclauses give the details.",
            lower_first(title)
        ),
        ClauseRole::ProcedurePurpose => format!("Why {} is run.", test_phrase(subject)),
        ClauseRole::ProcedureEquipment => format!(
            "The equipment {} needs besides the standard operating equipment.",
            test_phrase(subject)
        ),
        ClauseRole::Setup => format!("How {} is set up and run.", test_phrase(subject)),
        ClauseRole::Results => format!(
            "How the results of {} are reduced and which requirement they must meet.",
            test_phrase(subject)
        ),
        _ => return None,
    })
}

/// Parses a clause's `sentence:`: `{key}` is the blank with that key (index into `keys`), `[ … ]`
/// an optional part (not nested); every other character is text.
fn parse_sentence(text: &str, keys: &[&str]) -> Result<Sentence, String> {
    let mut outer: Vec<SentencePart> = Vec::new();
    let mut optional: Option<Vec<SentencePart>> = None;
    // After a "|" inside [ … ]: the words printed when none of the part's blanks is filled.
    let mut otherwise: Option<String> = None;
    let mut words = String::new();
    let mut chars = text.chars();
    let flush = |words: &mut String, to: &mut Vec<SentencePart>| {
        if !words.is_empty() {
            to.push(SentencePart::Text(std::mem::take(words)));
        }
    };
    while let Some(ch) = chars.next() {
        let open = optional.is_some();
        if let Some(alt) = otherwise.as_mut() {
            match ch {
                ']' => {
                    let parts = optional.take().unwrap_or_default();
                    outer.push(SentencePart::Alternative {
                        parts,
                        otherwise: otherwise.take().unwrap_or_default(),
                    });
                }
                '[' | '{' | '}' | '|' => {
                    return Err(format!(
                        "\"{ch}\" after \"|\": the words without blanks are plain text"
                    ));
                }
                c => alt.push(c),
            }
            continue;
        }
        let to = optional.as_mut().unwrap_or(&mut outer);
        match ch {
            '|' if open => {
                flush(&mut words, to);
                if !to.iter().any(|p| matches!(p, SentencePart::Blank(_))) {
                    return Err("an optional part [ … | … ] names no blank".into());
                }
                otherwise = Some(String::new());
            }
            '{' => {
                flush(&mut words, to);
                let key: String = chars.by_ref().take_while(|&c| c != '}').collect();
                let i = keys
                    .iter()
                    .position(|k| *k == key)
                    .ok_or_else(|| format!("{{{key}}} names no blank of the clause"))?;
                to.push(SentencePart::Blank(i));
            }
            '[' if !open => {
                flush(&mut words, to);
                optional = Some(Vec::new());
            }
            ']' if open => {
                flush(&mut words, to);
                let group = optional.take().unwrap_or_default();
                if !group.iter().any(|p| matches!(p, SentencePart::Blank(_))) {
                    return Err("an optional part [ … ] names no blank".into());
                }
                outer.push(SentencePart::Optional(group));
            }
            '[' | ']' | '}' | '|' => return Err(format!("unbalanced \"{ch}\"")),
            c => words.push(c),
        }
    }
    if optional.is_some() || otherwise.is_some() {
        return Err("an optional part [ … ] is not closed".into());
    }
    flush(&mut words, &mut outer);
    Ok(Sentence { parts: outer })
}

fn build(
    raw: Vec<RawClause>,
    rows: Vec<RawRow>,
    lists: ListsFile,
    notes: Vec<Note>,
    links: Vec<RawLink>,
) -> Result<Catalog, DataError> {
    // Pass 1: ids, parents, node paths.
    let mut index: BTreeMap<String, usize> = BTreeMap::new();
    let mut node: Vec<Option<String>> = Vec::with_capacity(raw.len());
    for (i, c) in raw.iter().enumerate() {
        if index.insert(c.id.clone(), i).is_some() {
            return Err(DataError::DuplicateId { id: c.id.clone() });
        }
        if let Some(p) = parent_id(&c.id)
            && !index.contains_key(p)
        {
            return Err(DataError::MissingParent { id: c.id.clone() });
        }
        let path = match (&c.key, &c.path) {
            (Some(_), Some(_)) => {
                return Err(DataError::PathSpec {
                    id: c.id.clone(),
                    reason: "give a key or a path, not both".into(),
                });
            }
            (None, Some(p)) => Some(p.clone()),
            (Some(k), None) => {
                let mut anc = parent_id(&c.id);
                let base = loop {
                    match anc {
                        Some(a) => {
                            if let Some(p) = &node[index[a]] {
                                break p.clone();
                            }
                            anc = parent_id(a);
                        }
                        None => return Err(DataError::NoParentPath { id: c.id.clone() }),
                    }
                };
                Some(format!("{base}.{k}"))
            }
            (None, None) => None,
        };
        if let Some(p) = &path
            && !well_formed(p)
        {
            return Err(DataError::MalformedPath {
                id: c.id.clone(),
                path: p.clone(),
            });
        }
        node.push(path);
    }

    // Procedures of the 6.6 test methods.
    for c in &raw {
        if let Some(p) = &c.procedure {
            let ok = index
                .get(p.as_str())
                .is_some_and(|&j| raw[j].id.starts_with("12.") && part_of(p) == Part::II);
            if !ok || c.role != ClauseRole::TestMethod {
                return Err(DataError::BadReference {
                    id: c.id.clone(),
                    reference: p.clone(),
                    reason: "a 6.6 test method's procedure must be a clause-12 clause".into(),
                });
            }
        }
    }
    let tests_of = |proc_id: &str| -> Vec<usize> {
        raw.iter()
            .enumerate()
            .filter(|(_, c)| c.procedure.as_deref() == Some(proc_id))
            .map(|(i, _)| i)
            .collect()
    };

    // Pass 2: blanks.
    let mut clauses = Vec::with_capacity(raw.len());
    let mut seen_paths: BTreeSet<String> = node.iter().flatten().cloned().collect();
    if seen_paths.len() != node.iter().flatten().count() {
        let mut s = BTreeSet::new();
        for p in node.iter().flatten() {
            if !s.insert(p) {
                return Err(DataError::DuplicatePath { path: p.clone() });
            }
        }
    }
    for (i, c) in raw.iter().enumerate() {
        let part = part_of(&c.id);
        // The nodes that hold this clause's relative blank keys.
        let holders: Vec<String> = if let Some(p) = &node[i] {
            vec![p.clone()]
        } else if part == Part::II && c.blanks.iter().any(|b| b.key.is_some()) {
            test_nodes(c, &raw, &index, &node, &tests_of)?
        } else {
            Vec::new()
        };
        let mut blanks = Vec::new();
        for b in &c.blanks {
            let dimensions = blank_dimensions(&c.id, b)?;
            let stated = b
                .required
                .as_deref()
                .map(str::parse::<Required>)
                .transpose();
            let stated = stated.map_err(|reason| DataError::Required {
                id: c.id.clone(),
                blank: b.name.clone(),
                reason,
            })?;
            let paths: Vec<String> = match (&b.key, &b.path) {
                (Some(k), None) if !holders.is_empty() => {
                    holders.iter().map(|h| format!("{h}.{k}")).collect()
                }
                (None, Some(p)) => vec![p.clone()],
                _ => {
                    return Err(DataError::PathSpec {
                        id: c.id.clone(),
                        reason: format!(
                            "blank \"{}\" needs a key (on a clause with a node) or an absolute path",
                            b.name
                        ),
                    });
                }
            };
            for path in paths {
                if !well_formed(&path) {
                    return Err(DataError::MalformedPath {
                        id: c.id.clone(),
                        path,
                    });
                }
                if path.split('.').any(|s| RESERVED_KEYS.contains(&s)) {
                    return Err(DataError::ReservedKey {
                        id: c.id.clone(),
                        path,
                    });
                }
                if let Some(n) = &node[i]
                    && !path.starts_with(&format!("{n}."))
                {
                    return Err(DataError::OutsideNode {
                        id: c.id.clone(),
                        path,
                        node: n.clone(),
                    });
                }
                if !seen_paths.insert(path.clone()) {
                    return Err(DataError::DuplicatePath { path });
                }
                blanks.push(Blank {
                    name: b.name.clone(),
                    kind: b.kind,
                    units: b.units.clone(),
                    tolerance_units: b.tolerance_units.clone(),
                    open_unit: b.open_unit,
                    open_tolerance_unit: b.open_tolerance_unit,
                    choices: b.choices.clone(),
                    open_choice: b.open_choice,
                    kinds: b.dimension_of.clone(),
                    inverse: b.inverse,
                    required: stated.clone().unwrap_or_else(|| {
                        // A project parameter only serves the checks that read it; the revision
                        // record, approvals and markings are the writer's to give.
                        let optional = [
                            "project.",
                            "document.revisions.",
                            "document.approvals.",
                            "document.markings.",
                        ];
                        if part == Part::Project && optional.iter().any(|p| path.starts_with(p)) {
                            Required::IfStated
                        } else {
                            Required::Always
                        }
                    }),
                    path,
                    dimensions: dimensions.clone(),
                    refers: None,
                });
            }
        }
        let parent = parent_id(&c.id).map(|p| (raw[index[p]].title.as_str(), raw[index[p]].role));
        let summary = match &c.summary {
            Some(s) => s.clone(),
            None => {
                default_summary(c.role, &c.title, parent).ok_or_else(|| DataError::PathSpec {
                    id: c.id.clone(),
                    reason: "this role needs an explicit summary".into(),
                })?
            }
        };
        let sentence = match &c.sentence {
            Some(text) if part == Part::I && blanks.len() == c.blanks.len() => {
                let keys: Vec<&str> = c
                    .blanks
                    .iter()
                    .map(|b| b.key.as_deref().or(b.path.as_deref()).unwrap_or_default())
                    .collect();
                Some(
                    parse_sentence(text, &keys).map_err(|reason| DataError::BadReference {
                        id: c.id.clone(),
                        reference: "sentence".into(),
                        reason,
                    })?,
                )
            }
            Some(_) => {
                return Err(DataError::PathSpec {
                    id: c.id.clone(),
                    reason: "a sentence is for Part I clauses".into(),
                });
            }
            None => None,
        };
        clauses.push(Clause {
            id: c.id.clone(),
            title: c.title.clone(),
            part,
            role: c.role,
            path: node[i].clone(),
            blanks,
            procedure: c.procedure.clone(),
            summary,
            sentence,
        });
    }

    // Annex C and the trace links: tests must be 6.6 methods; procedures are derived from them.
    let procedures_of = |requirement: &str, tests: &[String]| -> Result<Vec<String>, DataError> {
        if !index.contains_key(requirement) || !requirement.starts_with('5') {
            return Err(DataError::BadReference {
                id: "Annex C".into(),
                reference: requirement.to_string(),
                reason: "not a clause-5 requirement".into(),
            });
        }
        tests
            .iter()
            .map(|t| {
                index
                    .get(t.as_str())
                    .and_then(|&j| raw[j].procedure.clone())
                    .ok_or_else(|| DataError::BadReference {
                        id: requirement.to_string(),
                        reference: t.clone(),
                        reason: "a test must be a 6.6 test method with a procedure".into(),
                    })
            })
            .collect()
    };
    let mut compliance = Vec::with_capacity(rows.len());
    for r in rows {
        let procedures = procedures_of(&r.requirement, &r.tests)?;
        compliance.push(ComplianceRow {
            requirement: r.requirement,
            tests: r.tests,
            procedures,
        });
    }
    let mut trace_links = Vec::with_capacity(links.len());
    for l in links {
        let procedures = procedures_of(&l.requirement, &l.tests)?;
        if !notes.iter().any(|n| n.clauses.first() == Some(&l.note)) {
            return Err(DataError::BadReference {
                id: l.requirement.clone(),
                reference: l.note.clone(),
                reason: "a trace link must name a note by its first clause".into(),
            });
        }
        trace_links.push(TraceLink {
            requirement: l.requirement,
            tests: l.tests,
            procedures,
            note: l.note,
        });
    }
    for t in &lists.acceptance_tests {
        if index
            .get(t.as_str())
            .is_none_or(|&j| raw[j].role != ClauseRole::TestMethod)
        {
            return Err(DataError::BadReference {
                id: "6.2.1".into(),
                reference: t.clone(),
                reason: "an acceptance test must be a 6.6 test method".into(),
            });
        }
    }
    for n in &notes {
        for c in &n.clauses {
            if !index.contains_key(c.as_str()) {
                return Err(DataError::BadReference {
                    id: "notes".into(),
                    reference: c.clone(),
                    reason: "a note names a clause that is not in the catalog".into(),
                });
            }
        }
    }

    check_required(&clauses)?;

    let index = clauses
        .iter()
        .enumerate()
        .map(|(i, c)| (c.id.clone(), i))
        .collect();
    Ok(Catalog {
        index,
        standard: lists.standard,
        clauses,
        compliance,
        acceptance_tests: lists.acceptance_tests,
        test_classes: lists.test_classes,
        model_forms: lists.model_forms,
        notes,
        trace_links,
        procedures: Default::default(),
    })
}

/// The parent node of a blank's path ("requirements.drift_rate.bias.trend" for its `trend.limit`).
pub(super) fn parent_path(path: &str) -> &str {
    path.rfind('.').map_or("", |i| &path[..i])
}

/// Checks what the `required:` of every blank names: a condition's path is a choice blank and its
/// choices are that blank's; a stated clause is a clause-5 requirement; a one-of group has at least
/// two blanks of one clause below one node.
fn check_required(clauses: &[Clause]) -> Result<(), DataError> {
    let err = |c: &Clause, b: &Blank, reason: String| DataError::Required {
        id: c.id.clone(),
        blank: b.name.clone(),
        reason,
    };
    for c in clauses {
        for b in &c.blanks {
            match &b.required {
                Required::Always | Required::IfStated => {}
                Required::OneOf(group) => {
                    let members: Vec<&Blank> = c
                        .blanks
                        .iter()
                        .filter(|o| o.required == b.required)
                        .collect();
                    if members.len() < 2
                        || members
                            .iter()
                            .any(|o| parent_path(&o.path) != parent_path(&b.path))
                    {
                        return Err(err(
                            c,
                            b,
                            format!(
                                "one-of:{group} needs two or more blanks of the clause below one node"
                            ),
                        ));
                    }
                }
                Required::When(Condition::Is { path, choices })
                | Required::When(Condition::IsNot { path, choices }) => {
                    let target = clauses
                        .iter()
                        .flat_map(|o| o.blanks.iter())
                        .find(|o| &o.path == path && o.kind == BlankKind::Choice);
                    let Some(target) = target else {
                        return Err(err(
                            c,
                            b,
                            format!("the condition names {path}, which is no choice blank"),
                        ));
                    };
                    if let Some(bad) = choices.iter().find(|ch| !target.choices.contains(ch)) {
                        return Err(err(c, b, format!("\"{bad}\" is not a choice of {path}")));
                    }
                }
                Required::When(Condition::Stated(ids)) => {
                    let requirement = |id: &String| {
                        clauses
                            .iter()
                            .any(|o| &o.id == id && o.role == ClauseRole::Requirement)
                    };
                    if let Some(bad) = ids.iter().find(|id| !requirement(id)) {
                        return Err(err(
                            c,
                            b,
                            format!("stated:{bad} names no clause-5 requirement"),
                        ));
                    }
                }
            }
        }
    }
    Ok(())
}

/// The dimensions of a blank's nominal: those of the `dimension_of` units if given, else of its unit
/// alternatives; every alternative must parse to one of them (`Unit::parse_for` resolves "g" as gram
/// or gravity). A tolerance unit may instead be relative (ppm, %), i.e. dimensionless.
fn blank_dimensions(id: &str, b: &RawBlank) -> Result<Vec<Dimension>, DataError> {
    let err = |error| DataError::Unit {
        id: id.to_string(),
        blank: b.name.clone(),
        error,
    };
    let references = if b.dimension_of.is_empty() {
        &b.units
    } else {
        &b.dimension_of
    };
    let mut dimensions: Vec<Dimension> = Vec::new();
    for r in references {
        let d = Unit::parse(r).map_err(err)?.dimension();
        if !dimensions.contains(&d) {
            dimensions.push(d);
        }
    }
    let parses_to = |u: &str, dims: &[Dimension]| -> Result<(), DataError> {
        let mut last = None;
        for &d in dims {
            match Unit::parse_for(u, d) {
                Ok(_) => return Ok(()),
                Err(e) => last = Some(e),
            }
        }
        match last {
            Some(e) => Err(err(e)),
            None => Ok(()),
        }
    };
    for u in &b.units {
        parses_to(u, &dimensions)?;
    }
    let mut tolerance_dims = dimensions.clone();
    tolerance_dims.push(Dimension::DIMENSIONLESS);
    for u in &b.tolerance_units {
        parses_to(u, &tolerance_dims)?;
    }
    Ok(dimensions)
}

/// The test-method nodes that hold a Part II clause's blanks: the explicit `under` list, or the test
/// methods carried out by the nearest enclosing procedure (the outermost of them when a test and its
/// subtests share that procedure).
fn test_nodes(
    c: &RawClause,
    raw: &[RawClause],
    index: &BTreeMap<String, usize>,
    node: &[Option<String>],
    tests_of: &dyn Fn(&str) -> Vec<usize>,
) -> Result<Vec<String>, DataError> {
    let mut tests: Vec<usize> = Vec::new();
    if !c.under.is_empty() {
        for u in &c.under {
            if let Some(prefix) = u.strip_suffix(".*") {
                let below = format!("{prefix}.");
                tests.extend(
                    raw.iter()
                        .enumerate()
                        .filter(|(_, t)| {
                            t.id.starts_with(&below) && t.role == ClauseRole::TestMethod
                        })
                        .map(|(i, _)| i),
                );
            } else {
                match index.get(u.as_str()) {
                    Some(&j) if raw[j].role == ClauseRole::TestMethod => tests.push(j),
                    _ => {
                        return Err(DataError::BadReference {
                            id: c.id.clone(),
                            reference: u.clone(),
                            reason: "`under` must name 6.6 test methods".into(),
                        });
                    }
                }
            }
        }
    } else {
        let mut anc = Some(c.id.as_str());
        while let Some(a) = anc {
            let found = tests_of(a);
            if !found.is_empty() {
                tests = found
                    .iter()
                    .copied()
                    .filter(|&t| {
                        parent_id(&raw[t].id)
                            .and_then(|p| index.get(p))
                            .is_none_or(|&pj| raw[pj].procedure.as_deref() != Some(a))
                    })
                    .collect();
                break;
            }
            anc = parent_id(a);
        }
    }
    if tests.is_empty() {
        return Err(DataError::NoTestNode { id: c.id.clone() });
    }
    tests
        .into_iter()
        .map(|t| {
            node[t].clone().ok_or_else(|| DataError::BadReference {
                id: c.id.clone(),
                reference: raw[t].id.clone(),
                reason: "the test method has no node".into(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const LISTS: &str = "standard: S\nacceptance_tests: []\ntest_classes: []\nmodel_forms: []\n";
    const NOTES: &str = "notes: []\n";
    const BASE: &str = r#"clauses:
  - {id: "5", title: R, role: heading, path: requirements}
  - {id: "5.1", title: A, role: requirement, key: a, summary: s, blanks: [{key: rate, name: rate, kind: value, units: [deg/s]}]}
  - {id: "6", title: Q, role: heading, path: quality}
  - {id: "6.6", title: T, role: heading, path: tests}
  - {id: "6.6.1", title: A test, role: test-method, key: a, procedure: "12.1"}
  - {id: "12", title: P, role: heading}
  - {id: "12.1", title: P1, role: procedure, blanks: [{key: results.requirement, name: r, kind: clause-reference}]}
"#;

    fn load(clauses: &str, annex: &str) -> Result<Catalog, DataError> {
        from_sources(
            &[("c.yaml", clauses)],
            ("a.yaml", annex),
            ("l.yaml", LISTS),
            ("n.yaml", NOTES),
            ("t.yaml", "links: []"),
            (
                "r.yaml",
                "references: [{clause: \"12.1\", key: results.requirement, target: judged-requirement, refers_to: [\"5.1\"]}]",
            ),
        )
    }

    /// Clause data, Annex C data, and the defect the loader must report.
    type Case = (String, &'static str, fn(&DataError) -> bool);

    fn with(extra: &str) -> String {
        format!("{BASE}{extra}")
    }

    #[test]
    fn minimal_data_builds_paths_and_derives_procedures() {
        let cat = load(BASE, r#"rows: [{requirement: "5.1", tests: ["6.6.1"]}]"#).unwrap();
        assert_eq!(
            cat.clause("5.1").unwrap().blanks[0].path,
            "requirements.a.rate"
        );
        assert_eq!(
            cat.clause("12.1").unwrap().blanks[0].path,
            "tests.a.results.requirement"
        );
        assert_eq!(cat.compliance[0].procedures, ["12.1"]);
    }

    #[test]
    fn defects_are_rejected() {
        let rows = "rows: []";
        let cases: [Case; 9] = [
            (
                with("  - {id: \"5.1\", title: B, role: heading}\n"),
                rows,
                |e| matches!(e, DataError::DuplicateId { .. }),
            ),
            (
                with("  - {id: \"7.1\", title: B, role: heading}\n"),
                rows,
                |e| matches!(e, DataError::MissingParent { .. }),
            ),
            (
                with(
                    "  - {id: \"6.6.2\", title: B, role: test-method, key: b, procedure: \"5.1\"}\n",
                ),
                rows,
                |e| matches!(e, DataError::BadReference { .. }),
            ),
            (
                BASE.to_string(),
                r#"rows: [{requirement: "5.1", tests: ["6.6.9"]}]"#,
                |e| matches!(e, DataError::BadReference { .. }),
            ),
            (
                with("  - {id: \"5.2\", title: B, role: requirement, key: a, summary: s}\n"),
                rows,
                |e| matches!(e, DataError::DuplicatePath { .. }),
            ),
            (
                with(
                    "  - {id: \"5.2\", title: B, role: requirement, key: b, summary: s, blanks: [{key: reason, name: x, kind: text}]}\n",
                ),
                rows,
                |e| matches!(e, DataError::ReservedKey { .. }),
            ),
            (
                with("  - {id: \"5.2\", title: B, role: requirement, key: B-c, summary: s}\n"),
                rows,
                |e| matches!(e, DataError::MalformedPath { .. }),
            ),
            (
                with(
                    "  - {id: \"5.2\", title: B, role: requirement, key: b, summary: s, blanks: [{key: x, name: x, kind: value, dimension_of: [kg], units: [deg/s]}]}\n",
                ),
                rows,
                |e| matches!(e, DataError::Unit { .. }),
            ),
            (
                with(
                    "  - {id: \"12.2\", title: P2, role: procedure, blanks: [{key: x, name: x, kind: text}]}\n",
                ),
                rows,
                |e| matches!(e, DataError::NoTestNode { .. }),
            ),
        ];
        for (clauses, annex, expected) in cases {
            let err = load(&clauses, annex).expect_err(&clauses);
            assert!(expected(&err), "{err} for\n{clauses}");
        }
    }

    #[test]
    fn required_is_parsed_and_what_it_names_is_checked() {
        let blank = |required: &str| {
            with(&format!(
                "  - {{id: \"5.2\", title: B, role: requirement, key: b, summary: s, blanks: [{{key: x, name: x, kind: value, units: [deg/s], required: \"{required}\"}}]}}\n"
            ))
        };
        let cat = load(&blank("when:stated:5.1"), "rows: []").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            cat.clause("5.2").unwrap().blanks[0].required,
            Required::When(Condition::Stated(vec!["5.1".into()]))
        );
        for bad in [
            "sometimes",
            "when:raining",
            "when:stated:6.6.1",
            "when:gyro.mode=open-loop",
            "one-of:alone",
        ] {
            let err = load(&blank(bad), "rows: []").expect_err(bad);
            assert!(matches!(err, DataError::Required { .. }), "{bad}: {err}");
        }
    }

    #[test]
    fn required_prints_as_the_data_writes_it() {
        for text in [
            "always",
            "if-stated",
            "one-of:linearity",
            "when:gyro.output=incremental-angle|frequency",
            "when:gyro.output!=analog|ratiometric",
            "when:stated:5.3.3.1.2.b|5.3.3.1.2.d",
        ] {
            let r: Required = text.parse().unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(r.to_string(), text);
        }
    }

    #[test]
    fn unknown_fields_are_parse_errors() {
        let err = load(
            &with("  - {id: \"5.2\", title: B, role: heading, colour: red}\n"),
            "rows: []",
        )
        .expect_err("unknown field");
        assert!(matches!(err, DataError::Parse { .. }), "{err}");
    }
}

#[cfg(test)]
mod sentence_tests {
    use super::*;

    const LISTS: &str = "standard: S\nacceptance_tests: []\ntest_classes: []\nmodel_forms: []\n";

    fn load_with(sentence: &str) -> Result<Catalog, DataError> {
        let clauses = format!(
            r#"clauses:
  - {{id: "5", title: R, role: heading, path: requirements}}
  - {{id: "5.1", title: A, role: requirement, key: a, summary: s, sentence: "{sentence}", blanks: [{{key: rate, name: rate, kind: value, units: [deg/s]}}, {{key: b.stat, name: stat, kind: statistic, choices: [maximum]}}]}}
"#
        );
        from_sources(
            &[("c.yaml", &clauses)],
            ("a.yaml", "rows: []"),
            ("l.yaml", LISTS),
            ("n.yaml", "notes: []\n"),
            ("t.yaml", "links: []"),
            ("r.yaml", "references: []"),
        )
    }

    #[test]
    fn a_sentence_names_blanks_by_key_with_optional_parts() {
        let cat = load_with("At most {rate}[ ({b.stat})].").unwrap_or_else(|e| panic!("{e}"));
        let s = cat.clause("5.1").and_then(|c| c.sentence.clone()).unwrap();
        assert_eq!(
            s.parts,
            [
                SentencePart::Text("At most ".into()),
                SentencePart::Blank(0),
                SentencePart::Optional(vec![
                    SentencePart::Text(" (".into()),
                    SentencePart::Blank(1),
                    SentencePart::Text(")".into()),
                ]),
                SentencePart::Text(".".into()),
            ]
        );
    }

    #[test]
    fn an_optional_part_may_say_what_holds_without_its_blanks() {
        let cat = load_with("At most {rate}[ ({b.stat})| (no statistic)].")
            .unwrap_or_else(|e| panic!("{e}"));
        let s = cat.clause("5.1").and_then(|c| c.sentence.clone()).unwrap();
        assert_eq!(
            s.parts,
            [
                SentencePart::Text("At most ".into()),
                SentencePart::Blank(0),
                SentencePart::Alternative {
                    parts: vec![
                        SentencePart::Text(" (".into()),
                        SentencePart::Blank(1),
                        SentencePart::Text(")".into()),
                    ],
                    otherwise: " (no statistic)".into(),
                },
                SentencePart::Text(".".into()),
            ]
        );
        for bad in [
            "At most {rate}[ always| never].",
            "At most {rate}[ {b.stat}| {rate}].",
            "At most {rate}[ {b.stat}| x",
        ] {
            assert!(load_with(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn an_unknown_or_malformed_reference_is_a_load_error() {
        for bad in [
            "At most {speed}.",
            "At most {rate} [of it.",
            "At most {rate}] here.",
            "At most {rate}[ always].",
        ] {
            let e = load_with(bad).expect_err(bad);
            assert!(
                matches!(&e, DataError::BadReference { id, reference, .. } if id == "5.1" && reference == "sentence"),
                "{bad}: {e}"
            );
        }
    }
}
