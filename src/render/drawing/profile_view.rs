//! The main view of the drawing: the profile at θ = 0 in the body frame, at a standard scale.
//!
//! Takes the drawing input and the outline's polygon; gives one group with the centre lines,
//! the cable at θ = 0 (as given), the four parts in their colours and their names, the radial
//! dimensions, the sense of rotation, the corners A–D and O, the corners the cable bends
//! around too tightly, the pins with their coordinates and the legend. Layout: `main_view`
//! puts the pieces in their order of drawing; one function per piece follows.

use super::DrawingInput;
use super::guides::{cable_d, extent, guide_marks, mark_radius};
use super::view::{
    Rect, SCALES, View, bounds, coord, dot, label_away, line, outline_paths, pad, part_class, path,
    scale_label, text,
};
use crate::check::Severity;
use crate::geom::eps;
use crate::geom::format::fixed_text;
use crate::geom::{Contour, Point2};
use crate::profile::outline::Section;
use ::svg::Node;
use ::svg::node::element::Group;

/// The main view and the scale it is drawn at, for the title block.
pub(super) struct MainView {
    pub(super) group: Group,
    pub(super) scale_label: String,
}

const MAIN: Rect = Rect {
    x: 15.0,
    y: 22.0,
    w: 205.0,
    h: 160.0,
};

/// The profile at θ = 0 with its labels, dimensions, pins, corners and legend.
pub(super) fn main_view(drawing: &DrawingInput, poly: &Contour<Section>) -> MainView {
    let design = &drawing.profile.design;
    let (min, max) = pad(
        bounds(
            poly.points
                .iter()
                .copied()
                .chain([design.f, design.e, Point2::origin()])
                .chain(extent(design)),
        ),
        6.0,
    );
    let view = View::fit(min, max, MAIN, &SCALES);
    let mut g = Group::new().set("id", "profile-view");
    g.append(
        text(
            MAIN.x,
            MAIN.y - 3.0,
            "Profile, body frame = fixed frame at θ = 0 (the pulley turns clockwise)",
        )
        .set("class", "h2"),
    );
    let o = view.map(Point2::origin());
    // Centre lines through O.
    let (lo, hi) = (view.map(min), view.map(max));
    g.append(line((lo.0, o.1), (hi.0, o.1), "centre"));
    g.append(line((o.0, hi.1), (o.0, lo.1), "centre"));
    // The cable first, as a wide translucent band, so that the parts stay visible on it.
    let at_zero = drawing.cables.iter().find(|c| c.angle == 0.0);
    if let Some(route) = at_zero.and_then(|c| c.path.as_ref()) {
        g.append(path(cable_d(route, &view), "cable"));
    }
    g.append(outline_paths(drawing.outline, &view, 0.0));
    part_labels(&mut g, drawing, poly, &view);
    dimensions(&mut g, drawing, &view);
    rotation_arrow(&mut g, &view);
    corner_points(&mut g, drawing, &view);
    corner_flags(&mut g, drawing, &view);
    failure_marks(&mut g, drawing, &view);
    if let Some(marks) = guide_marks(design, &view) {
        g.append(marks);
    }
    pins(&mut g, drawing, &view);
    let guided = !design.guides.are_points();
    let rows = if guided { 6.0 } else { 5.0 };
    legend(
        &mut g,
        Rect {
            x: MAIN.x + 2.0,
            y: MAIN.y + MAIN.h - 1.0 - 3.0 * rows,
            w: 60.0,
            h: 3.0 * rows,
        },
        guided,
    );
    MainView {
        group: g,
        scale_label: scale_label(view.scale),
    }
}

