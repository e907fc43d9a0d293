//! Angles of pin E's tangent lines: the normal angle of a tangent near a known one, kept in the
//! range the envelope law works in, and a fast atan2 for the search's screening (its error
//! bound stated).

use crate::geom::eps;
use crate::geom::{Vec2, angle_of};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// The angle E-side normals are taken near (within π): φ_E + π/4.
pub(super) fn e_near(phi_e: f64) -> f64 {
    phi_e + FRAC_PI_2 * 0.5
}

/// Fixed-frame angle within π of `near` of the body-frame unit normal `normal` of the body
/// turned clockwise by `theta`.
pub(super) fn fixed_angle(normal: Vec2, theta: f64, near: f64) -> f64 {
    let fixed = angle_of(normal) - theta;
    near + rem_tau(fixed - near + PI) - PI
}

/// `e_tangent`'s fixed-frame normal, from `e_unit_normal`'s normal at `theta`.
pub fn e_normal_angle(normal: Vec2, theta: f64, phi_e: f64) -> f64 {
    fixed_angle(normal, theta, e_near(phi_e))
}

/// Largest error of `atan2_rough` as an angle (radians), with room for rounding: the
/// approximation's error is below 0.0039 rad (tested in `atan2_rough_error`).
pub const ATAN2_ROUGH_ERROR: f64 = 0.005;

/// atan2(y, x) to within `ATAN2_ROUGH_ERROR` as an angle (the result may be on the other side
/// of ±π): atan t ≈ t·(π/4 + 0.273·(1 − t)) on [0, 1] (Rajan et al., "Efficient
/// approximations for the arctangent function", IEEE Signal Processing Magazine 23(3), 2006),
/// reflected into the octants. NaN at (0, 0).
pub fn atan2_rough(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let (t, steep) = if ax >= ay {
        (ay / ax, false)
    } else {
        (ax / ay, true)
    };
    let mut a = t * (FRAC_PI_2 * 0.5 + 0.273 * (1.0 - t));
    if steep {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    if y < 0.0 { -a } else { a }
}

/// An angle below which `e_normal_angle(normal, theta, phi_e) + theta` certainly lies, when
/// the rough arctangent can tell (else NaN): the same sum with `atan2_rough`, plus its error.
/// Where the remainder in `fixed_angle` is within 2·ATAN2_ROUGH_ERROR of its wrap (0 or 2π),
/// the rough and exact angles might wrap differently, so nothing is claimed.
pub fn e_body_normal_above(normal: Vec2, theta: f64, phi_e: f64) -> f64 {
    let near = e_near(phi_e);
    let r = rem_tau(atan2_rough(normal.y, normal.x) - theta - near + PI);
    let m = ATAN2_ROUGH_ERROR;
    if (2.0 * m..=TAU - 2.0 * m).contains(&r) {
        near + r - PI + theta + m + eps::ANGLE_ROUNDING
    } else {
        f64::NAN
    }
}

/// `x.rem_euclid(TAU)`, bit for bit, without the division when |x| < 2π (where `x % TAU` is
/// `x` itself, so the remainder is x or x + 2π).
pub(super) fn rem_tau(x: f64) -> f64 {
    if (0.0..TAU).contains(&x) {
        x
    } else if x > -TAU && x < 0.0 {
        x + TAU
    } else {
        x.rem_euclid(TAU)
    }
}
