//! Closed contours made of straight segments and true circular arcs, stored the way a DXF
//! LWPOLYLINE stores them: a vertex and the bulge of the segment that leaves it.
//!
//! Takes and gives millimetres and radians. A contour is closed implicitly (the last vertex
//! joins the first); outer boundaries run counter-clockwise. `flatten` turns a contour into a
//! polygon whose chords stay within a tolerance of the arcs (inscribed chords, sagitta ≤ tol).

use crate::geom::{Point2, Vec2, cross};
use std::f64::consts::TAU;

/// One vertex of a contour and the bulge of the segment that leaves it:
/// bulge = tan(sweep / 4), 0 for a straight segment, > 0 for a counter-clockwise arc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub point: Point2,
    pub bulge: f64,
}

/// A closed contour of lines and arcs (the last vertex joins the first).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Contour {
    pub vertices: Vec<Vertex>,
}

/// A circular arc from `start` to `end` about `center`; `sweep` is signed (> 0 counter-clockwise)
/// with |sweep| in (0, 2π). The end points are stored exactly, so neighbours share them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    pub center: Point2,
    pub radius: f64,
    pub start: Point2,
    pub end: Point2,
    pub sweep: f64,
}

/// One segment of a contour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    Line { start: Point2, end: Point2 },
    Arc(Arc),
}

/// Upper limit of the chords of one arc (guards a zero tolerance).
const MAX_CHORDS: usize = 1 << 16;

/// Left normal of `v` (rotated by +90°).
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

pub use crate::geom::wrap_pi;

