//! The error plot of the drawing (the paper's Fig. 14): e_n and the running e_t against the
//! joint angle with e_peak marked, and the rotation check's true length error over them; behind
//! them, when the drawing has a tolerance budget, the as-built band (p5–p95 of Δ(θ) over the
//! budget's all-source Monte Carlo samples). The panels' smaller plots of true error curves
//! (both methods, a pair's two grooves) are drawn here too (`curves_panel`).
//!
//! Takes the drawing input; gives one group, drawn with `render::chart` in the sheet's classes.
//! Layout: the plot's box, the plotted curves (`ErrorCurves`), the drawing's chart looks and
//! its error chart (joint angle against error, y out to whole steps over the curves and 0),
//! the panels' curves, then the main plot, its e_peak marker and its legend.

use super::DrawingInput;
use super::view::{dot, text};
use crate::cable::CurvePoint;
use crate::geom::format::{fixed_text, signed};
use crate::model::Design;
use crate::render::chart::{
    Along, Chart, KeyBox, Legend, Look, Paint, PlotAxis, Rect, Series, Swatch, TickRule,
};
use ::svg::Node;
use ::svg::node::element::Group;

pub(super) const PLOT: Rect = Rect {
    x: 245.0,
    y: 24.0,
    w: 158.0,
    h: 52.0,
};

/// The plotted curves, (angle in degrees, error in mm), and the band, (angle in degrees, p5,
/// p95 in mm).
struct ErrorCurves {
    e_t: Vec<(f64, f64)>,
    e_n: Vec<(f64, f64)>,
    check: Vec<(f64, f64)>,
    band: Vec<(f64, f64, f64)>,
}

impl ErrorCurves {
    /// The method's own step record (e_t, e_n) is drawn only where it describes the exported
    /// outline: the paper's method on its own, unrounded outline. The envelope method's record
    /// is its design law, and a rounded outline is not the method's; there the true error is
    /// the rotation check's curve alone.
    fn new(drawing: &DrawingInput) -> Self {
        let profile = drawing.profile;
        let dtheta = profile.step_angle();
        // x is the joint's travel: the pulley's angle over the belt ratio.
        let k = profile.design.ratio;
        let at = |n: usize| (n as f64 * dtheta / k).to_degrees();
        let own_record = profile.record_describes(drawing.outline);
        let steps = if own_record { &profile.steps[..] } else { &[] };
        ErrorCurves {
            e_t: (own_record.then_some((0.0, 0.0)).into_iter())
                .chain(steps.iter().map(|s| (at(s.n), s.e_t)))
                .collect(),
            e_n: steps.iter().map(|s| (at(s.n), s.e_n)).collect(),
            check: (drawing.validation.rotation.curve.iter())
                .map(|p| ((p.angle / k).to_degrees(), p.error))
                .collect(),
            band: (drawing.tolerance.iter().flat_map(|b| &b.band))
                .map(|p| ((p.angle / k).to_degrees(), p.p5, p.p95))
                .collect(),
        }
    }
}

/// The drawing's chart look: the classes of the sheet's stylesheet, coordinates as `coord`
/// writes them, tick labels with a true minus; the main plot's labels in `small`.
pub(super) const MAIN: Look = Look {
    decimals: 3,
    trim: false,
    true_minus: true,
    grid: &[("class", "grid")],
    tick_label: &[("class", "small")],
    frame: &[("class", "box")],
    zero: &[("class", "thin")],
    below: 3.5,
    left: 1.5,
    drop: 0.7,
};

/// The panels' smaller plots: tick labels in `tiny`, closer to the frame.
const PANEL_LOOK: Look = Look {
    tick_label: &[("class", "tiny")],
    below: 3.0,
    left: 1.0,
    drop: 0.6,
    ..MAIN
};

