//! The clause tree of a document: which clauses of the catalog it shows, each one's content — the
//! clause's sentence with its blanks filled and typeset, the values of clauses without a sentence,
//! the computed clause references, the writer's remarks — and the subclauses below it. A clause
//! that states nothing prints its heading only; a clause that does not apply prints the writer's
//! reason and none of its subclauses.

use std::cell::Cell;
use std::collections::{BTreeMap, BTreeSet};

use super::model::{self, Block, Inline};
use super::{limits, references, writer_text};
use crate::spec::{EmptyBlank, Filled, Spec, is_computed};
use crate::standard::{
    Blank, Clause, Part, ReferenceTarget, Sentence, SentencePart, catalog, parent_id,
};

/// The document's values grouped by clause, built once per render, and the count of
/// placeholders shown for empty blanks.
pub struct Stated<'a> {
    spec: &'a Spec,
    filled: BTreeMap<&'a str, Vec<&'a Filled>>,
    empty: BTreeMap<&'a str, Vec<&'a EmptyBlank>>,
    placeholders: Cell<usize>,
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
            placeholders: Cell::new(0),
        }
    }

    /// The document.
    pub fn spec(&self) -> &'a Spec {
        self.spec
    }

    /// How many placeholders were shown.
    pub fn placeholders(&self) -> usize {
        self.placeholders.get()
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

    /// The writer's remarks on a clause.
    pub fn remarks(&self, id: &str) -> Option<&'a str> {
        self.spec
            .clauses
            .get(id)
            .and_then(|n| n.remarks.as_deref())
            .filter(|r| !r.trim().is_empty())
    }

    /// Whether the clause and every enclosing one apply, and the writer's reason where one does not.
    pub fn applicability(&self, id: &str) -> (bool, Option<&'a str>) {
        let mut cur = Some(id);
        while let Some(c) = cur {
            if let Some(node) = self.spec.clauses.get(c)
                && !node.applicable
            {
                return (false, node.reason.as_deref());
            }
            cur = parent_id(c);
        }
        (true, None)
    }

    /// A placeholder for an empty blank (counted).
    fn placeholder(&self, blank: &Blank, clause: &Clause) -> Inline {
        Inline::Placeholder(self.placeholder_text(blank, clause))
    }

    /// The text of a placeholder for an empty blank (counted).
    pub fn placeholder_text(&self, blank: &Blank, clause: &Clause) -> String {
        self.placeholders.set(self.placeholders.get() + 1);
        format!(
            "[to be filled: {}, clause {}]",
            blank.name,
            model::number(&clause.id)
        )
    }
}

/// The clauses of one part of the standard, in catalog order, nested: the clauses `shown` selects
/// and every clause enclosing one of them. `extra` adds a clause's document-specific content
/// (tables, equations) after its own.
pub fn tree(
    stated: &Stated<'_>,
    shown: impl Fn(&Clause) -> bool,
    extra: impl Fn(&Clause) -> Vec<Block>,
) -> Vec<model::Clause> {
    let cat = catalog();
    let mut ids: BTreeSet<&str> = BTreeSet::new();
    for c in cat.clauses.iter().filter(|c| shown(c)) {
        let mut cur = Some(c.id.as_str());
        while let Some(id) = cur {
            ids.insert(id);
            cur = parent_id(id);
        }
    }
    let mut flat: Vec<model::Clause> = Vec::new();
    for c in cat.clauses.iter().filter(|c| ids.contains(c.id.as_str())) {
        if parent_id(&c.id).is_some_and(|p| !stated.applicability(p).0) {
            continue;
        }
        flat.push(clause(stated, c, &extra));
    }
    nest(flat)
}

/// One clause with its content (no subclauses yet).
pub fn clause(
    stated: &Stated<'_>,
    c: &Clause,
    extra: &impl Fn(&Clause) -> Vec<Block>,
) -> model::Clause {
    let (applicable, reason) = stated.applicability(&c.id);
    let blocks = if applicable {
        let mut b = content(stated, c);
        b.extend(extra(c));
        if let Some(r) = stated.remarks(&c.id) {
            b.push(Block::Writer {
                field: "remarks".to_owned(),
                blocks: writer_text::blocks(r),
            });
        }
        b
    } else {
        vec![Block::NotApplicable {
            reason: reason.map(writer_text::blocks).unwrap_or_default(),
        }]
    };
    model::Clause {
        id: c.id.clone(),
        number: model::number(&c.id),
        title: c.title.clone(),
        anchor: model::anchor(&c.id),
        applicable,
        blocks,
        children: Vec::new(),
    }
}

