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
            let text = paragraph(inlines);
            let lines: Vec<&str> = text.split('\n').collect();
            for (i, line) in lines.iter().enumerate() {
                out.push_str(indent);
                out.push_str(line);
                if i + 1 < lines.len() {
                    out.push_str("\\\n");
                }
            }
            out.push_str("\n\n");
        }
        Block::List { ordered, items } => {
            for (n, item) in items.iter().enumerate() {
                let marker = if *ordered {
                    format!("{}. ", n + 1)
                } else {
                    "- ".to_owned()
                };
                let inner = format!("{indent}{}", " ".repeat(marker.len()));
                let mut text = String::new();
                for b in item {
                    block(b, &inner, &mut text);
                }
                let text = text.trim_start().trim_end_matches('\n');
                out.push_str(&format!("{indent}{marker}{text}\n"));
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
        out.push_str(&format!(" {} |", cell(h)));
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
            let text = inline_text(c).replace('\n', " ");
            out.push_str(&format!(" {} |", text.trim()));
        }
        out.push('\n');
    }
    out.push('\n');
}

/// A paragraph's text with each line's start escaped.
fn paragraph(inlines: &[Inline]) -> String {
    inline_text(inlines)
        .split('\n')
        .map(guard_line_start)
        .collect::<Vec<_>>()
        .join("\n")
}

fn inline_text(inlines: &[Inline]) -> String {
    let mut out = String::new();
    for i in inlines {
        match i {
            Inline::Text(t) | Inline::Value(t) | Inline::Written(t) => out.push_str(&escape(t)),
            Inline::Placeholder(t) => out.push_str(&format!("**{}**", escape(t))),
            Inline::Ref(r) => out.push_str(&escape(&r.text)),
            Inline::Emphasis(v) => out.push_str(&format!("*{}*", inline_text(v))),
            Inline::Strong(v) => out.push_str(&format!("**{}**", inline_text(v))),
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
    out
}

/// A table cell: escaped, line breaks as spaces.
fn cell(s: &str) -> String {
    escape(s).replace('\n', " ")
}

/// Backslash-escapes the characters that form inline markup or table cells.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if matches!(
            c,
            '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '|' | '~' | '&' | '!'
        ) {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// Escapes a text printed on a line of its own after a marker (a heading, a marking).
fn escape_line(s: &str) -> String {
    escape(&s.replace('\n', " "))
}

/// Escapes what would start a block at the beginning of a line: "#", "-", "+" or "1." / "1)"
/// followed by a space (or ending the line), and a line of "=" or "-" alone.
fn guard_line_start(line: &str) -> String {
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
        return format!("{lead}\\{trimmed}");
    }
    if digits > 0 && trimmed[digits..].starts_with(['.', ')']) && marker_end(&trimmed[digits + 1..])
    {
        return format!("{lead}{}\\{}", &trimmed[..digits], &trimmed[digits..]);
    }
    line.to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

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
