//! Clause numbers in running text become links (issue 14, "every clause number in the text links
//! to its clause, across the three documents"). Runs once the three documents are built: a number
//! links when it names a clause that the specification or the test procedure prints, so no link
//! dangles. The project's own sentences link every such number; the writer's text links only
//! numbers of three or more levels ("5.3.3.1.1", "12.11.3.2") or lettered items, since "5.5 V" or
//! "firmware 2.1" in free text are quantities, not clauses. A filled value that is a clause number
//! of two or more levels (a Part I "clause ___" blank) links as a whole.

use std::collections::HashMap;

use super::model::{Block, Clause, Document, Inline, Kind, Ref, walk};

/// The clauses a number may link to: by printed number ("5.3.3.1.2 a)") and by id
/// ("5.3.3.1.2.a"), each in the document that owns it.
struct Targets(HashMap<String, Ref>);

impl Targets {
    fn of(documents: &[Document]) -> Targets {
        let mut map = HashMap::new();
        for d in documents {
            walk(&d.clauses, &mut |c: &Clause| {
                if c.number.is_empty() || Kind::of_clause(&c.id) != d.kind {
                    return;
                }
                let target = Ref {
                    document: d.kind,
                    anchor: c.anchor.clone(),
                    text: c.number.clone(),
                };
                map.entry(c.id.clone()).or_insert_with(|| target.clone());
                map.entry(c.number.clone()).or_insert(target);
            });
        }
        Targets(map)
    }
}

/// Links the clause numbers of every document's text.
pub fn link(documents: &mut [Document]) {
    let targets = Targets::of(documents);
    for d in documents.iter_mut() {
        for c in &mut d.clauses {
            clause(c, &targets);
        }
    }
}

fn clause(c: &mut Clause, targets: &Targets) {
    for b in &mut c.blocks {
        block(b, targets, false);
    }
    for child in &mut c.children {
        clause(child, targets);
    }
}

fn block(b: &mut Block, targets: &Targets, written: bool) {
    match b {
        Block::Paragraph { inlines } => {
            *inlines = linked(std::mem::take(inlines), targets, written)
        }
        Block::List { items, .. } => {
            for b in items.iter_mut().flatten() {
                block(b, targets, written);
            }
        }
        Block::Table(t) => {
            for cell in t.rows.iter_mut().flat_map(|r| r.cells.iter_mut()) {
                *cell = linked(std::mem::take(cell), targets, written);
            }
        }
        Block::Equation(_) => {}
        Block::Writer { blocks, .. } | Block::NotApplicable { reason: blocks } => {
            for b in blocks {
                block(b, targets, true);
            }
        }
    }
}

fn linked(inlines: Vec<Inline>, targets: &Targets, written: bool) -> Vec<Inline> {
    let mut out = Vec::with_capacity(inlines.len());
    for i in inlines {
        match i {
            Inline::Text(t) => split(&t, targets, written, &mut out),
            // A "clause ___" blank of Part I the writer filled with a clause number.
            // A bare "10" is a count, never a clause.
            Inline::Value(v) if v.contains('.') && targets.0.contains_key(v.as_str()) => {
                out.push(Inline::Ref(Ref {
                    text: v.clone(),
                    ..targets.0[v.as_str()].clone()
                }))
            }
            Inline::Emphasis(v) => out.push(Inline::Emphasis(linked(v, targets, written))),
            Inline::Strong(v) => out.push(Inline::Strong(linked(v, targets, written))),
            other => out.push(other),
        }
    }
    out
}

/// Splits a text at the clause numbers it names.
fn split(text: &str, targets: &Targets, written: bool, out: &mut Vec<Inline>) {
    let bytes = text.as_bytes();
    let mut plain = 0;
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            && (i == 0
                || !(bytes[i - 1].is_ascii_alphanumeric() || b".-+_/".contains(&bytes[i - 1])));
        if let Some((end, target)) = starts
            .then(|| number_at(text, i, targets, written))
            .flatten()
        {
            if plain < i {
                out.push(Inline::Text(text[plain..i].to_owned()));
            }
            out.push(Inline::Ref(Ref {
                text: text[i..end].to_owned(),
                ..target.clone()
            }));
            plain = end;
            i = end;
        } else {
            i += 1;
        }
    }
    if plain == 0 {
        out.push(Inline::Text(text.to_owned()));
    } else if plain < text.len() {
        out.push(Inline::Text(text[plain..].to_owned()));
    }
}

