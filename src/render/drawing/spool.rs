//! drawing.svg of a spool pulley, on the drawing's A3 sheet (`templates/sheet.svg`).
//!
//! Takes a `SpoolDrawing`: the spec, the law's outline and its rotation check (or the law's
//! refusal), the built part when there is one, and the problems; gives an SVG in millimetres.
//! The sheet shows:
//! - the part in the body frame at θ = 0 at a standard scale: the outline the cable's centre
//!   line runs on, the groove bottom, the flange, the hub and the bore, the anchor A and its
//!   cable-end hole, guide S where it is at θ = 0 and where it has turned to at θ = Θ (the body
//!   frame turns with the pulley), the cable at θ = 0 (A straight to S) and at θ = Θ (wound
//!   from A, then free to S);
//! - the torque the check finds on the exported outline, τ = T·p, and the target τ*, against
//!   the pulley's turn (the report's `law.curve` figures, at every check angle);
//! - the torque error τ − τ* against the turn;
//! - the figures: law, spring, guide, errors, part, and the problems when there are any.
//!
//! Serialiser only; every number has fixed decimals, nothing depends on time or environment.

use super::plot::{MAIN, axes, curve};
use super::sheet;
use super::view::{Rect, SCALES, View, bounds, dot, label_away, line, pad, path, polyline_d};
use super::view::{scale_label, text};
use crate::analysis::BuiltPart;
use crate::geom::format::{fixed_text, signed};
use crate::geom::{Contour, Point2, rotation_ccw};
use crate::law::{SpoolAnalysis, SpoolError};
use crate::model::law::Target;
use crate::render::chart::{Along, Chart, KeyBox, Legend, Paint, PlotAxis, Swatch, TickRule};
use crate::spec::SpoolSpec;
use ::svg::Node;
use ::svg::node::element::Group;
use std::io::{self, Write};

/// The part view's box on the sheet.
const VIEW: Rect = Rect {
    x: 18.0,
    y: 24.0,
    w: 205.0,
    h: 225.0,
};

/// The torque plot's box.
const TORQUE: Rect = Rect {
    x: 250.0,
    y: 28.0,
    w: 150.0,
    h: 62.0,
};

/// The torque error plot's box.
const ERROR: Rect = Rect {
    x: 250.0,
    y: 112.0,
    w: 150.0,
    h: 36.0,
};

/// Where the figures start, and their line pitch (mm).
const FIGURES: (f64, f64) = (236.0, 164.0);
const PITCH: f64 = 3.3;

/// Chord tolerance of the contours as drawn (mm on the part).
const DRAW_TOLERANCE: f64 = 0.01;

/// Everything the spool drawing shows.
#[derive(Clone, Debug)]
pub struct SpoolDrawing<'a> {
    /// The spec.
    pub spec: &'a SpoolSpec,
    /// The law's outline and check, or why it gave none.
    pub analysis: Result<&'a SpoolAnalysis, &'a SpoolError>,
    /// The part, when it was made.
    pub built: Option<&'a BuiltPart>,
    /// What the check and the part find wrong (empty when it passed).
    pub problems: Vec<String>,
}

/// Writes the drawing as SVG.
pub fn write(d: &SpoolDrawing, mut w: impl Write) -> io::Result<()> {
    w.write_all(render(d).as_bytes())
}

/// The drawing as an SVG document.
pub fn render(d: &SpoolDrawing) -> String {
    let mut groups = Vec::new();
    let mut scale = "—".to_string();
    if let Ok(a) = d.analysis {
        let (g, s) = part_view(d, a);
        groups.push(g);
        scale = s;
        groups.push(torque_plot(a));
        groups.push(error_plot(a));
    }
    groups.push(figures(d));
    let content: Vec<String> = groups.iter().map(|g| g.to_string()).collect();
    let status = if d.problems.is_empty() && d.analysis.is_ok() {
        "PASSED".to_string()
    } else {
        format!("FAILED: {} problem(s)", d.problems.len().max(1))
    };
    sheet::page_of(
        &d.spec.name,
        "spool pulley: outline synthesised for a prescribed torque",
        &scale,
        &status,
        &content.join("\n"),
    )
}

/// A closed contour as a polygon path of `class`.
fn closed(contour: &Contour<impl Clone>, view: &View, class: &str) -> ::svg::node::element::Path {
    let points = contour.flatten(DRAW_TOLERANCE).points;
    let mut d = polyline_d(points.iter().map(|&p| view.map(p)));
    d.push_str(" Z");
    path(d, class)
}

