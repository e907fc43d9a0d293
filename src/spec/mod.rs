//! The YAML spec (format version 1): file → validated `Spec` (degrees → radians, once).
//!
//! Takes the text of a spec file; gives a `Spec` whose every value is in range, or a
//! `SpecError` naming the file, the key path, the line and column, the value and what is
//! allowed. Loading is strict: unknown, duplicate and missing keys, wrong types and non-finite
//! numbers are refused.
//!
//! How it is laid out: `yaml` reads the file and deserialises it strictly into the serde mirror
//! of `raw` (every value keeps its location); `design` checks the design sections and builds
//! the `Spec`, `part` the `part:` section, both through the `Checker` of `checker`, which
//! gathers every problem before any is returned; `error` holds `SpecError` and how it prints; `name` the one rule for names that become paths; `units` the hint for lengths that look like metres; `input` reads any input file with bounds (regular files only, a size cap);
//! `gt2` the GT2 belt dimensions the bore check and the hub share; `emit` writes a `Spec` back
//! as YAML. The search spec (`search::spec`) reuses `yaml`, `raw` and the `Checker`.

mod bolts;
mod checker;
mod design;
pub mod emit;
mod error;
pub mod input;
pub mod kind;
mod law;
mod name;

mod part;
mod partner;
mod pin;
pub(crate) mod raw;
mod tolerances;
mod units;
mod yaml;

pub(crate) use checker::Checker;
pub use error::{SpecError, SpecLocation, SpecProblem};
pub use law::{MAX_SPOOL_RANGE_DEG, SpoolSpec, parse_spool};
pub use name::{MAX_NAME_LEN, NAME_RULE, is_path_name};
pub use part::MIN_HUB_WALL;
pub use yaml::{parse_yaml, read_text};

use crate::model::{Design, PartParams, SolverOptions};
use raw::RawSpec;
use std::path::Path;

/// The format version this build reads.
pub const FORMAT_VERSION: i64 = 1;
/// Largest N the solver accepts.
pub const MAX_STEPS: i64 = 100_000;

/// A validated pulley spec.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// Names the output folder: `[A-Za-z0-9._-]`, not starting with '.'.
    pub name: String,
    /// The design the solver takes (lengths in mm, angles in radians).
    pub design: Design,
    /// Whether pin E's x was given (false: Ex = l_OC).
    pub e_x_given: bool,
    /// Solver switches.
    pub solver: SolverOptions,
    /// Radius of the upper joint's pulley, for the predicted coupling angle (mm).
    pub upper_pulley_radius: f64,
    /// Part and export parameters.
    pub part: PartParams,
    /// Tolerances of the built rig, for the error budget.
    pub tolerances: crate::model::Tolerances,
    /// The second cable of an antagonistic pair (`partner:`), when the spec has one.
    pub partner: Option<crate::model::Partner>,
}

/// Reads and validates the spec at `path`.
pub fn load(path: &Path) -> Result<Spec, SpecError> {
    load_text(&read_text(path)?, path)
}

/// Validates the text of a spec file named `file` as `load` does once it has read it: a
/// search, robot or log file is refused with the subcommand that takes it.
pub fn load_text(text: &str, file: &Path) -> Result<Spec, SpecError> {
    kind::expect(text, kind::FileKind::Pulley, file)?;
    parse(text, file)
}

/// Reads and validates the spool spec (a file with `law:`) at `path`.
pub fn load_spool(path: &Path) -> Result<SpoolSpec, SpecError> {
    let text = read_text(path)?;
    kind::expect(&text, kind::FileKind::Spool, path)?;
    law::parse_spool(&text, path)
}

/// Validates spec text; `file` only names it in errors.
pub fn parse(text: &str, file: &Path) -> Result<Spec, SpecError> {
    let raw: RawSpec = parse_yaml(text, file)?;
    from_raw(&raw, file)
}

/// Collects every problem of a raw spec, then builds the `Spec`.
pub fn from_raw(raw: &RawSpec, file: &Path) -> Result<Spec, SpecError> {
    let mut c = Checker::default();
    let spec = design::build(raw, &mut c);
    c.finish(spec, file)
}
