//! `cvgspec check FILE…`

use std::io::IsTerminal;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use super::{EXIT_FINDINGS, EXIT_USAGE};
use crate::check::simulate::{self, NotSimulated, Settings, SimulationResult};
use crate::check::{self, FileReport, Options};
use crate::diagnostic::Severity;
use crate::quantity::format_sig;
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
    /// Run the virtual test bench: simulate devices at fractions of each limit through the procedure
    /// that verifies it (testability/simulated-resolution).
    #[arg(long)]
    simulate: bool,
    /// Trials per simulated fraction (with --simulate).
    #[arg(long, default_value_t = simulate::DEFAULT_TRIALS, requires = "simulate",
          value_parser = clap::value_parser!(u32).range(1..=i64::from(simulate::MAX_TRIALS)))]
    trials: u32,
    /// Seed of the simulations (with --simulate).
    #[arg(long, default_value_t = simulate::DEFAULT_SEED, requires = "simulate")]
    seed: u64,
    #[command(flatten)]
    limits: super::LimitsArgs,
}

pub fn run(args: CheckArgs) -> ExitCode {
    let options = Options {
        release: args.release,
        limits: args.limits.limits(),
    };
    let settings = Settings {
        trials: args.trials,
        seed: args.seed,
    };
    let mut reports: Vec<FileReport> = Vec::new();
    let mut benches: Vec<Bench> = Vec::new();
    for path in &args.files {
        match std::fs::read(path) {
            Ok(bytes) if args.simulate => {
                let r = simulate::check(path, &bytes, options, settings);
                reports.push(r.report);
                benches.push(Bench {
                    results: r.simulation,
                    not_simulated: r.not_simulated,
                });
            }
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
        Format::Json if args.simulate => simulated_json(&reports, &benches),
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
            let mut s = String::new();
            for (i, r) in reports.iter().enumerate() {
                s.push_str(&report::human(r, color));
                if let Some(b) = benches.get(i) {
                    s.push_str(&table(&r.path, b, settings));
                }
            }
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

/// The bench results of one file.
struct Bench {
    results: Vec<SimulationResult>,
    not_simulated: Vec<NotSimulated>,
}

/// `{"files": [{"path", "diagnostics", "trace", "simulation"}]}`.
fn simulated_json(reports: &[FileReport], benches: &[Bench]) -> String {
    #[derive(serde::Serialize)]
    struct File<'a> {
        #[serde(flatten)]
        report: &'a FileReport,
        simulation: &'a [SimulationResult],
        not_simulated: &'a [NotSimulated],
    }
    #[derive(serde::Serialize)]
    struct Out<'a> {
        files: Vec<File<'a>>,
    }
    let files = reports
        .iter()
        .zip(benches)
        .map(|(report, b)| File {
            report,
            simulation: &b.results,
            not_simulated: &b.not_simulated,
        })
        .collect();
    let mut s = serde_json::to_string_pretty(&Out { files })
        .expect("reports serialize: plain strings, numbers and lists");
    s.push('\n');
    s
}

/// The human table of one file's bench.
fn table(path: &str, bench: &Bench, settings: Settings) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    if bench.results.is_empty() && bench.not_simulated.is_empty() {
        let _ = writeln!(
            s,
            "{path}: no requirement is verified by a simulated procedure\n"
        );
        return s;
    }
    let _ = writeln!(
        s,
        "{path}: simulated test bench, {} trials per fraction, seed {}",
        settings.trials, settings.seed
    );
    let head: Vec<String> = simulate::FRACTIONS
        .iter()
        .map(|f| format!("p({})", format_sig(*f, 3)))
        .collect();
    // The text columns as wide as their longest entry (at least as wide as their heading).
    let width = |least: usize, cell: fn(&SimulationResult) -> &str| {
        bench
            .results
            .iter()
            .map(|r| cell(r).chars().count())
            .fold(least, usize::max)
    };
    let (wc, wq, wp) = (
        width(10, |r| r.requirement),
        width(16, |r| r.symbol),
        width(9, |r| r.procedure),
    );
    let _ = writeln!(
        s,
        "  {:<wc$} {:<wq$} {:<wp$} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>7}",
        "clause", "quantity", "procedure", head[0], head[1], head[2], head[3], "±se", "r", "time"
    );
    for r in &bench.results {
        let p: Vec<String> = r
            .pass_probability
            .iter()
            .map(|p| format!("{p:.3}"))
            .collect();
        let se = r.std_error.iter().copied().fold(0.0, f64::max);
        let factor = r
            .resolution_factor
            .map_or_else(|| "> 2".to_owned(), |r| format!("{r:.2}"));
        let _ = writeln!(
            s,
            "  {:<wc$} {:<wq$} {:<wp$} {:>6} {:>6} {:>6} {:>6} {:>6.3} {:>6} {:>6.1}s",
            r.requirement, r.symbol, r.procedure, p[0], p[1], p[2], p[3], se, factor, r.seconds
        );
    }
    for n in &bench.not_simulated {
        let _ = writeln!(
            s,
            "  {:<10} not simulated ({}): {}",
            n.requirement, n.procedure, n.reason
        );
    }
    s.push('\n');
    s
}
