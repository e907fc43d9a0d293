//! Rotations about O.
//!
//! A rotation is nalgebra's `UnitComplex` (cos a + i·sin a); applying it to a point is one
//! complex product, (c·x − s·y, s·x + c·y). The pulley turns clockwise, so the constructors say
//! the direction: `rotation_cw(a)` is `UnitComplex::new(−a)`.

use super::point::Point2;

/// A rotation about O, precomputed once and reused across many points (`rot * p`).
pub type Rotation = nalgebra::UnitComplex<f64>;

/// Clockwise rotation by `angle` (radians) about O:
/// `(x, y) ↦ (cos a·x + sin a·y, −sin a·x + cos a·y)`.
pub fn rotation_cw(angle: f64) -> Rotation {
    Rotation::new(-angle)
}

/// Counter-clockwise rotation by `angle` (radians) about O.
pub fn rotation_ccw(angle: f64) -> Rotation {
    Rotation::new(angle)
}

/// Rotates `p` clockwise by `angle` about O.
pub fn rot_cw(p: Point2, angle: f64) -> Point2 {
    rotation_cw(angle) * p
}

/// Rotates `p` counter-clockwise by `angle` about O.
pub fn rot_ccw(p: Point2, angle: f64) -> Point2 {
    rotation_ccw(angle) * p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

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

    /// The complex product is the written-out formula bit for bit (sin is odd, cos even, and
    /// c·x − (−s)·y is c·x + s·y exactly), so the rotation keeps outputs byte-identical.
    #[test]
    fn product_is_the_formula_bit_for_bit() {
        let p = Point2::new(12.345678901234, -7.654321098765);
        for k in 0..2000 {
            let a = -7.0 + k as f64 * 0.00713;
            let (s, c) = a.sin_cos();
            let cw = Point2::new(c * p.x + s * p.y, -s * p.x + c * p.y);
            assert_eq!(rot_cw(p, a), cw, "cw at {a}");
            let (s, c) = (-a).sin_cos();
            let ccw = Point2::new(c * p.x + s * p.y, -s * p.x + c * p.y);
            assert_eq!(rot_ccw(p, a), ccw, "ccw at {a}");
        }
    }
}
