//! The independent rotation check (docs/method.md#rotation-check).
//!
//! Takes the exported polygon and the design; rotates the pulley clockwise over the joint range
//! in `substeps` sub-steps per solver step and, at each angle, lays the real cable: the tangent
//! from F to the convex hull, the hull chain between the two tangent points over the top, the
//! tangent to E. Its length plus r1·θ, less the same at θ = 0, is the true length error; at the
//! step angles it must equal the method's running e_t.
//!
//! The hull is built once in the body frame and the pins are rotated the other way; the tangent
//! points are walked on from the previous angle and the chain length comes from prefix sums, so
//! the sweep costs O(angles + vertices).
//!
//! Gives the `Sweep` (the cable's lay at every checked angle, which the contact and corner
//! checks read), the `RotationCheck` made from it (true error curve, peak, agreement with the
//! running e_t, pin swing, and `error_figures`) and its findings; `super::cables` lays the cable
//! at a few angles for drawings with this file's `lay`. Layout: the public figures, the sweep,
//! the check and its findings.

use super::hull::Hull;
use super::wrap;
pub use super::wraps::{LiftOff, WrapSpan, Wraps};
use super::{Check, Finding, Location, Severity, as_degrees};
use crate::geom::{Point2, cross, dist, rotation_ccw};
use crate::model::Design;
use crate::model::guide::Guides;
use crate::profile::Profile;
use crate::profile::outline::Polyline;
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

/// What the rotation check found (the curve and its figures).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct RotationCheck {
    /// Sub-steps per solver step (the check's angle step is Δθ / substeps).
    pub substeps: usize,
    /// The true length error at every checked angle, θ = 0 first.
    pub curve: Vec<CurvePoint>,
    /// The signed point of largest magnitude over the whole curve.
    pub peak: CurvePoint,
    /// The same over the solver's step angles only.
    pub peak_at_steps: CurvePoint,
    /// Largest |true error − e_t(n)| over the computed steps n.
    pub max_disagreement: f64,
    /// The step where it occurs (0 when no step was computed).
    pub max_disagreement_step: usize,
    /// The method's own e_peak, for comparison.
    pub method_e_peak: f64,
    /// How far the free span's direction turns over the joint range at F and at E (radians;
    /// degrees in JSON). The model takes the pins as points the cable passes through; a post
    /// or roller of radius r there would change the length by about r times this.
    #[serde(serialize_with = "swing_degrees")]
    pub pin_swing: (f64, f64),
    /// With round guides: the wrap angles over the range and the lift-offs (the report writes
    /// them at its top level).
    #[serde(skip)]
    pub wraps: Option<Wraps>,
}

fn swing_degrees<S: serde::Serializer>(v: &(f64, f64), s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeStruct;
    let mut out = s.serialize_struct("PinSwing", 2)?;
    out.serialize_field("f_deg", &super::norm_zero(v.0.to_degrees()))?;
    out.serialize_field("e_deg", &super::norm_zero(v.1.to_degrees()))?;
    out.end()
}

/// Largest minus smallest of the finite `angles`, followed continuously (no 2π jumps); 0 when
/// there are none.
fn swing(angles: impl Iterator<Item = f64>) -> f64 {
    let mut run: Option<(f64, f64, f64)> = None; // (last, min, max), unwrapped
    for a in angles.filter(|a| a.is_finite()) {
        run = Some(match run {
            None => (a, a, a),
            Some((last, lo, hi)) => {
                let next = last + crate::geom::wrap_pi(a - last);
                (next, lo.min(next), hi.max(next))
            }
        });
    }
    run.map_or(0.0, |(_, lo, hi)| hi - lo)
}

