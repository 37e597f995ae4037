//! `cvgspec check FILE…`

use std::io::IsTerminal;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::check::{self, FileReport, Options};
use crate::diagnostic::Severity;
use crate::report;

/// Output format of `check`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Format {
    /// Annotated source snippets.
    Human,
    /// One JSON object: {"files": [{"path", "diagnostics", "trace"}]}.
    Json,
    /// SARIF 2.1.0, for code-scanning annotations on pull requests.
    Sarif,
    /// JUnit XML: one testsuite per file, one testcase per requirement.
    Junit,
}

/// When to color human output.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Color {
    /// When printing to a terminal and NO_COLOR is not set.
    Auto,
    /// Always.
    Always,
    /// Never.
    Never,
}

/// What may fail a run besides errors.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Deny {
    /// Warnings fail the run too.
    Warnings,
}

/// Validate specifications: YAML, blanks and units, Annex C traceability.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Specification files (YAML).
    #[arg(required = true)]
    files: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "human")]
    format: Format,
    /// Treat every empty blank of an included, applicable clause as an error.
    #[arg(long)]
    release: bool,
    /// Make warnings fail the run (exit 1).
    #[arg(long, value_enum)]
    deny: Option<Deny>,
    /// Color of human output.
    #[arg(long, value_enum, default_value = "auto")]
    color: Color,
    /// Print only findings, no summary line.
    #[arg(long, short)]
    quiet: bool,
}

pub fn run(args: CheckArgs) -> ExitCode {
    let options = Options {
        release: args.release,
        ..Options::default()
    };
    let mut reports: Vec<FileReport> = Vec::new();
    for path in &args.files {
        match std::fs::read(path) {
            Ok(bytes) => reports.push(check::check(path, &bytes, options)),
            Err(e) => {
                eprintln!("error: cannot read {path}: {e}");
                return ExitCode::from(EXIT_USAGE);
            }
        }
    }
    let fail_at = match args.deny {
        Some(Deny::Warnings) => Severity::Warning,
        None => Severity::Error,
    };
    let text = match args.format {
        Format::Json => report::json(&reports),
        Format::Sarif => report::sarif(&reports),
        Format::Junit => report::junit(&reports, fail_at),
        Format::Human => {
            let color = match args.color {
                Color::Always => true,
                Color::Never => false,
                Color::Auto => {
                    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
                        && std::io::stdout().is_terminal()
                }
            };
            let mut s: String = reports.iter().map(|r| report::human(r, color)).collect();
            if !args.quiet {
                s.push_str(&report::summary(&reports));
                s.push('\n');
            }
            s
        }
    };
    if super::write_stdout(&text).is_err() {
        return ExitCode::from(EXIT_USAGE);
    }
    if reports
        .iter()
        .any(|r| r.worst().is_some_and(|w| w >= fail_at))
    {
        ExitCode::from(EXIT_FINDINGS)
    } else {
        ExitCode::SUCCESS
    }
}
