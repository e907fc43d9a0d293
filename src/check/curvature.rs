//! How tightly is the cable bent? The smallest radius of curvature of the cable's parts (Arc BC
//! and Arc AB, which meet at B) against the cable's minimum bend radius.
//!
//! The parts are polylines of solver points, so three *consecutive* vertices say little: every
//! vertex is a tiny corner, and where the method's bounds alternate, neighbouring turns differ
//! wildly. A cable with some stiffness spans such corners. So the radius at vertex v is the
//! circumradius of v and the nearest vertices at least h before and after it along the chain,
//! with h = max(`curvature_span`, 2 × the longest edge of the cable's parts). The three points
//! lie on the solver's curve (no interpolation along chords), so on a circle this is exact and on
//! a smooth curve its error is O(h²); a true corner of turning angle α reads as about
//! h / (2 sin(α/2)), the radius of a fillet tangent at distance h, which is what a cable of that
//! stiffness would wrap. Near the ends of the chain (C and A) the farthest vertex is used while
//! it is at least h/2 away; vertices closer to the ends are not measured.
//!
//! The chain C … B … A is measured as one, and the vertices within h of B form their own region:
//! there the estimate mixes both arcs and shows the corner at B, if there is one.
//!
//! Takes the exported polygon and the `Limits` (bend radius, `curvature_span`); gives
//! `CurvatureCheck`: the smallest radius per region (`Curvature`) and the findings. Layout: the
//! figures, the circumradius helpers, `check`, `finding`.

use super::{Check, Finding, Limits, Location, Severity};
use crate::geom::{Contour, Point2, cross, dist};
use crate::profile::outline::Section;
use serde::Serialize;

/// Where a radius was measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Region {
    /// Arc BC, away from B.
    ArcBc,
    /// Within h of B: both arcs and the junction.
    AcrossB,
    /// Arc AB, away from B.
    ArcAb,
}

impl Region {
    /// The region in words, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Region::ArcBc => "Arc BC",
            Region::AcrossB => "the junction B",
            Region::ArcAb => "Arc AB",
        }
    }
}

/// The tightest bend of one region.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Curvature {
    /// Where it was measured.
    pub region: Region,
    /// Smallest radius of curvature (mm); ∞ (null in JSON) when the region is straight.
    #[serde(serialize_with = "finite_or_null")]
    pub min_radius: f64,
    /// Polygon vertex where it is found.
    pub vertex: usize,
    /// Half-span h used (mm).
    pub span: f64,
    /// Largest turning angle at a single vertex of the region (degrees): a corner shows here.
    pub max_vertex_turn_deg: f64,
    /// Vertex of that turn.
    pub max_turn_vertex: usize,
}

fn finite_or_null<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_none()
    }
}

pub(crate) struct CurvatureCheck {
    pub findings: Vec<Finding>,
    pub per_part: Vec<Curvature>,
}

/// The cable's chain C … A as an open polyline parametrised by arc length.
struct Chain {
    /// Arc length from C to each point.
    s: Vec<f64>,
}

impl Chain {
    fn new(points: &[Point2]) -> Self {
        let mut s = Vec::with_capacity(points.len());
        let mut run = 0.0;
        for (k, &p) in points.iter().enumerate() {
            if k > 0 {
                run += dist(points[k - 1], p);
            }
            s.push(run);
        }
        Chain { s }
    }

    fn length(&self) -> f64 {
        self.s.last().copied().unwrap_or(0.0)
    }

    /// The vertices at least `h` before and after vertex `k` (or the farthest ones, when they
    /// are at least h/2 away); `None` near the ends.
    fn stencil(&self, k: usize, h: f64) -> Option<(usize, usize)> {
        let at = self.s[k];
        let before = match self.s.partition_point(|&x| x <= at - h) {
            0 => (at - self.s[0] >= 0.5 * h).then_some(0)?,
            j => j - 1,
        };
        let after = match self.s.partition_point(|&x| x < at + h) {
            j if j == self.s.len() => {
                (self.length() - at >= 0.5 * h).then_some(self.s.len() - 1)?
            }
            j => j,
        };
        Some((before, after))
    }
}

