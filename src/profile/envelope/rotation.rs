//! A small private rotation check for the tests, independent of the solver: the as-exported
//! outline is kept in the body frame and the pins are turned counter-clockwise instead; at each
//! angle the cable is laid by brute force (tangent vertices seen from F and E, the outline chain
//! between them), and the free cable lines give p_F and p_E.

use crate::geom::{Point2, cross, dist, rot_ccw};
use crate::profile::{Profile, outline};

/// The cable at one angle.
#[derive(Clone, Copy, Debug)]
pub struct Lay {
    /// Free spans plus the wrapped chain (mm).
    pub length: f64,
    /// Distances from O of the free cable lines on the F and E sides (mm).
    pub p_f: f64,
    pub p_e: f64,
}

/// Distance of the line through `a` and `b` from O.
fn line_distance(a: Point2, b: Point2) -> f64 {
    cross(a.coords, b - a).abs() / dist(a, b)
}

/// Lays the cable from `f` over the convex polygon `poly` (CCW) to `e`, all in the body frame.
pub fn lay(poly: &[Point2], f: Point2, e: Point2) -> Lay {
    let (mut tf, mut te) = (0, 0);
    for (i, &v) in poly.iter().enumerate() {
        // The F tangent is the counter-clockwise-most vertex seen from F, the E tangent the
        // clockwise-most seen from E.
        if cross(poly[tf] - f, v - f) > 0.0 {
            tf = i;
        }
        if cross(poly[te] - e, v - e) < 0.0 {
            te = i;
        }
    }
    let mut chain = 0.0;
    let mut i = te;
    while i != tf {
        let next = (i + 1) % poly.len();
        chain += dist(poly[i], poly[next]);
        i = next;
    }
    Lay {
        length: dist(f, poly[tf]) + chain + dist(poly[te], e),
        p_f: line_distance(f, poly[tf]),
        p_e: line_distance(poly[te], e),
    }
}

/// The exported polygon of `profile` (default chord tolerance).
pub fn polygon(profile: &Profile) -> Vec<Point2> {
    outline::close(profile).polyline(0.005).vertices
}

/// Lays the cable at joint angle `theta`.
pub fn lay_at(poly: &[Point2], profile: &Profile, theta: f64) -> Lay {
    let d = &profile.design;
    lay(poly, rot_ccw(d.f, theta), rot_ccw(d.e, theta))
}

/// The true length error at `substeps` angles per solver step, θ = 0 first.
pub fn curve(profile: &Profile, substeps: usize) -> Vec<(f64, f64)> {
    let poly = polygon(profile);
    let n = profile.options.steps * substeps;
    let base = lay_at(&poly, profile, 0.0).length;
    (0..=n)
        .map(|i| {
            let theta = profile.design.range * i as f64 / n as f64;
            let l = lay_at(&poly, profile, theta).length;
            (theta, l + profile.design.r1 * theta - base)
        })
        .collect()
}

/// The signed error of largest magnitude over the curve.
pub fn peak(profile: &Profile, substeps: usize) -> f64 {
    curve(profile, substeps)
        .into_iter()
        .map(|(_, e)| e)
        .fold(0.0, |a, b| if b.abs() > a.abs() { b } else { a })
}
