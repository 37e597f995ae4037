//! The Markdown printer of the document model (CommonMark with pipe tables). Every text is
//! escaped for Markdown: inline markup characters, pipes, and the markers that would start a
//! list, a heading or a quote at the beginning of a line, so no writer text becomes markup.

use super::model::{Block, Clause, Document, Inline, Table};

/// The document as Markdown.
pub fn print(doc: &Document) -> String {
    let mut out = String::new();
    out.push_str(&format!("# {}\n\n", escape_line(&doc.title)));
    control(doc, &mut out);
    for c in &doc.clauses {
        clause(c, 2, &mut out);
    }
    markings(doc, &mut out);
    out
}

fn markings(doc: &Document, out: &mut String) {
    if doc.draft {
        out.push_str("**DRAFT: not released**\n\n");
    }
    for m in &doc.control.markings {
        out.push_str(&format!("**{}**\n\n", escape_line(m)));
    }
}

fn control(doc: &Document, out: &mut String) {
    markings(doc, out);
    let c = &doc.control;
    out.push_str("| | |\n|---|---|\n");
    for (label, value) in &c.identification {
        out.push_str(&format!("| {} | {} |\n", cell(label), cell(value)));
    }
    out.push('\n');
    if !c.revisions.is_empty() {
        out.push_str("Revision record:\n\n| Revision | Date | Description | Approved by |\n|---|---|---|---|\n");
        for r in &c.revisions {
            out.push_str(&format!(
                "| {} | {} | {} | {} |\n",
                cell(&r.letter),
                cell(&r.date),
                cell(&r.description),
                cell(&r.approved_by)
            ));
        }
        out.push('\n');
    }
    if !c.approvals.is_empty() {
        out.push_str("Approvals:\n\n| Role | Name | Signature | Date |\n|---|---|---|---|\n");
        for a in &c.approvals {
            out.push_str(&format!("| {} | {} | | |\n", cell(&a.role), cell(&a.name)));
        }
        out.push('\n');
    }
}

fn clause(c: &Clause, level: usize, out: &mut String) {
    let hashes = "#".repeat(level.min(6));
    let heading = if c.number.is_empty() {
        c.title.clone()
    } else {
        format!("{} {}", c.number, c.title)
    };
    out.push_str(&format!("{hashes} {}\n\n", escape_line(&heading)));
    for b in &c.blocks {
        block(b, "", out);
    }
    for child in &c.children {
        clause(child, level + 1, out);
    }
}

fn block(b: &Block, indent: &str, out: &mut String) {
    match b {
        Block::Paragraph { inlines } => {
            // Each line's start escaped; a line break kept as a hard break.
            for (i, line) in inline_text(inlines).split('\n').enumerate() {
                if i > 0 {
                    out.push_str("\\\n");
                }
                out.push_str(indent);
                push_guarded(out, line);
            }
            out.push_str("\n\n");
        }
        Block::List { ordered, items } => {
            let mut text = String::new();
            for (n, item) in items.iter().enumerate() {
                let marker = if *ordered {
                    format!("{}. ", n + 1)
                } else {
                    "- ".to_owned()
                };
                let inner = format!("{indent}{:w$}", "", w = marker.len());
                text.clear();
                for b in item {
                    block(b, &inner, &mut text);
                }
                out.push_str(indent);
                out.push_str(&marker);
                out.push_str(text.trim_start().trim_end_matches('\n'));
                out.push('\n');
            }
            out.push('\n');
        }
        Block::Table(t) => table(t, indent, out),
        Block::Equation(e) => {
            out.push_str(&format!("{indent}    {}\n\n", e.text));
        }
        Block::Writer { blocks, .. } => {
            for b in blocks {
                block(b, indent, out);
            }
        }
        Block::NotApplicable { reason } => {
            out.push_str(&format!("{indent}**Not applicable.**\n\n"));
            for b in reason {
                block(b, indent, out);
            }
        }
    }
}

fn table(t: &Table, indent: &str, out: &mut String) {
    out.push_str(indent);
    out.push('|');
    for h in &t.header {
        out.push(' ');
        push_escaped(out, h, ' ');
        out.push_str(" |");
    }
    out.push('\n');
    out.push_str(indent);
    out.push('|');
    for _ in &t.header {
        out.push_str("---|");
    }
    out.push('\n');
    for r in &t.rows {
        out.push_str(indent);
        out.push('|');
        for c in &r.cells {
            let text = inline_text(c);
            out.push(' ');
            for (i, part) in text.trim().split('\n').enumerate() {
                if i > 0 {
                    out.push(' ');
                }
                out.push_str(part);
            }
            out.push_str(" |");
        }
        out.push('\n');
    }
    out.push('\n');
}