/// The corners the cable touches that are tighter than its bend radius: a ring and the turn,
/// or, when the outline is exported rounded, a note that it is.
fn corner_flags(g: &mut Group, drawing: &DrawingInput, view: &View) {
    let figures = &drawing.validation.figures.corners;
    if figures.applied {
        let note = format!(
            "outline rounded to the cable's bend radius {} mm (part.round_corners)",
            fixed_text(figures.radius, 3)
        );
        g.append(text(MAIN.x, MAIN.y + 2.0, note).set("class", "small t-warning"));
        return;
    }
    for corner in figures.corners.iter().filter(|k| k.wrapped) {
        let Some(p) = corner.point else { continue };
        let s = view.map(p);
        g.append(dot(s, 2.2, "corner-flag"));
        let label = format!(
            "corner {}°: cable (R {}) lies {} mm inside",
            fixed_text(corner.turn_deg, 1),
            fixed_text(figures.radius, 1),
            fixed_text(corner.depth, 3)
        );
        // Up and to the left: the point's own name sits beside it, away from O.
        let t = text(s.0 - 3.0, s.1 - 3.0, label).set("class", "small t-warning");
        g.append(t.set("text-anchor", "end"));
    }
}

/// The errors of a failed design, one per cause, marked where they are (a red ring and the
/// cause's check and first words) when their location has a point; a passed design has none.
fn failure_marks(g: &mut Group, drawing: &DrawingInput, view: &View) {
    let by_cause = crate::check::causes::of(drawing.validation.findings(), Severity::Error);
    for (k, cause) in by_cause.listed.iter().enumerate() {
        let Some(p) = cause.first.location.point else {
            continue;
        };
        let s = view.map(p);
        let ring = dot(s, 3.0, "failure-mark")
            .set("fill", "none")
            .set("stroke", "#c8102e")
            .set("stroke-width", 0.5);
        g.append(ring);
        let words = cause.first.message.split(": ").next().unwrap_or("");
        let label = format!("error {}: {} — {words}", k + 1, cause.first.check.name());
        let t = text(s.0 + 4.0, s.1 + 4.0 + 3.0 * k as f64, label).set("class", "small t-error");
        g.append(t);
    }
}

/// A, B, C, D and O with their names.
fn corner_points(g: &mut Group, drawing: &DrawingInput, view: &View) {
    let corners = drawing.outline.corners();
    let o = view.map(Point2::origin());
    // A = B when Arc AB is empty (a set unsatisfied at step 1).
    let same = corners.a == corners.b;
    let named = [
        (if same { "" } else { "A" }, corners.a),
        (if same { "A = B" } else { "B" }, corners.b),
        ("C", corners.c),
        ("D", corners.d),
    ];
    for (name, p) in named.into_iter().filter(|(name, _)| !name.is_empty()) {
        let s = view.map(p);
        g.append(dot(s, 0.55, "point"));
        g.append(label_away(s, o, 2.2, name, "h2"));
    }
    g.append(dot(o, 0.55, "point"));
    let label = text(o.0 - 1.2, o.1 + 4.0, "O").set("class", "h2");
    g.append(label.set("text-anchor", "end"));
}

/// The pins: the name beside, the coordinates under (E side) or over (F side) the pin, both
/// moved out by a round guide's radius (the guide itself is drawn by `guide_marks`).
fn pins(g: &mut Group, drawing: &DrawingInput, view: &View) {
    let design = &drawing.profile.design;
    for (name, p, guide) in [
        ("F", design.f, design.guides.f),
        ("E", design.e, design.guides.e),
    ] {
        let s = view.map(p);
        let r = mark_radius(guide, view);
        if guide.is_none() {
            g.append(dot(s, 1.0, "pin"));
            g.append(dot(s, 0.25, "point"));
        }
        let left = p.x < 0.0;
        let gap = 2.0 + r;
        g.append(
            text(s.0 + if left { -gap } else { gap }, s.1 + 1.2, name)
                .set("class", "h2")
                .set("text-anchor", if left { "end" } else { "start" }),
        );
        let below = p.y < 0.0;
        let coordinates = format!("({}, {})", fixed_text(p.x, 3), fixed_text(p.y, 3));
        let y = s.1 + if below { 4.2 + r } else { -4.0 - r };
        let (x, anchor) = beside_run(design, name == "F", below, s.0, r);
        g.append(text(x, y, coordinates).set("text-anchor", anchor));
    }
}

