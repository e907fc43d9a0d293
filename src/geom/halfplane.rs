//! Half-planes {x : n·x ≤ c} and the boundary of their intersection.
//!
//! A `HalfPlane` keeps its outward unit normal n and its offset c (the boundary line's distance
//! from the origin along n); `slack(x)` is how far x lies inside (negative outside). One routine
//! finds which half-planes bound an intersection, by the sorted-angle deque method, and serves
//! two shapes of it:
//! - `intersect`: a bounded intersection, given in any order; its boundary is a convex,
//!   counter-clockwise polygon, each corner labelled with the half-plane of the edge leaving it;
//! - `chain`: half-planes given by strictly increasing normal angle over less than a half turn,
//!   whose intersection is unbounded; its boundary is an open chain from the first to the last.
//!
//! Also the erosion of a convex polygon (`erode_convex`): the intersection of its edges'
//! half-planes, each moved inwards. Takes and gives millimetres; no I/O.

use super::eps;
use super::point::{Point2, Vec2, cross};
use std::collections::VecDeque;

/// The half-plane {x : normal·x ≤ offset}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfPlane {
    /// Outward unit normal.
    pub normal: Vec2,
    /// normal·x on the boundary line (mm): its distance from the origin along `normal`.
    pub offset: f64,
}

impl HalfPlane {
    /// The half-plane of outward unit normal `normal` whose boundary passes through `at`.
    pub fn through(at: Point2, normal: Vec2) -> HalfPlane {
        HalfPlane {
            normal,
            offset: normal.dot(&at.coords),
        }
    }

    /// The half-plane of outward normal at polar angle `angle` (radians) and `offset` (mm).
    pub fn at_angle(angle: f64, offset: f64) -> HalfPlane {
        let (s, c) = angle.sin_cos();
        HalfPlane {
            normal: Vec2::new(c, s),
            offset,
        }
    }

    /// The half-plane on the left of the directed edge `a` → `b` (the inside of a
    /// counter-clockwise polygon); `None` for an edge of no length (`eps::ZERO_LENGTH`).
    pub fn left_of(a: Point2, b: Point2) -> Option<HalfPlane> {
        let t = b - a;
        let length = t.norm();
        (length >= eps::ZERO_LENGTH).then(|| HalfPlane::through(a, Vec2::new(t.y, -t.x) / length))
    }

    /// How far `x` lies inside (mm; negative outside).
    pub fn slack(&self, x: Point2) -> f64 {
        self.offset - self.normal.dot(&x.coords)
    }

    /// The half-plane with its boundary moved outwards by `by` (mm; < 0 inwards).
    pub fn moved(&self, by: f64) -> HalfPlane {
        HalfPlane {
            normal: self.normal,
            offset: self.offset + by,
        }
    }

    /// Where the two boundary lines meet; `None` when they are parallel (`eps::PARALLEL`).
    pub fn meet(&self, other: &HalfPlane) -> Option<Point2> {
        let (a, b) = (self, other);
        let det = cross(a.normal, b.normal);
        if det.abs() < eps::PARALLEL {
            return None;
        }
        // Solve a.n·x = a.c, b.n·x = b.c (Cramer).
        let x = (a.offset * b.normal.y - b.offset * a.normal.y) / det;
        let y = (a.normal.x * b.offset - b.normal.x * a.offset) / det;
        Some(Point2::new(x, y))
    }

    /// Polar angle of the normal, in (−π, π].
    fn angle(&self) -> f64 {
        self.normal.y.atan2(self.normal.x)
    }
}

/// A corner of a bounded intersection and the half-plane (an index into the input) on whose
/// line its outgoing edge lies.
pub type Labelled = (Point2, usize);

/// The boundary of the bounded intersection of `planes`: its corners counter-clockwise, each
/// with the half-plane of its outgoing edge. Of half-planes with one normal only the strictest
/// bounds anything. The intersection must be bounded (no half turn free of normals); `None`
/// when it is empty or degenerate.
pub fn intersect(planes: &[HalfPlane]) -> Option<Vec<Labelled>> {
    let angle = |k: usize| planes[k].angle();
    let mut order: Vec<usize> = (0..planes.len()).collect();
    order.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)).then(a.cmp(&b)));
    let mut sorted: Vec<usize> = Vec::with_capacity(order.len());
    for k in order {
        match sorted.last() {
            Some(&last) if angle(k) - angle(last) < eps::PARALLEL => {
                if planes[k].offset < planes[last].offset {
                    *sorted.last_mut().expect("invariant: not empty") = k;
                }
            }
            _ => sorted.push(k),
        }
    }
    let dq = bounding(planes, &sorted, 0.0, true);
    if dq.len() < 3 {
        return None;
    }
    let n = dq.len();
    (0..n)
        .map(|j| {
            let next = dq[(j + 1) % n];
            planes[dq[j]].meet(&planes[next]).map(|p| (p, next))
        })
        .collect()
}

