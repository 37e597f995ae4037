//! The clause sections shared by the specification and the test procedure: which clauses of the
//! catalog a document shows, their filled values as the writer wrote them, and placeholders for the
//! blanks still empty.

use std::collections::{BTreeMap, BTreeSet};

use serde::Serialize;

use crate::spec::{BlankValue, EmptyBlank, Filled, Spec};
use crate::standard::{Blank, Clause, ClauseRole, Sentence, SentencePart, catalog, parent_id};

/// The document's identification (the project blanks `document.*` and clause 9's blanks).
#[derive(Clone, Debug, Serialize)]
pub struct DocumentInfo {
    /// X.document.title.
    pub title: String,
    /// 9: the gyro specification number.
    pub number: String,
    /// X.document.revision.
    pub revision: String,
    /// X.document.date, the only date printed.
    pub date: String,
    /// "IEEE Std 1431-2004".
    pub standard: String,
}

/// Counts the placeholders shown for empty blanks.
#[derive(Debug, Default)]
pub struct Placeholders(usize);

impl Placeholders {
    /// How many were shown.
    pub fn count(&self) -> usize {
        self.0
    }
}

/// One clause as a document shows it.
#[derive(Clone, Debug, Serialize)]
pub struct Section {
    /// The clause number as printed ("5.3.3.1.2 a)").
    pub number: String,
    /// The catalog id ("5.3.3.1.2.a").
    pub id: String,
    /// The standard's title.
    pub title: String,
    /// The Markdown heading level (2 for a main clause, at most 6).
    pub level: usize,
    /// What the clause is (kebab-case role).
    pub role: ClauseRole,
    /// This project's one line on the clause (empty when the catalog gives none).
    pub summary: String,
    /// False when the writer (or an enclosing clause) marked it not applicable.
    pub applicable: bool,
    /// The writer's reason when not applicable (empty when none was given).
    pub reason: String,
    /// The values of its blanks, filled or placeholders (clauses without a sentence).
    pub values: Vec<Item>,
    /// The requirement in this project's words with the values in place, one per list item.
    pub sentences: Vec<Vec<Piece>>,
    /// True when the sentences are items of a list the writer repeats (printed as a list).
    pub list: bool,
}

/// A piece of a sentence.
#[derive(Clone, Debug, Serialize)]
pub struct Piece {
    /// The words, the value as written, or the placeholder text.
    pub text: String,
    /// "text", "value" or "placeholder".
    pub kind: &'static str,
}

/// One blank of a section.
#[derive(Clone, Debug, Serialize)]
pub struct Item {
    /// The blank's name, with the list item it belongs to ("positive limit, item 2").
    pub name: String,
    /// The value as written, with its unit, or the placeholder text.
    pub value: String,
    /// False for a placeholder.
    pub filled: bool,
    /// True for a clause reference the tool computed from the trace.
    pub computed: bool,
}

/// The identification of the document.
pub fn document_info(spec: &Spec) -> DocumentInfo {
    let text = |path: &str| {
        spec.value_at(path)
            .map(|f| value_text(&f.value))
            .unwrap_or_default()
    };
    DocumentInfo {
        title: text("document.title"),
        number: text("document.specification_number"),
        revision: text("document.revision"),
        date: text("document.date"),
        standard: catalog().standard.replace("IEEE ", "IEEE Std "),
    }
}

/// A filled value as the writer wrote it: the number's own text and the unit's spelling.
pub fn value_text(v: &BlankValue) -> String {
    match v {
        BlankValue::Quantity(q) => q.to_string(),
        BlankValue::Number(_, text) => text.clone(),
        BlankValue::Range(r) => r.to_string(),
        BlankValue::Tolerance(t) => t.to_string(),
        BlankValue::Statistic(s) => s.to_string(),
        BlankValue::Text(t) => t.clone(),
    }
}

/// The clause number as printed: a lettered item's letter follows its clause ("5.3.3.1.2 a)").
pub fn number(id: &str) -> String {
    match id.rsplit_once('.') {
        Some((head, letter)) if letter.len() == 1 && letter.as_bytes()[0].is_ascii_lowercase() => {
            format!("{head} {letter})")
        }
        _ => id.to_owned(),
    }
}

/// Where the clause would sit below its main clause: h2 for "5", h3 for "5.3", at most h6; a
/// project parameter ("X.…") is an h3 below the specification's own section of them.
fn level(id: &str) -> usize {
    if id.starts_with("X.") {
        return 3;
    }
    (id.split('.').count() + 1).min(6)
}

