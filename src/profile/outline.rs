//! Closing a solved profile into the full outline of the pulley (ALGORITHM.md "Closing the
//! outline").
//!
//! Takes a `Profile`; gives an `Outline`: counter-clockwise from C, Arc BC (C → B), Arc AB
//! (B → A), Line DA (A → D) and Arc CD (D → C), where Arc CD is a true circular arc about O of
//! radius l_OC from D = (0, −l_OC) to C. Arc BC and Arc AB stay the polylines of the solver's
//! points; Arc CD stays an arc so that the DXF exporter can write it as a bulge. `Outline::polyline`
//! gives the closed polygon *as exported* (the arc sampled to a chord tolerance), which is what the
//! validator rotates and what the drawing shows. The cable never touches Line DA or Arc CD.

use super::Profile;
use crate::geom::{Point2, Vec2};
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, TAU};

/// The four parts of the outline, in counter-clockwise order from C.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Part {
    /// The predefined arc, C → B (first quadrant at θ = 0); the E side of the cable.
    ArcBc,
    /// The synthesised arc, B → A (P_1^(o) … P_N^(o)); the F side of the cable.
    ArcAb,
    /// The straight closure A → D.
    LineDa,
    /// The circular closure D → C about O, radius l_OC.
    ArcCd,
}

impl Part {
    /// All parts in outline order.
    pub const ALL: [Part; 4] = [Part::ArcBc, Part::ArcAb, Part::LineDa, Part::ArcCd];

    /// The name used in drawings and messages ("Arc BC").
    pub fn name(self) -> &'static str {
        match self {
            Part::ArcBc => "Arc BC",
            Part::ArcAb => "Arc AB",
            Part::LineDa => "Line DA",
            Part::ArcCd => "Arc CD",
        }
    }
}

/// A circular arc running counter-clockwise about `center` from `start` to `end`.
///
/// The end points are stored exactly (they are shared with the neighbouring parts); the sweep
/// is in (0, 2π].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircularArc {
    pub center: Point2,
    pub radius: f64,
    pub start: Point2,
    pub end: Point2,
    /// Counter-clockwise sweep angle (radians).
    pub sweep: f64,
}

impl CircularArc {
    /// The arc about `center` from `start` counter-clockwise to `end`; the radius is the one of
    /// `start`.
    pub fn ccw(center: Point2, start: Point2, end: Point2) -> Self {
        let a0 = polar_angle(start - center);
        let a1 = polar_angle(end - center);
        let mut sweep = (a1 - a0).rem_euclid(TAU);
        if sweep == 0.0 {
            sweep = TAU;
        }
        CircularArc {
            center,
            radius: (start - center).norm(),
            start,
            end,
            sweep,
        }
    }

    /// Polar angle of `start` about the centre.
    pub fn start_angle(&self) -> f64 {
        polar_angle(self.start - self.center)
    }

    /// The point at fraction `t` ∈ [0, 1] of the sweep (t = 0 and 1 give the stored ends).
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

    /// LWPOLYLINE bulge of the arc written from `start` to `end`: tan(sweep / 4), > 0 for CCW.
    pub fn bulge(&self) -> f64 {
        (self.sweep / 4.0).tan()
    }

    /// Arc length.
    pub fn length(&self) -> f64 {
        self.radius * self.sweep
    }

    /// Number of equal chords whose sagitta r·(1 − cos(φ/2)) is at most `tolerance` (mm).
    pub fn chord_count(&self, tolerance: f64) -> usize {
        let ratio = 1.0 - tolerance / self.radius;
        if ratio.is_nan() || ratio <= -1.0 || self.radius.is_nan() || self.radius <= 0.0 {
            return 1;
        }
        let max_angle = 2.0 * ratio.min(1.0).acos();
        if max_angle.is_nan() || max_angle <= 0.0 {
            // A zero tolerance: the caller asked for the impossible; cap rather than loop.
            return MAX_CHORDS;
        }
        ((self.sweep / max_angle).ceil() as usize).clamp(1, MAX_CHORDS)
    }

    /// The chord vertices from `start` to `end` inclusive, sagitta ≤ `tolerance` (mm).
    pub fn sample(&self, tolerance: f64) -> Vec<Point2> {
        let n = self.chord_count(tolerance);
        (0..=n)
            .map(|k| self.point_at(k as f64 / n as f64))
            .collect()
    }
}

/// Upper limit of the chords of one arc (a tolerance of 1e-9 mm on a 100 mm arc stays below it).
const MAX_CHORDS: usize = 1 << 20;

