//! The HTML printer of the document model: one self-contained page per document. The page shell
//! and its CSS are templates (`document.html.j2`, `style.css`, replaceable with `--templates`);
//! everything inside them is printed here from the tree, every text HTML-escaped. The print
//! layout puts the specification number, revision and markings in the page margins (CSS `@page`
//! margin boxes) with "page x of y", and the matrix on landscape pages.

use std::collections::BTreeSet;

use minijinja::{Environment, Value, context};

use super::RenderError;
use super::model::{Block, Clause, Document, Inline, Kind, Table};
use super::templates;

/// The page for one document.
pub fn page(env: &Environment<'_>, doc: &Document) -> Result<String, RenderError> {
    let css = templates::source(env, "style.css")?;
    let mut used = BTreeSet::new();
    let mut body = String::new();
    for c in &doc.clauses {
        clause(doc.kind, c, 2, &mut used, &mut body);
    }
    let ctx = context! {
        title => doc.title.clone(),
        css => Value::from_safe_string(css),
        page_css => Value::from_safe_string(page_css(doc)),
        body_class => if doc.landscape { "wide" } else { "" },
        control => Value::from_safe_string(control(doc)),
        toc => Value::from_safe_string(toc(doc)),
        body => Value::from_safe_string(body),
    };
    templates::render(env, "document.html.j2", ctx)
}

/// The type of the running header and footer.
const BOX: &str = "font: 8pt Arial, sans-serif; color: #333;";

/// The running header and footer of every printed page, from the document's own control data.
fn page_css(doc: &Document) -> String {
    let c = &doc.control;
    let mut left = c.number.clone();
    if !c.revision.is_empty() {
        left.push_str(&format!(", revision {}", c.revision));
    }
    let mut markings = c.markings.join(" · ");
    if doc.draft {
        markings = if markings.is_empty() {
            "DRAFT".to_owned()
        } else {
            format!("DRAFT · {markings}")
        };
    }
    let size = if doc.landscape { "A4 landscape" } else { "A4" };
    format!(
        "@page {{ size: {size}; margin: 24mm 16mm 22mm;\n  @top-left {{ content: {}; width: 30%; {BOX} }}\n  @top-right {{ content: {}; width: 70%; {BOX} }}\n  @bottom-left {{ content: {}; width: 75%; {BOX} }}\n  @bottom-right {{ content: \"page \" counter(page) \" of \" counter(pages); width: 25%; {BOX} }}\n}}\n",
        css_string(&left),
        css_string(&markings),
        css_string(&doc.title),
    )
}

/// A CSS string literal.
fn css_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' | '\r' => out.push_str("\\A "),
            '<' => out.push_str("\\3C "),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn control(doc: &Document) -> String {
    let c = &doc.control;
    let mut out = String::from("<header class=\"document-control\">\n");
    out.push_str(&format!("<h1>{}</h1>\n", escape(&doc.title)));
    if doc.draft {
        out.push_str("<p class=\"draft\">DRAFT: not released</p>\n");
    }
    for m in &c.markings {
        out.push_str(&format!("<p class=\"marking\">{}</p>\n", escape(m)));
    }
    out.push_str("<table class=\"identification\">\n");
    for (label, value) in &c.identification {
        out.push_str(&format!(
            "<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n",
            escape(label),
            escape(value)
        ));
    }
    out.push_str("</table>\n");
    if !c.revisions.is_empty() {
        out.push_str("<table class=\"revisions\">\n<caption>Revision record</caption>\n<thead><tr><th>Revision</th><th>Date</th><th>Description</th><th>Approved by</th></tr></thead>\n<tbody>\n");
        for r in &c.revisions {
            out.push_str(&format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                escape(&r.letter),
                escape(&r.date),
                escape(&r.description),
                escape(&r.approved_by)
            ));
        }
        out.push_str("</tbody>\n</table>\n");
    }
    if !c.approvals.is_empty() {
        out.push_str("<table class=\"approvals\">\n<caption>Approvals</caption>\n<thead><tr><th>Role</th><th>Name</th><th>Signature</th><th>Date</th></tr></thead>\n<tbody>\n");
        for a in &c.approvals {
            out.push_str(&format!(
                "<tr><td>{}</td><td>{}</td><td class=\"signature\"></td><td class=\"signature\"></td></tr>\n",
                escape(&a.role),
                escape(&a.name)
            ));
        }
        out.push_str("</tbody>\n</table>\n");
    }
    out.push_str("</header>\n");
    out
}

/// The table of contents: the main clauses and their subclauses, as links.
fn toc(doc: &Document) -> String {
    let mut out = String::from("<nav class=\"toc\">\n<p class=\"toc-title\">Contents</p>\n<ul>\n");
    for c in &doc.clauses {
        out.push_str(&toc_entry(c, 2));
        for child in &c.children {
            out.push_str(&toc_entry(child, 3));
        }
    }
    out.push_str("</ul>\n</nav>\n");
    out
}

fn toc_entry(c: &Clause, level: usize) -> String {
    format!(
        "<li class=\"toc-{level}\"><a href=\"#{}\">{}</a></li>\n",
        escape(&c.anchor),
        escape(&heading(c))
    )
}

fn heading(c: &Clause) -> String {
    if c.number.is_empty() {
        c.title.clone()
    } else {
        format!("{} {}", c.number, c.title)
    }
}

