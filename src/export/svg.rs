//! drawing.svg: the annotated drawing of one design on an A3 sheet (`templates/sheet.svg`).
//!
//! Takes the profile, its closed outline and its validation; gives an SVG in millimetres (width
//! and height in mm, viewBox in mm, 1 user unit = 1 mm on paper). The sheet shows:
//! - the profile at a standard scale with its four parts told apart by colour and line style
//!   and labelled, the points O, A, B, C, D and the pins E, F, the cable at θ = 0 and the key
//!   dimensions (l_OC, r at B, |OA|, pin coordinates);
//! - the cable routing at 0°, 45° and 90° of joint rotation (or 0, Θ/2, Θ), laid by the
//!   validator's rotation check on the outline as exported;
//! - e_n and the running e_t against the joint angle with e_peak marked (the paper's Fig. 14),
//!   and the rotation check's true length error over it;
//! - the parameter table, the predicted upper-joint coupling angle and the validation summary.
//!
//! Serialiser only: the geometry comes from `profile`, `outline` and `validate`; this module
//! maps it to the sheet. Deterministic: every number has a fixed number of decimals, −0 is
//! printed as 0, nothing depends on time or environment.

mod compare;

use crate::compare::Comparison;
use crate::geom::{Point2, rotation_cw};
use crate::profile::outline::{Outline, Polyline, Section, Shape};
use crate::profile::{ErrorFigures, Profile};
use crate::validate::{self, Finding, Severity, Validation};
use ::svg::Node;
use ::svg::node::element::{Circle, Group, Line, Path, Rectangle, Text};
use std::io::{self, Write};

/// Everything the drawing shows.
#[derive(Clone, Copy, Debug)]
pub struct DrawingInput<'a> {
    /// Design name for the title block.
    pub name: &'a str,
    pub profile: &'a Profile,
    /// The error figures reported for `outline` (`validate::Reported`).
    pub errors: &'a ErrorFigures,
    pub outline: &'a Outline,
    pub validation: &'a Validation,
    /// Radius of the upper joint's pulley (mm) for the predicted coupling angle (15 by default).
    pub upper_pulley_radius: f64,
    /// Both methods on the same pins, for the comparison panel (left out when `None`).
    pub methods: Option<&'a Comparison>,
}

/// The sheet template: frame, styles, arrow markers and title block with `{{…}}` fields.
const TEMPLATE: &str = include_str!("../../templates/sheet.svg");

/// Writes the drawing as SVG.
pub fn write(drawing: &DrawingInput, mut w: impl Write) -> io::Result<()> {
    w.write_all(render(drawing).as_bytes())
}

/// The drawing as an SVG document.
pub fn render(drawing: &DrawingInput) -> String {
    let poly = drawing
        .outline
        .polyline(drawing.validation.limits.chord_tolerance);
    let main = main_view(drawing, &poly);
    let design = &drawing.profile.design;
    let methods = drawing
        .methods
        .map(|m| compare::panel(m, design, design.range.to_degrees()));
    let content: Vec<String> = [
        main.group,
        routing_views(drawing, &poly),
        error_plot(drawing),
        parameter_table(drawing),
        findings_panel(drawing.validation),
    ]
    .into_iter()
    .chain(methods)
    .collect::<Vec<Group>>()
    .iter()
    .map(|g| g.to_string())
    .collect();
    let status = if drawing.validation.passed() {
        "PASSED".to_string()
    } else {
        format!(
            "FAILED: {} error(s)",
            drawing.validation.count(Severity::Error)
        )
    };
    fill(
        TEMPLATE,
        &[
            ("TITLE", &format!("{}: noncircular pulley", drawing.name)),
            ("NAME", drawing.name),
            (
                "SUBTITLE",
                "noncircular pulley for motion decoupling, profile and check",
            ),
            ("SCALE", &main.scale_label),
            ("STATUS", &status),
            ("VERSION", env!("CARGO_PKG_VERSION")),
        ],
        &content.join("\n"),
    )
}

/// Replaces the `{{KEY}}` fields (values XML-escaped) and `{{CONTENT}}` (markup).
fn fill(template: &str, fields: &[(&str, &str)], content: &str) -> String {
    let mut out = template.to_string();
    for (key, value) in fields {
        out = out.replace(&format!("{{{{{key}}}}}"), &escape(value));
    }
    out.replace("{{CONTENT}}", content)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

// ---------------------------------------------------------------------------------------------
// Numbers and sheet mapping

/// Fixed-point with `decimals`, −0 printed as 0, and a true minus sign for text.
fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if zero {
        s.trim_start_matches('-').to_string()
    } else {
        s.replace('-', "\u{2212}")
    }
}

/// A signed figure: "+0.1135" / "−0.0020".
fn signed(v: f64, decimals: usize) -> String {
    let s = fixed(v, decimals);
    if s.starts_with('\u{2212}') || s.chars().all(|c| c == '0' || c == '.') {
        s
    } else {
        format!("+{s}")
    }
}

/// Sheet coordinate for markup: three decimals, ASCII minus, −0 as 0.
fn c(v: f64) -> String {
    let s = format!("{v:.3}");
    if s == "-0.000" {
        "0.000".to_string()
    } else {
        s
    }
}

/// Model (mm, y up) → sheet (mm, y down): sheet = origin + scale·(x, −y).
#[derive(Clone, Copy, Debug)]
struct View {
    ox: f64,
    oy: f64,
    scale: f64,
}

