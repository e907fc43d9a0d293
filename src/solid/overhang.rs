//! The down-facing area of a mesh that a slicer would hold up with supports.
//!
//! Takes a `Mesh` as it is placed on the bed and, optionally, the set-screw hole's region;
//! gives the area (mm²) of the facets that face down steeper than `OVERHANG` from the vertical
//! (unit normal n with n_z < −cos 45°) with their centroid above the first layer
//! (`FIRST_LAYER`), split into the set-screw hole's bridge and the rest.
//!
//! The bridge: a facet whose centroid lies within the hole's radius (+ `eps::ON_HOLE`) of its
//! axis, on the hole's side of the axis point. Its bound: the steep facets of the hole's top
//! half project onto the bed within the hole's footprint, 2ρ wide and at most L long (hub
//! outside radius − the bore's nearest reach into the window), and each projects with a factor
//! |n_z| > cos 45°; so their area is below 2ρ·L / cos 45°.

use super::mesh::{Mesh, Point3};
use crate::geom::eps;
use nalgebra::Vector3;
use serde::Serialize;

/// Overhang angle from the vertical beyond which a slicer supports a face (radians).
pub const OVERHANG: f64 = std::f64::consts::FRAC_PI_4;

/// Height of the first layer (mm): faces below it lie on the bed.
pub const FIRST_LAYER: f64 = 0.2;

/// A set-screw hole in the placed mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoleRegion {
    /// A point on the axis (where it leaves the pulley's axis).
    pub point: Point3,
    /// Unit direction of the axis, outward.
    pub axis: Vector3<f64>,
    /// Hole radius (mm).
    pub radius: f64,
    /// Longest length of the hole through the wall (mm).
    pub length: f64,
}

impl HoleRegion {
    fn contains(&self, q: Point3) -> bool {
        let v = q - self.point;
        let s = v.dot(&self.axis);
        s >= 0.0 && (v - self.axis * s).norm() <= self.radius + eps::ON_HOLE
    }

    /// Largest area the hole's steep top facets can have (mm²).
    pub fn bridge_bound(&self) -> f64 {
        2.0 * self.radius * self.length / OVERHANG.cos()
    }
}

/// The steep down-facing area of a placed mesh.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DownFacing {
    /// Steeper than this from the vertical (degrees).
    pub overhang_deg: f64,
    /// Above this height (mm).
    pub first_layer: f64,
    /// In the set-screw hole: its top, a bridge the slicer spans (mm²).
    pub set_screw_bridge: f64,
    /// The bridge's bound 2ρ·L / cos 45° (mm²; `None` without a set screw).
    pub set_screw_bridge_bound: Option<f64>,
    /// Everywhere else (mm²): what would need supports.
    pub rest: f64,
}

/// The steep down-facing area of `mesh`, the facets in `hole` counted apart.
pub fn down_facing(mesh: &Mesh, hole: Option<&HoleRegion>) -> DownFacing {
    let limit = -OVERHANG.cos();
    let (mut bridge, mut rest) = (0.0, 0.0);
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
        let n = (b - a).cross(&(c - a));
        let area = 0.5 * n.norm();
        let centroid = Point3::from((a.coords + b.coords + c.coords) / 3.0);
        if area == 0.0 || n.z / (2.0 * area) >= limit || centroid.z <= FIRST_LAYER {
            continue;
        }
        if hole.is_some_and(|h| h.contains(centroid)) {
            bridge += area;
        } else {
            rest += area;
        }
    }
    DownFacing {
        overhang_deg: OVERHANG.to_degrees(),
        first_layer: FIRST_LAYER,
        set_screw_bridge: bridge,
        set_screw_bridge_bound: hole.map(HoleRegion::bridge_bound),
        rest,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// A unit cube from z0 to z0 + 1, faces outward.
    fn cube(z0: f64) -> Mesh {
        let v = |x: f64, y: f64, z: f64| Point3::new(x, y, z0 + z);
        Mesh {
            vertices: vec![
                v(0.0, 0.0, 0.0),
                v(1.0, 0.0, 0.0),
                v(1.0, 1.0, 0.0),
                v(0.0, 1.0, 0.0),
                v(0.0, 0.0, 1.0),
                v(1.0, 0.0, 1.0),
                v(1.0, 1.0, 1.0),
                v(0.0, 1.0, 1.0),
            ],
            triangles: vec![
                [0, 2, 1],
                [0, 3, 2],
                [4, 5, 6],
                [4, 6, 7],
                [0, 1, 5],
                [0, 5, 4],
                [1, 2, 6],
                [1, 6, 5],
                [2, 3, 7],
                [2, 7, 6],
                [3, 0, 4],
                [3, 4, 7],
            ],
        }
    }

    #[test]
    fn only_the_floating_bottom_counts() {
        assert_eq!(down_facing(&cube(0.0), None).rest, 0.0);
        let floating = down_facing(&cube(1.0), None);
        assert_near!(floating.rest, 1.0, 1e-15);
        let hole = HoleRegion {
            point: Point3::new(0.5, 0.5, 1.0),
            axis: Vector3::new(1.0, 0.0, 0.0),
            radius: 0.5,
            length: 1.0,
        };
        let split = down_facing(&cube(1.0), Some(&hole));
        // The bottom's two triangles have centroids (2/3, 1/3) and (1/3, 2/3): only the first
        // lies on the hole's side of its axis point.
        assert_near!(split.set_screw_bridge, 0.5, 1e-15);
        assert_near!(split.rest, 0.5, 1e-15);
        assert_near!(
            split.set_screw_bridge_bound.expect("bound"),
            2.0_f64.sqrt(),
            1e-12
        );
    }
}