/// The boundary of an unbounded intersection: the half-planes that bound it, in order, and
/// the vertices between them (`vertices[i]` joins `planes[i]` and `planes[i + 1]`).
#[derive(Clone, Debug, PartialEq)]
pub struct Boundary {
    /// Indices into the input, in its order; the first and the last always bound.
    pub planes: Vec<usize>,
    /// The vertices between consecutive bounding half-planes.
    pub vertices: Vec<Point2>,
}

/// The boundary of ⋂ `planes`, given by strictly increasing normal angle over less than a half
/// turn. A half-plane is dropped when the corner of the one before it and itself is cut off by
/// the next one or lies within `tolerance` (mm) inside it, which also merges half-planes whose
/// lines pass through one point into one vertex.
pub fn chain(planes: &[HalfPlane], tolerance: f64) -> Boundary {
    let order: Vec<usize> = (0..planes.len()).collect();
    let kept: Vec<usize> = bounding(planes, &order, tolerance, false).into();
    let vertices = kept
        .windows(2)
        .filter_map(|w| planes[w[0]].meet(&planes[w[1]]))
        .collect();
    Boundary {
        planes: kept,
        vertices,
    }
}

/// The one intersection routine: the half-planes `order` (indices into `planes`, by
/// increasing normal angle) that bound their intersection, in order. A bounding half-plane's
/// corner with the one before it lies at least `tolerance` (mm) inside every later one;
/// a `closed` boundary also wraps round (its last and first corners are checked against the
/// other end), an open one is a chain whose first half-plane always bounds.
fn bounding(
    planes: &[HalfPlane],
    order: &[usize],
    tolerance: f64,
    closed: bool,
) -> VecDeque<usize> {
    let cut = |a: usize, b: usize, k: usize| {
        planes[a]
            .meet(&planes[b])
            .is_none_or(|p| planes[k].slack(p) < tolerance)
    };
    let mut dq: VecDeque<usize> = VecDeque::with_capacity(order.len());
    for &k in order {
        while dq.len() >= 2 && cut(dq[dq.len() - 2], dq[dq.len() - 1], k) {
            dq.pop_back();
        }
        while closed && dq.len() >= 2 && cut(dq[0], dq[1], k) {
            dq.pop_front();
        }
        dq.push_back(k);
    }
    if closed {
        loop {
            let n = dq.len();
            if n >= 3 && cut(dq[n - 2], dq[n - 1], dq[0]) {
                dq.pop_back();
            } else if n >= 3 && cut(dq[0], dq[1], dq[n - 1]) {
                dq.pop_front();
            } else {
                break;
            }
        }
    }
    dq
}

/// The half-planes of the edges of the closed polygon `vertices` (counter-clockwise: the inside
/// is on the left), edges of no length left out, each with the index of its edge.
pub fn edge_planes(vertices: &[Point2]) -> Vec<(usize, HalfPlane)> {
    let n = vertices.len();
    (0..n)
        .filter_map(|i| HalfPlane::left_of(vertices[i], vertices[(i + 1) % n]).map(|h| (i, h)))
        .collect()
}

