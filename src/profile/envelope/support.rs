//! The support function of the continuous Arc BC and the tangent lines from a pin to it.
//!
//! Takes a `Design`; gives h(ψ), the distance from O of the supporting line of the convex hull of
//! Arc BC and O with outward normal n(ψ) = (cos ψ, sin ψ) (body frame), and the tangent lines from the
//! pins F and E to that hull turned clockwise by θ, whose distances from O are p_low and p_E.
//!
//! Arc BC is r(β) = l_OC − k·β with k = −dc·180/π (mm per radian), β ∈ [0, σ] (σ the span, π/2
//! in the paper). The outward normal at R(β) makes the angle β + atan(k/r(β)) with +x, which
//! increases with β (its derivative is 1 + k²/(r² + k²)), so each normal between
//! ψ_C = atan(k/l_OC) and ψ_B = σ + atan(k/r_B) has exactly one contact point on the arc, where h = r²/√(r² + k²).
//! Outside that range the hull's support point is one of the ends: C (l_OC·cos ψ) or
//! B (n(ψ)·B), whichever reaches further.

use super::angles::{e_near, fixed_angle};
use crate::geom::eps;
use crate::geom::{Point2, Rotation, Vec2, angle_of, wrap_tau};
use crate::model::Design;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Where the supporting line with a given normal touches Arc BC.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Touch {
    /// The corner C = R(0).
    CornerC,
    /// The arc's interior, at polar angle β (radians).
    Arc(f64),
    /// The corner B = R(σ).
    CornerB,
    /// O itself: the pulley holds its axis, so no supporting line passes on the far side of O.
    Axis,
}

/// A supporting line: outward normal angle and distance from O.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tangent {
    /// Normal angle ψ (radians) in the frame the pin was given in.
    pub normal: f64,
    /// Distance of the line from O (mm), n(ψ)·pin.
    pub p: f64,
    /// The contact on Arc BC (body frame).
    pub touch: Touch,
}

/// The continuous Arc BC and its support function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcSupport {
    l_oc: f64,
    /// Radius decrease per radian of β (mm).
    k: f64,
    /// The span σ (radians).
    span: f64,
    b: Point2,
    psi_c: f64,
    psi_b: f64,
}

impl ArcSupport {
    pub fn new(design: &Design) -> Self {
        let k = -design.dc.to_degrees();
        let r_b = design.l_oc - k * design.span;
        ArcSupport {
            l_oc: design.l_oc,
            k,
            span: design.span,
            b: design.point_b(),
            psi_c: (k / design.l_oc).atan(),
            psi_b: design.span + (k / r_b).atan(),
        }
    }

    /// ψ_B: outward normal of the arc at B (the tangent of Arc BC at B has this normal).
    pub fn psi_b(&self) -> f64 {
        self.psi_b
    }

    /// The span σ (radians).
    pub fn span(&self) -> f64 {
        self.span
    }

    /// B = R(σ): (0, r_B) in the paper.
    pub fn b(&self) -> Point2 {
        self.b
    }

    fn radius(&self, beta: f64) -> f64 {
        self.l_oc - self.k * beta
    }

    /// The point of Arc BC at polar angle `beta`.
    pub fn point(&self, beta: f64) -> Point2 {
        let (s, c) = beta.sin_cos();
        let r = self.radius(beta);
        Point2::new(r * c, r * s)
    }

    /// β of the arc point whose outward normal is `psi` ∈ [ψ_C, ψ_B]: Newton on
    /// β + atan(k/r(β)) = ψ, started from the linear interpolation between the ends.
    fn beta_of_normal(&self, psi: f64) -> f64 {
        let span = self.psi_b - self.psi_c;
        let mut beta = self.span * (psi - self.psi_c) / span;
        for _ in 0..50 {
            let r = self.radius(beta);
            let f = beta + (self.k / r).atan() - psi;
            let df = 1.0 + self.k * self.k / (r * r + self.k * self.k);
            let next = (beta - f / df).clamp(0.0, self.span);
            let done = (next - beta).abs() <= eps::ROOT_ANGLE_STEP;
            beta = next;
            if done {
                break;
            }
        }
        beta
    }

