//! Points and vectors of the plane, and the products between them.
//!
//! `Point2` and `Vec2` are different nalgebra types: point − point = vector, point + vector =
//! point, and there is no point + point.

/// A position in the plane (mm).
pub type Point2 = nalgebra::Point2<f64>;
/// A displacement in the plane (mm).
pub type Vec2 = nalgebra::Vector2<f64>;

/// The origin O, the axis of the noncircular pulley.
pub fn origin() -> Point2 {
    Point2::origin()
}

/// z component of the cross product `a × b` (> 0 when `b` lies counter-clockwise of `a`).
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Left normal of `v` (`v` rotated by +90°).
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// Distance between two points.
pub fn dist(a: Point2, b: Point2) -> f64 {
    (b - a).norm()
}