/// The convex, counter-clockwise polygon `vertices` eroded by `distance` (mm): the
/// intersection of its edges' half-planes moved inwards. `None` when nothing is left.
pub fn erode_convex(vertices: &[Point2], distance: f64) -> Option<Vec<Point2>> {
    let moved: Vec<HalfPlane> = edge_planes(vertices)
        .into_iter()
        .map(|(_, h)| h.moved(-distance))
        .collect();
    Some(intersect(&moved)?.into_iter().map(|(p, _)| p).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::signed_area;
    use crate::geom::tests::assert_near;
    use std::f64::consts::{PI, TAU};

    fn points(corners: &[Labelled]) -> Vec<Point2> {
        corners.iter().map(|&(p, _)| p).collect()
    }

    /// Four half-planes |x| ≤ 3, |y| ≤ 2 give the 6 × 4 rectangle, corners labelled by the
    /// half-plane of their outgoing edge; a fifth, looser one bounds nothing.
    #[test]
    fn a_rectangle_from_four_half_planes() {
        let planes = [
            HalfPlane::at_angle(0.0, 3.0),
            HalfPlane::at_angle(PI / 2.0, 2.0),
            HalfPlane::at_angle(PI, 3.0),
            HalfPlane::at_angle(-PI / 2.0, 2.0),
            HalfPlane::at_angle(PI / 4.0, 10.0),
        ];
        let corners = intersect(&planes).expect("bounded");
        assert_eq!(corners.len(), 4);
        assert_near!(signed_area(&points(&corners)), 24.0, 1e-12);
        for &(p, k) in &corners {
            assert_near!(p.x.abs(), 3.0, 1e-12);
            assert_near!(p.y.abs(), 2.0, 1e-12);
            // The corner lies on its outgoing edge's line.
            assert_near!(planes[k].slack(p), 0.0, 1e-12);
        }
        // An empty intersection gives nothing.
        let mut empty = planes.to_vec();
        empty.push(HalfPlane::at_angle(0.0, -4.0));
        assert_eq!(intersect(&empty), None);
    }

    /// n half-planes at distance r with normals k·2π/n: the regular n-gon of inradius r, whose
    /// corners lie at r / cos(π/n) and whose area is n·r²·tan(π/n).
    #[test]
    fn a_regular_polygon_has_its_inradius() {
        let (n, r) = (7, 2.5);
        let planes: Vec<HalfPlane> = (0..n)
            .map(|k| HalfPlane::at_angle(TAU * k as f64 / n as f64 + 0.3, r))
            .collect();
        let corners = intersect(&planes).expect("bounded");
        assert_eq!(corners.len(), n);
        for &(p, _) in &corners {
            assert_near!(p.coords.norm(), r / (PI / n as f64).cos(), 1e-12);
        }
        let area = n as f64 * r * r * (PI / n as f64).tan();
        assert_near!(signed_area(&points(&corners)), area, 1e-12);
    }

    /// Eroding the 10 × 10 square by 2 leaves the 6 × 6 one; by 5 or more, nothing.
    #[test]
    fn erosion_of_a_square() {
        let square =
            [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)].map(|(x, y)| Point2::new(x, y));
        let inner = erode_convex(&square, 2.0).expect("something is left");
        assert_eq!(inner.len(), 4);
        assert_near!(signed_area(&inner), 36.0, 1e-12);
        let on_grid = |v: f64| (v - 2.0).abs() < 1e-12 || (v - 8.0).abs() < 1e-12;
        assert!(
            inner.iter().all(|p| on_grid(p.x) && on_grid(p.y)),
            "{inner:?}"
        );
        assert_eq!(erode_convex(&square, 5.5), None);
        let planes = edge_planes(&square);
        assert_eq!(planes.len(), 4);
        assert_near!(planes[0].1.slack(Point2::new(5.0, 5.0)), 5.0, 1e-15);
    }

    /// Tangents of a circle bound a circumscribed chain: every half-plane stays, every vertex
    /// is at distance r / cos(δ/2).
    #[test]
    fn chain_of_circle_tangents() {
        let planes: Vec<HalfPlane> = (0..10)
            .map(|j| HalfPlane::at_angle(0.1 * j as f64, 5.0))
            .collect();
        let c = chain(&planes, 1e-12);
        assert_eq!(c.planes, (0..10).collect::<Vec<_>>());
        for v in &c.vertices {
            assert_near!(v.coords.norm(), 5.0 / 0.05f64.cos(), 1e-12);
        }
    }

    /// A half-plane whose line passes outside the corner of its neighbours is dropped; lines
    /// through one point collapse to one vertex.
    #[test]
    fn chain_drops_what_does_not_bound() {
        let b = Point2::new(0.0, 10.0);
        let through_b = |a: f64| HalfPlane::through(b, Vec2::new(a.cos(), a.sin()));
        let planes = [
            through_b(PI / 2.0),
            through_b(PI / 2.0 + 0.1),
            through_b(PI / 2.0 + 0.2),
            HalfPlane::at_angle(PI / 2.0 + 0.3, 50.0),
            through_b(PI / 2.0 + 0.4),
        ];
        let c = chain(&planes, 1e-9);
        assert_eq!(c.planes, [0, 4]);
        assert_near!(c.vertices[0].x, 0.0, 1e-12);
        assert_near!(c.vertices[0].y, 10.0, 1e-12);
    }
}