impl View {
    fn map(&self, p: Point2) -> (f64, f64) {
        (self.ox + self.scale * p.x, self.oy - self.scale * p.y)
    }

    /// The largest scale of `scales` at which the model box fits the sheet box, centred.
    fn fit(min: Point2, max: Point2, sheet: Rect, scales: &[f64]) -> View {
        let (w, h) = ((max.x - min.x).max(1e-9), (max.y - min.y).max(1e-9));
        let fits = |s: f64| s * w <= sheet.w && s * h <= sheet.h;
        let scale = scales
            .iter()
            .copied()
            .find(|&s| fits(s))
            .unwrap_or_else(|| (sheet.w / w).min(sheet.h / h));
        let (cx, cy) = (0.5 * (min.x + max.x), 0.5 * (min.y + max.y));
        View {
            ox: sheet.x + 0.5 * sheet.w - scale * cx,
            oy: sheet.y + 0.5 * sheet.h + scale * cy,
            scale,
        }
    }
}

/// A rectangle on the sheet (mm, y down).
#[derive(Clone, Copy, Debug)]
struct Rect {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

/// Standard drawing scales, largest first.
const SCALES: [f64; 9] = [10.0, 5.0, 4.0, 2.5, 2.0, 1.5, 1.0, 0.5, 0.4];

fn scale_label(s: f64) -> String {
    if s >= 1.0 {
        format!("{}:1", fixed(s, if s.fract() == 0.0 { 0 } else { 1 }))
    } else {
        format!(
            "1:{}",
            fixed(1.0 / s, if (1.0 / s).fract() == 0.0 { 0 } else { 1 })
        )
    }
}

fn bounds(points: impl IntoIterator<Item = Point2>) -> (Point2, Point2) {
    let mut min = Point2::new(f64::INFINITY, f64::INFINITY);
    let mut max = Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in points {
        min = Point2::new(min.x.min(p.x), min.y.min(p.y));
        max = Point2::new(max.x.max(p.x), max.y.max(p.y));
    }
    if !min.x.is_finite() {
        return (Point2::origin(), Point2::origin());
    }
    (min, max)
}

fn pad(b: (Point2, Point2), margin: f64) -> (Point2, Point2) {
    (
        Point2::new(b.0.x - margin, b.0.y - margin),
        Point2::new(b.1.x + margin, b.1.y + margin),
    )
}

// ---------------------------------------------------------------------------------------------
// Small SVG builders

fn text(x: f64, y: f64, content: impl Into<String>) -> Text {
    Text::new(content.into()).set("x", c(x)).set("y", c(y))
}

fn line(a: (f64, f64), b: (f64, f64), class: &str) -> Line {
    Line::new()
        .set("class", class)
        .set("x1", c(a.0))
        .set("y1", c(a.1))
        .set("x2", c(b.0))
        .set("y2", c(b.1))
}

fn polyline_d(points: impl IntoIterator<Item = (f64, f64)>) -> String {
    let mut d = String::new();
    for (k, (x, y)) in points.into_iter().enumerate() {
        d.push_str(if k == 0 { "M" } else { " L" });
        d.push_str(&format!("{} {}", c(x), c(y)));
    }
    d
}

fn path(d: String, class: &str) -> Path {
    Path::new().set("class", class).set("d", d)
}

fn dot(p: (f64, f64), r: f64, class: &str) -> Circle {
    Circle::new()
        .set("class", class)
        .set("cx", c(p.0))
        .set("cy", c(p.1))
        .set("r", c(r))
}

fn rect(r: Rect, class: &str) -> Rectangle {
    Rectangle::new()
        .set("class", class)
        .set("x", c(r.x))
        .set("y", c(r.y))
        .set("width", c(r.w))
        .set("height", c(r.h))
}

fn part_class(part: Section) -> &'static str {
    match part {
        Section::ArcBc => "arc-bc",
        Section::ArcAb => "arc-ab",
        Section::LineDa => "line-da",
        Section::ArcCd => "arc-cd",
    }
}

/// The outline's pieces turned clockwise by `angle`, one path per part, true arcs as SVG arcs.
fn outline_paths(outline: &Outline, view: &View, angle: f64) -> Group {
    let rot = rotation_cw(angle);
    let map = |p: Point2| view.map(rot * p);
    let mut g = Group::new();
    for piece in &outline.pieces {
        let d = match &piece.shape {
            Shape::Polyline(points) => polyline_d(points.iter().map(|&p| map(p))),
            Shape::Line { start, end } => polyline_d([map(*start), map(*end)]),
            Shape::Arc(arc) => {
                let (s, e) = (map(arc.start), map(arc.end));
                // Counter-clockwise in the model is counter-clockwise on the sheet too (y is
                // flipped), which is SVG's negative sweep direction: sweep-flag 0.
                let large = u8::from(arc.sweep > std::f64::consts::PI);
                format!(
                    "M{} {} A{} {} 0 {large} 0 {} {}",
                    c(s.0),
                    c(s.1),
                    c(arc.radius * view.scale),
                    c(arc.radius * view.scale),
                    c(e.0),
                    c(e.1)
                )
            }
        };
        g.append(path(d, part_class(piece.part)));
    }
    g
}

