//! Command-line interface (clap derive only): what the user can type.

use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// Noncircular pulleys for motion decoupling in cable-driven serial robots.
///
/// Exit codes: 0 success, 1 the design failed (unsatisfied or invalid), 2 bad input or I/O,
/// 130 or 143 when SIGINT or SIGTERM stopped the write of the outputs.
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
        /// Skip the tolerance budget (its Monte Carlo): no `tolerance` section, no "as built"
        /// line.
        #[arg(long)]
        no_budget: bool,
    },
    /// Solve and validate a spec and write its files to DIR/<name>/.
    ///
    /// Writes <name>.dxf (laser cutting), <name>.stl (3D printing), <name>.svg (drawing),
    /// report.json, <name>.3mf (slicers) and <name>-cut.svg (laser cutting from SVG). A design that fails gets only its report, unless --allow-invalid.
    Build {
        /// Pulley spec (YAML).
        spec: PathBuf,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
        /// Outputs to write, comma-separated.
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "dxf,stl,svg,json,step,3mf,cut-svg,shop"
        )]
        format: Vec<FormatArg>,
        /// Write the part files even when validation found errors (never for unsatisfied sets).
        #[arg(long)]
        allow_invalid: bool,
        /// Skip the tolerance budget (its Monte Carlo). It is also skipped when no output
        /// needs it (neither json nor svg in --format).
        #[arg(long)]
        no_budget: bool,
    },
    /// Run a staged parameter search; write its tables, plots and best spec to DIR/<name>/.
    Optimize {
        /// Search spec (YAML): a pulley spec plus a `search:` section.
        spec: PathBuf,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
    },
    /// Design every pulley pair of a robot spec and write them, the shafts' stacks, robot.json
    /// (the coupling matrices) and robot.svg to DIR/<robot>/.
    Robot {
        /// Robot spec (YAML): joints, cable pairs and one passing spec per joint a cable passes.
        spec: PathBuf,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
    },
    /// The error a built part will show: the tolerance budget of a spec (its `tolerances:`).
    ///
    /// Prints each source's first-order term, the Monte Carlo p50/p95/max for the design's
    /// sources and for all, the backlash loop and what a rate trim leaves.
    Tolerance {
        /// Pulley spec (YAML).
        spec: PathBuf,
        /// Print the budget as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Compare bench runs of a built part with the spec's prediction and fit what explains
    /// the difference; write DIR/<name>/measured.svg and measured.json.
    ///
    /// Each RUN is a CSV log: joint_deg, length_mm and/or upper_joint_deg, optional direction
    /// (+1/-1); `#` comment lines. length_mm is measured from the first row of the first run.
    Measured {
        /// Pulley spec (YAML).
        spec: PathBuf,
        /// Run logs (CSV), one or more.
        #[arg(required = true)]
        runs: Vec<PathBuf>,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
        /// Deviations to fit, comma-separated: pin_f, pin_e (both coordinates), pin_f_dx, …,
        /// outline_offset, pulley_radius, phase, backlash, length_offset, linear (default: a
        /// well-conditioned set, stated in the output).
        #[arg(long, value_delimiter = ',')]
        fit: Option<Vec<String>>,
    },
    /// Write a synthetic bench log: the spec's rig deviated by --perturb, run through the exact
    /// cable-length model forward and back, with seeded Gaussian noise.
    SimulateRun {
        /// Pulley spec (YAML).
        spec: PathBuf,
        /// Deviations, e.g. 'pin_f=+0.2,-0.1;phase=0.3;backlash=0.4' (mm, degrees; each within
        /// ±100 mm, ±180°, ±1 mm/° for linear).
        #[arg(long, default_value = "", allow_hyphen_values = true)]
        perturb: String,
        /// Noise σ of the readings (mm, at most 100).
        #[arg(long, default_value_t = 0.0)]
        noise: f64,
        /// RNG seed (the same seed gives the same file).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Joint step between rows (degrees; at most a million rows each way).
        #[arg(long, default_value_t = 1.0)]
        step_deg: f64,
        /// Only the forward run (no way back).
        #[arg(long)]
        forward_only: bool,
        /// Output file (default: standard output).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// The designer in the browser: a local web page over SPEC (editor, live profile view with
    /// draggable pins, error curves, findings, downloads and a search around the design).
    ///
    /// Prints the address; serves until Ctrl-C. Binds 127.0.0.1 unless --host says otherwise.
    #[cfg(feature = "serve")]
    Serve {
        /// Pulley spec (YAML) the page opens with (configs/optimal.yaml when left out).
        spec: Option<PathBuf>,
        /// TCP port (0: any free port).
        #[arg(long, default_value_t = 8080)]
        port: u16,
        /// Address to bind; anything but loopback is reachable from other machines.
        #[arg(long, default_value = "127.0.0.1")]
        host: String,
        /// A host name (or address) the server answers to besides localhost, 127.0.0.1, [::1]
        /// and --host; repeat for more. Requests naming any other Host get 421 (DNS
        /// rebinding).
        #[arg(long = "allow-host", value_name = "NAME")]
        allow_host: Vec<String>,
        /// Open the page in the default browser (xdg-open).
        #[arg(long)]
        open: bool,
    },
    /// Compare two files of one kind (.json report, .stl, .dxf, .svg, .3mf, .step) by geometry.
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

/// An output format of `build`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    Dxf,
    Stl,
    Svg,
    Json,
    Step,
    #[value(name = "3mf")]
    ThreeMf,
    CutSvg,
    Shop,
}

impl From<FormatArg> for pulleygen::export::Format {
    fn from(f: FormatArg) -> Self {
        use pulleygen::export::Format;
        match f {
            FormatArg::Dxf => Format::Dxf,
            FormatArg::Stl => Format::Stl,
            FormatArg::Svg => Format::Svg,
            FormatArg::Json => Format::Json,
            FormatArg::Step => Format::Step,
            FormatArg::ThreeMf => Format::ThreeMf,
            FormatArg::CutSvg => Format::CutSvg,
            FormatArg::Shop => Format::Shop,
        }
    }
}
