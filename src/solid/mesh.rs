//! The indexed triangle mesh of a part and the pieces the solid is stitched from.
//!
//! `Mesh` holds vertices in mm and counter-clockwise (outward) triangles; `Column` and `Gap`
//! describe the vertical edge of a wall at one ring vertex and what a hole cuts out of it. The
//! solid itself is assembled in `solid`, the set-screw hole in `screw`; both build on these
//! types, and this file depends on neither.

use crate::geom::{Contour, Point2, signed_angle};

/// A point in space (mm).
pub type Point3 = nalgebra::Point3<f64>;

/// Indexed triangle mesh; triangles are counter-clockwise seen from outside.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<Point3>,
    /// Vertex indices of each triangle.
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Enclosed volume by the divergence theorem (mm³; > 0 for outward normals).
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.vertices[i as usize].coords);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    /// Axis-aligned bounds (min, max); `None` for an empty mesh.
    pub fn bounds(&self) -> Option<(Point3, Point3)> {
        let first = *self.vertices.first()?;
        Some(
            self.vertices
                .iter()
                .fold((first, first), |(lo, hi), p| (lo.inf(p), hi.sup(p))),
        )
    }

    pub(super) fn vertex(&mut self, p: Point2, z: f64) -> u32 {
        self.vertices.push(Point3::new(p.x, p.y, z));
        (self.vertices.len() - 1) as u32
    }

    pub(super) fn triangle(&mut self, t: [u32; 3], flip: bool) {
        self.triangles
            .push(if flip { [t[0], t[2], t[1]] } else { t });
    }

    pub(super) fn ring(&mut self, points: &[Point2], z: f64) -> Vec<u32> {
        points.iter().map(|&p| self.vertex(p, z)).collect()
    }
}

/// What lies between the bottom and the top vertex of a wall's vertical edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Gap {
    /// The edge is whole.
    None,
    /// The edge touches a hole at one point (the hole's side).
    Pinch(u32),
    /// The edge is cut by a hole between `low` and `up`.
    Open { low: u32, up: u32 },
}

/// The vertical edge of a wall at one ring vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Column {
    pub bottom: u32,
    pub top: u32,
    pub gap: Gap,
}

/// Longest angular step (radians, about O) between consecutive ring vertices, so that the caps
/// can be zipped by polar angle.
const MAX_RING_STEP: f64 = 1.0 * std::f64::consts::PI / 180.0;

/// A ring: the flattened contour, with long steps split so that caps can be zipped.
pub(crate) fn ring_points<T: Clone>(contour: &Contour<T>, tolerance: f64) -> Vec<Point2> {
    let flat = contour.flatten(tolerance).points;
    let n = flat.len();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (flat[i], flat[(i + 1) % n]);
        let step = signed_angle(a.coords, b.coords);
        let pieces = (step.abs() / MAX_RING_STEP).ceil().max(1.0) as usize;
        out.extend((0..pieces).map(|k| a + (b - a) * (k as f64 / pieces as f64)));
    }
    out
}
