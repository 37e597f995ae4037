//! The minijinja environment of the HTML page shell: the templates embedded at build time, each
//! replaceable by a file of the same name in a `--templates` folder; strict undefined, so a
//! template naming a value the context lacks is an error. The shell receives the page's parts
//! already printed and escaped by `html`; any other value it prints is HTML-escaped.

use std::path::Path;

use minijinja::{Environment, UndefinedBehavior, Value};

use super::RenderError;

/// The embedded templates, by name.
const EMBEDDED: [(&str, &str); 2] = [
    (
        "document.html.j2",
        include_str!("../../templates/document.html.j2"),
    ),
    ("style.css", include_str!("../../templates/style.css")),
];

/// The names a `--templates` folder may override.
pub const TEMPLATE_NAMES: [&str; 2] = [EMBEDDED[0].0, EMBEDDED[1].0];

/// The environment with the embedded templates, overridden by the files of `dir`.
pub fn environment(dir: Option<&Path>) -> Result<Environment<'static>, RenderError> {
    let mut env = Environment::new();
    env.set_undefined_behavior(UndefinedBehavior::Strict);
    env.set_syntax(
        minijinja::syntax::SyntaxConfig::builder()
            .keep_trailing_newline(true)
            .build()
            .map_err(|source| RenderError::Template {
                name: String::new(),
                source,
            })?,
    );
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

/// Renders a template with its context (safe strings stay unescaped).
pub fn render(env: &Environment<'_>, name: &str, ctx: Value) -> Result<String, RenderError> {
    let err = |source| RenderError::Template {
        name: name.to_owned(),
        source,
    };
    env.get_template(name)
        .map_err(err)?
        .render(ctx)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_value_is_an_error() {
        let env = environment(None).unwrap_or_else(|e| panic!("{e}"));
        let e = env.render_str("{{ nothing }}", ()).unwrap_err();
        assert_eq!(e.kind(), minijinja::ErrorKind::UndefinedError);
    }
}
