//! The spool cable (PHYSICS.md "Prescribed laws"): anchored on the pulley, wound on its hull,
//! leaving it tangentially towards guide S, then on to the spring.
//!
//! Takes the hull (body frame), the anchor's hull index and guide S in the fixed frame; gives,
//! at each angle of the pulley's clockwise turn, how the cable lies: the hull vertex it leaves
//! from, the free line's direction and length, its turn on S, the wound length from the anchor,
//! the length ℓ = ρ·φ_S + free + wound (up to the far run's constant projection) and the free
//! line's moment arm about O. The cable runs from S onto the pulley as pin F's does in
//! `lay` (the pulley on its right), so a clockwise turn winds it on: dℓ/dθ = p_S.

use super::lay::{FixedPin, nearest, walk};
use crate::geom::hull::Hull;
use crate::geom::{Vec2, angle_of, cross};
use crate::model::guide::turn;

/// How the spool cable lies at one angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Wound {
    /// The hull vertex the free line leaves the pulley from (towards S: it arrives there).
    pub contact: usize,
    /// Unit direction of the free line, S → pulley, body frame.
    pub dir: Vec2,
    /// Length of the free line from S's tangent point to the contact (mm).
    pub free: f64,
    /// Turn of the cable on S from the far run to the free line (radians; 0 for an eyelet, < 0
    /// a lift-off).
    pub wrap_s: f64,
    /// Length wound on the hull from the contact clockwise to the anchor (mm).
    pub wound: f64,
    /// ρ·φ_S + free + wound (mm).
    pub length: f64,
    /// The free line's signed distance from O, ν·x = c with ν its left normal (mm).
    pub moment_arm: f64,
}

/// The cable at every one of `angles` (pulley turned clockwise by each), anchored at hull
/// vertex `anchor`; `None` where S is inside the hull or its circle reaches a hull vertex.
pub(crate) fn wind_all(
    hull: &Hull,
    s: &FixedPin,
    anchor: usize,
    angles: impl IntoIterator<Item = f64>,
) -> Vec<Option<Wound>> {
    let mut cursor = None;
    angles
        .into_iter()
        .map(|angle| {
            let g = s.at(angle);
            let start = *cursor.get_or_insert_with(|| nearest(hull, g.circle.centre));
            let (contact, span) = walk(hull, start, |v| g.circle.leaving_to(v))?;
            cursor = Some(contact);
            let wrap_s = if g.circle.radius > 0.0 {
                turn(g.travel, angle_of(span.dir), g.circle.sign)
            } else {
                0.0
            };
            let wound = hull.chain(anchor, contact);
            Some(Wound {
                contact,
                dir: span.dir,
                free: span.free,
                wrap_s,
                wound,
                length: g.circle.radius * wrap_s + span.free + wound,
                moment_arm: cross(span.dir, hull.points[contact].coords),
            })
        })
        .collect()
}
