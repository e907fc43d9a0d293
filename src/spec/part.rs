//! The `part:` section: `RawPart` → `PartParams`, with defaults for whatever is not given.
//!
//! Takes the raw section and the `Checker`; gives the part parameters and pushes a located
//! problem for every value out of its range (one table row per plain number, `PART_NUMBERS`)
//! and for every rule between values (groove against cable, bore against the GT2 hub's root,
//! D-flat against the bore, set screw against the hub width).

use super::checker::{Allowed, Checker, Rule};
use super::raw::{Num, RawHub, RawPart, RawPrint};
use crate::model::gt2;
use crate::model::{PartParams, PrintParams};
use serde_saphyr::Spanned;

/// Smallest wall left between the bore and the hub's tooth root (mm).
pub const MIN_HUB_WALL: f64 = 1.0;

/// One plain number of `part:`: its key path, where it is in the raw section, the parameter it
/// sets and its range.
struct PartNumber {
    path: &'static str,
    raw: fn(&RawPart) -> Option<&Num>,
    field: fn(&mut PartParams) -> &mut f64,
    rule: Rule,
}

/// A rule for a number in mm.
const fn mm(noun: &'static str, allowed: Allowed) -> Rule {
    Rule {
        noun,
        allowed,
        unit: "mm",
    }
}

use Allowed::{Between, PositiveUpTo};

/// The plain numbers of `part:`, in the order their problems are reported.
const PART_NUMBERS: [PartNumber; 13] = [
    PartNumber {
        path: "part.cable.diameter",
        raw: |r| r.cable.as_ref()?.diameter.as_ref(),
        field: |p| &mut p.cable_diameter,
        rule: mm("a diameter", PositiveUpTo(20.0)),
    },
    PartNumber {
        path: "part.cable.min_bend_radius",
        raw: |r| r.cable.as_ref()?.min_bend_radius.as_ref(),
        field: |p| &mut p.cable_min_bend_radius,
        rule: mm("a radius", Between(0.0, 1000.0)),
    },
    PartNumber {
        path: "part.clearance",
        raw: |r| r.clearance.as_ref(),
        field: |p| &mut p.clearance,
        rule: mm("a clearance", Between(0.0, 10.0)),
    },
    PartNumber {
        path: "part.cable.friction",
        raw: |r| r.cable.as_ref()?.friction.as_ref(),
        field: |p| &mut p.cable_friction,
        rule: Rule {
            noun: "a coefficient of friction",
            allowed: Between(0.0, 1.0),
            unit: "(μ)",
        },
    },
    PartNumber {
        path: "part.groove.width",
        raw: |r| r.groove.as_ref()?.width.as_ref(),
        field: |p| &mut p.groove_width,
        rule: mm("a width", PositiveUpTo(50.0)),
    },
    PartNumber {
        path: "part.flange.height",
        raw: |r| r.flange.as_ref()?.height.as_ref(),
        field: |p| &mut p.flange_height,
        rule: mm("a height", PositiveUpTo(50.0)),
    },
    PartNumber {
        path: "part.flange.thickness",
        raw: |r| r.flange.as_ref()?.thickness.as_ref(),
        field: |p| &mut p.flange_thickness,
        rule: mm("a thickness", PositiveUpTo(50.0)),
    },
    PartNumber {
        path: "part.bore.diameter",
        raw: |r| r.bore.as_ref()?.diameter.as_ref(),
        field: |p| &mut p.bore_diameter,
        rule: mm("a diameter", PositiveUpTo(500.0)),
    },
    PartNumber {
        path: "part.bore.fit_clearance",
        raw: |r| r.bore.as_ref()?.fit_clearance.as_ref(),
        field: |p| &mut p.bore_fit_clearance,
        rule: mm("a clearance", Between(0.0, 2.0)),
    },
    PartNumber {
        path: "part.hub.width",
        raw: |r| r.hub.as_ref()?.width.as_ref(),
        field: |p| &mut p.hub_width,
        rule: mm("a width", PositiveUpTo(100.0)),
    },
    PartNumber {
        path: "part.hub.tooth_allowance",
        raw: |r| r.hub.as_ref()?.tooth_allowance.as_ref(),
        field: |p| &mut p.hub_tooth_allowance,
        rule: mm("an allowance", Between(0.0, 0.5)),
    },
    PartNumber {
        path: "part.export.chord_tolerance",
        raw: |r| r.export.as_ref()?.chord_tolerance.as_ref(),
        field: |p| &mut p.chord_tolerance,
        rule: mm("a tolerance", Between(1e-5, 0.1)),
    },
    PartNumber {
        path: "part.export.kerf",
        raw: |r| r.export.as_ref()?.kerf.as_ref(),
        field: |p| &mut p.kerf,
        rule: mm("a kerf", Between(0.0, 1.0)),
    },
];

