//! Is the closed polygon as exported simple and convex?
//!
//! A closed polygon whose every turn is to the left and whose turns add up to one full turn is
//! convex and simple. So the check measures the turning angle at every vertex; only when that
//! test fails does it search for self-intersections edge against edge (O(n²), which a failing
//! outline can afford), so that a concave but simple outline is told apart from a crossing one.
//!
//! Takes the exported polygon; gives `ShapeCheck`: convex or not, the smallest and largest turn
//! and the findings (concave runs; the crossing edges, one finding for all, or else a loop
//! that does not turn once). Layout: `turns`, `check`, then the two
//! searches a failing outline gets (`concave_runs`, `crossings`).

use super::{Check, Finding, Location, Severity};
use crate::geom::eps;
use crate::geom::{Contour, Point2, cross};
use crate::profile::outline::Section;
use std::f64::consts::{PI, TAU};

pub(crate) struct ShapeCheck {
    pub findings: Vec<Finding>,
    pub convex: bool,
    /// Smallest and largest turning angle (radians).
    pub min_turn: f64,
    pub max_turn: f64,
}

/// Signed turning angle at each vertex (> 0 left), in (−π, π].
fn turns(poly: &Contour<Section>) -> Vec<f64> {
    (0..poly.len())
        .map(|i| {
            let v = &poly.points;
            let a = v[i] - v[poly.prev(i)];
            let b = v[poly.next(i)] - v[i];
            cross(a, b).atan2(a.dot(&b))
        })
        .collect()
}

pub(crate) fn check(poly: &Contour<Section>) -> ShapeCheck {
    let mut findings = Vec::new();
    if poly.len() < 3 {
        findings.push(finding(
            Severity::Error,
            format!("the outline has {} vertices; a polygon needs 3", poly.len()),
            Location::default(),
        ));
        return ShapeCheck {
            findings,
            convex: false,
            min_turn: 0.0,
            max_turn: 0.0,
        };
    }
    let mut convex = true;
    for i in 0..poly.len() {
        let length = (poly.points[poly.next(i)] - poly.points[i]).norm();
        if length.is_nan() || length < eps::SAME_POINT {
            convex = false;
            findings.push(finding(
                Severity::Error,
                format!(
                    "edge {i} → {} has zero length ({length:.1e} mm)",
                    poly.next(i)
                ),
                vertex_location(poly, i),
            ));
        }
    }
    let turns = turns(poly);
    convex &= concave_runs(poly, &turns, &mut findings);
    let total: f64 = turns.iter().sum();
    // A loop that crosses itself winds twice; the crossing is the one cause to tell.
    let crossing = if convex && (total - TAU).abs() <= eps::WINDING {
        None
    } else {
        crossings(poly)
    };
    if let Some(crossing) = crossing {
        convex = false;
        findings.push(crossing);
    } else if (total - TAU).abs() > eps::WINDING {
        convex = false;
        findings.push(finding(
            Severity::Error,
            format!(
                "the turns add up to {:.3}° instead of 360°: the outline is not one \
                 counter-clockwise loop",
                total.to_degrees()
            ),
            Location::default(),
        ));
    }
    let min_turn = turns.iter().cloned().fold(f64::INFINITY, f64::min);
    let max_turn = turns.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    ShapeCheck {
        findings,
        convex,
        min_turn,
        max_turn,
    }
}

/// One finding per run of consecutive right turns or reversals; true when there is none.
fn concave_runs(poly: &Contour<Section>, turns: &[f64], findings: &mut Vec<Finding>) -> bool {
    let bad = |t: f64| !(-eps::STRAIGHT_TURN..=PI - eps::STRAIGHT_TURN).contains(&t);
    let mut ok = true;
    let mut i = 0;
    while i < turns.len() {
        if !bad(turns[i]) {
            i += 1;
            continue;
        }
        ok = false;
        let first = i;
        while i < turns.len() && bad(turns[i]) {
            i += 1;
        }
        let last = i - 1;
        let worst = (first..=last)
            .min_by(|&a, &b| turns[a].total_cmp(&turns[b]))
            .unwrap_or(first);
        let what = if turns[worst] > 0.0 {
            "reverses (a spike)".to_string()
        } else {
            format!("turns right by {:.4}°: concave", -turns[worst].to_degrees())
        };
        let span = if first == last {
            String::new()
        } else {
            format!(" ({} vertices {first}…{last} turn right)", last - first + 1)
        };
        findings.push(finding(
            Severity::Error,
            format!(
                "the outline {what} at vertex {worst} of {}{span}",
                poly.part_of_vertex(worst).name()
            ),
            vertex_location(poly, worst),
        ));
    }
    ok
}

