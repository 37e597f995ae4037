//! The minijinja environment: the templates embedded at build time, each replaceable by a file of
//! the same name in a `--templates` folder; strict undefined, so a template naming a value the
//! context lacks is an error.
//!
//! Markdown templates escape every printed value for Markdown (the writer's text can neither form
//! markup nor raw HTML); the HTML template escapes for HTML.

use std::path::Path;

use minijinja::value::Serde;
use minijinja::{AutoEscape, Environment, Error, Output, State, UndefinedBehavior, Value};
use serde::Serialize;

use super::RenderError;

/// The embedded templates, by name.
const EMBEDDED: [(&str, &str); 6] = [
    (
        "specification.md.j2",
        include_str!("../../templates/specification.md.j2"),
    ),
    (
        "test-procedure.md.j2",
        include_str!("../../templates/test-procedure.md.j2"),
    ),
    (
        "compliance-matrix.md.j2",
        include_str!("../../templates/compliance-matrix.md.j2"),
    ),
    (
        "section.md.j2",
        include_str!("../../templates/section.md.j2"),
    ),
    (
        "document.html.j2",
        include_str!("../../templates/document.html.j2"),
    ),
    ("style.css", include_str!("../../templates/style.css")),
];

/// The names a `--templates` folder may override.
pub const TEMPLATE_NAMES: [&str; 6] = [
    EMBEDDED[0].0,
    EMBEDDED[1].0,
    EMBEDDED[2].0,
    EMBEDDED[3].0,
    EMBEDDED[4].0,
    EMBEDDED[5].0,
];

/// The name of the Markdown auto-escape format.
const MARKDOWN: &str = "markdown";

/// The environment with the embedded templates, overridden by the files of `dir`.
pub fn environment(dir: Option<&Path>) -> Result<Environment<'static>, RenderError> {
    let mut env = Environment::new();
    env.set_undefined_behavior(UndefinedBehavior::Strict);
    env.set_syntax(
        minijinja::syntax::SyntaxConfig::builder()
            .trim_blocks(true)
            .lstrip_blocks(true)
            .keep_trailing_newline(true)
            .build()
            .map_err(|source| RenderError::Template {
                name: String::new(),
                source,
            })?,
    );
    env.set_auto_escape_callback(|name| {
        if name.ends_with(".md.j2") {
            AutoEscape::Custom(MARKDOWN.into())
        } else {
            minijinja::default_auto_escape_callback(name)
        }
    });
    env.set_formatter(format_value);
    for (name, embedded) in EMBEDDED {
        let source = match dir.map(|d| d.join(name)).filter(|p| p.is_file()) {
            Some(path) => std::fs::read_to_string(&path)
                .map_err(|source| RenderError::TemplateFile { path, source })?,
            None => embedded.to_owned(),
        };
        env.add_template_owned(name, source)
            .map_err(|source| RenderError::Template {
                name: name.to_owned(),
                source,
            })?;
    }
    Ok(env)
}

/// Renders a template with a serde context.
pub fn render<C: Serialize>(
    env: &Environment<'_>,
    name: &str,
    ctx: &C,
) -> Result<String, RenderError> {
    let err = |source| RenderError::Template {
        name: name.to_owned(),
        source,
    };
    env.get_template(name)
        .map_err(err)?
        .render(Value::from(Serde(ctx)))
        .map_err(err)
}

/// The source of a template as loaded (the CSS is inlined into each page).
pub fn source(env: &Environment<'_>, name: &str) -> Result<String, RenderError> {
    env.get_template(name)
        .map(|t| t.source().to_owned())
        .map_err(|source| RenderError::Template {
            name: name.to_owned(),
            source,
        })
}

fn format_value(out: &mut Output, state: &mut State, value: &Value) -> Result<(), Error> {
    if matches!(state.auto_escape(), AutoEscape::Custom(n) if n == MARKDOWN) && !value.is_safe() {
        let text = value.to_string();
        return write!(out, "{}", escape_markdown(&text)).map_err(Error::from);
    }
    minijinja::escape_formatter(out, state, value)
}

/// Escapes text for Markdown: every character that could start emphasis, a link, code, a table
/// cell, an entity or raw HTML gets a backslash (CommonMark 2.4); line breaks become spaces so a
/// value stays inside its list item or table cell.
pub fn escape_markdown(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '|' | '#' | '~' | '&' | '!' | '{'
            | '}' => {
                out.push('\\');
                out.push(ch);
            }
            '\n' | '\r' => out.push(' '),
            _ => out.push(ch),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_escape_neutralizes_markup() {
        assert_eq!(
            escape_markdown("<script>a*b</script>"),
            "\\<script\\>a\\*b\\</script\\>"
        );
        assert_eq!(escape_markdown("0.30 deg/s"), "0.30 deg/s");
        assert_eq!(escape_markdown("a\nb"), "a b");
    }

    #[test]
    fn a_missing_value_is_an_error() {
        let env = environment(None).unwrap_or_else(|e| panic!("{e}"));
        let e = env.render_str("{{ nothing }}", ()).unwrap_err();
        assert_eq!(e.kind(), minijinja::ErrorKind::UndefinedError);
    }
}
