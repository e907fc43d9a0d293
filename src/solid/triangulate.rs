//! Triangulating plane regions: simple polygons (ear clipping) and annuli between two nested
//! polygons (a zip by polar angle, falling back to ear clipping through a bridge; or, for two
//! convex polygons, a zip by edge direction whose triangles lifted to two heights are the side
//! of the convex hull).
//!
//! Takes counter-clockwise polygons (mm); gives counter-clockwise triangles as index triples.
//! Every triangulation returned has only strictly positive triangles, which together with its
//! boundary being the input polygons means the triangles tile the region without overlap.

use crate::geom::eps;
use crate::geom::{Point2, angle_of, cross, signed_angle, wrap_pi};

/// Twice the signed area of triangle (a, b, c).
fn orient(a: Point2, b: Point2, c: Point2) -> f64 {
    cross(b - a, c - a)
}

/// Whether (a, b, c) turns counter-clockwise by more than rounding: collinear points that
/// rounding makes look convex would give slivers that collapse in an f32 STL.
fn strictly_ccw(a: Point2, b: Point2, c: Point2) -> bool {
    orient(a, b, c) > eps::SLIVER_TURN * (b - a).norm() * (c - b).norm()
}

/// Triangles of the strip between two chains running left to right (increasing x) from a common
/// left side to a common right side: `bottom` below `top`. Indices 0..p are `bottom`, p..p+q
/// are `top`. Every triangle uses both chains (no slivers along a chain); falls back to ear
/// clipping when the zip is not valid.
pub fn strip(bottom: &[Point2], top: &[Point2]) -> Option<Vec<[usize; 3]>> {
    let (p, q) = (bottom.len(), top.len());
    if p < 1 || q < 1 || p + q < 3 {
        return None;
    }
    let mut triangles = Vec::with_capacity(p + q);
    let (mut i, mut j) = (0, 0);
    while i + 1 < p || j + 1 < q {
        let advance_bottom = j + 1 == q || (i + 1 < p && bottom[i + 1].x <= top[j + 1].x);
        if advance_bottom {
            triangles.push([i, i + 1, p + j]);
            i += 1;
        } else {
            triangles.push([i, p + j + 1, p + j]);
            j += 1;
        }
    }
    let at = |k: usize| if k < p { bottom[k] } else { top[k - p] };
    if triangles
        .iter()
        .all(|t| strictly_ccw(at(t[0]), at(t[1]), at(t[2])))
    {
        return Some(triangles);
    }
    // Counter-clockwise ring: bottom left to right, top right to left.
    let ring: Vec<usize> = (0..p).chain((p..p + q).rev()).collect();
    let points: Vec<Point2> = ring.iter().map(|&k| at(k)).collect();
    let local = ear_clip(&points)?;
    Some(local.iter().map(|t| t.map(|k| ring[k])).collect())
}

/// Triangles of the region between `outer` and `inner` (both counter-clockwise, `inner`
/// strictly inside `outer`). Indices 0..n are `outer`, n..n+m are `inner`.
pub fn annulus(outer: &[Point2], inner: &[Point2]) -> Option<Vec<[usize; 3]>> {
    zip_by_angle(outer, inner).or_else(|| bridged(outer, inner))
}

/// Triangles between two convex polygons, `inner` strictly inside `outer`, zipped by edge
/// direction: an edge of one polygon is joined to the vertex of the other that is extreme in
/// the edge's outward normal direction. Lifting the polygons to two heights makes these
/// triangles the side of the convex hull of both (the two contours joined by corresponding
/// points along the outward normal). Indices 0..n are `outer`, n..n+m are `inner`. `None`
/// unless both polygons are convex (up to `eps::STRAIGHT_TURN`) and wind once.
pub fn hull_zip(outer: &[Point2], inner: &[Point2]) -> Option<Vec<[usize; 3]>> {
    let (n, m) = (outer.len(), inner.len());
    if n < 3 || m < 3 {
        return None;
    }
    let edge = |p: &[Point2], k: usize| p[(k + 1) % p.len()] - p[k];
    let a0 = angle_of(edge(outer, 0));
    let after = |k: usize| (angle_of(edge(inner, k)) - a0).rem_euclid(std::f64::consts::TAU);
    let j0 = (0..m).min_by(|&i, &j| after(i).total_cmp(&after(j)))?;
    let rotated: Vec<Point2> = (0..m).map(|k| inner[(j0 + k) % m]).collect();
    let a = edge_directions(outer, a0)?;
    let b = edge_directions(&rotated, a0 + after(j0))?;
    merge_by_key(outer, inner, j0, &a, &b, 0)
}

