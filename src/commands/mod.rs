//! The commands of the binary: each turns validated input into files and printed summaries.
//! The only place that prints.

mod build;
mod check;
mod diff;
mod measured;
mod optimize;
pub mod output;
mod pair;
mod progress;
mod robot;
#[cfg(feature = "serve")]
mod serve;
mod summary;
mod tolerance;

use crate::cli::{Cli, Command};
use std::process::ExitCode;

/// How a command that ran to its end went.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Everything succeeded.
    Success,
    /// The design is unsatisfied or invalid, or compared files differ (exit 1).
    Failure,
}

impl From<Outcome> for ExitCode {
    fn from(o: Outcome) -> Self {
        match o {
            Outcome::Success => ExitCode::SUCCESS,
            Outcome::Failure => ExitCode::from(1),
        }
    }
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<Outcome> {
    match cli.command {
        Command::Check {
            spec,
            json,
            no_budget,
        } => check::run(&spec, json, no_budget),
        Command::Build {
            spec,
            output,
            format,
            allow_invalid,
            no_budget,
        } => {
            let formats: Vec<_> = format.into_iter().map(Into::into).collect();
            build::run(&spec, &output, &formats, allow_invalid, no_budget)
        }
        Command::Diff { a, b, tol } => diff::run(&a, &b, tol),
        Command::Tolerance { spec, json } => tolerance::run(&spec, json),
        Command::Optimize { spec, output } => optimize::run(&spec, &output),
        Command::Measured {
            spec,
            runs,
            output,
            fit,
        } => measured::run(&spec, &runs, &output, fit.as_deref()),
        Command::SimulateRun {
            spec,
            perturb,
            noise,
            seed,
            step_deg,
            forward_only,
            output,
        } => measured::simulate(
            &spec,
            &measured::SimulateArgs {
                perturb,
                noise,
                seed,
                step_deg,
                both_ways: !forward_only,
            },
            output.as_deref(),
        ),
        #[cfg(feature = "serve")]
        Command::Serve {
            spec,
            port,
            host,
            allow_host,
            open,
        } => serve::run(spec.as_deref(), &host, port, &allow_host, open),
        Command::Robot { spec, output } => robot::run(&spec, &output),
    }
}
