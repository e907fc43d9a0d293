//! Closing a solved profile into the full outline of the pulley
//! (docs/method.md#closing-the-outline).
//!
//! Takes a `Profile`; gives an `Outline`: counter-clockwise from C, Arc BC (C → B), Arc AB
//! (B → A), Line DA (A → D) and Arc CD (D → C). Arc BC and Arc AB stay the polylines of the
//! solver's points. The closure (Line DA and Arc CD) is the part no cable may touch:
//!
//! - the paper's method always gets the default closure: Line DA straight from A to
//!   D = (0, −l_OC), Arc CD the true circular arc about O of radius l_OC from D to C;
//! - any other method gets the default closure too when it is convex and inside every cable line
//!   of the range, and otherwise the cut closure of `profile::closure`: Line DA the straight
//!   edges from A to D, the first point where the closure meets the circle about O of radius
//!   l_OC, and Arc CD what follows, a true arc when it runs on that circle to C (else a polyline,
//!   the arcs in it sampled to `ARC_SAMPLING`; and when no part of the circle survives, D is the
//!   vertex before C and Arc CD the last straight edge).
//!
//! A true Arc CD stays an arc so that the DXF exporter can write it as a bulge.
//! `Outline::polyline` gives the closed polygon *as exported* (the arc sampled to a chord
//! tolerance), which is what the validator rotates and what the drawing shows: a kernel
//! `geom::Contour<Section>` of straight edges, each tagged with its section. The queries by
//! section (where one starts, the sections at a vertex, the junction names) are this module's
//! `impl Contour<Section>`.
//!
//! The four named stretches are `Section`s (the manufactured part is `part::Part`). Fields and
//! methods that take a section say `part` (`Piece::part`, `parts_at`, `part_of_vertex`), the
//! word the validator's findings and their JSON use. Arcs are the kernel's `geom::Arc`.

use super::Profile;
use super::closure::{self, Closure, ClosureKind};
use crate::geom::{Arc, Contour, Point2, angle_of, wrap_tau};
use crate::model::Method;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, TAU};

/// Chord tolerance (mm) of the arcs of a cut closure that ends off the circle about O, where
/// Arc CD is a polyline.
pub const ARC_SAMPLING: f64 = 0.001;

/// The four sections of the outline, in counter-clockwise order from C.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Section {
    /// The predefined arc, C → B (first quadrant at θ = 0); the E side of the cable.
    ArcBc,
    /// The synthesised arc, B → A (P_1^(o) … P_N^(o)); the F side of the cable.
    ArcAb,
    /// The straight closure A → D.
    LineDa,
    /// The circular closure D → C about O, radius l_OC (the rest of a cut closure; see the
    /// module docs).
    ArcCd,
}

impl Section {
    /// All sections in outline order.
    pub const ALL: [Section; 4] = [
        Section::ArcBc,
        Section::ArcAb,
        Section::LineDa,
        Section::ArcCd,
    ];

    /// The name used in drawings and messages ("Arc BC").
    pub fn name(self) -> &'static str {
        match self {
            Section::ArcBc => "Arc BC",
            Section::ArcAb => "Arc AB",
            Section::LineDa => "Line DA",
            Section::ArcCd => "Arc CD",
        }
    }
}

/// The geometry of one section.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Straight segments through the points, first to last (at least one point).
    Polyline(Vec<Point2>),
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

impl Shape {
    /// Where the shape starts.
    pub fn start(&self) -> Point2 {
        match self {
            Shape::Polyline(points) => points[0],
            Shape::Line { start, .. } => *start,
            Shape::Arc(arc) => arc.start,
        }
    }

    /// Where the shape ends.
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

/// One section of the outline and its geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    /// Which section it is.
    pub part: Section,
    /// Its geometry, in outline order.
    pub shape: Shape,
}

