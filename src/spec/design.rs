//! The design sections of a raw spec (`pulleygen`, `name`, `joint`, `pins`, `arc_bc`,
//! `solver`) → a `Spec`, with `part:` from `part::part_params`.
//!
//! Takes a `RawSpec` and the `Checker`; gives the `Spec` (angles in radians) and pushes a
//! located problem for every value out of range and every frame rule of the method the design
//! breaks (`Design::frame_problems`), at the key the value comes from.

use super::checker::{Allowed, Checker, Rule};
use super::raw::{RawPinE, RawSpec};
use super::{FORMAT_VERSION, Spec};
use crate::design::{Design, FrameProblem, GuidePin, SolverOptions};
use crate::geom::Point2;
use serde_saphyr::Spanned;

/// A radius in (0, 1000] mm (r1 and the upper joint's pulley).
const RADIUS: Rule = Rule {
    noun: "a radius",
    allowed: Allowed::PositiveUpTo(1000.0),
    unit: "mm",
};

/// The `Spec` of `raw`; its values are only meaningful if `c` gathered no problem.
pub(super) fn build(raw: &RawSpec, c: &mut Checker) -> Spec {
    if raw.pulleygen.value != FORMAT_VERSION {
        c.report(
            "pulleygen",
            &raw.pulleygen.referenced,
            raw.pulleygen.value,
            "1 (the only format version this build reads)",
        );
    }
    check_name(&raw.name, c);
    let range_deg = c.num(
        "joint.range_deg",
        &raw.joint.range_deg,
        Rule {
            noun: "a joint range",
            allowed: Allowed::PositiveUpTo(180.0),
            unit: "degrees",
        },
    );
    let r1 = c.num("joint.pulley_radius", &raw.joint.pulley_radius, RADIUS);
    let upper = match &raw.joint.upper_pulley_radius {
        Some(v) => c.num("joint.upper_pulley_radius", v, RADIUS),
        None => 15.0,
    };
    let l_oc = c.num(
        "arc_bc.l_oc",
        &raw.arc_bc.l_oc,
        Rule {
            noun: "a length",
            allowed: Allowed::PositiveUpTo(1000.0),
            unit: "mm",
        },
    );
    let dc = c.num(
        "arc_bc.dc",
        &raw.arc_bc.dc,
        Rule {
            noun: "a radius change",
            allowed: Allowed::Between(-100.0, 100.0),
            unit: "mm per degree",
        },
    );
    let design = Design {
        range: range_deg.to_radians(),
        r1,
        f: c.point("pins.f", &raw.pins.f.value, &raw.pins.f.referenced),
        e: pin_e(raw, l_oc, c),
        l_oc,
        dc,
    };
    check_geometry(raw, &design, c);
    Spec {
        name: raw.name.value.clone(),
        design,
        e_x_given: matches!(raw.pins.e.value, RawPinE::Xy(_)),
        solver: solver_options(raw, c),
        upper_pulley_radius: upper,
        part: super::part::part_params(raw.part.as_ref(), c),
    }
}

fn check_name(name: &Spanned<String>, c: &mut Checker) {
    let v = &name.value;
    let ok = !v.is_empty()
        && v.len() <= 100
        && !v.starts_with('.')
        && v.chars()
            .all(|ch| ch.is_ascii_alphanumeric() || matches!(ch, '.' | '_' | '-'));
    if !ok {
        c.report(
            "name",
            &name.referenced,
            format!("{v:?}"),
            "1 to 100 of [A-Za-z0-9._-], not starting with '.' (it names the output folder)",
        );
    }
}

fn pin_e(raw: &RawSpec, l_oc: f64, c: &mut Checker) -> Point2 {
    let loc = &raw.pins.e.referenced;
    match &raw.pins.e.value {
        RawPinE::Xy(xy) => c.point("pins.e", xy, loc),
        RawPinE::BelowC(b) => c.point("pins.e", &[l_oc, b.y], loc),
    }
}

/// Frame and clearance rules of the method (docs/method.md#frames-and-symbols), located at the
/// key they come from. Non-finite values and |OC|, r1 out of range are reported with the
/// ranges of their own keys.
fn check_geometry(raw: &RawSpec, d: &Design, c: &mut Checker) {
    let pin_key = |pin: GuidePin| match pin {
        GuidePin::F => ("pins.f", &raw.pins.f.referenced),
        GuidePin::E => ("pins.e", &raw.pins.e.referenced),
    };
    for problem in d.frame_problems() {
        match problem {
            FrameProblem::NotFinite
            | FrameProblem::ArcStartNotPositive
            | FrameProblem::PulleyRadiusNotPositive => {}
            FrameProblem::RadiusLawNotPositive { radius_b } => c.report(
                "arc_bc.dc",
                &raw.arc_bc.dc.referenced,
                d.dc,
                &format!(
                    "a radius law that stays positive over Arc BC: r(90°) = l_oc + 90·dc = {radius_b:.4} mm, so dc > {:.6}",
                    -d.l_oc / 90.0
                ),
            ),
            FrameProblem::WrongSide(pin) => {
                let (path, loc) = pin_key(pin);
                let expected = match pin {
                    GuidePin::F => "Fx < 0 (pin F is on the incoming side, left of O)",
                    GuidePin::E => "Ey < 0 (pin E is on the outgoing side, below O)",
                };
                c.report(path, loc, fmt_point(d.pin(pin)), expected);
            }
            FrameProblem::PinInside {
                pin,
                distance,
                r_max,
            } => {
                let (path, loc) = pin_key(pin);
                c.report(
                    path,
                    loc,
                    format!("{} (distance from O {distance:.4} mm)", fmt_point(d.pin(pin))),
                    &format!("a pin outside the pulley: distance from O > {r_max:.4} mm (largest Arc BC radius)"),
                );
            }
        }
    }
}

fn solver_options(raw: &RawSpec, c: &mut Checker) -> SolverOptions {
    let s = &raw.solver;
    let defaults = SolverOptions::default();
    SolverOptions {
        method: s.method.value,
        steps: c.steps("solver.steps", &s.steps),
        first_convexity_point: s
            .first_convexity_point
            .as_ref()
            .map_or(defaults.first_convexity_point, |v| v.value),
        unsolvable: s
            .unsolvable
            .as_ref()
            .map_or(defaults.unsolvable, |v| v.value),
    }
}

fn fmt_point(p: Point2) -> String {
    format!("[{}, {}]", p.x, p.y)
}
