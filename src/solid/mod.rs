//! The 3-D part: the layer stack of a `part::Part` made into one watertight triangle mesh (the
//! STL and 3MF), placed for printing, with the radial set-screw hole, and the down-facing area
//! a slicer would support.
//!
//! Takes a `Part` (its 2-D contours and layer heights); gives the `Mesh`, the print `Stack` and
//! its `PrintSummary`, and the solid's boundary representation (`brep::Brep`, what the STEP
//! writes). Layout: `body` stitches the solid from the stack (`print`), `screw` cuts the
//! set-screw hole, `triangulate` fills the caps, `overhang` measures what needs support, `mesh`
//! holds the mesh and the pieces it is stitched from; `brep` builds the B-rep from the same stack
//! (hub and bore exact, the profile layers as ruled cubic B-splines).

mod body;
pub mod brep;
pub(crate) mod mesh;
pub mod overhang;
pub mod print;
mod screw;
pub(crate) mod triangulate;

pub use body::solid;
pub use mesh::Mesh;
pub use print::{PrintSummary, Stack};