/// Whether the clause or an enclosing one is marked not applicable, and the writer's reason.
fn applicability(spec: &Spec, id: &str) -> (bool, String) {
    let mut cur = Some(id);
    while let Some(c) = cur {
        if let Some(node) = spec.clauses.get(c)
            && !node.applicable
        {
            return (false, node.reason.clone().unwrap_or_default());
        }
        cur = parent_id(c);
    }
    (true, String::new())
}

/// The list item of a concrete path: the indices where the blank's path has `0` segments
/// ("requirements.input_rate_limits.ranges.1.positive" → "item 2").
fn item_suffix(pattern: &str, concrete: &str) -> String {
    let indices: Vec<String> = pattern
        .split('.')
        .zip(concrete.split('.'))
        .filter(|(p, _)| *p == "0")
        .map(|(_, c)| {
            c.parse::<usize>()
                .map_or(c.to_owned(), |i| (i + 1).to_string())
        })
        .collect();
    if indices.is_empty() {
        String::new()
    } else {
        format!(", item {}", indices.join("."))
    }
}

/// The document's values grouped by clause, built once per render: every section and every
/// "does the document state this clause" question looks its clause up here instead of scanning
/// the document's values.
pub struct Stated<'a> {
    spec: &'a Spec,
    filled: BTreeMap<&'a str, Vec<&'a Filled>>,
    empty: BTreeMap<&'a str, Vec<&'a EmptyBlank>>,
}

impl<'a> Stated<'a> {
    /// Groups the filled and the required empty blanks of `spec` by clause.
    pub fn new(spec: &'a Spec) -> Self {
        let mut filled: BTreeMap<&str, Vec<&Filled>> = BTreeMap::new();
        for f in &spec.values {
            filled.entry(f.clause.id.as_str()).or_default().push(f);
        }
        let mut empty: BTreeMap<&str, Vec<&EmptyBlank>> = BTreeMap::new();
        for e in spec.empty.iter().filter(|e| !e.is_optional()) {
            empty.entry(e.clause.id.as_str()).or_default().push(e);
        }
        Stated {
            spec,
            filled,
            empty,
        }
    }

    /// The document.
    pub fn spec(&self) -> &'a Spec {
        self.spec
    }

    /// Whether the document states something for the clause: its node, a filled or an empty blank.
    pub fn states(&self, c: &Clause) -> bool {
        let id = c.id.as_str();
        self.spec.clauses.contains_key(id)
            || self.filled.contains_key(id)
            || self.empty.contains_key(id)
    }

    /// The filled blanks of a clause, in document order.
    pub fn filled(&self, id: &str) -> &[&'a Filled] {
        self.filled.get(id).map_or(&[], Vec::as_slice)
    }

    /// The required blanks of a clause that are still empty, in document order.
    pub fn empty(&self, id: &str) -> &[&'a EmptyBlank] {
        self.empty.get(id).map_or(&[], Vec::as_slice)
    }
}

/// The test method a blank of a shared clause-12 outline belongs to (" (6.6.17.1 Temperature)"),
/// empty where the clause serves one method.
fn test_suffix(c: &Clause, blank: &Blank) -> String {
    if c.part != crate::standard::Part::II {
        return String::new();
    }
    super::test_procedure::serving_test(c, blank)
        .map(|t| format!(" ({} {})", t.id, t.title))
        .unwrap_or_default()
}

/// The sections of one part of the standard, in catalog order: the clauses `shown` selects and
/// every clause enclosing one of them. A clause inside a not-applicable clause is left out; the
/// not-applicable clause itself is shown with the writer's reason.
pub fn sections(
    stated: &Stated<'_>,
    shown: impl Fn(&Clause) -> bool,
    computed: impl Fn(&Clause) -> Vec<Item>,
    draft: &mut Placeholders,
) -> Vec<Section> {
    let spec = stated.spec;
    let cat = catalog();
    let mut ids: BTreeSet<&str> = BTreeSet::new();
    for c in cat.clauses.iter().filter(|c| shown(c)) {
        let mut cur = Some(c.id.as_str());
        while let Some(id) = cur {
            ids.insert(id);
            cur = parent_id(id);
        }
    }
    let mut out = Vec::new();
    for c in cat.clauses.iter().filter(|c| ids.contains(c.id.as_str())) {
        let (applicable, reason) = applicability(spec, &c.id);
        let parent_out = parent_id(&c.id).is_some_and(|p| !applicability(spec, p).0);
        if parent_out {
            continue;
        }
        let mut values = Vec::new();
        let mut sentences = Vec::new();
        let list = c.blanks.iter().any(|b| b.path.split('.').any(|p| p == "0"));
        if let (true, Some(sentence)) = (applicable, &c.sentence) {
            sentences = fill_sentences(stated, c, sentence, draft);
        } else if applicable {
            for f in stated.filled(&c.id) {
                values.push(Item {
                    name: format!(
                        "{}{}{}",
                        f.blank.name,
                        item_suffix(&f.blank.path, &f.path),
                        test_suffix(c, f.blank)
                    ),
                    value: value_text(&f.value),
                    filled: true,
                    computed: false,
                });
            }
            for e in stated.empty(&c.id) {
                draft.0 += 1;
                values.push(Item {
                    name: format!(
                        "{}{}{}",
                        e.blank.name,
                        item_suffix(&e.blank.path, &e.path),
                        test_suffix(c, e.blank)
                    ),
                    value: format!("[to be filled: {}, clause {}]", e.blank.name, c.id),
                    filled: false,
                    computed: false,
                });
            }
            values.extend(computed(c));
        }
        out.push(Section {
            number: number(&c.id),
            id: c.id.clone(),
            title: c.title.clone(),
            level: level(&c.id),
            role: c.role,
            summary: c.summary.clone(),
            applicable,
            reason,
            values,
            sentences,
            list,
        });
    }
    out
}

