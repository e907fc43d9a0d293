//! The 2D geometry kernel: points, vectors, rotations, angles, lines, arcs, polygons and contours.
//!
//! Takes and gives millimetres and radians; no I/O. Every stage (solver, outline, rounding,
//! validation, part, exporters) uses these types and rules rather than its own copies. One
//! geometric idea per file, re-exported flat (`geom::Arc`, `geom::signed_area`):
//! - `point`: `Point2` and `Vec2` (different types, as in kurbo), cross product, normal, distance;
//! - `rotation`: `Rotation` (nalgebra's `UnitComplex`) and the clockwise/counter-clockwise
//!   constructors;
//! - `angle`: the one polar-angle convention (`angle_of`, (−π, π]) and the wraps into (−π, π]
//!   and [0, 2π);
//! - `line`: intercepts of a line through two points;
//! - `arc`: the one `Arc` type and the one tolerance → chord-count rule;
//! - `biarc`: a contour's sampled runs replaced by tangent-continuous arcs within a tolerance
//!   (`fit_arcs`, segments tagged `Trace`), its deviation measured both ways;
//! - `bspline`: the clamped cubic `BSpline` through sampled points (interpolation with Bessel's
//!   end derivatives; curves on one parameter list share their knots), its evaluation;
//! - `polygon`: signed area and orientation, clearance about O, bounds;
//! - `contour`: the one closed curve, `Contour<T>` (lines and bulge arcs, a tag per segment),
//!   its `Segment`s, area, flattening to a chord tolerance and the runs of a tag;
//! - `offset`: the one offset engine, a `Contour<T>` moved by a signed distance (lines
//!   shifted, arcs re-radiused, round joins, trims);
//! - `halfplane`: the one `HalfPlane` and the one routine that intersects a set of them (a
//!   convex polygon, or an open chain), the erosion of a convex polygon;
//! - `intersect`: where a line or a circle meets a circle;
//! - `pchip`: the monotone cubic through a table (`Pchip`), and its exact integral;
//! - `eps`: every comparison tolerance of the library, named by what it means (`eps::TOUCH`).

mod angle;
mod arc;
mod biarc;
pub mod bspline;
mod contour;
pub mod eps;
pub mod format;
pub mod halfplane;
pub(crate) mod hull;
mod intersect;
mod line;
mod offset;
mod pchip;
mod point;
mod polygon;
mod rotation;

pub use angle::{angle_of, signed_angle, wrap_pi, wrap_tau};
pub use arc::{Arc, MAX_CHORDS, chord_count};
pub use biarc::{ARC_SAMPLES, ArcFit, Trace, fit_arcs};
pub use contour::{Contour, Segment};
pub use halfplane::{HalfPlane, erode_convex};
pub use intersect::{circle_circle, line_circle};
pub use line::{polyline_distance, ray_line_distance, segment_distance, y_intercept};
pub use offset::{OffsetError, offset};
pub use pchip::{Pchip, PchipError};
pub use point::{Point2, Vec2, cross, dist, origin, perp};
pub use polygon::{bounds, clearance, contains, is_ccw, signed_area};
pub use rotation::{Rotation, rot_ccw, rot_cw, rotation_ccw, rotation_cw};

#[cfg(test)]
pub(crate) mod tests {
    /// Asserts |a − b| ≤ tol, printing both values and the difference.
    macro_rules! assert_near {
        ($a:expr, $b:expr, $tol:expr) => {{
            let (a, b, tol): (f64, f64, f64) = ($a, $b, $tol);
            assert!(
                (a - b).abs() <= tol,
                "assert_near failed: {} = {a:.12}, {} = {b:.12}, diff {:.3e} > tol {tol:.1e}",
                stringify!($a),
                stringify!($b),
                (a - b).abs()
            );
        }};
    }
    pub(crate) use assert_near;
}
