//! The planar-faced boundary of a closed mesh: its triangles merged into polygon faces.
//!
//! Takes a `crate::solid::Mesh` (closed, outward counter-clockwise triangles, each edge shared by two
//! triangles); gives a `Brep`: the mesh's vertices and its faces, each the largest connected
//! set of coplanar triangles (adjacent across an edge, all corners within `eps::COPLANAR` of
//! the first triangle's plane), bounded by one or more closed loops of vertex ids. The first
//! loop is the outer one (largest area), counter-clockwise seen from outside; the others are
//! holes, clockwise. A vertex where only two faces meet and whose two boundary edges are
//! collinear is dropped from both loops, so that a straight run of mesh edges between two faces
//! is one edge. A merged set whose boundary touches itself at a vertex (two loops through one
//! vertex) is kept as separate triangles, so every loop is simple.

use crate::geom::eps;
use crate::solid::Mesh;
use crate::solid::mesh::Point3;
use nalgebra::Vector3;
use std::collections::HashMap;

/// One planar face: its loops of vertex ids (outer first) and its outward unit normal.
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    /// Closed loops of vertex ids, the outer one first (the last vertex joins the first).
    pub loops: Vec<Vec<u32>>,
    /// Outward unit normal of the plane.
    pub normal: Vector3<f64>,
}

/// The faces of a closed mesh and the vertices they use.
#[derive(Clone, Debug, PartialEq)]
pub struct Brep {
    /// Vertex positions (the mesh's, unchanged; some may be used by no loop).
    pub vertices: Vec<Point3>,
    /// The faces, in the order of their first triangle in the mesh.
    pub faces: Vec<Face>,
}

impl Brep {
    /// The faces of `mesh`.
    pub fn of(mesh: &Mesh) -> Brep {
        let regions = regions(mesh);
        let mut boundaries: Vec<Vec<Vec<u32>>> = Vec::new();
        for region in &regions {
            match boundary_loops(mesh, region) {
                Some(loops) => boundaries.push(loops),
                None => boundaries.extend(region.iter().map(|&t| vec![triangle(mesh, t)])),
            }
        }
        drop_straight_vertices(&mesh.vertices, &mut boundaries);
        let faces = boundaries
            .into_iter()
            .map(|loops| face(&mesh.vertices, loops))
            .collect();
        Brep {
            vertices: mesh.vertices.clone(),
            faces,
        }
    }
}

fn triangle(mesh: &Mesh, t: usize) -> Vec<u32> {
    mesh.triangles[t].to_vec()
}

/// Unit normal and plane offset of triangle `t` (`None` when degenerate).
fn plane(mesh: &Mesh, t: usize) -> Option<(Vector3<f64>, f64)> {
    let [a, b, c] = mesh.triangles[t].map(|i| mesh.vertices[i as usize]);
    let n = (b - a).cross(&(c - a));
    let len = n.norm();
    (len > 0.0).then(|| {
        let n = n / len;
        (n, n.dot(&a.coords))
    })
}

/// Sets of triangle indices, each connected and coplanar, in the order of their first triangle.
fn regions(mesh: &Mesh) -> Vec<Vec<usize>> {
    let mut by_edge: HashMap<(u32, u32), usize> = HashMap::new();
    for (k, t) in mesh.triangles.iter().enumerate() {
        for e in 0..3 {
            by_edge.insert((t[e], t[(e + 1) % 3]), k);
        }
    }
    let mut assigned = vec![false; mesh.triangles.len()];
    let mut out = Vec::new();
    for seed in 0..mesh.triangles.len() {
        if assigned[seed] {
            continue;
        }
        assigned[seed] = true;
        let mut region = vec![seed];
        if let Some((n, d)) = plane(mesh, seed) {
            let on_plane = |t: usize| {
                mesh.triangles[t]
                    .iter()
                    .all(|&i| (n.dot(&mesh.vertices[i as usize].coords) - d).abs() <= eps::COPLANAR)
                    && plane(mesh, t).is_some_and(|(m, _)| m.dot(&n) > 0.0)
            };
            let mut next = 0;
            while next < region.len() {
                let t = mesh.triangles[region[next]];
                next += 1;
                for e in 0..3 {
                    let Some(&other) = by_edge.get(&(t[(e + 1) % 3], t[e])) else {
                        continue;
                    };
                    if !assigned[other] && on_plane(other) {
                        assigned[other] = true;
                        region.push(other);
                    }
                }
            }
        }
        region.sort_unstable();
        out.push(region);
    }
    out
}

