//! measured.svg: measured against predicted, the paper's Figs. 17 and 19 for a built part.
//!
//! Takes a `Comparison`; gives the SVG text. Panels stacked over one joint-angle axis:
//! (1) the length error, measured (each run its own colour, forward dots filled, return dots
//! hollow) and predicted (the spec's exact cable model, a black line); (2) the residual,
//! measured − predicted before the fit and measured − fitted model after it; (3) the upper
//! joint's angle, measured and predicted (Δ / r_upper), when the log has it. A text block says
//! the figures and the fit. Drawn with `render::chart` on a pixel page; coordinates rounded to
//! 0.01 px: the same text on every run. A value with no place (NaN where a sample has no upper
//! joint, ±∞) is not drawn, and the lines break there.

use crate::geom::format::fixed;
use crate::measured::compare::Comparison;
use crate::measured::{Direction, FitParam};
use crate::render::chart::{
    self, Along, Chart, Dots, Look, PAGE, Paint, PlotAxis, Rect, Series, TickRule,
};
use svg::node::element::Group;

const WIDTH: f64 = 900.0;
const LEFT: f64 = 90.0;
const RIGHT: f64 = 30.0;
const PANEL: f64 = 240.0;
const GAP: f64 = 70.0;
const TOP: f64 = 70.0;
const NOTES: f64 = 190.0;
const COLORS: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
];

/// The panels' look: the pixel pages', x labels a little closer to the frame.
const LOOK: Look = Look {
    below: 16.0,
    ..PAGE
};

/// The joint angle: 0 … its range, about 6 ticks at 1, 1.5, 2, 2.5, 3, 5 × 10^k (15° over 90°).
const X_RULE: TickRule = TickRule::fine(6.0);

/// The values: their range with 6 % margin each side, about 5 ticks at 1, 2, 5 × 10^k.
const Y_RULE: TickRule = TickRule::decade(5.0);
const Y_MARGIN: f64 = 0.06;

/// The page resolution of the lines (px): a line of more than four points per half-pixel column
/// keeps each column's extremes (`Chart::thinned`); dots one per half-pixel cell (a dot is
/// 4.4 px across).
const THIN_COLUMN: f64 = 0.5;

/// A long log's dots: one per 2.2 px cell, half a dot across, so the painted cloud's edge moves
/// by at most a cell's diagonal (3.1 px) and a million rows stay a drawing a viewer opens.
const LONG_LOG_CELL: f64 = 2.2;

/// One series of a panel.
struct PanelSeries {
    color: &'static str,
    points: Vec<(f64, f64)>,
    mark: Mark,
}

/// How a series is drawn: filled or hollow dots on a faint line, or a line.
#[derive(Clone, Copy, PartialEq)]
enum Mark {
    Filled,
    Hollow,
    Line,
}

struct Panel {
    title: String,
    y_label: String,
    series: Vec<PanelSeries>,
}

/// The measured series of `values` (one per sample): per run and direction.
fn measured(c: &Comparison, values: &[f64], scale: f64) -> Vec<PanelSeries> {
    let mut out = Vec::new();
    let mut k = 0;
    for (r, run) in c.log.runs.iter().enumerate() {
        let color = COLORS[r % COLORS.len()];
        let mut fwd = Vec::new();
        let mut back = Vec::new();
        for s in &run.samples {
            let p = (s.joint.to_degrees(), values[k] * scale);
            match s.direction {
                Direction::Forward => fwd.push(p),
                Direction::Back => back.push(p),
            }
            k += 1;
        }
        for (points, mark) in [(fwd, Mark::Filled), (back, Mark::Hollow)] {
            if !points.is_empty() {
                out.push(PanelSeries {
                    color,
                    points,
                    mark,
                });
            }
        }
    }
    out
}

