//! Closing a solved profile into the full outline of the pulley
//! (docs/method.md#closing-the-outline).
//!
//! Takes a `Profile`; gives an `Outline`: a kernel `geom::Contour<Section>`, counter-clockwise
//! from C, whose every segment is tagged with its section: Arc BC (C → B), Arc AB (B → A),
//! Line DA (A → D) and Arc CD (D → C). Arc BC and Arc AB are the straight edges through the
//! solver's points. The closure (Line DA and Arc CD) is the part no cable may touch:
//!
//! - the paper's method always gets the default closure: Line DA straight from A to
//!   D = (0, −l_OC), Arc CD the true circular arc about O of radius l_OC from D to C;
//! - any other method gets the default closure too when it is convex and inside every cable line
//!   of the range, and otherwise the cut closure of `profile::closure`: Line DA the straight
//!   edges from A to D, the first point where the closure meets the circle about O of radius
//!   l_OC, and Arc CD what follows, a true arc when it runs on that circle to C (else straight
//!   edges, the arcs in it sampled to `ARC_SAMPLING`; and when no part of the circle survives, D
//!   is the vertex before C and Arc CD the last straight edge).
//!
//! A true Arc CD stays one arc segment (a bulge) so that the DXF exporter can write it as one.
//! `Contour::flatten` of the outline's contour gives the closed polygon *as exported* (the arc
//! as chords within a chord tolerance, each tagged Arc CD), which is what the validator rotates
//! and what the drawing shows. The queries by section (where one starts, the sections at a
//! vertex, the junction names) are this module's `impl Contour<Section>`.
//!
//! The four named stretches are `Section`s (the manufactured part is `part::Part`). Methods
//! that take a section say `part` (`start_of`, `parts_at`, `part_of_vertex`), the word the
//! validator's findings and their JSON use. Arcs are the kernel's `geom::Arc`.

use super::Profile;
use super::closure::{self, Closure, ClosureKind};
use crate::geom::{Arc, Contour, Point2, angle_of};
use crate::model::Method;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, TAU};

/// Chord tolerance (mm) of the arcs of a cut closure that ends off the circle about O, where
/// Arc CD is straight edges.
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

/// The closed outline of the pulley, body frame (= fixed frame at θ = 0), counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// The outline from C, every segment tagged with its section, the sections in order (see
    /// the module docs): straight edges, and Arc CD one arc when it is a true arc.
    pub contour: Contour<Section>,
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

/// Arc BC and Arc AB of `profile` (C … up to A, A excluded) and A.
fn cable_sections(profile: &Profile) -> (Contour<Section>, Point2) {
    let arc_bc = &profile.arc_bc.points;
    let mut out = Contour::with_capacity(arc_bc.len() + profile.arc_ab.len() + 2);
    for &p in &arc_bc[..arc_bc.len().saturating_sub(1)] {
        out.push(p, 0.0, Section::ArcBc);
    }
    let b = profile.arc_bc.b();
    let Some((&a, before_a)) = profile.arc_ab.split_last() else {
        return (out, b);
    };
    for &p in std::iter::once(&b).chain(before_a) {
        out.push(p, 0.0, Section::ArcAb);
    }
    (out, a)
}

