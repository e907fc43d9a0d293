//! The part of an antagonistic pair: two grooves on one hub.
//!
//! Takes the first cable's `Part` and the partner's groove contours in the part's frame (the
//! partner's pitch outline, groove bottom and flange, registered at θ = 0 by
//! `analysis::pair_transform`); gives the pair `Part`: hub | flange | core | separator | partner core |
//! partner flange. The separator is the convex hull of both flanges (and a small margin), so that each groove has a
//! flange at least the flange height beyond its profile on both sides. The bore, hub and set
//! screw are the first part's. `with_partner` refuses a partner groove bottom the bore or the
//! bolt holes do not clear.

use super::bolts::MIN_WALL;
use super::{Part, PartError};
use crate::geom::hull::monotone_chain;
use crate::geom::{Contour, Point2, Trace, clearance};

/// How far the separator reaches beyond the hull of both flanges (mm), so that each flange lies
/// strictly inside it and the step between them is a proper ring.
pub const SEPARATOR_MARGIN: f64 = 0.2;

/// The second groove of a pair part, in the part's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct PartnerGroove {
    /// The outline the partner cable's centre line runs on.
    pub pitch: Contour<Trace>,
    /// Its groove bottom.
    pub core: Contour<Trace>,
    /// The outer flange beyond it.
    pub flange: Contour<Trace>,
    /// The flange between the two grooves: the convex hull of both flanges, `SEPARATOR_MARGIN`
    /// beyond it; its edges are `Trace::Sampled` (the hull of the flanges' chord points).
    pub separator: Contour<Trace>,
}

/// `first` with the partner's groove (`pitch`, `core`, `flange`, part frame) above it.
pub fn with_partner(
    first: Part,
    pitch: Contour<Trace>,
    core: Contour<Trace>,
    flange: Contour<Trace>,
) -> Result<Part, PartError> {
    let tol = first.params.chord_tolerance;
    let room = clearance(&core.flatten(tol).points);
    if first.bore.radius >= room {
        return Err(PartError::DoesNotFit {
            what: "the bore radius",
            size: first.bore.radius,
            inside: "the partner groove bottom's nearest radius",
            room,
        });
    }
    let mut all = first.flange.flatten(tol).points;
    all.extend(flange.flatten(tol).points);
    let hull: Vec<Point2> = monotone_chain(&all).into_iter().map(|i| all[i]).collect();
    let hull = Contour::polygon(hull).tagged(Trace::Sampled);
    let separator = crate::geom::offset(&hull, SEPARATOR_MARGIN, tol)?;
    Ok(Part {
        partner: Some(PartnerGroove {
            pitch,
            core,
            flange,
            separator,
        }),
        ..first
    })
}

/// The bolt holes of `pattern` must keep the wall from the partner's groove bottom too (the
/// pattern is placed against the first groove's).
pub fn check_bolts(part: &Part, pattern: Option<&super::BoltPattern>) -> Result<(), PartError> {
    let (Some(p), Some(partner)) = (pattern, &part.partner) else {
        return Ok(());
    };
    let room = clearance(&partner.core.flatten(part.params.chord_tolerance).points);
    let reach = p.circle + 0.5 * p.diameter + MIN_WALL;
    if reach > room {
        return Err(PartError::Bolts {
            field: "part.plates.bolts",
            reason: format!(
                "the holes reach {reach:.3} mm from O with their {MIN_WALL} mm wall, past the \
                 partner groove bottom's nearest radius {room:.3} mm; choose a smaller circle \
                 or `bolts: none`"
            ),
        });
    }
    Ok(())
}