/// Polar angle in [0, 2π).
fn polar_angle(v: Vec2) -> f64 {
    v.y.atan2(v.x).rem_euclid(TAU)
}

/// The geometry of one part.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Straight segments through the points, first to last (at least one point).
    Polyline(Vec<Point2>),
    Line {
        start: Point2,
        end: Point2,
    },
    Arc(CircularArc),
}

impl Shape {
    pub fn start(&self) -> Point2 {
        match self {
            Shape::Polyline(points) => points[0],
            Shape::Line { start, .. } => *start,
            Shape::Arc(arc) => arc.start,
        }
    }

    pub fn end(&self) -> Point2 {
        match self {
            Shape::Polyline(points) => points[points.len() - 1],
            Shape::Line { end, .. } => *end,
            Shape::Arc(arc) => arc.end,
        }
    }

    /// Vertices from start to end inclusive, arcs sampled to `tolerance` (mm).
    fn vertices(&self, tolerance: f64) -> Vec<Point2> {
        match self {
            Shape::Polyline(points) => points.clone(),
            Shape::Line { start, end } => vec![*start, *end],
            Shape::Arc(arc) => arc.sample(tolerance),
        }
    }
}

/// One part of the outline and its geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    pub part: Part,
    pub shape: Shape,
}

/// The closed outline of the pulley, body frame (= fixed frame at θ = 0), counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// Arc BC, Arc AB, Line DA, Arc CD; each piece ends where the next one starts and the last
    /// ends at the start of the first.
    pub pieces: [Piece; 4],
    /// The bend radius the outline was rounded to (`profile::rounding`), or `None` for the
    /// solver's own outline. A rounded outline is no longer the method's: its error figures are
    /// the rotation check's.
    pub rounded_to: Option<f64>,
}

/// The outline's corner points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corners {
    pub a: Point2,
    pub b: Point2,
    pub c: Point2,
    pub d: Point2,
}

/// Closes `profile` with the default closure: Line DA straight, Arc CD about O of radius l_OC.
///
/// For an unsatisfied profile Arc AB holds the points computed before the failure (A is the
/// last of them, or B when there is none); the outline still closes and the validator reports it.
pub fn close(profile: &Profile) -> Outline {
    let l_oc = profile.design.l_oc;
    let c = profile.arc_bc.c();
    let b = profile.arc_bc.b();
    let d = Point2::new(0.0, -l_oc);
    let mut arc_ab = Vec::with_capacity(profile.arc_ab.len() + 1);
    arc_ab.push(b);
    arc_ab.extend_from_slice(&profile.arc_ab);
    let a = arc_ab[arc_ab.len() - 1];
    Outline {
        pieces: [
            Piece {
                part: Part::ArcBc,
                shape: Shape::Polyline(profile.arc_bc.points.clone()),
            },
            Piece {
                part: Part::ArcAb,
                shape: Shape::Polyline(arc_ab),
            },
            Piece {
                part: Part::LineDa,
                shape: Shape::Line { start: a, end: d },
            },
            Piece {
                part: Part::ArcCd,
                shape: Shape::Arc(CircularArc {
                    center: Point2::origin(),
                    radius: l_oc,
                    start: d,
                    end: c,
                    sweep: FRAC_PI_2,
                }),
            },
        ],
        rounded_to: None,
    }
}

impl Outline {
    /// The piece of `part`.
    pub fn piece(&self, part: Part) -> &Piece {
        &self.pieces[part as usize]
    }

    /// The outline of a closed polygon whose edges know their parts (a rounded outline): every
    /// piece becomes a polyline, true arcs included.
    pub fn from_polyline(poly: &Polyline, rounded_to: Option<f64>) -> Outline {
        let piece = |part: Part| {
            let points: Vec<Point2> = poly.indices_of(part).map(|i| poly.vertices[i]).collect();
            Piece {
                part,
                shape: Shape::Polyline(points),
            }
        };
        Outline {
            pieces: Part::ALL.map(piece),
            rounded_to,
        }
    }

    /// A, B, C and D.
    pub fn corners(&self) -> Corners {
        Corners {
            c: self.piece(Part::ArcBc).shape.start(),
            b: self.piece(Part::ArcAb).shape.start(),
            a: self.piece(Part::LineDa).shape.start(),
            d: self.piece(Part::ArcCd).shape.start(),
        }
    }