/// Cumulative directions of a polygon's edges, edge 0 at `first` (an angle close to its own);
/// n + 1 values, the last one turn after the first. `None` unless no step turns clockwise by
/// more than `eps::STRAIGHT_TURN` and the polygon winds once.
fn edge_directions(points: &[Point2], first: f64) -> Option<Vec<f64>> {
    let n = points.len();
    let edge = |k: usize| points[(k + 1) % n] - points[k % n];
    let mut dirs = Vec::with_capacity(n + 1);
    dirs.push(first);
    for k in 1..=n {
        let step = signed_angle(edge(k - 1), edge(k));
        if step.is_nan() || step < -eps::STRAIGHT_TURN {
            return None;
        }
        dirs.push(dirs[k - 1] + step.max(0.0));
    }
    ((dirs[n] - first - std::f64::consts::TAU).abs() < eps::WINDING).then_some(dirs)
}

/// Cumulative polar angles of a polygon about O, starting at `first` (an angle close to the
/// first vertex's). `None` unless every step turns strictly counter-clockwise and the whole
/// polygon winds once.
fn unwrapped_angles(points: &[Point2], first: f64) -> Option<Vec<f64>> {
    let n = points.len();
    let mut angles = Vec::with_capacity(n + 1);
    angles.push(first);
    for i in 0..n {
        let (a, b) = (points[i].coords, points[(i + 1) % n].coords);
        let step = signed_angle(a, b);
        if step <= 0.0 || step.is_nan() {
            return None;
        }
        angles.push(angles[i] + step);
    }
    ((angles[n] - first - std::f64::consts::TAU).abs() < eps::WINDING).then_some(angles)
}

/// Zips the two polygons by polar angle about O: the next triangle always uses the vertex that
/// comes first in angle. Works when both are star-shaped about O with vertices in angle order.
fn zip_by_angle(outer: &[Point2], inner: &[Point2]) -> Option<Vec<[usize; 3]>> {
    let (n, m) = (outer.len(), inner.len());
    if n < 3 || m < 3 {
        return None;
    }
    let a0 = angle_of(outer[0].coords);
    let wrapped = |p: Point2| wrap_pi(angle_of(p.coords) - a0);
    let j0 = (0..m).min_by(|&i, &j| wrapped(inner[i]).abs().total_cmp(&wrapped(inner[j]).abs()))?;
    let rotated: Vec<Point2> = (0..m).map(|k| inner[(j0 + k) % m]).collect();
    let a = unwrapped_angles(outer, a0)?;
    let b = unwrapped_angles(&rotated, a0 + wrapped(inner[j0]))?;
    merge_by_key(outer, inner, j0, &a, &b, 1)
}

/// Triangles between `outer` and `inner` (its vertex `j0` first) merged by a key per vertex:
/// outer vertex i has key `a[i + lead]`, inner vertex j (counted from `j0`) `b[j + lead]`, and
/// each triangle advances the polygon whose key comes first (the outer one on a tie). Indices
/// 0..n are `outer`, n..n+m are `inner`. `None` unless every triangle turns strictly
/// counter-clockwise.
fn merge_by_key(
    outer: &[Point2],
    inner: &[Point2],
    j0: usize,
    a: &[f64],
    b: &[f64],
    lead: usize,
) -> Option<Vec<[usize; 3]>> {
    let (n, m) = (outer.len(), inner.len());
    let inner_index = |k: usize| n + (j0 + k) % m;
    let mut triangles = Vec::with_capacity(n + m);
    let (mut i, mut j) = (0, 0);
    while i < n || j < m {
        if j == m || (i < n && a[i + lead] <= b[j + lead]) {
            triangles.push([i, (i + 1) % n, inner_index(j)]);
            i += 1;
        } else {
            triangles.push([i % n, inner_index(j + 1), inner_index(j)]);
            j += 1;
        }
    }
    let at = |k: usize| if k < n { outer[k] } else { inner[k - n] };
    triangles
        .iter()
        .all(|t| strictly_ccw(at(t[0]), at(t[1]), at(t[2])))
        .then_some(triangles)
}

/// Ear clipping of the annulus made simple by a bridge from the inner polygon's rightmost
/// vertex to a vertex of the outer one it sees.
fn bridged(outer: &[Point2], inner: &[Point2]) -> Option<Vec<[usize; 3]>> {
    let n = outer.len();
    let m = (0..inner.len()).max_by(|&i, &j| inner[i].x.total_cmp(&inner[j].x))?;
    let p = visible_outer_vertex(outer, inner[m])?;
    // outer[0..=p], inner clockwise from m back to m, outer[p..].
    let mut order: Vec<usize> = (0..=p).collect();
    let k = inner.len();
    order.extend((0..=k).map(|s| n + (m + k - s % k) % k));
    order.extend(p..n);
    let points: Vec<Point2> = order
        .iter()
        .map(|&i| if i < n { outer[i] } else { inner[i - n] })
        .collect();
    let local = ear_clip(&points)?;
    Some(local.iter().map(|t| t.map(|i| order[i])).collect())
}

