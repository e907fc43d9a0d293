//! Triangles of a region of the plane bounded by closed loops: a constrained Delaunay
//! triangulation (`spade`) of the loops' points with every loop edge as a constraint, kept where
//! it lies inside (an odd number of loop edges crossed from outside).
//!
//! Takes the points (mm, in the face's own 2-D coordinates) and the loops as index lists; gives
//! counter-clockwise triangles as index triples. No point is added, so the triangles' corners
//! are the loops' points, shared with the neighbouring faces. A sliver the triangulation keeps
//! (an ear of nearly collinear loop points, flat beyond an f32's reach) is flipped away.

use crate::geom::eps::SLIVER;
use spade::handles::FixedFaceHandle;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};
use std::collections::{HashMap, HashSet};

/// Counter-clockwise triangles filling the region inside `loops` (indices into `points`).
pub fn triangles(points: &[[f64; 2]], loops: &[Vec<usize>]) -> Result<Vec<[usize; 3]>, String> {
    triangles_stretched(points, 1.0, loops)
}

/// `triangles`, the triangulation made with x stretched by `stretch` (the points stay the
/// face's own for the sliver flips): a large stretch makes the triangulation join points of
/// nearly the same x.
pub fn triangles_stretched(
    points: &[[f64; 2]],
    stretch: f64,
    loops: &[Vec<usize>],
) -> Result<Vec<[usize; 3]>, String> {
    let vertices: Vec<Point2<f64>> = points
        .iter()
        .map(|p| Point2::new(stretch * p[0], p[1]))
        .collect();
    let edges: Vec<[usize; 2]> = loops
        .iter()
        .flat_map(|l| (0..l.len()).map(move |k| [l[k], l[(k + 1) % l.len()]]))
        .collect();
    let mut crossing = 0usize;
    let cdt =
        ConstrainedDelaunayTriangulation::<Point2<f64>>::try_bulk_load_cdt(vertices, edges, |_| {
            crossing += 1
        })
        .map_err(|e| format!("a face's points cannot be triangulated ({e:?})"))?;
    if cdt.num_vertices() != points.len() {
        return Err(format!(
            "a face's loops pass {} times through a point they already passed",
            points.len() - cdt.num_vertices()
        ));
    }
    if crossing > 0 {
        return Err(format!(
            "a face's loops cross each other ({crossing} times)"
        ));
    }
    let inside = inside_faces(&cdt);
    let mut tris: Vec<[usize; 3]> = cdt
        .inner_faces()
        .filter(|f| inside[f.fix().index()])
        .map(|f| {
            let [a, b, c] = f.vertices().map(|v| v.fix().index());
            if orient(points[a], points[b], points[c]) > 0.0 {
                [a, b, c]
            } else {
                [a, c, b]
            }
        })
        .collect();
    let walls: HashSet<(usize, usize)> = edges_of(loops).collect();
    unsliver(points, &mut tris, &walls);
    Ok(tris)
}

/// The loops' edges, each as (smaller, larger) index.
fn edges_of(loops: &[Vec<usize>]) -> impl Iterator<Item = (usize, usize)> + '_ {
    loops.iter().flat_map(|l| {
        (0..l.len()).map(move |k| {
            let (a, b) = (l[k], l[(k + 1) % l.len()]);
            (a.min(b), a.max(b))
        })
    })
}

/// A triangle's height over its longest side, and that side as (corner, next corner).
fn height(points: &[[f64; 2]], t: &[usize; 3]) -> (f64, usize) {
    let side = |k: usize| {
        let (a, b) = (points[t[k]], points[t[(k + 1) % 3]]);
        (b[0] - a[0]).hypot(b[1] - a[1])
    };
    let k = (0..3)
        .max_by(|&i, &j| side(i).total_cmp(&side(j)))
        .expect("three sides");
    let area2 = orient(points[t[0]], points[t[1]], points[t[2]]);
    (area2 / side(k), k)
}

