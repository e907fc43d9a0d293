//! Where a line or a circle meets a circle.
//!
//! Takes and gives millimetres. A near miss (within `eps::NEAR_MISS` × r² in the squared
//! quantities of the formula) counts as tangent, so that curves built to touch do meet.

use super::eps;
use super::point::{Point2, Vec2};

/// Intersections of the line p + t·u (u unit) with a circle; a near miss counts as tangent.
pub fn line_circle(p: Point2, u: Vec2, c: Point2, r: f64) -> [Option<Point2>; 2] {
    let w = p - c;
    let b = w.dot(&u);
    let disc = b * b - (w.norm_squared() - r * r);
    if disc < -eps::NEAR_MISS * r * r {
        return [None, None];
    }
    let root = disc.max(0.0).sqrt();
    [Some(p + u * (-b - root)), Some(p + u * (-b + root))]
}

/// Intersections of two circles; a near miss counts as tangent.
pub fn circle_circle(c1: Point2, r1: f64, c2: Point2, r2: f64) -> [Option<Point2>; 2] {
    let between = c2 - c1;
    let dist = between.norm();
    if dist < eps::DIVISOR {
        return [None, None];
    }
    let along = (dist * dist + r1 * r1 - r2 * r2) / (2.0 * dist);
    let h2 = r1 * r1 - along * along;
    if h2 < -eps::NEAR_MISS * r1 * r1 {
        return [None, None];
    }
    let h = h2.max(0.0).sqrt();
    let ex = between / dist;
    let base = c1 + ex * along;
    let ey = Vec2::new(-ex.y, ex.x);
    [Some(base + ey * h), Some(base - ey * h)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// The unit circle meets y = 0.6 at (±0.8, 0.6), and the unit circle about (1, 1)
    /// at (1, 0) and (0, 1); a line 1e−14 outside the circle still touches it.
    #[test]
    fn meeting_points() {
        let o = Point2::origin();
        let [a, b] = line_circle(Point2::new(-5.0, 0.6), Vec2::new(1.0, 0.0), o, 1.0);
        let (a, b) = (a.expect("meets"), b.expect("meets"));
        assert_near!(a.x, -0.8, 1e-12);
        assert_near!(b.x, 0.8, 1e-12);
        let [p, q] = circle_circle(o, 1.0, Point2::new(1.0, 1.0), 1.0);
        let (p, q) = (p.expect("meets"), q.expect("meets"));
        assert_near!(p.x.min(q.x), 0.0, 1e-12);
        assert_near!(p.x.max(q.x), 1.0, 1e-12);
        assert_near!(p.coords.norm(), 1.0, 1e-12);
        let touching = line_circle(Point2::new(0.0, 1.0 + 1e-14), Vec2::new(1.0, 0.0), o, 1.0);
        assert!(touching[0].is_some());
        let missing = line_circle(Point2::new(0.0, 1.1), Vec2::new(1.0, 0.0), o, 1.0);
        assert_eq!(missing, [None, None]);
        assert_eq!(circle_circle(o, 1.0, o, 2.0), [None, None]);
    }
}
