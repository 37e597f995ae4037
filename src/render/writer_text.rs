//! The writer's free text (remarks, reasons, statements, procedures) as document blocks. The text
//! may use a small, safe subset of Markdown: paragraphs (a blank line between them), bulleted and
//! numbered lists, emphasis, strong emphasis and code spans. The writer's line breaks are kept.
//! Everything else — raw HTML, headings, links, images, tables — is kept as the literal text the
//! writer typed, so no writer text can become markup in any output.

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

use super::model::{Block, Inline};

/// The blocks of one free-text field.
pub fn blocks(text: &str) -> Vec<Block> {
    let mut stack: Vec<Frame> = vec![Frame::Blocks(Vec::new())];
    let parser = Parser::new_ext(text, Options::empty()).into_offset_iter();
    for (event, span) in parser {
        match event {
            Event::Start(Tag::Paragraph) => stack.push(Frame::Inlines(Vec::new())),
            Event::End(TagEnd::Paragraph) => {
                let inlines = pop_inlines(&mut stack);
                push_block(&mut stack, Block::paragraph(inlines));
            }
            Event::Start(Tag::List(first)) => stack.push(Frame::List {
                ordered: first.is_some(),
                items: Vec::new(),
            }),
            Event::End(TagEnd::List(_)) => {
                if let Some(Frame::List { ordered, items }) = stack.pop() {
                    push_block(&mut stack, Block::List { ordered, items });
                }
            }
            Event::Start(Tag::Item) => stack.push(Frame::Blocks(Vec::new())),
            Event::End(TagEnd::Item) => {
                // A tight item holds its inline content directly, above the item's own frame.
                let mut blocks = Vec::new();
                loop {
                    match stack.pop() {
                        Some(Frame::Inlines(i)) => blocks.insert(0, Block::paragraph(i)),
                        Some(Frame::Blocks(b)) => {
                            blocks.splice(0..0, b);
                            break;
                        }
                        Some(other) => {
                            stack.push(other);
                            break;
                        }
                        None => break,
                    }
                }
                if let Some(Frame::List { items, .. }) = stack.last_mut() {
                    items.push(blocks);
                }
            }
            Event::Start(Tag::Emphasis) => stack.push(Frame::Emphasis(Vec::new())),
            Event::End(TagEnd::Emphasis) => {
                if let Some(Frame::Emphasis(i)) = stack.pop() {
                    push_inline(&mut stack, Inline::Emphasis(i));
                }
            }
            Event::Start(Tag::Strong) => stack.push(Frame::Strong(Vec::new())),
            Event::End(TagEnd::Strong) => {
                if let Some(Frame::Strong(i)) = stack.pop() {
                    push_inline(&mut stack, Inline::Strong(i));
                }
            }
            Event::Text(t) => push_inline(&mut stack, Inline::Text(t.into_string())),
            Event::Code(t) => push_inline(&mut stack, Inline::Code(t.into_string())),
            Event::SoftBreak | Event::HardBreak => push_inline(&mut stack, Inline::text("\n")),
            // Raw HTML is the writer's literal text.
            Event::Start(Tag::HtmlBlock) => stack.push(Frame::Inlines(Vec::new())),
            Event::End(TagEnd::HtmlBlock) => {
                let mut inlines = pop_inlines(&mut stack);
                if let Some(Inline::Text(t)) = inlines.last_mut() {
                    while t.ends_with('\n') {
                        t.pop();
                    }
                }
                push_block(&mut stack, Block::paragraph(inlines));
            }
            Event::Html(t) | Event::InlineHtml(t) => {
                push_inline(&mut stack, Inline::Text(t.into_string()))
            }
            // Anything else outside the subset stays the writer's literal text.
            Event::Start(Tag::Heading { .. } | Tag::CodeBlock(_) | Tag::BlockQuote(_)) => {
                let literal = text[span].trim_end_matches('\n').to_owned();
                literal_block(&mut stack, literal);
                skip_to_end(&mut stack);
            }
            Event::Start(Tag::Link { .. } | Tag::Image { .. }) => {
                push_inline(&mut stack, Inline::Text(text[span].to_owned()));
                stack.push(Frame::Skip);
            }
            Event::End(TagEnd::Link | TagEnd::Image) => {
                if let Some(Frame::Skip) = stack.last() {
                    stack.pop();
                }
            }
            Event::End(TagEnd::Heading(_) | TagEnd::CodeBlock | TagEnd::BlockQuote(_)) => {
                if let Some(Frame::Skip) = stack.last() {
                    stack.pop();
                }
            }
            Event::Rule => literal_block(&mut stack, text[span].trim().to_owned()),
            _ => {}
        }
    }
    match stack.into_iter().next() {
        Some(Frame::Blocks(b)) => merge_text(b),
        _ => Vec::new(),
    }
}

/// A partly built piece of the tree.
enum Frame {
    Blocks(Vec<Block>),
    Inlines(Vec<Inline>),
    List {
        ordered: bool,
        items: Vec<Vec<Block>>,
    },
    Emphasis(Vec<Inline>),
    Strong(Vec<Inline>),
    /// Events inside a construct already kept as literal text.
    Skip,
}

fn skipping(stack: &[Frame]) -> bool {
    stack.iter().any(|f| matches!(f, Frame::Skip))
}

fn push_inline(stack: &mut Vec<Frame>, inline: Inline) {
    if skipping(stack) {
        return;
    }
    match stack.last_mut() {
        Some(Frame::Inlines(v) | Frame::Emphasis(v) | Frame::Strong(v)) => v.push(inline),
        _ => stack.push(Frame::Inlines(vec![inline])),
    }
}

