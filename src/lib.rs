//! pulleygen: noncircular pulleys for motion decoupling in cable-driven serial robots.
//!
//! One pipeline, in layers (ARCHITECTURE.md; each uses only those before it): `geom` the
//! kernel → `model` what a spec becomes → `spec` the YAML loader → `cable` the physics (how the
//! taut cable lies) → `profile` the solvers → `check` the findings → `part` the 2-D part →
//! `solid` the 3-D part → `tolerance` the as-built budget → `analysis` the one pipeline
//! (`analyse`: a spec solved, checked and made into a part) → `search`, `measured`, `robot` →
//! `report`, `render`, `export` (JSON, SVG and the part files as bytes) → `jobs` (what each
//! command produces, `jobs::Job` for a spec) → `diff`, `serve` (feature `serve`).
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
pub mod law;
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