/// The default closure: Line DA straight, Arc CD about O of radius l_OC (a quarter turn).
fn close_default(profile: &Profile) -> Outline {
    let d = Point2::new(0.0, -profile.design.l_oc);
    let (mut contour, a) = cable_sections(profile);
    contour.push(a, 0.0, Section::LineDa);
    contour.push(d, (FRAC_PI_2 / 4.0).tan(), Section::ArcCd);
    Outline {
        contour,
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
    let (mut contour, _) = cable_sections(profile);
    for node in &nodes[..d] {
        contour.push(node.at, 0.0, Section::LineDa);
    }
    let arc = |i: usize| circle_arc(nodes[i].at, nodes[i + 1].at, cut.radius);
    if d + 1 == last && nodes[d].arc {
        contour.push(nodes[d].at, arc(d).bulge(), Section::ArcCd);
    } else {
        for (i, node) in nodes.iter().enumerate().take(last).skip(d) {
            if node.arc {
                let sampled = arc(i).sample(ARC_SAMPLING);
                for &p in &sampled[..sampled.len() - 1] {
                    contour.push(p, 0.0, Section::ArcCd);
                }
            } else {
                contour.push(node.at, 0.0, Section::ArcCd);
            }
        }
    }
    Outline {
        contour,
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
    /// A, B, C and D.
    pub fn corners(&self) -> Corners {
        let c = &self.contour;
        let at = |part: Section| c.points[c.start_of(part) % c.len()];
        Corners {
            c: at(Section::ArcBc),
            b: at(Section::ArcAb),
            a: at(Section::LineDa),
            d: at(Section::ArcCd),
        }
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
    use crate::geom::Segment;
    use crate::geom::tests::assert_near;
    use crate::model::{Design, SolverOptions};
    use crate::profile;

    use crate::profile::paper_optimum_at as paper;

    #[test]
    fn sections_in_order_and_corners() {
        let outline = close(&paper(90));
        let c = &outline.contour;
        assert!(c.tags.windows(2).all(|w| w[0] <= w[1]));
        // 90 Arc BC edges, 90 Arc AB edges, one line, one arc.
        assert_eq!(c.len(), 90 + 90 + 1 + 1);
        assert!(c.bulges[..181].iter().all(|&b| b == 0.0));
        let Segment::Arc(arc_cd) = c.segment(181) else {
            panic!("Arc CD is an arc")
        };
        assert_near!(arc_cd.radius, 36.0, 1e-12);
        assert_near!(arc_cd.center.coords.norm(), 0.0, 1e-12);
        assert_near!(arc_cd.sweep, FRAC_PI_2, 1e-15);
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
    fn polygon_counts_and_labels() {
        let outline = close(&paper(90));
        let poly = outline.contour.flatten(0.005);
        let Segment::Arc(arc_cd) = outline.contour.segment(181) else {
            panic!("Arc CD is an arc")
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
        assert_eq!(poly.junction(181), Some("D"));
        assert_eq!(poly.junction(182), None);
        assert_eq!(
            poly.indices_of(Section::LineDa).collect::<Vec<_>>(),
            [180, 181]
        );
        assert_eq!(poly.indices_of(Section::ArcCd).last(), Some(0));
        assert!(poly.vertex_in(0, Section::ArcCd) && poly.vertex_in(0, Section::ArcBc));
        // The chords lie on the circle about O, C and D among them.
        for i in poly.indices_of(Section::ArcCd) {
            assert_near!(poly.points[i].coords.norm(), 36.0, 1e-12);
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
        let poly = outline.contour.flatten(0.005);
        assert_eq!(
            poly.start_of(Section::ArcAb),
            poly.start_of(Section::LineDa)
        );
        assert_eq!(poly.points[poly.start_of(Section::LineDa)], c.b);
    }

    /// A polygon is turned so that Arc BC starts it; sections without edges start where the
    /// next one does, at the end (the length) when no later section has an edge.
    #[test]
    fn from_edges_turns_to_c_and_finds_empty_sections() {
        let square = [(1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0)]
            .map(|(x, y)| Point2::new(x, y))
            .to_vec();
        use Section::*;
        let c = Contour::from_edges(square.clone(), vec![LineDa, ArcCd, ArcBc, ArcAb])
            .expect("in order");
        assert_eq!(c.points[0], square[2]);
        assert_eq!(c.tags, [ArcBc, ArcAb, LineDa, ArcCd]);
        let cable_only =
            Contour::from_edges(square.clone(), vec![ArcBc, ArcBc, ArcAb, ArcAb]).expect("valid");
        assert_eq!(cable_only.start_of(ArcAb), 2);
        assert_eq!(cable_only.start_of(LineDa), 4);
        assert_eq!(cable_only.indices_of(ArcCd).collect::<Vec<_>>(), [0]);
        assert_eq!(cable_only.junction(2), Some("B"));
        assert!(Contour::from_edges(square.clone(), vec![ArcBc, LineDa, ArcAb, ArcCd]).is_none());
        assert!(Contour::from_edges(square, vec![ArcAb; 4]).is_none());
    }
}