/// Flips the longest side of every sliver (a Delaunay ear of nearly collinear points of a loop)
/// into the diagonal to the triangle beyond it, where that side is not a loop edge and both new
/// triangles stand higher; repeated until none is left that can be flipped.
fn unsliver(points: &[[f64; 2]], tris: &mut [[usize; 3]], walls: &HashSet<(usize, usize)>) {
    for _ in 0..MAX_FLIP_PASSES {
        let mut by_edge: HashMap<(usize, usize), usize> = HashMap::new();
        for (i, t) in tris.iter().enumerate() {
            for k in 0..3 {
                by_edge.insert((t[k], t[(k + 1) % 3]), i);
            }
        }
        let mut touched = vec![false; tris.len()];
        let mut flipped = false;
        for i in 0..tris.len() {
            let (h, k) = height(points, &tris[i]);
            if h >= SLIVER || touched[i] {
                continue;
            }
            let t = tris[i];
            let (p, q, r) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            if walls.contains(&(p.min(q), p.max(q))) {
                continue;
            }
            let Some(&j) = by_edge.get(&(q, p)) else {
                continue;
            };
            if touched[j] {
                continue;
            }
            let u = tris[j];
            let s = u[(u.iter().position(|&v| v == p).expect("shares p") + 1) % 3];
            let (a, b) = ([p, s, r], [s, q, r]);
            let ok = |n: &[usize; 3]| {
                orient(points[n[0]], points[n[1]], points[n[2]]) > 0.0 && height(points, n).0 > h
            };
            if ok(&a) && ok(&b) {
                tris[i] = a;
                tris[j] = b;
                touched[i] = true;
                touched[j] = true;
                flipped = true;
            }
        }
        if !flipped {
            return;
        }
    }
}

/// Most passes of `unsliver` (each flips every sliver it can at once).
const MAX_FLIP_PASSES: usize = 64;

/// Twice the signed area of (a, b, c).
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Per face of `cdt` (by index), whether it lies inside the loops: a walk out from the outer
/// face that flips at every constraint edge it crosses.
fn inside_faces(cdt: &ConstrainedDelaunayTriangulation<Point2<f64>>) -> Vec<bool> {
    let count = cdt.num_all_faces();
    let mut neighbours: Vec<Vec<(usize, bool)>> = vec![Vec::new(); count];
    for edge in cdt.undirected_edges() {
        let d = edge.as_directed();
        let (f, g) = (d.face().fix().index(), d.rev().face().fix().index());
        let wall = cdt.is_constraint_edge(edge.fix());
        neighbours[f].push((g, wall));
        neighbours[g].push((f, wall));
    }
    let outer: FixedFaceHandle<_> = cdt.outer_face().fix();
    let mut inside = vec![false; count];
    let mut seen = vec![false; count];
    seen[outer.index()] = true;
    let mut queue = std::collections::VecDeque::from([outer.index()]);
    while let Some(f) = queue.pop_front() {
        for &(g, wall) in &neighbours[f] {
            if !seen[g] {
                seen[g] = true;
                inside[g] = inside[f] != wall;
                queue.push_back(g);
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(points: &[[f64; 2]], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| 0.5 * orient(points[t[0]], points[t[1]], points[t[2]]))
            .sum()
    }

    #[test]
    fn a_square_ring_is_its_area_and_nothing_in_the_hole() {
        // Outer square 4 × 4, hole 2 × 2 (clockwise): area 12.
        let points = [
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [3.0, 3.0],
            [3.0, 1.0],
        ];
        let loops = vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]];
        let tris = triangles(&points, &loops).expect("triangles");
        assert!((area(&points, &tris) - 12.0).abs() < 1e-12);
        assert!(
            tris.iter()
                .all(|t| orient(points[t[0]], points[t[1]], points[t[2]]) > 0.0)
        );
        assert_eq!(tris.len(), 8, "two per side of the ring");
    }

    #[test]
    fn a_concave_outline_is_filled_only_inside() {
        // An L of area 3 (three unit squares).
        let points = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let tris = triangles(&points, &[vec![0, 1, 2, 3, 4, 5]]).expect("triangles");
        assert!((area(&points, &tris) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn crossing_loops_are_refused() {
        let points = [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0], [2.0, 2.0]];
        let err = triangles(&points, &[vec![0, 1, 2, 3]]).expect_err("a bow tie");
        assert!(err.contains("cross"), "{err}");
    }
}