/// The part at θ = 0 in the body frame, and its scale's label.
fn part_view(d: &SpoolDrawing, a: &SpoolAnalysis) -> (Group, String) {
    let law = &a.law;
    let s0 = law.guide.at;
    let s_end = rotation_ccw(law.range) * s0;
    let outline = Contour::polygon(a.spool.polygon.clone());
    let outer = match d.built {
        Some(b) => b.part.flange.flatten(DRAW_TOLERANCE).points,
        None => a.spool.polygon.clone(),
    };
    let model = pad(
        bounds(outer.iter().copied().chain([s0, s_end, Point2::origin()])),
        6.0,
    );
    let view = View::fit(model.0, model.1, VIEW, &SCALES);
    let mut g = Group::new().set("id", "spool-view");
    let title = format!(
        "Spool pulley at θ = 0, body frame, scale {}",
        scale_label(view.scale)
    );
    g.append(text(VIEW.x, VIEW.y - 6.0, title).set("class", "h2"));
    let frame_note =
        "the pulley turns clockwise by θ, so in its own frame S turns counter-clockwise";
    g.append(text(VIEW.x, VIEW.y - 2.0, frame_note).set("class", "small"));
    let o = view.map(Point2::origin());
    g.append(line((o.0 - 4.0, o.1), (o.0 + 4.0, o.1), "centre"));
    g.append(line((o.0, o.1 - 4.0), (o.0, o.1 + 4.0), "centre"));
    if let Some(b) = d.built {
        let p = &b.part;
        g.append(closed(&p.flange, &view, "thin"));
        g.append(closed(&p.core, &view, "hidden"));
        g.append(closed(&p.hub_contour, &view, "hidden"));
        g.append(closed(&p.bore.contour(), &view, "thin"));
    }
    g.append(closed(&outline, &view, "arc-bc"));
    // The cable at Θ: wound from A along the outline, then free to S where it has turned to.
    let wound: Vec<(f64, f64)> = (a.spool.wound.iter().map(|&p| view.map(p)))
        .chain([view.map(s_end)])
        .collect();
    g.append(path(polyline_d(wound), "curve-check"));
    let anchor = a.spool.polygon[a.spool.anchor];
    let (pa, ps0, ps1) = (view.map(anchor), view.map(s0), view.map(s_end));
    g.append(line(pa, ps0, "cable"));
    if let Some(h) = d.built.and_then(|b| b.part.anchor_hole) {
        let c = view.map(h.center);
        g.append(dot(c, h.radius() * view.scale, "edge"));
        let note = format!("cable-end hole ⌀{}", fixed_text(h.diameter, 2));
        let below = (c.0, c.1 + h.radius() * view.scale + 3.0);
        g.append(
            text(below.0, below.1, note)
                .set("class", "small")
                .set("text-anchor", "middle"),
        );
    }
    g.append(dot(pa, 0.7, "contact"));
    let a_note = format!(
        "A anchor ({}, {})",
        fixed_text(anchor.x, 2),
        fixed_text(anchor.y, 2)
    );
    g.append(label_away(pa, o, 3.0, &a_note, "small"));
    g.append(dot(ps0, 1.0, "pin"));
    let s_word = match law.guide.guide {
        None => "eyelet".to_string(),
        Some(gd) => format!("post ⌀{}", fixed_text(gd.diameter, 2)),
    };
    let s_note = format!(
        "S at θ = 0: {s_word} ({}, {})",
        fixed_text(s0.x, 2),
        fixed_text(s0.y, 2)
    );
    g.append(label_away(ps0, o, 3.0, &s_note, "small"));
    g.append(dot(ps1, 0.7, "pin"));
    let s1_note = format!("S at θ = Θ = {}°", fixed_text(law.range.to_degrees(), 1));
    g.append(label_away(ps1, o, 3.0, &s1_note, "small"));
    g.append(label_away(o, pa, 3.0, "O", "small"));
    g.append(view_key(&view));
    (g, scale_label(view.scale))
}

/// The part view's key in its lower left corner.
fn view_key(_view: &View) -> Group {
    let line_row = |class| Swatch::Line(Paint::class(class));
    let rows = vec![
        (
            line_row("arc-bc"),
            "outline: the cable's centre line".to_string(),
        ),
        (
            line_row("hidden"),
            "groove bottom, hub (hidden)".to_string(),
        ),
        (line_row("thin"), "flange, bore".to_string()),
        (line_row("cable"), "cable at θ = 0: A to S".to_string()),
        (
            line_row("curve-check"),
            "cable at θ = Θ: wound from A, free to S".to_string(),
        ),
    ];
    let key = Legend {
        at: (VIEW.x + 3.0, VIEW.y + VIEW.h - 17.0),
        pitch: (0.0, 3.2),
        swatch: 7.0,
        mid: 0.8,
        size: 1.8,
        gap: 9.0,
        text: Paint::class("small"),
        key_box: Some(KeyBox {
            paint: Paint::class("key"),
            width: 66.0,
            left: 1.5,
            above: 3.0,
            below: 1.1,
        }),
    };
    key.draw(&MAIN, &rows)
}

