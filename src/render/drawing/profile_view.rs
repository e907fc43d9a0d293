//! The main view of the drawing: the profile at θ = 0 in the body frame, at a standard scale.
//!
//! Takes the drawing input and the outline's polygon; gives one group with the centre lines,
//! the cable at θ = 0 (as given), the four parts in their colours and their names, the radial
//! dimensions, the sense of rotation, the corners A–D and O, the corners the cable bends
//! around too tightly, the pins with their coordinates and the legend. Labels are placed by
//! `render::label`'s placer so that none covers another or a point marker. Layout: `main_view`
//! puts the pieces in their order of drawing; one function per piece follows.

use super::DrawingInput;
use super::dim::Dim;
use super::guides::{cable_d, extent, guide_marks, mark_radius};
use super::view::{
    Rect, SCALES, View, bounds, coord, dot, line, outline_paths, pad, part_class, path,
    scale_label, text,
};
use crate::check::Severity;
use crate::geom::eps;
use crate::geom::format::fixed_text;
use crate::geom::{Contour, Point2, Segment};
use crate::profile::outline::Section;
use crate::render::label::{
    Anchor, H2, PLAIN, Placer, Quad, SMALL, SMALL_BOLD, Spot, TextStyle, around, text_box,
};
use ::svg::Node;
use ::svg::node::element::Group;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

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

/// The profile at θ = 0 with its labels, dimensions, pins, corners and legend. Everything
/// fixed is drawn and blocked first (markers, dimension and arrow lines, the outline, the
/// legend); then the labels are placed, each at the first of its spots that is free
/// (`render::label`).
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
    let mut placer = Placer::new();
    let heading = "Profile, body frame = fixed frame at θ = 0 (the pulley turns clockwise)";
    fixed_text_at(
        &mut g,
        &mut placer,
        (MAIN.x, MAIN.y - 3.0),
        heading,
        H2,
        "h2",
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
    let sheet: Vec<(f64, f64)> = poly.points.iter().map(|&p| view.map(p)).collect();
    placer.block_polyline(&sheet);
    if let Some(&first) = sheet.first() {
        placer.block_line(sheet[sheet.len() - 1], first);
    }
    let guided = !design.guides.are_points();
    legend(&mut g, &mut placer, guided);
    corner_points(&mut g, &mut placer, drawing, &view);
    pin_marks(&mut g, &mut placer, drawing, &view);
    if let Some(marks) = guide_marks(design, &view) {
        g.append(marks);
    }
    corner_rings(&mut g, &mut placer, drawing, &view);
    let theta = rotation_arrow(&mut g, &mut placer, &view);
    let dims = dimensions(drawing, &view);
    for d in &dims {
        d.lines(&mut g, &mut placer);
    }
    for d in &dims {
        d.label(&mut g, &mut placer);
    }
    corner_names(&mut g, &mut placer, drawing, &view);
    pins(&mut g, &mut placer, drawing, &view);
    part_labels(&mut g, &mut placer, drawing, poly, &view);
    corner_notes(&mut g, &mut placer, drawing, &view);
    failure_marks(&mut g, &mut placer, drawing, &view);
    let spots: Vec<Spot> = [1.5, 4.0, 7.0]
        .iter()
        .flat_map(|&gap| around(theta, 3.0 * FRAC_PI_4, gap, H2))
        .collect();
    let at = placer.place("θ", H2, &spots);
    g.append(placed(at, "θ", "h2 t-dim"));
    MainView {
        group: g,
        scale_label: scale_label(view.scale),
    }
}

/// A text whose place is fixed, blocked for the labels that follow.
fn fixed_text_at(
    g: &mut Group,
    placer: &mut Placer,
    at: (f64, f64),
    s: &str,
    style: TextStyle,
    class: &str,
) {
    let spot = Spot {
        x: at.0,
        y: at.1,
        anchor: Anchor::Start,
    };
    placer.block(text_box(s, style, spot));
    g.append(placed(spot, s, class));
}

/// The text `s` of `class` at a placed spot.
fn placed(at: Spot, s: &str, class: &str) -> ::svg::node::element::Text {
    text(at.x, at.y, s)
        .set("class", class)
        .set("text-anchor", at.anchor.name())
}

