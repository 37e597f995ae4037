//! The command line: the only place that prints or chooses an exit code.
//!
//! Exit codes: 0 success, 1 findings (errors in a specification or in data), 2 the command could not run
//! (unreadable file, bad arguments).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod analyze;
mod eval;
mod simulate;

/// Write, check and test Coriolis vibratory gyro specifications (IEEE Std 1431-2004).
#[derive(Debug, Parser)]
#[command(name = "cvgspec", version, about, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Reduce gyro test data (12.9.4, 12.11.4, 12.12.4).
    Analyze(analyze::AnalyzeArgs),
    /// Simulate a gyro record: the 8.3 model equation in a Part II test scene.
    Simulate(Box<simulate::SimulateArgs>),
    /// Evaluate the 8.3 model equation: output, each term, and the worst case over ranges.
    Eval(Box<eval::EvalArgs>),
}

/// Exit code for findings in the input (a specification error, bad data).
pub const EXIT_FINDINGS: u8 = 1;
/// Exit code for a command that could not run (unreadable path, bad arguments, unwritable output).
pub const EXIT_USAGE: u8 = 2;

/// Parses the arguments, runs the command and returns its exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { EXIT_USAGE } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Analyze(args) => analyze::run(args),
        Command::Simulate(args) => simulate::run(*args),
        Command::Eval(args) => eval::run(*args),
    }
}
