//! Closed contours made of straight segments and true circular arcs, stored the way a DXF
//! LWPOLYLINE stores them: a vertex and the bulge of the segment that leaves it.
//!
//! Takes and gives millimetres and radians. A contour is closed implicitly (the last vertex
//! joins the first); outer boundaries run counter-clockwise. `flatten` turns a contour into a
//! polygon whose chords stay within a tolerance of the arcs (inscribed chords, sagitta ≤ tol).
//! Arcs, the chord-count rule and polygon area are the kernel's (`geom`).

use crate::geom::eps;
use crate::geom::{Arc, Point2, Vec2, cross};

/// One vertex of a contour and the bulge of the segment that leaves it:
/// bulge = tan(sweep / 4), 0 for a straight segment, > 0 for a counter-clockwise arc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// The vertex.
    pub point: Point2,
    /// Bulge of the segment from this vertex to the next.
    pub bulge: f64,
}

/// A closed contour of lines and arcs (the last vertex joins the first).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Contour {
    /// The vertices in order; the last joins the first.
    pub vertices: Vec<Vertex>,
}

/// One segment of a contour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// A straight segment.
    Line {
        /// Start point.
        start: Point2,
        /// End point.
        end: Point2,
    },
    /// A circular arc.
    Arc(Arc),
}

impl Segment {
    /// Where the segment starts.
    pub fn start(&self) -> Point2 {
        match self {
            Segment::Line { start, .. } => *start,
            Segment::Arc(a) => a.start,
        }
    }

    /// Where the segment ends.
    pub fn end(&self) -> Point2 {
        match self {
            Segment::Line { end, .. } => *end,
            Segment::Arc(a) => a.end,
        }
    }

    /// Its bulge: 0 for a line, tan(sweep / 4) for an arc.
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

    /// Number of vertices (and of segments).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Whether the contour has no vertex.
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

    /// The segments in order, the last one back to the first vertex.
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
            if (next - v.point).norm() <= eps::SAME_POINT {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use std::f64::consts::PI;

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
        assert!(crate::geom::signed_area(&poly) < circle.area());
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