/// One finding for every pair of non-adjacent edges that touch or cross (one cause: the loop
/// crosses itself), with how many pairs, the edges' span and the first pair; `None` when no
/// edges meet.
fn crossings(poly: &Contour<Section>) -> Option<Finding> {
    let n = poly.len();
    let v = &poly.points;
    let mut pairs = Vec::new();
    for i in 0..n {
        let (a, b) = (v[i], v[poly.next(i)]);
        for j in i + 2..n {
            if (j + 1) % n == i {
                continue;
            }
            if segments_meet(a, b, v[j], v[poly.next(j)]) {
                pairs.push((i, j));
            }
        }
    }
    let &(i, j) = pairs.first()?;
    let last = pairs.iter().map(|p| p.0).max().unwrap_or(i);
    let span = if pairs.len() == 1 {
        String::from("edge")
    } else {
        format!(
            "{} pairs of edges cross between edges {i} and {last}, the first: edge",
            pairs.len()
        )
    };
    Some(finding(
        Severity::Error,
        format!(
            "the outline intersects itself: {span} {i} ({}) meets edge {j} ({})",
            poly.tags[i].name(),
            poly.tags[j].name()
        ),
        vertex_location(poly, i),
    ))
}

/// Whether the closed segments [a, b] and [c, d] share a point.
fn segments_meet(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let boxes_overlap = a.x.min(b.x) <= c.x.max(d.x)
        && c.x.min(d.x) <= a.x.max(b.x)
        && a.y.min(b.y) <= c.y.max(d.y)
        && c.y.min(d.y) <= a.y.max(b.y);
    if !boxes_overlap {
        return false;
    }
    let side = |p: Point2, q: Point2, r: Point2| cross(q - p, r - p);
    let (d1, d2) = (side(a, b, c), side(a, b, d));
    let (d3, d4) = (side(c, d, a), side(c, d, b));
    // With overlapping boxes, collinear touching counts as meeting.
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

fn vertex_location(poly: &Contour<Section>, i: usize) -> Location {
    Location::at_vertex(i, poly.part_of_vertex(i), poly.points[i])
}

fn finding(severity: Severity, message: String, location: Location) -> Finding {
    Finding {
        check: Check::Convexity,
        severity,
        message,
        location,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::tests::hand_made;
    use crate::model::{Design, SolverOptions};
    use crate::profile::outline::{self, Section};
    use crate::profile::{self};

    #[test]
    fn paper_optimum_is_convex() {
        for steps in [90, 450] {
            let p = profile::solve(
                &Design::paper_optimum(),
                &SolverOptions {
                    steps,
                    ..SolverOptions::default()
                },
            );
            let poly = outline::close(&p).contour.flatten(0.005);
            let shape = check(&poly);
            assert!(shape.convex, "N = {steps}: {:#?}", shape.findings);
            assert!(shape.findings.is_empty());
            assert!(shape.min_turn > -eps::STRAIGHT_TURN);
        }
    }

    #[test]
    fn dent_in_arc_ab_is_flagged_at_its_vertex() {
        // Arc AB from B = (0, 30) to A = (−20, 0) with a dent at (−10, 10).
        let arc_ab = vec![
            Point2::new(-10.0, 25.0),
            Point2::new(-10.0, 10.0),
            Point2::new(-20.0, 5.0),
            Point2::new(-20.0, 0.0),
        ];
        let poly = hand_made(arc_ab).contour.flatten(0.005);
        let dent = poly.start_of(Section::ArcAb) + 2;
        assert_eq!(poly.points[dent], Point2::new(-10.0, 10.0));
        let shape = check(&poly);
        assert!(!shape.convex);
        assert_eq!(shape.findings.len(), 1, "{:#?}", shape.findings);
        let f = &shape.findings[0];
        assert_eq!(f.severity, Severity::Error);
        assert_eq!(f.location.vertex, Some(dent));
        assert_eq!(f.location.part, Some(Section::ArcAb));
        assert!(f.message.contains("concave"), "{}", f.message);
    }

    #[test]
    fn bow_tie_is_not_simple() {
        // Arc AB crosses over Arc BC's chord region and back: the loop intersects itself.
        let arc_ab = vec![
            Point2::new(25.0, 35.0),
            Point2::new(20.0, -10.0),
            Point2::new(-20.0, 0.0),
        ];
        let poly = hand_made(arc_ab).contour.flatten(0.005);
        let shape = check(&poly);
        assert!(!shape.convex);
        assert!(
            shape
                .findings
                .iter()
                .any(|f| f.message.contains("intersects itself")),
            "{:#?}",
            shape.findings
        );
    }
}
