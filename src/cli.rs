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
    /// Run a staged parameter search; write its tables, plots and best spec to DIR/<name>/.
    Optimize {
        /// Search spec (YAML): a pulley spec plus a `search:` section.
        spec: PathBuf,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
    },
    /// Compare two files of one kind (.json report, .stl, .dxf, .svg) by geometry.
    ///
    /// Exit 0 when they agree within the tolerance, 1 with what differs.
    Diff {
        a: PathBuf,
        b: PathBuf,
        /// Largest allowed distance in mm (absolute difference for report numbers).
        #[arg(long, default_value_t = 1e-6)]
        tol: f64,
    },
}