fn inline_text(inlines: &[Inline]) -> String {
    let mut out = String::new();
    push_inlines(&mut out, inlines);
    out
}

fn push_inlines(out: &mut String, inlines: &[Inline]) {
    for i in inlines {
        match i {
            Inline::Text(t) | Inline::Value(t) | Inline::Written(t) => push_escaped(out, t, '\n'),
            Inline::Placeholder(t) => {
                out.push_str("**");
                push_escaped(out, t, '\n');
                out.push_str("**");
            }
            Inline::Ref(r) => push_escaped(out, &r.text, '\n'),
            Inline::Emphasis(v) => {
                out.push('*');
                push_inlines(out, v);
                out.push('*');
            }
            Inline::Strong(v) => {
                out.push_str("**");
                push_inlines(out, v);
                out.push_str("**");
            }
            Inline::Code(t) => {
                let fence = if t.contains('`') { "``" } else { "`" };
                let pad = if t.starts_with('`') || t.ends_with('`') {
                    " "
                } else {
                    ""
                };
                out.push_str(&format!("{fence}{pad}{t}{pad}{fence}"));
            }
        }
    }
}

/// A table cell: escaped, line breaks as spaces.
fn cell(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 4);
    push_escaped(&mut out, s, ' ');
    out
}

/// Backslash-escapes the characters that form inline markup or table cells.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 4);
    push_escaped(&mut out, s, '\n');
    out
}

/// Appends `s` backslash-escaped, each line break written as `newline`. The escaped characters
/// are ASCII, so the runs between them are copied whole.
fn push_escaped(out: &mut String, s: &str, newline: char) {
    let mut start = 0;
    for (i, b) in s.bytes().enumerate() {
        match b {
            b'\\' | b'`' | b'*' | b'_' | b'[' | b']' | b'<' | b'>' | b'|' | b'~' | b'&' | b'!' => {
                out.push_str(&s[start..i]);
                out.push('\\');
                start = i;
            }
            b'\n' if newline != '\n' => {
                out.push_str(&s[start..i]);
                out.push(newline);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push_str(&s[start..]);
}

/// Escapes a text printed on a line of its own after a marker (a heading, a marking).
fn escape_line(s: &str) -> String {
    escape(&s.replace('\n', " "))
}

/// Escapes what would start a block at the beginning of a line: "#", "-", "+" or "1." / "1)"
/// followed by a space (or ending the line), and a line of "=" or "-" alone.
fn push_guarded(out: &mut String, line: &str) {
    let trimmed = line.trim_start();
    let lead = &line[..line.len() - trimmed.len()];
    let marker_end = |rest: &str| rest.is_empty() || rest.starts_with([' ', '\t']);
    let hashes = trimmed.chars().take_while(|&c| c == '#').count();
    let digits = trimmed.chars().take_while(char::is_ascii_digit).count();
    let underline = !trimmed.is_empty()
        && (trimmed.chars().all(|c| c == '=') || trimmed.chars().all(|c| c == '-'));
    if underline
        || (hashes > 0 && marker_end(&trimmed[hashes..]))
        || (trimmed.starts_with(['-', '+']) && marker_end(&trimmed[1..]))
    {
        out.push_str(lead);
        out.push('\\');
        out.push_str(trimmed);
        return;
    }
    if digits > 0 && trimmed[digits..].starts_with(['.', ')']) && marker_end(&trimmed[digits + 1..])
    {
        out.push_str(lead);
        out.push_str(&trimmed[..digits]);
        out.push('\\');
        out.push_str(&trimmed[digits..]);
        return;
    }
    out.push_str(line);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn guard_line_start(line: &str) -> String {
        let mut out = String::new();
        push_guarded(&mut out, line);
        out
    }

    #[test]
    fn line_starts_and_markup_are_escaped() {
        assert_eq!(guard_line_start("1. one"), "1\\. one");
        assert_eq!(guard_line_start("- x"), "\\- x");
        assert_eq!(guard_line_start("# x"), "\\# x");
        assert_eq!(guard_line_start("5.3.1 rate"), "5.3.1 rate");
        assert_eq!(guard_line_start("-40 °C"), "-40 °C");
        assert_eq!(guard_line_start("==="), "\\===");
        assert_eq!(escape("a|b *c* <d>"), "a\\|b \\*c\\* \\<d\\>");
    }
}
