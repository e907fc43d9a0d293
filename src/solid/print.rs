//! The solid as it is printed: its axial stack with V-flanks in the groove, and its placement.
//!
//! Takes a `Part` (its `params.print`: orientation and groove flank angle θ from the axis);
//! gives the `Stack` the solid is built on (from the flanks' run, which `solid::brep` measures)
//! and a `PrintSummary` of a built mesh.
//!
//! Stack (body frame, z from the hub): hub (hub width) | flange rim (flange thickness) | flank
//! (height a) | groove bottom (groove width) | flank (a) | flange rim (flange thickness). A flank
//! is the ruled surface from the flange contour at one z to the groove-bottom contour at the
//! other, each flange point joined to the groove-bottom point along its normal (`solid::brep`).
//! Its height a is the longest horizontal run of a ruling divided by tan θ, plus `FLANK_MARGIN`:
//! no facet of its mesh, which runs no further than its rulings, lies flatter than θ from the
//! axis (the run is the cable radius + the flange height, up to the fit of the rulings' ends).
//! θ = 90° is the flat flange: a = 0, the stack of `Part::layers`.
//!
//! The groove bottom keeps the profile (its contour is the pitch offset inward by the cable
//! radius) and its width is `groove_width`, which the spec holds ≥ cable diameter + clearance;
//! the flanks only widen the groove above its bottom, so the cable's section fits as in a
//! flat-flanged groove.
//!
//! Placement `print`: turned over about the x axis, (x, y, z) → (x − cx, cy − y, H − z) with
//! (cx, cy) the centre of the flange's bounding box, so that the outer face of the flange away
//! from the hub (the largest flat face) lies on the bed at z = 0, the hub points up and the
//! bounding box is centred on x = y = 0. The groove's lower flank then faces up, its upper one
//! down at θ from the vertical, the hub/flange step faces up, and the set-screw hole is
//! horizontal: its top is a bridge the slicer spans (`overhang`). Placement `design`: the body
//! frame unchanged.

use super::mesh::{Mesh, Point3};
use super::overhang::{self, DownFacing, HoleRegion};
use crate::geom::Point2;
use crate::geom::eps;
use crate::geom::format::norm_zero;
use crate::model::Orientation;
use crate::part::{Layer, LayerKind, Part, PartError};
use serde::Serialize;

/// Relative height added to a flank so that f32 rounding in the STL never tips a facet past θ.
/// A construction margin that moves geometry, not a comparison tolerance (those are
/// `geom::eps`'s).
pub const FLANK_MARGIN: f64 = 1e-4;

/// How the body frame maps to the printed placement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Print (turned over, centred) or design (unchanged).
    pub orientation: Orientation,
    /// Centre of the flange's bounding box in the body frame (mm).
    pub centre: Point2,
    /// Height of the solid (mm).
    pub height: f64,
}

impl Placement {
    /// A body-frame point in the placement.
    pub fn apply(&self, p: Point3) -> Point3 {
        match self.orientation {
            Orientation::Design => p,
            Orientation::Print => {
                Point3::new(p.x - self.centre.x, self.centre.y - p.y, self.height - p.z)
            }
        }
    }

    /// A body-frame direction in the placement.
    pub fn apply_direction(&self, v: nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64> {
        match self.orientation {
            Orientation::Design => v,
            Orientation::Print => nalgebra::Vector3::new(v.x, -v.y, -v.z),
        }
    }
}

/// The axial stack of the solid and its placement.
#[derive(Clone, Debug, PartialEq)]
pub struct Stack {
    /// Hub, flange, groove bottom (core), flange (a pair part: hub, flange, core, separator,
    /// partner core, partner flange), bottom to top in the body frame; a flank fills the gap
    /// between a flange and a core.
    pub layers: Vec<Layer>,
    /// Height of each flank (mm; 0 for flat flanges).
    pub flank: f64,
    /// Where the body frame goes.
    pub placement: Placement,
}

impl Stack {
    /// The stack of `part` whose groove flanks run at most `run` (mm) across, in the plane
    /// (`brep::Rings::flank_run`): each flank is `flank_height(run, θ)` high.
    pub fn of(part: &Part, run: f64) -> Result<Stack, PartError> {
        let flank = flank_height(run, part.params.print.groove_flank);
        let flange = part
            .contour(match part.partner {
                None => LayerKind::Flange,
                Some(_) => LayerKind::Separator,
            })
            .flatten(part.params.chord_tolerance)
            .points;
        let layers = part.stacked(|below, kind| {
            if kind.is_core() || below.is_core() {
                flank
            } else {
                0.0
            }
        });
        let height = layers.last().map_or(0.0, |l| l.top);
        let (lo, hi) = flange.iter().fold(
            (
                Point2::new(f64::MAX, f64::MAX),
                Point2::new(f64::MIN, f64::MIN),
            ),
            |(lo, hi), p| (lo.inf(p), hi.sup(p)),
        );
        let placement = Placement {
            orientation: part.params.print.orientation,
            centre: Point2::new(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y)),
            height,
        };
        Ok(Stack {
            layers,
            flank,
            placement,
        })
    }
}

/// Height of a flank that runs `run` (mm) across in the plane so that it lies no flatter than
/// `angle` from the axis (with `FLANK_MARGIN`); 0 at 90° (a flat step).
pub fn flank_height(run: f64, angle: f64) -> f64 {
    if angle >= std::f64::consts::FRAC_PI_2 - eps::ANGLE_TIE {
        return 0.0;
    }
    run / angle.tan() * (1.0 + FLANK_MARGIN)
}

/// What `build` reports of the printed solid.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PrintSummary {
    /// `print` or `design`.
    pub orientation: Orientation,
    /// Flank angle from the axis (degrees; 90 = flat flanges).
    pub groove_flank_deg: f64,
    /// Height of each flank (mm).
    pub flank_height: f64,
    /// Width of the groove bottom, where the cable lies (mm).
    pub groove_bottom_width: f64,
    /// Height of the solid (mm).
    pub height: f64,
    /// Where the pulley's axis is in the STL's x, y (mm).
    pub axis_at: [f64; 2],
    /// The down-facing area a slicer would support, measured on the mesh.
    pub down_facing: DownFacing,
}

/// The summary of `mesh`, the solid of `part` built on `stack`.
pub fn summary(part: &Part, stack: &Stack, mesh: &Mesh) -> PrintSummary {
    let place = &stack.placement;
    let hole = part.set_screw.map(|s| {
        let d = nalgebra::Vector3::new(s.angle.cos(), s.angle.sin(), 0.0);
        let rho = 0.5 * s.diameter;
        let r = part.bore.radius;
        let flat = part.bore.flat_depth.map_or(r, |f| r - f);
        let shortest_reach = flat.min((r * r - rho * rho).max(0.0).sqrt());
        HoleRegion {
            point: place.apply(Point3::new(0.0, 0.0, s.z)),
            axis: place.apply_direction(d),
            radius: rho,
            length: 0.5 * part.hub.outside_diameter() - shortest_reach,
        }
    });
    let axis = place.apply(Point3::origin());
    PrintSummary {
        orientation: place.orientation,
        groove_flank_deg: norm_zero(part.params.print.groove_flank.to_degrees()),
        flank_height: stack.flank,
        groove_bottom_width: stack.layers[2].top - stack.layers[2].bottom,
        height: place.height,
        axis_at: [norm_zero(axis.x), norm_zero(axis.y)],
        down_facing: overhang::down_facing(mesh, hole.as_ref()),
    }
}
