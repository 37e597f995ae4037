use std::process::ExitCode;

fn main() -> ExitCode {
    cvgspec::cli::main()
}
