//! STL (and the 3MF's mesh, `threemf`): triangle count, volume, surface area, bounding box and the largest distance of any
//! vertex of one mesh from the surface of the other (parry3d-f64 point queries).

use super::{Diff, DiffError, read};
use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh;
use std::path::Path;

/// An indexed triangle mesh as read from a file (mm).
#[derive(Debug)]
pub(super) struct StlMesh {
    pub(super) vertices: Vec<[f64; 3]>,
    pub(super) triangles: Vec<[u32; 3]>,
}

fn parse(path: &Path) -> Result<StlMesh, DiffError> {
    let mut bytes = std::io::Cursor::new(read(path)?);
    let m = stl_io::read_stl(&mut bytes)
        .map_err(|e| DiffError::Parse(path.to_path_buf(), "STL", e.to_string()))?;
    let vertices = m
        .vertices
        .iter()
        .map(|v| [v[0] as f64, v[1] as f64, v[2] as f64])
        .collect();
    let triangles = m
        .faces
        .iter()
        .map(|f| {
            [
                f.vertices[0] as u32,
                f.vertices[1] as u32,
                f.vertices[2] as u32,
            ]
        })
        .collect();
    Ok(StlMesh {
        vertices,
        triangles,
    })
}

impl StlMesh {
    fn corners(&self, t: &[u32; 3]) -> [[f64; 3]; 3] {
        t.map(|i| self.vertices[i as usize])
    }

    /// Signed volume (divergence theorem) and surface area.
    fn volume_and_area(&self) -> (f64, f64) {
        self.triangles.iter().fold((0.0, 0.0), |(v, a), t| {
            let [p, q, r] = self.corners(t);
            let det = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
                + p[2] * (q[0] * r[1] - q[1] * r[0]);
            let u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
            let w = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
            let c = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            (
                v + det / 6.0,
                a + 0.5 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt(),
            )
        })
    }

    fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        self.vertices.iter().fold(
            ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0]), lo[1].min(p[1]), lo[2].min(p[2])],
                    [hi[0].max(p[0]), hi[1].max(p[1]), hi[2].max(p[2])],
                )
            },
        )
    }

    fn trimesh(&self) -> Option<TriMesh> {
        let v = self
            .vertices
            .iter()
            .map(|p| Vector::new(p[0], p[1], p[2]))
            .collect();
        TriMesh::new(v, self.triangles.clone()).ok()
    }
}

/// Largest distance of a vertex of `a` from the surface of `b`.
fn one_sided(a: &StlMesh, b: &TriMesh) -> f64 {
    a.vertices
        .iter()
        .map(|p| b.distance_to_local_point(Vector::new(p[0], p[1], p[2]), false))
        .fold(0.0, f64::max)
}

pub fn compare(pa: &Path, pb: &Path, tol: f64) -> Result<Diff, DiffError> {
    Ok(compare_meshes(&parse(pa)?, &parse(pb)?, tol))
}

/// Triangle counts, volumes, bounding boxes and vertex-to-surface distances of two meshes.
pub(super) fn compare_meshes(a: &StlMesh, b: &StlMesh, tol: f64) -> Diff {
    let mut diff = Diff::default();
    if a.triangles.len() != b.triangles.len() {
        diff.note(format!(
            "{} vs {} triangles",
            a.triangles.len(),
            b.triangles.len()
        ));
    }
    let ((va, area), (vb, _)) = (a.volume_and_area(), b.volume_and_area());
    // A uniform surface shift of `tol` changes the volume by about area·tol.
    if super::beyond((va - vb).abs(), tol * area.max(1.0)) {
        diff.note(format!("volume {va:.4} vs {vb:.4} mm³"));
    }
    let ((la, ha), (lb, hb)) = (a.bounds(), b.bounds());
    let box_d = (0..3)
        .map(|i| (la[i] - lb[i]).abs().max((ha[i] - hb[i]).abs()))
        .fold(0.0, f64::max);
    if super::beyond(box_d, tol) {
        diff.note(format!(
            "bounding boxes differ by {box_d:.6} mm: {la:?}..{ha:?} vs {lb:?}..{hb:?}"
        ));
    }
    match (a.trimesh(), b.trimesh()) {
        (Some(ma), Some(mb)) => {
            let d = one_sided(a, &mb).max(one_sided(b, &ma));
            diff.distance(d);
            if super::beyond(d, tol) {
                diff.note(format!("largest vertex distance {d:.6} mm"));
            }
        }
        _ => diff.note("a mesh has no triangles or is degenerate".into()),
    }
    diff
}