/// The clause number starting at `start` ("12.9.3.1", "5.3.3.1.2 a)", "5.3.3.1.2.b") and where
/// it ends, when it names a printed clause.
fn number_at<'t>(
    text: &str,
    start: usize,
    targets: &'t Targets,
    written: bool,
) -> Option<(usize, &'t Ref)> {
    let b = text.as_bytes();
    let digits = |mut j: usize| {
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        j
    };
    let mut end = digits(start);
    let mut levels = 1;
    while end + 1 < b.len() && b[end] == b'.' && b[end + 1].is_ascii_digit() {
        end = digits(end + 1);
        levels += 1;
    }
    if levels < 2 {
        return None;
    }
    let after = |j: usize| j >= b.len() || !(b[j].is_ascii_alphanumeric() || b[j] == b'_');
    // A lettered item: "5.3.3.1.2 a)" as printed, or "5.3.3.1.2.b" as writers type it.
    let item = if end + 3 <= b.len()
        && b[end] == b' '
        && b[end + 1].is_ascii_lowercase()
        && b[end + 2] == b')'
    {
        Some(end + 3)
    } else if end + 2 <= b.len()
        && b[end] == b'.'
        && b[end + 1].is_ascii_lowercase()
        && after(end + 2)
    {
        Some(end + 2)
    } else {
        None
    };
    if let Some(item_end) = item
        && let Some(t) = targets.0.get(&text[start..item_end])
    {
        return Some((item_end, t));
    }
    if !after(end) || (written && levels < 3) {
        return None;
    }
    targets.0.get(&text[start..end]).map(|t| (end, t))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn targets() -> Targets {
        let r = |id: &str, kind| Ref {
            document: kind,
            anchor: super::super::model::anchor(id),
            text: super::super::model::number(id),
        };
        let mut m = HashMap::new();
        for (id, kind) in [
            ("11.2.2", Kind::TestProcedure),
            ("5.5", Kind::Specification),
            ("5.3.3.1.1", Kind::Specification),
            ("5.3.3.1.2.a", Kind::Specification),
        ] {
            m.insert(id.to_owned(), r(id, kind));
            m.insert(super::super::model::number(id), r(id, kind));
        }
        Targets(m)
    }

    fn texts(text: &str, written: bool) -> Vec<String> {
        let mut out = Vec::new();
        split(text, &targets(), written, &mut out);
        out.iter()
            .map(|i| match i {
                Inline::Text(t) => format!("text:{t}"),
                Inline::Ref(r) => format!("ref:{}#{}", r.text, r.anchor),
                other => format!("{other:?}"),
            })
            .collect()
    }

    #[test]
    fn numbers_of_printed_clauses_link_and_others_stay_text() {
        assert_eq!(
            texts("Besides 11.2.2, see 5.3.3.1.2 a) and 5.5.", false),
            [
                "text:Besides ",
                "ref:11.2.2#clause-11-2-2",
                "text:, see ",
                "ref:5.3.3.1.2 a)#clause-5-3-3-1-2-a",
                "text: and ",
                "ref:5.5#clause-5-5",
                "text:.",
            ]
        );
        // Not clauses: a value, a longer number, a number inside a word or after a sign.
        assert_eq!(
            texts("22.5 °C, 11.2.2.9, v11.2.2, -5.5", false),
            ["text:22.5 °C, 11.2.2.9, v11.2.2, -5.5"]
        );
    }

    #[test]
    fn writer_text_links_only_deep_numbers_and_items() {
        assert_eq!(texts("a 5.5 V supply", true), ["text:a 5.5 V supply"]);
        assert_eq!(
            texts("see 5.3.3.1.1; 5.3.3.1.2.a.", true),
            [
                "text:see ",
                "ref:5.3.3.1.1#clause-5-3-3-1-1",
                "text:; ",
                "ref:5.3.3.1.2.a#clause-5-3-3-1-2-a",
                "text:.",
            ]
        );
    }
}
