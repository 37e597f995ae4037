//! Clauses 11 and 12 as procedures a technician can run (`data/procedures.yaml`): for each clause,
//! this project's own words for its setup, numbered steps, the data to record and the reduction of
//! the results, with references to the blanks whose values the renderer puts in place. Parsed and
//! checked once with the catalog: every named blank must be a blank of the clause it names, and a
//! clause's entry must show every value of the clause (it replaces the clause's list of values).

use std::collections::BTreeMap;

use serde::Deserialize;

use super::load::DataError;
use super::{BlankKind, Catalog, Clause, ReferenceTarget};

/// A text with the blanks it shows.
pub type Text = Vec<TextPart>;

/// A part of a [`Text`].
#[derive(Clone, Debug, PartialEq)]
pub enum TextPart {
    /// Words.
    Words(String),
    /// The value (every value, for a list blank) of the blanks of `clause` with this key: the blank
    /// path equals `key` or ends with `.key`.
    Value {
        /// The clause the blank belongs to.
        clause: String,
        /// The blank's key (or its absolute path).
        key: String,
    },
    /// Left out when none of its values is stated (`[ … ]`).
    Optional(Vec<TextPart>),
}

/// A results equation the standard gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ResultsEquation {
    /// 12.9.4.1: the least-squares slope of output against input rate.
    LeastSquares,
    /// 12.11.4.1.2: the Allan variance and the fit of the random drift coefficients.
    AllanVariance,
    /// 12.12.4.1: the misalignment from the outputs at positive and negative table rates.
    Misalignment,
}

/// A numbered step, with the list whose items it runs through as a table.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// What to do.
    pub text: Text,
    /// The key of a list of the clause (`setup.rates`) printed as a table below the step.
    pub table: Option<String>,
    /// Headings of the table's columns left empty for the readings.
    pub record: Vec<String>,
}

/// The procedure text of one clause.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClauseText {
    /// Paragraphs.
    pub text: Vec<Text>,
    /// The test equipment of a 12.x.2 clause.
    pub equipment: Vec<Text>,
    /// How the gyro is mounted and conditioned.
    pub setup: Vec<Text>,
    /// True when the setup includes the standard test conditions of 11.1.
    pub conditions: bool,
    /// Numbered steps.
    pub steps: Vec<Step>,
    /// What to write down.
    pub record: Vec<Text>,
    /// Numbered steps of the results reduction.
    pub compute: Vec<Step>,
    /// The equation of the reduction.
    pub equation: Option<ResultsEquation>,
}