/// The closed outline of the pulley, body frame (= fixed frame at θ = 0), counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// Arc BC, Arc AB, Line DA, Arc CD; each piece ends where the next one starts and the last
    /// ends at the start of the first.
    pub pieces: [Piece; 4],
    /// The bend radius the outline was rounded to (`profile::rounding`), or `None` for the
    /// solver's own outline. A rounded outline is not the method's: its error figures are
    /// the rotation check's.
    pub rounded_to: Option<f64>,
}

/// The outline's corner points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corners {
    /// End of Arc AB (on −x for a 90° range).
    pub a: Point2,
    /// Where Arc BC meets Arc AB, on +y.
    pub b: Point2,
    /// Start of Arc BC, on +x.
    pub c: Point2,
    /// Where Line DA meets Arc CD.
    pub d: Point2,
}

/// Closes `profile`: the default closure for the paper's method, or for another method when it
/// is convex and clear of every cable line; otherwise the cut closure (see the module docs).
///
/// For an unsatisfied profile Arc AB holds the points computed before the failure (A is the
/// last of them, or B when there is none); the outline still closes and the validator reports it.
pub fn close(profile: &Profile) -> Outline {
    if profile.options.method != Method::Paper
        && let ClosureKind::Cut(cut) = closure::outcome(profile)
    {
        return close_with(profile, &cut);
    }
    close_default(profile)
}

/// Arc BC and Arc AB of `profile` as pieces.
fn cable_pieces(profile: &Profile) -> [Piece; 2] {
    let mut arc_ab = Vec::with_capacity(profile.arc_ab.len() + 1);
    arc_ab.push(profile.arc_bc.b());
    arc_ab.extend_from_slice(&profile.arc_ab);
    [
        Piece {
            part: Section::ArcBc,
            shape: Shape::Polyline(profile.arc_bc.points.clone()),
        },
        Piece {
            part: Section::ArcAb,
            shape: Shape::Polyline(arc_ab),
        },
    ]
}

/// The default closure: Line DA straight, Arc CD about O of radius l_OC.
fn close_default(profile: &Profile) -> Outline {
    let l_oc = profile.design.l_oc;
    let c = profile.arc_bc.c();
    let d = Point2::new(0.0, -l_oc);
    let [arc_bc, arc_ab] = cable_pieces(profile);
    let a = arc_ab.shape.end();
    Outline {
        pieces: [
            arc_bc,
            arc_ab,
            Piece {
                part: Section::LineDa,
                shape: Shape::Line { start: a, end: d },
            },
            Piece {
                part: Section::ArcCd,
                shape: Shape::Arc(Arc {
                    center: Point2::origin(),
                    radius: l_oc,
                    start: d,
                    end: c,
                    // D on −y measured as a turn: Arc CD runs over polar angles [3π/2, 2π].
                    start_angle: wrap_tau(angle_of(d.coords)),
                    sweep: FRAC_PI_2,
                }),
            },
        ],
        rounded_to: None,
    }
}

/// The outline with the cut closure `cut` (A … C).
fn close_with(profile: &Profile, cut: &Closure) -> Outline {
    let nodes = &cut.nodes;
    let last = nodes.len() - 1;
    // D: the start of the first arc edge, else the vertex before C.
    let d = nodes[..last]
        .iter()
        .position(|n| n.arc)
        .unwrap_or(last.saturating_sub(1));
    let line: Vec<Point2> = nodes[..=d].iter().map(|n| n.at).collect();
    let line_da = match line.as_slice() {
        [start, end] => Shape::Line {
            start: *start,
            end: *end,
        },
        _ => Shape::Polyline(line),
    };
    let arc = |i: usize| circle_arc(nodes[i].at, nodes[i + 1].at, cut.radius);
    let arc_cd = if d + 1 == last && nodes[d].arc {
        Shape::Arc(arc(d))
    } else {
        let mut points = Vec::new();
        for (i, node) in nodes.iter().enumerate().take(last).skip(d) {
            if node.arc {
                let sampled = arc(i).sample(ARC_SAMPLING);
                points.extend_from_slice(&sampled[..sampled.len() - 1]);
            } else {
                points.push(node.at);
            }
        }
        points.push(nodes[last].at);
        Shape::Polyline(points)
    };
    let [arc_bc, arc_ab] = cable_pieces(profile);
    Outline {
        pieces: [
            arc_bc,
            arc_ab,
            Piece {
                part: Section::LineDa,
                shape: line_da,
            },
            Piece {
                part: Section::ArcCd,
                shape: arc_cd,
            },
        ],
        rounded_to: None,
    }
}

