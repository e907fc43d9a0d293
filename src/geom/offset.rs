//! Offsetting a closed contour of lines and arcs by a signed distance: the one offset engine.
//!
//! Takes a `Contour<T>` and a distance (> 0: to the right of the direction of travel, i.e. outward
//! for a counter-clockwise contour; < 0: inward) and gives the offset `Contour`. Every segment
//! is offset exactly (a line is shifted, an arc keeps its centre and changes its radius). Where
//! two offset segments leave a gap (a corner on the side we offset towards) the gap is closed by
//! a round join — a true arc about the corner, which is the exact offset — or, between two lines
//! whose turn is so small that the mitre point lies within `tolerance` of that arc, by the mitre
//! point. Where they overlap, both are trimmed to their intersection; a segment that the trims
//! turn inside out is dropped and its neighbours are trimmed against each other, which is how the
//! inward offset of a convex contour loses edges shorter than the offset. Every offset segment
//! keeps the tag of the segment it came from; a round join takes the tag of the segment before
//! it.

use super::angle::{angle_of, signed_angle, wrap_pi};
use super::arc::Arc;
use super::contour::{Contour, Segment};
use super::eps;
use super::intersect::{circle_circle, line_circle};
use super::point::{Point2, Vec2, cross};
use std::collections::BTreeSet;
use std::f64::consts::FRAC_PI_2;
use thiserror::Error;

/// Why a contour could not be offset.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum OffsetError {
    /// An inward offset leaves nothing.
    #[error("offsetting a contour by {distance:.4} mm collapses it")]
    Collapsed {
        /// The offset (mm).
        distance: f64,
    },
    /// Neighbouring offset segments do not meet.
    #[error(
        "offsetting a contour by {distance:.4} mm failed near ({:.4}, {:.4}): neighbouring segments do not meet",
        at.x,
        at.y
    )]
    Failed {
        /// Near where.
        at: Point2,
        /// The offset (mm).
        distance: f64,
    },
}

/// The full curve an offset segment lies on.
#[derive(Clone, Copy, Debug)]
enum Carrier {
    Line { point: Point2, dir: Vec2 },
    Circle { center: Point2, radius: f64 },
}

/// An offset segment with its untrimmed ends.
#[derive(Clone, Copy, Debug)]
struct OffsetSegment {
    /// Index of the segment it came from.
    index: usize,
    source: Segment,
    carrier: Carrier,
    start: Point2,
    end: Point2,
}

/// How two consecutive offset segments meet.
#[derive(Clone, Copy, Debug)]
enum Join {
    /// Both end (and start) at this point.
    Point(Point2),
    /// A round join about the original corner, from the end of the first to the start of the
    /// second.
    Round {
        from: Point2,
        to: Point2,
        sweep: f64,
    },
}

impl Join {
    fn end_of_first(&self) -> Point2 {
        match *self {
            Join::Point(p) => p,
            Join::Round { from, .. } => from,
        }
    }

    fn start_of_second(&self) -> Point2 {
        match *self {
            Join::Point(p) => p,
            Join::Round { to, .. } => to,
        }
    }
}