/// The cable at `angle`: pin F, the wrapped vertices, pin E (world frame).
fn cable_d(path: &validate::CablePath, f: Point2, e: Point2, view: &View) -> String {
    polyline_d(
        std::iter::once(f)
            .chain(path.wrap.iter().copied())
            .chain(std::iter::once(e))
            .map(|p| view.map(p)),
    )
}

/// A label placed beside a point, away from O: anchored so that the text grows outwards.
fn label_away(p: (f64, f64), from: (f64, f64), gap: f64, content: &str, class: &str) -> Text {
    let (dx, dy) = (p.0 - from.0, p.1 - from.1);
    let n = dx.hypot(dy).max(1e-9);
    let (ux, uy) = (dx / n, dy / n);
    let anchor = if ux > 0.35 {
        "start"
    } else if ux < -0.35 {
        "end"
    } else {
        "middle"
    };
    // Baseline shift so that labels below a point do not sit on it.
    let y = p.1 + gap * uy + if uy > 0.35 { 2.0 } else { 0.6 };
    text(p.0 + gap * ux, y, content)
        .set("class", class)
        .set("text-anchor", anchor)
}

// ---------------------------------------------------------------------------------------------
// The profile view

struct MainView {
    group: Group,
    scale_label: String,
}

const MAIN: Rect = Rect {
    x: 15.0,
    y: 22.0,
    w: 205.0,
    h: 160.0,
};

