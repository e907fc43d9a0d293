//! The `tolerances:` section: `RawTolerances` → `Tolerances`, defaults for what is not given
//! (`Tolerances::default`, whose doc says where each figure comes from).
//!
//! Takes the raw section and the `Checker`; gives the tolerances (degrees turned into radians)
//! and pushes a located problem for every value out of its range.

use super::checker::{Allowed, Checker, Rule};
use super::raw::RawTolerances;
use crate::model::Tolerances;

/// A ± tolerance in mm.
const MM: Rule = Rule {
    noun: "a tolerance",
    allowed: Allowed::Between(0.0, 5.0),
    unit: "mm",
};

/// A ± angle in degrees.
const DEG: Rule = Rule {
    noun: "an angle",
    allowed: Allowed::Between(0.0, 10.0),
    unit: "degrees",
};

/// `tolerances:` with defaults for whatever is not given.
pub(super) fn tolerances(
    raw: Option<&RawTolerances>,
    hub_teeth: u32,
    c: &mut Checker,
) -> Tolerances {
    let mut t = Tolerances::default();
    let hub = crate::model::gt2::pitch_radius(hub_teeth);
    t.backlash = t.belt_slack / hub;
    let Some(raw) = raw else { return t };
    let mm = [
        ("tolerances.pins", &raw.pins, &mut t.pins),
        ("tolerances.outline", &raw.outline, &mut t.outline),
        (
            "tolerances.pulley_radius",
            &raw.pulley_radius,
            &mut t.pulley_radius,
        ),
        (
            "tolerances.cable_diameter",
            &raw.cable_diameter,
            &mut t.cable_diameter,
        ),
    ];
    for (path, value, field) in mm {
        if let Some(v) = value {
            *field = c.num(path, v, MM);
        }
    }
    if let Some(v) = &raw.phase_deg {
        t.phase = c.num("tolerances.phase_deg", v, DEG).to_radians();
    }
    match (&raw.belt_slack, &raw.backlash_deg) {
        (Some(s), None) => {
            t.belt_slack = c.num("tolerances.belt_slack", s, MM);
            t.backlash = t.belt_slack / hub;
        }
        (None, Some(b)) => {
            t.backlash = c.num("tolerances.backlash_deg", b, DEG).to_radians();
            t.belt_slack = t.backlash * hub;
        }
        (Some(s), Some(_)) => c.report(
            "tolerances.belt_slack",
            &s.referenced,
            s.value,
            "belt_slack (mm at the hub's pitch line) or backlash_deg (the pulley's lag), not both",
        ),
        (None, None) => {}
    }
    if let Some(v) = &raw.samples {
        t.samples = c.integer_in("tolerances.samples", v, 1..=100_000, "a sample count");
    }
    if let Some(v) = &raw.seed {
        t.seed = c.integer_in("tolerances.seed", v, 0..=i64::MAX, "a seed") as u64;
    }
    t
}
