//! Rounding a convex outline to a cable's minimum bend radius.
//!
//! Takes the exported polygon (a `Contour<Section>` of straight edges, convex, counter-clockwise)
//! and a radius R; gives the polygon a cable of bend radius R actually lies on, and how far each
//! vertex moved. That shape is the morphological *opening* of the outline by a disc of radius R:
//! the union of every disc of radius R inside it. A taut cable that cannot bend tighter than R
//! wraps exactly that boundary; where the outline is already no tighter than R, the opening is
//! the outline itself.
//!
//! For a convex polygon the opening is built in two exact steps:
//! 1. erosion: the intersection of the edges' half-planes, each moved inwards by R (a convex
//!    polygon Q whose every edge lies on one moved edge line);
//! 2. dilation: Q grown by R, i.e. every edge of Q moved back out onto its original line, and a
//!    circular arc of radius R about each vertex of Q between the normals of its two edges.
//!
//! The arcs are sampled so that no chord's sagitta exceeds the tolerance. Each output edge keeps
//! the part (Arc BC, Arc AB, …) of the original edge it lies on. A fillet between the cable's two
//! parts is split where the normals meet, so B moves to its middle; a fillet between a cable part
//! and a closure (at C and A) belongs to the cable part, which the cable lies on. Pure geometry: no I/O.

use super::outline::Section;
use crate::geom::eps;
use crate::geom::halfplane::{self, HalfPlane, Labelled};
use crate::geom::{self, Contour, Point2, Vec2, cross, dist};
use std::f64::consts::TAU;

/// A rounded outline.
#[derive(Clone, Debug, PartialEq)]
pub struct Rounded {
    /// The radius the outline was rounded to (mm).
    pub radius: f64,
    /// The rounded polygon, counter-clockwise, vertex 0 at the start of Arc BC.
    pub polygon: Contour<Section>,
    /// For every vertex of the input, how far the rounded outline lies inside it (mm, ≥ 0).
    pub departure: Vec<f64>,
}

/// Why an outline could not be rounded.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum RoundingError {
    #[error("the rounding radius {0} mm is not a positive finite number")]
    Radius(f64),
    #[error("the outline is not convex (it turns right at vertex {0})")]
    NotConvex(usize),
    #[error("no disc of radius {0} mm fits inside the outline")]
    TooThin(f64),
}

/// One edge's half-plane, moved inwards by R.
#[derive(Clone, Copy, Debug)]
struct MovedEdge {
    /// Index of the original edge.
    edge: usize,
    plane: HalfPlane,
}

/// The opening of `poly` by a disc of `radius` (mm), arcs sampled to `tolerance` (mm).
pub fn round(
    poly: &Contour<Section>,
    radius: f64,
    tolerance: f64,
) -> Result<Rounded, RoundingError> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(RoundingError::Radius(radius));
    }
    check_convex(poly)?;
    let lines = moved_lines(&poly.points, radius);
    let eroded = erode(&lines).ok_or(RoundingError::TooThin(radius))?;
    let (vertices, edge_parts) = dilate(poly, &lines, &eroded, radius, tolerance);
    let polygon =
        Contour::from_edges(vertices, edge_parts).ok_or(RoundingError::TooThin(radius))?;
    let departure = departures(&poly.points, &eroded, radius);
    Ok(Rounded {
        radius,
        polygon,
        departure,
    })
}

fn check_convex(poly: &Contour<Section>) -> Result<(), RoundingError> {
    let v = &poly.points;
    for i in 0..poly.len() {
        let a = v[i] - v[poly.prev(i)];
        let b = v[poly.next(i)] - v[i];
        if a.norm() < eps::ZERO_LENGTH || b.norm() < eps::ZERO_LENGTH {
            continue;
        }
        let turn = cross(a, b).atan2(a.dot(&b));
        if turn.is_nan() || turn < -eps::STRAIGHT_TURN {
            return Err(RoundingError::NotConvex(i));
        }
    }
    Ok(())
}

/// Every edge of non-zero length of the closed polygon `v` as a half-plane moved inwards by
/// `radius`.
fn moved_lines(v: &[Point2], radius: f64) -> Vec<MovedEdge> {
    halfplane::edge_planes(v)
        .into_iter()
        .map(|(edge, h)| MovedEdge {
            edge,
            plane: h.moved(-radius),
        })
        .collect()
}

/// Step 1: the intersection of the moved half-planes; each corner labelled with the index
/// into `lines` of its outgoing edge's line. `None` when nothing is left.
fn erode(lines: &[MovedEdge]) -> Option<Vec<Labelled>> {
    let planes: Vec<HalfPlane> = lines.iter().map(|l| l.plane).collect();
    halfplane::intersect(&planes)
}