fn main_view(drawing: &DrawingInput, poly: &Polyline) -> MainView {
    let design = &drawing.profile.design;
    let (min, max) = pad(
        bounds(
            poly.vertices
                .iter()
                .copied()
                .chain([design.f, design.e, Point2::origin()]),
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
    if let Some(route) = validate::cable_path(poly, design, 0.0) {
        g.append(path(cable_d(&route, design.f, design.e, &view), "cable"));
    }
    g.append(outline_paths(drawing.outline, &view, 0.0));
    part_labels(&mut g, drawing, poly, &view);
    dimensions(&mut g, drawing, &view);
    rotation_arrow(&mut g, &view);
    corner_points(&mut g, drawing, &view);
    corner_flags(&mut g, drawing, &view);
    pins(&mut g, drawing, &view);
    legend(
        &mut g,
        Rect {
            x: MAIN.x + 2.0,
            y: MAIN.y + MAIN.h - 16.0,
            w: 60.0,
            h: 15.0,
        },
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
            fixed(figures.radius, 3)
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
            fixed(corner.turn_deg, 1),
            fixed(figures.radius, 1),
            fixed(corner.depth, 3)
        );
        // Up and to the left: the point's own name sits beside it, away from O.
        let t = text(s.0 - 3.0, s.1 - 3.0, label).set("class", "small t-warning");
        g.append(t.set("text-anchor", "end"));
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

/// The pins: the name beside, the coordinates under (E side) or over (F side) the pin.
fn pins(g: &mut Group, drawing: &DrawingInput, view: &View) {
    let design = &drawing.profile.design;
    for (name, p) in [("F", design.f), ("E", design.e)] {
        let s = view.map(p);
        g.append(dot(s, 1.0, "pin"));
        g.append(dot(s, 0.25, "point"));
        let left = p.x < 0.0;
        g.append(
            text(s.0 + if left { -2.0 } else { 2.0 }, s.1 + 1.2, name)
                .set("class", "h2")
                .set("text-anchor", if left { "end" } else { "start" }),
        );
        let below = p.y < 0.0;
        let coordinates = format!("({}, {})", fixed(p.x, 3), fixed(p.y, 3));
        let y = s.1 + if below { 4.2 } else { -4.0 };
        g.append(text(s.0, y, coordinates).set("text-anchor", "middle"));
    }
}

/// Part names at the middle of each part, outside the outline.
fn part_labels(g: &mut Group, drawing: &DrawingInput, poly: &Polyline, view: &View) {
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
                    poly.vertices[indices[0]],
                    poly.vertices[indices[indices.len() - 1]],
                );
                Point2::from((a.coords + d.coords) * 0.5)
            }
            _ => poly.vertices[mid],
        };
        let name = match part {
            Section::ArcBc => "Arc BC (predefined)".to_string(),
            Section::ArcAb => "Arc AB (synthesised)".to_string(),
            Section::LineDa => "Line DA".to_string(),
            Section::ArcCd => format!("Arc CD (R {})", fixed(l_oc, 3)),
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
                let q = view.map(poly.vertices[indices[indices.len() * 2 / 3]]);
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
    let len = offset.0.hypot(offset.1).max(1e-9);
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
                format!("rotate({} {} {})", c(angle), c(mid.0), c(mid.1)),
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
        if r < 1e-9 {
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
        format!("l_OC = {}", fixed(drawing.profile.design.l_oc, 3)),
    );
    radial(g, k.b, format!("r_B = {}", fixed(k.b.coords.norm(), 3)));
    let apart = |p: Point2, q: Point2| {
        let cos = p.coords.dot(&q.coords) / (p.coords.norm() * q.coords.norm()).max(1e-12);
        cos < 20f64.to_radians().cos()
    };
    if apart(k.a, k.b) && apart(k.a, k.c) {
        radial(g, k.a, format!("|OA| = {}", fixed(k.a.coords.norm(), 3)));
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
        c(from.0),
        c(from.1),
        c(r),
        c(r),
        c(to.0),
        c(to.1)
    );
    g.append(path(d, "dim").set("style", "marker-start: none"));
    let mid = at(222.0);
    g.append(
        text(mid.0 - 1.0, mid.1 + 3.5, "θ")
            .set("class", "h2 t-dim")
            .set("text-anchor", "end"),
    );
}

fn legend(g: &mut Group, at: Rect) {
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
}

// ---------------------------------------------------------------------------------------------
// Cable routing at three angles

const ROUTING: Rect = Rect {
    x: 15.0,
    y: 203.0,
    w: 205.0,
    h: 78.0,
};

fn routing_views(drawing: &DrawingInput, poly: &Polyline) -> Group {
    let design = &drawing.profile.design;
    let range = design.range;
    let angles = if (range - std::f64::consts::FRAC_PI_2).abs() < 1e-12 {
        [0.0, std::f64::consts::FRAC_PI_4, range]
    } else {
        [0.0, 0.5 * range, range]
    };
    // One box for all three, so that they share a scale.
    let model = pad(
        bounds(
            angles
                .iter()
                .flat_map(|&a| {
                    let rot = rotation_cw(a);
                    poly.vertices.iter().map(move |&p| rot * p)
                })
                .chain([design.f, design.e]),
        ),
        6.0,
    );
    let width = (ROUTING.w - 2.0 * 4.0) / 3.0;
    let mut g = Group::new().set("id", "routing");
    g.append(
        text(
            ROUTING.x,
            ROUTING.y - 9.0,
            "Cable routing (fixed frame), laid on the outline as exported",
        )
        .set("class", "h2"),
    );
    for (k, &angle) in angles.iter().enumerate() {
        let cell = Rect {
            x: ROUTING.x + k as f64 * (width + 4.0),
            y: ROUTING.y,
            w: width,
            h: ROUTING.h - 12.0,
        };
        g.append(routing_cell(drawing, poly, angle, cell, model));
    }
    g
}

/// One routing view: the pulley turned by `angle`, the pins and the cable with its contacts.
fn routing_cell(
    drawing: &DrawingInput,
    poly: &Polyline,
    angle: f64,
    cell: Rect,
    (min, max): (Point2, Point2),
) -> Group {
    let design = &drawing.profile.design;
    let view = View::fit(min, max, cell, &[]);
    let mut g = Group::new().set("class", "mini");
    let frame = Rect {
        x: cell.x,
        y: cell.y - 6.0,
        w: cell.w,
        h: cell.h + 18.0,
    };
    g.append(rect(frame, "box"));
    let title = format!("θ = {}°", fixed(angle.to_degrees(), 1));
    g.append(text(cell.x + 1.5, cell.y - 2.2, title).set("class", "h2"));
    let o = view.map(Point2::origin());
    let (lo, hi) = (view.map(min), view.map(max));
    g.append(line((lo.0, o.1), (hi.0, o.1), "centre"));
    g.append(line((o.0, hi.1), (o.0, lo.1), "centre"));
    let cable = validate::cable_path(poly, design, angle);
    if let Some(route) = &cable {
        g.append(path(cable_d(route, design.f, design.e, &view), "cable"));
    }
    g.append(outline_paths(drawing.outline, &view, angle));
    let (rot, corners) = (rotation_cw(angle), drawing.outline.corners());
    for (name, p) in [("B", corners.b), ("C", corners.c)] {
        let s = view.map(rot * p);
        g.append(dot(s, 0.35, "point"));
        g.append(label_away(s, o, 2.2, name, "small"));
    }
    if let Some(route) = &cable {
        for p in [route.wrap[0], route.wrap[route.wrap.len() - 1]] {
            g.append(dot(view.map(p), 0.5, "contact"));
        }
    }
    for (name, p) in [("F", design.f), ("E", design.e)] {
        let s = view.map(p);
        g.append(dot(s, 0.6, "pin"));
        let label = text(s.0 - 1.0, s.1 - 1.2, name);
        g.append(label.set("class", "small").set("text-anchor", "end"));
    }
    let caption = cable_caption(drawing, poly, angle, cable.as_ref());
    for (k, l) in wrap(&caption, 62).iter().enumerate() {
        let y = cell.y + cell.h + 5.5 + 2.4 * k as f64;
        g.append(text(cell.x + 1.5, y, l.as_str()).set("class", "tiny"));
    }
    g
}

/// Where the cable touches at `angle` and the true length error there.
fn cable_caption(
    drawing: &DrawingInput,
    poly: &Polyline,
    angle: f64,
    cable: Option<&validate::CablePath>,
) -> String {
    let Some(route) = cable else {
        return "no cable path: a pin is inside the pulley or the cable misses it".to_string();
    };
    let error = drawing
        .validation
        .rotation
        .curve
        .iter()
        .min_by(|a, b| (a.angle - angle).abs().total_cmp(&(b.angle - angle).abs()))
        .map_or(String::new(), |p| {
            format!(", true length error {} mm", signed(p.error, 4))
        });
    format!(
        "cable from F meets {}, leaves {} to E{error}",
        vertex_name(poly, route.f_contact),
        vertex_name(poly, route.e_contact),
    )
}

/// A polygon vertex in the paper's names: the corners, R_j on Arc BC, P_n on Arc AB.
fn vertex_name(poly: &Polyline, i: usize) -> String {
    let (b, a, d) = (
        poly.start_of(Section::ArcAb),
        poly.start_of(Section::LineDa),
        poly.start_of(Section::ArcCd),
    );
    match i {
        0 => "C (Arc BC)".to_string(),
        _ if i == b => "B".to_string(),
        _ if i == a => "A (Arc AB)".to_string(),
        _ if i == d => "D (Arc CD)".to_string(),
        _ if i < b => format!("R_{i} (Arc BC)"),
        _ if i < a => format!("P_{} (Arc AB)", i - b),
        _ => format!("vertex {i} (Arc CD)"),
    }
}

// ---------------------------------------------------------------------------------------------
// The error plot (Fig. 14)

const PLOT: Rect = Rect {
    x: 245.0,
    y: 24.0,
    w: 158.0,
    h: 52.0,
};

/// "Nice" tick step for a span: 1, 1.5, 2, 2.5, 3 or 5 × 10^k, at most about `count` ticks
/// (1.5 gives 15° steps over a 90° range).
fn tick_step(span: f64, count: f64) -> f64 {
    if span.is_nan() || span <= 0.0 {
        return 1.0;
    }
    let raw = span / count;
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let nice = [1.0, 1.5, 2.0, 2.5, 3.0, 5.0, 10.0]
        .into_iter()
        .find(|&n| n >= norm - 1e-9)
        .unwrap_or(10.0);
    nice * mag
}

/// Decimals that print every multiple of `step` exactly (0.025 → 3).
fn decimals_for(step: f64) -> usize {
    (0..=6)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-6
        })
        .unwrap_or(6)
}

