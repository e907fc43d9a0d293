//! Binary STL of a part's solid: an 80-byte header, the triangle count and each triangle as
//! its unit normal and three vertices (little-endian f32, mm).
//!
//! Takes a `crate::solid::Mesh` (shared vertices, outward counter-clockwise triangles) and a writer.
//! Normals are computed from the vertices as stored (f32), so that a reader that recomputes them
//! finds the same; a degenerate triangle gets a zero normal. The
//! header never starts with "solid", so readers do not take the file for ASCII STL.
//!
//! Written here rather than by `stl_io::write_stl`: that writer's output differs from ours in
//! bytes 0–79 only, the header, which it fills with zeros where ours says what the file is
//! (units, one closed solid); the count, the triangles (normal then vertices, little-endian
//! f32) and the zero attribute bytes are the same bytes (`body_is_stl_io_s` checks it).
//! stl_io reads the files back in the tests.

use crate::geom::format::norm_zero;
use crate::solid::Mesh;
use std::io::{self, BufWriter, Write};

/// The 80-byte header text (padded with spaces).
const HEADER: &str = "pulleygen binary STL; units: mm; one closed solid";

/// Writes `mesh` as binary STL to `w`.
pub fn write(mesh: &Mesh, w: impl Write) -> io::Result<()> {
    let count = u32::try_from(mesh.triangles.len())
        .map_err(|_| io::Error::new(io::ErrorKind::InvalidInput, "too many triangles for STL"))?;
    let mut w = BufWriter::new(w);
    let mut header = [b' '; 80];
    header[..HEADER.len()].copy_from_slice(HEADER.as_bytes());
    w.write_all(&header)?;
    w.write_all(&count.to_le_bytes())?;
    for t in &mesh.triangles {
        // The corners as the file stores them, and the normal of that triangle.
        let [a, b, c] = t.map(|i| mesh.vertices[i as usize].map(|v| norm_zero(v) as f32 as f64));
        let n = (b - a).cross(&(c - a));
        let len = n.norm();
        let n = if len > 0.0 { n / len } else { n * 0.0 };
        for v in [n.x, n.y, n.z] {
            w.write_all(&(norm_zero(v) as f32).to_le_bytes())?;
        }
        for p in [a, b, c] {
            for v in [p.x, p.y, p.z] {
                w.write_all(&(v as f32).to_le_bytes())?;
            }
        }
        w.write_all(&[0, 0])?;
    }
    w.flush()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solid::mesh::Point3;

    /// The tetrahedron with corners O, (x, 0, 0), (0, y, 0) and (0, 0, z), faces outward.
    fn tetrahedron(x: f64, y: f64, z: f64) -> Mesh {
        Mesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(x, 0.0, 0.0),
                Point3::new(0.0, y, 0.0),
                Point3::new(0.0, 0.0, z),
            ],
            triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        }
    }

    #[test]
    fn tetrahedron_round_trips_through_stl_io() {
        let mesh = tetrahedron(1.0, 1.0, 1.0);
        assert!((mesh.volume() - 1.0 / 6.0).abs() < 1e-15);
        let mut bytes = Vec::new();
        write(&mesh, &mut bytes).expect("write");
        assert_eq!(bytes.len(), 84 + 4 * 50);
        let read = stl_io::read_stl(&mut std::io::Cursor::new(&bytes)).expect("read");
        assert_eq!(read.faces.len(), 4);
        assert_eq!(read.vertices.len(), 4);
        read.validate().expect("closed");
        // The first face points down (−z).
        assert_eq!(read.faces[0].normal.0, [0.0, 0.0, -1.0]);
    }

    #[test]
    fn body_is_stl_io_s() {
        let mesh = tetrahedron(2.0, 3.0, 1.5);
        let mut ours = Vec::new();
        write(&mesh, &mut ours).expect("write");
        let read = stl_io::read_stl(&mut std::io::Cursor::new(&ours)).expect("read");
        let triangles = read.faces.iter().map(|f| stl_io::Triangle {
            normal: f.normal,
            vertices: f.vertices.map(|i| read.vertices[i]),
        });
        let mut theirs = Vec::new();
        stl_io::write_stl(&mut theirs, triangles).expect("write");
        assert_eq!(theirs.len(), ours.len());
        assert_eq!(theirs[80..], ours[80..]);
        assert_eq!(theirs[..80], [0u8; 80]);
        assert!(ours[..80].starts_with(HEADER.as_bytes()));
    }
}
