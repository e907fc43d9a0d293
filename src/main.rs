//! pulleygen binary: parse → run → exit code (0 ok, 1 design failed, 2 bad input or I/O, 130
//! or 143 when SIGINT or SIGTERM stopped the write of the outputs).

mod cli;
mod commands;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match commands::run(cli) {
        Ok(outcome) => outcome.into(),
        Err(e) => {
            eprintln!("pulleygen: error: {e:#}");
            ExitCode::from(commands::output::exit_code(&e))
        }
    }
}