/// The counter-clockwise arc about O of radius `radius` from `start` to `end`.
fn circle_arc(start: Point2, end: Point2, radius: f64) -> Arc {
    let start_angle = angle_of(start.coords);
    Arc {
        center: Point2::origin(),
        radius,
        start,
        end,
        start_angle,
        sweep: (angle_of(end.coords) - start_angle).rem_euclid(TAU),
    }
}

impl Outline {
    /// The piece of `part`.
    pub fn piece(&self, part: Section) -> &Piece {
        &self.pieces[part as usize]
    }

    /// The outline of a closed polygon whose edges know their parts (a rounded outline): every
    /// piece becomes a polyline, true arcs included.
    pub fn from_polyline(poly: &Contour<Section>, rounded_to: Option<f64>) -> Outline {
        let piece = |part: Section| {
            let points: Vec<Point2> = poly.indices_of(part).map(|i| poly.points[i]).collect();
            Piece {
                part,
                shape: Shape::Polyline(points),
            }
        };
        Outline {
            pieces: Section::ALL.map(piece),
            rounded_to,
        }
    }

    /// A, B, C and D.
    pub fn corners(&self) -> Corners {
        Corners {
            c: self.piece(Section::ArcBc).shape.start(),
            b: self.piece(Section::ArcAb).shape.start(),
            a: self.piece(Section::LineDa).shape.start(),
            d: self.piece(Section::ArcCd).shape.start(),
        }
    }

    /// The closed polygon as exported: solver points as they are, true arcs sampled so that no
    /// chord's sagitta exceeds `tolerance` (mm; callers use 0.005 by default).
    pub fn polyline(&self, tolerance: f64) -> Contour<Section> {
        let mut out = Contour::default();
        for piece in &self.pieces {
            let points = piece.shape.vertices(tolerance);
            // The last point is the next piece's first.
            for &p in &points[..points.len().saturating_sub(1)] {
                out.push(p, 0.0, piece.part);
            }
        }
        out
    }
}

/// The queries of an outline's contour, whose every segment knows its section: vertex 0 is C
/// and the sections follow in outline order (Arc BC, Arc AB, Line DA, Arc CD), each once, as
/// `close` and `from_edges` make them. A junction vertex (C, B, A, D) belongs to the sections of
/// both its segments. The sections being in order, where one starts is a binary search.
impl Contour<Section> {
    /// A closed polygon from its vertices and the section of each edge. The sections must run
    /// in outline order, each once, cyclically; the polygon is turned so that vertex 0 starts
    /// Arc BC. A section without edges starts where the next one does. `None` when the lengths
    /// differ, there is no Arc BC edge or the sections are out of order.
    pub fn from_edges(vertices: Vec<Point2>, edge_parts: Vec<Section>) -> Option<Self> {
        if vertices.is_empty() || edge_parts.len() != vertices.len() {
            return None;
        }
        let mut out = Contour::straight(vertices, edge_parts);
        let first = out.run_start(&Section::ArcBc)?;
        out.points.rotate_left(first);
        out.tags.rotate_left(first);
        if out.tags.windows(2).any(|w| w[1] < w[0]) {
            return None;
        }
        Some(out)
    }

    /// Index of the vertex where `part` starts (C for Arc BC, B for Arc AB, A, D); the length
    /// when `part` and every section after it have no edge.
    pub fn start_of(&self, part: Section) -> usize {
        self.tags.partition_point(|&p| p < part)
    }

    /// The sections of the edges arriving at and leaving vertex `i`.
    pub fn parts_at(&self, i: usize) -> (Section, Section) {
        let (&before, &after) = self.tags_at(i);
        (before, after)
    }