/// Where the pin's coordinates go across: centred under or over the pin, or, when a guide's
/// far-side run leaves on that side (up or down), beside the run on the guide's other side.
fn beside_run(
    design: &crate::model::Design,
    f_side: bool,
    below: bool,
    x: f64,
    r: f64,
) -> (f64, &'static str) {
    let guide = if f_side {
        design.guides.f
    } else {
        design.guides.e
    };
    let Some(g) = guide else {
        return (x, "middle");
    };
    // The run's direction away from the guide, and the side of the centre it runs on.
    let u = g.travel_vector() * if f_side { -1.0 } else { 1.0 };
    // cos of the polar angle travel − s·π/2 of the run's tangent point: > 0 right of the centre.
    let across = g.sense.sign() * g.travel.sin();
    let on_side = (below && u.y < -0.5) || (!below && u.y > 0.5);
    match on_side {
        false => (x, "middle"),
        true if across >= 0.0 => (x + r - 1.8, "end"),
        true => (x - r + 1.8, "start"),
    }
}

/// Part names at the middle of each part, outside the outline.
fn part_labels(g: &mut Group, drawing: &DrawingInput, poly: &Contour<Section>, view: &View) {
    let o = view.map(Point2::origin());
    let l_oc = drawing.profile.design.l_oc;
    for part in Section::ALL {
        let indices: Vec<usize> = poly.indices_of(part).collect();
        let Some(&mid) = indices.get(indices.len() / 2) else {
            continue;
        };
        let p = match part {
            // The line's midpoint, not a vertex.
            Section::LineDa => {
                let (a, d) = (
                    poly.points[indices[0]],
                    poly.points[indices[indices.len() - 1]],
                );
                Point2::from((a.coords + d.coords) * 0.5)
            }
            _ => poly.points[mid],
        };
        let name = match part {
            Section::ArcBc => "Arc BC (predefined)".to_string(),
            Section::ArcAb => "Arc AB (synthesised)".to_string(),
            Section::LineDa => "Line DA".to_string(),
            Section::ArcCd => format!("Arc CD (R {})", fixed_text(l_oc, 3)),
        };
        let class = format!("h2 t-{}", part_class(part));
        let s = view.map(p);
        match part {
            // Line DA: beside the line, inside the outline.
            Section::LineDa => g.append(text(s.0 + 2.0, s.1 + 1.0, name).set("class", class)),
            // The cable from F runs just outside Arc AB: label it inside, on two lines, next to
            // the point two thirds of the way to A.
            Section::ArcAb if indices.len() < 3 => {}
            Section::ArcAb => {
                let q = view.map(poly.points[indices[indices.len() * 2 / 3]]);
                g.append(text(q.0 + 2.5, q.1 - 2.0, "Arc AB").set("class", class.clone()));
                let class = format!("t-{}", part_class(part));
                g.append(text(q.0 + 2.5, q.1 + 1.8, "(synthesised)").set("class", class));
            }
            _ => g.append(label_away(s, o, 3.0, &name, &class)),
        }
    }
}

/// A linear dimension between two sheet points, offset by `(nx, ny)` (sheet mm), text centred.
fn dimension(g: &mut Group, a: (f64, f64), b: (f64, f64), offset: (f64, f64), label: &str) {
    let (a2, b2) = (
        (a.0 + offset.0, a.1 + offset.1),
        (b.0 + offset.0, b.1 + offset.1),
    );
    // Extension lines from the points to just past the dimension line.
    let len = offset.0.hypot(offset.1).max(eps::SAME_POINT);
    let over = (offset.0 / len * 1.0, offset.1 / len * 1.0);
    for (p, q) in [(a, a2), (b, b2)] {
        if len > 0.5 {
            g.append(line(
                (p.0 + offset.0 / len * 0.8, p.1 + offset.1 / len * 0.8),
                (q.0 + over.0, q.1 + over.1),
                "dim-ext",
            ));
        }
    }
    g.append(line(a2, b2, "dim"));
    let mid = (0.5 * (a2.0 + b2.0), 0.5 * (a2.1 + b2.1));
    let angle = (b2.1 - a2.1).atan2(b2.0 - a2.0).to_degrees();
    // Keep text upright: read from below or from the right.
    let angle = if angle > 90.0 {
        angle - 180.0
    } else if angle < -90.0 {
        angle + 180.0
    } else {
        angle
    };
    g.append(
        text(mid.0, mid.1 - 0.8, label)
            .set("class", "t-dim")
            .set("text-anchor", "middle")
            .set(
                "transform",
                format!("rotate({} {} {})", coord(angle), coord(mid.0), coord(mid.1)),
            ),
    );
}

