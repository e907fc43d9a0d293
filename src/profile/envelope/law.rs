//! The design law of the envelope method: which F-side cable line the profile must give at each
//! joint angle, and the length error that law leaves.
//!
//! Takes a `Design` and the exported Arc BC; gives, at any joint angle θ, the E-side cable line
//! (p_E), the lowest admissible F-side line (p_low, the tangent from F to Arc BC) and the design
//! line p = max(p_E − r1, p_low) with its body-frame normal φ_b. The total length error of a
//! convex pulley turning clockwise grows at r1 + p_F − p_E (the rate law), so along the design
//! line it grows only where the law is *forced* (p_low > p_E − r1), at rate p_low − p_E + r1. Its
//! integral over the joint range is E1.
//!
//! Two more cases leave an error no Arc AB can change:
//! - *blocked*: the design line's body normal is below ψ_B, the normal of Arc BC at B. Arc AB has
//!   only normals above ψ_B (the outline is convex), so the F cable lies on B or on Arc BC and
//!   p_F = p_low; the error changes at r1 + p_low − p_E, of either sign;
//! - *unreachable*: p_E − r1 > |F| (no line through F is that far from O); the line is held at
//!   |F| and the error falls at r1 + |F| − p_E.

use super::support::{ArcPolygon, ArcSupport, Tangent, Touch};
use crate::geom::eps;
use crate::geom::{Point2, Vec2, angle_of, rotation_ccw, wrap_tau};
use crate::model::Design;
use crate::profile::ArcBc;

/// The cable lines of the law at one joint angle (fixed frame unless said).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawPoint {
    pub theta: f64,
    /// The E-side cable line; `normal` is fixed-frame.
    pub e: Tangent,
    /// The lowest F-side line that does not cut Arc BC; `normal` is fixed-frame.
    pub low: Tangent,
    /// Distance from O of the F cable line the profile gives (mm): the design line, or p_low
    /// where blocked.
    pub p: f64,
    /// Fixed-frame normal of that line through F.
    pub phi: f64,
    /// p_low − (p_E − r1): > 0 where the law is forced.
    pub forced_by: f64,
    /// (p_E − r1) − |F|: > 0 where the law is unreachable.
    pub unreachable_by: f64,
    /// ψ_B − body normal of the design line: > 0 where the law is blocked.
    pub blocked_by: f64,
    /// r1 + p − p_E (mm per radian).
    pub rate: f64,
}

impl LawPoint {
    /// Body-frame normal of the F cable line, φ_b = φ + θ.
    pub fn body_normal(&self) -> f64 {
        self.phi + self.theta
    }

    /// Body-frame normal of the E-side cable line.
    pub fn e_body_normal(&self) -> f64 {
        self.e.normal + self.theta
    }

    /// Neither forced, blocked nor unreachable: the profile follows p = p_E − r1.
    pub fn free(&self) -> bool {
        self.forced_by < 0.0 && self.unreachable_by < 0.0 && self.blocked_by < 0.0
    }

    /// The functions whose sign changes are the kinks of `rate`.
    pub fn kinks(&self) -> [f64; 3] {
        [self.forced_by, self.unreachable_by, self.blocked_by]
    }

    /// y value at x = 0 of a fixed-frame line through F with normal `phi` and distance `p`.
    pub fn y_intercept(p: f64, phi: f64) -> f64 {
        p / phi.sin()
    }
}

/// Why the law has no value at some angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LawError {
    /// No tangent from E: E is inside the hull of Arc BC and O.
    PinE,
    /// No tangent from F.
    PinF,
}

/// s·ρ of a guide (0 for a point pin).
fn offset(guide: Option<crate::model::guide::Guide>) -> f64 {
    guide.map_or(0.0, |g| g.sense.sign() * g.wrap_radius)
}

