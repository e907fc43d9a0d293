//! Circular arcs and the one rule that turns an arc into chords.
//!
//! An `Arc` keeps its end points exactly (they are shared with the neighbouring segments), its
//! centre and radius, the polar angle of its start and a signed sweep (> 0 counter-clockwise).
//! It gives points along it, its LWPOLYLINE bulge, tangents, the area between chord and arc,
//! and chord vertices whose sagitta stays within an explicit tolerance (`chord_count`).

use super::angle::angle_of;
use super::point::{Point2, Vec2, perp};
use std::f64::consts::TAU;

/// Upper limit of the chords of one arc. A full turn needs π / acos(1 − tol / r) chords; at the
/// spec's smallest chord tolerance (1e-5 mm) that reaches 2¹⁶ only for r ≈ 8.7 m, far beyond any
/// pulley, so the cap never bites for a valid spec. It guards a zero tolerance and keeps one
/// arc's vertex list (and a mesh ring made of several arcs) to a bounded size.
pub const MAX_CHORDS: usize = 1 << 16;

/// Number of equal chords of an arc of `sweep` radians (sign ignored) and `radius` whose
/// sagitta r·(1 − cos(φ/2)) is at most `tolerance` (mm): the smallest such count, at least 1 and
/// at most `MAX_CHORDS`. A tolerance of 2r or more, or an unusable radius, gives one chord.
pub fn chord_count(sweep: f64, radius: f64, tolerance: f64) -> usize {
    let ratio = 1.0 - tolerance / radius;
    let usable = ratio > -1.0 && radius > 0.0;
    if !usable {
        return 1;
    }
    let max_angle = 2.0 * ratio.min(1.0).acos();
    let positive = max_angle > 0.0;
    if !positive {
        // A zero tolerance: the caller asked for the impossible; cap rather than loop.
        return MAX_CHORDS;
    }
    ((sweep.abs() / max_angle).ceil() as usize).clamp(1, MAX_CHORDS)
}

/// A circular arc from `start` to `end` about `center`.
///
/// `start_angle` is the polar angle of `start` about the centre (in (−π, π] from the
/// constructors; an arc built by hand may measure it in another range), `sweep` is signed
/// (> 0 counter-clockwise) with |sweep| in (0, 2π].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// Centre of the circle.
    pub center: Point2,
    /// Radius (mm, > 0).
    pub radius: f64,
    /// First end point.
    pub start: Point2,
    /// Last end point.
    pub end: Point2,
    /// Polar angle of `start` about `center` (radians).
    pub start_angle: f64,
    /// Signed sweep angle (radians, > 0 counter-clockwise).
    pub sweep: f64,
}

impl Arc {
    /// The arc about `center` from `start` to `end`, counter-clockwise when `ccw`; the radius is
    /// that of `start`. Coincident ends give a full turn.
    pub fn new(center: Point2, start: Point2, end: Point2, ccw: bool) -> Self {
        let a0 = angle_of(start - center);
        let a1 = angle_of(end - center);
        let mut sweep = (a1 - a0).rem_euclid(TAU);
        if sweep == 0.0 {
            sweep = TAU;
        }
        if !ccw {
            sweep -= TAU;
            if sweep == 0.0 {
                sweep = -TAU;
            }
        }
        Arc {
            center,
            radius: (start - center).norm(),
            start,
            end,
            start_angle: a0,
            sweep,
        }
    }

    /// The arc from `start` to `end` with LWPOLYLINE bulge `bulge` (≠ 0).
    pub fn from_bulge(start: Point2, end: Point2, bulge: f64) -> Self {
        let chord = end - start;
        let mid = start + chord * 0.5;
        // Centre on the left of the chord for a CCW arc: m + perp(c)·(1 − b²)/(4b).
        let center = mid + perp(chord) * ((1.0 - bulge * bulge) / (4.0 * bulge));
        Arc {
            center,
            radius: (start - center).norm(),
            start,
            end,
            start_angle: angle_of(start - center),
            sweep: 4.0 * bulge.atan(),
        }
    }

    /// LWPOLYLINE bulge of the arc written from `start` to `end`: tan(sweep / 4), > 0 for CCW.
    pub fn bulge(&self) -> f64 {
        (self.sweep / 4.0).tan()
    }

    /// Whether the arc runs counter-clockwise.
    pub fn ccw(&self) -> bool {
        self.sweep > 0.0
    }

