//! robot.svg: the robot's sheet — the coupling matrices before and after compensation, the
//! predicted upper-joint coupling angles and each shaft's stack of parts.
//!
//! Takes the robot's name, its `Coupling`, `CouplingAngles` and `Shaft`s; gives an A4 landscape
//! SVG in millimetres (1 user unit = 1 mm). Serialiser only; fixed decimals, no time stamps.
//! The shafts' axial scale is a `render::chart` axis (no ticks: each part is labelled with its
//! span).

use crate::geom::format::fixed;
use crate::render::chart::PlotAxis;
use crate::robot::coupling::{Coupling, CouplingAngles};
use crate::robot::layout::Shaft;
use std::fmt::Write as _;

const W: f64 = 297.0;
const H: f64 = 210.0;
const ROW: f64 = 5.0;
const NAME_COL: f64 = 34.0;
const COL: f64 = 26.0;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn text(out: &mut String, x: f64, y: f64, class: &str, s: &str) {
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" class="{class}">{}</text>"#,
        fixed(x, 2),
        fixed(y, 2),
        esc(s)
    );
}

fn cell(v: Option<f64>, decimals: usize) -> String {
    match v {
        None => "drives".to_string(),
        Some(0.0) => "—".to_string(),
        Some(x) => crate::geom::format::signed(x, decimals),
    }
}

/// One matrix as a table with its title at (x, y); returns the y below it.
fn matrix(
    out: &mut String,
    x: f64,
    y: f64,
    title: &str,
    c: &Coupling,
    m: &[Vec<Option<f64>>],
    decimals: usize,
) -> f64 {
    text(out, x, y, "h2", title);
    let mut yy = y + ROW + 1.0;
    for (j, name) in c.joints.iter().enumerate() {
        text(out, x + NAME_COL + COL * j as f64, yy, "head", name);
    }
    for (row, name) in m.iter().zip(&c.cables) {
        yy += ROW;
        text(out, x, yy, "cell", name);
        for (j, v) in row.iter().enumerate() {
            text(
                out,
                x + NAME_COL + COL * j as f64,
                yy,
                "cell",
                &cell(*v, decimals),
            );
        }
    }
    yy + ROW + 4.0
}

fn angle_table(out: &mut String, x: f64, y: f64, angles: &[CouplingAngles]) -> f64 {
    text(
        out,
        x,
        y,
        "h2",
        "Predicted upper-joint coupling (every joint below over its range)",
    );
    let mut yy = y + ROW + 1.0;
    for (k, h) in ["driven joint", "pulley r (mm)", "before (°)", "after (°)"]
        .iter()
        .enumerate()
    {
        text(out, x + 32.0 * k as f64, yy, "head", h);
    }
    for a in angles {
        yy += ROW;
        let cells = [
            a.joint.clone(),
            fixed(a.pulley_radius, 3),
            fixed(a.before_deg, 3),
            fixed(a.after_deg, 5),
        ];
        for (k, s) in cells.iter().enumerate() {
            text(out, x + 32.0 * k as f64, yy, "cell", s);
        }
    }
    yy + ROW + 4.0
}

/// Each shaft's parts as bars, one column per shaft, to one axial scale.
fn shafts(out: &mut String, x: f64, y: f64, shafts: &[Shaft]) {
    text(out, x, y, "h2", "Shafts (axial stack, hub faces down)");
    let tallest = shafts
        .iter()
        .flat_map(|s| s.parts.last().map(|p| p.top))
        .fold(1.0f64, f64::max);
    let (base, span) = (y + 80.0, 70.0);
    let axial = PlotAxis::bare(0.0, tallest);
    let on_sheet = |z: f64| Some(base - span * axial.fraction(z)?);
    for (k, s) in shafts.iter().enumerate() {
        let cx = x + 4.0 + 40.0 * k as f64;
        text(out, cx, base + 6.0, "head", &s.joint);
        let _ = writeln!(
            out,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}" class="axis"/>"#,
            fixed(cx + 4.0, 2),
            fixed(base + 2.0, 2),
            fixed(cx + 4.0, 2),
            fixed(base - span - 4.0, 2)
        );
        for p in &s.parts {
            let (Some(top), Some(bottom)) = (on_sheet(p.top), on_sheet(p.bottom)) else {
                continue;
            };
            let _ = writeln!(
                out,
                r#"<rect x="{}" y="{}" width="8" height="{}" class="part"/>"#,
                fixed(cx, 2),
                fixed(top, 2),
                fixed(bottom - top, 2)
            );
            let mid = 0.5 * (top + bottom);
            text(out, cx + 10.0, mid - 0.8, "cell", &p.part);
            let span = format!("{}–{} mm", fixed(p.bottom, 2), fixed(p.top, 2));
            text(out, cx + 10.0, mid + 3.0, "cell", &span);
        }
    }
}

/// The sheet.
pub fn render(name: &str, c: &Coupling, angles: &[CouplingAngles], shaft_list: &[Shaft]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}mm" height="{H}mm" viewBox="0 0 {W} {H}">"#
    );
    out.push_str(
        "<style>text { font-family: sans-serif; } .h1 { font-size: 6px; font-weight: bold; } \
         .h2 { font-size: 4px; font-weight: bold; } .head { font-size: 3.2px; font-weight: bold; } \
         .cell { font-size: 3.2px; } .part { fill: #c6dbef; stroke: #08519c; stroke-width: 0.3; } \
         .axis { stroke: #555; stroke-width: 0.3; stroke-dasharray: 2 1; }</style>\n",
    );
    let _ = writeln!(
        out,
        r#"<rect x="5" y="5" width="{}" height="{}" fill="none" stroke="black" stroke-width="0.5"/>"#,
        W - 10.0,
        H - 10.0
    );
    let title = format!("Robot {name}: coupling ∂l/∂q, mm of cable length over each joint's range");
    text(&mut out, 12.0, 16.0, "h1", &title);
    let y = matrix(
        &mut out,
        12.0,
        28.0,
        "Before: circular pulleys (±r·Θ of the joint passed)",
        c,
        &c.before,
        3,
    );
    let y = matrix(
        &mut out,
        12.0,
        y,
        "After: the designed pulleys (each passing's peak residual)",
        c,
        &c.after,
        6,
    );
    angle_table(&mut out, 12.0, y, angles);
    shafts(&mut out, 170.0, 28.0, shaft_list);
    out.push_str("</svg>\n");
    out
}