/// Smallest and largest GT2 tooth count of the hub.
pub(super) const HUB_TEETH: std::ops::RangeInclusive<i64> = 10..=200;

/// `part:` with defaults for whatever is not given.
pub(super) fn part_params(raw: Option<&RawPart>, c: &mut Checker) -> PartParams {
    match raw {
        Some(raw) => part_params_on(PartParams::default(), raw, &[], c),
        None => PartParams::default(),
    }
}

/// `part:` over `base` (the values a spec kind sets before its `part:` section, e.g. a spool's
/// cable diameter), with every rule between values checked; the plain numbers whose paths are
/// in `owned` are the caller's (it refuses them itself), so they keep `base`'s values.
pub(super) fn part_params_on(
    base: PartParams,
    raw: &RawPart,
    owned: &[&str],
    c: &mut Checker,
) -> PartParams {
    let mut p = base;
    for n in PART_NUMBERS.iter().filter(|n| !owned.contains(&n.path)) {
        if let Some(v) = (n.raw)(raw) {
            *(n.field)(&mut p) = c.num(n.path, v, n.rule);
        }
    }
    if let Some(v) = raw.export.as_ref().and_then(|e| e.curves.as_ref()) {
        p.curves = v.value;
    }
    if let Some(v) = &raw.round_corners {
        p.round_corners = c.flag("part.round_corners", v);
    }
    if let Some(v) = &raw.pin_diameter {
        c.report(
            "part.pin_diameter",
            &v.referenced,
            v.value,
            "nothing: a pin's size is now its own, e.g. `pins: {f: {at: [x, y], diameter: 3, \
             wrap: ccw, travel_deg: 0}, …}` (a round guide; [x, y] stays a point the cable \
             passes through)",
        );
    }
    let (bore, hub) = (raw.bore.as_ref(), raw.hub.as_ref());
    if let Some(v) = bore.and_then(|x| x.d_flat.as_ref()) {
        p.bore_d_flat = optional_size(c, "part.bore.d_flat", v);
    }
    if let Some(v) = hub.and_then(|x| x.set_screw.as_ref()) {
        p.set_screw_diameter = optional_size(c, "part.hub.set_screw", v);
    }
    if let Some(t) = hub.and_then(|x| x.teeth.as_ref()) {
        p.hub_teeth = c.integer_in("part.hub.teeth", t, HUB_TEETH, "a GT2 tooth count") as u32;
    }
    if let Some(h) = hub {
        p.hub_plain = hub_kind(h, c);
    }
    if let Some(print) = &raw.print {
        p.print = print_params(print, c);
    }
    if let Some(plates) = &raw.plates {
        p.bolts = super::bolts::bolts(plates, c);
    }
    check_consistency(raw, &p, c);
    p
}

/// `part.hub.kind` and what goes with it: a plain hub's outside diameter (`Some`), or `None`
/// for the GT2 hub; the keys of the other kind are refused.
fn hub_kind(h: &RawHub, c: &mut Checker) -> Option<f64> {
    let plain = match h.kind.as_ref().map(|k| (k.value.as_str(), k)) {
        None | Some(("gt2", _)) => false,
        Some(("plain", _)) => true,
        Some((other, k)) => {
            c.report(
                "part.hub.kind",
                &k.referenced,
                format!("{other:?}"),
                "gt2 (a GT2 timing hub, the default) or plain (a cylinder without teeth)",
            );
            return None;
        }
    };
    if !plain {
        if let Some(d) = &h.outside_diameter {
            c.report(
                "part.hub.outside_diameter",
                &d.referenced,
                d.value,
                "nothing for a GT2 hub (its teeth set its size): add `kind: plain` for a plain hub",
            );
        }
        return None;
    }
    let gt2_only = [
        (
            "part.hub.teeth",
            h.teeth.as_ref().map(|t| (&t.referenced, t.value as f64)),
        ),
        (
            "part.hub.tooth_allowance",
            h.tooth_allowance.as_ref().map(|t| (&t.referenced, t.value)),
        ),
    ];
    for (path, given) in gt2_only {
        if let Some((at, value)) = given {
            c.report(
                path,
                at,
                value,
                "nothing for a plain hub (teeth and their allowance are a GT2 hub's)",
            );
        }
    }
    let Some(d) = &h.outside_diameter else {
        c.report_at(
            "part.hub.outside_diameter",
            h.kind.as_ref().map(|k| &k.referenced),
            "nothing",
            "the plain hub's diameter (mm), e.g. `outside_diameter: 16`",
        );
        return None;
    };
    let rule = mm("a diameter", PositiveUpTo(500.0));
    let diameter = c.num("part.hub.outside_diameter", d, rule);
    // An invalid diameter is reported once: the rules between values go on with the GT2 hub's.
    (diameter > 0.0 && diameter <= 500.0).then_some(diameter)
}

