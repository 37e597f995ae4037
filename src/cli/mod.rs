//! The command line: the only place that prints or chooses an exit code.
//!
//! Exit codes: 0 success, 1 findings (errors in a specification or in data), 2 the command could not run
//! (unreadable file, bad arguments, unwritable output).

mod analyze;
mod catalog;
mod check;
mod eval;
mod new;
mod output_stage;
mod render;
mod schema;
mod simulate;
mod simulate_resonator;

use std::io::Write;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

/// Write, check and test Coriolis vibratory gyro specifications (IEEE Std 1431-2004).
#[derive(Debug, Parser)]
#[command(name = "cvgspec", version, about, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate specifications: YAML, blanks and units, Annex C traceability.
    Check(Box<check::CheckArgs>),
    /// Write a fill-in specification with every clause and blank.
    New(Box<new::NewArgs>),
    /// Print the JSON Schema of a specification, for editors.
    Schema(schema::SchemaArgs),
    /// Print the catalog of IEEE 1431-2004: clauses, blanks, Annex C, notes.
    Catalog(catalog::CatalogArgs),
    /// Simulate a gyro record: the 8.3 model equation in a Part II test scene.
    Simulate(Box<simulate::SimulateArgs>),
    /// Evaluate the 8.3 model equation: output, each term, and the worst case over ranges.
    Eval(Box<eval::EvalArgs>),
    /// Reduce gyro test data as the Part II results subclauses prescribe (12.9.4, 12.11.4, 12.12.4).
    Analyze(Box<analyze::AnalyzeArgs>),
    /// Write the filled specification, the test procedure and the compliance matrix.
    Render(Box<render::RenderArgs>),
}

/// `--max-bytes`, on every command that reads a specification.
#[derive(Clone, Copy, Debug, Args)]
pub struct LimitsArgs {
    /// Accept specification files up to N bytes (the node budget grows in proportion); for generated
    /// specifications larger than the default 4 MiB.
    #[arg(long, value_name = "N", default_value_t = crate::spec::Limits::default().max_bytes)]
    max_bytes: usize,
}

impl LimitsArgs {
    /// The loader's budgets for these options.
    pub fn limits(self) -> crate::spec::Limits {
        crate::spec::Limits::with_max_bytes(self.max_bytes)
    }
}

/// Exit code for findings in the input (a specification error, bad data).
pub const EXIT_FINDINGS: u8 = 1;
/// Exit code for a command that could not run (unreadable path, bad arguments, unwritable output).
pub const EXIT_USAGE: u8 = 2;

/// Parses the arguments, runs the command and returns its exit code.
pub fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        eprintln!(
            "internal error: cvgspec {} failed ({info}).\nThis is a bug in cvgspec, not in your input: please file a report with the command and the input file.",
            env!("CARGO_PKG_VERSION")
        );
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { EXIT_USAGE } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Check(args) => check::run(*args),
        Command::New(args) => new::run(*args),
        Command::Schema(args) => schema::run(args),
        Command::Catalog(args) => catalog::run(&args),
        Command::Simulate(args) => simulate::run(*args),
        Command::Eval(args) => eval::run(*args),
        Command::Analyze(args) => analyze::run(*args),
        Command::Render(args) => render::run(*args),
    }
}

/// Writes to standard output. A closed pipe (`cvgspec … | head`) is not an error; any other write
/// failure is.
pub(crate) fn write_stdout(text: &str) -> Result<(), ()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => {
            eprintln!("error: cannot write to standard output: {e}");
            Err(())
        }
    }
}