/// The law of one design.
#[derive(Clone, Debug)]
pub struct Law {
    /// The continuous Arc BC (the curvature diagnostic, ψ_B, B).
    pub arc: ArcSupport,
    /// Arc BC as exported (the law's tangents).
    exported: ArcPolygon,
    f: Point2,
    e: Point2,
    /// Signed offsets s·ρ of the guide circles at F and E (0 for point pins): a line tangent to
    /// a guide has moment arm n·P − s·ρ (PHYSICS.md "Guides").
    f_offset: f64,
    e_offset: f64,
    /// The rate the pulley must take up per radian of its turn, r1/k (`Design::rate`): "r1"
    /// in the formulas here.
    r1: f64,
    f_norm: f64,
    phi_f: f64,
    /// E's polar angle, `angle_of(e)`.
    phi_e: f64,
}

impl Law {
    /// The law against `arc_bc`, the Arc BC the part is cut with.
    pub fn new(design: &Design, arc_bc: &ArcBc) -> Self {
        Law {
            arc: ArcSupport::new(design),
            exported: ArcPolygon::new(&arc_bc.points, design.span),
            f: design.f,
            e: design.e,
            f_offset: offset(design.guides.f),
            e_offset: offset(design.guides.e),
            r1: design.rate(),
            f_norm: design.f.coords.norm(),
            // F is left of O: its polar angle is taken in (π/2, 3π/2), not across ±π.
            phi_f: wrap_tau(angle_of(design.f.coords)),
            phi_e: angle_of(design.e.coords),
        }
    }

    /// The law at joint angle `theta`, against the exported Arc BC.
    pub fn at(&self, theta: f64) -> Result<LawPoint, LawError> {
        let turn = rotation_ccw(theta);
        let e = self
            .exported
            .e_tangent(self.e, self.e_offset, theta, &turn, self.phi_e)
            .ok_or(LawError::PinE)?;
        let low = self
            .exported
            .f_tangent(self.f, self.f_offset, theta, &turn, self.phi_f)
            .ok_or(LawError::PinF)?;
        Ok(self.point(theta, e, low))
    }

    /// The E side of `at(theta)` alone, for a sampling that reads the F side only at some
    /// angles and the E side only for its largest body normal (`settle_e_normals`): `theta`,
    /// `e.touch` and `low.touch` are `at`'s and so is the error (both tangents are walked to as
    /// `at` does, so later calls find the same tangent vertices); every other field is NaN, and
    /// the E line's body-frame unit normal comes beside, for `settle_e_normals`.
    pub fn e_only_at(&self, theta: f64) -> Result<(LawPoint, Vec2), LawError> {
        let turn = rotation_ccw(theta);
        let (normal, e_touch) = self
            .exported
            .e_unit_normal(self.e, self.e_offset, &turn)
            .ok_or(LawError::PinE)?;
        let touch = self
            .exported
            .f_touch(self.f, self.f_offset, &turn)
            .ok_or(LawError::PinF)?;
        let unknown = |touch| Tangent {
            normal: f64::NAN,
            p: f64::NAN,
            touch,
        };
        let point = LawPoint {
            theta,
            e: unknown(e_touch),
            low: unknown(touch),
            p: f64::NAN,
            phi: f64::NAN,
            forced_by: f64::NAN,
            unreachable_by: f64::NAN,
            blocked_by: f64::NAN,
            rate: f64::NAN,
        };
        Ok((point, normal))
    }

    /// Gives `points[k]` (an `e_only_at` point with E unit normal `normal`, for each `(k,
    /// normal)` of `deferred`) `at`'s E normal, bit for bit, unless its body normal is
    /// certainly below the largest body normal of the other points (which `f64::max` folds
    /// skip while NaN): then the largest E body normal over `points` is `at`'s.
    pub fn settle_e_normals(&self, points: &mut [LawPoint], deferred: &[(usize, Vec2)]) {
        let known = points
            .iter()
            .map(LawPoint::e_body_normal)
            .fold(f64::NEG_INFINITY, f64::max);
        for &(k, normal) in deferred {
            let theta = points[k].theta;
            // False when the bound is NaN (nothing certain).
            let below = super::angles::e_body_normal_above(normal, theta, self.phi_e) < known;
            if !below {
                points[k].e.normal = super::angles::e_normal_angle(normal, theta, self.phi_e);
            }
        }
    }