/// The values of one list item: the index of each blank in the clause and its piece.
type ItemValues = Vec<(usize, Piece)>;

/// The clause's sentence once per list item (once for a clause without lists), each blank replaced
/// by its value as written or, for an empty blank, a placeholder naming the clause.
fn fill_sentences(
    stated: &Stated<'_>,
    c: &Clause,
    sentence: &Sentence,
    draft: &mut Placeholders,
) -> Vec<Vec<Piece>> {
    // Each concrete path's list item ("item 2"), so the values of one item share a sentence.
    let mut items: BTreeMap<String, ItemValues> = BTreeMap::new();
    let index = |blank: &Blank| c.blanks.iter().position(|b| std::ptr::eq(b, blank));
    for f in stated.filled(&c.id) {
        if let Some(i) = index(f.blank) {
            items
                .entry(item_suffix(&f.blank.path, &f.path))
                .or_default()
                .push((
                    i,
                    Piece {
                        text: value_text(&f.value),
                        kind: "value",
                    },
                ));
        }
    }
    for e in stated.empty(&c.id) {
        if let Some(i) = index(e.blank) {
            draft.0 += 1;
            items
                .entry(item_suffix(&e.blank.path, &e.path))
                .or_default()
                .push((
                    i,
                    Piece {
                        text: format!("[to be filled: {}, clause {}]", e.blank.name, c.id),
                        kind: "placeholder",
                    },
                ));
        }
    }
    let mut keyed: Vec<(Vec<usize>, ItemValues)> = items
        .into_iter()
        .map(|(k, v)| {
            let order = k
                .trim_start_matches(", item ")
                .split('.')
                .filter_map(|n| n.parse().ok())
                .collect();
            (order, v)
        })
        .collect();
    // "item 10" after "item 9".
    keyed.sort_by(|a, b| a.0.cmp(&b.0));
    keyed
        .into_iter()
        .map(|(_, values)| {
            let mut out = Vec::new();
            write_parts(&sentence.parts, &values, &mut out);
            out
        })
        .collect()
}

fn write_parts(parts: &[SentencePart], values: &[(usize, Piece)], out: &mut Vec<Piece>) {
    for p in parts {
        match p {
            SentencePart::Text(t) => out.push(Piece {
                text: t.clone(),
                kind: "text",
            }),
            SentencePart::Blank(i) => match values.iter().find(|(j, _)| j == i) {
                Some((_, v)) => out.push(v.clone()),
                None => out.push(Piece {
                    text: "(not stated)".to_owned(),
                    kind: "text",
                }),
            },
            SentencePart::Optional(group) => {
                let any = group.iter().any(
                    |g| matches!(g, SentencePart::Blank(i) if values.iter().any(|(j, _)| j == i)),
                );
                if any {
                    write_parts(group, values, out);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lettered_items_print_their_letter_after_the_clause() {
        assert_eq!(number("5.3.3.1.2.a"), "5.3.3.1.2 a)");
        assert_eq!(number("5.3.1"), "5.3.1");
        assert_eq!(number("12"), "12");
    }

    #[test]
    fn list_items_are_numbered_from_one() {
        assert_eq!(
            item_suffix("a.ranges.0.positive", "a.ranges.1.positive"),
            ", item 2"
        );
        assert_eq!(item_suffix("a.b", "a.b"), "");
    }
}
