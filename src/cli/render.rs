//! `cvgspec render SPEC… --out DIR`

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, ValueEnum};
use rayon::prelude::*;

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
    /// The specification (YAML); with several, each one's documents go to DIR/<file stem>/.
    #[arg(required = true, num_args = 1..)]
    specs: Vec<String>,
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

/// Why one specification was not rendered: its exit code and what to print.
struct Failure {
    code: u8,
    message: String,
}

/// One specification rendered in memory.
struct Rendered {
    files: Vec<(PathBuf, Vec<u8>)>,
    placeholders: usize,
}

/// Renders every specification (in parallel: each is independent) and writes all their files as one
/// atomic set, only when every one of them rendered; otherwise nothing is written.
pub fn run(args: RenderArgs) -> ExitCode {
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
        templates: args.templates.clone(),
    };
    let dirs = match out_dirs(&args.specs, &args.out) {
        Ok(d) => d,
        Err(m) => {
            eprintln!("error: {m}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let results: Vec<Result<Rendered, Failure>> = args
        .specs
        .par_iter()
        .zip(&dirs)
        .map(|(path, dir)| render_one(path, dir, &options))
        .collect();
    let mut code = 0;
    for r in &results {
        if let Err(f) = r {
            eprint!("{}", f.message);
            code = code.max(f.code);
        }
    }
    if code != 0 {
        if args.specs.len() > 1 {
            eprintln!("error: nothing was rendered because a specification above failed");
        }
        return ExitCode::from(code);
    }
    let rendered: Vec<Rendered> = results.into_iter().flatten().collect();
    for dir in dirs.iter().collect::<BTreeSet<_>>() {
        if let Err(e) = std::fs::create_dir_all(dir) {
            eprintln!("error: cannot create {}: {e}", dir.display());
            return ExitCode::from(EXIT_USAGE);
        }
    }
    let files: Vec<(PathBuf, Vec<u8>)> = rendered
        .iter()
        .flat_map(|r| r.files.iter().cloned())
        .collect();
    if let Err(e) = output::write_all_atomic(&files) {
        eprintln!(
            "error: cannot write into {}: {e}; no file was replaced",
            args.out.display()
        );
        return ExitCode::from(EXIT_USAGE);
    }
    for (path, r) in args.specs.iter().zip(&rendered) {
        if args.draft {
            let of = if args.specs.len() > 1 {
                format!("{path}: ")
            } else {
                String::new()
            };
            eprintln!(
                "draft: {of}{} empty blank(s) shown as placeholders",
                r.placeholders
            );
        }
        for (file, _) in &r.files {
            eprintln!("wrote {}", file.display());
        }
    }
    ExitCode::SUCCESS
}

/// The output folder of each specification: DIR itself for one, DIR/<file stem> for several (two
/// specifications with the same stem are refused, so none overwrites another).
fn out_dirs(specs: &[String], out: &Path) -> Result<Vec<PathBuf>, String> {
    if specs.len() == 1 {
        return Ok(vec![out.to_path_buf()]);
    }
    let mut seen = BTreeSet::new();
    specs
        .iter()
        .map(|s| {
            let stem = Path::new(s)
                .file_stem()
                .map(|t| t.to_string_lossy().into_owned())
                .ok_or_else(|| format!("{s} has no file name"))?;
            if !seen.insert(stem.clone()) {
                return Err(format!(
                    "two specifications share the file name `{stem}`: their documents would go to the same folder {}",
                    out.join(&stem).display()
                ));
            }
            Ok(out.join(stem))
        })
        .collect()
}

/// Loads, traces and renders one specification into memory.
fn render_one(path: &str, dir: &Path, options: &Options) -> Result<Rendered, Failure> {
    let bytes = std::fs::read(path).map_err(|e| Failure {
        code: EXIT_USAGE,
        message: format!("error: cannot read {path}: {e}\n"),
    })?;
    let loaded = spec::load(path, &bytes, spec::Limits::default());
    let mut diagnostics = loaded.diagnostics;
    let mut entries = Vec::new();
    if let Some(s) = &loaded.spec {
        let (t, d) = trace::trace(s);
        entries = t;
        diagnostics.extend(d);
        if !options.draft {
            diagnostics.extend(rules::empty_blanks(s));
        }
    }
    diagnostic::sort(&mut diagnostics);
    let report = FileReport {
        path: path.to_owned(),
        diagnostics,
        trace: entries,
        source: loaded.source,
    };
    let spec = match loaded.spec {
        Some(s) if report.worst() != Some(Severity::Error) => s,
        _ => {
            return Err(Failure {
                code: EXIT_FINDINGS,
                message: format!(
                    "{}error: {path} has errors; nothing was rendered (with --draft, empty blanks are shown as placeholders)\n",
                    report::human(&report, false)
                ),
            });
        }
    };
    let rendered = render::render(&spec, &report.trace, options).map_err(|e| Failure {
        code: EXIT_USAGE,
        message: format!("error: {e}\n"),
    })?;
    Ok(Rendered {
        files: rendered
            .files
            .into_iter()
            .map(|f| (dir.join(f.name), f.bytes))
            .collect(),
        placeholders: rendered.placeholders,
    })
}
