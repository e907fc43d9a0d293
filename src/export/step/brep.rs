//! The planar-faced boundary of a closed mesh: its triangles merged into polygon faces.
//!
//! Takes a `part::Mesh` (closed, outward counter-clockwise triangles, each edge shared by two
//! triangles); gives a `Brep`: the mesh's vertices and its faces, each the largest connected
//! set of coplanar triangles (adjacent across an edge, all corners within `PLANE_TOLERANCE` of
//! the first triangle's plane), bounded by one or more closed loops of vertex ids. The first
//! loop is the outer one (largest area), counter-clockwise seen from outside; the others are
//! holes, clockwise. A vertex where only two faces meet and whose two boundary edges are
//! collinear is dropped from both loops, so that a straight run of mesh edges between two faces
//! is one edge. A merged set whose boundary touches itself at a vertex (two loops through one
//! vertex) is kept as separate triangles, so every loop is simple.

use crate::part::Mesh;
use crate::part::mesh::Point3;
use nalgebra::Vector3;
use std::collections::HashMap;

/// Largest distance (mm) of a triangle's corner from a face's plane for it to join the face.
pub const PLANE_TOLERANCE: f64 = 1e-8;

/// Largest |sin| of the angle between two boundary edges for their common vertex to be dropped.
const COLLINEAR: f64 = 1e-9;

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
                mesh.triangles[t].iter().all(|&i| {
                    (n.dot(&mesh.vertices[i as usize].coords) - d).abs() <= PLANE_TOLERANCE
                }) && plane(mesh, t).is_some_and(|(m, _)| m.dot(&n) > 0.0)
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
        a.cross(&b).norm() <= COLLINEAR * a.norm() * b.norm() && a.dot(&b) > 0.0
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