    /// Support h(ψ) of the hull of Arc BC and O, and where it touches.
    pub fn support(&self, psi: f64) -> (f64, Touch) {
        let (h, touch) = self.arc_support(psi);
        if h >= 0.0 {
            (h, touch)
        } else {
            (0.0, Touch::Axis)
        }
    }

    /// Support of the hull of Arc BC alone.
    fn arc_support(&self, psi: f64) -> (f64, Touch) {
        // Normals of the arc's interior lie in [ψ_C, ψ_B] ⊂ (ψ_C − π, ψ_C + π).
        let psi = self.psi_c + (psi - self.psi_c + PI).rem_euclid(TAU) - PI;
        if (self.psi_c..=self.psi_b).contains(&psi) && self.psi_b > self.psi_c {
            let beta = self.beta_of_normal(psi);
            let r = self.radius(beta);
            return (r * r / (r * r + self.k * self.k).sqrt(), Touch::Arc(beta));
        }
        let (s, c) = psi.sin_cos();
        let (at_c, at_b) = (self.l_oc * c, self.b.x * c + self.b.y * s);
        if at_c >= at_b {
            (at_c, Touch::CornerC)
        } else {
            (at_b, Touch::CornerB)
        }
    }

    /// The contact point (body frame) of `touch`.
    pub fn touch_point(&self, touch: Touch) -> Point2 {
        match touch {
            Touch::CornerC => self.point(0.0),
            Touch::Arc(beta) => self.point(beta),
            Touch::CornerB => self.b(),
            Touch::Axis => Point2::origin(),
        }
    }

    /// The tangent line to the hull turned clockwise by `theta` that is also tangent to the
    /// guide circle about `pin` (fixed frame) with signed offset `offset` = s·ρ (0 for a point
    /// pin: the line through it), with normal ψ in [lo, hi]: the root of
    /// g(ψ) = n(ψ)·pin − s·ρ − h(ψ + θ), whose signs at the two ends differ. Newton steps
    /// (g′ = n′(ψ)·(pin − contact)) kept inside a shrinking bracket. `None` when the ends do not
    /// bracket a root.
    fn tangent(&self, pin: Point2, offset: f64, theta: f64, lo: f64, hi: f64) -> Option<Tangent> {
        let eval = |psi: f64| {
            let (s, c) = psi.sin_cos();
            let (h, touch) = self.support(psi + theta);
            // The contact turned clockwise by θ, i.e. in the pin's frame.
            let x = crate::geom::rot_cw(self.touch_point(touch), theta);
            let g = c * pin.x + s * pin.y - offset - h;
            let dg = -s * (pin.x - x.x) + c * (pin.y - x.y);
            (g, dg, touch)
        };
        let (g_lo, g_hi) = (eval(lo).0, eval(hi).0);
        if g_lo == 0.0 || g_hi == 0.0 {
            let psi = if g_lo == 0.0 { lo } else { hi };
            return Some(self.tangent_at(pin, offset, theta, psi));
        }
        if (g_lo > 0.0) == (g_hi > 0.0) {
            return None;
        }
        // Keep `a` on the side of g_lo's sign.
        let rising = g_lo < 0.0;
        let (mut a, mut b) = (lo, hi);
        let mut psi = 0.5 * (a + b);
        for _ in 0..200 {
            let (g, dg, _) = eval(psi);
            if g == 0.0 {
                break;
            }
            if (g < 0.0) == rising {
                a = psi;
            } else {
                b = psi;
            }
            let newton = psi - g / dg;
            let next = if dg != 0.0 && newton > a.min(b) && newton < a.max(b) {
                newton
            } else {
                0.5 * (a + b)
            };
            let done =
                (next - psi).abs() <= eps::ROOT_ANGLE_STEP || (b - a).abs() <= eps::ROOT_ANGLE_STEP;
            psi = next;
            if done {
                break;
            }
        }
        Some(self.tangent_at(pin, offset, theta, psi))
    }

