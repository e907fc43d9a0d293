//! The GT2 (2 mm pitch) timing hub: its outside contour with one tooth groove per belt tooth.
//!
//! Takes the tooth count, the tooth-fit allowance and the angle at which a land (the pulley
//! tooth between two grooves) is centred; gives a closed counter-clockwise `Contour` made only of
//! true arcs, tangent to one another.
//!
//! Diameters: pitch diameter PD = teeth·2/π; the belt's pitch line runs 0.254 mm outside the
//! pulley, so the outside diameter is OD = PD − 0.508; each groove is 0.75 mm deep (root
//! diameter OD − 1.5, as `spec::gt2::root_diameter`); these belt dimensions are `spec::gt2`'s.
//!
//! The groove is the GT2 belt tooth made a little bigger, approximated by arcs: the belt tooth
//! has a tip arc of radius 0.555 mm, flanks of radius 1.00 mm whose centres lie 0.40 mm either
//! side of the tooth axis on the belt's land line, and root fillets of radius 0.15 mm. The
//! groove here is that tooth offset outward by half the allowance (tip radius 0.555 + a/2, flank
//! radius 1.00 + a/2, same centres) and moved back towards the outside by a/2 so that its depth
//! stays 0.75 mm; so it is `allowance` wider at every depth. The pulley's tooth tips are rounded
//! by arcs of radius 0.15 mm tangent to the flank and to the outside circle. Going round
//! counter-clockwise one groove is: fillet (CCW), flank (CW), bottom (CW), flank (CW), fillet
//! (CCW), then the outside circle (CCW) to the next groove. The tooth shape is laid out in a
//! straight frame along the groove's axis (the belt is flat there); only the fillets are solved
//! against the true outside circle, so every junction is tangent.

use super::PartError;
use crate::geom::circle_circle;
use crate::geom::{Arc, Contour, Segment};
use crate::geom::{Point2, Vec2};
use crate::model::gt2::{GROOVE_DEPTH, PITCH, PITCH_LINE_OFFSET};
use std::f64::consts::{PI, TAU};

/// Radius of the belt tooth's tip arc (mm).
pub const TIP_RADIUS: f64 = 0.555;
/// Radius of the belt tooth's flanks (mm).
pub const FLANK_RADIUS: f64 = 1.0;
/// Distance of the flank centres from the tooth axis (mm).
pub const FLANK_CENTRE_OFFSET: f64 = 0.40;
/// Radius rounding the pulley's tooth tips (the belt's root fillet) (mm).
pub const TIP_FILLET: f64 = 0.15;

/// A GT2 hub: tooth count, allowance added to the groove width, angle of a land's centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gt2 {
    /// Number of teeth of the belt pulley.
    pub teeth: u32,
    /// Added to the groove width (mm), for the fit.
    pub allowance: f64,
    /// Polar angle (radians) at which the middle of a land lies; grooves are centred half a
    /// pitch angle to either side.
    pub land_angle: f64,
}

/// The arcs of one groove and the two points where it leaves the outside circle.
struct Groove {
    arcs: [Arc; 5],
}

impl Gt2 {
    /// Pitch diameter: teeth × 2 mm pitch / π (mm).
    pub fn pitch_diameter(&self) -> f64 {
        self.teeth as f64 * PITCH / PI
    }

    /// Outside diameter: the pitch diameter less twice the pitch line offset (mm).
    pub fn outside_diameter(&self) -> f64 {
        self.pitch_diameter() - 2.0 * PITCH_LINE_OFFSET
    }

    /// Root diameter: the outside diameter less twice the groove depth (mm).
    pub fn root_diameter(&self) -> f64 {
        self.outside_diameter() - 2.0 * GROOVE_DEPTH
    }

    /// Angle between neighbouring grooves.
    pub fn pitch_angle(&self) -> f64 {
        TAU / self.teeth as f64
    }

    /// The closed outside contour of the hub, counter-clockwise.
    pub fn contour(&self) -> Result<Contour, PartError> {
        let grooves = (0..self.teeth)
            .map(|k| self.groove(self.land_angle + (k as f64 + 0.5) * self.pitch_angle()))
            .collect::<Result<Vec<_>, _>>()?;
        let mut segments = Vec::with_capacity(grooves.len() * 6);
        for (k, g) in grooves.iter().enumerate() {
            segments.extend(g.arcs.iter().map(|&a| Segment::Arc(a)));
            let next = &grooves[(k + 1) % grooves.len()];
            segments.push(Segment::Arc(Arc::new(
                Point2::origin(),
                g.arcs[4].end,
                next.arcs[0].start,
                true,
            )));
        }
        Ok(Contour::from_segments(&segments))
    }