    /// The closed polygon as exported: solver points as they are, true arcs sampled so that no
    /// chord's sagitta exceeds `tolerance` (mm; callers use 0.005 by default).
    pub fn polyline(&self, tolerance: f64) -> Polyline {
        let mut vertices = Vec::new();
        let mut edge_parts = Vec::new();
        let mut starts = [0; 4];
        for piece in &self.pieces {
            starts[piece.part as usize] = vertices.len();
            let points = piece.shape.vertices(tolerance);
            // The last point is the next piece's first.
            for &p in &points[..points.len().saturating_sub(1)] {
                vertices.push(p);
                edge_parts.push(piece.part);
            }
        }
        Polyline {
            vertices,
            edge_parts,
            starts,
        }
    }
}

/// A closed polygon, counter-clockwise, whose every edge knows its part.
///
/// Vertex 0 is C. Edge i runs from vertex i to vertex (i + 1) mod len. A junction vertex (C, B,
/// A, D) belongs to the parts of both its edges.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    pub vertices: Vec<Point2>,
    /// Part of edge i.
    pub edge_parts: Vec<Part>,
    /// Index of the first vertex of each part (C, B, A, D), by `Part as usize`.
    starts: [usize; 4],
}

impl Polyline {
    /// A closed polygon from its vertices and the part of each edge. The parts must run in
    /// outline order (Arc BC, Arc AB, Line DA, Arc CD), each once, cyclically; the polygon is
    /// turned so that vertex 0 starts Arc BC. A part without edges starts where the next one
    /// does. `None` when the lengths differ, there is no Arc BC edge or the parts are out of
    /// order.
    pub fn from_edges(vertices: Vec<Point2>, edge_parts: Vec<Part>) -> Option<Polyline> {
        let n = vertices.len();
        if n == 0 || edge_parts.len() != n {
            return None;
        }
        // The first Arc BC edge after an edge of another part.
        let first = (0..n)
            .find(|&i| edge_parts[i] == Part::ArcBc && edge_parts[(i + n - 1) % n] != Part::ArcBc);
        let first = match first {
            Some(i) => i,
            None if edge_parts.iter().all(|&p| p == Part::ArcBc) => 0,
            None => return None,
        };
        let mut vertices = vertices;
        let mut edge_parts = edge_parts;
        vertices.rotate_left(first);
        edge_parts.rotate_left(first);
        let order = |p: Part| p as usize;
        if edge_parts.windows(2).any(|w| order(w[1]) < order(w[0])) {
            return None;
        }
        let mut starts = [n; 4];
        for part in Part::ALL.iter().rev() {
            let next = starts.get(order(*part) + 1).copied().unwrap_or(n);
            starts[order(*part)] = edge_parts.iter().position(|p| p == part).unwrap_or(next);
        }
        starts.iter_mut().for_each(|s| *s %= n);
        Some(Polyline {
            vertices,
            edge_parts,
            starts,
        })
    }

    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// Vertex index after `i`, cyclically.
    pub fn next(&self, i: usize) -> usize {
        (i + 1) % self.len()
    }

    /// Vertex index before `i`, cyclically.
    pub fn prev(&self, i: usize) -> usize {
        (i + self.len() - 1) % self.len()
    }

    /// Index of the vertex where `part` starts (C for Arc BC, B for Arc AB, A, D).
    pub fn start_of(&self, part: Part) -> usize {
        self.starts[part as usize]
    }

    /// The parts of the edges arriving at and leaving vertex `i`.
    pub fn parts_at(&self, i: usize) -> (Part, Part) {
        (self.edge_parts[self.prev(i)], self.edge_parts[i])
    }

    /// Whether vertex `i` is a point of `part` (its end points included).
    pub fn vertex_in(&self, i: usize, part: Part) -> bool {
        let (before, after) = self.parts_at(i);
        before == part || after == part
    }

    /// The part of vertex `i` for messages: the part of the edge leaving it, except at the end
    /// points of the cable's parts, which are named for Arc BC (C, B) and Arc AB (A).
    pub fn part_of_vertex(&self, i: usize) -> Part {
        let (before, after) = self.parts_at(i);
        match (before, after) {
            (Part::ArcCd, Part::ArcBc) | (Part::ArcBc, Part::ArcAb) => Part::ArcBc,
            (Part::ArcAb, _) => Part::ArcAb,
            (_, after) => after,
        }
    }