/// Circumradius of the triangle a, b, c; ∞ when it does not turn left at b.
fn circumradius(a: Point2, b: Point2, c: Point2) -> f64 {
    let area2 = cross(b - a, c - b);
    if area2.is_nan() || area2 <= 0.0 {
        return f64::INFINITY;
    }
    dist(a, b) * dist(b, c) * dist(c, a) / (2.0 * area2)
}

/// Turning angle at chain vertex k (radians, > 0 left).
fn turn(points: &[Point2], k: usize) -> f64 {
    let (a, b) = (points[k] - points[k - 1], points[k + 1] - points[k]);
    cross(a, b).atan2(a.dot(&b))
}

pub(crate) fn check(poly: &Contour<Section>, limits: &Limits) -> CurvatureCheck {
    // The chain runs from C (vertex 0) to A, the start of Line DA.
    let end = poly.start_of(Section::LineDa);
    let b_index = poly.start_of(Section::ArcAb);
    let points = &poly.points[..=end.min(poly.len().saturating_sub(1))];
    if points.len() < 3 {
        return CurvatureCheck {
            findings: Vec::new(),
            per_part: Vec::new(),
        };
    }
    let chain = Chain::new(points);
    let longest = chain.s.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    let h = limits.curvature_span.max(2.0 * longest);
    let s_b = chain.s[b_index.min(points.len() - 1)];
    let region = |k: usize| {
        if (chain.s[k] - s_b).abs() < h {
            Region::AcrossB
        } else if k < b_index {
            Region::ArcBc
        } else {
            Region::ArcAb
        }
    };
    let mut per: Vec<Curvature> = Vec::new();
    for k in 1..points.len() - 1 {
        let Some((before, after)) = chain.stencil(k, h) else {
            continue;
        };
        let radius = circumradius(points[before], points[k], points[after]);
        let turn_deg = turn(points, k).to_degrees();
        let r = region(k);
        match per.iter_mut().find(|c| c.region == r) {
            Some(c) => {
                if radius < c.min_radius {
                    c.min_radius = radius;
                    c.vertex = k;
                }
                if turn_deg > c.max_vertex_turn_deg {
                    c.max_vertex_turn_deg = turn_deg;
                    c.max_turn_vertex = k;
                }
            }
            None => per.push(Curvature {
                region: r,
                min_radius: radius,
                vertex: k,
                span: h,
                max_vertex_turn_deg: turn_deg,
                max_turn_vertex: k,
            }),
        }
    }
    per.sort_by_key(|c| c.region as usize);
    let findings = per.iter().map(|c| finding(poly, c, limits)).collect();
    CurvatureCheck {
        findings,
        per_part: per,
    }
}