/// The contour offset by `distance` (mm, > 0 outward for a counter-clockwise contour); joins
/// within `tolerance` (mm) of the exact offset.
pub fn offset<T: Clone>(
    contour: &Contour<T>,
    distance: f64,
    tolerance: f64,
) -> Result<Contour<T>, OffsetError> {
    if distance == 0.0 {
        return Ok(contour.clone());
    }
    let pieces = contour
        .segments()
        .enumerate()
        .filter(|(_, s)| s.chord() > eps::ZERO_LENGTH)
        .map(|(i, s)| offset_segment(i, s, distance))
        .collect::<Result<Vec<_>, _>>()?;
    let n = pieces.len();
    if n < 2 {
        return Err(OffsetError::Collapsed { distance });
    }
    let join_of = |a: usize, b: usize| {
        join(
            &pieces[a],
            &pieces[b],
            (a + 1) % n == b,
            distance,
            tolerance,
        )
    };
    // The live pieces as a ring (next/prev); joins[i] joins piece i to next[i].
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut joins = (0..n)
        .map(|i| join_of(i, next[i]))
        .collect::<Result<Vec<_>, _>>()?;
    let inverted_at = |i: usize, joins: &[Join], prev: &[usize]| {
        let (s, e) = (joins[prev[i]].start_of_second(), joins[i].end_of_first());
        trimmed_bulge(&pieces[i], s, e).is_none()
    };
    // Drop the first inverted piece, join its neighbours, look at them again, and repeat: only
    // the neighbours' trims change, so one pass over the ring does, with no rescan per drop.
    let mut inverted: BTreeSet<usize> = (0..n).filter(|&i| inverted_at(i, &joins, &prev)).collect();
    let mut alive = n;
    while let Some(k) = inverted.pop_first() {
        if alive <= 2 {
            return Err(OffsetError::Collapsed { distance });
        }
        let (p, q) = (prev[k], next[k]);
        next[p] = q;
        prev[q] = p;
        alive -= 1;
        joins[p] = join_of(p, q)?;
        for i in [p, q] {
            if inverted_at(i, &joins, &prev) {
                inverted.insert(i);
            } else {
                inverted.remove(&i);
            }
        }
    }
    // The live pieces in their original order, from the first.
    let first = (0..n)
        .find(|&i| next[prev[i]] == i)
        .expect("invariant: at least two pieces are alive");
    let mut order = Vec::with_capacity(alive);
    let mut i = first;
    loop {
        order.push(i);
        i = next[i];
        if i == first {
            break;
        }
    }
    let ring_joins: Vec<Join> = order.iter().map(|&i| joins[i]).collect();
    let m = order.len();
    let trimmed: Vec<(Point2, Point2)> = (0..m)
        .map(|k| {
            (
                ring_joins[(k + m - 1) % m].start_of_second(),
                ring_joins[k].end_of_first(),
            )
        })
        .collect();
    Ok(assemble(contour, &pieces, &order, &ring_joins, &trimmed))
}

fn assemble<T: Clone>(
    contour: &Contour<T>,
    pieces: &[OffsetSegment],
    alive: &[usize],
    joins: &[Join],
    trimmed: &[(Point2, Point2)],
) -> Contour<T> {
    let mut out = Contour::with_capacity(alive.len() * 2);
    for (k, &i) in alive.iter().enumerate() {
        let (s, e) = trimmed[k];
        let tag = &contour.tags[pieces[i].index];
        out.push(
            s,
            trimmed_bulge(&pieces[i], s, e).unwrap_or(0.0),
            tag.clone(),
        );
        if let Join::Round { from, sweep, .. } = joins[k] {
            out.push(from, (sweep / 4.0).tan(), tag.clone());
        }
    }
    out.normalised()
}

/// Right normal of a unit direction.
fn right(dir: Vec2) -> Vec2 {
    Vec2::new(dir.y, -dir.x)
}

fn offset_segment(index: usize, s: Segment, d: f64) -> Result<OffsetSegment, OffsetError> {
    match s {
        Segment::Line { start, end } => {
            let dir = (end - start).normalize();
            let shift = right(dir) * d;
            Ok(OffsetSegment {
                index,
                source: s,
                carrier: Carrier::Line {
                    point: start + shift,
                    dir,
                },
                start: start + shift,
                end: end + shift,
            })
        }
        Segment::Arc(arc) => {
            // The right side of a CCW arc is away from its centre.
            let radius = if arc.ccw() {
                arc.radius + d
            } else {
                arc.radius - d
            };
            if radius <= eps::SAME_POINT {
                return Err(OffsetError::Collapsed { distance: d });
            }
            let scale = radius / arc.radius;
            Ok(OffsetSegment {
                index,
                source: s,
                carrier: Carrier::Circle {
                    center: arc.center,
                    radius,
                },
                start: arc.center + (arc.start - arc.center) * scale,
                end: arc.center + (arc.end - arc.center) * scale,
            })
        }
    }
}

fn join(
    a: &OffsetSegment,
    b: &OffsetSegment,
    adjacent: bool,
    d: f64,
    tol: f64,
) -> Result<Join, OffsetError> {
    let turn = signed_angle(a.source.end_tangent(), b.source.start_tangent());
    if adjacent && turn.abs() < eps::TANGENT_JOIN {
        return Ok(Join::Point(a.end + (b.start - a.end) * 0.5));
    }
    if adjacent && turn * d > 0.0 {
        let both_lines = matches!(
            (a.carrier, b.carrier),
            (Carrier::Line { .. }, Carrier::Line { .. })
        );
        // Mitre point: |d|·(sec(turn/2) − 1) beyond the round join.
        let mitre_error = d.abs() * (1.0 / (0.5 * turn).cos() - 1.0);
        if both_lines && turn.abs() < FRAC_PI_2 && mitre_error <= tol {
            if let Some(p) = nearest_intersection(a.carrier, b.carrier, a.end) {
                return Ok(Join::Point(p));
            }
        }
        return Ok(Join::Round {
            from: a.end,
            to: b.start,
            sweep: turn,
        });
    }
    let reference = a.end + (b.start - a.end) * 0.5;
    nearest_intersection(a.carrier, b.carrier, reference)
        .map(Join::Point)
        .ok_or(OffsetError::Failed {
            at: a.source.end(),
            distance: d,
        })
}