/// Every clause's procedure text and the texts they share.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Procedures {
    /// The standard test conditions of 11.1 as one setup item.
    pub conditions: Text,
    /// The lead-in of every equipment list (the equipment of 11.2.2 and 11.2.3).
    pub equipment_lead: Text,
    /// By clause id.
    pub clauses: BTreeMap<String, ClauseText>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    conditions: String,
    equipment_lead: String,
    procedures: BTreeMap<String, RawClause>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawClause {
    #[serde(default)]
    text: Vec<String>,
    #[serde(default)]
    equipment: Vec<String>,
    #[serde(default)]
    setup: Vec<String>,
    #[serde(default)]
    conditions: bool,
    #[serde(default)]
    steps: Vec<RawStep>,
    #[serde(default)]
    record: Vec<String>,
    #[serde(default)]
    compute: Vec<RawStep>,
    #[serde(default)]
    equation: Option<ResultsEquation>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RawStep {
    Plain(String),
    Table {
        text: String,
        table: String,
        #[serde(default)]
        record: Vec<String>,
    },
}

/// Whether a blank path is the one a key names: the path itself or its tail after a dot.
pub fn names(path: &str, key: &str) -> bool {
    path == key
        || path
            .strip_suffix(key)
            .is_some_and(|head| head.ends_with('.'))
}

/// Where a blank path runs through the list `key` (`setup.rates`): the index of the list's `0`
/// segment in the path, when the path is `….key.0` or `….key.0.…`.
pub fn list_segment(path: &str, key: &str) -> Option<usize> {
    let segments: Vec<&str> = path.split('.').collect();
    let wanted: Vec<&str> = key.split('.').collect();
    (wanted.len()..segments.len()).find(|&i| segments[i] == "0" && segments[..i].ends_with(&wanted))
}

/// Parses `procedures.yaml` against the catalog it describes.
pub fn parse(file: &str, text: &str, catalog: &Catalog) -> Result<Procedures, DataError> {
    let raw: RawFile = super::load::parse((file, text))?;
    let shared = |t: &str| parse_text(t, "11", catalog).map_err(|r| bad("11", "shared text", r));
    let mut out = Procedures {
        conditions: shared(&raw.conditions)?,
        equipment_lead: shared(&raw.equipment_lead)?,
        clauses: BTreeMap::new(),
    };
    for (id, rc) in raw.procedures {
        let clause = catalog
            .clause(&id)
            .filter(|_| id.starts_with("11") || id.starts_with("12"))
            .ok_or_else(|| {
                bad(
                    &id,
                    "procedures.yaml",
                    "not a clause of clause 11 or 12".into(),
                )
            })?;
        let text = |items: &[String]| -> Result<Vec<Text>, DataError> {
            items
                .iter()
                .map(|t| parse_text(t, &id, catalog).map_err(|r| bad(&id, t, r)))
                .collect()
        };
        let steps = |items: Vec<RawStep>| -> Result<Vec<Step>, DataError> {
            items
                .into_iter()
                .map(|s| {
                    let (t, table, record) = match s {
                        RawStep::Plain(t) => (t, None, Vec::new()),
                        RawStep::Table {
                            text,
                            table,
                            record,
                        } => (text, Some(table), record),
                    };
                    if let Some(key) = &table
                        && !table_exists(clause, key, catalog)
                    {
                        return Err(bad(
                            &id,
                            key,
                            "names no list of the clause and no range blank of another".into(),
                        ));
                    }
                    Ok(Step {
                        text: parse_text(&t, &id, catalog).map_err(|r| bad(&id, &t, r))?,
                        table,
                        record,
                    })
                })
                .collect()
        };
        let entry = ClauseText {
            text: text(&rc.text)?,
            equipment: text(&rc.equipment)?,
            setup: text(&rc.setup)?,
            conditions: rc.conditions,
            steps: steps(rc.steps)?,
            record: text(&rc.record)?,
            compute: steps(rc.compute)?,
            equation: rc.equation,
        };
        complete(clause, &entry)?;
        out.clauses.insert(id, entry);
    }
    Ok(out)
}

/// Whether a step's `table:` names a list of its clause, or (`id:key`) a range blank of another
/// clause whose span the table steps through (the frequencies of X.12.15.frequencies).
fn table_exists(clause: &Clause, key: &str, catalog: &Catalog) -> bool {
    match key.split_once(':') {
        Some((id, key)) => catalog.clause(id).is_some_and(|c| {
            c.blanks
                .iter()
                .any(|b| names(&b.path, key) && b.kind == BlankKind::Range)
        }),
        None => clause
            .blanks
            .iter()
            .any(|b| list_segment(&b.path, key).is_some()),
    }
}

fn bad(id: &str, reference: &str, reason: String) -> DataError {
    DataError::BadReference {
        id: id.to_owned(),
        reference: reference.to_owned(),
        reason,
    }
}

/// Every blank of the clause shows in its entry, except the requirement a result is judged
/// against (printed as the acceptance sentence).
fn complete(clause: &Clause, entry: &ClauseText) -> Result<(), DataError> {
    let mut keys: Vec<&str> = Vec::new();
    let mut tables: Vec<&str> = Vec::new();
    let all_texts = entry
        .text
        .iter()
        .chain(&entry.equipment)
        .chain(&entry.setup)
        .chain(&entry.record)
        .chain(entry.steps.iter().chain(&entry.compute).map(|s| &s.text));
    for t in all_texts {
        collect_keys(t, &clause.id, &mut keys);
    }
    for s in entry.steps.iter().chain(&entry.compute) {
        tables.extend(s.table.as_deref());
    }
    for b in &clause.blanks {
        let judged = b.kind == BlankKind::ClauseReference
            && b.refers.as_ref().is_none_or(|r| {
                matches!(
                    r.target,
                    ReferenceTarget::JudgedRequirement | ReferenceTarget::EnvironmentRequirement
                )
            });
        let shown = keys.iter().any(|k| names(&b.path, k))
            || tables.iter().any(|t| list_segment(&b.path, t).is_some());
        if !judged && !shown {
            return Err(bad(
                &clause.id,
                &b.path,
                "procedures.yaml does not show this blank of the clause".into(),
            ));
        }
    }
    Ok(())
}

fn collect_keys<'a>(text: &'a [TextPart], id: &str, out: &mut Vec<&'a str>) {
    for p in text {
        match p {
            TextPart::Value { clause, key } if clause == id => out.push(key),
            TextPart::Optional(inner) => collect_keys(inner, id, out),
            _ => {}
        }
    }
}