/// The plotted curves, (angle in degrees, error in mm).
struct Series {
    e_t: Vec<(f64, f64)>,
    e_n: Vec<(f64, f64)>,
    check: Vec<(f64, f64)>,
}

impl Series {
    /// The method's own step record (e_t, e_n) is drawn only where it describes the exported
    /// outline: the paper's method on its own, unrounded outline. The envelope method's record
    /// is its design law, and a rounded outline is not the method's; there the true error is
    /// the rotation check's curve alone.
    fn new(drawing: &DrawingInput) -> Self {
        let profile = drawing.profile;
        let dtheta = profile.step_angle();
        let at = |n: usize| (n as f64 * dtheta).to_degrees();
        let own_record = profile.record_describes(drawing.outline);
        let steps = if own_record { &profile.steps[..] } else { &[] };
        Series {
            e_t: (own_record.then_some((0.0, 0.0)).into_iter())
                .chain(steps.iter().map(|s| (at(s.n), s.e_t)))
                .collect(),
            e_n: steps.iter().map(|s| (at(s.n), s.e_n)).collect(),
            check: (drawing.validation.rotation.curve.iter())
                .map(|p| (p.angle.to_degrees(), p.error))
                .collect(),
        }
    }
}

/// Axis ranges and ticks of a plot of error (mm) against joint angle (degrees) in `rect`;
/// `map` takes (degrees, mm) to the sheet.
struct Axes {
    rect: Rect,
    x_hi: f64,
    x_step: f64,
    y_lo: f64,
    y_hi: f64,
    y_step: f64,
}

/// How the tick labels of a plot are set: their class and their distances from the frame (mm).
struct TickLabels {
    class: &'static str,
    below: f64,
    left: f64,
    raise: f64,
}

/// The main plot's tick labels.
const PLOT_TICKS: TickLabels = TickLabels {
    class: "small",
    below: 3.5,
    left: 1.5,
    raise: 0.7,
};

impl Axes {
    /// Axes over 0 … `range_deg` and over `values` and 0, with about `y_count` ticks on y.
    fn fit(values: impl Iterator<Item = f64>, range_deg: f64, rect: Rect, y_count: f64) -> Self {
        let (lo, hi) = values.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let y_step = tick_step(hi - lo, y_count);
        let y_lo = (lo / y_step).floor() * y_step;
        let y_hi = ((hi / y_step).ceil() * y_step).max(y_lo + y_step);
        Axes {
            rect,
            x_hi: range_deg.max(1e-9),
            x_step: tick_step(range_deg, 6.0),
            y_lo,
            y_hi,
            y_step,
        }
    }

    fn new(series: &Series, range_deg: f64) -> Self {
        let all = series.e_t.iter().chain(&series.e_n).chain(&series.check);
        Axes::fit(all.map(|p| p.1), range_deg, PLOT, 6.0)
    }

    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let r = self.rect;
        (
            r.x + r.w * x / self.x_hi,
            r.y + r.h * (self.y_hi - y) / (self.y_hi - self.y_lo),
        )
    }

    /// Grid, tick labels and the zero line (the caller adds the frame over what it draws).
    fn draw_grid(&self, g: &mut Group, labels: &TickLabels) {
        let r = self.rect;
        let x_ticks = (self.x_hi / self.x_step + 1e-9).floor() as usize;
        for k in 0..=x_ticks {
            let x = k as f64 * self.x_step;
            let (sx, _) = self.map((x, 0.0));
            g.append(line((sx, r.y), (sx, r.y + r.h), "grid"));
            let label = text(
                sx,
                r.y + r.h + labels.below,
                fixed(x, decimals_for(self.x_step)),
            );
            g.append(
                label
                    .set("class", labels.class)
                    .set("text-anchor", "middle"),
            );
        }
        let y_ticks = ((self.y_hi - self.y_lo) / self.y_step + 1e-9).floor() as usize;
        for k in 0..=y_ticks {
            let y = self.y_lo + k as f64 * self.y_step;
            let (_, sy) = self.map((0.0, y));
            g.append(line((r.x, sy), (r.x + r.w, sy), "grid"));
            let label = text(
                r.x - labels.left,
                sy + labels.raise,
                fixed(y, decimals_for(self.y_step)),
            );
            g.append(label.set("class", labels.class).set("text-anchor", "end"));
        }
        let (_, zero) = self.map((0.0, 0.0));
        g.append(line((r.x, zero), (r.x + r.w, zero), "thin"));
    }

    /// The main plot's grid and its axis titles.
    fn draw(&self, g: &mut Group) {
        self.draw_grid(g, &PLOT_TICKS);
        g.append(rect(PLOT, "box"));
        let x_title = text(
            PLOT.x + PLOT.w / 2.0,
            PLOT.y + PLOT.h + 8.0,
            "joint angle θ (°)",
        );
        g.append(x_title.set("text-anchor", "middle"));
        let (tx, ty) = (PLOT.x - 11.0, PLOT.y + PLOT.h / 2.0);
        g.append(
            text(tx, ty, "length error (mm), > 0: cable longer")
                .set("text-anchor", "middle")
                .set("transform", format!("rotate(-90 {} {})", c(tx), c(ty))),
        );
    }
}