/// Bulge of piece `p` trimmed to run from `s` to `e`; `None` when the trims turned it inside
/// out (or to nothing).
fn trimmed_bulge(p: &OffsetSegment, s: Point2, e: Point2) -> Option<f64> {
    match (p.source, p.carrier) {
        (Segment::Line { start, end }, _) => ((e - s).dot(&(end - start)) > 0.0).then_some(0.0),
        (Segment::Arc(arc), Carrier::Circle { center, .. }) => {
            let sweep = trimmed_sweep(&arc, center, s, e);
            (sweep * arc.sweep > 0.0).then(|| (sweep / 4.0).tan())
        }
        (Segment::Arc(_), Carrier::Line { .. }) => None,
    }
}

/// Sweep from `s` to `e` about `center`, continuing the original arc's direction (the trims
/// move the ends by much less than a half turn).
fn trimmed_sweep(arc: &Arc, center: Point2, s: Point2, e: Point2) -> f64 {
    let a0 = arc.start_angle;
    let a1 = a0 + arc.sweep;
    let angle = |p: Point2| angle_of(p - center);
    let s_angle = a0 + wrap_pi(angle(s) - a0);
    let e_angle = a1 + wrap_pi(angle(e) - a1);
    e_angle - s_angle
}

/// The intersection of the two carriers nearest to `reference`.
fn nearest_intersection(a: Carrier, b: Carrier, reference: Point2) -> Option<Point2> {
    let candidates = intersections(a, b);
    candidates.into_iter().flatten().min_by(|p, q| {
        (p - reference)
            .norm_squared()
            .total_cmp(&(q - reference).norm_squared())
    })
}