/// A vertex of `outer` that the segment from `from` (inside) reaches without crossing `outer`
/// (the bridge of Eberly's method: cast a ray towards +x, take the hit edge's right end, or the
/// reflex vertex inside the triangle closest in angle to the ray).
fn visible_outer_vertex(outer: &[Point2], from: Point2) -> Option<usize> {
    let n = outer.len();
    let mut best: Option<(f64, usize)> = None;
    for i in 0..n {
        let (a, b) = (outer[i], outer[(i + 1) % n]);
        if (a.y > from.y) == (b.y > from.y) {
            continue;
        }
        let x = a.x + (from.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if x >= from.x && best.is_none_or(|(bx, _)| x < bx) {
            let end = if a.x > b.x { i } else { (i + 1) % n };
            best = Some((x, end));
        }
    }
    let (x, candidate) = best?;
    let hit = Point2::new(x, from.y);
    let tri = [from, hit, outer[candidate]];
    let inside = |q: Point2| {
        let s = orient(tri[0], tri[1], q).signum();
        s == orient(tri[1], tri[2], q).signum() && s == orient(tri[2], tri[0], q).signum()
    };
    let mut chosen = candidate;
    let mut best_angle = f64::INFINITY;
    for i in 0..n {
        let q = outer[i];
        let reflex = orient(outer[(i + n - 1) % n], q, outer[(i + 1) % n]) <= 0.0;
        if i != candidate && reflex && inside(q) {
            let v = q - from;
            let angle = angle_of(v).abs();
            if angle < best_angle {
                best_angle = angle;
                chosen = i;
            }
        }
    }
    Some(chosen)
}

/// Ear clipping of a simple counter-clockwise polygon (repeated positions allowed, as a bridge
/// makes them). `None` when no ear can be found (the polygon is not simple).
pub fn ear_clip(points: &[Point2]) -> Option<Vec<[usize; 3]>> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut triangles = Vec::with_capacity(n - 2);
    let mut remaining = n;
    let mut i = 0;
    let mut misses = 0;
    while remaining > 3 {
        let (a, c) = (prev[i], next[i]);
        if is_ear(points, &next, a, i, c) {
            triangles.push([a, i, c]);
            next[a] = c;
            prev[c] = a;
            remaining -= 1;
            misses = 0;
            i = c;
        } else {
            misses += 1;
            if misses > remaining {
                return None;
            }
            i = next[i];
        }
    }
    let (a, c) = (prev[i], next[i]);
    if !strictly_ccw(points[a], points[i], points[c]) {
        return None;
    }
    triangles.push([a, i, c]);
    Some(triangles)
}