fn error_plot(drawing: &DrawingInput) -> Group {
    let series = Series::new(drawing);
    let axes = Axes::new(&series, drawing.profile.design.range.to_degrees());
    let mut g = Group::new().set("id", "error-plot");
    let title = "Length error during the motion (paper Fig. 14)";
    g.append(text(PLOT.x - 14.0, PLOT.y - 9.0, title).set("class", "h2"));
    axes.draw(&mut g);
    for (points, class) in [
        (&series.e_n, "curve-en"),
        (&series.e_t, "curve-et"),
        (&series.check, "curve-check"),
    ] {
        g.append(path(polyline_d(points.iter().map(|&p| axes.map(p))), class));
    }
    peak_marker(&mut g, &axes, &series, drawing.errors.e_peak);
    if let Some(env) = &drawing.profile.envelope {
        let (x0, y) = axes.map((0.0, env.e1));
        g.append(line((x0, y), (PLOT.x + PLOT.w, y), "cmp-e1"));
        let label = format!(
            "E1 = {} mm (forced by the pins and Arc BC)",
            fixed(env.e1, 4)
        );
        let t = text(PLOT.x + PLOT.w - 1.0, y - 0.8, label).set("class", "tiny");
        g.append(t.set("text-anchor", "end"));
    }
    plot_legend(
        &mut g,
        drawing.validation.rotation.curve.len(),
        !series.e_t.is_empty(),
    );
    g
}

/// The method's e_peak, marked where it occurs (on e_t or on an e_n).
fn peak_marker(g: &mut Group, axes: &Axes, series: &Series, e_peak: f64) {
    let found = (series.e_t.iter().chain(&series.e_n).chain(&series.check))
        .find(|p| p.1 == e_peak && e_peak != 0.0);
    let Some(&(px, py)) = found else {
        return;
    };
    let s = axes.map((px, py));
    g.append(dot(s, 0.7, "peak"));
    let right = px > 0.6 * axes.x_hi;
    g.append(
        text(
            s.0 + if right { -2.0 } else { 2.0 },
            s.1 + if py >= 0.0 { 4.0 } else { -2.0 },
            format!("e_peak = {} mm at {}°", signed(e_peak, 4), fixed(px, 2)),
        )
        .set("class", "h2")
        .set("text-anchor", if right { "end" } else { "start" }),
    );
}

/// The key inside the plot's upper left corner.
fn plot_legend(g: &mut Group, check_angles: usize, own_record: bool) {
    let check = (
        "curve-check",
        format!("rotation check: true error, {check_angles} angles"),
    );
    let rows = if own_record {
        vec![
            ("curve-et", "running e_t(n) (eq. 21)".to_string()),
            ("curve-en", "step error e_n (eq. 20)".to_string()),
            check,
        ]
    } else {
        vec![check]
    };
    let (lx, ly) = (PLOT.x + 3.0, PLOT.y + 4.0);
    g.append(
        Rectangle::new()
            .set("x", c(lx - 1.5))
            .set("y", c(ly - 3.0))
            .set("width", c(70.0))
            .set("height", c(3.2 * rows.len() as f64 + 0.9))
            .set("fill", "#fff")
            .set("fill-opacity", "0.85")
            .set("stroke", "#bbb")
            .set("stroke-width", "0.12"),
    );
    for (k, (class, label)) in rows.iter().enumerate() {
        let y = ly + 3.2 * k as f64;
        g.append(line((lx, y - 0.8), (lx + 7.0, y - 0.8), class));
        g.append(text(lx + 9.0, y, label.as_str()).set("class", "small"));
    }
}

// ---------------------------------------------------------------------------------------------
// Parameter table and validation summary

const TABLE: Rect = Rect {
    x: 232.0,
    y: 153.0,
    w: 171.0,
    h: 0.0,
};

