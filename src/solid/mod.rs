//! The 3-D part: the layer stack of a `part::Part` made into one solid, its boundary
//! representation (what the STEP writes) and the watertight triangle mesh of that boundary (the
//! STL and the 3MF), placed for printing, with the radial set-screw hole, and the down-facing
//! area a slicer would support.
//!
//! Takes a `Part` (its 2-D contours and layer heights); gives the `Solid`: the `brep::Brep`,
//! its `Mesh`, and the print `Stack` both are built on (`PrintSummary` from `print`). Layout:
//! `brep` builds the boundary from the stack (hub and bore exact, the profile layers as ruled
//! cubic B-splines, the set-screw hole cut exactly), `tessellate` meshes that boundary
//! (constrained Delaunay caps, strips on the walls), `print` sets the stack's heights and the
//! placement, `overhang` measures what needs support, `mesh` holds the mesh.

pub mod brep;
pub(crate) mod mesh;
pub mod overhang;
pub mod print;
pub mod tessellate;

pub use mesh::Mesh;
pub use print::{PrintSummary, Stack};

use crate::part::{Part, PartError};

/// A part's solid: its boundary and the mesh of that boundary.
#[derive(Clone, Debug, PartialEq)]
pub struct Solid {
    /// The boundary (STEP), its stack and its fit's deviation.
    pub brep: brep::Brep,
    /// The mesh of the boundary (STL, 3MF), its curves in chords of `MESH_TOLERANCE_SHARE` of
    /// the part's chord tolerance.
    pub mesh: Mesh,
}

/// The share of the part's chord tolerance the mesh's chords keep to: the mesh is inscribed in
/// the boundary, and at a quarter of the 5 µm default its volume lies within 0.01 % of the
/// boundary's (a chord's sagitta s loses about ⅔·s of the area over its length).
pub const MESH_TOLERANCE_SHARE: f64 = 0.25;

/// The solid of `part`.
pub fn solid(part: &Part) -> Result<Solid, PartError> {
    let brep = brep::build(part)?;
    let tolerance = MESH_TOLERANCE_SHARE * part.params.chord_tolerance;
    let mesh = tessellate::mesh(&brep.shell, tolerance).map_err(|e| PartError::Solid {
        reason: format!("its mesh: {e}"),
    })?;
    Ok(Solid { brep, mesh })
}
