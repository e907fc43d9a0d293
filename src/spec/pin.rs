//! A pin of the spec (`pins.f`, `pins.e`, `partner.pins.*`): `[x, y]`, `{y: …}` below C, or a
//! mapping with `at` and, for a round guide, `diameter`, `wrap` and `travel_deg` → its centre and
//! guide, with a located problem for every bad value. Shared by the design and the partner.

use super::checker::Checker;
use super::raw::{RawPin, RawPinMap};
use crate::geom::Point2;
use crate::model::guide::{Guide, Sense};
use serde_saphyr::Spanned;

/// A pin as the spec gives it: its centre and, for a round guide, the post diameter, the wrap
/// sense and the far-side direction (radians). The wrap radius needs the cable diameter.
pub(super) struct PinInput {
    pub(super) at: Point2,
    pub(super) x_given: bool,
    guide: Option<(f64, Sense, f64)>,
}

impl PinInput {
    pub(super) fn guide(&self, cable_diameter: f64) -> Option<Guide> {
        self.guide.map(|(diameter, sense, travel)| Guide {
            diameter,
            wrap_radius: 0.5 * (diameter + cable_diameter),
            sense,
            travel,
        })
    }
}

/// Pin `key`: `[x, y]`, `{y: …}` below C (pin E only, x = `l_oc`), or a mapping with `at` (or
/// `y`) and, for a round guide, `diameter`, `wrap` and `travel_deg`, all three required.
pub(super) fn pin(
    raw: &Spanned<RawPin>,
    key: &str,
    l_oc: Option<f64>,
    c: &mut Checker,
) -> PinInput {
    let loc = &raw.referenced;
    let map = match &raw.value {
        RawPin::Xy(xy) => {
            return PinInput {
                at: c.point(key, xy, loc),
                x_given: true,
                guide: None,
            };
        }
        RawPin::Map(map) => map,
    };
    let at = match (map.at, map.y, l_oc) {
        (Some(xy), None, _) => c.point(key, &xy, loc),
        (None, Some(y), Some(x)) => c.point(key, &[x, y], loc),
        (at, y, _) => {
            let expected = if l_oc.is_some() {
                "at: [x, y], or y: value (x = arc_bc.l_oc), not both"
            } else {
                "at: [x, y]"
            };
            c.report(&format!("{key}.at"), loc, pin_position(at, y), expected);
            Point2::origin()
        }
    };
    PinInput {
        at,
        x_given: map.at.is_some(),
        guide: guide(map, key, loc, c),
    }
}

fn pin_position(at: Option<[f64; 2]>, y: Option<f64>) -> String {
    match (at, y) {
        (None, None) => "nothing".into(),
        (Some(xy), Some(y)) => format!("at: [{}, {}] and y: {y}", xy[0], xy[1]),
        (None, Some(y)) => format!("y: {y}"),
        (Some(xy), None) => format!("[{}, {}]", xy[0], xy[1]),
    }
}

/// The round guide of a pin mapping, if it gives any of `diameter`, `wrap`, `travel_deg`.
fn guide(
    map: &RawPinMap,
    key: &str,
    loc: &serde_saphyr::Location,
    c: &mut Checker,
) -> Option<(f64, Sense, f64)> {
    if map.diameter.is_none() && map.wrap.is_none() && map.travel_deg.is_none() {
        return None;
    }
    let mut missing = |field: &str, expected: &str| {
        c.report(&format!("{key}.{field}"), loc, "nothing", expected);
    };
    let diameter = map.diameter;
    if diameter.is_none() {
        missing("diameter", "a round guide's post diameter in (0, 100] mm");
    }
    if map.wrap.is_none() {
        missing(
            "wrap",
            "cw or ccw: how the cable turns round the guide as it runs F → pulley → E",
        );
    }
    if map.travel_deg.is_none() {
        missing(
            "travel_deg",
            "the direction of the cable's fixed run beyond the guide (degrees; arriving at F, leaving E)",
        );
    }
    let diameter = diameter?;
    if !(diameter.is_finite() && diameter > 0.0 && diameter <= 100.0) {
        c.report(
            &format!("{key}.diameter"),
            loc,
            diameter,
            "a diameter in (0, 100] mm",
        );
    }
    let sense = match map.wrap.as_deref()? {
        "cw" => Sense::Cw,
        "ccw" => Sense::Ccw,
        other => {
            c.report(
                &format!("{key}.wrap"),
                loc,
                format!("{other:?}"),
                "cw or ccw",
            );
            Sense::Ccw
        }
    };
    let travel = map.travel_deg?;
    if !(travel.is_finite() && travel.abs() <= 360.0) {
        c.report(
            &format!("{key}.travel_deg"),
            loc,
            travel,
            "an angle in [-360, 360] degrees",
        );
    }
    Some((diameter, sense, travel.to_radians()))
}