fn is_ear(points: &[Point2], next: &[usize], a: usize, b: usize, c: usize) -> bool {
    let (pa, pb, pc) = (points[a], points[b], points[c]);
    if !strictly_ccw(pa, pb, pc) {
        return false;
    }
    let mut k = next[c];
    while k != a {
        let q = points[k];
        let same = q == pa || q == pb || q == pc;
        if !same && orient(pa, pb, q) >= 0.0 && orient(pb, pc, q) >= 0.0 && orient(pc, pa, q) >= 0.0
        {
            return false;
        }
        k = next[k];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::geom::{Vec2, signed_area};

    fn circle(r: f64, n: usize, phase: f64) -> Vec<Point2> {
        (0..n)
            .map(|k| {
                let a = phase + k as f64 * std::f64::consts::TAU / n as f64;
                Point2::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    fn area_of(tris: &[[usize; 3]], at: impl Fn(usize) -> Point2) -> f64 {
        tris.iter()
            .map(|t| 0.5 * orient(at(t[0]), at(t[1]), at(t[2])))
            .sum()
    }

    #[test]
    fn zipped_annulus_covers_the_area() {
        let outer = circle(10.0, 37, 0.1);
        let inner = circle(3.0, 11, 2.0);
        let tris = zip_by_angle(&outer, &inner).expect("zip");
        assert_eq!(tris.len(), 48);
        let at = |k: usize| if k < 37 { outer[k] } else { inner[k - 37] };
        assert_near!(
            area_of(&tris, at),
            signed_area(&outer) - signed_area(&inner),
            1e-9
        );
    }

    #[test]
    fn bridge_handles_a_non_star_annulus() {
        // An outer "C" shape around an inner square: not star-shaped about O.
        let outer: Vec<Point2> = [
            (-10.0, -10.0),
            (10.0, -10.0),
            (10.0, -2.0),
            (-5.0, -2.0),
            (-5.0, 2.0),
            (10.0, 2.0),
            (10.0, 10.0),
            (-10.0, 10.0),
        ]
        .iter()
        .map(|&(x, y)| Point2::new(x, y))
        .collect();
        let inner: Vec<Point2> = [(-8.0, -1.0), (-6.0, -1.0), (-6.0, 1.0), (-8.0, 1.0)]
            .iter()
            .map(|&(x, y)| Point2::new(x, y))
            .collect();
        assert!(zip_by_angle(&outer, &inner).is_none());
        let tris = annulus(&outer, &inner).expect("bridged");
        let at = |k: usize| if k < 8 { outer[k] } else { inner[k - 8] };
        assert!(
            tris.iter()
                .all(|t| orient(at(t[0]), at(t[1]), at(t[2])) > 0.0)
        );
        assert_near!(
            area_of(&tris, at),
            signed_area(&outer) - signed_area(&inner),
            1e-9
        );
    }

    #[test]
    fn hull_zip_joins_each_edge_to_the_extreme_vertex() {
        // A square around a triangle: every square edge meets the triangle vertex farthest
        // along its outward normal, every triangle edge the square corner farthest along its.
        let outer: Vec<Point2> = [(-10.0, -10.0), (10.0, -10.0), (10.0, 10.0), (-10.0, 10.0)]
            .iter()
            .map(|&(x, y)| Point2::new(x, y))
            .collect();
        let inner = circle(2.0, 3, 0.3);
        let tris = hull_zip(&outer, &inner).expect("zip");
        assert_eq!(tris.len(), 7);
        let at = |k: usize| if k < 4 { outer[k] } else { inner[k - 4] };
        assert_near!(
            area_of(&tris, at),
            signed_area(&outer) - signed_area(&inner),
            1e-9
        );
        for t in &tris {
            let (two, one): (Vec<usize>, Vec<usize>) = if t.iter().filter(|&&k| k < 4).count() == 2
            {
                t.iter().partition(|&&k| k < 4)
            } else {
                t.iter().partition(|&&k| k >= 4)
            };
            // The two on one polygon, in its (counter-clockwise) order.
            let (base, len) = if two[0] < 4 { (0, 4) } else { (4, 3) };
            let (first, second) = if (two[0] - base + 1) % len == two[1] - base {
                (two[0], two[1])
            } else {
                (two[1], two[0])
            };
            let (p, q) = (at(first), at(second));
            let normal = Vec2::new(q.y - p.y, p.x - q.x);
            let others: Vec<Point2> = if one[0] < 4 {
                outer.clone()
            } else {
                inner.clone()
            };
            let best = others
                .iter()
                .map(|o| o.coords.dot(&normal))
                .fold(f64::MIN, f64::max);
            assert_near!(at(one[0]).coords.dot(&normal), best, 1e-9);
        }
        // A reflex vertex is refused.
        let mut dented = outer.clone();
        dented.insert(1, Point2::new(0.0, -5.0));
        assert!(hull_zip(&dented, &inner).is_none());
    }

    #[test]
    fn ear_clipping_a_comb() {
        let pts: Vec<Point2> = [
            (0.0, 0.0),
            (5.0, 0.0),
            (5.0, 3.0),
            (4.0, 1.0),
            (3.0, 3.0),
            (2.0, 1.0),
            (1.0, 3.0),
            (0.0, 1.0),
        ]
        .iter()
        .map(|&(x, y)| Point2::new(x, y))
        .collect();
        let tris = ear_clip(&pts).expect("ears");
        assert_eq!(tris.len(), pts.len() - 2);
        assert_near!(area_of(&tris, |k| pts[k]), signed_area(&pts), 1e-12);
    }

    #[test]
    fn strip_between_chains_uses_both_chains() {
        let bottom: Vec<Point2> = [(0.0, 0.0), (0.4, 0.1), (1.0, 0.0)]
            .iter()
            .map(|&(x, y)| Point2::new(x, y))
            .collect();
        // Three collinear points on top: ear clipping could make a sliver of them.
        let top: Vec<Point2> = [(0.0, 2.0), (0.3, 2.0), (0.6, 2.0), (1.0, 2.0)]
            .iter()
            .map(|&(x, y)| Point2::new(x, y))
            .collect();
        let tris = strip(&bottom, &top).expect("strip");
        assert_eq!(tris.len(), 5);
        for t in &tris {
            assert!(t.iter().any(|&k| k < 3) && t.iter().any(|&k| k >= 3));
        }
        let at = |k: usize| if k < 3 { bottom[k] } else { top[k - 3] };
        let ring: Vec<Point2> = bottom.iter().chain(top.iter().rev()).copied().collect();
        assert_near!(area_of(&tris, at), signed_area(&ring), 1e-12);
    }
}
