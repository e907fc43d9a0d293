//! The shop drawing's plan view: the part seen along its axis from the top of the stack, body
//! frame (x right, y up), at a standard scale.
//!
//! Takes the shop input and the sheet's placer; gives the view's group and its scale. Drawn:
//! the flanges' outlines (visible), every other layer's outside contour (hidden: the groove
//! bottom and the hub under the flange), the bore, the bolt holes and their circle, the set
//! screw's axis, the centre lines; the flange's outside size across x and y (from the flange
//! contour's bounds), the overall radius (from O to the part's farthest point, labelled with
//! `Extent::overall_radius`) and the callouts. Layout: `view`, then one function per piece.

use super::super::dim::Dim;
use super::super::view::{Rect, SCALES, View, bounds, dot, line, pad};
use super::marks::{callout, contour_path, heading, sheet_polygon};
use super::{Scaled, ShopInput};
use crate::geom::format::fixed_text;
use crate::geom::{Contour, Point2, Trace};
use crate::part::LayerKind;
use crate::render::label::Placer;
use ::svg::Node;
use ::svg::node::element::Group;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

const PLAN: Rect = Rect {
    x: 15.0,
    y: 22.0,
    w: 205.0,
    h: 225.0,
};

/// Room kept around the part for the dimensions and callouts (mm of model, before scaling).
const MARGIN: f64 = 14.0;

/// Sampling of the contours for the farthest point (mm): `Part::extent`'s own tolerance.
const FARTHEST_TOLERANCE: f64 = 1e-4;

/// The plan view with its dimensions and callouts.
pub(super) fn view(input: &ShopInput, placer: &mut Placer) -> Scaled {
    let b = input.extent.bounds;
    let (min, max) = pad((Point2::new(b[0], b[1]), Point2::new(b[2], b[3])), MARGIN);
    let inner = Rect {
        x: PLAN.x,
        y: PLAN.y + 4.0,
        w: PLAN.w,
        h: PLAN.h - 4.0,
    };
    let view = View::fit(min, max, inner, &SCALES);
    let mut g = Group::new().set("id", "plan-view");
    let words = "Plan: along the axis, from the top of the stack (body frame)";
    heading(&mut g, placer, PLAN, PLAN.x + 120.0, words);
    let o = view.map(Point2::origin());
    let (lo, hi) = (view.map(min), view.map(max));
    g.append(line((lo.0, o.1), (hi.0, o.1), "centre"));
    g.append(line((o.0, hi.1), (o.0, lo.1), "centre"));
    contours(&mut g, placer, input, &view);
    g.append(dot(o, 0.4, "point"));
    placer.block_marker(o, 0.4);
    sizes(&mut g, placer, input, &view);
    overall_radius(&mut g, placer, input, &view);
    features(&mut g, placer, input, &view);
    Scaled {
        group: g,
        scale: view.scale,
    }
}

/// Every layer's outside contour (the flanges visible, the rest hidden), the bore and the bolt
/// holes with their circle; all blocked for the labels.
fn contours(g: &mut Group, placer: &mut Placer, input: &ShopInput, view: &View) {
    let part = input.part;
    let mut kinds = part.kinds();
    kinds.dedup();
    for kind in kinds {
        let visible = matches!(kind, LayerKind::Flange | LayerKind::PartnerFlange);
        let c = part.contour(kind);
        g.append(contour_path(
            c,
            view,
            if visible { "edge" } else { "hidden" },
        ));
        placer.block_polyline(&sheet_polygon(c, view));
    }
    let bore = part.bore.contour();
    g.append(contour_path(&bore, view, "edge"));
    placer.block_polyline(&sheet_polygon(&bore, view));
    if let Some(p) = &input.plates.bolts {
        let circle = Contour::circle(Point2::origin(), p.circle);
        g.append(contour_path(&circle, view, "centre"));
        for &c in &p.centers {
            let hole = Contour::circle(c, 0.5 * p.diameter);
            g.append(contour_path(&hole, view, "edge"));
            placer.block_polyline(&sheet_polygon(&hole, view));
        }
    }
    if let Some(h) = &part.anchor_hole {
        let hole = Contour::circle(h.center, h.radius());
        g.append(contour_path(&hole, view, "edge"));
        placer.block_polyline(&sheet_polygon(&hole, view));
    }
}

