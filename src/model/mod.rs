//! What a spec becomes: the design (joint, pins, Arc BC, guides), the solver's switches, the
//! part's parameters, the tolerances, an antagonistic pair's partner, the GT2 belt's
//! constants and a spool pulley's prescribed law (`law`). Plain data with the conventions of
//! docs/method.md; no solving, no I/O.

pub mod design;
pub mod gt2;
pub mod guide;
pub mod law;
pub mod partner;

pub use design::{
    Bolts, Curves, DEFAULT_BELT_SLACK, Design, FirstConvexityPoint, FrameProblem, Method,
    Orientation, PartParams, Pin, PrintParams, SolverOptions, Tolerances, Unsolvable,
};
pub use partner::Partner;