    /// The groove centred at polar angle `psi`.
    fn groove(&self, psi: f64) -> Result<Groove, PartError> {
        let outside = 0.5 * self.outside_diameter();
        let half = 0.5 * self.allowance;
        let tip = TIP_RADIUS + half;
        let flank = FLANK_RADIUS + half;
        let b = FLANK_CENTRE_OFFSET;
        // Flank circles are internally tangent to the tip circle: |c2 − c3| = flank − tip.
        let rise = ((FLANK_RADIUS - TIP_RADIUS).powi(2) - b * b).sqrt();
        let (d, t) = (
            Vec2::new(psi.cos(), psi.sin()),
            Vec2::new(-psi.sin(), psi.cos()),
        );
        // u along the circle (counter-clockwise), v = depth below the outside circle.
        let local = |u: f64, v: f64| Point2::origin() + d * (outside - v) + t * u;
        let c3 = local(0.0, GROOVE_DEPTH - tip);
        let overlap = || PartError::HubGroovesOverlap {
            teeth: self.teeth,
            allowance: self.allowance,
        };
        // Per side: flank centre, bottom/flank touch, fillet centre, flank/fillet touch, rim.
        let mut sides = [[Point2::origin(); 5]; 2];
        for (side, sign) in [(0, -1.0), (1, 1.0)] {
            // The flank on the −u side curves about a centre on the +u side, and vice versa.
            let c2 = local(-sign * b, GROOVE_DEPTH - tip - rise);
            let bottom_touch = c2 + (c3 - c2).normalize() * flank;
            // Fillet centre: inside the outside circle by the fillet radius and outside the
            // flank circle by it; of the two such points, the one away from the groove.
            let fillet = circle_circle(
                Point2::origin(),
                outside - TIP_FILLET,
                c2,
                flank + TIP_FILLET,
            )
            .into_iter()
            .flatten()
            .max_by(|p, q| (sign * p.coords.dot(&t)).total_cmp(&(sign * q.coords.dot(&t))))
            .ok_or_else(overlap)?;
            let flank_touch = c2 + (fillet - c2).normalize() * flank;
            let rim = Point2::origin() + fillet.coords * (outside / fillet.coords.norm());
            sides[side] = [c2, bottom_touch, fillet, flank_touch, rim];
        }
        let [[c2l, bl, cfl, fl, rl], [c2r, br, cfr, fr, rr]] = sides;
        let arcs = [
            Arc::new(cfl, rl, fl, true),
            Arc::new(c2l, fl, bl, false),
            Arc::new(c3, bl, br, false),
            Arc::new(c2r, br, fr, false),
            Arc::new(cfr, fr, rr, true),
        ];
        // The grooves must leave a land: the rim points stay within half a pitch angle.
        let half_pitch = 0.5 * self.pitch_angle();
        let off_axis = |p: Point2| (p.coords.dot(&t)).atan2(p.coords.dot(&d));
        if off_axis(rr) >= half_pitch || -off_axis(rl) >= half_pitch {
            return Err(overlap());
        }
        if arcs.iter().any(|a| a.sweep.abs() >= PI) {
            return Err(overlap());
        }
        Ok(Groove { arcs })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::signed_area;
    use crate::geom::tests::assert_near;

    fn hub(teeth: u32, allowance: f64) -> Gt2 {
        Gt2 {
            teeth,
            allowance,
            land_angle: -std::f64::consts::FRAC_PI_2,
        }
    }

    #[test]
    fn diameters_match_the_spec() {
        let g = hub(20, 0.2);
        assert_near!(g.pitch_diameter(), 40.0 / PI, 1e-12);
        assert_near!(g.outside_diameter(), 40.0 / PI - 0.508, 1e-12);
    }

    #[test]
    fn contour_is_tangent_continuous_and_has_the_right_depth() {
        for (teeth, allowance) in [(20, 0.2), (20, 0.0), (16, 0.2), (40, 0.5), (60, 0.1)] {
            let g = hub(teeth, allowance);
            let c = g.contour().expect("contour");
            assert_eq!(c.len(), 6 * teeth as usize, "{teeth} teeth");
            let segs: Vec<Segment> = c.segments().collect();
            for k in 0..segs.len() {
                let (a, b) = (&segs[k], &segs[(k + 1) % segs.len()]);
                assert!((a.end() - b.start()).norm() < 1e-12);
                let turn = crate::geom::signed_angle(a.end_tangent(), b.start_tangent());
                assert!(turn.abs() < 1e-6, "{teeth}: turn {turn} at {k}");
            }
            let poly = c.flatten(0.001).points;
            let r_min = poly
                .iter()
                .map(|p| p.coords.norm())
                .fold(f64::MAX, f64::min);
            let r_max = poly.iter().map(|p| p.coords.norm()).fold(0.0, f64::max);
            // Chords stay within 0.001 of the bottom arc, whose centre lies beyond it from O:
            // the vertices' distance from O grows up to (1 + r/R_root) times that.
            assert_near!(r_min, 0.5 * g.root_diameter(), 0.0013);
            assert_near!(r_max, 0.5 * g.outside_diameter(), 1e-9);
            let area = c.area();
            assert!(area > PI * r_min * r_min && area < PI * r_max * r_max);
            assert_near!(signed_area(&poly), area, 0.002 * poly.len() as f64);
        }
    }

    #[test]
    fn allowance_widens_the_groove() {
        // The groove's width at the depth of the flank centres grows by the allowance.
        let width = |a: f64| {
            let g = hub(20, a);
            let c = g.contour().expect("contour");
            let Segment::Arc(bottom) = c.segment(2) else {
                panic!("bottom is an arc")
            };
            bottom.radius * 2.0
        };
        assert_near!(width(0.2) - width(0.0), 0.2, 1e-12);
    }

    #[test]
    fn crowded_grooves_are_refused() {
        assert!(matches!(
            hub(12, 2.0).contour(),
            Err(PartError::HubGroovesOverlap { .. })
        ));
    }
}