    fn tangent_at(&self, pin: Point2, offset: f64, theta: f64, psi: f64) -> Tangent {
        let (s, c) = psi.sin_cos();
        Tangent {
            normal: psi,
            p: c * pin.x + s * pin.y - offset,
            touch: self.support(psi + theta).1,
        }
    }

    /// The E side: the cable line from E (fixed frame) to the arc turned by `theta`, normal in
    /// (φ_E, φ_E + π/2]; p is p_E.
    pub fn e_tangent(&self, e: Point2, offset: f64, theta: f64) -> Option<Tangent> {
        let phi = angle_of(e.coords);
        self.tangent(e, offset, theta, phi, phi + FRAC_PI_2)
    }

    /// The F side: the lowest line through F (fixed frame) that does not cut the arc turned by
    /// `theta`, normal in [φ_F − π/2, φ_F]; its p is p_low.
    pub fn f_tangent(&self, f: Point2, offset: f64, theta: f64) -> Option<Tangent> {
        // F is left of O: its polar angle is taken in [0, 2π), not across ±π.
        let phi = wrap_tau(angle_of(f.coords));
        self.tangent(f, offset, theta, phi - FRAC_PI_2, phi)
    }
}

/// The exported Arc BC (the polyline R_0 = C … R_N = B of `ArcBc`) with O, as a support body:
/// the tangents here are those of the part as it is cut, not of the continuous arc.
///
/// C … B, O is a convex polygon (O lies behind the arc). Seen from a pin outside it, the
/// direction to its vertices, taken round the polygon, turns one way up to one tangent vertex and
/// back to the other, so each tangent vertex is found by walking round from the last one found
/// (kept per side in a `Cell`) while a neighbour is strictly more extreme.
#[derive(Clone, Debug, PartialEq)]
pub struct ArcPolygon {
    points: Vec<Point2>,
    /// The span σ (radians), for the polar angles of the vertices.
    span: f64,
    /// Last extreme index found, for the clockwise (E) and counter-clockwise (F) sides.
    hints: [std::cell::Cell<usize>; 2],
    /// The same for the lines tangent to guide circles (`usize::MAX`: none yet).
    circle_hints: [std::cell::Cell<usize>; 2],
}

impl ArcPolygon {
    /// The polygon of Arc BC's `points` (C … B, spanning `span`) and O.
    pub fn new(points: &[Point2], span: f64) -> Self {
        let mut points = points.to_vec();
        points.push(Point2::origin());
        ArcPolygon {
            points,
            span,
            hints: Default::default(),
            circle_hints: [
                std::cell::Cell::new(usize::MAX),
                std::cell::Cell::new(usize::MAX),
            ],
        }
    }

    /// Index of O (after the arc's points).
    fn axis(&self) -> usize {
        self.points.len() - 1
    }

    fn touch(&self, index: usize) -> Touch {
        let n = self.axis() - 1;
        match index {
            0 => Touch::CornerC,
            j if j == n => Touch::CornerB,
            j if j > n => Touch::Axis,
            j => Touch::Arc(self.span * j as f64 / n as f64),
        }
    }

    /// The vertex that is extreme as seen from `pin` (body frame): the most counter-clockwise
    /// when `ccw`, else the most clockwise.
    fn extreme(&self, pin: Point2, ccw: bool) -> usize {
        let beats = |best: usize, v: usize| {
            let turn = crate::geom::cross(self.points[best] - pin, self.points[v] - pin);
            if ccw { turn > 0.0 } else { turn < 0.0 }
        };
        let len = self.points.len();
        let hint = &self.hints[usize::from(ccw)];
        let mut j = hint.get() % len;
        for _ in 0..len {
            let (next, prev) = ((j + 1) % len, (j + len - 1) % len);
            if beats(j, next) {
                j = next;
            } else if beats(j, prev) {
                j = prev;
            } else {
                break;
            }
        }
        hint.set(j);
        j
    }

