//! The cable's wraps with round guides over the joint range: on guide F, on the pulley and on
//! guide E, their spans, the totals at 0 and Θ (for the capstan ratio) and the lift-offs.
//!
//! Takes the guided sweep's samples (`rotation::SweepSample::wraps`); gives `Wraps`, which the
//! rotation check carries and the report and drawing show.

use super::SweepSample;
use crate::geom::eps;
use crate::geom::format::as_degrees;
use crate::model::Pin;
use crate::model::guide::Guides;
use serde::Serialize;

/// Smallest and largest of a wrap angle over the checked angles (radians; degrees in JSON).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WrapSpan {
    /// Smallest wrap (radians).
    #[serde(rename = "min_deg", serialize_with = "as_degrees")]
    pub min: f64,
    /// Largest wrap (radians).
    #[serde(rename = "max_deg", serialize_with = "as_degrees")]
    pub max: f64,
}

/// Joint angles where a guide's wrap would be negative: the cable lifts off it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LiftOff {
    /// Which guide.
    pub pin: Pin,
    /// First joint angle of the interval (radians).
    #[serde(rename = "from_deg", serialize_with = "as_degrees")]
    pub from: f64,
    /// Last joint angle of the interval (radians).
    #[serde(rename = "to_deg", serialize_with = "as_degrees")]
    pub to: f64,
    /// The most negative wrap in the interval.
    #[serde(rename = "least_wrap_deg", serialize_with = "as_degrees")]
    pub least_wrap: f64,
}

/// The cable's wraps with round guides: on guide F, on the pulley and on guide E (`None` for a
/// point pin), at θ = 0 and θ = Θ and over the range.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Wraps {
    /// On guide F (`None`: a point pin).
    pub guide_f: Option<WrapSpan>,
    /// On the pulley (clockwise).
    pub pulley: WrapSpan,
    /// On guide E.
    pub guide_e: Option<WrapSpan>,
    /// Total wrap (guides and pulley) at θ = 0 (radians; degrees in JSON).
    #[serde(rename = "total_at_start_deg", serialize_with = "as_degrees")]
    pub total_at_start: f64,
    /// Total wrap at θ = Θ (radians; degrees in JSON).
    #[serde(rename = "total_at_end_deg", serialize_with = "as_degrees")]
    /// Total wrap at θ = Θ.
    pub total_at_end: f64,
    /// Joint-angle ranges where the cable lifts off a guide.
    pub lift_off: Vec<LiftOff>,
}

impl Wraps {
    /// From the guided sweep's samples (`None` when no sample wrapped).
    pub(crate) fn of(samples: &[SweepSample], guides: &Guides) -> Option<Wraps> {
        let wrapped: Vec<(f64, [f64; 3])> = samples
            .iter()
            .filter_map(|s| Some((s.angle, s.wraps?)))
            .collect();
        let (first, last) = (wrapped.first()?, wrapped.last()?);
        let span = |k: usize| WrapSpan {
            min: wrapped.iter().fold(f64::INFINITY, |m, w| m.min(w.1[k])),
            max: wrapped.iter().fold(f64::NEG_INFINITY, |m, w| m.max(w.1[k])),
        };
        let mut lift_off = Vec::new();
        for (k, pin, has) in [
            (0, Pin::F, guides.f.is_some()),
            (2, Pin::E, guides.e.is_some()),
        ] {
            if !has {
                continue;
            }
            let mut run: Option<LiftOff> = None;
            for &(angle, w) in &wrapped {
                if w[k] < -eps::ANGLE_ROUNDING {
                    let r = run.get_or_insert(LiftOff {
                        pin,
                        from: angle,
                        to: angle,
                        least_wrap: w[k],
                    });
                    r.to = angle;
                    r.least_wrap = r.least_wrap.min(w[k]);
                } else if let Some(r) = run.take() {
                    lift_off.push(r);
                }
            }
            lift_off.extend(run);
        }
        Some(Wraps {
            guide_f: guides.f.map(|_| span(0)),
            pulley: span(1),
            guide_e: guides.e.map(|_| span(2)),
            total_at_start: first.1.iter().sum(),
            total_at_end: last.1.iter().sum(),
            lift_off,
        })
    }

    /// The capstan tension ratio e^(μ·total wrap) at θ = 0 and at θ = Θ.
    pub fn capstan(&self, friction: f64) -> (f64, f64) {
        (
            (friction * self.total_at_start).exp(),
            (friction * self.total_at_end).exp(),
        )
    }
}