/// A chart of error (mm) against the joint's travel 0 … Θ (degrees) in `frame`: y over
/// `values` and 0 out to whole steps, about `y_count` of them; x labels read the joint's angle
/// (from its home angle).
fn error_chart(
    values: impl Iterator<Item = f64>,
    design: &Design,
    frame: Rect,
    y_count: f64,
    look: &'static Look,
) -> Chart {
    Chart {
        frame,
        x: PlotAxis::exact(0.0, design.range.to_degrees(), TickRule::fine(6.0))
            .labelled_from(design.home.to_degrees()),
        y: PlotAxis::nice(values.chain([0.0]), TickRule::fine(y_count)),
        look,
    }
}

/// The grid, the zero line and the frame of `chart`, with `lines` (value, class) across it
/// between them.
/// The chart's grid, its zero line, a line across at each `(y, class)` and its frame.
pub(super) fn axes(g: &mut Group, chart: &Chart, lines: &[(f64, &'static str)]) {
    g.append(chart.grid());
    if let Some(zero) = chart.zero_line() {
        g.append(zero);
    }
    for &(y, class) in lines {
        if let Some(l) = chart.across(y, &Paint::class(class)) {
            g.append(l);
        }
    }
    g.append(chart.frame_rect());
}

/// `points` as a line of `class`.
pub(super) fn curve(chart: &Chart, points: &[(f64, f64)], class: &'static str) -> Group {
    chart.series(&Series {
        points,
        line: Some(Paint::class(class)),
        dots: None,
    })
}

/// A panel's true error curves (rotation check) on one chart in `frame`: the lines `across`
/// (value, class), one curve per (points, class), the x title and the key of `rows`,
/// `key_width` wide, in the upper left corner.
pub(super) fn curves_panel(
    frame: Rect,
    design: &Design,
    curves: &[(&[CurvePoint], &'static str)],
    across: &[(f64, &'static str)],
    rows: &[(&'static str, String)],
    key_width: f64,
) -> Group {
    let values =
        (curves.iter().flat_map(|c| c.0.iter().map(|p| p.error))).chain(across.iter().map(|a| a.0));
    let chart = error_chart(values, design, frame, 4.0, &PANEL_LOOK);
    let mut g = Group::new();
    axes(&mut g, &chart, across);
    for (points, class) in curves {
        let points: Vec<(f64, f64)> = (points.iter())
            .map(|p| ((p.angle / design.ratio).to_degrees(), p.error))
            .collect();
        g.append(curve(&chart, &points, class));
    }
    let x_title = chart.x_title("θ (°), error in mm", 6.0, Along::End);
    g.append(x_title.set("class", "tiny"));
    let key = Legend {
        at: (frame.x + 2.0, frame.y + 3.0),
        pitch: (0.0, 2.4),
        swatch: 5.0,
        mid: 0.6,
        size: 1.2,
        gap: 6.5,
        text: Paint::class("tiny"),
        key_box: Some(KeyBox {
            paint: Paint::class("key"),
            width: key_width,
            left: 1.0,
            above: 2.3,
            below: 0.5,
        }),
    };
    let rows: Vec<(Swatch, String)> = (rows.iter())
        .map(|(class, label)| (Swatch::Line(Paint::class(class)), label.clone()))
        .collect();
    g.append(key.draw(&PANEL_LOOK, &rows));
    g
}

/// The error plot: the curves over the axes, e_peak marked, E1 when the envelope method gave it.
pub(super) fn error_plot(drawing: &DrawingInput) -> Group {
    let series = ErrorCurves::new(drawing);
    let all = series.e_t.iter().chain(&series.e_n).chain(&series.check);
    let band = series.band.iter().flat_map(|p| [p.1, p.2]);
    let values = all.map(|p| p.1).chain(band);
    let chart = error_chart(values, &drawing.profile.design, PLOT, 6.0, &MAIN);
    let mut g = Group::new().set("id", "error-plot");
    let title = "Length error during the motion (paper Fig. 14)";
    g.append(text(PLOT.x - 14.0, PLOT.y - 9.0, title).set("class", "h2"));
    axes(&mut g, &chart, &[]);
    g.append(chart.x_title("joint angle θ (°)", 8.0, Along::Middle));
    g.append(chart.y_title("length error (mm), > 0: cable longer", 11.0));
    if let Some(band) = chart.band(&series.band, &Paint::class("band")) {
        g.append(band);
    }
    for (points, class) in [
        (&series.e_n, "curve-en"),
        (&series.e_t, "curve-et"),
        (&series.check, "curve-check"),
    ] {
        g.append(curve(&chart, points, class));
    }
    peak_marker(&mut g, &chart, &series, drawing.errors.e_peak);
    if let Some(env) = &drawing.profile.envelope {
        e1_line(&mut g, &chart, env.e1, drawing.errors.e_peak);
    }
    let band_samples = (drawing.tolerance)
        .filter(|_| !series.band.is_empty())
        .map(|b| b.monte_carlo.feasible);
    plot_legend(
        &mut g,
        drawing.validation.rotation.curve.len(),
        !series.e_t.is_empty(),
        band_samples,
    );
    g
}

/// The envelope method's E1 across the plot, labelled at its right end, when it is on the axis.
fn e1_line(g: &mut Group, chart: &Chart, e1: f64, e_peak: f64) {
    let (Some(l), Some((_, y))) = (
        chart.across(e1, &Paint::class("cmp-e1")),
        chart.map((0.0, e1)),
    ) else {
        return;
    };
    g.append(l);
    let label = format!(
        "E1 = {} mm (forced by the pins and Arc BC)",
        fixed_text(e1, 4)
    );
    // Away from the e_peak label, which sits above its point when e_peak < 0.
    let ty = if e_peak < 0.0 { y + 2.2 } else { y - 0.8 };
    let t = text(PLOT.x + PLOT.w - 1.0, ty, label).set("class", "tiny");
    g.append(t.set("text-anchor", "end"));
}

/// The method's e_peak, marked where it occurs (on e_t or on an e_n).
fn peak_marker(g: &mut Group, chart: &Chart, series: &ErrorCurves, e_peak: f64) {
    let found = (series.e_t.iter().chain(&series.e_n).chain(&series.check))
        .find(|p| p.1 == e_peak && e_peak != 0.0);
    let Some((&(px, py), s)) = found.and_then(|p| Some((p, chart.map(*p)?))) else {
        return;
    };
    g.append(dot(s, 0.7, "peak"));
    let right = px > 0.6 * chart.x.range().1;
    g.append(
        text(
            s.0 + if right { -2.0 } else { 2.0 },
            s.1 + if py >= 0.0 { 4.0 } else { -2.0 },
            format!(
                "e_peak = {} mm at {}°",
                signed(e_peak, 4),
                fixed_text(px, 2)
            ),
        )
        .set("class", "h2")
        .set("text-anchor", if right { "end" } else { "start" }),
    );
}

/// The key inside the plot's upper left corner; the band's row when it is drawn, over
/// `band_samples` samples.
fn plot_legend(g: &mut Group, check_angles: usize, own_record: bool, band_samples: Option<usize>) {
    let line = |class| Swatch::Line(Paint::class(class));
    let check = (
        line("curve-check"),
        format!("rotation check: true error, {check_angles} angles"),
    );
    let mut rows = if own_record {
        vec![
            (line("curve-et"), "running e_t(n) (eq. 21)".to_string()),
            (line("curve-en"), "step error e_n (eq. 20)".to_string()),
            check,
        ]
    } else {
        vec![check]
    };
    rows.extend(band_samples.map(|n| {
        let label =
            format!("as built: p5–p95 of {n} Monte Carlo samples (all sources but backlash)");
        (Swatch::Band(Paint::class("band")), label)
    }));
    let key = Legend {
        at: (PLOT.x + 3.0, PLOT.y + 4.0),
        pitch: (0.0, 3.2),
        swatch: 7.0,
        mid: 0.8,
        size: 1.8,
        gap: 9.0,
        text: Paint::class("small"),
        key_box: Some(KeyBox {
            paint: Paint::class("key"),
            width: if band_samples.is_some() { 84.0 } else { 70.0 },
            left: 1.5,
            above: 3.0,
            below: 1.1,
        }),
    };
    g.append(key.draw(&MAIN, &rows));
}
