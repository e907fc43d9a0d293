//! The tolerance budget's panel of the drawing: one horizontal bar per source (its first-order
//! term, mm), design sources in one colour and rig sources in another, each labelled with its
//! value; below them the as-built figures (p95 of the design sources and of all, after a rate
//! trim, each with its 95 % confidence interval and to the digits it supports, and the
//! backlash loop).
//!
//! Takes the budget (`tolerance::Budget`); gives one group, right of the findings (which wrap
//! narrower to leave it room), its heading on the findings' first line. Layout: the panel's box, the source labels, then `panel` (the
//! heading, the bars, their key and the figures line).

use super::view::{Rect, line, rect, text};
use crate::geom::eps;
use crate::geom::format::{fixed_text, interval_figures};
use crate::tolerance::{Budget, SourceKind, Term};
use ::svg::Node;
use ::svg::node::element::Group;

/// The panel's box, from its heading's baseline.
const PANEL: Rect = Rect {
    x: 336.0,
    y: 205.0,
    w: 67.0,
    h: 38.0,
};

/// Width of the label column (mm).
const LABELS: f64 = 17.0;
/// Room right of the longest bar for its value (mm).
const VALUE: f64 = 10.0;
/// Distance between bars (mm) and a bar's height.
const PITCH: f64 = 3.3;
const BAR: f64 = 1.8;

/// The label of a source on the sheet, with its tolerance.
fn label(term: &Term) -> String {
    let name = match term.source {
        "pin_f_x" => "pin F x",
        "pin_f_y" => "pin F y",
        "pin_e_x" => "pin E x",
        "pin_e_y" => "pin E y",
        "outline" => "outline",
        "phase" => "phase",
        "pulley_radius" => "r1",
        "cable_diameter" => "cable ⌀",
        other => other,
    };
    let unit = if term.source == "phase" { "°" } else { "" };
    format!("{name} ±{}{unit}", fixed_text(term.tolerance, 2))
}

fn class(kind: SourceKind) -> &'static str {
    match kind {
        SourceKind::Design => "bar-design",
        SourceKind::Rig => "bar-rig",
    }
}

/// The budget panel: heading, one bar per first-order term on a common scale, the key and the
/// as-built figures.
pub(super) fn panel(budget: &Budget) -> Group {
    let mut g = Group::new().set("id", "tolerance-budget");
    g.append(text(PANEL.x, PANEL.y, "Tolerance budget").set("class", "h2"));
    let note = "first-order term per source at ± its tolerance (mm)";
    g.append(text(PANEL.x, PANEL.y + 3.5, note).set("class", "tiny t-info"));
    let largest = (budget.first_order.iter())
        .map(|t| t.term_mm)
        .fold(0.0f64, f64::max)
        .max(eps::ZERO_LENGTH);
    let x0 = PANEL.x + LABELS;
    let span = PANEL.w - LABELS - VALUE;
    let top = PANEL.y + 5.0;
    for (k, term) in budget.first_order.iter().enumerate() {
        let y = top + PITCH * k as f64;
        g.append(text(PANEL.x, y + BAR - 0.2, label(term)).set("class", "tiny"));
        let w = span * term.term_mm / largest;
        let bar = Rect {
            x: x0,
            y,
            w,
            h: BAR,
        };
        g.append(rect(bar, class(term.kind)));
        let value = text(x0 + w + 1.0, y + BAR - 0.2, fixed_text(term.term_mm, 4));
        g.append(value.set("class", "tiny mono"));
    }
    let bottom = top + PITCH * budget.first_order.len() as f64;
    g.append(line((x0, top - 0.6), (x0, bottom - 0.6), "thin"));
    key(&mut g, bottom + 1.5);
    let (mc, trim) = (&budget.monte_carlo, &budget.trim);
    let figures = [
        format!(
            "p95 (95 % CI), mm: design {}, all {}",
            estimate(mc.design.p95, mc.design.p95_interval),
            estimate(mc.all.p95, mc.all.p95_interval)
        ),
        format!(
            "trimmed {}; backlash loop {} mm",
            estimate(trim.p95_after_mm, trim.p95_after_interval),
            fixed_text(budget.backlash.loop_mm, 4),
        ),
    ];
    for (k, line) in figures.into_iter().enumerate() {
        g.append(text(PANEL.x, bottom + 5.5 + 3.2 * k as f64, line).set("class", "tiny"));
    }
    g
}

/// "0.186 (0.182–0.190)": a p95 to the digits its interval supports.
fn estimate(v: f64, interval: [f64; 2]) -> String {
    let [v, lo, hi] = interval_figures(v, interval).map(|s| s.replace('-', "\u{2212}"));
    format!("{v} ({lo}–{hi})")
}

/// The key of the two colours, its swatches' tops at `y`.
fn key(g: &mut Group, y: f64) {
    let entries = [
        (SourceKind::Design, "design: pins, outline, phase", 0.0),
        (SourceKind::Rig, "rig: r1, cable", 36.0),
    ];
    for (kind, words, dx) in entries {
        let swatch = Rect {
            x: PANEL.x + dx,
            y,
            w: 4.0,
            h: BAR,
        };
        g.append(rect(swatch, class(kind)));
        let t = text(PANEL.x + dx + 5.0, y + BAR - 0.2, words);
        g.append(t.set("class", "tiny"));
    }
}
