//! `cvgspec schema`

use std::process::ExitCode;

use clap::Args;

use super::EXIT_USAGE;

/// Print the JSON Schema (draft 2020-12) of a specification, for editors.
#[derive(Debug, Args)]
pub struct SchemaArgs {}

pub fn run(_args: SchemaArgs) -> ExitCode {
    match super::write_stdout(&crate::schema::schema_text()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(()) => ExitCode::from(EXIT_USAGE),
    }
}