    /// The extreme vertex seen from the guide circle about `centre` (body frame) with signed
    /// offset s·ρ, walked on from the last one found (from the point pin's extreme on the first
    /// call), and the line's tangent point on the circle. F side (`ccw`): the line leaves the
    /// circle towards the vertex; E side: it comes from the vertex.
    fn extreme_from_circle(
        &self,
        centre: Point2,
        offset: f64,
        ccw: bool,
    ) -> Option<(usize, Point2)> {
        let circle = crate::model::guide::Circle {
            centre,
            radius: offset.abs(),
            sign: offset.signum(),
        };
        let touch = |j: usize| {
            let q = self.points[j];
            let span = if ccw {
                circle.leaving_to(q)
            } else {
                circle.arriving_from(q)
            }?;
            Some(span.touch)
        };
        let len = self.points.len();
        let hint = &self.circle_hints[usize::from(ccw)];
        // The point pin's walk (`extreme`) is needed only to start the first walk: its hint
        // feeds nothing else, so it is not kept up once this side has a hint of its own.
        let mut j = if hint.get() < len {
            hint.get()
        } else {
            self.extreme(centre, ccw)
        };
        let mut t = touch(j)?;
        for _ in 0..len {
            let beats = |v: usize| {
                let turn = crate::geom::cross(self.points[j] - t, self.points[v] - t);
                if ccw { turn > 0.0 } else { turn < 0.0 }
            };
            let (next, prev) = ((j + 1) % len, (j + len - 1) % len);
            if beats(next) {
                j = next;
            } else if beats(prev) {
                j = prev;
            } else {
                break;
            }
            t = touch(j)?;
        }
        hint.set(j);
        Some((j, t))
    }

    /// The extreme by a full scan (what the walk must find).
    #[cfg(test)]
    fn extreme_by_scan(&self, pin: Point2, ccw: bool) -> usize {
        let mut best = self.axis();
        for (j, &v) in self.points.iter().enumerate() {
            let turn = crate::geom::cross(self.points[best] - pin, v - pin);
            if (ccw && turn > 0.0) || (!ccw && turn < 0.0) {
                best = j;
            }
        }
        best
    }

    /// The vertex the line from a pin touches on the side `ccw` (`body_pin`: the pin in the
    /// body frame), the point the line leaves from (the pin, or its tangent point on the guide
    /// circle with signed offset s·ρ ≠ 0) and the vector between; `None` when there is no such
    /// line. With a guide the point pin's extreme vertex is walked on to the one whose circle
    /// tangent has every vertex on its inner side.
    fn contact(&self, body_pin: Point2, offset: f64, ccw: bool) -> Option<Contact> {
        let (index, from) = if offset != 0.0 {
            self.extreme_from_circle(body_pin, offset, ccw)?
        } else {
            (self.extreme(body_pin, ccw), body_pin)
        };
        let d = self.points[index] - from;
        let len = d.norm();
        if len.is_nan() || len <= 0.0 {
            return None;
        }
        Some(Contact {
            index,
            from,
            d,
            len,
        })
    }

    /// The line from a pin touching the polygon turned clockwise by `theta`, on the side `ccw`
    /// (`contact`); the normal is given in the fixed frame, within π of `near`.
    fn tangent(
        &self,
        body_pin: Point2,
        offset: f64,
        theta: f64,
        ccw: bool,
        near: f64,
    ) -> Option<Tangent> {
        let c = self.contact(body_pin, offset, ccw)?;
        let normal = c.unit_normal();
        Some(Tangent {
            normal: fixed_angle(normal, theta, near),
            p: normal.dot(&c.from.coords),
            touch: self.touch(c.index),
        })
    }

    /// The E-side cable line (p_E): from E to the clockwise-most point seen from E.
    /// `turn` is the rotation counter-clockwise by `theta` (shared with the F side); `offset`
    /// is guide E's s·ρ (0 for a point pin); `phi_e` is E's polar angle, `angle_of(e)`.
    pub fn e_tangent(
        &self,
        e: Point2,
        offset: f64,
        theta: f64,
        turn: &Rotation,
        phi_e: f64,
    ) -> Option<Tangent> {
        self.tangent(turn * e, offset, theta, false, e_near(phi_e))
    }

