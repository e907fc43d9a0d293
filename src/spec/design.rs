//! The design sections of a raw spec (`pulleygen`, `name`, `joint`, `pins`, `arc_bc`,
//! `solver`) → a `Spec`, with `part:` from `part::part_params`.
//!
//! Takes a `RawSpec` and the `Checker`; gives the `Spec` (angles in radians) and pushes a
//! located problem for every value out of range and every frame rule of the method the design
//! breaks (`Design::frame_problems`), at the key the value comes from.

use super::Spec;
use super::checker::{Allowed, Checker, Rule};
use super::pin::pin;
use super::raw::RawSpec;
use crate::geom::Point2;
use crate::model::guide::Guides;
use crate::model::{Design, FrameProblem, PartParams, Pin, SolverOptions};

/// A radius in (0, 1000] mm (r1 and the upper joint's pulley).
const RADIUS: Rule = Rule {
    noun: "a radius",
    allowed: Allowed::PositiveUpTo(1000.0),
    unit: "mm",
};

/// The `Spec` of `raw`; its values are only meaningful if `c` gathered no problem.
pub(super) fn build(raw: &RawSpec, c: &mut Checker) -> Spec {
    c.header(&raw.pulleygen, &raw.name);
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
    let span_deg = raw.arc_bc.span_deg.as_ref().map_or(90.0, |v| {
        c.num(
            "arc_bc.span_deg",
            v,
            Rule {
                noun: "an Arc BC span",
                allowed: Allowed::Between(MIN_SPAN_DEG, MAX_SPAN_DEG),
                unit: "degrees",
            },
        )
    });
    let home_deg = raw.joint.home_deg.as_ref().map_or(0.0, |v| {
        c.num(
            "joint.home_deg",
            v,
            Rule {
                noun: "a joint angle",
                allowed: Allowed::Between(-360.0, 360.0),
                unit: "degrees",
            },
        )
    });
    let pin_f = pin(&raw.pins.f, "pins.f", None, c);
    let pin_e = pin(&raw.pins.e, "pins.e", Some(l_oc), c);
    let part = super::part::part_params(raw.part.as_ref(), c);
    let design = Design {
        range: range_deg.to_radians(),
        r1,
        ratio: belt_ratio(raw, &part, c),
        home: home_deg.to_radians(),
        span: degrees_to_radians(span_deg),
        f: pin_f.at,
        e: pin_e.at,
        l_oc,
        dc,
        guides: Guides {
            f: pin_f.guide(part.cable_diameter),
            e: pin_e.guide(part.cable_diameter),
        },
    };
    check_geometry(raw, &design, c);
    super::units::check(raw, &design, c);
    let solver = solver_options(raw, c);
    check_levers(raw, &design, &solver, c);
    let partner = super::partner::partner(raw, &design, part.cable_diameter, c);
    Spec {
        name: raw.name.value.clone(),
        design,
        e_x_given: pin_e.x_given,
        solver,
        upper_pulley_radius: upper,
        part,
        tolerances: super::tolerances::tolerances(raw.tolerances.as_ref(), part.hub_teeth, c),
        partner,
    }
}

