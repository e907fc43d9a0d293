//! The independent rotation check of a spool pulley as exported: the real cable laid on the
//! polygon at every angle, and the length, tension and torque it gives against the law.
//!
//! Takes the exported polygon, the anchor's vertex and the law; gives a `SpoolCheck`: the
//! samples (θ, ℓ(θ) − ℓ(0), moment arm, tension, torque, target) at `per_step` angles per
//! solver step, and the peaks of the length error (ℓ − ℓ(0)) − (x − x0) and of the torque error
//! τ − τ*, with τ = k·(x0 + ℓ − ℓ(0))·p. It reads only the polygon and S (through
//! `cable::spool`), never the synthesis's lines, so it measures the part that is cut.

use super::SpoolError;
use crate::cable::lay::FixedPin;
use crate::cable::spool::{Wound, wind_all};
use crate::geom::hull::Hull;
use crate::geom::{Point2, dist};
use crate::model::law::SpoolLaw;

/// The cable at one angle of the check.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindSample {
    /// θ (rad).
    pub theta: f64,
    /// ℓ(θ) − ℓ(0) (mm): what the spring is stretched by since θ = 0.
    pub length: f64,
    /// The free line's moment arm about O (mm).
    pub moment_arm: f64,
    /// The spring's tension k·(x0 + ℓ − ℓ(0)) (N).
    pub tension: f64,
    /// Tension × moment arm (N·mm).
    pub torque: f64,
    /// τ*(θ) (N·mm).
    pub target: f64,
    /// The law's x(θ) − x0 (mm).
    pub target_length: f64,
    /// Turn of the cable on S (rad; 0 for an eyelet).
    pub wrap_s: f64,
}

/// The check's result.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoolCheck {
    /// Every angle, θ from 0 to Θ.
    pub samples: Vec<WindSample>,
    /// Largest |τ − τ*| (N·mm) and where (rad).
    pub torque_error: (f64, f64),
    /// Largest |τ*| (N·mm): what the torque error is a share of.
    pub target_peak: f64,
    /// Largest |(ℓ − ℓ(0)) − (x − x0)| (mm) and where (rad).
    pub length_error: (f64, f64),
    /// The cable's contact stays on the wound part: the largest distance from the anchor,
    /// counter-clockwise along the hull, past the wound part's end (mm; 0 when it stays on).
    pub past_wound_end: f64,
}

impl SpoolCheck {
    /// The torque error as a percentage of the target's peak.
    pub fn torque_error_percent(&self) -> f64 {
        100.0 * self.torque_error.0 / self.target_peak
    }

    /// What the check finds wrong with the part, in words: a torque error above
    /// `max_percent` of the target's peak, the cable leaving from the closure instead of the
    /// wound part, or lifting off a round S. Empty when it passes.
    pub fn problems(&self, max_percent: f64) -> Vec<String> {
        let mut out = Vec::new();
        let share = self.torque_error_percent();
        // A NaN share (no target) fails too.
        if share.is_nan() || share > max_percent {
            out.push(format!(
                "the torque error {:.4} % of the target's peak (at θ = {:.3}°) is above law.max_torque_error_percent {max_percent}",
                self.torque_error_percent(),
                self.torque_error.1.to_degrees()
            ));
        }
        if self.past_wound_end > PAST_END_TOLERANCE {
            out.push(format!(
                "the cable leaves the outline {:.6} mm past the wound part's end: it bears on the closure",
                self.past_wound_end
            ));
        }
        if let Some(s) = self.samples.iter().find(|s| s.wrap_s < 0.0) {
            out.push(format!(
                "the cable lifts off guide S at θ = {:.3}° (its turn there is {:.3}°): turn S's far run (travel_deg) or its wrap sense",
                s.theta.to_degrees(),
                s.wrap_s.to_degrees()
            ));
        }
        out
    }
}

/// How far past the wound part's end the contact may sit (mm): the end point itself, to
/// rounding.
const PAST_END_TOLERANCE: f64 = 1e-6;

/// Lays the cable on `polygon` (anchored at vertex `anchor`) at `per_step` angles per step of
/// `law` and compares it with the law. `wound_length` is the wound part's length (mm): the
/// cable must not wind farther.
pub fn check(
    polygon: &[Point2],
    anchor: usize,
    wound_length: f64,
    law: &SpoolLaw,
    per_step: usize,
) -> Result<SpoolCheck, SpoolError> {
    let hull = Hull::new(polygon);
    let hull_anchor = hull_index(&hull, polygon[anchor]).ok_or(SpoolError::AnchorLost)?;
    let s = FixedPin {
        centre: law.guide.at,
        guide: law.guide.guide,
    };
    let count = law.steps.max(1) * per_step.max(1);
    let angles: Vec<f64> = (0..=count)
        .map(|i| law.range * i as f64 / count as f64)
        .collect();
    let laid = wind_all(&hull, &s, hull_anchor, angles.iter().copied());
    let mut wound = Vec::with_capacity(laid.len());
    for (theta, w) in angles.iter().zip(laid) {
        wound.push(w.ok_or(SpoolError::NoTangent { theta: *theta })?);
    }
    Ok(compare(law, &angles, &wound, wound_length))
}

fn hull_index(hull: &Hull, p: Point2) -> Option<usize> {
    (0..hull.len()).find(|&i| dist(hull.points[i], p) <= crate::geom::eps::ZERO_LENGTH)
}

/// The samples and their error peaks.
fn compare(law: &SpoolLaw, angles: &[f64], wound: &[Wound], end_chain: f64) -> SpoolCheck {
    let k = law.spring.stiffness;
    let x0 = law.initial_extension();
    let base = wound[0].length;
    let samples: Vec<WindSample> = angles
        .iter()
        .zip(wound)
        .map(|(&theta, w)| {
            let length = w.length - base;
            let tension = k * (x0 + length);
            let target = law.at(theta).map_or(f64::NAN, |p| p.extension - x0);
            WindSample {
                theta,
                length,
                moment_arm: w.moment_arm,
                tension,
                torque: tension * w.moment_arm,
                target: law.target.torque(theta),
                target_length: target,
                wrap_s: w.wrap_s,
            }
        })
        .collect();
    let peak = |f: &dyn Fn(&WindSample) -> f64| {
        samples
            .iter()
            .map(|s| (f(s).abs(), s.theta))
            .fold((0.0, 0.0), |m, x| if x.0 > m.0 { x } else { m })
    };
    SpoolCheck {
        torque_error: peak(&|s| s.torque - s.target),
        target_peak: peak(&|s| s.target).0,
        length_error: peak(&|s| s.length - s.target_length),
        past_wound_end: wound
            .iter()
            .map(|w| w.wound - end_chain)
            .fold(0.0f64, f64::max),
        samples,
    }
}