fn clause(kind: Kind, c: &Clause, level: usize, used: &mut BTreeSet<String>, out: &mut String) {
    let class = if c.applicable {
        "clause"
    } else {
        "clause not-applicable"
    };
    out.push_str("<section class=\"");
    out.push_str(class);
    out.push('"');
    if used.insert(c.anchor.clone()) {
        out.push_str(" id=\"");
        push_escaped(out, &c.anchor, false);
        out.push('"');
    }
    let h = level.min(6);
    out.push_str(&format!(">\n<h{h}>"));
    if !c.number.is_empty() {
        push_escaped(out, &c.number, false);
        out.push(' ');
    }
    push_escaped(out, &c.title, false);
    out.push_str(&format!("</h{h}>\n"));
    for b in &c.blocks {
        block(kind, b, used, out);
    }
    for child in &c.children {
        clause(kind, child, level + 1, used, out);
    }
    out.push_str("</section>\n");
}

fn block(kind: Kind, b: &Block, used: &mut BTreeSet<String>, out: &mut String) {
    match b {
        Block::Paragraph { inlines } => {
            out.push_str("<p>");
            inline(kind, inlines, out);
            out.push_str("</p>\n");
        }
        Block::List { ordered, items } => {
            let tag = if *ordered { "ol" } else { "ul" };
            out.push_str(&format!("<{tag}>\n"));
            for item in items {
                out.push_str("<li>");
                // A single paragraph sits in the item directly.
                match item.as_slice() {
                    [Block::Paragraph { inlines }] => inline(kind, inlines, out),
                    blocks => {
                        for b in blocks {
                            block(kind, b, used, out);
                        }
                    }
                }
                out.push_str("</li>\n");
            }
            out.push_str(&format!("</{tag}>\n"));
        }
        Block::Table(t) => table(kind, t, used, out),
        Block::Equation(e) => {
            out.push_str(&format!(
                "<math display=\"block\" class=\"equation\">{}</math>\n",
                e.mathml
            ));
        }
        Block::Writer { field, blocks } => {
            out.push_str(&format!(
                "<div class=\"writer writer-{}\">\n",
                escape(field)
            ));
            for b in blocks {
                block(kind, b, used, out);
            }
            out.push_str("</div>\n");
        }
        Block::NotApplicable { reason } => {
            out.push_str(
                "<div class=\"not-applicable-note\">\n<p><strong>Not applicable.</strong></p>\n",
            );
            for b in reason {
                block(kind, b, used, out);
            }
            out.push_str("</div>\n");
        }
    }
}

fn table(kind: Kind, t: &Table, used: &mut BTreeSet<String>, out: &mut String) {
    out.push_str("<table>\n<thead><tr>");
    for h in &t.header {
        out.push_str("<th>");
        push_escaped(out, h, false);
        out.push_str("</th>");
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for r in &t.rows {
        match &r.anchor {
            Some(a) if used.insert(a.clone()) => {
                out.push_str("<tr id=\"");
                push_escaped(out, a, false);
                out.push_str("\">");
            }
            _ => out.push_str("<tr>"),
        }
        for c in &r.cells {
            out.push_str("<td>");
            inline(kind, c, out);
            out.push_str("</td>");
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");
}

fn inline(kind: Kind, inlines: &[Inline], out: &mut String) {
    for i in inlines {
        match i {
            Inline::Text(t) => push_escaped(out, t, true),
            Inline::Value(t) => {
                out.push_str("<span class=\"value\">");
                push_escaped(out, t, false);
                out.push_str("</span>");
            }
            Inline::Written(t) => {
                out.push_str("<span class=\"value written\">");
                push_escaped(out, t, true);
                out.push_str("</span>");
            }
            Inline::Placeholder(t) => {
                out.push_str("<mark class=\"placeholder\">");
                push_escaped(out, t, false);
                out.push_str("</mark>");
            }
            Inline::Ref(r) => {
                out.push_str("<a href=\"");
                if r.document != kind {
                    out.push_str(r.document.stem());
                    out.push_str(".html");
                }
                out.push('#');
                push_escaped(out, &r.anchor, false);
                out.push_str("\">");
                push_escaped(out, &r.text, false);
                out.push_str("</a>");
            }
            Inline::Emphasis(v) => {
                out.push_str("<em>");
                inline(kind, v, out);
                out.push_str("</em>");
            }
            Inline::Strong(v) => {
                out.push_str("<strong>");
                inline(kind, v, out);
                out.push_str("</strong>");
            }
            Inline::Code(t) => {
                out.push_str("<code>");
                push_escaped(out, t, false);
                out.push_str("</code>");
            }
        }
    }
}

/// HTML-escapes text for element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 8);
    push_escaped(&mut out, s, false);
    out
}

/// Appends `s` HTML-escaped; with `breaks`, every line break also gets a `<br>`. The characters
/// replaced are ASCII, so the runs between them are copied whole.
fn push_escaped(out: &mut String, s: &str, breaks: bool) {
    let mut start = 0;
    for (i, b) in s.bytes().enumerate() {
        let with = match b {
            b'&' => "&amp;",
            b'<' => "&lt;",
            b'>' => "&gt;",
            b'"' => "&quot;",
            b'\'' => "&#39;",
            b'\n' if breaks => "<br>\n",
            _ => continue,
        };
        out.push_str(&s[start..i]);
        out.push_str(with);
        start = i + 1;
    }
    out.push_str(&s[start..]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn css_strings_cannot_close_the_style() {
        assert_eq!(css_string("a\"b</style>"), "\"a\\\"b\\3C /style>\"");
        assert_eq!(escape("<b>&'\""), "&lt;b&gt;&amp;&#39;&quot;");
    }
}
