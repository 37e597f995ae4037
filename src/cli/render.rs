//! `cvgspec render SPEC --out DIR`

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::check::{FileReport, rules};
use crate::diagnostic::{self, Severity};
use crate::render::{self, Format, Options};
use crate::{output, report, spec, trace};

/// A format to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// Markdown.
    Md,
    /// Self-contained HTML.
    Html,
    /// CSV (the compliance matrix).
    Csv,
}

/// Write the filled specification, the test procedure and the compliance matrix.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The specification (YAML).
    spec: String,
    /// The folder to write into (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Formats to write, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "md,html,csv")]
    format: Vec<FormatArg>,
    /// Show empty blanks as placeholders instead of refusing them.
    #[arg(long)]
    draft: bool,
    /// A folder of templates that replace the embedded ones of the same name.
    #[arg(long)]
    templates: Option<PathBuf>,
}

pub fn run(args: RenderArgs) -> ExitCode {
    let bytes = match std::fs::read(&args.spec) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: cannot read {}: {e}", args.spec);
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let loaded = spec::load(&args.spec, &bytes, spec::Limits::default());
    let mut diagnostics = loaded.diagnostics;
    let mut entries = Vec::new();
    if let Some(s) = &loaded.spec {
        let (t, d) = trace::trace(s);
        entries = t;
        diagnostics.extend(d);
        if !args.draft {
            diagnostics.extend(rules::empty_blanks(s));
        }
    }
    diagnostic::sort(&mut diagnostics);
    let report = FileReport {
        path: args.spec.clone(),
        diagnostics,
        trace: entries,
        source: loaded.source,
    };
    let spec = match loaded.spec {
        Some(s) if report.worst() != Some(Severity::Error) => s,
        _ => {
            eprint!("{}", report::human(&report, false));
            eprintln!(
                "error: {} has errors; nothing was rendered (with --draft, empty blanks are shown as placeholders)",
                args.spec
            );
            return ExitCode::from(EXIT_FINDINGS);
        }
    };
    let mut formats: Vec<Format> = args
        .format
        .iter()
        .map(|f| match f {
            FormatArg::Md => Format::Markdown,
            FormatArg::Html => Format::Html,
            FormatArg::Csv => Format::Csv,
        })
        .collect();
    formats.sort();
    formats.dedup();
    let options = Options {
        formats,
        draft: args.draft,
        templates: args.templates,
    };
    let rendered = match render::render(&spec, &report.trace, &options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("error: cannot create {}: {e}", args.out.display());
        return ExitCode::from(EXIT_USAGE);
    }
    let files: Vec<(PathBuf, Vec<u8>)> = rendered
        .files
        .into_iter()
        .map(|f| (args.out.join(f.name), f.bytes))
        .collect();
    if let Err(e) = output::write_all_atomic(&files) {
        eprintln!(
            "error: cannot write into {}: {e}; no file was replaced",
            args.out.display()
        );
        return ExitCode::from(EXIT_USAGE);
    }
    if args.draft {
        eprintln!(
            "draft: {} empty blank(s) shown as placeholders",
            rendered.placeholders
        );
    }
    for (path, _) in &files {
        eprintln!("wrote {}", path.display());
    }
    ExitCode::SUCCESS
}