fn angle_of(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

impl Arc {
    /// The arc about `center` from `start` to `end`, counter-clockwise when `ccw`; the radius is
    /// that of `start`. Coincident ends give a full turn.
    pub fn new(center: Point2, start: Point2, end: Point2, ccw: bool) -> Self {
        let a0 = angle_of(start - center);
        let a1 = angle_of(end - center);
        let mut sweep = (a1 - a0).rem_euclid(TAU);
        if sweep == 0.0 {
            sweep = TAU;
        }
        if !ccw {
            sweep -= TAU;
            if sweep == 0.0 {
                sweep = -TAU;
            }
        }
        Arc {
            center,
            radius: (start - center).norm(),
            start,
            end,
            sweep,
        }
    }

    /// The arc from `start` to `end` with LWPOLYLINE bulge `bulge` (≠ 0).
    pub fn from_bulge(start: Point2, end: Point2, bulge: f64) -> Self {
        let chord = end - start;
        let mid = start + chord * 0.5;
        // Centre on the left of the chord for a CCW arc: m + perp(c)·(1 − b²)/(4b).
        let center = mid + perp(chord) * ((1.0 - bulge * bulge) / (4.0 * bulge));
        Arc {
            center,
            radius: (start - center).norm(),
            start,
            end,
            sweep: 4.0 * bulge.atan(),
        }
    }

    pub fn bulge(&self) -> f64 {
        (self.sweep / 4.0).tan()
    }

    pub fn ccw(&self) -> bool {
        self.sweep > 0.0
    }

    pub fn start_angle(&self) -> f64 {
        angle_of(self.start - self.center)
    }

    /// The point at fraction `t` of the sweep; t = 0 and 1 give the stored ends.
    pub fn point_at(&self, t: f64) -> Point2 {
        if t <= 0.0 {
            return self.start;
        }
        if t >= 1.0 {
            return self.end;
        }
        let (s, c) = (self.start_angle() + t * self.sweep).sin_cos();
        self.center + Vec2::new(c, s) * self.radius
    }

    /// Unit tangent (direction of travel) at point `p` of the arc.
    pub fn tangent_at(&self, p: Point2) -> Vec2 {
        let radial = (p - self.center) / self.radius;
        if self.ccw() {
            perp(radial)
        } else {
            -perp(radial)
        }
    }

    /// Number of equal chords whose sagitta r·(1 − cos(φ/2)) is at most `tolerance`.
    pub fn chord_count(&self, tolerance: f64) -> usize {
        let ratio = 1.0 - tolerance / self.radius;
        let usable = ratio > -1.0 && self.radius > 0.0;
        if !usable {
            return 1;
        }
        let max_angle = 2.0 * ratio.min(1.0).acos();
        let positive = max_angle > 0.0;
        if !positive {
            return MAX_CHORDS;
        }
        ((self.sweep.abs() / max_angle).ceil() as usize).clamp(1, MAX_CHORDS)
    }

    /// Area between the chord and the arc, signed like the sweep: (r²/2)(θ − sin θ).
    pub fn segment_area(&self) -> f64 {
        0.5 * self.radius * self.radius * (self.sweep - self.sweep.sin())
    }
}

impl Segment {
    pub fn start(&self) -> Point2 {
        match self {
            Segment::Line { start, .. } => *start,
            Segment::Arc(a) => a.start,
        }
    }

    pub fn end(&self) -> Point2 {
        match self {
            Segment::Line { end, .. } => *end,
            Segment::Arc(a) => a.end,
        }
    }

    pub fn bulge(&self) -> f64 {
        match self {
            Segment::Line { .. } => 0.0,
            Segment::Arc(a) => a.bulge(),
        }
    }

    /// Unit direction of travel at the start.
    pub fn start_tangent(&self) -> Vec2 {
        match self {
            Segment::Line { start, end } => (end - start).normalize(),
            Segment::Arc(a) => a.tangent_at(a.start),
        }
    }

    /// Unit direction of travel at the end.
    pub fn end_tangent(&self) -> Vec2 {
        match self {
            Segment::Line { start, end } => (end - start).normalize(),
            Segment::Arc(a) => a.tangent_at(a.end),
        }
    }

    /// Chord length of the segment.
    pub fn chord(&self) -> f64 {
        (self.end() - self.start()).norm()
    }
}

impl Contour {
    /// The contour through `segments`, each of which must start where the previous one ends.
    pub fn from_segments(segments: &[Segment]) -> Self {
        Contour {
            vertices: segments
                .iter()
                .map(|s| Vertex {
                    point: s.start(),
                    bulge: s.bulge(),
                })
                .collect(),
        }
        .normalised()
    }

    /// A full circle, as two half arcs starting on +x.
    pub fn circle(center: Point2, radius: f64) -> Self {
        Contour {
            vertices: vec![
                Vertex {
                    point: center + Vec2::new(radius, 0.0),
                    bulge: 1.0,
                },
                Vertex {
                    point: center + Vec2::new(-radius, 0.0),
                    bulge: 1.0,
                },
            ],
        }
    }

    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// Segment `i`, from vertex i to vertex (i + 1) mod len.
    pub fn segment(&self, i: usize) -> Segment {
        let n = self.vertices.len();
        let a = self.vertices[i];
        let b = self.vertices[(i + 1) % n];
        if a.bulge == 0.0 {
            Segment::Line {
                start: a.point,
                end: b.point,
            }
        } else {
            Segment::Arc(Arc::from_bulge(a.point, b.point, a.bulge))
        }
    }

    pub fn segments(&self) -> impl Iterator<Item = Segment> + '_ {
        (0..self.vertices.len()).map(|i| self.segment(i))
    }

    /// Drops zero-length segments and splits arcs of more than a half turn in two, so that every
    /// bulge stays within [−1, 1] (some CAM tools mishandle larger ones).
    pub fn normalised(self) -> Self {
        let n = self.vertices.len();
        let mut out: Vec<Vertex> = Vec::with_capacity(n);
        for i in 0..n {
            let v = self.vertices[i];
            let next = self.vertices[(i + 1) % n].point;
            if (next - v.point).norm() <= 1e-9 {
                continue;
            }
            if v.bulge.abs() > 1.0 {
                let arc = Arc::from_bulge(v.point, next, v.bulge);
                let half = (arc.sweep / 8.0).tan();
                out.push(Vertex {
                    point: v.point,
                    bulge: half,
                });
                out.push(Vertex {
                    point: arc.point_at(0.5),
                    bulge: half,
                });
            } else {
                out.push(v);
            }
        }
        Contour { vertices: out }
    }

    /// Signed area (> 0 counter-clockwise), arcs exact.
    pub fn area(&self) -> f64 {
        self.segments()
            .map(|s| {
                let (a, b) = (s.start(), s.end());
                let chord = 0.5 * cross(a.coords, b.coords);
                match s {
                    Segment::Line { .. } => chord,
                    Segment::Arc(arc) => chord + arc.segment_area(),
                }
            })
            .sum()
    }

    /// The closed polygon of the contour: every vertex, plus inscribed chord points on the arcs
    /// so that no chord is farther than `tolerance` (mm) from its arc.
    pub fn flatten(&self, tolerance: f64) -> Vec<Point2> {
        let mut out = Vec::new();
        for s in self.segments() {
            match s {
                Segment::Line { start, .. } => out.push(start),
                Segment::Arc(arc) => {
                    let n = arc.chord_count(tolerance);
                    out.extend((0..n).map(|k| arc.point_at(k as f64 / n as f64)));
                }
            }
        }
        out
    }

    /// The contour moved by `by`.
    pub fn translated(&self, by: Vec2) -> Self {
        Contour {
            vertices: self
                .vertices
                .iter()
                .map(|v| Vertex {
                    point: v.point + by,
                    bulge: v.bulge,
                })
                .collect(),
        }
    }
}

