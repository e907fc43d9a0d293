//! The bolt pattern that fastens the laser-cut plates into one stack (`part.plates.bolts`).
//!
//! Takes a `Part` (its bore, set screw, GT2 hub and groove bottom) and its `Bolts`; gives the
//! hole centres about O, the same on every plate that carries them, so the stack is angularly
//! registered. The holes sit evenly on one circle, turned so that the set screw (at −y) falls
//! midway between two of them. Two places can hold the circle:
//! - inside the hub's tooth root, through all four plates: clear of the bore, of the set-screw
//!   hole's strip along −y and of each other by `MIN_WALL`, and inside the root circle and the
//!   groove bottom by `MIN_WALL`;
//! - outside the hub, through the flanges and the core only (the hub plate is then held by the
//!   shaft, its bore and set screw): clear of the hub's outside circle by `MIN_WALL` and by the
//!   nut (`NUT_DIAMETER_RATIO`), inside the groove bottom by `MIN_WALL`.
//!
//! A 20-tooth GT2 hub (root radius 5.36 mm) on a 5 mm bore has 2.8 mm of wall: too little for
//! any M3 hole, so its patterns go outside the hub. Automatically the first place that fits is
//! taken, the circle in the middle of its range (rounded to 0.1 mm when that stays in range).
//! No holes go into the 3D solid: it is one printed piece.

use super::{Part, PartError, SET_SCREW_ANGLE};
use crate::geom::{Point2, Vec2, clearance};
use crate::model::Bolts;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Smallest material left between a bolt hole and any other cut edge (mm): about the sheet
/// thickness (1.5–2 mm here), below which a web between two laser cuts chars, warps or tears
/// when the bolt is tightened.
pub const MIN_WALL: f64 = 1.5;
/// Across-corners width of the nut (or head) over the clearance hole's diameter: an ISO 4032
/// M3 nut is at most 6.35 mm across corners on a 3.2 mm hole (1.98). A pattern outside the hub
/// keeps the nut clear of it.
pub const NUT_DIAMETER_RATIO: f64 = 2.0;

/// Where the pattern lies and which plates carry it.
#[derive(Clone, Debug, PartialEq)]
pub struct BoltPattern {
    /// Hole centres about O.
    pub centers: Vec<Point2>,
    /// Hole diameter (mm, before kerf compensation).
    pub diameter: f64,
    /// Radius of the bolt circle (mm).
    pub circle: f64,
    /// True when the hub plate carries the holes too (the circle is inside its tooth root).
    pub through_hub: bool,
}

/// Radii the circle may take (mm), `lo ≤ hi` when some fits.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Range {
    lo: f64,
    hi: f64,
}

impl Range {
    fn fits(self) -> bool {
        self.lo <= self.hi
    }
    fn holds(self, r: f64) -> bool {
        (self.lo..=self.hi).contains(&r)
    }
    /// The middle, rounded to 0.1 mm when that stays inside.
    fn pick(self) -> f64 {
        let mid = 0.5 * (self.lo + self.hi);
        let round = (mid * 10.0).round() / 10.0;
        if self.holds(round) { round } else { mid }
    }
}

impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "[{:.3}, {:.3}] mm", self.lo, self.hi)
    }
}

/// The bolt pattern of `part`; `None` when `bolts` is `None` or the default pattern does not
/// fit. A pattern the spec asked for that does not fit is an error naming the field.
pub fn pattern(part: &Part, bolts: Option<Bolts>) -> Result<Option<BoltPattern>, PartError> {
    let Some(b) = bolts else { return Ok(None) };
    let (inside, outside) = ranges(part, &b);
    let choice = match b.circle {
        Some(r) if inside.holds(r) => Some((r, true)),
        Some(r) if outside.holds(r) => Some((r, false)),
        Some(r) => {
            return Err(PartError::Bolts {
                field: "part.plates.bolts.circle",
                reason: format!(
                    "a circle of {r:.3} mm does not fit: {}",
                    no_room(&b, inside, outside)
                ),
            });
        }
        None if inside.fits() => Some((inside.pick(), true)),
        None if outside.fits() => Some((outside.pick(), false)),
        None if b.required => {
            return Err(PartError::Bolts {
                field: "part.plates.bolts",
                reason: format!("no bolt circle fits: {}", no_room(&b, inside, outside)),
            });
        }
        None => None,
    };
    Ok(choice.map(|(circle, through_hub)| BoltPattern {
        centers: centers(b.count, circle),
        diameter: b.diameter,
        circle,
        through_hub,
    }))
}

fn no_room(b: &Bolts, inside: Range, outside: Range) -> String {
    format!(
        "{} holes of {:.3} mm with a {MIN_WALL} mm wall need a bolt circle radius in {inside} \
         through all four plates or in {outside} through the flanges and core; choose fewer or \
         smaller holes, another circle, or `bolts: none`",
        b.count, b.diameter
    )
}

