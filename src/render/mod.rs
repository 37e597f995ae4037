//! `cvgspec render`: the documents procurement receives, derived from a bound specification and its
//! Annex C trace: the filled Part I specification (clauses 3 to 8), the Part II test procedure
//! (clauses 9 to 12) and the compliance matrix of Annex C.
//!
//! Each document is a plain serde context (`specification`, `test_procedure`, `compliance`) rendered
//! by a minijinja template (`templates`) to Markdown, converted to one self-contained HTML page
//! (`html`); the matrix is also written as CSV (`csv`). Nothing here reads the clock or iterates a
//! hash map, so the same input gives the same bytes.

mod compliance;
mod csv;
mod html;
mod sections;
mod specification;
mod templates;
mod test_procedure;

use std::fmt;
use std::path::PathBuf;

use crate::spec::Spec;
use crate::trace::TraceEntry;

pub use sections::{Item, Section};
pub use templates::TEMPLATE_NAMES;

/// An output format of `render`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Format {
    /// Markdown (`.md`).
    Markdown,
    /// One self-contained HTML page (`.html`).
    Html,
    /// Comma-separated values (`.csv`), the compliance matrix only.
    Csv,
}

/// What to render and how.
#[derive(Clone, Debug)]
pub struct Options {
    /// The formats to write.
    pub formats: Vec<Format>,
    /// Show empty blanks as visible placeholders instead of refusing them (the caller refuses).
    pub draft: bool,
    /// A folder whose files replace the embedded templates of the same name.
    pub templates: Option<PathBuf>,
}

/// One rendered file: its name in the output folder and its bytes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RenderedFile {
    /// "specification.md", "compliance-matrix.csv" …
    pub name: String,
    /// The content.
    pub bytes: Vec<u8>,
}

/// The files of one run and the number of placeholders shown for empty blanks (per document).
#[derive(Clone, Debug)]
pub struct Rendered {
    /// In a fixed order: specification, test procedure, compliance matrix; md, html, csv.
    pub files: Vec<RenderedFile>,
    /// Empty blanks shown as placeholders in the specification and the test procedure.
    pub placeholders: usize,
}

/// Why rendering failed.
#[derive(Debug)]
pub enum RenderError {
    /// A template of the `--templates` folder could not be read.
    TemplateFile {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A template does not compile or names a value the context does not have.
    Template {
        /// The template's name.
        name: String,
        /// minijinja's error (with its line).
        source: minijinja::Error,
    },
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::TemplateFile { path, source } => {
                write!(f, "cannot read template {}: {source}", path.display())
            }
            RenderError::Template { name, source } => {
                write!(f, "template {name}: {source:#}")
            }
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RenderError::TemplateFile { source, .. } => Some(source),
            RenderError::Template { source, .. } => Some(source),
        }
    }
}

/// Renders the documents of a bound specification in the requested formats.
pub fn render(
    spec: &Spec,
    trace: &[TraceEntry],
    options: &Options,
) -> Result<Rendered, RenderError> {
    let env = templates::environment(options.templates.as_deref())?;
    let mut counter = sections::Placeholders::default();
    let doc = sections::document_info(spec);
    let stated = sections::Stated::new(spec);
    let tests = specification::included_tests(spec, trace);
    let spec_ctx = specification::context(&stated, tests.clone(), &doc, &mut counter);
    let proc_ctx = test_procedure::context(&stated, trace, tests, &doc, &mut counter);
    let matrix = compliance::context(spec, trace, &doc);
    let mut files = Vec::new();
    let documents: [(&str, String); 3] = [
        (
            "specification",
            templates::render(&env, "specification.md.j2", &spec_ctx)?,
        ),
        (
            "test-procedure",
            templates::render(&env, "test-procedure.md.j2", &proc_ctx)?,
        ),
        (
            "compliance-matrix",
            templates::render(&env, "compliance-matrix.md.j2", &matrix)?,
        ),
    ];
    for (stem, markdown) in &documents {
        if options.formats.contains(&Format::Markdown) {
            files.push(RenderedFile {
                name: format!("{stem}.md"),
                bytes: markdown.clone().into_bytes(),
            });
        }
        if options.formats.contains(&Format::Html) {
            let page = html::page(&env, markdown, &doc)?;
            files.push(RenderedFile {
                name: format!("{stem}.html"),
                bytes: page.into_bytes(),
            });
        }
        if *stem == "compliance-matrix" && options.formats.contains(&Format::Csv) {
            files.push(RenderedFile {
                name: format!("{stem}.csv"),
                bytes: csv::matrix(&matrix.rows).into_bytes(),
            });
        }
    }
    Ok(Rendered {
        files,
        placeholders: counter.count(),
    })
}
