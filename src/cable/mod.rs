//! The cable model: how a taut cable lies from pin F over the turning pulley to pin E
//! (docs/method.md#rotation-check; PHYSICS.md "Guides").
//!
//! Takes the exported polygon (its vertices, body frame) and the design; rotates the pulley
//! clockwise over the pulley's turn in `substeps` sub-steps per solver step and, at each
//! angle, lays the real cable: the tangent from F to the convex hull (`geom::hull`), the hull
//! chain between the two tangent points over the top, the tangent to E. With round guides the
//! cable wraps each guide circle (`lay`, which treats a point pin as a guide of radius 0). Gives the `Sweep` (the lay at every angle, which the
//! checks read and the rotation check turns into the true error curve), the wraps over the range
//! (`wraps`) and the cable's path at a few angles for drawings (`paths`).
//!
//! The hull is built once in the body frame and the pins are rotated the other way; the tangent
//! points are walked on from the previous angle and the chain length comes from prefix sums, so
//! the sweep costs O(angles + vertices).

pub(crate) mod lay;
pub mod paths;
pub(crate) mod spool;
pub mod wraps;

pub use paths::{CableAt, CablePath, GuideArc, cable_path, cable_paths};
pub use wraps::{LiftOff, WrapSpan, Wraps};

use crate::geom::format::as_degrees;
use crate::geom::hull::Hull;
use crate::geom::{Point2, dist};
use crate::model::{Design, Pin};
use lay::{FixedPin, Laid};
use serde::Serialize;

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
#[derive(Clone, Debug)]
pub(crate) struct Sweep {
    pub samples: Vec<SweepSample>,
    pub substeps: usize,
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
/// `substeps` sub-steps each and lays the cable at every angle (`lay`, point pins and round
/// guides alike). The samples carry the guides' wraps when the design has round guides.
pub(crate) fn sweep(vertices: &[Point2], design: &Design, steps: usize, substeps: usize) -> Sweep {
    let substeps = substeps.max(1);
    let hull = Hull::new(vertices);
    let (f, e) = FixedPin::pair(design);
    let guided = !design.guides.are_points();
    let samples = lay::lay_all(&hull, &f, &e, angles(design, steps, substeps))
        .into_iter()
        .map(|(angle, laid)| sample(&hull, (&f, &e), angle, laid, guided))
        .collect();
    Sweep { samples, substeps }
}

/// One sweep sample from the cable laid at `angle`.
fn sample(
    hull: &Hull,
    (f, e): (&FixedPin, &FixedPin),
    angle: f64,
    laid: Laid,
    guided: bool,
) -> SweepSample {
    let unwrapped = |lay: Lay| SweepSample {
        angle,
        lay,
        length: dist(f.at(angle).circle.centre, e.at(angle).circle.centre),
        directions: (f64::NAN, f64::NAN),
        wraps: None,
    };
    match laid {
        Laid::Wrapped(w) => SweepSample {
            angle,
            lay: Lay::Wrapped {
                f: hull.source[w.f],
                e: hull.source[w.e],
            },
            length: w.length,
            directions: (w.psi_f() - angle, w.psi_e() - angle),
            wraps: guided.then_some([w.wrap_f, w.wrap_pulley, w.wrap_e]),
        },
        Laid::Straight => unwrapped(Lay::Straight),
        Laid::Inside(pin) => unwrapped(Lay::PinInside(pin)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::rotation_ccw;
    use crate::geom::tests::assert_near;

    /// The cable laid at each angle of `angles` on `vertices` between point pins `f` and `e`
    /// (fixed frame).
    fn laid(vertices: &[Point2], f: Point2, e: Point2, angles: &[f64]) -> Vec<Laid> {
        let pin = |centre| FixedPin {
            centre,
            guide: None,
        };
        let hull = Hull::new(vertices);
        lay::lay_all(&hull, &pin(f), &pin(e), angles.iter().copied())
            .into_iter()
            .map(|(_, laid)| laid)
            .collect()
    }

    /// A pulley that looks the same after the rotation leaves the cable as it was: only r1·θ
    /// remains. A regular 720-gon turned by whole vertex pitches is exactly such a pulley.
    #[test]
    fn symmetric_pulley_leaves_only_the_joint_pulley() {
        let design = Design::paper_optimum();
        let n = 720;
        let pitch = std::f64::consts::TAU / n as f64;
        let polygon: Vec<Point2> = (0..n)
            .map(|k| rotation_ccw(k as f64 * pitch) * Point2::new(30.0, 0.0))
            .collect();
        assert_eq!(Hull::new(&polygon).len(), n);
        let angles: Vec<f64> = [0, 1, 7, 90, 180].map(|k| k as f64 * pitch).to_vec();
        let lays = laid(&polygon, design.f, design.e, &angles);
        let Laid::Wrapped(first) = lays[0] else {
            panic!("the cable wraps the 720-gon: {:?}", lays[0]);
        };
        for l in &lays[1..] {
            let Laid::Wrapped(w) = l else {
                panic!("the cable wraps the 720-gon: {l:?}");
            };
            assert_near!(w.length, first.length, 1e-9);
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
        let inside = laid(
            &square,
            Point2::new(0.5, 0.0),
            Point2::new(5.0, -5.0),
            &[0.0],
        );
        assert_eq!(inside[0], Laid::Inside(Pin::F));
        // F and E both above the square: the cable, routed over the top, runs straight.
        let straight = laid(
            &square,
            Point2::new(-5.0, 3.0),
            Point2::new(5.0, 3.0),
            &[0.0],
        );
        assert_eq!(straight[0], Laid::Straight);
        // Wrapped over the top from the left to below the right: 1 + 2 + 2 + 1 on the square
        // (the chain from (-1, 1) over (1, 1) to (1, -1)) plus the free spans |(-5, 1) (-1, 1)|
        // = 4 and |(1, -1) (1, -5)| = 4.
        let over = laid(
            &square,
            Point2::new(-5.0, 1.0),
            Point2::new(1.0, -5.0),
            &[0.0],
        );
        let Laid::Wrapped(w) = over[0] else {
            panic!("wraps: {:?}", over[0]);
        };
        assert_near!(w.length, 4.0 + 4.0 + 4.0, 1e-12);
    }
}
