//! `cvgspec render SPEC… --out DIR`

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, ValueEnum};
use rayon::prelude::*;

use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::check;
use crate::render::{self, Format, Options};
use crate::{output, report};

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
    /// A draft: show empty blanks as placeholders and render despite the consistency and
    /// testability errors of `check --release` (without it, any error of that check refuses).
    #[arg(long)]
    draft: bool,
    /// A folder of templates that replace the embedded ones of the same name.
    #[arg(long)]
    templates: Option<PathBuf>,
    #[command(flatten)]
    limits: super::LimitsArgs,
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
    /// A draft's errors: how many, and the report that lists them.
    carried: Option<(usize, String)>,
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
        .map(|(path, dir)| render_one(path, dir, &options, args.limits))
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
            if let Some((n, text)) = &r.carried {
                eprint!("{text}");
                eprintln!(
                    "draft: {of}rendered with {n} consistency or testability error(s) that `check --release` rejects"
                );
            }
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

/// Checks one specification as `check --release` does (the same library check, loaded once) and
/// renders it into memory, unless the check found an error that stops it (`check::stops_render`).
fn render_one(
    path: &str,
    dir: &Path,
    options: &Options,
    limits: super::LimitsArgs,
) -> Result<Rendered, Failure> {
    let bytes = std::fs::read(path).map_err(|e| Failure {
        code: EXIT_USAGE,
        message: format!("error: cannot read {path}: {e}\n"),
    })?;
    let check_options = check::Options {
        release: !options.draft,
        limits: limits.limits(),
    };
    let (report, spec) = check::check_spec(path, &bytes, check_options);
    let stops = report
        .diagnostics
        .iter()
        .filter(|d| check::stops_render(d, options.draft))
        .count();
    let spec = match spec {
        Some(s) if stops == 0 => s,
        _ => {
            let why = if options.draft {
                "(a draft may carry empty blanks and consistency or testability errors, not these)"
            } else {
                "(`check --release` rejects it; --draft renders a draft)"
            };
            return Err(Failure {
                code: EXIT_FINDINGS,
                message: format!(
                    "{}error: {path} has errors; nothing was rendered {why}\n",
                    report::human(&report, false)
                ),
            });
        }
    };
    // Only a draft gets here with errors: they are listed once the files are written.
    let carried = report
        .diagnostics
        .iter()
        .filter(|d| d.severity == crate::diagnostic::Severity::Error)
        .count();
    let carried = (carried > 0).then(|| (carried, report::human(&report, false)));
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
        carried,
    })
}
