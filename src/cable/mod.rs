//! The cable model: how a taut cable lies from pin F over the turning pulley to pin E
//! (docs/method.md#rotation-check; PHYSICS.md "Guides").
//!
//! Takes the exported polygon (its vertices, body frame) and the design; rotates the pulley
//! clockwise over the pulley's turn in `substeps` sub-steps per solver step and, at each
//! angle, lays the real cable: the tangent from F to the convex hull (`geom::hull`), the hull
//! chain between the two tangent points over the top, the tangent to E. With round guides the
//! cable wraps each guide circle (`wrap`). Gives the `Sweep` (the lay at every angle, which the
//! checks read and the rotation check turns into the true error curve), the wraps over the range
//! (`wraps`) and the cable's path at a few angles for drawings (`paths`).
//!
//! The hull is built once in the body frame and the pins are rotated the other way; the tangent
//! points are walked on from the previous angle and the chain length comes from prefix sums, so
//! the sweep costs O(angles + vertices).

pub mod paths;
pub(crate) mod wrap;
pub mod wraps;

pub use paths::{CableAt, CablePath, GuideArc, cable_path, cable_paths};
pub use wraps::{LiftOff, WrapSpan, Wraps};

use crate::geom::format::as_degrees;
use crate::geom::hull::Hull;
use crate::geom::{Point2, cross, dist, rotation_ccw};
use crate::model::Design;
use serde::Serialize;

/// One pin of the cable route.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Pin {
    /// The incoming side, before Arc AB.
    F,
    /// The outgoing side, after Arc BC.
    E,
}

impl Pin {
    /// "F" or "E".
    pub fn name(self) -> &'static str {
        match self {
            Pin::F => "F",
            Pin::E => "E",
        }
    }
}

/// The true length error at one angle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CurvePoint {
    /// Joint angle θ (radians; degrees in JSON).
    #[serde(rename = "angle_deg", serialize_with = "as_degrees")]
    pub angle: f64,
    /// Cable length + r1·θ, less its value at θ = 0 (mm; > 0 is longer).
    pub error: f64,
}

/// How the cable lies at one angle; contacts are polygon vertex indices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Lay {
    Wrapped {
        f: usize,
        e: usize,
    },
    /// The straight line F → E misses the pulley.
    Straight,
    /// The pin is inside the pulley's hull: no cable path.
    PinInside(Pin),
}

/// One checked angle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SweepSample {
    pub angle: f64,
    pub lay: Lay,
    /// Directions (world frame, radians) of the free spans at F (pin → pulley) and at E
    /// (pulley → pin); NaN when the cable does not wrap.
    pub directions: (f64, f64),
    /// Cable length without r1·θ (mm); the straight F–E distance when there is no path.
    pub length: f64,
    /// With round guides: the cable's turns on guide F, on the pulley and on guide E (radians;
    /// a negative guide turn is a lift-off). `None` for point pins or no wrapped path.
    pub wraps: Option<[f64; 3]>,
}

/// The full sweep: every sample and the hull it was laid on.
pub(crate) struct Sweep {
    pub samples: Vec<SweepSample>,
    pub substeps: usize,
}

/// Hull positions of the two tangent points, kept from one angle to the next.
#[derive(Clone, Copy, Default)]
pub(crate) struct Cursor {
    pub(crate) f: usize,
    pub(crate) e: usize,
}

/// Lays the cable from `f` over the hull to `e` (both in the body frame).
pub(crate) fn lay(hull: &Hull, f: Point2, e: Point2, cursor: &mut Cursor) -> (Lay, f64) {
    let straight = dist(f, e);
    let Some(tf) = hull.tangent_from(f, cursor.f) else {
        return (Lay::PinInside(Pin::F), straight);
    };
    let Some(te) = hull.tangent_to(e, cursor.e) else {
        return (Lay::PinInside(Pin::E), straight);
    };
    *cursor = Cursor { f: tf, e: te };
    // The cable is routed over the top (the pulley on its right); it wraps unless the straight
    // line F → E already has the whole pulley on its right.
    if cross(e - f, hull.points[tf] - f) <= 0.0 {
        return (Lay::Straight, straight);
    }
    let length = dist(f, hull.points[tf]) + hull.chain(te, tf) + dist(hull.points[te], e);
    let lay = Lay::Wrapped {
        f: hull.source[tf],
        e: hull.source[te],
    };
    (lay, length)
}

/// The pulley angles of the check: `substeps` per solver step over [0, kΘ]; step angles are computed
/// exactly as the solver does (n·Δθ) so that the comparison is not blurred by rounding.
fn angles(design: &Design, steps: usize, substeps: usize) -> impl Iterator<Item = f64> {
    let steps = steps.max(1);
    let dtheta = design.turn() / steps as f64;
    (0..=steps * substeps).map(move |i| {
        if i % substeps == 0 {
            (i / substeps) as f64 * dtheta
        } else {
            i as f64 * dtheta / substeps as f64
        }
    })
}