fn panels(c: &Comparison) -> Vec<Panel> {
    let predicted = PanelSeries {
        color: "#000",
        points: c.curve.iter().map(|(t, v)| (t.to_degrees(), *v)).collect(),
        mark: Mark::Line,
    };
    let mut first = measured(c, &c.observed, 1.0);
    first.push(predicted);
    let before: Vec<f64> = c
        .observed
        .iter()
        .zip(&c.predicted)
        .map(|(o, p)| o - p)
        .collect();
    let mut second = measured(c, &before, 1.0);
    for s in &mut second {
        s.mark = Mark::Hollow;
    }
    let mut after = measured(c, &c.fit.residuals, 1.0);
    for s in &mut after {
        s.color = "#555";
        s.mark = Mark::Filled;
    }
    second.extend(after);
    let mut out = vec![
        Panel {
            title: "length error: measured (dots: filled forward, hollow back; one colour per \
                    run) and predicted by the spec's exact cable model (line)"
                .into(),
            y_label: "length change (mm)".into(),
            series: first,
        },
        Panel {
            title: "residual: measured − predicted (hollow, run colours) and measured − fitted \
                    model (grey)"
                .into(),
            y_label: "residual (mm)".into(),
            series: second,
        },
    ];
    if c.readings.1 > 0 {
        let deg_per_mm = (1.0 / c.upper_radius).to_degrees();
        let uppers: Vec<f64> = c
            .log
            .samples()
            .map(|s| s.upper.map_or(f64::NAN, f64::to_degrees))
            .collect();
        let mut third = measured(c, &uppers, 1.0);
        third.push(PanelSeries {
            color: "#000",
            points: c
                .curve
                .iter()
                .map(|(t, v)| (t.to_degrees(), v * deg_per_mm))
                .collect(),
            mark: Mark::Line,
        });
        out.push(Panel {
            title: "upper joint: measured (dots) and predicted Δ / r_upper (line)".into(),
            y_label: "upper joint (°)".into(),
            series: third,
        });
    }
    out
}

/// The SVG text of `c`'s drawing.
pub fn to_string(c: &Comparison, title: &str) -> String {
    let panels = panels(c);
    let height = TOP + panels.len() as f64 * (PANEL + GAP) + NOTES;
    let x_max = c.curve.last().map_or(90.0, |p| p.0.to_degrees());
    let heading = LOOK
        .text(WIDTH / 2.0, 28.0, title)
        .set("text-anchor", "middle");
    let mut doc = chart::page(WIDTH, height).add(heading.set("font-size", 15));
    for (i, p) in panels.iter().enumerate() {
        let top = TOP + i as f64 * (PANEL + GAP);
        doc = doc.add(panel(p, top, x_max));
    }
    let mut y = TOP + panels.len() as f64 * (PANEL + GAP) - 10.0;
    for line in summary(c) {
        doc = doc.add(LOOK.text(LEFT, y, &line));
        y += 17.0;
    }
    let mut out = doc.to_string();
    out.push('\n');
    out
}

fn summary(c: &Comparison) -> Vec<String> {
    let m = &c.measured;
    let p = &c.predicted_stats;
    let mm = |v: f64| figure(v, 4);
    let mut lines = vec![
        format!(
            "measured: max |e| {} mm, mean |e| {} mm, RMS {} mm, at the end {} mm{}",
            mm(m.max_abs_mm),
            mm(m.mean_abs_mm),
            mm(m.rms_mm),
            mm(m.final_mm),
            m.hysteresis_mm
                .map_or(String::new(), |h| format!(", hysteresis {} mm", mm(h)))
        ),
        format!(
            "predicted at the same angles: max |e| {} mm, mean |e| {} mm; coupling measured {}, \
             predicted {:.3}° (circular pulley {:.2}°)",
            mm(p.max_abs_mm),
            mm(p.mean_abs_mm),
            c.coupling
                .measured_deg
                .map_or("not logged".into(), |d| format!("{d:.3}°")),
            c.coupling.predicted_deg,
            c.coupling.uncompensated_deg
        ),
    ];
    let mut fitted = Vec::new();
    for q in FitParam::ALL {
        if let Some(e) = c.fit.estimates[q as usize] {
            fitted.push(format!(
                "{} {} ± {} {}",
                q.name(),
                figure(e.value, 4),
                figure(e.std_error, 4),
                q.unit()
            ));
        }
    }
    for (i, chunk) in fitted.chunks(3).enumerate() {
        let head = if i > 0 {
            "      ".to_string()
        } else if c.default_fit {
            "fit (default set): ".to_string()
        } else {
            "fit: ".to_string()
        };
        lines.push(format!("{head}{}", chunk.join(", ")));
    }
    lines.push(format!(
        "residual RMS after the fit {} mm; rank {} of {}, condition number {}; {}",
        mm(c.fit.residual_rms_mm),
        c.fit.rank,
        c.fit.asked.len(),
        c.fit
            .condition_number
            .map_or("∞".into(), |k| format!("{k:.1}")),
        if c.fit.trustworthy {
            "trustworthy"
        } else {
            "NOT trustworthy (measured.json fit_notes say why)"
        }
    ));
    lines.extend(
        c.fit
            .degeneracies
            .iter()
            .take(3)
            .map(|d| format!("degeneracy: {d}")),
    );
    lines
}