fn intersections(a: Carrier, b: Carrier) -> [Option<Point2>; 2] {
    match (a, b) {
        (Carrier::Line { point: p, dir: u }, Carrier::Line { point: q, dir: v }) => {
            let den = cross(u, v);
            if den.abs() < eps::DIVISOR {
                return [None, None];
            }
            let t = cross(q - p, v) / den;
            [Some(p + u * t), None]
        }
        (Carrier::Line { point, dir }, Carrier::Circle { center, radius })
        | (Carrier::Circle { center, radius }, Carrier::Line { point, dir }) => {
            line_circle(point, dir, center, radius)
        }
        (
            Carrier::Circle {
                center: c1,
                radius: r1,
            },
            Carrier::Circle {
                center: c2,
                radius: r2,
            },
        ) => circle_circle(c1, r1, c2, r2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::geom::{dist, signed_area};
    use std::f64::consts::PI;

    fn square(side: f64) -> Contour {
        let pts = [(0.0, 0.0), (side, 0.0), (side, side), (0.0, side)];
        Contour::polygon(pts.iter().map(|&(x, y)| Point2::new(x, y)).collect())
    }

    #[test]
    fn square_outward_is_rounded_and_exact() {
        let out = offset(&square(10.0), 2.0, 0.001).expect("offset");
        // Minkowski sum with a disc: side² + 4·side·d + π d².
        assert_near!(out.area(), 100.0 + 80.0 + PI * 4.0, 1e-9);
        assert_eq!(out.len(), 8);
    }

    /// A 6 × 4 rectangle grown by d with round joins: the Minkowski sum with a disc, of area
    /// A + P·d + π·d², four quarter circles of radius d at the corners; each segment keeps its
    /// edge's tag, each join the tag of the edge before it.
    #[test]
    fn rectangle_outward_has_the_minkowski_area() {
        let pts = [(0.0, 0.0), (6.0, 0.0), (6.0, 4.0), (0.0, 4.0)].map(|(x, y)| Point2::new(x, y));
        let rect = Contour::straight(pts.to_vec(), vec!['a', 'b', 'c', 'd']);
        let d = 1.5;
        let out = offset(&rect, d, 1e-6).expect("offset");
        assert_near!(out.area(), 24.0 + 20.0 * d + PI * d * d, 1e-12);
        assert_eq!(out.tags, ['a', 'a', 'b', 'b', 'c', 'c', 'd', 'd']);
        // Join k follows edge k / 2 round the corner that ends it.
        for (k, corner) in [(1, 1), (3, 2), (5, 3), (7, 0)] {
            let Segment::Arc(join) = out.segment(k) else {
                panic!("segment {k} is a round join");
            };
            assert_near!(join.radius, d, 1e-12);
            assert_near!(join.sweep, PI / 2.0, 1e-12);
            assert_near!(dist(join.center, pts[corner]), 0.0, 1e-12);
        }
    }

    /// A stadium (two half circles of radius r joined by lines of length L) offset by d is the
    /// stadium of radius r + d: area π(r + d)² + 2(r + d)L, its arcs about the same centres.
    #[test]
    fn stadium_offsets_are_stadiums() {
        let (r, l) = (2.0, 5.0);
        let mut stadium = Contour::default();
        stadium.push(Point2::new(0.0, -r), 0.0, ());
        stadium.push(Point2::new(l, -r), 1.0, ());
        stadium.push(Point2::new(l, r), 0.0, ());
        stadium.push(Point2::new(0.0, r), 1.0, ());
        assert_near!(stadium.area(), PI * r * r + 2.0 * r * l, 1e-12);
        for d in [0.75, -1.25] {
            let out = offset(&stadium, d, 1e-6).expect("offset");
            assert_near!(
                out.area(),
                PI * (r + d) * (r + d) + 2.0 * (r + d) * l,
                1e-12
            );
            assert_eq!(out.len(), 4);
            let Segment::Arc(end) = out.segment(1) else {
                panic!("segment 1 stays an arc");
            };
            assert_near!(end.radius, r + d, 1e-12);
            assert_near!(dist(end.center, Point2::new(l, 0.0)), 0.0, 1e-12);
        }
        assert!(offset(&stadium, -r, 1e-6).is_err());
    }

    #[test]
    fn square_inward_is_trimmed() {
        let inner = offset(&square(10.0), -2.0, 0.001).expect("offset");
        assert_eq!(inner.len(), 4);
        assert_near!(inner.area(), 36.0, 1e-9);
        assert_near!(inner.points[0].x, 2.0, 1e-12);
        assert_near!(inner.points[0].y, 2.0, 1e-12);
    }

    #[test]
    fn circle_offsets_change_the_radius() {
        let c = Contour::circle(Point2::new(1.0, 1.0), 5.0);
        let out = offset(&c, 1.5, 0.001).expect("out");
        assert_near!(out.area(), PI * 6.5 * 6.5, 1e-9);
        let inner = offset(&c, -1.5, 0.001).expect("in");
        assert_near!(inner.area(), PI * 3.5 * 3.5, 1e-9);
        assert!(offset(&c, -5.0, 0.001).is_err());
    }

    #[test]
    fn short_edges_vanish_on_inward_offsets() {
        // A square with one corner cut by a 0.5 mm chamfer: offsetting inward by 2 mm removes it.
        let pts = [
            (0.0, 0.0),
            (10.0, 0.0),
            (10.0, 9.5),
            (9.5, 10.0),
            (0.0, 10.0),
        ];
        let c = Contour::polygon(pts.iter().map(|&(x, y)| Point2::new(x, y)).collect());
        let inner = offset(&c, -2.0, 0.001).expect("offset");
        // The chamfer's offset line x + y = 19.5 − 2√2 = 16.67 misses the 8 × 8 square.
        assert_eq!(inner.len(), 4);
        assert_near!(signed_area(&inner.flatten(0.001).points), 36.0, 1e-9);
        let small = offset(&c, -0.1, 0.001).expect("offset");
        assert_eq!(small.len(), 5);
        let big = offset(&c, -4.9, 0.001).expect("offset");
        // 0.2 × 0.2 square; the chamfer line x + y ≤ 19.5 − 4.9√2 = 12.57 no longer cuts it.
        assert_near!(big.area(), 0.04, 1e-9);
        assert_eq!(big.len(), 4);
    }

    #[test]
    fn mitre_within_tolerance_for_small_turns() {
        // A regular 720-gon: turns of 0.5°; offset by 3 with tolerance 0.005 uses mitres.
        let n = 720;
        let c = Contour::polygon(
            (0..n)
                .map(|k| {
                    let a = k as f64 * 2.0 * PI / n as f64;
                    Point2::new(20.0 * a.cos(), 20.0 * a.sin())
                })
                .collect(),
        );
        let out = offset(&c, 3.0, 0.005).expect("offset");
        assert_eq!(out.len(), n);
        // Each edge moves out by 3; its mitre vertex lies at 20 + 3 / cos(π/n) from the centre.
        let r = out.points[0].coords.norm();
        assert_near!(r, 20.0 + 3.0 / (PI / n as f64).cos(), 1e-9);
    }
}
