//! The partner transform: a partner cable as the standard design problem, and back.
//!
//! Mirror M: (x, y) → (−x, y). The partner's geometry at its clockwise turn θ is the mirror of
//! the standard geometry at the clockwise turn ψ = Θ − θ, when the partner's outline at θ = 0 is
//! Q = M(R_cw(Θ)·P), P the standard outline in its body frame, and the standard pins are the
//! mirrored partner pins: R_cw(θ)·M = M·R_ccw(θ), so R_cw(θ)·Q = M·R_cw(Θ − θ)·P. Lengths are
//! kept by M, hence L_p(θ) = L_std(Θ − θ) and the partner's error (route change less r1·θ)
//! is e_p(θ) = e_std(Θ − θ) − e_std(Θ).
//!
//! Takes and gives mm and radians. M reverses orientation, so every closed curve mapped here is
//! also reversed to stay counter-clockwise.

use crate::cable::CurvePoint;
use crate::geom::{Contour, Point2, rot_cw};
use crate::model::Design;
pub use crate::model::partner::{mirror, mirror_guide, mirror_guides, standard_design};

/// A point of the standard body frame in the partner's body frame at θ = 0: M(R_cw(Θ)·p).
pub fn to_partner(p: Point2, range: f64) -> Point2 {
    mirror(rot_cw(p, range))
}

/// A closed counter-clockwise polygon of the standard frame in the partner's frame, still
/// counter-clockwise (reversed).
pub fn polygon_to_partner(points: &[Point2], range: f64) -> Vec<Point2> {
    points.iter().rev().map(|&p| to_partner(p, range)).collect()
}

/// A counter-clockwise contour of the standard frame in the partner's frame, still
/// counter-clockwise: reversing a segment negates its bulge and mirroring negates it again, so
/// the segment from M(v₍ᵢ₊₁₎) to M(vᵢ) keeps vᵢ's bulge.
/// Each segment keeps its tag.
pub fn contour_to_partner<T: Clone>(c: &Contour<T>, range: f64) -> Contour<T> {
    let mut out = Contour::with_capacity(c.len());
    for i in (0..c.len()).rev() {
        out.push(
            to_partner(c.points[c.next(i)], range),
            c.bulges[i],
            c.tags[i].clone(),
        );
    }
    out
}

/// The partner's true error curve from the standard one, sampled evenly over the range (θ = 0
/// first, the curve's last angle its end): e_p(θ) = e_std(Θ − θ) − e_std(Θ).
pub fn partner_curve(standard: &[CurvePoint]) -> Vec<CurvePoint> {
    let last = standard.last().copied().unwrap_or_default();
    standard
        .iter()
        .rev()
        .map(|p| CurvePoint {
            angle: crate::geom::format::norm_zero(last.angle - p.angle).max(0.0),
            error: p.error - last.error,
        })
        .collect()
}

/// The turn of the pulley over the joint range, by which the standard outline is turned into
/// the partner's frame.
pub fn pulley_turn(design: &Design) -> f64 {
    design.turn()
}

/// The signed point of largest magnitude of a curve.
pub fn peak(curve: &[CurvePoint]) -> CurvePoint {
    curve
        .iter()
        .copied()
        .fold(CurvePoint::default(), |best, p| {
            if p.error.abs() > best.error.abs() {
                p
            } else {
                best
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn the_partner_at_theta_is_the_mirrored_standard_at_range_less_theta() {
        let range = 1.3;
        let p = Point2::new(3.0, 7.0);
        for theta in [0.0, 0.4, 1.3] {
            let partner = rot_cw(to_partner(p, range), theta);
            let standard = mirror(rot_cw(p, range - theta));
            assert_near!((partner - standard).norm(), 0.0, 1e-12);
        }
    }

    #[test]
    fn contours_stay_counter_clockwise_with_their_area() {
        let c = Contour::circle(Point2::new(2.0, 1.0), 3.0);
        let m = contour_to_partner(&c, 0.7);
        assert_near!(m.area(), c.area(), 1e-9);
        let centre = to_partner(Point2::new(2.0, 1.0), 0.7);
        for q in m.flatten(0.01).points {
            assert_near!((q - centre).norm(), 3.0, 1e-9);
        }
    }

    #[test]
    fn the_curve_runs_the_other_way_from_zero() {
        let curve: Vec<CurvePoint> = [0.0, 0.1, 0.3]
            .iter()
            .enumerate()
            .map(|(k, &e)| CurvePoint {
                angle: k as f64 * 0.5,
                error: e,
            })
            .collect();
        let p = partner_curve(&curve);
        let got: Vec<(f64, f64)> = p.iter().map(|c| (c.angle, c.error)).collect();
        assert_eq!(got.len(), 3);
        assert_near!(got[0].1, 0.0, 1e-15);
        assert_near!(got[1].1, 0.1 - 0.3, 1e-15);
        assert_near!(got[2].1, -0.3, 1e-15);
        assert_near!(got[2].0, 1.0, 1e-15);
        assert_near!(peak(&p).error, -0.3, 1e-15);
    }
}
