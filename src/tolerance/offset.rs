//! The exact parallel outline of a convex polygon, for the kerf/print tolerance (PHYSICS.md
//! "Tolerance model"): outward, the Minkowski sum with a disc (every edge moved out, a circular
//! arc about each vertex, sampled within a sagitta tolerance); inward, the intersection of the
//! edges' half-planes moved in (`profile::rounding::erode_convex`, the erosion step of the
//! corner rounding).
//!
//! Takes the vertices of a convex, counter-clockwise polygon (mm); gives the offset polygon's
//! vertices. No I/O.

use crate::geom::{Point2, Vec2, chord_count, cross};

/// `poly` offset by `delta` (mm, + outward); arcs within `tolerance` (mm) of true.
pub fn offset_convex(poly: &[Point2], delta: f64, tolerance: f64) -> Vec<Point2> {
    if delta > 0.0 {
        dilate(poly, delta, tolerance)
    } else if delta < 0.0 {
        crate::profile::rounding::erode_convex(poly, -delta).unwrap_or_default()
    } else {
        poly.to_vec()
    }
}

/// Outward unit normal of the edge a → b of a counter-clockwise polygon.
fn normal(a: Point2, b: Point2) -> Vec2 {
    let d = (b - a).normalize();
    Vec2::new(d.y, -d.x)
}

fn dilate(poly: &[Point2], r: f64, tolerance: f64) -> Vec<Point2> {
    let n = poly.len();
    let mut out = Vec::with_capacity(2 * n);
    for i in 0..n {
        let (prev, v, next) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        let (a, b) = (normal(prev, v), normal(v, next));
        let turn = cross(a, b).atan2(a.dot(&b)).max(0.0);
        let chords = chord_count(turn, r, tolerance).max(1);
        let start = a.y.atan2(a.x);
        for k in 0..=chords {
            let t = start + turn * k as f64 / chords as f64;
            out.push(v + Vec2::new(t.cos(), t.sin()) * r);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::signed_area;
    use crate::geom::tests::assert_near;

    fn square(s: f64) -> Vec<Point2> {
        vec![
            Point2::new(0.0, 0.0),
            Point2::new(s, 0.0),
            Point2::new(s, s),
            Point2::new(0.0, s),
        ]
    }

    /// A square of side s offset by r: out, area s² + 4sr + πr²; in, (s − 2r)².
    #[test]
    fn square_offsets_have_the_parallel_areas() {
        let out = offset_convex(&square(10.0), 0.5, 1e-6);
        assert_near!(
            signed_area(&out),
            100.0 + 20.0 + std::f64::consts::PI * 0.25,
            1e-5
        );
        let inner = offset_convex(&square(10.0), -0.5, 1e-6);
        assert_near!(signed_area(&inner), 81.0, 1e-9);
    }

    /// Eroding a triangle with a tiny edge drops that edge instead of inverting it.
    #[test]
    fn vanishing_edges_are_dropped() {
        let poly = vec![
            Point2::new(0.0, 0.0),
            Point2::new(10.0, 0.0),
            Point2::new(10.0, 0.01),
            Point2::new(0.0, 10.0),
        ];
        let inner = offset_convex(&poly, -0.5, 1e-6);
        assert_eq!(inner.len(), 3);
        assert!(signed_area(&inner) > 0.0);
    }
}