/// One row of the parameter table: name and value.
type Row = (&'static str, String);

/// The design and the solver's switches.
fn design_rows(drawing: &DrawingInput) -> Vec<Row> {
    let p = drawing.profile;
    let d = &p.design;
    let k = drawing.outline.corners();
    let mm = |v: f64| format!("{} mm", fixed(v, 3));
    let point = |v: Point2| format!("({}, {}) mm", fixed(v.x, 3), fixed(v.y, 3));
    let o = &p.options;
    vec![
        (
            "joint range Θ",
            format!("{}°", fixed(d.range.to_degrees(), 3)),
        ),
        (
            "steps N (Δθ)",
            format!("{} ({}°)", o.steps, fixed(p.step_angle().to_degrees(), 4)),
        ),
        ("joint pulley r1", mm(d.r1)),
        ("pin F (Fx, Fy)", point(d.f)),
        ("pin E (Ex, Ey)", point(d.e)),
        ("l_OC", mm(d.l_oc)),
        ("dc", format!("{} mm/°", fixed(d.dc, 4))),
        ("r at B", mm(k.b.coords.norm())),
        ("|OA|", mm(k.a.coords.norm())),
        (
            "method",
            format!(
                "{:?}, first point {:?}, {:?}",
                o.method, o.first_convexity_point, o.unsolvable
            )
            .to_lowercase(),
        ),
    ]
}

/// The outcome: status, error figures, the check's agreement and the coupling angles.
fn figure_rows(drawing: &DrawingInput) -> Vec<Row> {
    let p = drawing.profile;
    let rotation = &drawing.validation.rotation;
    let errors = drawing.errors;
    let (lower, upper, free) = p.bound_counts();
    let status = match p.summary.failure {
        None => "satisfied".to_string(),
        Some(f) => format!("unsatisfied at step {} ({:?})", f.step, f.reason).to_lowercase(),
    };
    let up = drawing.upper_pulley_radius;
    let uncompensated = p.design.r1 * p.design.range;
    let degrees = |length: f64, decimals| fixed((length / up).to_degrees(), decimals);
    // The paper's method on its own outline reports its step record; otherwise the figures
    // are the rotation check's and the step record is a prediction (pipeline::analyse).
    let own_record = p.record_describes(drawing.outline);
    let (peak_is, record_is) = if own_record {
        ("e_peak (method)", "check vs running e_t")
    } else {
        ("e_peak (rotation check)", "check vs predicted e_t")
    };
    vec![
        ("status", status),
        (
            "steps on b_l / upper / free",
            format!("{lower} / {upper} / {free}"),
        ),
        (peak_is, format!("{} mm", signed(errors.e_peak, 4))),
        (
            "e_max (eq. 21 figure)",
            format!("{} mm", signed(errors.e_max_eq21, 4)),
        ),
        (
            "true peak (rotation check)",
            format!(
                "{} mm at {}°",
                signed(rotation.peak.error, 4),
                fixed(rotation.peak.angle.to_degrees(), 2)
            ),
        ),
        (record_is, format!("≤ {:.1e} mm", rotation.max_disagreement)),
        (
            "uncompensated r1·Θ",
            format!("{} mm", fixed(uncompensated, 3)),
        ),
        ("upper pulley radius", format!("{} mm", fixed(up, 3))),
        (
            "predicted coupling",
            format!(
                "{}° (true {}°)",
                degrees(errors.e_peak, 3),
                degrees(rotation.peak.error, 3)
            ),
        ),
        (
            "circular pulley coupling",
            format!("{}°", degrees(uncompensated, 2)),
        ),
    ]
}

fn parameter_table(drawing: &DrawingInput) -> Group {
    let mut g = Group::new().set("id", "parameters");
    g.append(text(TABLE.x, TABLE.y - 4.0, "Parameters and figures").set("class", "h2"));
    let col = TABLE.w / 2.0;
    let columns = [design_rows(drawing), figure_rows(drawing)];
    for (side, rows) in columns.iter().enumerate() {
        let x = TABLE.x + side as f64 * col;
        for (k, (name, value)) in rows.iter().enumerate() {
            let y = TABLE.y + 3.6 * k as f64 + 1.0;
            g.append(text(x, y, *name).set("class", "small"));
            let value = text(x + col - 3.0, y, value.as_str());
            g.append(value.set("class", "small mono").set("text-anchor", "end"));
            g.append(line((x, y + 1.0), (x + col - 3.0, y + 1.0), "rule"));
        }
    }
    let rows = columns.iter().map(Vec::len).max().unwrap_or(0) as f64;
    g.append(
        text(
            TABLE.x,
            TABLE.y + 3.6 * rows + 2.0,
            "coupling angle = length error / upper pulley radius; the paper measured 0.67° \
             (noncircular) and 77.74° (circular).",
        )
        .set("class", "tiny"),
    );
    g
}

const FINDINGS: Rect = Rect {
    x: 232.0,
    y: 203.0,
    w: 171.0,
    h: 52.0,
};

/// Wraps `s` into lines of at most `width` characters, at spaces.
fn wrap(s: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut current = String::new();
    for word in s.split_whitespace() {
        if !current.is_empty() && current.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut current));
        }
        if !current.is_empty() {
            current.push(' ');
        }
        current.push_str(word);
    }
    if !current.is_empty() {
        lines.push(current);
    }
    lines
}