/// The closed loops bounding `region` (its edges not shared within it, chained), outer first;
/// `None` when a vertex starts two boundary edges.
fn boundary_loops(mesh: &Mesh, region: &[usize]) -> Option<Vec<Vec<u32>>> {
    let mut inside: HashMap<(u32, u32), ()> = HashMap::new();
    for &t in region {
        let t = mesh.triangles[t];
        for e in 0..3 {
            inside.insert((t[e], t[(e + 1) % 3]), ());
        }
    }
    // Boundary edges in triangle order, so that loops start at a fixed vertex.
    let mut next: HashMap<u32, u32> = HashMap::new();
    let mut starts = Vec::new();
    for &t in region {
        let t = mesh.triangles[t];
        for e in 0..3 {
            let (a, b) = (t[e], t[(e + 1) % 3]);
            if !inside.contains_key(&(b, a)) {
                if next.insert(a, b).is_some() {
                    return None;
                }
                starts.push(a);
            }
        }
    }
    let mut loops = Vec::new();
    for start in starts {
        if !next.contains_key(&start) {
            continue;
        }
        let mut ring = vec![start];
        let mut at = next.remove(&start)?;
        while at != start {
            ring.push(at);
            at = next.remove(&at)?;
        }
        loops.push(ring);
    }
    let areas: Vec<f64> = loops
        .iter()
        .map(|l| newell(&mesh.vertices, l).norm())
        .collect();
    let outer = (0..loops.len()).max_by(|&i, &j| areas[i].total_cmp(&areas[j]))?;
    loops.swap(0, outer);
    Some(loops)
}

/// Twice the vector area of a closed loop (Newell): its direction is the normal the loop winds
/// counter-clockwise about.
pub fn newell(vertices: &[Point3], ring: &[u32]) -> Vector3<f64> {
    let n = ring.len();
    let origin = vertices[ring[0] as usize].coords;
    (1..n.saturating_sub(1))
        .map(|k| {
            let a = vertices[ring[k] as usize].coords - origin;
            let b = vertices[ring[k + 1] as usize].coords - origin;
            a.cross(&b)
        })
        .sum()
}

/// Removes from every loop the vertices where exactly two faces meet along a straight line.
fn drop_straight_vertices(vertices: &[Point3], faces: &mut [Vec<Vec<u32>>]) {
    let mut uses: HashMap<u32, usize> = HashMap::new();
    for loops in faces.iter() {
        for ring in loops {
            for &v in ring {
                *uses.entry(v).or_default() += 1;
            }
        }
    }
    let straight = |ring: &[u32], k: usize| {
        let n = ring.len();
        let p = |i: usize| vertices[ring[i] as usize];
        let (a, b) = (p(k) - p((k + n - 1) % n), p((k + 1) % n) - p(k));
        a.cross(&b).norm() <= eps::STRAIGHT_TURN * a.norm() * b.norm() && a.dot(&b) > 0.0
    };
    // A vertex is dropped only when it is straight in both loops through it.
    let mut bent: HashMap<u32, ()> = HashMap::new();
    for loops in faces.iter() {
        for ring in loops {
            for k in 0..ring.len() {
                if uses[&ring[k]] != 2 || !straight(ring, k) {
                    bent.insert(ring[k], ());
                }
            }
        }
    }
    for loops in faces.iter_mut() {
        for ring in loops.iter_mut() {
            let kept: Vec<u32> = ring
                .iter()
                .copied()
                .filter(|v| bent.contains_key(v))
                .collect();
            if kept.len() >= 3 {
                *ring = kept;
            }
        }
    }
}