/// The sheet direction (radians, y down) from `from` to `p`; straight down when they coincide.
fn direction(from: (f64, f64), p: (f64, f64)) -> f64 {
    let (dx, dy) = (p.0 - from.0, p.1 - from.1);
    if dx.hypot(dy) < eps::SAME_POINT {
        FRAC_PI_2
    } else {
        dy.atan2(dx)
    }
}

/// The rings of the corners the cable touches that are tighter than its bend radius, or, when
/// the outline is exported rounded, the note that it is.
fn corner_rings(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
    let figures = &drawing.validation.figures.corners;
    if figures.applied {
        let note = format!(
            "outline rounded to the cable's bend radius {} mm (part.round_corners)",
            fixed_text(figures.radius, 3)
        );
        let at = (MAIN.x, MAIN.y + 2.0);
        fixed_text_at(g, placer, at, &note, SMALL_BOLD, "small t-warning");
        return;
    }
    for corner in figures.corners.iter().filter(|k| k.wrapped) {
        if let Some(p) = corner.point {
            g.append(dot(view.map(p), 2.2, "corner-flag"));
        }
    }
}

/// The turn and depth of each ringed corner, up and to the left first (the point's own name
/// sits beside it, away from O).
fn corner_notes(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
    let figures = &drawing.validation.figures.corners;
    if figures.applied {
        return;
    }
    for corner in figures.corners.iter().filter(|k| k.wrapped) {
        let Some(p) = corner.point else { continue };
        let label = format!(
            "corner {}°: cable (R {}) lies {} mm inside",
            fixed_text(corner.turn_deg, 1),
            fixed_text(figures.radius, 1),
            fixed_text(corner.depth, 3)
        );
        let spots = around(view.map(p), -3.0 * FRAC_PI_4, 3.2, SMALL_BOLD);
        let at = placer.place(&label, SMALL_BOLD, &spots);
        g.append(placed(at, &label, "small t-warning"));
    }
}

/// The errors of a failed design, one per cause, marked where they are (a red ring and the
/// cause's check and first words) when their location has a point; a passed design has none.
fn failure_marks(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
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
        let spots = around(s, FRAC_PI_4, 4.0, SMALL_BOLD);
        let at = placer.place(&label, SMALL_BOLD, &spots);
        g.append(placed(at, &label, "small t-error"));
    }
}

/// A, B, C and D with the names they get (A = B when Arc AB is empty, a set unsatisfied at
/// step 1).
fn named_corners(drawing: &DrawingInput) -> Vec<(&'static str, Point2)> {
    let corners = drawing.outline.corners();
    let same = corners.a == corners.b;
    [
        (if same { "" } else { "A" }, corners.a),
        (if same { "A = B" } else { "B" }, corners.b),
        ("C", corners.c),
        ("D", corners.d),
    ]
    .into_iter()
    .filter(|(name, _)| !name.is_empty())
    .collect()
}

/// The dots of A, B, C, D and O.
fn corner_points(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
    let o = view.map(Point2::origin());
    for (_, p) in named_corners(drawing) {
        let s = view.map(p);
        g.append(dot(s, 0.55, "point"));
        placer.block_marker(s, 0.55);
    }
    g.append(dot(o, 0.55, "point"));
    placer.block_marker(o, 0.55);
}

/// The names of A, B, C, D (away from O first) and of O (below left first).
fn corner_names(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
    let o = view.map(Point2::origin());
    for (name, p) in named_corners(drawing) {
        let s = view.map(p);
        let spots = around(s, direction(o, s), 2.2, H2);
        let at = placer.place(name, H2, &spots);
        g.append(placed(at, name, "h2"));
    }
    let spots = around(o, 3.0 * FRAC_PI_4, 1.2, H2);
    let at = placer.place("O", H2, &spots);
    g.append(placed(at, "O", "h2"));
}

/// The pins' markers (a round guide's circle is drawn by `guide_marks`), blocked at their
/// drawn radius.
fn pin_marks(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
    let design = &drawing.profile.design;
    for (p, guide) in [(design.f, design.guides.f), (design.e, design.guides.e)] {
        let s = view.map(p);
        if guide.is_none() {
            g.append(dot(s, 1.0, "pin"));
            g.append(dot(s, 0.25, "point"));
        }
        placer.block_marker(s, mark_radius(guide, view).max(1.0));
    }
}

