//! Angle conventions: one polar angle with one range, and explicit wraps into either range.
//!
//! `angle_of` is the polar angle of a vector in (−π, π] (`atan2`), used everywhere an angle is
//! read off a vector. A caller that wants the turn [0, 2π) instead says so with `wrap_tau`; a
//! difference of angles goes back into (−π, π] with `wrap_pi`.

use super::point::{Vec2, cross};
use std::f64::consts::{PI, TAU};

/// Polar angle of `v` in (−π, π], counter-clockwise from +x (`atan2(y, x)`).
pub fn angle_of(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

/// Signed angle from `from` to `to` in (−π, π]; positive is counter-clockwise.
pub fn signed_angle(from: Vec2, to: Vec2) -> f64 {
    cross(from, to).atan2(from.dot(&to))
}

/// Wraps an angle into (−π, π].
pub fn wrap_pi(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w == -PI { PI } else { w }
}

/// Wraps an angle into [0, 2π) (a polar angle measured as a turn from +x).
pub fn wrap_tau(a: f64) -> f64 {
    a.rem_euclid(TAU)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn signed_angle_sign() {
        let a = Vec2::new(1.0, 0.0);
        assert!(signed_angle(a, Vec2::new(0.0, 1.0)) > 0.0);
        assert!(signed_angle(a, Vec2::new(0.0, -1.0)) < 0.0);
    }

    #[test]
    fn ranges() {
        assert_eq!(angle_of(Vec2::new(-1.0, 0.0)), PI);
        assert_near!(angle_of(Vec2::new(0.0, -1.0)), -PI / 2.0, 0.0);
        assert_near!(wrap_tau(angle_of(Vec2::new(0.0, -1.0))), 1.5 * PI, 0.0);
        assert_eq!(wrap_pi(-PI), PI);
        assert_near!(wrap_pi(3.0 * PI / 2.0), -PI / 2.0, 1e-15);
        assert_eq!(wrap_tau(TAU), 0.0);
    }
}
