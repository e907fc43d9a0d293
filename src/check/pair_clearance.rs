//! Clearance between the two cables of a pair and each other's pins.
//!
//! The two grooves lie one above the other, so the cables run in parallel planes a groove pitch
//! apart and never meet; a pin (an eyelet's or a post's axis, parallel to the shaft) may still
//! stand in the other cable's way. Takes both cables' outlines and designs (the partner's as its
//! standard problem, `analysis::pair_transform`) and the part parameters; lays each cable over the range
//! (`crate::cable::cable_path`; the partner's as the mirrored standard cable at Θ − θ) and gives,
//! for each pin, the least distance in projection from its centre to the other cable, against
//! what it needs: half the post diameter (0 for an eyelet) + the cable radius + the clearance.

use crate::cable::CablePath;
use crate::check::{Check, Finding, Location, Severity};
use crate::geom::{Contour, Point2, polyline_distance};
use crate::model::partner::mirror;
use crate::model::{Design, PartParams};
use crate::profile::outline::Section;

/// Angles laid over the range, ends included.
pub const SAMPLES: usize = 91;

/// One pin's least distance to the other cable.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PinToCable {
    /// "F", "E" (the first cable's pins) or "partner F", "partner E".
    pub pin: &'static str,
    /// Least distance from the pin's centre to the other cable's centre line (mm).
    pub least: f64,
    /// At the joint angle (degrees).
    pub at_deg: f64,
    /// What it needs (mm).
    pub required: f64,
}

/// The cable's centre line as a polyline, pin to pin, world frame.
fn route(path: &CablePath, f: Point2, e: Point2) -> Vec<Point2> {
    let mut out = vec![f, path.f_touch];
    out.extend(path.wrap.iter().copied());
    out.extend([path.e_touch, e]);
    out
}

/// Every pin's least distance to the other cable over the range.
pub fn pins_to_cables(
    first: (&Contour<Section>, &Design),
    standard: (&Contour<Section>, &Design),
    part: &PartParams,
) -> Vec<PinToCable> {
    let (poly1, d1) = first;
    let (poly2, d2) = standard;
    let range = d1.turn();
    let need = |g: Option<crate::model::guide::Guide>| {
        0.5 * g.map_or(0.0, |g| g.diameter) + part.cable_radius() + part.clearance
    };
    let pins = [
        ("F", d1.f, need(d1.guides.f), false),
        ("E", d1.e, need(d1.guides.e), false),
        ("partner F", mirror(d2.f), need(d2.guides.f), true),
        ("partner E", mirror(d2.e), need(d2.guides.e), true),
    ];
    let mut out: Vec<PinToCable> = pins
        .iter()
        .map(|&(pin, _, required, _)| PinToCable {
            pin,
            least: f64::INFINITY,
            at_deg: 0.0,
            required,
        })
        .collect();
    for k in 0..SAMPLES {
        let theta = range * k as f64 / (SAMPLES - 1) as f64;
        let one = crate::cable::cable_path(&poly1.points, d1, theta).map(|p| route(&p, d1.f, d1.e));
        let two = crate::cable::cable_path(&poly2.points, d2, range - theta).map(|p| {
            route(&p, d2.f, d2.e)
                .into_iter()
                .map(mirror)
                .collect::<Vec<_>>()
        });
        for (slot, &(_, at, _, partner_pin)) in out.iter_mut().zip(&pins) {
            let other = if partner_pin { &one } else { &two };
            if let Some(r) = other {
                let d = polyline_distance(at, r);
                if d < slot.least {
                    slot.least = d;
                    slot.at_deg = theta.to_degrees();
                }
            }
        }
    }
    out
}

/// The findings of `pins`: an error for each pin nearer the other cable than it needs.
pub fn findings(pins: &[PinToCable]) -> Vec<Finding> {
    pins.iter()
        .filter(|p| p.least < p.required)
        .map(|p| Finding {
            check: Check::PinClearance,
            severity: Severity::Error,
            message: format!(
                "pair: pin {} comes within {:.3} mm of the other cable at {:.1}°; it needs \
                 {:.3} mm (half the post diameter + cable radius + clearance)",
                p.pin, p.least, p.at_deg, p.required
            ),
            location: Location::default(),
        })
        .collect()
}
