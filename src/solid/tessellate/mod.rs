//! The triangle mesh of a B-rep shell: what the STL and the 3MF are written from, so that they
//! are the STEP's solid by construction.
//!
//! Takes a closed `Shell` (`solid::brep`) and the chord tolerance (mm); gives one watertight
//! `Mesh` with outward triangles. Every edge is sampled once (`sample`), so the faces on either
//! side of it share its vertices. Then each face is filled:
//! - a ruled B-spline face (a layer's wall, a groove flank) is the strip of quads between its two
//!   rows, sampled at the same parameters, each quad cut along its shorter diagonal (a fan where
//!   one row is a point);
//! - a plane (caps, steps, the hub's flat walls) is triangulated in its own coordinates
//!   (`region`: constrained Delaunay, `spade`);
//! - a cylinder (the hub's and the bore's arcs, the set-screw hole) is unrolled to (r·φ, h),
//!   its angle followed continuously round the loop (a seam edge is met twice, at φ and φ + 2π),
//!   and triangulated there with the angle stretched (`ANGLE_STRETCH`): each triangle is a chord
//!   of the cylinder across no more angle than its edges' samples.
//!
//! Triangles are oriented by the surface's normal and the face's sense.

mod region;
mod sample;

use super::brep::{Curve, Shell, ShellFace, Surface, Use};
use super::mesh::{Mesh, Point3};
use nalgebra::Vector3;

/// The mesh of `shell`, its curves split into chords within `tolerance` (mm).
pub fn mesh(shell: &Shell, tolerance: f64) -> Result<Mesh, String> {
    let mut vertices = shell.vertices.clone();
    let chains = sample::edge_chains(shell, tolerance, &mut vertices)?;
    let mut triangles = Vec::new();
    for (i, face) in shell.faces.iter().enumerate() {
        let loops: Vec<Vec<u32>> = face.loops.iter().map(|l| walk(l, &chains)).collect();
        let mut tris = match &face.surface {
            Surface::Ruled { rows } => ruled(face, *rows, shell, &chains, &vertices),
            Surface::Plane {
                origin,
                normal,
                reference,
            } => {
                let v = normal.cross(reference);
                flat(&loops, &vertices, |p| {
                    let d = p - origin;
                    [d.dot(reference), d.dot(&v)]
                })
            }
            Surface::Cylinder {
                origin,
                axis,
                reference,
                radius,
            } => unrolled(&loops, &vertices, (*origin, *axis, *reference, *radius)),
        }
        .map_err(|e| format!("face {i}: {e}"))?;
        if !face.sense {
            for t in &mut tris {
                t.swap(1, 2);
            }
        }
        triangles.extend(tris);
    }
    Ok(compact(vertices, cancel_folds(triangles)))
}

/// The triangles without the pairs that are one triangle twice, once each way. Where an edge
/// curves towards the solid's inside, the faces on both sides of it may each take the same
/// three consecutive points of its chain as a triangle (each face's own triangulation is
/// right); the two copies enclose nothing and are dropped together, so that every edge of the
/// mesh bounds two triangles.
fn cancel_folds(triangles: Vec<[u32; 3]>) -> Vec<[u32; 3]> {
    // A triangle's corners from its smallest, and whether they then run in increasing order.
    let key = |t: &[u32; 3]| {
        let k = (0..3).min_by_key(|&k| t[k]).expect("three corners");
        let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
        ([a, b.min(c), b.max(c)], b < c)
    };
    let mut open: std::collections::HashMap<[u32; 3], Vec<(usize, bool)>> =
        std::collections::HashMap::new();
    let mut dropped = vec![false; triangles.len()];
    for (i, t) in triangles.iter().enumerate() {
        let (corners, way) = key(t);
        let seen = open.entry(corners).or_default();
        match seen.iter().position(|&(_, w)| w != way) {
            Some(k) => {
                let (j, _) = seen.swap_remove(k);
                dropped[i] = true;
                dropped[j] = true;
            }
            None => seen.push((i, way)),
        }
    }
    triangles
        .into_iter()
        .zip(dropped)
        .filter_map(|(t, d)| (!d).then_some(t))
        .collect()
}

/// The mesh of `triangles` over the vertices they use, in their first order.
fn compact(vertices: Vec<Point3>, triangles: Vec<[u32; 3]>) -> Mesh {
    let mut used = vec![false; vertices.len()];
    for t in &triangles {
        for &v in t {
            used[v as usize] = true;
        }
    }
    let mut index = vec![u32::MAX; vertices.len()];
    let mut kept = Vec::with_capacity(vertices.len());
    for (i, p) in vertices.into_iter().enumerate() {
        if used[i] {
            index[i] = kept.len() as u32;
            kept.push(p);
        }
    }
    Mesh {
        vertices: kept,
        triangles: triangles
            .into_iter()
            .map(|t| t.map(|v| index[v as usize]))
            .collect(),
    }
}

/// A loop as its mesh vertices in order (each edge's chain, run backwards where the loop uses
/// the edge backwards, its last vertex left to the next edge).
fn walk(uses: &[Use], chains: &[Vec<u32>]) -> Vec<u32> {
    let mut out = Vec::new();
    for &(e, forward) in uses {
        let chain = &chains[e];
        if forward {
            out.extend_from_slice(&chain[..chain.len() - 1]);
        } else {
            out.extend(chain[1..].iter().rev());
        }
    }
    out
}