    /// The law at `theta` against the continuous Arc BC (smooth in θ, for derivatives).
    pub fn at_continuous(&self, theta: f64) -> Result<LawPoint, LawError> {
        let e = self
            .arc
            .e_tangent(self.e, self.e_offset, theta)
            .ok_or(LawError::PinE)?;
        let low = self
            .arc
            .f_tangent(self.f, self.f_offset, theta)
            .ok_or(LawError::PinF)?;
        Ok(self.point(theta, e, low))
    }

    /// Normal of the F-side line at distance `p` tangent to guide F (through F for a point
    /// pin), passing over the top: n·F − s·ρ = p, so φ_F − acos((p + s·ρ)/|F|).
    fn normal_at(&self, p: f64) -> f64 {
        self.phi_f - ((p + self.f_offset) / self.f_norm).clamp(-1.0, 1.0).acos()
    }

    /// The farthest F-side line from O that guide F allows: |F| − s·ρ.
    fn p_max(&self) -> f64 {
        self.f_norm - self.f_offset
    }

    fn point(&self, theta: f64, e: Tangent, low: Tangent) -> LawPoint {
        let target = e.p - self.r1;
        let design = target.max(low.p).min(self.p_max());
        let design_normal = self.normal_at(design);
        let blocked_by = self.arc.psi_b() - (design_normal + theta);
        let (p, phi) = if blocked_by > 0.0 {
            (low.p, self.normal_at(low.p))
        } else {
            (design, design_normal)
        };
        LawPoint {
            theta,
            e,
            low,
            p,
            phi,
            forced_by: low.p - target,
            unreachable_by: target - self.p_max(),
            blocked_by,
            rate: self.r1 + p - e.p,
        }
    }

    /// The lowest F-side line in the fixed frame, its y value at x = 0.
    pub fn low_y_intercept(&self, point: &LawPoint) -> f64 {
        LawPoint::y_intercept(point.low.p, point.low.normal)
    }

    /// Index on the discretised Arc BC (N segments) nearest to the E contact.
    pub fn e_index(&self, point: &LawPoint, n: usize) -> usize {
        match point.e.touch {
            Touch::CornerC | Touch::Axis => 0,
            Touch::CornerB => n,
            Touch::Arc(beta) => {
                let j = (beta / self.arc.span() * n as f64).round();
                (j.max(0.0) as usize).min(n)
            }
        }
    }
}

/// Three-point Gauss–Legendre rule on [a, b] for two integrands at once (exact for polynomials
/// of degree 5).
pub fn gauss3(a: f64, b: f64, f: impl Fn(f64) -> (f64, f64)) -> (f64, f64) {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let x = h * (0.6f64).sqrt();
    let [l, c, r] = [f(m - x), f(m), f(m + x)];
    let rule = |l: f64, c: f64, r: f64| h * (5.0 * l + 8.0 * c + 5.0 * r) / 9.0;
    (rule(l.0, c.0, r.0), rule(l.1, c.1, r.1))
}

