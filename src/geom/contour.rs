//! Closed contours of straight segments and circular arcs, each segment with a tag.
//!
//! A `Contour<T>` is stored the way a DXF LWPOLYLINE stores it: per vertex, the point and the
//! bulge of the segment that leaves it (bulge = tan(sweep / 4): 0 for a straight segment, > 0
//! for a counter-clockwise arc), and beside them the tag of that segment (`()` when there is
//! nothing to say; a caller tags segments with what they are to it). Segment i runs from vertex
//! i to vertex (i + 1) mod len: the contour is closed implicitly, and outer boundaries run
//! counter-clockwise.
//!
//! Takes and gives millimetres and radians. Gives the segments (`Segment`, arcs as `Arc`
//! rebuilt from their bulge), the exact area, the polygon within a chord tolerance (`flatten`:
//! inscribed chords by the kernel's `chord_count`, each keeping its arc's tag), the form CAM
//! tools want (`normalised`), moves, and the runs of one tag (`run_start`).

use super::arc::Arc;
use super::eps;
use super::point::{Point2, Vec2, cross};

/// A closed contour of lines and arcs whose every segment carries a tag of type `T`.
///
/// The three vectors have one entry per vertex (and per segment): `points[i]` starts segment
/// i, `bulges[i]` is its bulge and `tags[i]` its tag.
#[derive(Clone, Debug, PartialEq)]
pub struct Contour<T = ()> {
    /// The vertices in order; the last joins the first.
    pub points: Vec<Point2>,
    /// Bulge of segment i (from vertex i to the next): tan(sweep / 4), 0 for a line.
    pub bulges: Vec<f64>,
    /// Tag of segment i.
    pub tags: Vec<T>,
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

    /// The point of the segment nearest to `p`.
    pub fn closest(&self, p: Point2) -> Point2 {
        match self {
            Segment::Line { start, end } => {
                let u = end - start;
                let len2 = u.dot(&u);
                let t = if len2 > 0.0 {
                    ((p - start).dot(&u) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                start + u * t
            }
            Segment::Arc(a) => {
                let radial = p - a.center;
                let along = super::angle::wrap_tau(
                    (radial.y.atan2(radial.x) - a.start_angle) * a.sweep.signum(),
                );
                if along <= a.sweep.abs() && radial.norm() > 0.0 {
                    a.center + radial * (a.radius / radial.norm())
                } else if (p - a.start).norm() <= (p - a.end).norm() {
                    a.start
                } else {
                    a.end
                }
            }
        }
    }

    /// Distance from `p` to the segment.
    pub fn distance(&self, p: Point2) -> f64 {
        (p - self.closest(p)).norm()
    }
}

impl<T> Default for Contour<T> {
    fn default() -> Self {
        Contour {
            points: Vec::new(),
            bulges: Vec::new(),
            tags: Vec::new(),
        }
    }
}

impl Contour {
    /// The polygon through `points`: straight segments, untagged.
    pub fn polygon(points: Vec<Point2>) -> Self {
        let n = points.len();
        Contour::straight(points, vec![(); n])
    }

    /// The contour through `segments`, each of which must start where the previous one ends,
    /// normalised.
    pub fn from_segments(segments: &[Segment]) -> Self {
        let mut out = Contour::with_capacity(segments.len());
        for s in segments {
            out.push(s.start(), s.bulge(), ());
        }
        out.normalised()
    }

    /// A full circle, as two half arcs starting on +x.
    pub fn circle(center: Point2, radius: f64) -> Self {
        let mut out = Contour::with_capacity(2);
        out.push(center + Vec2::new(radius, 0.0), 1.0, ());
        out.push(center + Vec2::new(-radius, 0.0), 1.0, ());
        out
    }
}

impl<T> Contour<T> {
    /// An empty contour with room for `n` vertices.
    pub fn with_capacity(n: usize) -> Self {
        Contour {
            points: Vec::with_capacity(n),
            bulges: Vec::with_capacity(n),
            tags: Vec::with_capacity(n),
        }
    }

    /// The polygon through `points` whose segment i has tag `tags[i]` (as many as the points).
    pub fn straight(points: Vec<Point2>, tags: Vec<T>) -> Self {
        debug_assert_eq!(points.len(), tags.len(), "one tag per segment");
        let bulges = vec![0.0; points.len()];
        Contour {
            points,
            bulges,
            tags,
        }
    }

    /// Appends vertex `point`, which starts a segment of `bulge` tagged `tag`.
    pub fn push(&mut self, point: Point2, bulge: f64, tag: T) {
        self.points.push(point);
        self.bulges.push(bulge);
        self.tags.push(tag);
    }

    /// Number of vertices (and of segments).
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the contour has no vertex.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Vertex index after `i`, cyclically.
    pub fn next(&self, i: usize) -> usize {
        (i + 1) % self.len()
    }

    /// Vertex index before `i`, cyclically.
    pub fn prev(&self, i: usize) -> usize {
        (i + self.len() - 1) % self.len()
    }

    /// Segment `i`, from vertex i to vertex (i + 1) mod len.
    pub fn segment(&self, i: usize) -> Segment {
        let (start, end) = (self.points[i], self.points[self.next(i)]);
        let bulge = self.bulges[i];
        if bulge == 0.0 {
            Segment::Line { start, end }
        } else {
            Segment::Arc(Arc::from_bulge(start, end, bulge))
        }
    }

    /// The segments in order, the last one back to the first vertex.
    pub fn segments(&self) -> impl Iterator<Item = Segment> + '_ {
        (0..self.len()).map(|i| self.segment(i))
    }

    /// Signed area (> 0 counter-clockwise), arcs exact.
    pub fn area(&self) -> f64 {
        self.segments()
            .map(|s| {
                let chord = 0.5 * cross(s.start().coords, s.end().coords);
                match s {
                    Segment::Line { .. } => chord,
                    Segment::Arc(arc) => chord + arc.segment_area(),
                }
            })
            .sum()
    }

    /// The tags of the segments arriving at and leaving vertex `i`.
    pub fn tags_at(&self, i: usize) -> (&T, &T) {
        (&self.tags[self.prev(i)], &self.tags[i])
    }

    /// The same contour with every segment tagged `tag`.
    pub fn tagged<U: Clone>(&self, tag: U) -> Contour<U> {
        Contour {
            points: self.points.clone(),
            bulges: self.bulges.clone(),
            tags: vec![tag; self.len()],
        }
    }

    /// The same contour with its tags dropped.
    pub fn untagged(&self) -> Contour {
        Contour {
            points: self.points.clone(),
            bulges: self.bulges.clone(),
            tags: vec![(); self.len()],
        }
    }
}

impl<T: Clone> Contour<T> {
    /// The closed polygon of the contour: every vertex, plus inscribed chord points on the arcs
    /// so that no chord is farther than `tolerance` (mm) from its arc. Every chord keeps the tag
    /// of its segment.
    pub fn flatten(&self, tolerance: f64) -> Contour<T> {
        let mut out = Contour::with_capacity(self.len());
        for (i, tag) in self.tags.iter().enumerate() {
            match self.segment(i) {
                Segment::Line { start, .. } => out.push(start, 0.0, tag.clone()),
                Segment::Arc(arc) => {
                    let n = arc.chord_count(tolerance);
                    for k in 0..n {
                        out.push(arc.point_at(k as f64 / n as f64), 0.0, tag.clone());
                    }
                }
            }
        }
        out
    }