/// The radial dimensions O → C, O → B and O → A, each offset 7 mm to the clockwise side of its
/// direction (below O C, right of O B, above O A for the paper's layout), so that they sit
/// inside the outline. |OA| is left out when A is within 20° of B or C (no room for it).
fn dimensions(g: &mut Group, drawing: &DrawingInput, view: &View) {
    let k = drawing.outline.corners();
    let o = view.map(Point2::origin());
    let radial = |g: &mut Group, p: Point2, label: String| {
        let r = p.coords.norm();
        if r < eps::SAME_POINT {
            return;
        }
        // Clockwise normal of O → p in the model, mapped to the sheet (y down).
        let (nx, ny) = (p.y / r, -p.x / r);
        let (a, b) = if p.x < 0.0 {
            (view.map(p), o)
        } else {
            (o, view.map(p))
        };
        dimension(g, a, b, (7.0 * nx, -7.0 * ny), &label);
    };
    radial(
        g,
        k.c,
        format!("l_OC = {}", fixed_text(drawing.profile.design.l_oc, 3)),
    );
    radial(
        g,
        k.b,
        format!("r_B = {}", fixed_text(k.b.coords.norm(), 3)),
    );
    let apart = |p: Point2, q: Point2| {
        let cos = p.coords.dot(&q.coords) / (p.coords.norm() * q.coords.norm()).max(eps::DIVISOR);
        cos < 20f64.to_radians().cos()
    };
    if apart(k.a, k.b) && apart(k.a, k.c) {
        radial(
            g,
            k.a,
            format!("|OA| = {}", fixed_text(k.a.coords.norm(), 3)),
        );
    }
}

/// A clockwise arrow about O in the third quadrant: the sense of the joint angle θ.
fn rotation_arrow(g: &mut Group, view: &View) {
    let o = view.map(Point2::origin());
    let r = 14.0;
    let at = |deg: f64| {
        let a: f64 = deg.to_radians();
        (o.0 + r * a.cos(), o.1 - r * a.sin())
    };
    let (from, to) = (at(250.0), at(195.0));
    // Clockwise in the model is clockwise on the sheet: SVG sweep-flag 1.
    let d = format!(
        "M{} {} A{} {} 0 0 1 {} {}",
        coord(from.0),
        coord(from.1),
        coord(r),
        coord(r),
        coord(to.0),
        coord(to.1)
    );
    g.append(path(d, "dim").set("style", "marker-start: none"));
    let mid = at(222.0);
    g.append(
        text(mid.0 - 1.0, mid.1 + 3.5, "θ")
            .set("class", "h2 t-dim")
            .set("text-anchor", "end"),
    );
}

/// The line styles of the parts and the cable; with round guides a row for the posts.
fn legend(g: &mut Group, at: Rect, guided: bool) {
    let rows: [(&str, &str); 5] = [
        ("arc-bc", "Arc BC: predefined, r = l_OC + dc·β, E side"),
        ("arc-ab", "Arc AB: synthesised P_n, F side"),
        ("line-da", "Line DA: closure"),
        ("arc-cd", "Arc CD: closure, circle about O"),
        ("cable", "cable at θ = 0 (along the contact line)"),
    ];
    for (k, (class, label)) in rows.iter().enumerate() {
        let y = at.y + 3.0 * k as f64;
        g.append(line((at.x, y - 0.8), (at.x + 8.0, y - 0.8), class));
        g.append(text(at.x + 10.0, y, *label).set("class", "small"));
    }
    if guided {
        let y = at.y + 3.0 * rows.len() as f64;
        g.append(dot((at.x + 4.0, y - 0.8), 1.1, "pin"));
        let label = "round guide: post at its diameter, dashed: the cable centreline's wrap radius";
        g.append(text(at.x + 10.0, y, label).set("class", "small"));
    }
}