/// Parses one text of clause `id`: `{key}` a blank of the clause, `{other:key}` a blank of another
/// clause, `[ … ]` an optional part (not nested).
pub fn parse_text(text: &str, id: &str, catalog: &Catalog) -> Result<Text, String> {
    let mut outer: Text = Vec::new();
    let mut optional: Option<Text> = None;
    let mut words = String::new();
    let mut chars = text.chars();
    let flush = |words: &mut String, to: &mut Text| {
        if !words.is_empty() {
            to.push(TextPart::Words(std::mem::take(words)));
        }
    };
    while let Some(ch) = chars.next() {
        let open = optional.is_some();
        let to = optional.as_mut().unwrap_or(&mut outer);
        match ch {
            '{' => {
                flush(&mut words, to);
                let name: String = chars.by_ref().take_while(|&c| c != '}').collect();
                let (clause, key) = match name.split_once(':') {
                    Some((c, k)) => (c.to_owned(), k.to_owned()),
                    None => (id.to_owned(), name.clone()),
                };
                let known = catalog
                    .clause(&clause)
                    .is_some_and(|c| c.blanks.iter().any(|b| names(&b.path, &key)));
                if !known {
                    return Err(format!("{{{name}}} names no blank of clause {clause}"));
                }
                to.push(TextPart::Value { clause, key });
            }
            '[' if !open => {
                flush(&mut words, to);
                optional = Some(Vec::new());
            }
            ']' if open => {
                flush(&mut words, to);
                let group = optional.take().unwrap_or_default();
                if !group.iter().any(|p| matches!(p, TextPart::Value { .. })) {
                    return Err("an optional part [ … ] names no blank".into());
                }
                outer.push(TextPart::Optional(group));
            }
            '[' | ']' | '}' => return Err(format!("unbalanced \"{ch}\"")),
            c => words.push(c),
        }
    }
    if optional.is_some() {
        return Err("an optional part [ … ] is not closed".into());
    }
    flush(&mut words, &mut outer);
    Ok(outer)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::standard::catalog;

    const HEAD: &str = "conditions: \"Standard conditions.\"\nequipment_lead: \"Equipment:\"\n";

    #[test]
    fn the_embedded_procedures_load() {
        let p = &catalog().procedures;
        assert!(p.clauses.contains_key("12.9.3.1"));
        assert_eq!(
            p.clauses["12.9.4.1"].equation,
            Some(ResultsEquation::LeastSquares)
        );
    }

    #[test]
    fn an_unknown_key_is_rejected() {
        let text = format!(
            "{HEAD}procedures:\n  \"12.2.1.3\":\n    steps: [\"Apply {{setup.volts}} for {{setup.duration}}.\", \"{{setup.voltage}}\"]\n"
        );
        let e = parse("p.yaml", &text, catalog()).expect_err("unknown key");
        assert!(
            matches!(&e, DataError::BadReference { id, reason, .. } if id == "12.2.1.3" && reason.contains("setup.volts")),
            "{e}"
        );
    }

    #[test]
    fn a_blank_the_entry_leaves_out_is_rejected() {
        let text = format!(
            "{HEAD}procedures:\n  \"12.2.1.3\":\n    steps: [\"Apply {{setup.voltage}}.\"]\n"
        );
        let e = parse("p.yaml", &text, catalog()).expect_err("duration not shown");
        assert!(
            matches!(&e, DataError::BadReference { reference, .. } if reference.ends_with("setup.duration")),
            "{e}"
        );
    }

    #[test]
    fn a_table_names_a_list_of_the_clause() {
        let text = format!(
            "{HEAD}procedures:\n  \"12.9.3.2.1\":\n    steps: [{{text: \"At {{setup.dwell}}.\", table: setup.tilts}}]\n"
        );
        assert!(parse("p.yaml", &text, catalog()).is_err());
        assert_eq!(
            list_segment(
                "tests.scale_factor_series.setup.rates.0.input_rate",
                "setup.rates"
            ),
            Some(4)
        );
        assert_eq!(list_segment("a.setup.rates_x.0", "setup.rates"), None);
        assert!(names("tests.a.setup.voltage", "setup.voltage"));
        assert!(!names("tests.a.setup.xvoltage", "voltage"));
    }
}