/// Where `f` changes sign between `a` and `b` (a step function is fine), by bisection.
pub fn bisect(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let positive_at_a = f(a) > 0.0;
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if (b - a).abs() <= eps::ROOT_ANGLE_BRACKET || m <= a.min(b) || m >= a.max(b) {
            break;
        }
        if (f(m) > 0.0) == positive_at_a {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn paper_optimum_is_forced_at_rest() {
        let design = Design::paper_optimum();
        let law = Law::new(&design, &ArcBc::new(&design, 90));
        let at0 = law.at(0.0).expect("law");
        // p_E = 36 (vertical line x = 36), p_E − r1 = 23, below the line F B.
        assert_near!(at0.e.p, 36.0, 1e-12);
        assert!(at0.forced_by > 1.0, "{at0:?}");
        assert_near!(at0.p, at0.low.p, 0.0);
        assert_near!(at0.rate, at0.low.p - 23.0, 1e-12);
        // The design line at rest passes through F and B.
        let b = law.arc.b();
        let (s, c) = at0.phi.sin_cos();
        assert_near!(c * b.x + s * b.y, at0.p, 1e-9);
    }

    /// The guides of configs/posts-search.yaml: 2 mm wrap radius, F counter-clockwise, E
    /// clockwise.
    fn posts() -> crate::model::guide::Guides {
        let guide = |sense, travel: f64| crate::model::guide::Guide {
            diameter: 3.0,
            wrap_radius: 2.0,
            sense,
            travel: travel.to_radians(),
        };
        crate::model::guide::Guides {
            f: Some(guide(crate::model::guide::Sense::Ccw, 0.0)),
            e: Some(guide(crate::model::guide::Sense::Cw, -90.0)),
        }
    }

    /// A sampling that takes `e_only_at` at three angles of four gives `at`'s errors at every
    /// angle and `at`'s points, bit for bit, at the others (the tangent walks are left where
    /// `at` leaves them); settled, the E normals it fills in are `at`'s and its largest E body
    /// normal is `at`'s. Point pins and guides, rest angle on a corner and not.
    #[test]
    fn e_only_sampling_agrees_with_at() {
        let mut designs = Vec::new();
        for guides in [crate::model::guide::Guides::POINTS, posts()] {
            for (fx, fy, ey, dc) in [
                (-36.0, 2.0, -20.0, -0.09),
                (-55.0, -6.0, -40.0, -0.08),
                (-100.0, 10.0, -10.0, 0.0),
                (-40.0, -20.0, -40.0, -0.2),
                (-30.0, 0.0, -30.0, -0.05),
            ] {
                let base = Design::paper_optimum();
                designs.push(Design {
                    f: Point2::new(fx, fy),
                    e: Point2::new(base.l_oc, ey),
                    dc,
                    guides,
                    ..base
                });
            }
        }
        let (mut settled, mut sub_steps, mut compared) = (0, 0, 0);
        for design in designs {
            let arc_bc = ArcBc::new(&design, 90);
            let (all, mixed) = (Law::new(&design, &arc_bc), Law::new(&design, &arc_bc));
            let (mut full, mut part, mut deferred) = (Vec::new(), Vec::new(), Vec::new());
            for i in 0..=360 {
                let theta = i as f64 * design.range / 360.0;
                let f = all.at(theta);
                let p = if i % 4 == 0 {
                    mixed.at(theta)
                } else {
                    mixed.e_only_at(theta).map(|(p, normal)| {
                        deferred.push((part.len(), normal));
                        p
                    })
                };
                match (f, p) {
                    (Ok(f), Ok(p)) => {
                        if i % 4 == 0 {
                            assert_eq!(f, p, "{design:?} θ {theta}");
                        } else {
                            assert_eq!((f.e.touch, f.low.touch), (p.e.touch, p.low.touch));
                            assert!(p.p.is_nan() && p.low.p.is_nan() && p.e.normal.is_nan());
                        }
                        full.push(f);
                        part.push(p);
                    }
                    (Err(f), Err(p)) => {
                        assert_eq!(f, p);
                        break;
                    }
                    (f, p) => panic!("{design:?} θ {theta}: {f:?} vs {p:?}"),
                }
            }
            mixed.settle_e_normals(&mut part, &deferred);
            for &(k, _) in &deferred {
                if !part[k].e.normal.is_nan() {
                    assert_eq!(full[k].e.normal.to_bits(), part[k].e.normal.to_bits());
                    settled += 1;
                }
            }
            sub_steps += deferred.len();
            let largest = |points: &[LawPoint]| {
                points
                    .iter()
                    .map(LawPoint::e_body_normal)
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            assert_eq!(
                largest(&full).to_bits(),
                largest(&part).to_bits(),
                "{design:?}"
            );
            compared += full.len();
        }
        assert!(compared > 3000, "{compared} angles compared");
        // Most sub-step normals are certainly below the largest, but not all.
        assert!(
            settled > 0 && settled < sub_steps / 4,
            "{settled} of {sub_steps}"
        );
    }

    #[test]
    fn gauss_rule_and_bisection() {
        let (fifth, constant) = gauss3(0.0, 2.0, |x| (x.powi(5), 1.0));
        assert_near!(fifth, 64.0 / 6.0, 1e-12);
        assert_near!(constant, 2.0, 1e-15);
        assert_near!(bisect(0.0, 2.0, |x| x * x - 2.0), 2f64.sqrt(), 1e-13);
        assert_near!(bisect(2.0, 0.0, |x| 2.0 - x * x), 2f64.sqrt(), 1e-13);
    }
}
