//! The independent rotation check (docs/method.md#rotation-check): the true length error of the
//! exported polygon from the cable model's sweep (`cable::sweep`), against the method's running
//! e_t.
//!
//! Takes the sweep and the profile; gives the `RotationCheck` (true error curve, peak,
//! agreement with the running e_t, pin swing, and `error_figures`) and its findings.

use super::{Check, Finding, Location, Severity};
use crate::cable::{self, CurvePoint, LiftOff, Sweep, WrapSpan, Wraps};
use crate::geom::Contour;
use crate::geom::eps;
use crate::model::Pin;
use crate::model::guide::{Guides, Sense};
use crate::profile::Profile;
use crate::profile::outline::Section;
use serde::Serialize;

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

/// The rotation check of `poly`: the cable swept over the range at `substeps` sub-steps per
/// solver step, and its error curve compared with the method's running e_t.
pub(crate) fn of(poly: &Contour<Section>, profile: &Profile, substeps: usize) -> RotationCheck {
    check(&sweep_of(poly, profile, substeps), profile)
}

/// The cable swept over `profile`'s range on `poly`.
pub(crate) fn sweep_of(poly: &Contour<Section>, profile: &Profile, substeps: usize) -> Sweep {
    cable::sweep(
        &poly.points,
        &profile.design,
        profile.options.steps,
        substeps,
    )
}

/// The error curve of a sweep and its comparison with the method's running e_t.
pub(crate) fn check(sweep: &Sweep, profile: &Profile) -> RotationCheck {
    {
        let r1 = profile.design.rate();
        let base = sweep.samples.first().map_or(0.0, |s| s.length);
        let curve: Vec<CurvePoint> = sweep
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
            .step_by(sweep.substeps)
            .fold(CurvePoint::default(), larger);
        let (mut max_disagreement, mut max_disagreement_step) = (0.0, 0);
        for step in &profile.steps {
            let Some(point) = curve.get(step.n * sweep.substeps) else {
                continue;
            };
            let d = (point.error - step.e_t).abs();
            if d.is_nan() || d > max_disagreement {
                max_disagreement = d;
                max_disagreement_step = step.n;
            }
        }
        let pin_swing = (
            swing(sweep.samples.iter().map(|s| s.directions.0)),
            swing(sweep.samples.iter().map(|s| s.directions.1)),
        );
        RotationCheck {
            wraps: if profile.design.guides.are_points() {
                None
            } else {
                Wraps::of(&sweep.samples, &profile.design.guides)
            },
            pin_swing,
            substeps: sweep.substeps,
            curve,
            peak,
            peak_at_steps,
            max_disagreement,
            max_disagreement_step,
            method_e_peak: profile.summary.errors.e_peak,
        }
    }
}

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
        let agree = check.max_disagreement <= eps::METHOD_AGREEMENT;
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
                    check.max_disagreement,
                    check.max_disagreement_step,
                    eps::METHOD_AGREEMENT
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
        if let Some(wrong) = wrong_side(lift, wraps, guides) {
            out.push(wrong);
            continue;
        }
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

/// The finding for a guide wrapped on the wrong side: the cable would lift off it at every
/// checked angle (its wrap in the spec's sense is negative over the whole range), so it turns
/// the other way round it; `None` for a lift-off over part of the range (a guide to move).
fn wrong_side(lift: &LiftOff, wraps: &Wraps, guides: &Guides) -> Option<Finding> {
    let (span, guide) = match lift.pin {
        Pin::F => (wraps.guide_f?, guides.f?),
        Pin::E => (wraps.guide_e?, guides.e?),
    };
    if span.max >= -eps::ANGLE_ROUNDING {
        return None;
    }
    let key = lift.pin.name().to_lowercase();
    let (other, turns) = match guide.sense {
        Sense::Cw => (Sense::Ccw, "counter-clockwise"),
        Sense::Ccw => (Sense::Cw, "clockwise"),
    };
    let sense_words = match guide.sense {
        Sense::Cw => "clockwise",
        Sense::Ccw => "counter-clockwise",
    };
    let run = match lift.pin {
        Pin::F => "arriving",
        Pin::E => "leaving",
    };
    Some(Finding {
        check: Check::Guides,
        severity: Severity::Error,
        message: format!(
            "guide {pin} is wrapped on the wrong side (pins.{key}.wrap: {sense}): the cable, \
             {run} travelling {travel:.3}° (pins.{key}.travel_deg), turns {turns} round it, so \
             wrapped {sense} its wrap would be {lo:.3}° to {hi:.3}° (negative at every angle: it \
             lifts off); write pins.{key}.wrap: {right}, or a pins.{key}.travel_deg the cable \
             turns {sense_words} onto",
            pin = lift.pin.name(),
            sense = guide.sense.word(),
            travel = guide.travel.to_degrees(),
            lo = span.min.to_degrees(),
            hi = span.max.to_degrees(),
            right = other.word(),
        ),
        location: Location::at_angle(lift.from),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::cable_path;
    use crate::geom::tests::assert_near;
    use crate::profile::outline;

    use crate::profile::paper_optimum_at as paper;

    /// docs/method.md#rotation-check: for the paper optimum the true error equals the running e_t
    /// at the step angles (to ~1e-10 mm) and has no larger excursion between steps.
    #[test]
    fn paper_optimum_agrees_with_the_running_error() {
        for steps in [90, 450] {
            let p = paper(steps);
            let poly = outline::close(&p).contour.flatten(0.005);
            let check = of(&poly, &p, 10);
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
        let poly = outline::close(&p).contour.flatten(0.005);
        let path = cable_path(&poly.points, &p.design, 0.0).expect("wraps");
        assert_eq!(path.e_contact, 0);
        // B itself, or P_1 when it lies exactly on line F B (a collinear tie).
        assert!(
            path.f_contact == 90 || path.f_contact == 91,
            "{}",
            path.f_contact
        );
        assert_near!(path.wrap[path.wrap.len() - 1].x, 36.0, 1e-12);
        let at_end = cable_path(&poly.points, &p.design, p.design.range).expect("wraps");
        // The last step's contact is A, on the +y axis after 90°.
        assert_eq!(at_end.f_contact, 180);
        assert_near!(at_end.wrap[0].x, 0.0, 1e-9);
        assert_near!(at_end.wrap[0].y, p.steps[89].y, 1e-9);
    }
}
