//! Command-line interface (clap derive only): what the user can type.

use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// Noncircular pulleys for motion decoupling in cable-driven serial robots.
///
/// Exit codes: 0 success, 1 the design failed (unsatisfied or invalid), 2 bad input or I/O.
#[derive(Debug, Parser)]
#[command(name = "pulleygen", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve a spec and report status, errors and bounds.
    Check {
        /// Pulley spec (YAML).
        spec: PathBuf,
        /// Print the JSON report instead of the summary.
        #[arg(long)]
        json: bool,
    },
    /// Solve a spec and write its files to DIR/<name>/.
    Build {
        /// Pulley spec (YAML).
        spec: PathBuf,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
    },
}