/// Signed area of a closed polygon (shoelace; > 0 counter-clockwise).
pub fn polygon_area(points: &[Point2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| 0.5 * cross(points[i].coords, points[(i + 1) % n].coords))
        .sum()
}

/// Distance from O to the nearest edge of a closed polygon; negative when O lies outside it,
/// so that "fits within r of O" is `clearance(poly) > r`.
pub fn clearance(points: &[Point2]) -> f64 {
    let n = points.len();
    let mut inside = false;
    let mut nearest = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        if (a.y > 0.0) != (b.y > 0.0) && 0.0 < a.x + (0.0 - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
        let ab = b - a;
        let len2 = ab.norm_squared();
        let t = if len2 > 0.0 {
            (-(a.coords.dot(&ab)) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        nearest = nearest.min((a + ab * t).coords.norm());
    }
    if inside { nearest } else { -nearest }
}

/// Axis-aligned bounds (min, max) of a set of points; `None` when empty.
pub fn bounds(points: &[Point2]) -> Option<(Point2, Point2)> {
    let first = *points.first()?;
    Some(points.iter().fold((first, first), |(lo, hi), p| {
        (
            Point2::new(lo.x.min(p.x), lo.y.min(p.y)),
            Point2::new(hi.x.max(p.x), hi.y.max(p.y)),
        )
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use std::f64::consts::PI;

    #[test]
    fn bulge_round_trip() {
        let c = Point2::new(1.0, 2.0);
        let start = c + Vec2::new(3.0, 0.0);
        let end = c + Vec2::new(0.0, 3.0);
        for ccw in [true, false] {
            let arc = Arc::new(c, start, end, ccw);
            let back = Arc::from_bulge(start, end, arc.bulge());
            assert_near!(back.center.x, c.x, 1e-12);
            assert_near!(back.center.y, c.y, 1e-12);
            assert_near!(back.radius, 3.0, 1e-12);
            assert_near!(back.sweep, arc.sweep, 1e-12);
        }
        assert_near!(Arc::new(c, start, end, true).sweep, PI / 2.0, 1e-15);
        assert_near!(Arc::new(c, start, end, false).sweep, -1.5 * PI, 1e-15);
    }

    #[test]
    fn circle_area_and_flattening() {
        let circle = Contour::circle(Point2::new(0.5, -1.0), 2.0);
        assert_near!(circle.area(), PI * 4.0, 1e-12);
        let poly = circle.flatten(0.001);
        for p in &poly {
            assert_near!((p - Point2::new(0.5, -1.0)).norm(), 2.0, 1e-12);
        }
        let n = poly.len() as f64;
        let sagitta = 2.0 * (1.0 - (PI / n).cos());
        assert!(sagitta <= 0.001, "sagitta {sagitta}");
        assert!(polygon_area(&poly) < circle.area());
    }

    #[test]
    fn large_arcs_are_split() {
        let c = Contour {
            vertices: vec![
                Vertex {
                    point: Point2::new(1.0, 0.0),
                    bulge: (1.5 * PI / 4.0).tan(),
                },
                Vertex {
                    point: Point2::new(0.0, -1.0),
                    bulge: 0.0,
                },
            ],
        };
        let area = c.area();
        let n = c.normalised();
        assert_eq!(n.len(), 3);
        assert!(n.vertices.iter().all(|v| v.bulge.abs() <= 1.0));
        assert_near!(n.area(), area, 1e-12);
        assert_near!(area, 0.75 * PI + 0.5, 1e-12);
    }
}