/// The flange's outside size: across x under the view, across y right of it.
fn sizes(g: &mut Group, placer: &mut Placer, input: &ShopInput, view: &View) {
    let flange = input
        .part
        .contour(LayerKind::Flange)
        .flatten(FARTHEST_TOLERANCE);
    let (lo, hi) = bounds(flange.points.iter().copied());
    let below = view.map(Point2::new(lo.x, lo.y)).1 + 6.0;
    let right = view.map(Point2::new(hi.x, hi.y)).0 + 6.0;
    let x = |p: Point2| view.map(p).0;
    let y = |p: Point2| view.map(p).1;
    let across_x = Dim::new(
        (x(Point2::new(lo.x, 0.0)), below),
        (x(Point2::new(hi.x, 0.0)), below),
        (0.0, 0.0),
        format!("flange {}", fixed_text(hi.x - lo.x, 3)),
    );
    let across_y = Dim::new(
        (right, y(Point2::new(0.0, hi.y))),
        (right, y(Point2::new(0.0, lo.y))),
        (0.0, 0.0),
        format!("flange {}", fixed_text(hi.y - lo.y, 3)),
    );
    for d in [&across_x, &across_y] {
        d.lines(g, placer);
    }
    // Extension lines from the extreme points to the dimension lines.
    let extremes = [
        (
            view.map(extreme(&flange.points, |p| -p.x)),
            (x(Point2::new(lo.x, 0.0)), below),
        ),
        (
            view.map(extreme(&flange.points, |p| p.x)),
            (x(Point2::new(hi.x, 0.0)), below),
        ),
        (
            view.map(extreme(&flange.points, |p| p.y)),
            (right, y(Point2::new(0.0, hi.y))),
        ),
        (
            view.map(extreme(&flange.points, |p| -p.y)),
            (right, y(Point2::new(0.0, lo.y))),
        ),
    ];
    for (from, to) in extremes {
        g.append(line(from, to, "dim-ext"));
    }
    for d in [&across_x, &across_y] {
        d.label(g, placer);
    }
}

/// The point of `points` where `key` is largest (the first of equals).
fn extreme(points: &[Point2], key: impl Fn(&Point2) -> f64) -> Point2 {
    points
        .iter()
        .copied()
        .fold(None, |best: Option<Point2>, p| match best {
            Some(b) if key(&b) >= key(&p) => Some(b),
            _ => Some(p),
        })
        .unwrap_or_else(Point2::origin)
}

/// The overall radius: from O to the farthest point of the part's outer contours (those
/// `Part::extent` measures), labelled with the extent's figure.
fn overall_radius(g: &mut Group, placer: &mut Placer, input: &ShopInput, view: &View) {
    let part = input.part;
    let mut outer: Vec<&Contour<Trace>> = vec![&part.flange, &part.hub_contour];
    if let Some(p) = &part.partner {
        outer.extend([&p.flange, &p.separator]);
    }
    let points: Vec<Point2> = outer
        .iter()
        .flat_map(|c| c.flatten(FARTHEST_TOLERANCE).points)
        .collect();
    let far = extreme(&points, |p| p.coords.norm());
    let label = format!("R {} overall", fixed_text(input.extent.overall_radius, 3));
    let d = Dim::new(view.map(Point2::origin()), view.map(far), (0.0, 0.0), label);
    d.lines(g, placer);
    d.label(g, placer);
}

/// Callouts: the bore and its flat, the hub, the bolts and the set screw.
fn features(g: &mut Group, placer: &mut Placer, input: &ShopInput, view: &View) {
    let part = input.part;
    let bore = &part.bore;
    let mm = |v: f64| fixed_text(v, 3);
    let at = |r: f64, a: f64| view.map(Point2::new(r * a.cos(), r * a.sin()));
    let shaft = part.params.bore_diameter;
    let note = format!(
        "bore ⌀{} (shaft {} + fit {})",
        mm(2.0 * bore.radius),
        mm(shaft),
        mm(part.params.bore_fit_clearance)
    );
    callout(
        g,
        placer,
        at(bore.radius, 3.0 * FRAC_PI_4),
        -3.0 * FRAC_PI_4,
        &note,
    );
    if let Some(depth) = bore.flat_depth {
        let note = format!(
            "D-flat {} deep: {} across the flat",
            mm(depth),
            mm(bore.radius + bore.flat_distance())
        );
        let foot = at(bore.flat_distance(), bore.flat_angle);
        callout(g, placer, foot, 3.0 * FRAC_PI_4, &note);
    }
    let hub = &part.hub;
    let note = hub.describe(mm);
    callout(
        g,
        placer,
        at(0.5 * hub.outside_diameter(), -FRAC_PI_4),
        FRAC_PI_4,
        &note,
    );
    if let Some(p) = &input.plates.bolts {
        if let Some(&c) = p.centers.first() {
            let note = format!(
                "{} × ⌀{} thru on ⌀{} circle",
                p.centers.len(),
                mm(p.diameter),
                mm(2.0 * p.circle)
            );
            let edge = c + (c - Point2::origin()).normalize() * (0.5 * p.diameter);
            callout(g, placer, view.map(edge), -FRAC_PI_4, &note);
        }
    }
    if let Some(h) = &part.anchor_hole {
        let note = format!(
            "cable-end hole ⌀{} thru at ({}, {}), wall {} to the groove bottom",
            mm(h.diameter),
            mm(h.center.x),
            mm(h.center.y),
            mm(h.wall)
        );
        let towards_o = -h.center.coords.normalize() * h.radius();
        callout(g, placer, view.map(h.center + towards_o), FRAC_PI_4, &note);
    }
    if let Some(s) = part.set_screw {
        let r_out = 0.5 * hub.outside_diameter();
        let (a, b) = (at(bore.flat_distance(), s.angle), at(r_out + 2.0, s.angle));
        g.append(line(a, b, "centre"));
        let note = format!(
            "set screw ⌀{} radial at {}°, z {}",
            mm(s.diameter),
            fixed_text(s.angle.to_degrees(), 1),
            mm(s.z)
        );
        callout(g, placer, at(r_out, s.angle), FRAC_PI_2, &note);
    }
}
