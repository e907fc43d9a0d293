//! Antagonistic cable pairs: the second cable of a pair on the same pulley (`partner:`).
//!
//! The joint pulley lengthens the first cable by r1·θ and shortens its partner by r1·θ, so the
//! partner's groove (same shaft, same clockwise turn θ ∈ [0, Θ]) must lengthen its route by
//! r1·θ. Mirrored about the y axis that is the standard problem run from the other end of the
//! range (docs/method.md#antagonistic-pairs): `transform` gives the standard design of a partner
//! and maps its outline and error curve back; `analysis` solves and checks both grooves and
//! makes the part with two grooves; `clearance` checks each cable against the other's pins.

mod analysis;
pub mod clearance;
pub mod render;
pub mod transform;

pub use analysis::{PairAnalysis, PartnerAnalysis, analyse, standard_spec};

pub use crate::model::Partner;