/// The pins' names beside them and their coordinates under (E side) or over (F side), both
/// moved out by a round guide's radius; other spots around the pin when those are taken.
fn pins(g: &mut Group, placer: &mut Placer, drawing: &DrawingInput, view: &View) {
    let design = &drawing.profile.design;
    for (name, p, guide) in [
        ("F", design.f, design.guides.f),
        ("E", design.e, design.guides.e),
    ] {
        let s = view.map(p);
        let r = mark_radius(guide, view);
        let left = p.x < 0.0;
        let side = if left { PI } else { 0.0 };
        let spots = around(s, side, 2.0 + r, H2);
        let at = placer.place(name, H2, &spots);
        g.append(placed(at, name, "h2"));
        let below = p.y < 0.0;
        let coordinates = format!("({}, {})", fixed_text(p.x, 3), fixed_text(p.y, 3));
        let y = s.1 + if below { 4.2 + r } else { -4.0 - r };
        let (x, anchor) = beside_run(design, name == "F", below, s.0, r);
        let anchor = match anchor {
            "end" => Anchor::End,
            "start" => Anchor::Start,
            _ => Anchor::Middle,
        };
        let first = Spot { x, y, anchor };
        let spots: Vec<Spot> = std::iter::once(first)
            .chain(around(
                s,
                if below { FRAC_PI_2 } else { -FRAC_PI_2 },
                1.5 + r,
                PLAIN,
            ))
            .chain(around(
                s,
                if below { FRAC_PI_2 } else { -FRAC_PI_2 },
                4.5 + r,
                PLAIN,
            ))
            .collect();
        let at = placer.place(&coordinates, PLAIN, &spots);
        g.append(text(at.x, at.y, coordinates).set("text-anchor", at.anchor.name()));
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

/// The points along a section where its name may go: its middle first, then a third, two
/// thirds, a quarter and three quarters of the way (Line DA: points on the line itself).
fn section_points(poly: &Contour<Section>, part: Section) -> Vec<Point2> {
    let indices: Vec<usize> = poly.indices_of(part).collect();
    if indices.is_empty() {
        return Vec::new();
    }
    let fractions = [0.5, 1.0 / 3.0, 2.0 / 3.0, 0.25, 0.75];
    let (first, last) = (
        poly.points[indices[0]],
        poly.points[indices[indices.len() - 1]],
    );
    fractions
        .iter()
        .map(|&t| match part {
            Section::LineDa => Point2::from(first.coords * (1.0 - t) + last.coords * t),
            _ => poly.points[indices[((indices.len() - 1) as f64 * t).round() as usize]],
        })
        .collect()
}

/// Part names beside each part: Arc AB and Line DA inside the outline first (the cable from F
/// runs just outside Arc AB), the arcs about O outside.
fn part_labels(
    g: &mut Group,
    placer: &mut Placer,
    drawing: &DrawingInput,
    poly: &Contour<Section>,
    view: &View,
) {
    let o = view.map(Point2::origin());
    let l_oc = drawing.profile.design.l_oc;
    for part in Section::ALL {
        let name = match part {
            Section::ArcBc => "Arc BC (predefined)".to_string(),
            Section::ArcAb => "Arc AB (synthesised)".to_string(),
            Section::LineDa => "Line DA".to_string(),
            Section::ArcCd => format!("Arc CD (R {})", fixed_text(l_oc, 3)),
        };
        let points = section_points(poly, part);
        if points.is_empty() || (part == Section::ArcAb && poly.indices_of(part).count() < 3) {
            continue;
        }
        let inside = matches!(part, Section::ArcAb | Section::LineDa);
        let spots: Vec<Spot> = points
            .iter()
            .flat_map(|&p| {
                let s = view.map(p);
                let away = direction(o, s);
                around(s, if inside { away + PI } else { away }, 3.0, H2)
            })
            .collect();
        let at = placer.place(&name, H2, &spots);
        g.append(placed(at, &name, &format!("h2 t-{}", part_class(part))));
    }
}

/// The end of Arc CD next to C, where the circle of radius l_OC about O meets C or, on a
/// rounded outline, the rounding arc: the end of the last true arc about O in Arc CD. `None`
/// when Arc CD has no such arc.
fn arc_cd_end(drawing: &DrawingInput) -> Option<Point2> {
    let contour = &drawing.outline.contour;
    let about_o = |arc: &crate::geom::Arc| arc.center.coords.norm() < eps::SAME_POINT;
    contour
        .indices_of(Section::ArcCd)
        .filter_map(|i| match contour.segment(i) {
            Segment::Arc(arc) if about_o(&arc) => Some(arc.end),
            _ => None,
        })
        .last()
}

/// The radial dimensions O → Arc CD (by C), O → B and O → A, each offset 7 mm to the clockwise
/// side of its direction (below O C, right of O B, above O A for the paper's layout), so that
/// they sit inside the outline, each labelled with the length it spans. |OA| is left out when A
/// is within 20° of B or C (no room for it).
fn dimensions(drawing: &DrawingInput, view: &View) -> Vec<Dim> {
    let k = drawing.outline.corners();
    let o = view.map(Point2::origin());
    let radial = |p: Point2, name: &str| {
        let r = p.coords.norm();
        if r < eps::SAME_POINT {
            return None;
        }
        // Clockwise normal of O → p in the model, mapped to the sheet (y down).
        let (nx, ny) = (p.y / r, -p.x / r);
        let (a, b) = if p.x < 0.0 {
            (view.map(p), o)
        } else {
            (o, view.map(p))
        };
        let label = format!("{name} = {}", fixed_text(r, 3));
        Some(Dim::new(a, b, (7.0 * nx, -7.0 * ny), label))
    };
    let apart = |p: Point2, q: Point2| {
        let cos = p.coords.dot(&q.coords) / (p.coords.norm() * q.coords.norm()).max(eps::DIVISOR);
        cos < 20f64.to_radians().cos()
    };
    let c = arc_cd_end(drawing).unwrap_or(k.c);
    let a = (apart(k.a, k.b) && apart(k.a, k.c)).then_some(k.a);
    [
        Some((c, "l_OC")),
        Some((k.b, "r_B")),
        a.map(|a| (a, "|OA|")),
    ]
    .into_iter()
    .flatten()
    .filter_map(|(p, name)| radial(p, name))
    .collect()
}

/// A clockwise arrow about O in the third quadrant: the sense of the joint angle θ. Gives the
/// middle of the arrow, where its label goes.
fn rotation_arrow(g: &mut Group, placer: &mut Placer, view: &View) -> (f64, f64) {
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
    let samples: Vec<(f64, f64)> = (0..=11).map(|k| at(250.0 - 5.0 * k as f64)).collect();
    placer.block_polyline(&samples);
    at(222.0)
}

/// The line styles of the parts and the cable; with round guides a row for the posts. In the
/// view's lower left corner, blocked for the labels.
fn legend(g: &mut Group, placer: &mut Placer, guided: bool) {
    let rows: [(&str, &str); 5] = [
        ("arc-bc", "Arc BC: predefined, r = l_OC + dc·β, E side"),
        ("arc-ab", "Arc AB: synthesised P_n, F side"),
        ("line-da", "Line DA: closure"),
        ("arc-cd", "Arc CD: closure, circle about O"),
        ("cable", "cable at θ = 0 (along the contact line)"),
    ];
    let count = if guided { 6.0 } else { 5.0 };
    let (x, top) = (MAIN.x + 2.0, MAIN.y + MAIN.h - 1.0 - 3.0 * count);
    for (k, (class, label)) in rows.iter().enumerate() {
        let y = top + 3.0 * k as f64;
        g.append(line((x, y - 0.8), (x + 8.0, y - 0.8), class));
        fixed_text_at(g, placer, (x + 10.0, y), label, SMALL, "small");
    }
    if guided {
        let y = top + 3.0 * rows.len() as f64;
        g.append(dot((x + 4.0, y - 0.8), 1.1, "pin"));
        let label = "round guide: post at its diameter, dashed: the cable centreline's wrap radius";
        fixed_text_at(g, placer, (x + 10.0, y), label, SMALL, "small");
    }
    placer.block(Quad::rect(x, top - 2.0, x + 9.0, top + 3.0 * count));
}