/// The triangles of a face whose loops are mapped to the plane by `to_2d`.
fn flat(
    loops: &[Vec<u32>],
    vertices: &[Point3],
    to_2d: impl Fn(&Point3) -> [f64; 2],
) -> Result<Vec<[u32; 3]>, String> {
    let mut points = Vec::new();
    let mut ids = Vec::new();
    let mut index_loops = Vec::new();
    for l in loops {
        let mut idx = Vec::with_capacity(l.len());
        for &v in l {
            idx.push(points.len());
            points.push(to_2d(&vertices[v as usize]));
            ids.push(v);
        }
        index_loops.push(idx);
    }
    let tris = region::triangles(&points, &index_loops)?;
    Ok(tris.into_iter().map(|t| t.map(|k| ids[k])).collect())
}

/// How much the unrolled angle is stretched for a cylinder's triangulation: so much that it
/// joins points of nearly the same angle (a strip between the face's curves, not triangles
/// across it from its straight sides), so that each chord spans no more angle than the samples
/// of the face's edges and lies within the tolerance of the cylinder.
const ANGLE_STRETCH: f64 = 1e3;

/// The triangles of a cylinder face (`origin`, `axis`, `reference`, `radius`) unrolled.
fn unrolled(
    loops: &[Vec<u32>],
    vertices: &[Point3],
    (origin, axis, reference, radius): (Point3, Vector3<f64>, Vector3<f64>, f64),
) -> Result<Vec<[u32; 3]>, String> {
    let side = axis.cross(&reference);
    let angle = |p: &Point3| {
        let d = p - origin;
        d.dot(&side).atan2(d.dot(&reference))
    };
    let mut unrolled_loops = Vec::new();
    let mut points = Vec::new();
    let mut ids = Vec::new();
    for l in loops {
        let mut idx = Vec::with_capacity(l.len());
        let mut phi: Option<f64> = None;
        for &v in l {
            let p = vertices[v as usize];
            let raw = angle(&p);
            let next = match phi {
                None => raw,
                Some(prev) => prev + crate::geom::wrap_pi(raw - prev),
            };
            phi = Some(next);
            idx.push(points.len());
            points.push([radius * next, (p - origin).dot(&axis)]);
            ids.push(v);
        }
        unrolled_loops.push(idx);
    }
    let tris = region::triangles_stretched(&points, ANGLE_STRETCH, &unrolled_loops)?;
    Ok(tris.into_iter().map(|t| t.map(|k| ids[k])).collect())
}

/// The chain of the edge along row `row` in `face`'s loops, start to end of the row.
fn row_chain<'a>(
    face: &ShellFace,
    shell: &Shell,
    chains: &'a [Vec<u32>],
    row: usize,
) -> Option<&'a [u32]> {
    face.loops
        .iter()
        .flatten()
        .find(|&&(e, _)| shell.edges[e].curve == Curve::Spline(row))
        .map(|&(e, _)| chains[e].as_slice())
}

/// The strip of a ruled face between rows `r0` (v = 0) and `r1` (v = 1), oriented along
/// ∂u × ∂v.
fn ruled(
    face: &ShellFace,
    [r0, r1]: [usize; 2],
    shell: &Shell,
    chains: &[Vec<u32>],
    vertices: &[Point3],
) -> Result<Vec<[u32; 3]>, String> {
    let (a, b) = (
        row_chain(face, shell, chains, r0),
        row_chain(face, shell, chains, r1),
    );
    let dist = |i: u32, j: u32| (vertices[i as usize] - vertices[j as usize]).norm();
    let apex = |chain: &[u32]| {
        walk(&face.loops[0], chains)
            .into_iter()
            .find(|v| !chain.contains(v))
            .ok_or_else(|| "a ruled face with one row and no apex".to_string())
    };
    match (a, b) {
        (Some(a), Some(b)) if a.len() == b.len() => Ok((0..a.len() - 1)
            .flat_map(|k| {
                let (p, q, r, s) = (a[k], a[k + 1], b[k + 1], b[k]);
                if dist(p, r) <= dist(q, s) {
                    [[p, q, r], [p, r, s]]
                } else {
                    [[p, q, s], [q, r, s]]
                }
            })
            .collect()),
        (Some(a), Some(b)) => Err(format!(
            "a ruled face's rows are sampled at {} and {} points",
            a.len(),
            b.len()
        )),
        (Some(a), None) => apex(a).map(|o| (0..a.len() - 1).map(|k| [a[k], a[k + 1], o]).collect()),
        (None, Some(b)) => apex(b).map(|o| (0..b.len() - 1).map(|k| [b[k + 1], b[k], o]).collect()),
        (None, None) => Err("a ruled face without an edge on either row".to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::PartParams;
    use std::collections::HashMap;

    #[test]
    fn the_paper_part_mesh_is_closed_and_oriented() {
        let part = crate::part::tests::paper_part(450, &PartParams::default());
        let brep = crate::solid::brep::build(&part).expect("brep");
        let mesh = mesh(&brep.shell, 0.00125).expect("mesh");
        let mut uses: HashMap<(u32, u32), usize> = HashMap::new();
        for t in &mesh.triangles {
            for k in 0..3 {
                *uses.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        let bad: Vec<_> = uses
            .iter()
            .filter(|&(&(a, b), &n)| n != 1 || uses.get(&(b, a)) != Some(&1))
            .collect();
        assert!(
            bad.is_empty(),
            "{} edges not used once each way: {:?}",
            bad.len(),
            &bad[..bad.len().min(8)]
        );
        // A ring with the set-screw hole through its wall is a surface of genus 2: χ = −2.
        let edges = uses.len() / 2;
        let euler = mesh.vertices.len() as i64 - edges as i64 + mesh.triangles.len() as i64;
        let genus = if part.set_screw.is_some() { 2 } else { 1 };
        assert_eq!(euler, 2 - 2 * genus);
    }
}
