//! The cable-end hole of a spool pulley: where the cable is fixed on the part.
//!
//! Takes the part (its groove bottom, hub, bore, set screw), the anchor A on the pitch (the
//! cable's centre line where the wound part starts) and the hole's diameter; gives the
//! `AnchorHole`: an axial hole whose wall keeps `MIN_WALL` (the plates' smallest web) from the
//! groove bottom, placed inward from A along the pitch's inward normal there, and as near A as
//! that allows. It goes through every profile layer, and through the hub too when it lies inside
//! the hub (clear of its root and of the set-screw hole); a hole that crosses the hub's wall,
//! the bore's or the groove bottom's is refused with the key to change.

use super::bolts::MIN_WALL;
use super::{Part, PartError};
use crate::geom::{Point2, Vec2, clearance, contains, perp};

/// Index marks of a spool pulley's plates, their angles from the anchor's: a third of a turn
/// either side of the anchor hole, clear of it.
pub const SPOOL_MARKS: [(&str, f64); 2] = [
    ("1", 2.0 * std::f64::consts::FRAC_PI_3),
    ("2", -2.0 * std::f64::consts::FRAC_PI_3),
];

/// Doublings of the search for a depth whose wall to the groove bottom is `MIN_WALL`, and half
/// the bisection steps that then find the least such depth.
const PLACE_ITERATIONS: usize = 32;

/// The spec key the hole's diameter is given by, named in its errors.
pub const KEY: &str = "law.anchor.hole_diameter";

/// An axial hole through the stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnchorHole {
    /// Its centre, body frame (mm).
    pub center: Point2,
    /// Its diameter (mm).
    pub diameter: f64,
    /// The anchor A on the pitch it serves (mm).
    pub anchor: Point2,
    /// True when it lies inside the hub and so runs through the hub too.
    pub through_hub: bool,
    /// Its wall to the groove bottom (mm, ≥ `MIN_WALL`).
    pub wall: f64,
}

impl AnchorHole {
    /// Radius (mm).
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }
}

/// The unit outward normal of the closed counter-clockwise polygon at its vertex nearest `a`:
/// the mean of its two edges' outward normals.
fn outward_normal(points: &[Point2], a: Point2) -> Vec2 {
    let n = points.len();
    let i = (0..n)
        .min_by(|&i, &j| (points[i] - a).norm().total_cmp(&(points[j] - a).norm()))
        .unwrap_or(0);
    let edge_normal = |p: Point2, q: Point2| -perp((q - p).normalize());
    let sum = edge_normal(points[(i + n - 1) % n], points[i])
        + edge_normal(points[i], points[(i + 1) % n]);
    sum.normalize()
}

/// Distance from `c` to the nearest edge of the closed polygon, negative outside it.
fn clearance_from(points: &[Point2], c: Point2) -> f64 {
    let moved: Vec<Point2> = points.iter().map(|p| Point2::origin() + (p - c)).collect();
    clearance(&moved)
}

/// Places the anchor hole of `diameter` for anchor `anchor` on `part`'s pitch.
pub fn place(part: &Part, anchor: Point2, diameter: f64) -> Result<AnchorHole, PartError> {
    let refuse = |reason: String| PartError::Anchor {
        key: KEY,
        diameter,
        reason,
    };
    let tol = part.params.chord_tolerance;
    let pitch = part.pitch.flatten(tol).points;
    let core = part.core.flatten(tol).points;
    let r = 0.5 * diameter;
    let inward = -outward_normal(&pitch, anchor);
    let wall_at = |depth: f64| clearance_from(&core, anchor + inward * depth) - r;
    let least = part.params.cable_radius() + MIN_WALL + r;
    // The least depth whose wall is MIN_WALL: doubled steps until one holds, then bisection.
    let (mut lo, mut hi) = (least, least);
    let mut step = least;
    for _ in 0..PLACE_ITERATIONS {
        if wall_at(hi) >= MIN_WALL {
            break;
        }
        lo = hi;
        hi += step;
        step *= 2.0;
    }
    if wall_at(least) < MIN_WALL {
        for _ in 0..PLACE_ITERATIONS * 2 {
            let mid = 0.5 * (lo + hi);
            if wall_at(mid) >= MIN_WALL {
                hi = mid;
            } else {
                lo = mid;
            }
        }
    }
    let center = anchor + inward * hi;
    let wall = wall_at(hi);
    if !contains(&core, center) || wall < MIN_WALL {
        return Err(refuse(format!(
            "does not fit inside the groove bottom at the anchor with a {MIN_WALL} mm wall; a smaller hole"
        )));
    }
    let from_o = center.coords.norm();
    let bore = part.bore.radius;
    if from_o - r < bore + MIN_WALL {
        return Err(refuse(format!(
            "lies {:.3} mm from the bore (at least {MIN_WALL} mm): a smaller hole, a smaller bore or a larger core_radius",
            from_o - r - bore
        )));
    }
    let (hub_root, hub_out) = (
        0.5 * part.hub.root_diameter(),
        0.5 * part.hub.outside_diameter(),
    );
    let through_hub = if from_o - r >= hub_out + MIN_WALL {
        false
    } else if from_o + r <= hub_root - MIN_WALL {
        true
    } else {
        return Err(refuse(format!(
            "crosses the hub's wall (the hole spans {:.3} to {:.3} mm from O, the hub {:.3} to {:.3} mm with a {MIN_WALL} mm wall either side): a smaller hole, or a hub that holds it or keeps clear of it (part.hub)",
            from_o - r,
            from_o + r,
            hub_root,
            hub_out
        )));
    };
    if let (true, Some(s)) = (through_hub, part.set_screw) {
        let d = Vec2::new(s.angle.cos(), s.angle.sin());
        let across = perp(d).dot(&center.coords).abs();
        if d.dot(&center.coords) > 0.0 && across < 0.5 * s.diameter + r + MIN_WALL {
            return Err(refuse(format!(
                "meets the set-screw hole ({:.3} mm from its axis, at least {:.3} mm)",
                across,
                0.5 * s.diameter + r + MIN_WALL
            )));
        }
    }
    Ok(AnchorHole {
        center,
        diameter,
        anchor,
        through_hub,
        wall,
    })
}
