//! The partner of an antagonistic pair (`partner:`): its pins in the part's frame, and the mirror
//! M: (x, y) → (−x, y) that makes it the standard design problem (docs/method.md#antagonistic-pairs;
//! `analysis::pair_transform` maps the solution back).

use crate::geom::Point2;
use crate::model::Design;
use crate::model::guide::{Guide, Guides, Sense};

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
            f: mirror(first.f),
            e: mirror(first.e),
            guides: mirror_guides(first.guides),
        }
    }
}

/// M: the mirror image about the y axis.
pub fn mirror(p: Point2) -> Point2 {
    Point2::new(-p.x, p.y)
}

/// A round guide mirrored: the cable turns round it the other way and its far-side run is
/// mirrored (direction ψ → π − ψ, kept in (−π, π]).
pub fn mirror_guide(g: Guide) -> Guide {
    Guide {
        sense: match g.sense {
            Sense::Cw => Sense::Ccw,
            Sense::Ccw => Sense::Cw,
        },
        travel: crate::geom::wrap_pi(std::f64::consts::PI - g.travel),
        ..g
    }
}

/// Both pins' guides mirrored.
pub fn mirror_guides(g: Guides) -> Guides {
    Guides {
        f: g.f.map(mirror_guide),
        e: g.e.map(mirror_guide),
    }
}

/// The standard design problem whose solution is the partner's groove: `first`'s joint and
/// Arc BC with the partner's pins mirrored.
pub fn standard_design(first: &Design, partner: &Partner) -> Design {
    Design {
        f: mirror(partner.f),
        e: mirror(partner.e),
        guides: mirror_guides(partner.guides),
        ..*first
    }
}
