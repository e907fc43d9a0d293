//! pulleygen: noncircular pulleys for motion decoupling in cable-driven serial robots.
//!
//! The pipeline: YAML spec (`spec`) → profile solver (`profile`) → validation (`validate`) →
//! part (`part`) → exports (`export`); `pipeline` runs it for one spec, `compare` solves the same
//! pins with both methods, `search` runs the staged parameter search, `serve` is the designer in
//! the browser and `diff` compares outputs by geometry.
//!
//! Units: millimetres and degrees in files and on the command line; millimetres and radians
//! inside. The spec loader converts degrees to radians once; exporters convert back.

#![warn(missing_docs)]

pub mod analysis;
pub mod cable;
pub mod check;
pub mod diff;
pub mod export;
pub mod geom;
pub mod jobs;
pub mod measured;
pub mod model;
pub mod part;
pub mod profile;
pub mod render;
pub mod report;
pub mod robot;
pub mod search;
#[cfg(feature = "serve")]
pub mod serve;
pub mod solid;
pub mod spec;
pub mod tolerance;

pub use geom::{Point2, Vec2};
pub use model::{Design, FirstConvexityPoint, Method, SolverOptions, Unsolvable};
pub use profile::{Profile, RunSummary};