/// Step 2: the eroded polygon grown by `radius`: each edge moved back out onto its original
/// line, an arc about each vertex. Gives the vertices and the part of each edge.
fn dilate(
    poly: &Contour<Section>,
    lines: &[MovedEdge],
    eroded: &[Labelled],
    radius: f64,
    tolerance: f64,
) -> (Vec<Point2>, Vec<Section>) {
    let mut vertices = Vec::new();
    let mut parts = Vec::new();
    let m = eroded.len();
    for j in 0..m {
        let (q, out_label) = eroded[j];
        let in_label = eroded[(j + m - 1) % m].1;
        let (n_in, n_out) = (lines[in_label].plane.normal, lines[out_label].plane.normal);
        let start = n_in.y.atan2(n_in.x);
        let sweep = (n_out.y.atan2(n_out.x) - start).rem_euclid(TAU);
        let chords = chord_count(sweep, radius, tolerance);
        for c in 0..=chords {
            let a = start + sweep * c as f64 / chords.max(1) as f64;
            let p = q + Vec2::new(a.cos(), a.sin()) * radius;
            if c == chords {
                // The arc's last point starts the straight edge on the outgoing line.
                vertices.push(p);
                parts.push(poly.tags[lines[out_label].edge]);
            } else {
                let mid = start + sweep * (c as f64 + 0.5) / chords as f64;
                vertices.push(p);
                parts.push(nearest_part(poly, lines, in_label, out_label, mid));
            }
        }
    }
    drop_repeats(vertices, parts)
}

/// Chords for an arc of `sweep` radians and `radius` with sagitta ≤ `tolerance`; 0 for no turn.
fn chord_count(sweep: f64, radius: f64, tolerance: f64) -> usize {
    if sweep <= eps::ANGLE_TIE {
        return 0;
    }
    geom::chord_count(sweep, radius, tolerance)
}