/// (θ in degrees, value) of every check sample.
fn series(a: &SpoolAnalysis, value: fn(&crate::law::WindSample) -> f64) -> Vec<(f64, f64)> {
    (a.check.samples.iter())
        .map(|s| (s.theta.to_degrees(), value(s)))
        .collect()
}

/// A chart over the pulley's turn 0 … Θ with y over `values` and 0.
fn turn_chart(a: &SpoolAnalysis, frame: Rect, values: &[(f64, f64)], y_count: f64) -> Chart {
    Chart {
        frame,
        x: PlotAxis::exact(0.0, a.law.range.to_degrees(), TickRule::fine(6.0)),
        y: PlotAxis::nice(
            values.iter().map(|p| p.1).chain([0.0]),
            TickRule::fine(y_count),
        ),
        look: &MAIN,
    }
}

/// Torque and target against the turn.
fn torque_plot(a: &SpoolAnalysis) -> Group {
    let torque = series(a, |s| s.torque);
    let target = series(a, |s| s.target);
    let both: Vec<(f64, f64)> = torque.iter().chain(&target).copied().collect();
    let chart = turn_chart(a, TORQUE, &both, 5.0);
    let mut g = Group::new().set("id", "torque-plot");
    let title =
        "Torque on the pulley τ = T·p (rotation check of the outline as exported) and target τ*";
    g.append(text(TORQUE.x - 14.0, TORQUE.y - 8.0, title).set("class", "h2"));
    axes(&mut g, &chart, &[]);
    g.append(chart.x_title("pulley turn θ (°)", 8.0, Along::Middle));
    g.append(chart.y_title("torque (N·mm)", 11.0));
    g.append(curve(&chart, &target, "curve-et"));
    g.append(curve(&chart, &torque, "curve-check"));
    let rows = vec![
        (
            Swatch::Line(Paint::class("curve-et")),
            format!("target τ*: {}", target_words(&a.law.target)),
        ),
        (
            Swatch::Line(Paint::class("curve-check")),
            format!(
                "τ = T·p on the exported outline, {} angles",
                a.check.samples.len()
            ),
        ),
    ];
    // Bottom right: every target here ends away from 0 (a cable only pulls), so the corner
    // below its right end is free.
    let width = 86.0;
    let at = (TORQUE.right() - width - 1.0, TORQUE.bottom() - 8.5);
    g.append(legend(at, width).draw(&MAIN, &rows));
    g
}

/// τ − τ* against the turn.
fn error_plot(a: &SpoolAnalysis) -> Group {
    let error: Vec<(f64, f64)> = (a.check.samples.iter())
        .map(|s| (s.theta.to_degrees(), s.torque - s.target))
        .collect();
    let chart = turn_chart(a, ERROR, &error, 4.0);
    let mut g = Group::new().set("id", "torque-error-plot");
    let title = format!(
        "Torque error τ − τ*: peak {} N·mm = {} % of the target's peak, at θ = {}°",
        fixed_text(a.check.torque_error.0, 4),
        fixed_text(a.check.torque_error_percent(), 4),
        fixed_text(a.check.torque_error.1.to_degrees(), 2)
    );
    g.append(text(ERROR.x - 14.0, ERROR.y - 5.0, title).set("class", "small"));
    axes(&mut g, &chart, &[]);
    g.append(chart.x_title("pulley turn θ (°)", 8.0, Along::Middle));
    g.append(chart.y_title("N·mm", 11.0));
    g.append(curve(&chart, &error, "curve-en"));
    let note = "between the solver's steps the cable leaves from a vertex of the polygon, so the error swings within each step";
    g.append(text(ERROR.x, ERROR.bottom() + 12.0, note).set("class", "tiny"));
    g
}

fn legend(at: (f64, f64), width: f64) -> Legend {
    Legend {
        at,
        pitch: (0.0, 3.2),
        swatch: 7.0,
        mid: 0.8,
        size: 1.8,
        gap: 9.0,
        text: Paint::class("small"),
        key_box: Some(KeyBox {
            paint: Paint::class("key"),
            width,
            left: 1.5,
            above: 3.0,
            below: 1.1,
        }),
    }
}