/// A figure of the notes with `decimals` decimals; from 1e9 on (a log with a wild value) in
/// scientific form, and ∞ or "undefined" for what has no value, so that a line stays a line.
fn figure(v: f64, decimals: usize) -> String {
    if v.is_nan() {
        "undefined".to_string()
    } else if v.is_infinite() {
        if v > 0.0 { "∞" } else { "−∞" }.to_string()
    } else if v.abs() >= 1e9 {
        format!("{v:.3e}")
    } else {
        fixed(v, decimals)
    }
}

fn panel(p: &Panel, top: f64, x_max: f64) -> Group {
    let values = p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1));
    let frame = Rect {
        x: LEFT,
        y: top,
        w: WIDTH - LEFT - RIGHT,
        h: PANEL,
    };
    let chart = Chart {
        frame,
        x: PlotAxis::exact(0.0, x_max, X_RULE),
        y: PlotAxis::padded(values, Y_MARGIN, Y_RULE),
        look: &LOOK,
    };
    let mut g = Group::new().add(chart.grid());
    if let Some(zero) = chart.zero_line() {
        g = g.add(zero);
    }
    g = g
        .add(chart.frame_rect())
        .add(LOOK.text(LEFT, top - 10.0, &p.title).set("font-size", 13))
        .add(chart.x_title("joint angle (°)", 34.0, Along::Middle))
        .add(chart.y_title(&p.y_label, LEFT - 22.0));
    for s in &p.series {
        let drawn = series(s);
        let thin = chart.thinned(&s.points, THIN_COLUMN);
        if thin.len() == s.points.len() {
            g = g.add(chart.series(&drawn));
        } else {
            // A long log: the line through its thinned points, then every dot (merged by cell).
            let line = Series {
                points: &thin,
                dots: None,
                ..drawn.clone()
            };
            let dots = drawn.dots.clone().map(|d| Dots {
                merge: LONG_LOG_CELL,
                ..d
            });
            g = g.add(chart.series(&line)).add(chart.series(&Series {
                line: None,
                dots,
                ..drawn
            }));
        }
    }
    g
}

/// A panel series as the chart draws it: a line, or dots (radius 2.2, one per `THIN_COLUMN`
/// cell) on a faint line.
fn series(s: &PanelSeries) -> Series<'_> {
    let line = Paint::of(&[("fill", "none")]).and("stroke", s.color);
    let faint = line
        .clone()
        .and("stroke-width", "0.6")
        .and("stroke-opacity", "0.5");
    let dots = |paint: Paint| Dots {
        radius: 2.2,
        paint,
        merge: THIN_COLUMN,
    };
    let (line, dots) = match s.mark {
        Mark::Line => (line.and("stroke-width", "1.6"), None),
        Mark::Filled => (faint, Some(dots(Paint::of(&[]).and("fill", s.color)))),
        Mark::Hollow => (
            faint,
            Some(dots(Paint::of(&[("fill", "white")]).and("stroke", s.color))),
        ),
    };
    Series {
        points: &s.points,
        line: Some(line),
        dots,
    }
}