/// The part of a fillet chord of normal direction `angle` between the lines `from` and `to`. A
/// fillet between a part the cable runs on (Arc BC, Arc AB) and one it does not (Line DA,
/// Arc CD) belongs to the cable's part, as the cable lies on it; otherwise the chord takes the
/// part of the original edge, among the lines `from` ..= `to` (cyclic), whose normal is nearest.
fn nearest_part(
    poly: &Contour<Section>,
    lines: &[MovedEdge],
    from: usize,
    to: usize,
    angle: f64,
) -> Section {
    let carries = |p: Section| matches!(p, Section::ArcBc | Section::ArcAb);
    let (a, b) = (poly.tags[lines[from].edge], poly.tags[lines[to].edge]);
    match (carries(a), carries(b)) {
        (true, false) => return a,
        (false, true) => return b,
        _ => {}
    }
    let mut best = (f64::INFINITY, from);
    let mut k = from;
    loop {
        let n = lines[k].plane.normal;
        let off = (n.y.atan2(n.x) - angle + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0;
        if off.abs() < best.0 {
            best = (off.abs(), k);
        }
        if k == to {
            break;
        }
        k = (k + 1) % lines.len();
    }
    poly.tags[lines[best.1].edge]
}

/// Drops vertices that repeat the one before (an edge of Q of zero length, an arc of no turn).
fn drop_repeats(vertices: Vec<Point2>, parts: Vec<Section>) -> (Vec<Point2>, Vec<Section>) {
    let n = vertices.len();
    let mut keep_v = Vec::with_capacity(n);
    let mut keep_p: Vec<Section> = Vec::with_capacity(n);
    for (i, (&p, &part)) in vertices.iter().zip(&parts).enumerate() {
        let next = vertices[(i + 1) % n];
        if dist(p, next) < eps::SAME_POINT && n > 3 {
            continue;
        }
        keep_v.push(p);
        keep_p.push(part);
    }
    (keep_v, keep_p)
}

/// How far each vertex of the outline lies outside the rounded outline: its distance to the
/// eroded polygon, less the radius. The nearest edge of the eroded polygon moves forward with
/// the vertex (both run counter-clockwise), so one walk finds them all.
fn departures(vertices: &[Point2], eroded: &[Labelled], radius: f64) -> Vec<f64> {
    let m = eroded.len();
    let edge = |j: usize, x: Point2| segment_distance(x, eroded[j % m].0, eroded[(j + 1) % m].0);
    let Some(first) = vertices.first() else {
        return Vec::new();
    };
    let mut j = (0..m)
        .min_by(|&a, &b| edge(a, *first).total_cmp(&edge(b, *first)))
        .unwrap_or(0);
    vertices
        .iter()
        .map(|&x| {
            let mut steps = 0;
            while steps < m && edge(j + 1, x) <= edge(j, x) {
                j = (j + 1) % m;
                steps += 1;
            }
            (edge(j, x) - radius).max(0.0)
        })
        .collect()
}

fn segment_distance(x: Point2, a: Point2, b: Point2) -> f64 {
    let ab = b - a;
    let length2 = ab.norm_squared();
    let t = if length2 > 0.0 {
        ((x - a).dot(&ab) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist(x, a + ab * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::model::{Design, Method, SolverOptions};
    use crate::profile::{self, outline};

    /// A square of side 20 about O, all edges Arc BC except one of each other part.
    fn square() -> Contour<Section> {
        let v = [(10.0, -10.0), (10.0, 10.0), (-10.0, 10.0), (-10.0, -10.0)]
            .map(|(x, y)| Point2::new(x, y))
            .to_vec();
        let parts = vec![
            Section::ArcBc,
            Section::ArcAb,
            Section::LineDa,
            Section::ArcCd,
        ];
        Contour::from_edges(v, parts).expect("a valid polygon")
    }

    fn area(v: &[Point2]) -> f64 {
        let n = v.len();
        0.5 * (0..n)
            .map(|i| cross(v[i].coords, v[(i + 1) % n].coords))
            .sum::<f64>()
    }

    #[test]
    fn square_gets_four_fillets() {
        let r = round(&square(), 2.0, 1e-4).expect("rounds");
        // Area of a 20 × 20 square with corners of radius 2: 400 − (4 − π)·4.
        let exact = 400.0 - (4.0 - std::f64::consts::PI) * 4.0;
        assert_near!(area(&r.polygon.points), exact, 1e-3);
        // Each corner moves in by r·(√2 − 1).
        for d in &r.departure {
            assert_near!(*d, 2.0 * (2f64.sqrt() - 1.0), 1e-9);
        }
        // Every vertex stays inside the square and no edge is longer than the straight part.
        for p in &r.polygon.points {
            assert!(p.x.abs() <= 10.0 + 1e-12 && p.y.abs() <= 10.0 + 1e-12);
        }
        assert_eq!(r.polygon.start_of(Section::ArcBc), 0);
    }

    #[test]
    fn a_circle_wider_than_the_radius_is_left_alone() {
        let n = 400;
        let v: Vec<Point2> = (0..n)
            .map(|k| {
                let a = TAU * k as f64 / n as f64;
                Point2::new(20.0 * a.cos(), 20.0 * a.sin())
            })
            .collect();
        let parts = vec![Section::ArcBc; n];
        let poly = Contour::from_edges(v, parts).expect("valid");
        let r = round(&poly, 2.0, 1e-4).expect("rounds");
        let worst = r.departure.iter().fold(0.0f64, |a, &b| a.max(b));
        // A vertex of turn δ moves in by R·(sec(δ/2) − 1).
        let delta = TAU / n as f64;
        assert_near!(worst, 2.0 * (1.0 / (delta / 2.0).cos() - 1.0), 1e-9);
        assert!(worst < 1e-4);
    }

    #[test]
    fn too_large_a_radius_and_concave_outlines_are_refused() {
        assert_eq!(
            round(&square(), 10.5, 1e-3),
            Err(RoundingError::TooThin(10.5))
        );
        assert_eq!(round(&square(), 0.0, 1e-3), Err(RoundingError::Radius(0.0)));
        let dent = vec![
            Point2::new(10.0, -10.0),
            Point2::new(10.0, 10.0),
            Point2::new(0.0, 0.0),
            Point2::new(-10.0, 10.0),
            Point2::new(-10.0, -10.0),
        ];
        let parts = vec![
            Section::ArcBc,
            Section::ArcAb,
            Section::ArcAb,
            Section::LineDa,
            Section::ArcCd,
        ];
        let poly = Contour::from_edges(dent, parts).expect("valid labels");
        assert_eq!(round(&poly, 1.0, 1e-3), Err(RoundingError::NotConvex(2)));
    }

    #[test]
    fn envelope_junction_b_is_the_corner() {
        let design = Design {
            f: Point2::new(-40.0, 0.0),
            e: Point2::new(39.0, -40.0),
            l_oc: 39.0,
            dc: -0.05,
            ..Design::paper_optimum()
        };
        let options = SolverOptions {
            method: Method::Envelope,
            ..SolverOptions::default()
        };
        let p = profile::solve(&design, &options);
        let poly = outline::close(&p).contour.flatten(0.005);
        let r = round(&poly, 2.0, 0.005).expect("rounds");
        let b = poly.start_of(Section::ArcAb);
        // On the cable's parts (D, between Line DA and Arc CD, is sharper still).
        let (worst, at) = (0..poly.start_of(Section::LineDa))
            .map(|i| (r.departure[i], i))
            .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a });
        assert_eq!(at, b, "the largest move is at B");
        assert!(worst > 0.05, "B moves in by {worst} mm");
        // The parts stay in order and the rounded outline is convex.
        assert!(check_convex(&r.polygon).is_ok());
        assert!(r.polygon.start_of(Section::ArcAb) > 0);
    }
}