    /// Arc length.
    pub fn length(&self) -> f64 {
        self.radius * self.sweep.abs()
    }

    /// The point at fraction `t` ∈ [0, 1] of the sweep; t = 0 and 1 give the stored ends.
    pub fn point_at(&self, t: f64) -> Point2 {
        if t <= 0.0 {
            return self.start;
        }
        if t >= 1.0 {
            return self.end;
        }
        let (s, c) = (self.start_angle + t * self.sweep).sin_cos();
        self.center + Vec2::new(c, s) * self.radius
    }

    /// Unit tangent (direction of travel) at point `p` of the arc.
    pub fn tangent_at(&self, p: Point2) -> Vec2 {
        let radial = (p - self.center) / self.radius;
        if self.ccw() {
            perp(radial)
        } else {
            -perp(radial)
        }
    }

    /// Area between the chord and the arc, signed like the sweep: (r²/2)(θ − sin θ).
    pub fn segment_area(&self) -> f64 {
        0.5 * self.radius * self.radius * (self.sweep - self.sweep.sin())
    }

    /// Number of equal chords with sagitta ≤ `tolerance` (mm), by `chord_count`.
    pub fn chord_count(&self, tolerance: f64) -> usize {
        chord_count(self.sweep, self.radius, tolerance)
    }

    /// The chord vertices from `start` to `end` inclusive, sagitta ≤ `tolerance` (mm).
    pub fn sample(&self, tolerance: f64) -> Vec<Point2> {
        let n = self.chord_count(tolerance);
        (0..=n)
            .map(|k| self.point_at(k as f64 / n as f64))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn bulge_round_trip() {
        let c = Point2::new(1.0, 2.0);
        let start = c + Vec2::new(3.0, 0.0);
        let end = c + Vec2::new(0.0, 3.0);
        for ccw in [true, false] {
            let arc = Arc::new(c, start, end, ccw);
            let back = Arc::from_bulge(start, end, arc.bulge());
            assert_near!(back.center.x, c.x, 1e-12);
            assert_near!(back.center.y, c.y, 1e-12);
            assert_near!(back.radius, 3.0, 1e-12);
            assert_near!(back.sweep, arc.sweep, 1e-12);
        }
        assert_near!(Arc::new(c, start, end, true).sweep, PI / 2.0, 1e-15);
        assert_near!(Arc::new(c, start, end, false).sweep, -1.5 * PI, 1e-15);
    }

    #[test]
    fn sampling_meets_the_tolerance_with_the_fewest_chords() {
        let arc = Arc::new(
            Point2::origin(),
            Point2::new(0.0, -36.0),
            Point2::new(36.0, 0.0),
            true,
        );
        assert_near!(arc.sweep, FRAC_PI_2, 1e-15);
        assert_near!(arc.bulge(), (FRAC_PI_2 / 4.0).tan(), 1e-15);
        assert_near!(arc.length(), 36.0 * FRAC_PI_2, 1e-12);
        for tol in [0.5, 0.05, 0.005, 0.0005] {
            let pts = arc.sample(tol);
            assert_eq!(pts[0], arc.start);
            assert_eq!(pts[pts.len() - 1], arc.end);
            let n = pts.len() - 1;
            let sagitta = 36.0 * (1.0 - (arc.sweep / n as f64 / 2.0).cos());
            assert!(sagitta <= tol, "tol {tol}: sagitta {sagitta}");
            // One chord fewer would break the tolerance: the count is the smallest.
            let coarser = 36.0 * (1.0 - (arc.sweep / (n - 1) as f64 / 2.0).cos());
            assert!(coarser > tol, "tol {tol}: {n} chords are more than needed");
            for p in &pts {
                assert_near!(p.coords.norm(), 36.0, 1e-12);
            }
        }
    }

    #[test]
    fn chord_count_limits() {
        // A tolerance of the diameter or more: one chord; zero tolerance: the cap.
        assert_eq!(chord_count(PI, 1.0, 2.0), 1);
        assert_eq!(chord_count(PI, 0.0, 0.1), 1);
        assert_eq!(chord_count(PI, 1.0, 0.0), MAX_CHORDS);
        assert_eq!(chord_count(-PI, 1.0, 0.5), chord_count(PI, 1.0, 0.5));
        // The cap is out of reach for the spec's smallest tolerance on a 1 m full circle.
        assert!(chord_count(TAU, 1000.0, 1e-5) < MAX_CHORDS);
    }
}
