//! `cvgspec render`: the documents procurement receives, derived from a bound specification and its
//! Annex C trace: the filled Part I specification (clauses 3 to 8), the Part II test procedure
//! (clauses 9 to 12) and the compliance matrix of Annex C.
//!
//! Each document is built once as a format-neutral tree (`model`) by its builder
//! (`specification`, `test_procedure`, `compliance`, on the shared clause tree of `sections`, the
//! filled references of `references`, the typeset values of `typeset`, the writer's text of
//! `writer_text`, the 8.3 equations of `equation` and the document control of `control`); the
//! printers (`markdown`, `html`, `csv`) lay that tree out and add no content of their own. Nothing
//! here reads the clock or iterates a hash map, so the same input gives the same bytes.

mod compliance;
mod control;
mod csv;
mod equation;
mod html;
mod limits;
mod links;
mod markdown;
pub mod model;
mod references;
mod sections;
mod specification;
mod steps;
mod templates;
mod test_procedure;
mod typeset;
mod writer_text;

use std::fmt;
use std::path::PathBuf;

use crate::spec::Spec;
use crate::trace::TraceEntry;

pub use compliance::{MatrixRow, MatrixStatus};
pub use templates::TEMPLATE_NAMES;
pub use writer_text::plain as plain_text;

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

/// The three documents of a bound specification as trees, and the matrix rows.
pub struct Documents {
    /// The specification, the test procedure and the compliance matrix, in that order.
    pub documents: [model::Document; 3],
    /// The rows of the compliance matrix (also printed as CSV).
    pub matrix: Vec<MatrixRow>,
    /// Empty blanks shown as placeholders.
    pub placeholders: usize,
}

/// Builds the documents of a bound specification.
pub fn documents(spec: &Spec, trace: &[TraceEntry], draft: bool) -> Documents {
    let stated = sections::Stated::new(spec);
    let tests = specification::included_tests(spec, trace);
    let matrix = compliance::rows(&stated, trace);
    let mut documents = [
        specification::document(&stated, &tests, draft),
        test_procedure::document(&stated, &tests, draft),
        compliance::document(&stated, &matrix, draft),
    ];
    links::link(&mut documents);
    Documents {
        documents,
        matrix,
        placeholders: stated.placeholders(),
    }
}

/// Renders the documents of a bound specification in the requested formats.
pub fn render(
    spec: &Spec,
    trace: &[TraceEntry],
    options: &Options,
) -> Result<Rendered, RenderError> {
    let env = templates::environment(options.templates.as_deref())?;
    let built = documents(spec, trace, options.draft);
    let mut files = Vec::new();
    for doc in &built.documents {
        let stem = doc.kind.stem();
        if options.formats.contains(&Format::Markdown) {
            files.push(RenderedFile {
                name: format!("{stem}.md"),
                bytes: markdown::print(doc).into_bytes(),
            });
        }
        if options.formats.contains(&Format::Html) {
            files.push(RenderedFile {
                name: format!("{stem}.html"),
                bytes: html::page(&env, doc)?.into_bytes(),
            });
        }
        if doc.kind == model::Kind::ComplianceMatrix && options.formats.contains(&Format::Csv) {
            files.push(RenderedFile {
                name: format!("{stem}.csv"),
                bytes: csv::matrix(&built.matrix).into_bytes(),
            });
        }
    }
    Ok(Rendered {
        files,
        placeholders: built.placeholders,
    })
}