fn finding(poly: &Contour<Section>, c: &Curvature, limits: &Limits) -> Finding {
    let what = format!(
        "{}: smallest radius of curvature {:.3} mm at vertex {} (measured over ±{:.3} mm; \
         sharpest single-vertex turn {:.3}° at vertex {})",
        c.region.name(),
        c.min_radius,
        c.vertex,
        c.span,
        c.max_vertex_turn_deg,
        c.max_turn_vertex
    );
    let (severity, message) = if c.min_radius < limits.min_bend_radius {
        (
            Severity::Error,
            format!(
                "{what}, below the cable's minimum bend radius {:.3} mm",
                limits.min_bend_radius
            ),
        )
    } else {
        (Severity::Info, what)
    };
    Finding {
        check: Check::Curvature,
        severity,
        message,
        location: Location::at_vertex(
            c.vertex,
            poly.part_of_vertex(c.vertex),
            poly.points[c.vertex],
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::tests::hand_made;
    use crate::geom::tests::assert_near;
    use crate::model::Design;
    use crate::profile::{self, outline};

    fn paper(steps: usize) -> Contour<Section> {
        outline::close(&profile::paper_optimum_at(steps))
            .contour
            .flatten(0.005)
    }

    /// r(β) = l + k·β (k = dc per radian) has radius of curvature (r² + k²)^{3/2} / (r² + 2k²).
    fn spiral_radius(beta_deg: f64) -> f64 {
        let d = Design::paper_optimum();
        let r = d.arc_radius(beta_deg.to_radians());
        let k = d.dc * 180.0 / std::f64::consts::PI;
        (r * r + k * k).powf(1.5) / (r * r + 2.0 * k * k)
    }

    #[test]
    fn arc_bc_reads_its_analytic_radius() {
        let poly = paper(450);
        let c = check(&poly, &Limits::default());
        let bc = c
            .per_part
            .iter()
            .find(|c| c.region == Region::ArcBc)
            .expect("Arc BC");
        // The spiral is tightest near B; the region stops h before it. The stencil's two sides
        // differ by up to one edge (0.1 mm), which costs ~0.1 mm × dρ/ds (0.18) / 3.
        let beta = bc.vertex as f64 * 90.0 / 450.0;
        assert_near!(bc.min_radius, spiral_radius(beta), 1e-2);
        assert!(bc.vertex > 430, "{bc:?}");
    }

    /// Law of sines: the circumradius is |a − c| / (2 sin ∠abc).
    fn law_of_sines(a: Point2, b: Point2, c: Point2) -> f64 {
        let (u, v) = (a - b, c - b);
        let angle = (u.dot(&v) / (u.norm() * v.norm())).acos();
        (a - c).norm() / (2.0 * angle.sin())
    }

    #[test]
    fn corner_reads_as_its_fillet_radius() {
        // Arc AB leaves B = (0, 30) at 45° down to the left: a 46.5° corner on the quarter
        // circle of 30 chords (1.571 mm each); Arc AB's edges are √2 mm.
        let arc_ab: Vec<Point2> = (1..30)
            .map(|k| Point2::new(-(k as f64), 30.0 - k as f64))
            .chain([Point2::new(-30.0, 0.0)])
            .collect();
        let poly = hand_made(arc_ab).contour.flatten(0.005);
        let b = poly.start_of(Section::ArcAb);
        let limits = Limits {
            curvature_span: 4.0,
            ..Limits::default()
        };
        let c = check(&poly, &limits);
        let at_b = c
            .per_part
            .iter()
            .find(|c| c.region == Region::AcrossB)
            .expect("B");
        assert_eq!(at_b.span, 4.0);
        assert_eq!(at_b.vertex, b);
        assert_eq!(at_b.max_turn_vertex, b);
        assert_near!(at_b.max_vertex_turn_deg, 46.5, 1e-9);
        // Three chords back (4.71 mm) and three edges on (4.24 mm) are the first ≥ 4 mm away.
        let expected = law_of_sines(poly.points[b - 3], poly.points[b], poly.points[b + 3]);
        assert_near!(at_b.min_radius, expected, 1e-9);
        // ≈ h / (2 sin(α/2)) with α the turn between those chords (225° − 175.5°).
        assert_near!(
            at_b.min_radius,
            4.5 / (2.0 * 24.75f64.to_radians().sin()),
            0.3
        );
        let f = c
            .findings
            .iter()
            .find(|f| f.message.contains("junction"))
            .expect("B finding");
        assert_eq!(f.severity, Severity::Info);
        let strict = Limits {
            min_bend_radius: 10.0,
            ..limits
        };
        let c = check(&poly, &strict);
        let f = c
            .findings
            .iter()
            .find(|f| f.message.contains("junction"))
            .expect("B finding");
        assert_eq!(f.severity, Severity::Error);
        assert_eq!(f.location.vertex, Some(b));
        assert!(f.message.contains("below the cable's minimum bend radius"));
    }
}