    /// The body-frame unit normal and the contact of `e_tangent`'s line, without its angle;
    /// `None` exactly when `e_tangent` is, and it walks as `e_tangent` does.
    pub fn e_unit_normal(&self, e: Point2, offset: f64, turn: &Rotation) -> Option<(Vec2, Touch)> {
        let c = self.contact(turn * e, offset, false)?;
        Some((c.unit_normal(), self.touch(c.index)))
    }

    /// The lowest F line that does not cut the exported Arc BC (p_low); `turn` as for E,
    /// `offset` guide F's s·ρ, `phi_f` F's polar angle in [0, 2π), `wrap_tau(angle_of(f))`.
    pub fn f_tangent(
        &self,
        f: Point2,
        offset: f64,
        theta: f64,
        turn: &Rotation,
        phi_f: f64,
    ) -> Option<Tangent> {
        self.tangent(turn * f, offset, theta, true, phi_f - FRAC_PI_2 * 0.5)
    }

    /// Where the F line of `f_tangent` touches, without its normal and distance; `None`
    /// exactly when `f_tangent` is. It walks to the tangent vertex as `f_tangent` does, so the
    /// calls after it find the same vertices as after an `f_tangent`.
    pub fn f_touch(&self, f: Point2, offset: f64, turn: &Rotation) -> Option<Touch> {
        let c = self.contact(turn * f, offset, true)?;
        Some(self.touch(c.index))
    }
}

/// What `ArcPolygon::contact` finds.
struct Contact {
    /// The tangent vertex.
    index: usize,
    /// The point the line leaves from: the pin or its tangent point on the guide.
    from: Point2,
    /// From `from` to the vertex, and its length (> 0).
    d: Vec2,
    len: f64,
}