/// Frame and clearance rules of the method (docs/method.md#frames-and-symbols), located at the
/// key they come from. Non-finite values and |OC|, r1 out of range are reported with the
/// ranges of their own keys.
fn check_geometry(raw: &RawSpec, d: &Design, c: &mut Checker) {
    let pin_key = |pin: Pin| match pin {
        Pin::F => ("pins.f", &raw.pins.f.referenced),
        Pin::E => ("pins.e", &raw.pins.e.referenced),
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
                    "a radius law that stays positive over Arc BC: r({span}°) = l_oc + {span}·dc = {radius_b:.4} mm, so dc > {:.6}",
                    -d.l_oc / d.span.to_degrees(),
                    span = d.span.to_degrees()
                ),
            ),
            FrameProblem::WrongSide(pin) => {
                let (path, loc) = pin_key(pin);
                let expected = match pin {
                    Pin::F => "Fx < 0 (pin F is on the incoming side, left of O)",
                    Pin::E => "Ey < 0 (pin E is on the outgoing side, below O)",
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

/// `joint.belt.joint_teeth` / `part.hub.teeth`: the belt ratio k (1 without a belt).
fn belt_ratio(raw: &RawSpec, part: &PartParams, c: &mut Checker) -> f64 {
    let Some(belt) = &raw.joint.belt else {
        return 1.0;
    };
    if part.hub_plain.is_some() {
        c.report(
            "joint.belt",
            &belt.referenced,
            "a belt",
            "no belt with a plain hub (part.hub.kind: plain has no teeth): a GT2 hub, or no joint.belt",
        );
        return 1.0;
    }
    let hub_teeth = part.hub_teeth;
    let teeth = c.integer_in(
        "joint.belt.joint_teeth",
        &belt.value.joint_teeth,
        super::part::HUB_TEETH,
        "a GT2 tooth count",
    );
    teeth as f64 / hub_teeth as f64
}

/// Arc BC spans and belt ratios the method can take (docs/method.md#range-levers): a span other
/// than 90° is the envelope method's only, and Arc BC, Arc AB (the pulley's turn and the margin)
/// and Line DA must fit in one turn, A before D at 270°.
fn check_levers(raw: &RawSpec, d: &Design, solver: &SolverOptions, c: &mut Checker) {
    let Some(span) = &raw.arc_bc.span_deg else {
        return check_turn(raw, d, solver, c);
    };
    let span_deg = span.value;
    if !(MIN_SPAN_DEG..=MAX_SPAN_DEG).contains(&span_deg) {
        return; // reported with its range
    }
    if solver.method == crate::model::Method::Paper && span_deg != 90.0 {
        c.report(
            "arc_bc.span_deg",
            &span.referenced,
            span.value,
            "90 with method: paper (the paper's method puts B on +y; another span is the \
             envelope method's)",
        );
        return;
    }
    check_turn(raw, d, solver, c);
}

/// Envelope method: the polar angle of A (span + pulley turn + margin) before D at 270°.
fn check_turn(raw: &RawSpec, d: &Design, solver: &SolverOptions, c: &mut Checker) {
    if solver.method != crate::model::Method::Envelope {
        return check_paper_turn(raw, d, c);
    }
    let a_deg = (d.span + d.turn() + solver.margin).to_degrees();
    if a_deg.is_finite() && a_deg >= MAX_A_DEG {
        c.report(
            "joint.range_deg",
            &raw.joint.range_deg.referenced,
            raw.joint.range_deg.value,
            &format!(
                "a pulley turn that leaves room for the closure: Arc BC span {} + pulley turn {} \
                 (belt ratio {} x range) + margin {} = {}° must stay below {MAX_A_DEG}° \
                 (A before D); reduce the range, the span or the belt ratio",
                fixed(d.span.to_degrees()),
                fixed(d.turn().to_degrees()),
                fixed(d.ratio),
                fixed(solver.margin.to_degrees()),
                fixed(a_deg)
            ),
        );
    }
}

/// The paper's method: a pulley turn no larger than the joint ranges it takes (180°), so that a
/// belt ratio does not run its steps past a half turn.
fn check_paper_turn(raw: &RawSpec, d: &Design, c: &mut Checker) {
    let (Some(belt), turn) = (&raw.joint.belt, d.turn().to_degrees()) else {
        return;
    };
    if turn.is_finite() && turn > MAX_PAPER_TURN_DEG {
        c.report(
            "joint.belt.joint_teeth",
            &belt.value.joint_teeth.referenced,
            belt.value.joint_teeth.value,
            &format!(
                "a belt ratio that keeps the pulley's turn within {MAX_PAPER_TURN_DEG}° with method: paper \
                 (belt ratio {} x range {}° = {}°)",
                fixed(d.ratio),
                fixed(d.range.to_degrees()),
                fixed(turn)
            ),
        );
    }
}

/// Largest pulley turn of the paper's method (degrees): its largest joint range.
const MAX_PAPER_TURN_DEG: f64 = 180.0;

fn fixed(v: f64) -> String {
    crate::geom::format::fixed(v, 3)
}

/// `deg` in radians, exactly π/2 for 90 (the paper's span, so that B lies on +y to the bit).
fn degrees_to_radians(deg: f64) -> f64 {
    if deg == 90.0 {
        std::f64::consts::FRAC_PI_2
    } else {
        deg.to_radians()
    }
}

/// Smallest and largest `arc_bc.span_deg`: past 150° the hull of Arc BC and O (the envelope's
/// support body) nears a half-plane and its normals a half turn.
const MIN_SPAN_DEG: f64 = 10.0;
const MAX_SPAN_DEG: f64 = 150.0;

/// A lies on the ray at polar angle span + turn + margin; D, where Line DA ends, at 270°.
const MAX_A_DEG: f64 = 270.0;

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
        margin: s
            .margin_deg
            .as_ref()
            .map_or(defaults.margin, |v| margin(s, v, c)),
    }
}

/// `solver.margin_deg` in radians: the envelope method's only (the paper's method is the
/// paper's, ALGORITHM.md).
fn margin(s: &super::raw::RawSolver, v: &super::raw::Num, c: &mut Checker) -> f64 {
    let deg = c.num(
        "solver.margin_deg",
        v,
        Rule {
            noun: "a synthesis margin",
            allowed: Allowed::Between(0.0, MAX_MARGIN_DEG),
            unit: "degrees",
        },
    );
    if s.method.value == crate::model::Method::Paper && deg != 0.0 {
        c.report_at(
            "solver.margin_deg",
            Some(&v.referenced),
            v.value,
            "0 with method: paper (a synthesis margin is the envelope method's; the paper's \
             method synthesises the joint range only)",
        );
    }
    deg.to_radians()
}

/// Largest `solver.margin_deg`: far more than any belt phase error or backlash, small enough
/// that the widened range stays well short of a half turn.
const MAX_MARGIN_DEG: f64 = 10.0;

fn fmt_point(p: Point2) -> String {
    format!("[{}, {}]", p.x, p.y)
}