impl RotationCheck {
    /// Error figures from the check: e_peak over every checked angle, e_max_eq21 over the
    /// step-to-step increments and the final value, as docs/method.md#error-figures defines them
    /// for the method. They are the reported figures of the envelope method.
    pub fn error_figures(&self) -> crate::profile::ErrorFigures {
        let larger = crate::profile::larger_magnitude;
        let at_steps: Vec<f64> = self
            .curve
            .iter()
            .step_by(self.substeps.max(1))
            .map(|p| p.error)
            .collect();
        let e_final = self.curve.last().map_or(0.0, |p| p.error);
        let max_step = at_steps.windows(2).map(|w| w[1] - w[0]).fold(0.0, larger);
        crate::profile::ErrorFigures {
            e_peak: self.peak.error,
            e_max_eq21: larger(max_step, e_final),
            e_final,
        }
    }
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
pub(crate) struct Sample {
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
    pub samples: Vec<Sample>,
    pub substeps: usize,
}

/// Hull positions of the two tangent points, kept from one angle to the next.
#[derive(Clone, Copy, Default)]
pub(super) struct Cursor {
    pub(super) f: usize,
    pub(super) e: usize,
}

/// Lays the cable from `f` over the hull to `e` (both in the body frame).
pub(super) fn lay(hull: &Hull, f: Point2, e: Point2, cursor: &mut Cursor) -> (Lay, f64) {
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
fn angles(profile: &Profile, substeps: usize) -> impl Iterator<Item = f64> {
    let steps = profile.options.steps.max(1);
    let dtheta = profile.design.turn() / steps as f64;
    (0..=steps * substeps).map(move |i| {
        if i % substeps == 0 {
            (i / substeps) as f64 * dtheta
        } else {
            i as f64 * dtheta / substeps as f64
        }
    })
}

/// Rotates the polygon over the joint range and lays the cable at every angle.
pub(crate) fn sweep(poly: &Polyline, profile: &Profile, substeps: usize) -> Sweep {
    let substeps = substeps.max(1);
    let hull = Hull::new(&poly.vertices);
    let design = &profile.design;
    if !design.guides.are_points() {
        return guided_sweep(&hull, design, angles(profile, substeps), substeps);
    }
    let mut cursor = Cursor::default();
    let mut samples = Vec::with_capacity(profile.options.steps * substeps + 1);
    for (i, angle) in angles(profile, substeps).enumerate() {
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
        samples.push(Sample {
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
/// `super::wrap`); the samples carry the wrap angles.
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
                wrap::GuidedLay::Wrapped(w) => Sample {
                    angle,
                    lay: Lay::Wrapped {
                        f: hull.source[w.f],
                        e: hull.source[w.e],
                    },
                    length: w.length,
                    directions: (w.psi_f - angle, w.psi_e - angle),
                    wraps: Some([w.wrap_f, w.wrap_pulley, w.wrap_e]),
                },
                wrap::GuidedLay::Straight => Sample {
                    angle,
                    lay: Lay::Straight,
                    length: straight,
                    directions: (f64::NAN, f64::NAN),
                    wraps: None,
                },
                wrap::GuidedLay::Inside { f_side } => Sample {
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

pub(super) fn nearest(hull: &Hull, x: Point2) -> usize {
    (0..hull.len())
        .min_by(|&a, &b| dist(hull.points[a], x).total_cmp(&dist(hull.points[b], x)))
        .unwrap_or(0)
}

impl Sweep {
    /// The error curve and its comparison with the method's running e_t.
    pub fn check(&self, profile: &Profile) -> RotationCheck {
        let r1 = profile.design.rate();
        let base = self.samples.first().map_or(0.0, |s| s.length);
        let curve: Vec<CurvePoint> = self
            .samples
            .iter()
            .map(|s| CurvePoint {
                angle: s.angle,
                error: s.length + r1 * s.angle - base,
            })
            .collect();
        let larger =
            |a: CurvePoint, b: &CurvePoint| if b.error.abs() > a.error.abs() { *b } else { a };
        let peak = curve.iter().fold(CurvePoint::default(), larger);
        let peak_at_steps = curve
            .iter()
            .step_by(self.substeps)
            .fold(CurvePoint::default(), larger);
        let (mut max_disagreement, mut max_disagreement_step) = (0.0, 0);
        for step in &profile.steps {
            let Some(point) = curve.get(step.n * self.substeps) else {
                continue;
            };
            let d = (point.error - step.e_t).abs();
            if d.is_nan() || d > max_disagreement {
                max_disagreement = d;
                max_disagreement_step = step.n;
            }
        }
        let pin_swing = (
            swing(self.samples.iter().map(|s| s.directions.0)),
            swing(self.samples.iter().map(|s| s.directions.1)),
        );
        RotationCheck {
            wraps: if profile.design.guides.are_points() {
                None
            } else {
                Wraps::of(&self.samples, &profile.design.guides)
            },
            pin_swing,
            substeps: self.substeps,
            curve,
            peak,
            peak_at_steps,
            max_disagreement,
            max_disagreement_step,
            method_e_peak: profile.summary.errors.e_peak,
        }
    }
}

/// Above this the method's bookkeeping does not describe the profile it produced (mm).
pub(crate) const AGREEMENT_TOLERANCE: f64 = 1e-6;

/// Findings of the rotation check: the figures as info, a disagreement as a warning. When the
/// step record does not describe the exported outline (`other_record` names it: the envelope
/// method's design law, or the sharp outline of a rounded one), the reported figures are the
/// check's own and the disagreement is only a note.
pub(crate) fn findings(
    check: &RotationCheck,
    steps_done: usize,
    other_record: Option<&str>,
    guides: &Guides,
) -> Vec<Finding> {
    let mut out = vec![Finding {
        check: Check::Rotation,
        severity: Severity::Info,
        message: format!(
            "true length error peaks at {:+.6} mm at {:.3}° ({} angles, {} per step); at the step \
             angles {:+.6} mm; the method's e_peak is {:+.6} mm",
            check.peak.error,
            check.peak.angle.to_degrees(),
            check.curve.len(),
            check.substeps,
            check.peak_at_steps.error,
            check.method_e_peak,
        ),
        location: Location::at_angle(check.peak.angle),
    }];
    out.extend(pin_swing_findings(check, guides));
    if let (true, Some(record)) = (steps_done > 0, other_record) {
        out.push(Finding {
            check: Check::Rotation,
            severity: Severity::Info,
            message: format!(
                "{record} differs from the true length change by at most {:.6} mm (step {}); the \
                 reported error figures are the true ones",
                check.max_disagreement, check.max_disagreement_step
            ),
            location: Location::at_step(check.max_disagreement_step),
        });
    } else if steps_done > 0 {
        let agree = check.max_disagreement <= AGREEMENT_TOLERANCE;
        out.push(Finding {
            check: Check::Rotation,
            severity: if agree {
                Severity::Info
            } else {
                Severity::Warning
            },
            message: if agree {
                format!(
                    "the method's running e_t agrees with the true length change within {:.1e} mm \
                     at all {steps_done} step angles",
                    check.max_disagreement
                )
            } else {
                format!(
                    "the method's running e_t differs from the true length change by {:.6} mm at \
                     step {} (more than {:.0e} mm): its error figures do not describe this profile",
                    check.max_disagreement, check.max_disagreement_step, AGREEMENT_TOLERANCE
                )
            },
            location: Location::at_step(check.max_disagreement_step),
        });
    }
    out
}

/// How far the cable's direction turns at the pins. With point pins the figures take F and E
/// as points the cable passes through (eyelets), and a post of radius r there would change the
/// length by about r times that turn: a note. With round guides the wraps are in the figures:
/// a note with the wrap ranges, and an error for every angle range where a guide's wrap would
/// be negative (the cable lifts off it).
fn pin_swing_findings(check: &RotationCheck, guides: &Guides) -> Vec<Finding> {
    let (f, e) = check.pin_swing;
    let words = format!(
        "over the joint range the cable's direction turns {:.2}° at F and {:.2}° at E",
        f.to_degrees(),
        e.to_degrees()
    );
    let note = |message| Finding {
        check: Check::Rotation,
        severity: Severity::Info,
        message,
        location: Location::default(),
    };
    let Some(wraps) = &check.wraps else {
        if guides.are_points() {
            return vec![note(format!(
                "{words}; the figures take F and E as points the cable passes through \
                 (eyelets): posts or rollers of radius r there would change the length by up to \
                 about {:.4}·r",
                f + e
            ))];
        }
        return Vec::new();
    };
    let span = |s: &WrapSpan| format!("{:.2}–{:.2}°", s.min.to_degrees(), s.max.to_degrees());
    let mut out = vec![note(format!(
        "{words}; the cable wraps the round guides and the figures include it: guide F {}, \
         pulley {}, guide E {}",
        wraps.guide_f.as_ref().map_or("— (a point)".into(), span),
        span(&wraps.pulley),
        wraps.guide_e.as_ref().map_or("— (a point)".into(), span),
    ))];
    for lift in &wraps.lift_off {
        out.push(Finding {
            check: Check::Rotation,
            severity: Severity::Error,
            message: format!(
                "the cable lifts off guide {} from {:.3}° to {:.3}°: its wrap there would be \
                 {:.3}° (negative), so the guide no longer leads it; move the guide, or wrap it \
                 the other way (pins.{}.wrap) with a matching travel_deg",
                lift.pin.name(),
                lift.from.to_degrees(),
                lift.to.to_degrees(),
                lift.least_wrap.to_degrees(),
                lift.pin.name().to_lowercase()
            ),
            location: Location::at_angle(lift.from),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::cables::cable_path;
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::profile::outline;

    use crate::profile::paper_optimum_at as paper;

    /// docs/method.md#rotation-check: for the paper optimum the true error equals the running e_t
    /// at the step angles (to ~1e-10 mm) and has no larger excursion between steps.
    #[test]
    fn paper_optimum_agrees_with_the_running_error() {
        for steps in [90, 450] {
            let p = paper(steps);
            let poly = outline::close(&p).polyline(0.005);
            let check = sweep(&poly, &p, 10).check(&p);
            assert_eq!(check.curve.len(), steps * 10 + 1);
            assert!(
                check.max_disagreement <= 1e-8,
                "N = {steps}: {:.3e} mm at step {}",
                check.max_disagreement,
                check.max_disagreement_step
            );
            assert_near!(check.peak_at_steps.error, p.summary.errors.e_peak, 1e-8);
            assert!(check.peak.error.abs() <= check.peak_at_steps.error.abs() + 1e-6);
            assert_near!(check.curve[0].error, 0.0, 0.0);
        }
    }

    #[test]
    fn cable_touches_b_and_c_at_rest() {
        let p = paper(90);
        let poly = outline::close(&p).polyline(0.005);
        let path = cable_path(&poly, &p.design, 0.0).expect("wraps");
        assert_eq!(path.e_contact, 0);
        // B itself, or P_1 when it lies exactly on line F B (a collinear tie).
        assert!(
            path.f_contact == 90 || path.f_contact == 91,
            "{}",
            path.f_contact
        );
        assert_near!(path.wrap[path.wrap.len() - 1].x, 36.0, 1e-12);
        let at_end = cable_path(&poly, &p.design, p.design.range).expect("wraps");
        // The last step's contact is A, on the +y axis after 90°.
        assert_eq!(at_end.f_contact, 180);
        assert_near!(at_end.wrap[0].x, 0.0, 1e-9);
        assert_near!(at_end.wrap[0].y, p.steps[89].y, 1e-9);
    }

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