    /// Whether vertex `i` is a point of `part` (its end points included).
    pub fn vertex_in(&self, i: usize, part: Section) -> bool {
        let (before, after) = self.parts_at(i);
        before == part || after == part
    }

    /// The section of vertex `i` for messages: the section of the edge leaving it, except at
    /// the end points of the cable's sections, which are named for Arc BC (C, B) and Arc AB (A).
    pub fn part_of_vertex(&self, i: usize) -> Section {
        let (before, after) = self.parts_at(i);
        match (before, after) {
            (Section::ArcCd, Section::ArcBc) | (Section::ArcBc, Section::ArcAb) => Section::ArcBc,
            (Section::ArcAb, _) => Section::ArcAb,
            (_, after) => after,
        }
    }

    /// The outline's name of vertex `i` when it is a junction of two sections: "C", "B", "A",
    /// "D".
    pub fn junction(&self, i: usize) -> Option<&'static str> {
        let names = [
            (Section::ArcBc, "C"),
            (Section::ArcAb, "B"),
            (Section::LineDa, "A"),
            (Section::ArcCd, "D"),
        ];
        names
            .iter()
            .find(|(part, _)| self.start_of(*part) == i)
            .map(|&(_, name)| name)
    }

    /// The vertices of `part` from its start to its end inclusive, as indices (the end of Arc CD
    /// is vertex 0, C).
    pub fn indices_of(&self, part: Section) -> impl Iterator<Item = usize> + '_ {
        let first = self.start_of(part);
        let count = self.tags.partition_point(|&p| p <= part) - first;
        (0..=count).map(move |k| (first + k) % self.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::model::{Design, SolverOptions};
    use crate::profile;

    use crate::profile::paper_optimum_at as paper;

    #[test]
    fn pieces_join_end_to_start() {
        let outline = close(&paper(90));
        for k in 0..4 {
            let here = &outline.pieces[k].shape;
            let next = &outline.pieces[(k + 1) % 4].shape;
            assert_eq!(here.end(), next.start(), "piece {k}");
            assert_eq!(outline.pieces[k].part, Section::ALL[k]);
        }
        // C = (l_OC, 0), B = (0, r(90°)) = (0, 36 − 0.09·90), and A = P_N turned back by 90°,
        // (−y_N, 0) with y_N = 14.894764556 at N = 90 (docs/method.md#reference-figures).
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
        let arc_cd = match &outline.piece(Section::ArcCd).shape {
            Shape::Arc(arc) => *arc,
            other => panic!("Arc CD is {other:?}"),
        };
        let chords = arc_cd.chord_count(0.005);
        // 90 Arc BC edges, 90 Arc AB edges, one line, the arc's chords.
        assert_eq!(poly.len(), 90 + 90 + 1 + chords);
        assert_eq!(poly.start_of(Section::ArcBc), 0);
        assert_eq!(poly.start_of(Section::ArcAb), 90);
        assert_eq!(poly.start_of(Section::LineDa), 180);
        assert_eq!(poly.start_of(Section::ArcCd), 181);
        assert_eq!(poly.parts_at(90), (Section::ArcBc, Section::ArcAb));
        assert_eq!(poly.part_of_vertex(0), Section::ArcBc);
        assert_eq!(poly.part_of_vertex(90), Section::ArcBc);
        assert_eq!(poly.part_of_vertex(180), Section::ArcAb);
        assert_eq!(poly.part_of_vertex(181), Section::ArcCd);
        assert_eq!(
            poly.indices_of(Section::LineDa).collect::<Vec<_>>(),
            [180, 181]
        );
        assert_eq!(poly.indices_of(Section::ArcCd).last(), Some(0));
        assert!(poly.vertex_in(0, Section::ArcCd) && poly.vertex_in(0, Section::ArcBc));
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
        assert_eq!(
            poly.start_of(Section::ArcAb),
            poly.start_of(Section::LineDa)
        );
        assert_eq!(poly.points[poly.start_of(Section::LineDa)], c.b);
    }
}