/// The target in words.
fn target_words(t: &Target) -> String {
    match t {
        Target::Gravity {
            mass_kg,
            arm_mm,
            at,
        } => format!(
            "gravity, {} kg at {} mm, {}° past the vertical at θ = 0",
            fixed_text(*mass_kg, 3),
            fixed_text(*arm_mm, 1),
            fixed_text(at.to_degrees(), 1)
        ),
        Target::Constant { torque_nmm } => {
            format!("constant {} N·mm", fixed_text(*torque_nmm, 1))
        }
        Target::Table(p) => format!("table of {} rows (PCHIP)", p.rows().count()),
    }
}

/// The figures and the problems, one line each.
fn figures(d: &SpoolDrawing) -> Group {
    let law = &d.spec.law;
    let mut lines = vec![
        ("h2", "Figures".to_string()),
        (
            "small",
            format!(
                "spring {} N/mm, preload {} N; turn Θ = {}°; cable ⌀{}",
                fixed_text(law.spring.stiffness, 3),
                fixed_text(law.spring.preload, 2),
                fixed_text(law.range.to_degrees(), 1),
                fixed_text(d.spec.cable_diameter, 2)
            ),
        ),
    ];
    match d.analysis {
        Ok(a) => {
            let c = &a.check;
            let x0 = a.law.initial_extension();
            let last = c.samples.last().map_or(0.0, |s| s.length);
            lines.push((
                "small",
                format!(
                    "spring extension {} → {} mm, tension {} → {} N",
                    fixed_text(x0, 2),
                    fixed_text(x0 + last, 2),
                    fixed_text(law.spring.stiffness * x0, 2),
                    fixed_text(law.spring.stiffness * (x0 + last), 2)
                ),
            ));
            lines.push((
                "small",
                format!(
                    "length error {} mm at θ = {}°; outline {} vertices, radius ≤ {} mm",
                    signed(c.length_error.0, 5),
                    fixed_text(c.length_error.1.to_degrees(), 2),
                    a.spool.polygon.len(),
                    fixed_text(a.overall_radius(), 2)
                ),
            ));
        }
        Err(e) => lines.push(("small", format!("no outline: {e}"))),
    }
    if let Ok(a) = d.analysis {
        let at = a.spool.polygon[a.spool.anchor];
        let s0 = law.guide.at;
        lines.push((
            "small",
            format!(
                "anchor A ({}, {}) on the outline; guide S ({}, {}), {}",
                fixed_text(at.x, 3),
                fixed_text(at.y, 3),
                fixed_text(s0.x, 2),
                fixed_text(s0.y, 2),
                law.guide.guide.map_or("an eyelet".to_string(), |g| format!(
                    "a post ⌀{}",
                    fixed_text(g.diameter, 2)
                ))
            ),
        ));
    }
    if let Some(h) = d.built.and_then(|b| b.part.anchor_hole) {
        lines.push((
            "small",
            format!(
                "cable-end hole ⌀{} at ({}, {}), wall {} mm to the groove bottom, through {}",
                fixed_text(h.diameter, 2),
                fixed_text(h.center.x, 3),
                fixed_text(h.center.y, 3),
                fixed_text(h.wall, 2),
                if h.through_hub {
                    "every layer"
                } else {
                    "the flanges and the core"
                }
            ),
        ));
    }
    if let Some(b) = d.built {
        let p = &b.part;
        lines.push((
            "small",
            format!(
                "{}, width {}; bore ⌀{}{}",
                p.hub.describe(|v| fixed_text(v, 2)),
                fixed_text(p.params.hub_width, 2),
                fixed_text(2.0 * p.bore.radius, 2),
                p.bore
                    .flat_depth
                    .map_or(String::new(), |f| format!(", D-flat {}", fixed_text(f, 2)))
            ),
        ));
        lines.push((
            "small",
            format!(
                "part radius {} mm, height {} mm as printed",
                fixed_text(b.extent.overall_radius, 2),
                fixed_text(b.print.height, 2)
            ),
        ));
    }
    for p in &d.problems {
        for l in super::view::wrap(p, 95) {
            lines.push(("small", l));
        }
    }
    let mut g = Group::new().set("id", "figures");
    for (k, (class, l)) in lines.iter().enumerate() {
        g.append(text(FIGURES.0, FIGURES.1 + PITCH * k as f64, l.as_str()).set("class", *class));
    }
    g
}