impl Contact {
    /// The line's outward unit normal (body frame): `d` turned −90°, away from O.
    fn unit_normal(&self) -> Vec2 {
        let normal = Vec2::new(self.d.y, -self.d.x) / self.len;
        if normal.dot(&self.from.coords) < 0.0 {
            -normal
        } else {
            normal
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::profile::envelope::angles::{ATAN2_ROUGH_ERROR, atan2_rough, rem_tau};

    fn arc() -> ArcSupport {
        ArcSupport::new(&Design::paper_optimum())
    }

    /// The support agrees with a brute-force maximum over a fine sampling of the arc.
    #[test]
    fn support_matches_brute_force() {
        for dc in [-0.09, 0.0, 0.05, -0.2] {
            let design = Design {
                dc,
                ..Design::paper_optimum()
            };
            let s = ArcSupport::new(&design);
            let pts: Vec<Point2> = (0..=20000)
                .map(|i| s.point(FRAC_PI_2 * i as f64 / 20000.0))
                .collect();
            for i in 0..72 {
                let psi = -PI + TAU * i as f64 / 72.0;
                let (sn, cs) = psi.sin_cos();
                let brute = pts
                    .iter()
                    .map(|p| cs * p.x + sn * p.y)
                    .fold(f64::NEG_INFINITY, f64::max);
                assert_near!(s.support(psi).0, brute.max(0.0), 1e-5);
            }
        }
    }

    #[test]
    fn end_normals_of_the_paper_arc() {
        let s = arc();
        let k = 0.09f64.to_degrees();
        assert_near!(s.psi_c, (k / 36.0).atan(), 1e-15);
        assert_near!(s.psi_b(), FRAC_PI_2 + (k / 27.9).atan(), 1e-12);
        assert_eq!(s.support(s.psi_c - 0.01).1, Touch::CornerC);
        assert_eq!(s.support(s.psi_b() + 0.01).1, Touch::CornerB);
        assert!(matches!(s.support(1.0).1, Touch::Arc(_)));
    }

    /// At rest the E cable of the paper's optimum runs straight down from C (Ex = l_OC), and the
    /// lowest F line goes through B.
    #[test]
    fn tangents_at_rest() {
        let d = Design::paper_optimum();
        let s = arc();
        let e = s.e_tangent(d.e, 0.0, 0.0).expect("E tangent");
        assert_near!(e.normal, 0.0, 1e-12);
        assert_near!(e.p, 36.0, 1e-12);
        assert_eq!(e.touch, Touch::CornerC);
        let f = s.f_tangent(d.f, 0.0, 0.0).expect("F tangent");
        assert_eq!(f.touch, Touch::CornerB);
        // Distance from O of line F B.
        let b = s.b();
        let fb = b - d.f;
        assert_near!(f.p, (d.f.x * fb.y - d.f.y * fb.x).abs() / fb.norm(), 1e-12);
    }

    /// `atan2_rough` is within 0.0039 rad of atan2 as an angle, all round the circle (the
    /// error's derivative in the angle lies within ±1.2, so between samples 1e-6 rad apart
    /// it exceeds its sampled maximum by less than 1e-6).
    #[test]
    fn atan2_rough_error() {
        let mut worst: f64 = 0.0;
        for i in 0..=6_283_186 {
            let a = -PI + i as f64 * 1e-6;
            for r in [1.0, 37.5e-3] {
                let (y, x) = (r * a.sin(), r * a.cos());
                let d = (atan2_rough(y, x) - y.atan2(x)).rem_euclid(TAU);
                worst = worst.max(d.min(TAU - d));
            }
        }
        assert!(worst + 1e-6 < 0.0039, "{worst}");
        assert!(worst + 1e-6 < ATAN2_ROUGH_ERROR);
        assert!(atan2_rough(0.0, 0.0).is_nan());
    }

    /// `rem_tau` is `rem_euclid(TAU)` bit for bit, at the edges of its short cuts and beyond.
    #[test]
    fn rem_tau_is_rem_euclid() {
        let below = |x: f64| f64::from_bits(x.to_bits() - 1);
        let mut xs = vec![
            0.0,
            -0.0,
            TAU,
            -TAU,
            below(TAU),
            -below(TAU),
            PI,
            -PI,
            1e-300,
        ];
        xs.extend([
            -1e-300,
            20.0,
            -20.0,
            1e9,
            f64::NAN,
            f64::INFINITY,
            f64::MIN_POSITIVE,
        ]);
        xs.extend((0..2000).map(|i| -7.0 + 14.0 * i as f64 / 1999.0));
        for x in xs {
            assert_eq!(rem_tau(x).to_bits(), x.rem_euclid(TAU).to_bits(), "{x:e}");
        }
    }

    /// The walk from the last tangent point finds the tangent line of a full scan, for pins and
    /// angles in any order.
    #[test]
    fn polygon_walk_matches_full_scan() {
        for dc in [-0.09, 0.0, -0.2] {
            let design = Design {
                dc,
                ..Design::paper_optimum()
            };
            let arc = crate::profile::ArcBc::new(&design, 90);
            let poly = ArcPolygon::new(&arc.points, FRAC_PI_2);
            for i in [0usize, 17, 3, 89, 45, 90, 1, 60, 33] {
                let theta = i as f64 * FRAC_PI_2 / 90.0;
                for (pin, ccw) in [(design.e, false), (design.f, true)] {
                    let body = crate::geom::rot_ccw(pin, theta);
                    let (walk, scan) = (
                        poly.points[poly.extreme(body, ccw)],
                        poly.points[poly.extreme_by_scan(body, ccw)],
                    );
                    let t = crate::geom::cross(walk - body, scan - body);
                    assert!(
                        t.abs() <= 1e-9,
                        "dc {dc}, θ {theta}, ccw {ccw}: {walk:?} vs {scan:?}, pin {body:?}, hints {:?}",
                        poly.hints
                    );
                }
            }
        }
    }
}
