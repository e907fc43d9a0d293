//! Straight lines through two points: where they cross the y axis and a ray from O, and how far
//! a point is from a segment or an open polyline.

use super::point::{Point2, Vec2, cross};

/// y value at x = 0 of the line through `a` and `b`; `None` when the line is vertical.
pub fn y_intercept(a: Point2, b: Point2) -> Option<f64> {
    let dx = b.x - a.x;
    if dx == 0.0 {
        return None;
    }
    Some(a.y - a.x * (b.y - a.y) / dx)
}

/// Intersection of the line through `a` and `b` with the ray from O at polar angle `phi`,
/// as a distance from O. `None` when the ray misses the line (parallel or behind O).
pub fn ray_line_distance(phi: f64, a: Point2, b: Point2) -> Option<f64> {
    let dir = Vec2::new(phi.cos(), phi.sin());
    let along = b - a;
    let den = cross(dir, along);
    if den == 0.0 {
        return None;
    }
    let t = cross(a.coords, along) / den;
    (t > 0.0).then_some(t)
}

/// Distance from `p` to the segment `a`–`b` (to `a` when the segment has no length).
pub fn segment_distance(p: Point2, a: Point2, b: Point2) -> f64 {
    let u = b - a;
    let len2 = u.dot(&u);
    let t = if len2 > 0.0 {
        ((p - a).dot(&u) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + u * t)).norm()
}

/// Distance from `p` to the open polyline `points` (∞ with fewer than two points).
pub fn polyline_distance(p: Point2, points: &[Point2]) -> f64 {
    points
        .windows(2)
        .map(|w| segment_distance(p, w[0], w[1]))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn y_intercept_of_a_line() {
        let a = Point2::new(-2.0, 1.0);
        let b = Point2::new(2.0, 3.0);
        assert_near!(y_intercept(a, b).expect("not vertical"), 2.0, 1e-12);
        assert!(y_intercept(a, Point2::new(-2.0, 5.0)).is_none());
    }

    #[test]
    fn ray_meets_line() {
        // Horizontal line y = 5, ray at 45°: hits at (5, 5), distance 5√2.
        let d = ray_line_distance(
            std::f64::consts::FRAC_PI_4,
            Point2::new(-10.0, 5.0),
            Point2::new(10.0, 5.0),
        );
        assert_near!(d.expect("hit"), 50f64.sqrt(), 1e-12);
        // Ray pointing away from the line.
        let miss = ray_line_distance(
            -std::f64::consts::FRAC_PI_2,
            Point2::new(-10.0, 5.0),
            Point2::new(10.0, 5.0),
        );
        assert!(miss.is_none());
    }
}