/// Nests clauses given in pre-order: each goes below the nearest earlier one whose id encloses it.
pub fn nest(flat: Vec<model::Clause>) -> Vec<model::Clause> {
    let mut roots: Vec<model::Clause> = Vec::new();
    let mut stack: Vec<model::Clause> = Vec::new();
    for c in flat {
        while let Some(top) = stack.last() {
            if c.id.starts_with(&format!("{}.", top.id)) {
                break;
            }
            let done = stack.pop().expect("stack is not empty");
            attach(&mut stack, &mut roots, done);
        }
        stack.push(c);
    }
    while let Some(done) = stack.pop() {
        attach(&mut stack, &mut roots, done);
    }
    roots
}

fn attach(stack: &mut [model::Clause], roots: &mut Vec<model::Clause>, c: model::Clause) {
    match stack.last_mut() {
        Some(parent) => parent.children.push(c),
        None => roots.push(c),
    }
}

/// The clause's own content: its filled sentence, or its values; its computed references.
fn content(stated: &Stated<'_>, c: &Clause) -> Vec<Block> {
    let mut blocks = Vec::new();
    match &c.sentence {
        Some(sentence) if c.blanks.is_empty() => {
            if stated.spec().clauses.contains_key(c.id.as_str()) {
                let mut inlines = Vec::new();
                write_parts(&sentence.parts, &[], &mut inlines);
                blocks.push(Block::paragraph(inlines));
            }
        }
        Some(sentence) => {
            let sentences = fill_sentences(stated, c, sentence);
            if sentences.len() > 1 {
                blocks.push(Block::List {
                    ordered: false,
                    items: sentences
                        .into_iter()
                        .map(|s| vec![Block::paragraph(s)])
                        .collect(),
                });
            } else {
                blocks.extend(sentences.into_iter().map(Block::paragraph));
            }
        }
        None if c.part == Part::II && super::steps::has_text(&c.id) => {
            blocks.extend(super::steps::blocks(stated, c).unwrap_or_default());
        }
        None => {
            let items = values(stated, c);
            if !items.is_empty() {
                blocks.push(Block::List {
                    ordered: false,
                    items: items
                        .into_iter()
                        .map(|i| vec![Block::paragraph(i)])
                        .collect(),
                });
            }
        }
    }
    if c.part == Part::II {
        blocks.extend(reference_sentences(stated, c));
    }
    blocks
}

/// The values of a clause without a sentence, one "name: value" line each.
fn values(stated: &Stated<'_>, c: &Clause) -> Vec<Vec<Inline>> {
    let mut out = Vec::new();
    for f in stated.filled(&c.id) {
        if is_computed(c, f.blank) {
            continue;
        }
        out.push(vec![Inline::text(format!(
            "{}{}{}: ",
            capital(&f.blank.name),
            item_suffix(&f.blank.path, &f.path),
            test_suffix(c, f.blank)
        ))]);
        out.last_mut()
            .expect("just pushed")
            .extend(qualified_value(f));
    }
    for e in stated.empty(&c.id) {
        if is_computed(c, e.blank) {
            continue;
        }
        out.push(vec![
            Inline::text(format!(
                "{}{}{}: ",
                capital(&e.blank.name),
                item_suffix(&e.blank.path, &e.path),
                test_suffix(c, e.blank)
            )),
            stated.placeholder(e.blank, c),
        ]);
    }
    out
}

/// The clause-reference blanks of a Part II clause as sentences, each naming what the blank asks
/// for; a blank held by one method of several (the 12.17 outline) speaks for that method and is
/// left out when the document does not include it.
fn reference_sentences(stated: &Stated<'_>, c: &Clause) -> Vec<Block> {
    let spec = stated.spec();
    let blanks: Vec<&Blank> = c.blanks.iter().filter(|b| b.refers.is_some()).collect();
    let judged = |b: &Blank| {
        b.refers.as_ref().is_some_and(|r| {
            matches!(
                r.target,
                ReferenceTarget::JudgedRequirement | ReferenceTarget::EnvironmentRequirement
            )
        })
    };
    let mut names: Vec<&str> = blanks
        .iter()
        .filter(|b| judged(b))
        .map(|b| b.name.as_str())
        .collect();
    names.dedup();
    let several = names.len() > 1;
    let mut out = Vec::new();
    for b in &blanks {
        let Some(reference) = &b.refers else {
            continue;
        };
        // A procedure clause names its setup references in its steps.
        if !judged(b) && super::steps::has_text(&c.id) {
            continue;
        }
        let serving = super::test_procedure::serving_test(c, b);
        if serving.is_some_and(|t| !spec.includes(&t.id)) {
            continue;
        }
        let resolved = references::resolve(spec, reference, serving);
        let mut inlines = Vec::new();
        if let Some(t) = serving {
            inlines.push(Inline::text("For "));
            inlines.push(Inline::Ref(model::clause_ref(&t.id)));
            inlines.push(Inline::text(format!(" {}: ", t.title)));
        }
        let name = (several && judged(b)).then_some(b.name.as_str());
        inlines.extend(references::sentence(
            reference.target,
            name,
            serving.is_some(),
            &resolved,
        ));
        out.push(Block::paragraph(merge(inlines)));
    }
    out
}