    /// Drops zero-length segments and splits arcs of more than a half turn in two (both halves
    /// keep the tag), so that every bulge stays within [−1, 1] (some CAM tools mishandle larger
    /// ones).
    pub fn normalised(self) -> Self {
        let n = self.len();
        let mut out = Contour::with_capacity(n);
        for i in 0..n {
            let (point, bulge, tag) = (self.points[i], self.bulges[i], &self.tags[i]);
            let next = self.points[(i + 1) % n];
            if (next - point).norm() <= eps::SAME_POINT {
                continue;
            }
            if bulge.abs() > 1.0 {
                let arc = Arc::from_bulge(point, next, bulge);
                let half = (arc.sweep / 8.0).tan();
                out.push(point, half, tag.clone());
                out.push(arc.point_at(0.5), half, tag.clone());
            } else {
                out.push(point, bulge, tag.clone());
            }
        }
        out
    }

    /// The contour moved by `by`.
    pub fn translated(&self, by: Vec2) -> Self {
        Contour {
            points: self.points.iter().map(|p| p + by).collect(),
            bulges: self.bulges.clone(),
            tags: self.tags.clone(),
        }
    }
}

impl<T: PartialEq> Contour<T> {
    /// The first vertex of a run of segments tagged `tag`: the first vertex whose leaving
    /// segment has the tag and whose arriving one has not; vertex 0 when every segment has it,
    /// `None` when none has.
    pub fn run_start(&self, tag: &T) -> Option<usize> {
        let n = self.len();
        let starts_run = |i: usize| self.tags[i] == *tag && self.tags[(i + n - 1) % n] != *tag;
        match (0..n).find(|&i| starts_run(i)) {
            Some(i) => Some(i),
            None if n > 0 && self.tags.iter().all(|t| t == tag) => Some(0),
            None => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use std::f64::consts::PI;

    #[test]
    fn closest_points_on_a_line_and_an_arc() {
        let line = Segment::Line {
            start: Point2::new(0.0, 0.0),
            end: Point2::new(2.0, 0.0),
        };
        assert_near!(line.distance(Point2::new(1.0, 3.0)), 3.0, 1e-15);
        assert_near!(line.distance(Point2::new(5.0, 4.0)), 5.0, 1e-15);
        // The quarter circle of radius 2 from (2, 0) to (0, 2), counter-clockwise.
        let arc = Segment::Arc(Arc::from_bulge(
            Point2::new(2.0, 0.0),
            Point2::new(0.0, 2.0),
            (PI / 8.0).tan(),
        ));
        assert_near!(
            arc.distance(Point2::new(3.0, 3.0)),
            18f64.sqrt() - 2.0,
            1e-12
        );
        // (3, −1) lies at −18°, outside the sweep: the nearer end, (2, 0), is √2 away.
        assert_near!(arc.distance(Point2::new(3.0, -1.0)), 2f64.sqrt(), 1e-12);
    }

    #[test]
    fn circle_area_and_flattening() {
        let circle = Contour::circle(Point2::new(0.5, -1.0), 2.0);
        assert_near!(circle.area(), PI * 4.0, 1e-12);
        let poly = circle.flatten(0.001);
        for p in &poly.points {
            assert_near!((p - Point2::new(0.5, -1.0)).norm(), 2.0, 1e-12);
        }
        let n = poly.len() as f64;
        let sagitta = 2.0 * (1.0 - (PI / n).cos());
        assert!(sagitta <= 0.001, "sagitta {sagitta}");
        assert!(poly.bulges.iter().all(|&b| b == 0.0));
        assert!(poly.area() < circle.area());
        assert_near!(poly.area(), crate::geom::signed_area(&poly.points), 1e-12);
    }

    #[test]
    fn large_arcs_are_split() {
        let mut c = Contour::default();
        c.push(Point2::new(1.0, 0.0), (1.5 * PI / 4.0).tan(), 'a');
        c.push(Point2::new(0.0, -1.0), 0.0, 'b');
        let area = c.area();
        let n = c.normalised();
        assert_eq!(n.len(), 3);
        assert!(n.bulges.iter().all(|b| b.abs() <= 1.0));
        assert_eq!(n.tags, ['a', 'a', 'b']);
        assert_near!(n.area(), area, 1e-12);
        assert_near!(area, 0.75 * PI + 0.5, 1e-12);
    }

    /// Every chord of an arc keeps the arc's tag; the chords are the arc's own rule's, the
    /// points on its circle and its ends the contour's vertices.
    #[test]
    fn flattening_keeps_tags() {
        let (r, tol) = (5.0, 0.01);
        let mut c = Contour::default();
        c.push(Point2::new(0.0, -r), (PI / 8.0).tan(), "arc");
        c.push(Point2::new(r, 0.0), 0.0, "line");
        c.push(Point2::new(0.0, 0.0), 0.0, "back");
        let flat = c.flatten(tol);
        let chords = Arc::from_bulge(c.points[0], c.points[1], c.bulges[0]).chord_count(tol);
        assert_eq!(flat.len(), chords + 2);
        assert!(flat.tags[..chords].iter().all(|&t| t == "arc"));
        assert_eq!(&flat.tags[chords..], ["line", "back"]);
        assert_eq!(flat.points[0], c.points[0]);
        assert_eq!(flat.points[chords], c.points[1]);
        for p in &flat.points[..=chords] {
            assert_near!(p.coords.norm(), r, 1e-12);
        }
        // A straight contour flattens to itself.
        assert_eq!(flat.flatten(tol), flat);
    }

    #[test]
    fn runs_of_a_tag() {
        let square =
            [(1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0)].map(|(x, y)| Point2::new(x, y));
        let c = Contour::straight(square.to_vec(), vec![2, 0, 0, 2]);
        assert_eq!(c.run_start(&0), Some(1));
        assert_eq!(c.run_start(&2), Some(3));
        assert_eq!(c.run_start(&1), None);
        assert_eq!(c.tags_at(1), (&2, &0));
        let one = Contour::straight(square.to_vec(), vec![7; 4]);
        assert_eq!(one.run_start(&7), Some(0));
        assert_near!(c.area(), 4.0, 1e-15);
        assert_eq!(c.untagged(), Contour::polygon(square.to_vec()));
        let moved = c.translated(Vec2::new(1.0, 2.0));
        assert_eq!(moved.points[0], Point2::new(2.0, 1.0));
        assert_eq!(moved.tags, c.tags);
    }
}