fn findings_panel(v: &Validation) -> Group {
    let mut g = Group::new().set("id", "validation");
    let (e, w, i) = (
        v.count(Severity::Error),
        v.count(Severity::Warning),
        v.count(Severity::Info),
    );
    let (class, verdict) = if v.passed() {
        ("h2 t-pass", "PASSED")
    } else {
        ("h2 t-error", "FAILED")
    };
    let heading = format!("Validation {verdict}: {e} error(s), {w} warning(s), {i} note(s)");
    g.append(text(FINDINGS.x, FINDINGS.y - 4.0, heading).set("class", class));
    // Errors come first (the findings are sorted); one line stays free for "… more".
    let line_height = 2.5;
    let room = (FINDINGS.h / line_height).floor() as usize - 1;
    let mut used = 0;
    let mut shown = 0;
    for finding in v.findings() {
        let lines = finding_lines(finding);
        if used + lines.len() > room {
            break;
        }
        let y = FINDINGS.y + line_height * used as f64;
        finding_text(&mut g, finding.severity, &lines, y, line_height);
        used += lines.len();
        shown += 1;
    }
    if shown < v.findings().len() {
        let more = format!("… {} more finding(s) not shown", v.findings().len() - shown);
        let y = FINDINGS.y + line_height * used as f64;
        g.append(text(FINDINGS.x + 12.0, y, more).set("class", "tiny"));
    }
    g
}

/// One finding: its severity tag, then its wrapped lines.
fn finding_text(g: &mut Group, severity: Severity, lines: &[String], y: f64, step: f64) {
    let (tag_class, tag) = match severity {
        Severity::Error => ("tiny t-error", "ERROR"),
        Severity::Warning => ("tiny t-warning", "WARNING"),
        Severity::Info => ("tiny t-info", "note"),
    };
    g.append(text(FINDINGS.x, y, tag).set("class", tag_class));
    for (k, l) in lines.iter().enumerate() {
        let t = text(FINDINGS.x + 12.0, y + step * k as f64, l.as_str());
        g.append(t.set("class", "tiny"));
    }
}

fn finding_lines(f: &Finding) -> Vec<String> {
    wrap(&format!("{}: {}", f.check.name(), f.message), 150)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{Design, SolverOptions};
    use crate::profile::{self, outline};
    use crate::validate::Limits;

    fn drawing_of(design: &Design, steps: usize) -> String {
        drawing_with(design, steps, false)
    }

    /// The drawing of `design` at N = `steps`, with the panel of both methods when asked.
    fn drawing_with(design: &Design, steps: usize, both_methods: bool) -> String {
        let options = SolverOptions {
            steps,
            ..SolverOptions::default()
        };
        let p = profile::solve(design, &options);
        let o = outline::close(&p);
        let v = validate::run(&p, &o, &Limits::default());
        let m = both_methods.then(|| crate::compare::compare(design, &options, 0.005));
        let input = DrawingInput {
            name: "optimal",
            profile: &p,
            errors: &p.summary.errors,
            outline: &o,
            validation: &v,
            upper_pulley_radius: 15.0,
            methods: m.as_ref(),
        };
        let mut out = Vec::new();
        write(&input, &mut out).expect("writes to memory");
        String::from_utf8(out).expect("utf-8")
    }

    #[test]
    fn numbers_are_fixed_and_signed() {
        assert_eq!(fixed(-0.0001, 3), "0.000");
        assert_eq!(fixed(-1.5, 3), "\u{2212}1.500");
        assert_eq!(signed(0.11349, 4), "+0.1135");
        assert_eq!(signed(-0.0, 4), "0.0000");
        assert_eq!(c(-0.0004), "0.000");
        assert_eq!(scale_label(2.0), "2:1");
        assert_eq!(scale_label(0.5), "1:2");
        assert_eq!(scale_label(2.5), "2.5:1");
    }

    #[test]
    fn drawing_is_complete_and_deterministic() {
        let a = drawing_of(&Design::paper_optimum(), 90);
        let b = drawing_of(&Design::paper_optimum(), 90);
        assert_eq!(a, b);
        assert!(a.starts_with("<?xml"));
        assert!(a.contains(r#"width="420mm" height="297mm" viewBox="0 0 420 297""#));
        assert!(!a.contains("{{"), "unfilled template field");
        for label in [
            "Arc BC (predefined)",
            "Arc AB",
            "(synthesised)",
            "Line DA",
            "Arc CD (R 36.000)",
            "l_OC = 36.000",
            "r_B = 27.900",
            "|OA| = 14.895",
            "(\u{2212}45.000, 2.000)",
            "(36.000, \u{2212}20.000)",
            "e_peak = +0.1369 mm at 90.00°",
            "θ = 45.0°",
            "Validation PASSED",
            "predicted coupling",
        ] {
            assert!(a.contains(label), "missing {label}");
        }
        // Arc CD is a true arc on the sheet.
        assert!(
            a.contains(" A72.000 72.000 0 0 0 "),
            "no arc of radius 36 at 2:1"
        );
        assert!(!a.contains("-0.000"));
    }

    #[test]
    fn both_methods_panel() {
        let s = drawing_with(&Design::paper_optimum(), 90, true);
        for label in [
            "Both methods on the same pins",
            "paper: e_peak +0.1369 mm",
            "envelope: e_peak +0.0840 mm",
            "E1 = 0.0835 mm (forced)",
            "Use: the envelope method leaves",
            r#"class="cmp-paper""#,
            r#"class="cmp-envelope""#,
            r#"class="corner-flag""#,
        ] {
            assert!(s.contains(label), "missing {label}");
        }
    }

    #[test]
    fn unsatisfied_design_still_draws() {
        let s = drawing_of(
            &Design {
                dc: -0.2,
                ..Design::paper_optimum()
            },
            90,
        );
        assert!(s.contains("Validation FAILED"));
        assert!(s.contains("unsatisfied at step 1"));
    }
}