/// The list item of a concrete path: the indices where the blank's path has `0` segments
/// ("requirements.input_rate_limits.ranges.1.positive" → ", item 2").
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

/// The test method a blank of a shared clause-12 outline belongs to (" (6.6.17.1 Temperature)"),
/// empty where the clause serves one method.
fn test_suffix(c: &Clause, blank: &Blank) -> String {
    if c.part != Part::II {
        return String::new();
    }
    super::test_procedure::serving_test(c, blank)
        .map(|t| format!(" ({} {})", t.id, t.title))
        .unwrap_or_default()
}

/// A filled value with the words its qualifiers add around it ("at most 0.5 g", "9 °/s over −20 °C
/// to +60 °C (typical 3 °/s)").
pub fn qualified_value(f: &Filled) -> Vec<Inline> {
    let words = limits::words(f);
    let mut out = Vec::new();
    if !words.before.is_empty() {
        out.push(Inline::text(words.before));
    }
    out.push(Inline::value(f.blank, &f.value));
    if !words.after.is_empty() {
        out.push(Inline::text(words.after));
    }
    out
}

/// The values of one list item: the index of each blank in the clause and its inlines.
type ItemValues = Vec<(usize, Vec<Inline>)>;

/// The clause's sentence once per list item (once for a clause without lists), each blank replaced
/// by its typeset value or, for an empty blank, a placeholder naming the clause.
fn fill_sentences(stated: &Stated<'_>, c: &Clause, sentence: &Sentence) -> Vec<Vec<Inline>> {
    let mut items: BTreeMap<String, ItemValues> = BTreeMap::new();
    let index = |blank: &Blank| c.blanks.iter().position(|b| std::ptr::eq(b, blank));
    for f in stated.filled(&c.id) {
        if let Some(i) = index(f.blank) {
            items
                .entry(item_suffix(&f.blank.path, &f.path))
                .or_default()
                .push((i, qualified_value(f)));
        }
    }
    for e in stated.empty(&c.id) {
        if let Some(i) = index(e.blank) {
            items
                .entry(item_suffix(&e.blank.path, &e.path))
                .or_default()
                .push((i, vec![stated.placeholder(e.blank, c)]));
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
            merge(out)
        })
        .collect()
}

fn write_parts(parts: &[SentencePart], values: &[(usize, Vec<Inline>)], out: &mut Vec<Inline>) {
    for p in parts {
        match p {
            SentencePart::Text(t) => out.push(Inline::text(t.clone())),
            SentencePart::Blank(i) => match values.iter().find(|(j, _)| j == i) {
                Some((_, v)) => out.extend(v.iter().cloned()),
                None => out.push(Inline::text("(not stated)")),
            },
            SentencePart::Optional(group) => {
                if any_filled(group, values) {
                    write_parts(group, values, out);
                }
            }
            SentencePart::Alternative { parts, otherwise } => {
                if any_filled(parts, values) {
                    write_parts(parts, values, out);
                } else {
                    out.push(Inline::text(otherwise.clone()));
                }
            }
        }
    }
}

/// Whether a part of a sentence has a filled blank.
fn any_filled(parts: &[SentencePart], values: &[(usize, Vec<Inline>)]) -> bool {
    parts
        .iter()
        .any(|g| matches!(g, SentencePart::Blank(i) if values.iter().any(|(j, _)| j == i)))
}

/// Adjacent text pieces as one.
pub(super) fn merge(inlines: Vec<Inline>) -> Vec<Inline> {
    let mut out: Vec<Inline> = Vec::new();
    for i in inlines {
        match (out.last_mut(), i) {
            (Some(Inline::Text(a)), Inline::Text(b)) => a.push_str(&b),
            (_, other) => out.push(other),
        }
    }
    out
}

/// The text with its first letter capitalised.
pub(super) fn capital(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn list_items_are_numbered_from_one() {
        assert_eq!(
            item_suffix("a.ranges.0.positive", "a.ranges.1.positive"),
            ", item 2"
        );
        assert_eq!(item_suffix("a.b", "a.b"), "");
    }

    fn bare(id: &str) -> model::Clause {
        model::Clause {
            id: id.into(),
            number: id.into(),
            title: String::new(),
            anchor: String::new(),
            applicable: true,
            blocks: Vec::new(),
            children: Vec::new(),
        }
    }

    #[test]
    fn clauses_nest_below_the_clause_that_encloses_them() {
        let t = nest(["5", "5.3", "5.3.1", "5.3.10", "6"].map(bare).to_vec());
        assert_eq!(t.len(), 2);
        assert_eq!(t[0].children[0].id, "5.3");
        let ids: Vec<&str> = t[0].children[0]
            .children
            .iter()
            .map(|c| c.id.as_str())
            .collect();
        assert_eq!(ids, ["5.3.1", "5.3.10"]);
    }
}
