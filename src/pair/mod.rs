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

use crate::design::Design;
use crate::geom::Point2;
use crate::guide::Guides;

/// The partner cable's pins in the part's frame: F on the incoming side (right of O, Fx > 0),
/// E on the outgoing side (below O, Ey < 0); the cable runs F → over the top → E, turning
/// counter-clockwise about O.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Partner {
    /// Pin F of the partner (Fx > 0).
    pub f: Point2,
    /// Pin E of the partner (Ey < 0).
    pub e: Point2,
    /// Round guides at its pins (`Guides::POINTS` for eyelets).
    pub guides: Guides,
}

impl Partner {
    /// The default partner of `first`: its pins mirrored about the y axis.
    pub fn mirror_of(first: &Design) -> Partner {
        Partner {
            f: transform::mirror(first.f),
            e: transform::mirror(first.e),
            guides: transform::mirror_guides(first.guides),
        }
    }
}
