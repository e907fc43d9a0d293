//! The shaft bore: a circle, or a circle with a D-flat.
//!
//! Takes the bore radius (shaft diameter plus fit clearance, halved), the optional flat depth
//! and the direction the flat faces; gives a closed counter-clockwise `Contour` (true arcs and
//! one straight flat).

use crate::geom::{Arc, Contour, Segment};
use crate::geom::{Point2, Vec2};

/// A bore about O.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bore {
    /// Radius of the bore circle (with the fit clearance).
    pub radius: f64,
    /// Depth of the D-flat measured from the circle; `None` = round bore.
    pub flat_depth: Option<f64>,
    /// Polar angle (radians) of the flat's outward normal (the flat faces this way).
    pub flat_angle: f64,
}

impl Bore {
    /// Whether the bore is a plain circle (written as a CIRCLE in the DXF).
    pub fn is_round(&self) -> bool {
        self.flat_depth.is_none()
    }

    /// Distance of the flat from O (the radius when there is no flat).
    pub fn flat_distance(&self) -> f64 {
        self.radius - self.flat_depth.unwrap_or(0.0)
    }

    /// How far (radians, either way) a centred D-shaft of `shaft_radius` with the same flat
    /// depth turns in this bore before its flat's corners touch the bore's flat: the angular
    /// play that registers a plate on the shaft. A corner of the shaft's flat lies at
    /// α = acos(s_shaft / r) from the flat's normal; turned by φ it reaches the bore's flat at
    /// distance s_bore when r·cos(α − φ) = s_bore. `None` for a round bore, or when the bore's
    /// flat lies outside the shaft (it never engages).
    pub fn play_on_shaft(&self, shaft_radius: f64) -> Option<f64> {
        let depth = self.flat_depth?;
        let (r, s_bore) = (shaft_radius, self.flat_distance());
        let s_shaft = r - depth;
        (s_bore < r && s_shaft <= s_bore).then(|| (s_shaft / r).acos() - (s_bore / r).acos())
    }

    /// The bore's contour, counter-clockwise.
    pub fn contour(&self) -> Contour {
        let Some(depth) = self.flat_depth else {
            return Contour::circle(Point2::origin(), self.radius);
        };
        let d = Vec2::new(self.flat_angle.cos(), self.flat_angle.sin());
        let t = Vec2::new(-d.y, d.x);
        let s = self.radius - depth;
        let half = (self.radius * self.radius - s * s).max(0.0).sqrt();
        let first = Point2::origin() + d * s - t * half;
        let second = Point2::origin() + d * s + t * half;
        Contour::from_segments(&[
            Segment::Arc(Arc::new(Point2::origin(), second, first, true)),
            Segment::Line {
                start: first,
                end: second,
            },
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::eps;
    use crate::geom::tests::assert_near;
    use std::f64::consts::PI;

    /// The scan's angle step (rad) and the shaft's chord tolerance (mm): its resolution.
    const SCAN_STEP: f64 = 1e-5;
    const SCAN_CHORD: f64 = 1e-7;

    /// Largest turn (by a scan in `SCAN_STEP` steps) at which the centred D-shaft's outline stays
    /// inside the bore: no point beyond the bore's flat or its circle (up to rounding).
    fn scanned_play(bore: &Bore, r: f64) -> f64 {
        let shaft = Bore { radius: r, ..*bore };
        let outline = shaft.contour().flatten(SCAN_CHORD).points;
        let d = Vec2::new(bore.flat_angle.cos(), bore.flat_angle.sin());
        let inside = |phi: f64| {
            let (s, c) = phi.sin_cos();
            outline.iter().all(|p| {
                let q = Vec2::new(c * p.x - s * p.y, s * p.x + c * p.y);
                q.dot(&d) <= bore.flat_distance() + eps::ZERO_LENGTH
                    && q.norm() <= bore.radius + eps::ZERO_LENGTH
            })
        };
        let mut phi = 0.0;
        while inside(phi + SCAN_STEP) {
            phi += SCAN_STEP;
        }
        phi
    }

    #[test]
    fn play_on_a_d_shaft_is_what_turning_the_shaft_finds() {
        // The default fit: a 5 mm shaft in a 5.1 mm bore, both with a 0.5 mm flat.
        let bore = Bore {
            radius: 2.55,
            flat_depth: Some(0.5),
            flat_angle: -0.5 * PI,
        };
        let play = bore.play_on_shaft(2.5).expect("a D-bore");
        assert_near!(play, scanned_play(&bore, 2.5), 2e-5);
        // No clearance: no play.
        let snug = Bore {
            radius: 2.5,
            ..bore
        };
        assert_near!(snug.play_on_shaft(2.5).expect("a D-bore"), 0.0, 1e-15);
        assert_eq!(
            Bore {
                flat_depth: None,
                ..bore
            }
            .play_on_shaft(2.5),
            None
        );
    }

    #[test]
    fn d_flat_area() {
        let bore = Bore {
            radius: 2.55,
            flat_depth: Some(0.5),
            flat_angle: -0.5 * PI,
        };
        let c = bore.contour();
        // Circle minus the circular segment cut by the flat.
        let alpha = (2.05f64 / 2.55).acos();
        let segment = 2.55f64.powi(2) * (alpha - alpha.sin() * alpha.cos());
        assert_near!(c.area(), PI * 2.55 * 2.55 - segment, 1e-12);
        // The flat lies at y = −2.05.
        let low = c
            .flatten(0.001)
            .points
            .iter()
            .map(|p| p.y)
            .fold(f64::MAX, f64::min);
        assert_near!(low, -2.05, 1e-12);
        assert!(c.bulges.iter().all(|b| b.abs() <= 1.0));
    }
}
