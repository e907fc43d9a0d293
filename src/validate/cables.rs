//! The cable laid on an outline at a few joint angles, for the drawing's routing views.
//!
//! Takes the exported polyline, the design (pins) and the joint angles; gives one `CableAt` per
//! angle, each laid from scratch by `cable_path` (the rotation check's own cable rule), so the
//! drawing shows the route the check measured and the exporter only serialises it.

use super::rotation::{CablePath, cable_path};
use crate::design::Design;
use crate::profile::outline::Polyline;

/// The cable at one joint angle, as the validator lays it on the exported outline; `path` is
/// `None` when a pin is inside the pulley or the cable misses it.
#[derive(Clone, Debug)]
pub struct CableAt {
    /// Joint angle θ (radians).
    pub angle: f64,
    /// The cable from F over the outline to E, in the fixed frame.
    pub path: Option<CablePath>,
}

/// The cable over `poly` at each of `angles`, in their order.
pub fn cable_paths(poly: &Polyline, design: &Design, angles: &[f64]) -> Vec<CableAt> {
    angles
        .iter()
        .map(|&angle| CableAt {
            angle,
            path: cable_path(poly, design, angle),
        })
        .collect()
}