/// `part.print`, with defaults for what is not given. The flank angle is from the axis: 90° is
/// a flat flange (no flank); below 15° the flank grows taller than about 4 × its radial depth.
fn print_params(raw: &RawPrint, c: &mut Checker) -> PrintParams {
    let mut p = PrintParams::default();
    if let Some(v) = &raw.orientation {
        p.orientation = v.value;
    }
    if let Some(v) = &raw.groove_flank_deg {
        let rule = Rule {
            noun: "an angle from the axis",
            allowed: Between(15.0, 90.0),
            unit: "degrees",
        };
        p.groove_flank = c.num("part.print.groove_flank_deg", v, rule).to_radians();
    }
    p
}

/// `null` or 0 means "none"; otherwise a positive finite number.
fn optional_size(c: &mut Checker, path: &str, v: &Spanned<Option<f64>>) -> Option<f64> {
    match v.value {
        None | Some(0.0) => None,
        Some(x) => {
            if !(x.is_finite() && x > 0.0 && x <= 100.0) {
                c.report(
                    path,
                    &v.referenced,
                    x,
                    "a positive size in (0, 100] mm, 0 or null for none",
                );
            }
            Some(x)
        }
    }
}

/// The rules between part values, each located at the key it names (if that key was given).
fn check_consistency(raw: &RawPart, p: &PartParams, c: &mut Checker) {
    let groove_loc = raw.groove.as_ref().and_then(|g| g.width.as_ref());
    if p.groove_width < p.cable_diameter + p.clearance {
        c.report_at(
            "part.groove.width",
            groove_loc.map(|v| &v.referenced),
            p.groove_width,
            &format!(
                "at least cable diameter + clearance = {:.3} mm",
                p.cable_diameter + p.clearance
            ),
        );
    }
    let root = p.hub_plain.unwrap_or(gt2::root_diameter(p.hub_teeth));
    let bore = p.bore_diameter + p.bore_fit_clearance;
    let teeth_given_ok = raw
        .hub
        .as_ref()
        .and_then(|h| h.teeth.as_ref())
        .is_none_or(|t| HUB_TEETH.contains(&t.value));
    if teeth_given_ok && bore + 2.0 * MIN_HUB_WALL > root {
        let bore_loc = raw.bore.as_ref().and_then(|b| b.diameter.as_ref());
        c.report_at(
            "part.bore.diameter",
            bore_loc.map(|v| &v.referenced),
            p.bore_diameter,
            &format!(
                "a bore (with fit clearance) at most the {} {root:.3} mm minus 2 x {MIN_HUB_WALL} mm wall, i.e. ≤ {:.3} mm ({})",
                if p.hub_plain.is_some() { "plain hub's diameter" } else { "GT2 hub's root diameter" },
                root - 2.0 * MIN_HUB_WALL - p.bore_fit_clearance,
                if p.hub_plain.is_some() { "or a larger part.hub.outside_diameter" } else { "or more hub teeth" },
            ),
        );
    }
    if let Some(flat) = p.bore_d_flat {
        if flat >= 0.5 * p.bore_diameter {
            let loc = raw.bore.as_ref().and_then(|b| b.d_flat.as_ref());
            c.report_at(
                "part.bore.d_flat",
                loc.map(|v| &v.referenced),
                flat,
                "a flat depth below the bore radius",
            );
        }
    }
    if let Some(screw) = p.set_screw_diameter {
        if screw >= p.hub_width {
            let loc = raw.hub.as_ref().and_then(|h| h.set_screw.as_ref());
            c.report_at(
                "part.hub.set_screw",
                loc.map(|v| &v.referenced),
                screw,
                &format!("a hole narrower than the hub width {:.3} mm", p.hub_width),
            );
        }
    }
}