/// `count` centres on the circle of radius `circle`, the set screw midway between two.
pub fn centers(count: u32, circle: f64) -> Vec<Point2> {
    let step = TAU / count as f64;
    (0..count)
        .map(|k| {
            let a = SET_SCREW_ANGLE + 0.5 * step + k as f64 * step;
            Point2::origin() + Vec2::new(a.cos(), a.sin()) * circle
        })
        .collect()
}

/// The radii allowed inside the hub's root and outside the hub.
fn ranges(part: &Part, b: &Bolts) -> (Range, Range) {
    let hr = 0.5 * b.diameter;
    let tol = part.params.chord_tolerance;
    let groove = clearance(&part.core.flatten(tol).points) - MIN_WALL - hr;
    let half_gap = PI / b.count as f64;
    // Neighbouring centres are 2·r·sin(π/n) apart.
    let spacing = if b.count > 1 {
        (b.diameter + MIN_WALL) / (2.0 * half_gap.sin())
    } else {
        0.0
    };
    // The nearest holes lie π/n either side of the set screw's axis.
    let screw = part.set_screw.map_or(0.0, |s| {
        (0.5 * s.diameter + MIN_WALL + hr) / half_gap.min(FRAC_PI_2).sin()
    });
    let inside = Range {
        lo: (part.bore.radius + MIN_WALL + hr).max(spacing).max(screw),
        hi: (0.5 * part.hub.root_diameter() - MIN_WALL - hr).min(groove),
    };
    let outside = Range {
        lo: (0.5 * part.hub.outside_diameter() + (hr + MIN_WALL).max(NUT_DIAMETER_RATIO * hr))
            .max(spacing),
        hi: groove,
    };
    (inside, outside)
}

/// The bolt holes of `pattern` must keep `MIN_WALL` from a spool's anchor hole.
pub fn clear_of_anchor(part: &Part, pattern: Option<&BoltPattern>) -> Result<(), PartError> {
    let (Some(p), Some(h)) = (pattern, &part.anchor_hole) else {
        return Ok(());
    };
    let nearest = (p.centers.iter())
        .map(|c| (c - h.center).norm() - 0.5 * p.diameter - h.radius())
        .fold(f64::INFINITY, f64::min);
    if nearest < MIN_WALL {
        return Err(PartError::Bolts {
            field: "part.plates.bolts",
            reason: format!(
                "a bolt hole comes {nearest:.3} mm from the anchor hole (at least {MIN_WALL} mm): \
                 another circle or count, or `bolts: none`"
            ),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::model::PartParams;

    fn part(teeth: u32) -> Part {
        let params = PartParams {
            hub_teeth: teeth,
            ..PartParams::default()
        };
        crate::part::tests::paper_part(90, &params)
    }

    #[test]
    fn a_20_tooth_hub_is_too_small_so_the_default_goes_outside_it() {
        let p = part(20);
        let got = pattern(&p, Some(Bolts::DEFAULT))
            .expect("ok")
            .expect("fits");
        assert!(!got.through_hub);
        // Outside the hub's outside circle by the nut (2 × 1.6 mm > 1.6 + 1.5 mm).
        assert!(got.circle >= 0.5 * p.hub.outside_diameter() + 3.2 - 1e-12);
        assert_eq!(got.centers.len(), 3);
        // The set screw (−y) lies midway between the holes at −30° and 210°.
        let angles: Vec<f64> = got
            .centers
            .iter()
            .map(|c| c.y.atan2(c.x).to_degrees())
            .collect();
        assert_near!(angles[0], -30.0, 1e-9);
        assert_near!(angles[1], 90.0, 1e-9);
        assert_near!(angles[2], -150.0, 1e-9);
    }

    #[test]
    fn a_40_tooth_hub_carries_the_pattern_through_all_four_plates() {
        let p = part(40);
        let got = pattern(&p, Some(Bolts::DEFAULT))
            .expect("ok")
            .expect("fits");
        assert!(got.through_hub);
        let root = 0.5 * p.hub.root_diameter();
        assert!(got.circle + 1.6 + MIN_WALL <= root);
        assert!(got.circle - 1.6 - MIN_WALL >= p.bore.radius);
    }

    #[test]
    fn a_pattern_that_cannot_fit_is_an_error_naming_the_field_unless_it_is_the_default() {
        let p = part(20);
        let big = Bolts {
            diameter: 12.0,
            required: true,
            ..Bolts::DEFAULT
        };
        let err = pattern(&p, Some(big)).expect_err("too big").to_string();
        assert!(
            err.starts_with("part.plates.bolts: no bolt circle fits"),
            "{err}"
        );
        let quiet = Bolts {
            required: false,
            ..big
        };
        assert_eq!(pattern(&p, Some(quiet)).expect("ok"), None);
        let at = Bolts {
            circle: Some(4.0),
            required: true,
            ..Bolts::DEFAULT
        };
        let err = pattern(&p, Some(at))
            .expect_err("inside the bore's wall")
            .to_string();
        assert!(
            err.starts_with("part.plates.bolts.circle: a circle of 4.000 mm"),
            "{err}"
        );
        assert_eq!(pattern(&p, None).expect("ok"), None);
    }
}
