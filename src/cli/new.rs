//! `cvgspec new`

use std::process::ExitCode;

use clap::{Args, ValueEnum};

use super::EXIT_USAGE;
use crate::template::{self, Choices};

/// Operating mode of the gyro (5.1, 1.3).
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Mode {
    OpenLoop,
    ForceRebalance,
    WholeAngle,
}

/// Output type of the gyro (8.3).
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum OutputType {
    Analog,
    Digital,
    Frequency,
    Ratiometric,
    IncrementalAngle,
}

/// Write a fill-in specification: every clause present, every blank empty and commented.
#[derive(Debug, Args)]
pub struct NewArgs {
    /// Operating mode.
    #[arg(long, value_enum)]
    mode: Option<Mode>,
    /// Output type.
    #[arg(long = "output-type", value_enum)]
    output_type: Option<OutputType>,
    /// Write to this file instead of standard output (refuses to overwrite an existing file).
    #[arg(short, long)]
    output: Option<String>,
    /// The schema path named in the editor comment.
    #[arg(long, default_value = "cvgspec.schema.json")]
    schema_path: String,
}

fn name<T: ValueEnum>(v: T) -> String {
    v.to_possible_value()
        .map(|p| p.get_name().to_owned())
        .unwrap_or_default()
}

pub fn run(args: NewArgs) -> ExitCode {
    let choices = Choices {
        mode: args.mode.map(name),
        output: args.output_type.map(name),
        schema_path: args.schema_path,
    };
    let text = template::render(&choices, &|_, _| None);
    match args.output {
        None => match super::write_stdout(&text) {
            Ok(()) => ExitCode::SUCCESS,
            Err(()) => ExitCode::from(EXIT_USAGE),
        },
        Some(path) => {
            if std::path::Path::new(&path).exists() {
                eprintln!("error: {path} exists; cvgspec new does not overwrite files");
                return ExitCode::from(EXIT_USAGE);
            }
            match crate::output::write_atomic(std::path::Path::new(&path), text.as_bytes()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: cannot write {path}: {e}");
                    ExitCode::from(EXIT_USAGE)
                }
            }
        }
    }
}