    /// The outline's name of vertex `i` when it is a junction of two parts: "C", "B", "A", "D".
    pub fn junction(&self, i: usize) -> Option<&'static str> {
        let names = [
            (Part::ArcBc, "C"),
            (Part::ArcAb, "B"),
            (Part::LineDa, "A"),
            (Part::ArcCd, "D"),
        ];
        names
            .iter()
            .find(|(part, _)| self.start_of(*part) == i)
            .map(|&(_, name)| name)
    }

    /// The vertices of `part` from its start to its end inclusive, as indices (the end of Arc CD
    /// is vertex 0, C).
    pub fn indices_of(&self, part: Part) -> impl Iterator<Item = usize> + '_ {
        let first = self.start_of(part);
        let count = self.edge_parts.iter().filter(|&&p| p == part).count();
        (0..=count).map(move |k| (first + k) % self.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{Design, SolverOptions};
    use crate::geom::tests::assert_near;
    use crate::profile;

    use crate::profile::paper_optimum_at as paper;

    #[test]
    fn pieces_join_end_to_start() {
        let outline = close(&paper(90));
        for k in 0..4 {
            let here = &outline.pieces[k].shape;
            let next = &outline.pieces[(k + 1) % 4].shape;
            assert_eq!(here.end(), next.start(), "piece {k}");
            assert_eq!(outline.pieces[k].part, Part::ALL[k]);
        }
        let c = outline.corners();
        assert_near!(c.c.x, 36.0, 1e-12);
        assert_near!(c.b.y, 27.9, 1e-12);
        assert_near!(c.a.x, -14.894764556, 1e-6);
        assert_near!(c.a.y, 0.0, 1e-9);
        assert_eq!(c.d, Point2::new(0.0, -36.0));
    }

    #[test]
    fn polyline_counts_and_labels() {
        let outline = close(&paper(90));
        let poly = outline.polyline(0.005);
        let arc_cd = match &outline.piece(Part::ArcCd).shape {
            Shape::Arc(arc) => *arc,
            other => panic!("Arc CD is {other:?}"),
        };
        let chords = arc_cd.chord_count(0.005);
        // 90 Arc BC edges, 90 Arc AB edges, one line, the arc's chords.
        assert_eq!(poly.len(), 90 + 90 + 1 + chords);
        assert_eq!(poly.start_of(Part::ArcBc), 0);
        assert_eq!(poly.start_of(Part::ArcAb), 90);
        assert_eq!(poly.start_of(Part::LineDa), 180);
        assert_eq!(poly.start_of(Part::ArcCd), 181);
        assert_eq!(poly.parts_at(90), (Part::ArcBc, Part::ArcAb));
        assert_eq!(poly.part_of_vertex(0), Part::ArcBc);
        assert_eq!(poly.part_of_vertex(90), Part::ArcBc);
        assert_eq!(poly.part_of_vertex(180), Part::ArcAb);
        assert_eq!(poly.part_of_vertex(181), Part::ArcCd);
        assert_eq!(
            poly.indices_of(Part::LineDa).collect::<Vec<_>>(),
            [180, 181]
        );
        assert_eq!(poly.indices_of(Part::ArcCd).last(), Some(0));
        assert!(poly.vertex_in(0, Part::ArcCd) && poly.vertex_in(0, Part::ArcBc));
    }

    #[test]
    fn arc_sampling_meets_the_tolerance() {
        let arc = CircularArc::ccw(
            Point2::origin(),
            Point2::new(0.0, -36.0),
            Point2::new(36.0, 0.0),
        );
        assert_near!(arc.sweep, FRAC_PI_2, 1e-15);
        assert_near!(arc.bulge(), (FRAC_PI_2 / 4.0).tan(), 1e-15);
        for tol in [0.5, 0.05, 0.005, 0.0005] {
            let pts = arc.sample(tol);
            assert_eq!(pts[0], arc.start);
            assert_eq!(pts[pts.len() - 1], arc.end);
            let n = pts.len() - 1;
            let sagitta = 36.0 * (1.0 - (arc.sweep / n as f64 / 2.0).cos());
            assert!(sagitta <= tol, "tol {tol}: sagitta {sagitta}");
            // One chord fewer would break the tolerance: the count is the smallest.
            let coarser = 36.0 * (1.0 - (arc.sweep / (n - 1) as f64 / 2.0).cos());
            assert!(coarser > tol, "tol {tol}: {n} chords are more than needed");
            for p in &pts {
                assert_near!(p.coords.norm(), 36.0, 1e-12);
            }
        }
    }

    #[test]
    fn unsatisfied_profile_still_closes() {
        let design = Design {
            dc: -0.2,
            ..Design::paper_optimum()
        };
        let p = profile::solve(&design, &SolverOptions::default());
        assert!(p.arc_ab.is_empty());
        let outline = close(&p);
        let c = outline.corners();
        assert_eq!(c.a, c.b);
        let poly = outline.polyline(0.005);
        assert_eq!(poly.start_of(Part::ArcAb), poly.start_of(Part::LineDa));
        assert_eq!(poly.vertices[poly.start_of(Part::LineDa)], c.b);
    }
}
