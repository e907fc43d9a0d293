//! What each command produces: the set of rendered files (name and bytes) of a build, a pair,
//! a search, a robot or a measured comparison (and a spool spec's report, `spool`), made in memory from the library's results so
//! that the caller writes them all or none.

pub mod build;
mod job;
pub mod optimize;
pub mod pair;
pub mod robot;
pub mod spool;

pub use build::{PairOutputs, RenderError, render, render_report, render_with};
pub use job::{Job, NoPartFiles};
pub use spool::{Checkable, SpoolJob};