/// Rotates the polygon (`vertices`, body frame) over the pulley's turn in `steps` solver steps of
/// `substeps` sub-steps each and lays the cable at every angle.
pub(crate) fn sweep(vertices: &[Point2], design: &Design, steps: usize, substeps: usize) -> Sweep {
    let substeps = substeps.max(1);
    let hull = Hull::new(vertices);
    if !design.guides.are_points() {
        return guided_sweep(&hull, design, angles(design, steps, substeps), substeps);
    }
    let mut cursor = Cursor::default();
    let mut samples = Vec::with_capacity(steps * substeps + 1);
    for (i, angle) in angles(design, steps, substeps).enumerate() {
        let rot = rotation_ccw(angle);
        let (f, e) = (rot * design.f, rot * design.e);
        if i == 0 {
            // Start the walk from the nearest hull vertices; any start gives the same tangent.
            cursor = Cursor {
                f: nearest(&hull, f),
                e: nearest(&hull, e),
            };
        }
        let (lay, length) = lay(&hull, f, e, &mut cursor);
        let directions = match lay {
            Lay::Wrapped { .. } => {
                let world = |v: crate::geom::Vec2| v.y.atan2(v.x) - angle;
                (
                    world(hull.points[cursor.f] - f),
                    world(e - hull.points[cursor.e]),
                )
            }
            _ => (f64::NAN, f64::NAN),
        };
        samples.push(SweepSample {
            angle,
            lay,
            length,
            directions,
            wraps: None,
        });
    }
    Sweep { samples, substeps }
}

/// The sweep with round guides: the cable wraps each guide circle (wrap model of
/// `wrap`); the samples carry the wrap angles.
fn guided_sweep(
    hull: &Hull,
    design: &Design,
    angles: impl Iterator<Item = f64>,
    substeps: usize,
) -> Sweep {
    let (f, e) = (
        wrap::FixedPin::of(design, true),
        wrap::FixedPin::of(design, false),
    );
    let samples = wrap::lay_all(hull, &f, &e, angles)
        .into_iter()
        .map(|(angle, guided)| {
            let straight = (f.at(angle).circle.centre - e.at(angle).circle.centre).norm();
            match guided {
                wrap::GuidedLay::Wrapped(w) => SweepSample {
                    angle,
                    lay: Lay::Wrapped {
                        f: hull.source[w.f],
                        e: hull.source[w.e],
                    },
                    length: w.length,
                    directions: (w.psi_f - angle, w.psi_e - angle),
                    wraps: Some([w.wrap_f, w.wrap_pulley, w.wrap_e]),
                },
                wrap::GuidedLay::Straight => SweepSample {
                    angle,
                    lay: Lay::Straight,
                    length: straight,
                    directions: (f64::NAN, f64::NAN),
                    wraps: None,
                },
                wrap::GuidedLay::Inside { f_side } => SweepSample {
                    angle,
                    lay: Lay::PinInside(if f_side { Pin::F } else { Pin::E }),
                    length: straight,
                    directions: (f64::NAN, f64::NAN),
                    wraps: None,
                },
            }
        })
        .collect();
    Sweep { samples, substeps }
}

pub(crate) fn nearest(hull: &Hull, x: Point2) -> usize {
    (0..hull.len())
        .min_by(|&a, &b| dist(hull.points[a], x).total_cmp(&dist(hull.points[b], x)))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// A pulley that looks the same after the rotation leaves the cable as it was: only r1·θ
    /// remains. A regular 720-gon turned by whole vertex pitches is exactly such a pulley.
    #[test]
    fn symmetric_pulley_leaves_only_the_joint_pulley() {
        let design = Design::paper_optimum();
        let n = 720;
        let pitch = std::f64::consts::TAU / n as f64;
        let polygon: Vec<Point2> = (0..n)
            .map(|k| {
                let a = k as f64 * pitch;
                Point2::new(30.0 * a.cos(), 30.0 * a.sin())
            })
            .collect();
        let hull = Hull::new(&polygon);
        assert_eq!(hull.len(), n);
        let mut cursor = Cursor::default();
        let (lay0, l0) = lay(&hull, design.f, design.e, &mut cursor);
        assert!(matches!(lay0, Lay::Wrapped { .. }));
        for k in [1, 7, 90, 180] {
            let rot = rotation_ccw(k as f64 * pitch);
            let (_, l) = lay(&hull, rot * design.f, rot * design.e, &mut cursor);
            assert_near!(l, l0, 1e-9);
        }
    }

    #[test]
    fn pin_inside_and_straight_cable_are_told() {
        let square = [
            Point2::new(-1.0, -1.0),
            Point2::new(1.0, -1.0),
            Point2::new(1.0, 1.0),
            Point2::new(-1.0, 1.0),
        ];
        let hull = Hull::new(&square);
        let mut cursor = Cursor::default();
        let inside = lay(
            &hull,
            Point2::new(0.5, 0.0),
            Point2::new(5.0, -5.0),
            &mut cursor,
        );
        assert_eq!(inside.0, Lay::PinInside(Pin::F));
        // F and E both above the square: the cable, routed over the top, runs straight.
        let (f, e) = (Point2::new(-5.0, 3.0), Point2::new(5.0, 3.0));
        let straight = lay(&hull, f, e, &mut cursor);
        assert_eq!(straight.0, Lay::Straight);
        assert_near!(straight.1, 10.0, 1e-12);
    }
}
