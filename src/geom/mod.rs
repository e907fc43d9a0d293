//! Small 2D geometry: points, vectors, rotations, line intercepts and tangents.
//!
//! Takes and gives millimetres and radians. `Point2` and `Vec2` are different types
//! (point − point = vector; there is no point + point), as in kurbo. No I/O here.

pub mod format;

/// A position in the plane (mm).
pub type Point2 = nalgebra::Point2<f64>;
/// A displacement in the plane (mm).
pub type Vec2 = nalgebra::Vector2<f64>;

/// The origin O, the axis of the noncircular pulley.
pub fn origin() -> Point2 {
    Point2::origin()
}

/// Precomputed rotation by a fixed angle; reused across many points of one step.
#[derive(Clone, Copy, Debug)]
pub struct Rotation {
    cos: f64,
    sin: f64,
}

impl Rotation {
    /// Clockwise rotation by `angle` (radians) about O.
    pub fn cw(angle: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        Rotation { cos, sin }
    }

    /// Counter-clockwise rotation by `angle` (radians) about O.
    pub fn ccw(angle: f64) -> Self {
        Rotation::cw(-angle)
    }

    /// `rot_cw(p, a) = (cos a·px + sin a·py, −sin a·px + cos a·py)` (ALGORITHM.md).
    pub fn apply(&self, p: Point2) -> Point2 {
        Point2::new(
            self.cos * p.x + self.sin * p.y,
            -self.sin * p.x + self.cos * p.y,
        )
    }
}

/// Rotates `p` clockwise by `angle` about O.
pub fn rot_cw(p: Point2, angle: f64) -> Point2 {
    Rotation::cw(angle).apply(p)
}

/// Rotates `p` counter-clockwise by `angle` about O.
pub fn rot_ccw(p: Point2, angle: f64) -> Point2 {
    Rotation::ccw(angle).apply(p)
}

/// z component of the cross product `a × b`.
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Signed angle from `from` to `to` in (−π, π]; positive is counter-clockwise.
pub fn signed_angle(from: Vec2, to: Vec2) -> f64 {
    cross(from, to).atan2(from.dot(&to))
}

/// Wraps an angle into (−π, π].
pub fn wrap_pi(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w == -PI { PI } else { w }
}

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

/// Distance between two points.
pub fn dist(a: Point2, b: Point2) -> f64 {
    (b - a).norm()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Asserts |a − b| ≤ tol, printing both values and the difference.
    macro_rules! assert_near {
        ($a:expr, $b:expr, $tol:expr) => {{
            let (a, b, tol): (f64, f64, f64) = ($a, $b, $tol);
            assert!(
                (a - b).abs() <= tol,
                "assert_near failed: {} = {a:.12}, {} = {b:.12}, diff {:.3e} > tol {tol:.1e}",
                stringify!($a),
                stringify!($b),
                (a - b).abs()
            );
        }};
    }
    pub(crate) use assert_near;

    #[test]
    fn rotations_are_inverse_and_clockwise() {
        let p = Point2::new(0.0, 10.0);
        let q = rot_cw(p, std::f64::consts::FRAC_PI_2);
        assert_near!(q.x, 10.0, 1e-12);
        assert_near!(q.y, 0.0, 1e-12);
        let back = rot_ccw(q, std::f64::consts::FRAC_PI_2);
        assert_near!(back.x, p.x, 1e-12);
        assert_near!(back.y, p.y, 1e-12);
    }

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

    #[test]
    fn signed_angle_sign() {
        let a = Vec2::new(1.0, 0.0);
        assert!(signed_angle(a, Vec2::new(0.0, 1.0)) > 0.0);
        assert!(signed_angle(a, Vec2::new(0.0, -1.0)) < 0.0);
    }
}
