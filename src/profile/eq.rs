//! The paper's equations that stand on their own, one function each (docs/method.md#one-step).
//!
//! Pure functions of points and lengths (mm, radians). The step loop in `paper.rs` calls them.

use crate::geom::eps;
use crate::geom::{Point2, dist};

/// l_OPcp: distance from O of the intersection of line F P_{n−1} with the ray at polar angle
/// 90° + Δθ, where P_{n−1} = (0, y_prev), from cos Δθ and sin Δθ (computed once per run).
/// ∞ when the ray misses the line.
pub fn l_opcp(f: Point2, y_prev: f64, cos_dtheta: f64, sin_dtheta: f64) -> f64 {
    let a = -f.x;
    let den = a * cos_dtheta + (y_prev - f.y) * sin_dtheta;
    if den <= 0.0 {
        return f64::INFINITY;
    }
    let l = y_prev * a / den;
    if l > 0.0 { l } else { f64::INFINITY }
}

/// Left side of equation 12: |F − (0, y)| + |(0, y) − P'|.
pub fn cable_via_axis(f: Point2, p: Point2, y: f64) -> f64 {
    let on_axis = Point2::new(0.0, y);
    dist(f, on_axis) + dist(on_axis, p)
}

/// Upper root y of equation 12, |F − (0, y)| + |(0, y) − P'| = T, for F left of the y axis and
/// P' right of it. `None` when T is below the minimum |F P'| (no root).
///
/// Closed form: squaring twice turns the ellipse (foci F, P') cut with x = 0 into a quadratic in
/// y; its larger root is then polished with Newton steps on the unsquared equation.
pub fn ellipse_axis_root(f: Point2, p: Point2, t: f64) -> Option<f64> {
    if t < dist(f, p) {
        return None;
    }
    let d = p.y - f.y;
    let k = p.x * p.x + p.y * p.y - f.x * f.x - f.y * f.y;
    let t2 = t * t;
    let qa = 4.0 * (t2 - d * d);
    let qb = -8.0 * t2 * p.y + 4.0 * d * (t2 + k);
    let qc = 4.0 * t2 * (p.x * p.x + p.y * p.y) - (t2 + k) * (t2 + k);
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0);
    let mut y = (-qb + disc.sqrt()) / (2.0 * qa);
    for _ in 0..3 {
        let g = cable_via_axis(f, p, y) - t;
        let slope =
            (y - f.y) / dist(f, Point2::new(0.0, y)) + (y - p.y) / dist(p, Point2::new(0.0, y));
        // Near the minimum the slope vanishes and the quadratic root is already the best answer.
        if slope.abs() < eps::FLAT_SLOPE {
            break;
        }
        y -= g / slope;
    }
    Some(y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{tests::assert_near, y_intercept};

    /// Brute force: bisection on [y_min, y_min + 1000] for the upper root.
    fn bisect_upper_root(f: Point2, p: Point2, t: f64) -> f64 {
        let y_min = y_intercept(f, p).expect("not vertical");
        let (mut lo, mut hi) = (y_min, y_min + 1000.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if cable_via_axis(f, p, mid) < t {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    #[test]
    fn ellipse_root_matches_bisection() {
        let f = Point2::new(-45.0, 2.0);
        for (px, py) in [(0.48, 27.89), (0.1, 14.9), (3.0, 20.0), (0.01, 30.0)] {
            let p = Point2::new(px, py);
            let base = dist(f, p);
            for extra in [1e-9, 1e-6, 1e-3, 0.1, 2.0, 20.0] {
                let t = base + extra;
                let y = ellipse_axis_root(f, p, t).expect("has a root");
                assert_near!(y, bisect_upper_root(f, p, t), 1e-7);
                assert_near!(cable_via_axis(f, p, y), t, 1e-9);
            }
        }
    }

    #[test]
    fn no_root_below_the_minimum() {
        let f = Point2::new(-45.0, 2.0);
        let p = Point2::new(0.5, 27.0);
        assert!(ellipse_axis_root(f, p, dist(f, p) - 1e-6).is_none());
    }

    #[test]
    fn minimum_of_the_left_side_is_at_the_intercept() {
        let f = Point2::new(-45.0, 2.0);
        let p = Point2::new(0.5, 27.0);
        let b_l = y_intercept(f, p).expect("not vertical");
        assert_near!(cable_via_axis(f, p, b_l), dist(f, p), 1e-12);
        assert!(cable_via_axis(f, p, b_l + 0.01) > dist(f, p));
        assert!(cable_via_axis(f, p, b_l - 0.01) > dist(f, p));
    }

    #[test]
    fn l_opcp_is_the_ray_intersection() {
        let f = Point2::new(-45.0, 2.0);
        let dtheta = 1f64.to_radians();
        let y_prev = 27.9;
        let expected = crate::geom::ray_line_distance(
            std::f64::consts::FRAC_PI_2 + dtheta,
            f,
            Point2::new(0.0, y_prev),
        )
        .expect("hit");
        assert_near!(
            l_opcp(f, y_prev, dtheta.cos(), dtheta.sin()),
            expected,
            1e-12
        );
        // A ray parallel to the line or pointing away: no bound.
        let steep = 80f64.to_radians();
        assert!(l_opcp(Point2::new(-45.0, 100.0), 27.9, steep.cos(), steep.sin()).is_infinite());
    }
}
