//! The cable laid on an outline at a few joint angles, for the drawing's routing views.
//!
//! Takes the exported polygon, the design (pins and guides) and the joint angles; gives one
//! `CableAt` per angle, each laid from scratch by `cable_path` with the rotation check's own
//! cable rule (`lay`, point pins and round guides alike), so the drawing shows the route the
//! check measured and the exporter only serialises it.
//!
//! Layout: the public types (`CableAt`, `CablePath`, `GuideArc`), `cable_paths`, `cable_path`,
//! then the guide arcs.

use super::lay::{self, FixedPin, Laid, Wrapped};
use crate::geom::hull::Hull;
use crate::geom::{Point2, rotation_cw};
use crate::model::Design;
use crate::model::guide::{Circle, Sense};

/// The cable at one joint angle, as the validator lays it on the exported outline; `path` is
/// `None` when a pin is inside the pulley or the cable misses it.
#[derive(Clone, Debug)]
pub struct CableAt {
    /// Joint angle θ (radians).
    pub angle: f64,
    /// The cable from F over the outline to E, in the fixed frame.
    pub path: Option<CablePath>,
}

/// The cable at one angle, for drawings: world frame.
#[derive(Clone, Debug, PartialEq)]
pub struct CablePath {
    /// Joint angle θ (radians).
    pub angle: f64,
    /// Polygon vertex where the cable from F meets the pulley.
    pub f_contact: usize,
    /// Polygon vertex where the cable leaves towards E.
    pub e_contact: usize,
    /// The touched vertices from the F contact to the E contact, rotated to the world frame.
    pub wrap: Vec<Point2>,
    /// Free spans + wrapped chain (mm), without r1·θ; with round guides it includes their
    /// wraps and is up to the constant of the fixed runs (`lay::Wrapped::length`).
    pub length: f64,
    /// Where the free line from F starts: the tangent point on guide F, or pin F itself.
    pub f_touch: Point2,
    /// Where the free line to E ends: the tangent point on guide E, or pin E itself.
    pub e_touch: Point2,
    /// The cable's wrap on guide F, from the far-side run to the free line (`None`: a point).
    pub f_arc: Option<GuideArc>,
    /// The cable's wrap on guide E, from the free line to the far-side run (`None`: a point).
    pub e_arc: Option<GuideArc>,
}

/// The cable's arc on a round guide, world frame: it runs from the polar angle `start` to `end`
/// about `centre` at the wrap radius, turning in `sense` (F → pulley → E).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideArc {
    /// The guide's centre (the pin).
    pub centre: Point2,
    /// The cable centreline's wrap radius (mm).
    pub radius: f64,
    /// Polar angle about `centre` where the cable comes onto the guide (radians).
    pub start: f64,
    /// Polar angle where it leaves: `start` + sense · `wrap` (radians).
    pub end: f64,
    /// The sense of the turn.
    pub sense: Sense,
    /// The turn (radians; negative: the cable lifts off the guide).
    pub wrap: f64,
    /// The far-side run's direction (radians, world frame): arriving at F, leaving E.
    pub travel: f64,
}

impl GuideArc {
    /// The point at polar angle `a` on the arc's circle.
    pub fn point(&self, a: f64) -> Point2 {
        self.centre + crate::geom::Vec2::new(a.cos(), a.sin()) * self.radius
    }
}

/// The cable over the polygon `poly` (its vertices, body frame) at each of `angles`, in their
/// order.
pub fn cable_paths(poly: &[Point2], design: &Design, angles: &[f64]) -> Vec<CableAt> {
    angles
        .iter()
        .map(|&angle| CableAt {
            angle,
            path: cable_path(poly, design, angle),
        })
        .collect()
}

/// The cable at `angle`, computed from scratch with the check's one lay (for drawings; the check
/// uses its sweep). `None` when a pin is inside the pulley or the cable does not touch it.
pub fn cable_path(poly: &[Point2], design: &Design, angle: f64) -> Option<CablePath> {
    let hull = Hull::new(poly);
    let (f, e) = FixedPin::pair(design);
    let (_, laid) = lay::lay_all(&hull, &f, &e, [angle]).pop()?;
    let Laid::Wrapped(w) = laid else {
        return None;
    };
    // The free lines' directions in the world frame.
    let (psi_f, psi_e) = (w.psi_f() - angle, w.psi_e() - angle);
    let (f_arc, e_arc) = arcs(&f, &e, &w, psi_e);
    let touch = |pin: &FixedPin, psi: f64| match pin.guide {
        None => pin.centre,
        Some(g) => Circle {
            centre: pin.centre,
            radius: g.wrap_radius,
            sign: g.sense.sign(),
        }
        .tangent_point(psi),
    };
    Some(CablePath {
        angle,
        f_contact: hull.source[w.f],
        e_contact: hull.source[w.e],
        wrap: wrap_points(&hull, w.f, w.e, angle),
        length: w.length,
        f_touch: touch(&f, psi_f),
        e_touch: touch(&e, psi_e),
        f_arc,
        e_arc,
    })
}

/// The touched hull vertices from hull index `e` back to `f`, turned to the world frame and
/// put in F → E order.
fn wrap_points(hull: &Hull, f: usize, e: usize, angle: f64) -> Vec<Point2> {
    let to_world = rotation_cw(angle);
    let mut wrap: Vec<Point2> = hull
        .walk(e, f)
        .into_iter()
        .map(|k| to_world * hull.points[k])
        .collect();
    wrap.reverse();
    wrap
}

/// The arcs on the guides: at F from the far-side run's direction to the free line's, at E from
/// the free line's (`psi_e`, world frame) to the far-side run's. The tangent point of a line of direction ψ on a
/// circle of sense s lies at polar angle ψ − s·π/2 (the centre is on the line's left for s = +1).
fn arcs(
    f: &FixedPin,
    e: &FixedPin,
    w: &Wrapped,
    psi_e: f64,
) -> (Option<GuideArc>, Option<GuideArc>) {
    let arc = |pin: &FixedPin, from: f64, turn: f64| {
        pin.guide.map(|g| {
            let s = g.sense.sign();
            let start = from - s * std::f64::consts::FRAC_PI_2;
            GuideArc {
                centre: pin.centre,
                radius: g.wrap_radius,
                start,
                end: start + s * turn,
                sense: g.sense,
                wrap: turn,
                travel: g.travel,
            }
        })
    };
    let f_from = f.guide.map_or(0.0, |g| g.travel);
    (arc(f, f_from, w.wrap_f), arc(e, psi_e, w.wrap_e))
}