fn push_block(stack: &mut Vec<Frame>, block: Block) {
    if skipping(stack) {
        return;
    }
    if let Some(Frame::Inlines(_)) = stack.last() {
        let inlines = pop_inlines(stack);
        push_block(stack, Block::paragraph(inlines));
    }
    match stack.last_mut() {
        Some(Frame::Blocks(v)) => v.push(block),
        _ => stack.push(Frame::Blocks(vec![block])),
    }
}

fn pop_inlines(stack: &mut Vec<Frame>) -> Vec<Inline> {
    match stack.pop() {
        Some(Frame::Inlines(v)) => v,
        Some(other) => {
            stack.push(other);
            Vec::new()
        }
        None => Vec::new(),
    }
}

fn literal_block(stack: &mut Vec<Frame>, literal: String) {
    let inlines: Vec<Inline> = vec![Inline::Text(literal)];
    match stack.last() {
        Some(Frame::Inlines(_) | Frame::Emphasis(_) | Frame::Strong(_)) => {
            for i in inlines {
                push_inline(stack, i);
            }
        }
        _ => push_block(stack, Block::paragraph(inlines)),
    }
}

/// After a literal construct: skip its inner events until its end tag.
fn skip_to_end(stack: &mut Vec<Frame>) {
    stack.push(Frame::Skip);
}

/// Adjacent text pieces as one (pulldown-cmark splits text at every character it considered).
fn merge_text(blocks: Vec<Block>) -> Vec<Block> {
    blocks
        .into_iter()
        .map(|b| match b {
            Block::Paragraph { inlines } => Block::Paragraph {
                inlines: merge_inlines(inlines),
            },
            Block::List { ordered, items } => Block::List {
                ordered,
                items: items.into_iter().map(merge_text).collect(),
            },
            other => other,
        })
        .collect()
}

fn merge_inlines(inlines: Vec<Inline>) -> Vec<Inline> {
    let mut out: Vec<Inline> = Vec::new();
    for i in inlines {
        match (out.last_mut(), i) {
            (Some(Inline::Text(a)), Inline::Text(b)) => a.push_str(&b),
            (_, Inline::Emphasis(v)) => out.push(Inline::Emphasis(merge_inlines(v))),
            (_, Inline::Strong(v)) => out.push(Inline::Strong(merge_inlines(v))),
            (_, other) => out.push(other),
        }
    }
    out
}

/// The plain text of blocks, for searching and tests: words only, no markup.
pub fn plain(blocks: &[Block]) -> String {
    let mut out = String::new();
    for b in blocks {
        plain_block(b, &mut out);
    }
    out
}

fn plain_block(b: &Block, out: &mut String) {
    match b {
        Block::Paragraph { inlines } => {
            plain_inlines(inlines, out);
            out.push('\n');
        }
        Block::List { items, .. } => {
            for item in items {
                for b in item {
                    plain_block(b, out);
                }
            }
        }
        Block::Writer { blocks, .. } => {
            for b in blocks {
                plain_block(b, out);
            }
        }
        Block::NotApplicable { reason } => {
            for b in reason {
                plain_block(b, out);
            }
        }
        Block::Table(t) => {
            for r in &t.rows {
                for c in &r.cells {
                    plain_inlines(c, out);
                    out.push(' ');
                }
                out.push('\n');
            }
        }
        Block::Equation(e) => {
            out.push_str(&e.text);
            out.push('\n');
        }
    }
}

/// The plain text of inline content.
pub fn plain_inlines(inlines: &[Inline], out: &mut String) {
    for i in inlines {
        match i {
            Inline::Text(t)
            | Inline::Value(t)
            | Inline::Written(t)
            | Inline::Placeholder(t)
            | Inline::Code(t) => out.push_str(t),
            Inline::Ref(r) => out.push_str(&r.text),
            Inline::Emphasis(v) | Inline::Strong(v) => plain_inlines(v, out),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paragraphs_lists_and_emphasis_are_kept() {
        let b = blocks("First *line*\nsecond line.\n\n1. one\n2. two\n\n- a\n- **b**\n");
        assert_eq!(b.len(), 3, "{b:?}");
        match &b[0] {
            Block::Paragraph { inlines } => {
                assert_eq!(inlines[0], Inline::text("First "));
                assert_eq!(inlines[1], Inline::Emphasis(vec![Inline::text("line")]));
                assert_eq!(inlines[2], Inline::text("\nsecond line."));
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(&b[1], Block::List { ordered: true, items } if items.len() == 2));
        assert!(matches!(&b[2], Block::List { ordered: false, items } if items.len() == 2));
    }

    #[test]
    fn html_headings_and_links_stay_literal_text() {
        let b = blocks(
            "<script>alert(1)</script>\n\n# Title\n\nsee [x](http://e) and <b>y</b>\n\nlast\n",
        );
        let text = plain(&b);
        assert!(text.contains("<script>alert(1)</script>"), "{text}");
        assert!(text.contains("# Title"), "{text}");
        assert!(text.contains("[x](http://e)"), "{text}");
        assert!(text.contains("<b>y</b>"), "{text}");
        assert!(
            text.ends_with("last\n"),
            "nothing after raw HTML is lost: {text}"
        );
    }

    #[test]
    fn blocks_after_a_tight_list_are_kept() {
        let b = blocks("lead:\n\n1. one\n2. two\n\nafter\n");
        assert_eq!(b.len(), 3, "{b:?}");
        assert!(matches!(&b[1], Block::List { ordered: true, items } if items.len() == 2));
        assert_eq!(plain(&b[2..]), "after\n");
    }
}
