//! Markdown to one self-contained HTML page: pulldown-cmark (tables on), an id on every heading, a
//! table of contents of the main clauses and their subclauses, inline CSS for screen and print.
//!
//! Raw HTML in the Markdown is shown as text: the templates write none, and the writer's text is
//! escaped before it reaches the Markdown, so any that appears is printed, never passed through.

use std::collections::BTreeMap;

use minijinja::value::Serde;
use minijinja::{Environment, Value, context};
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd, html};
use serde::Serialize;

use super::RenderError;
use super::sections::DocumentInfo;
use super::templates;

/// An entry of the table of contents.
#[derive(Debug, Serialize)]
struct TocEntry {
    id: String,
    text: String,
    level: usize,
}

/// The page for one document's Markdown.
pub fn page(
    env: &Environment<'_>,
    markdown: &str,
    doc: &DocumentInfo,
) -> Result<String, RenderError> {
    let (body, title, toc) = body(markdown);
    let css = templates::source(env, "style.css")?;
    let ctx = context! {
        doc => Value::from(Serde(doc)),
        title => title,
        toc => Value::from(Serde(&toc)),
        body => Value::from_safe_string(body),
        css => Value::from_safe_string(css),
    };
    templates::render(env, "document.html.j2", &ctx)
}

/// The HTML body, the text of the h1 and the table of contents (h2 and h3).
fn body(markdown: &str) -> (String, String, Vec<TocEntry>) {
    let mut events: Vec<Event> = Parser::new_ext(markdown, Options::ENABLE_TABLES)
        .map(|e| match e {
            Event::Html(t) | Event::InlineHtml(t) => Event::Text(t),
            e => e,
        })
        .collect();
    let mut used: BTreeMap<String, usize> = BTreeMap::new();
    let mut toc = Vec::new();
    let mut title = String::new();
    let mut i = 0;
    while i < events.len() {
        if let Event::Start(Tag::Heading { level, .. }) = &events[i] {
            let level = *level;
            let mut text = String::new();
            let mut j = i + 1;
            while j < events.len() && !matches!(events[j], Event::End(TagEnd::Heading(_))) {
                if let Event::Text(t) | Event::Code(t) = &events[j] {
                    text.push_str(t);
                }
                j += 1;
            }
            let id = unique_id(&slug(&text), &mut used);
            if level == HeadingLevel::H1 && title.is_empty() {
                title = text.clone();
            }
            if matches!(level, HeadingLevel::H2 | HeadingLevel::H3) {
                toc.push(TocEntry {
                    id: id.clone(),
                    text: text.clone(),
                    level: level as usize,
                });
            }
            events[i] = Event::Start(Tag::Heading {
                level,
                id: Some(CowStr::from(id)),
                classes: Vec::new(),
                attrs: Vec::new(),
            });
            i = j;
        }
        i += 1;
    }
    let mut out = String::new();
    html::push_html(&mut out, events.into_iter());
    (out, title, toc)
}

/// An id from a heading: its clause number when it starts with one ("5.3.1 Input rate limits" →
/// "clause-5-3-1"), else its words.
fn slug(text: &str) -> String {
    let first = text.split_whitespace().next().unwrap_or("");
    if first.starts_with(|c: char| c.is_ascii_digit())
        && first.chars().all(|c| c.is_ascii_digit() || c == '.')
    {
        return format!("clause-{}", first.trim_end_matches('.').replace('.', "-"));
    }
    let words: String = text
        .chars()
        .map(|c| {
            if c.is_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    let s: Vec<&str> = words.split('-').filter(|w| !w.is_empty()).collect();
    if s.is_empty() {
        "section".to_owned()
    } else {
        s.join("-")
    }
}

fn unique_id(base: &str, used: &mut BTreeMap<String, usize>) -> String {
    let n = used.entry(base.to_owned()).or_insert(0);
    *n += 1;
    if *n == 1 {
        base.to_owned()
    } else {
        format!("{base}-{n}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_get_unique_ids_and_raw_html_is_text() {
        let (html, title, toc) = body("# T\n\n## 5.3 A\n\n## 5.3 A\n\n<b>x</b>\n");
        assert_eq!(title, "T");
        assert_eq!(toc[0].id, "clause-5-3");
        assert_eq!(toc[1].id, "clause-5-3-2");
        assert!(html.contains("&lt;b&gt;x&lt;/b&gt;"), "{html}");
    }
}