/// A face from its loops: the normal is the outer loop's (Newell).
fn face(vertices: &[Point3], loops: Vec<Vec<u32>>) -> Face {
    let n = newell(vertices, &loops[0]);
    Face {
        normal: n / n.norm(),
        loops,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Orientation, PartParams, PrintParams};

    #[test]
    fn flat_rings_of_a_plain_part_are_one_face_each_with_the_bore_as_hole() {
        let params = PartParams {
            set_screw_diameter: None,
            print: PrintParams {
                orientation: Orientation::Design,
                groove_flank: std::f64::consts::FRAC_PI_2,
            },
            ..PartParams::default()
        };
        let part = crate::part::tests::paper_part(90, &params);
        let mesh = crate::solid::solid(&part).expect("mesh");
        let brep = Brep::of(&mesh);
        // Flat flanges, body frame: up-facing rings are the flange/core step and the top cap,
        // down-facing ones the bottom cap, the hub/flange and the core/flange steps.
        let facing = |z: f64| -> Vec<&Face> {
            brep.faces
                .iter()
                .filter(|f| (f.normal.z - z).abs() < 1e-12)
                .collect()
        };
        let (up, down) = (facing(1.0), facing(-1.0));
        assert_eq!((up.len(), down.len()), (2, 3));
        assert!(up.iter().chain(&down).all(|f| f.loops.len() == 2));
        // The outer loop winds counter-clockwise about the outward normal, the hole clockwise.
        for f in up.iter().chain(&down) {
            let outer = newell(&brep.vertices, &f.loops[0]);
            let hole = newell(&brep.vertices, &f.loops[1]);
            assert!(outer.dot(&f.normal) > 0.0 && hole.dot(&f.normal) < 0.0);
        }
        // Every other face is a wall: vertical, one loop, fewer faces than triangles.
        let walls = brep.faces.len() - 5;
        let vertical = brep.faces.iter().filter(|f| f.normal.z.abs() < 1e-12);
        assert_eq!(vertical.count(), walls);
        assert!(brep.faces.len() < mesh.triangles.len() / 2);
    }

    #[test]
    fn a_straight_run_between_two_faces_is_one_edge() {
        // A unit cube whose bottom face is split at the midpoints of two opposite edges: the
        // midpoints lie on two faces only, along straight edges, and are dropped.
        let p = |x: f64, y: f64, z: f64| Point3::new(x, y, z);
        let vertices = vec![
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(1., 1., 0.),
            p(0., 1., 0.),
            p(0., 0., 1.),
            p(1., 0., 1.),
            p(1., 1., 1.),
            p(0., 1., 1.),
            p(0.5, 0., 0.),
            p(0.5, 1., 0.),
        ];
        let triangles = vec![
            // bottom (−z), split at x = 0.5 (8, 9)
            [0, 9, 8],
            [0, 3, 9],
            [8, 2, 1],
            [8, 9, 2],
            // top
            [4, 5, 6],
            [4, 6, 7],
            // y = 0 (through 8)
            [0, 8, 4],
            [8, 5, 4],
            [8, 1, 5],
            // y = 1 (through 9)
            [3, 7, 9],
            [9, 7, 6],
            [9, 6, 2],
            // x = 0, x = 1
            [0, 4, 7],
            [0, 7, 3],
            [1, 2, 6],
            [1, 6, 5],
        ];
        let mesh = Mesh {
            vertices,
            triangles,
        };
        assert!(mesh.volume() > 0.999 && mesh.volume() < 1.001);
        let brep = Brep::of(&mesh);
        assert_eq!(brep.faces.len(), 6);
        for f in &brep.faces {
            assert_eq!(f.loops.len(), 1);
            assert_eq!(f.loops[0].len(), 4, "{:?}", f.loops[0]);
            assert!(f.loops[0].iter().all(|&v| v < 8));
        }
    }
}
