//! measured.svg: measured against predicted, the paper's Figs. 17 and 19 for a built part.
//!
//! Takes a `Comparison`; gives the SVG text. Panels stacked over one joint-angle axis:
//! (1) the length error, measured (each run its own colour, forward dots filled, return dots
//! hollow) and predicted (the spec's exact cable model, a black line); (2) the residual,
//! measured − predicted before the fit and measured − fitted model after it; (3) the upper
//! joint's angle, measured and predicted (Δ / r_upper), when the log has it. A text block says
//! the figures and the fit. Coordinates rounded to 0.01 px: the same text on every run.

use crate::geom::format::{DECADE_STEPS, FINE_STEPS, decimals_for, fixed, tick_step};
use crate::measured::compare::Comparison;
use crate::measured::{Direction, FitParam};
use crate::render::search::{round2, text};
use svg::Document;
use svg::node::element::{Circle, Group, Line, Polyline, Rectangle};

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

/// One series of a panel.
struct PanelSeries {
    color: &'static str,
    points: Vec<(f64, f64)>,
    /// Dots: filled, hollow, or none (a line).
    dots: Dots,
}

#[derive(Clone, Copy, PartialEq)]
enum Dots {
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
        for (points, dots) in [(fwd, Dots::Filled), (back, Dots::Hollow)] {
            if !points.is_empty() {
                out.push(PanelSeries {
                    color,
                    points,
                    dots,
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
        dots: Dots::Line,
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
        s.dots = Dots::Hollow;
    }
    let mut after = measured(c, &c.fit.residuals, 1.0);
    for s in &mut after {
        s.color = "#555";
        s.dots = Dots::Filled;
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
            dots: Dots::Line,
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
    let mut doc = Document::new()
        .set("xmlns", "http://www.w3.org/2000/svg")
        .set("viewBox", (0, 0, WIDTH, round2(height)))
        .set("width", WIDTH)
        .set("height", round2(height))
        .set("font-family", "sans-serif")
        .set("font-size", 12)
        .add(
            Rectangle::new()
                .set("width", WIDTH)
                .set("height", round2(height))
                .set("fill", "white"),
        )
        .add(text(WIDTH / 2.0, 28.0, "middle", title).set("font-size", 15));
    for (i, p) in panels.iter().enumerate() {
        let top = TOP + i as f64 * (PANEL + GAP);
        doc = doc.add(panel(p, top, x_max));
    }
    let mut y = TOP + panels.len() as f64 * (PANEL + GAP) - 10.0;
    for line in summary(c) {
        doc = doc.add(text(LEFT, y, "start", &line));
        y += 17.0;
    }
    let mut out = doc.to_string();
    out.push('\n');
    out
}

fn summary(c: &Comparison) -> Vec<String> {
    let m = &c.measured;
    let p = &c.predicted_stats;
    let mm = |v: f64| fixed(v, 4);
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
                fixed(e.value, 4),
                fixed(e.std_error, 4),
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

fn panel(p: &Panel, top: f64, x_max: f64) -> Group {
    let pts = || {
        p.series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|q| q.1.is_finite())
    };
    let (y0, y1) = padded(pts().map(|q| q.1));
    let (x0, x1) = (0.0, x_max.max(1e-9));
    let w = WIDTH - LEFT - RIGHT;
    let sx = move |x: f64| round2(LEFT + (x - x0) / (x1 - x0) * w);
    let sy = move |y: f64| round2(top + PANEL - (y - y0) / (y1 - y0) * PANEL);
    let mut g = Group::new().add(
        Rectangle::new()
            .set("x", LEFT)
            .set("y", top)
            .set("width", w)
            .set("height", PANEL)
            .set("fill", "none")
            .set("stroke", "#333"),
    );
    g = g.add(axis(x0, x1, true, &sx, &sy, (y0, y1)));
    g = g.add(axis(y0, y1, false, &sx, &sy, (x0, x1)));
    if y0 < 0.0 && y1 > 0.0 {
        g = g.add(
            Line::new()
                .set("x1", sx(x0))
                .set("x2", sx(x1))
                .set("y1", sy(0.0))
                .set("y2", sy(0.0))
                .set("stroke", "#999"),
        );
    }
    g = g
        .add(text(LEFT, top - 10.0, "start", &p.title).set("font-size", 13))
        .add(text(
            LEFT + w / 2.0,
            top + PANEL + 34.0,
            "middle",
            "joint angle (°)",
        ))
        .add(text(0.0, 0.0, "middle", &p.y_label).set(
            "transform",
            format!("translate(22 {}) rotate(-90)", round2(top + PANEL / 2.0)),
        ));
    for s in &p.series {
        g = g.add(series(s, &sx, &sy));
    }
    g
}

fn series(s: &PanelSeries, sx: &dyn Fn(f64) -> f64, sy: &dyn Fn(f64) -> f64) -> Group {
    let points: Vec<(f64, f64)> = s
        .points
        .iter()
        .filter(|p| p.1.is_finite())
        .map(|p| (sx(p.0), sy(p.1)))
        .collect();
    let path: Vec<String> = points.iter().map(|p| format!("{},{}", p.0, p.1)).collect();
    let mut g = Group::new().add(
        Polyline::new()
            .set("points", path.join(" "))
            .set("fill", "none")
            .set("stroke", s.color)
            .set("stroke-width", if s.dots == Dots::Line { 1.6 } else { 0.6 })
            .set(
                "stroke-opacity",
                if s.dots == Dots::Line { 1.0 } else { 0.5 },
            ),
    );
    if s.dots != Dots::Line {
        for (x, y) in points {
            let c = Circle::new().set("cx", x).set("cy", y).set("r", 2.2);
            g = g.add(match s.dots {
                Dots::Filled => c.set("fill", s.color),
                _ => c.set("fill", "white").set("stroke", s.color),
            });
        }
    }
    g
}

/// Grid lines and labels along x (`horizontal`) or y.
fn axis(
    lo: f64,
    hi: f64,
    horizontal: bool,
    sx: &dyn Fn(f64) -> f64,
    sy: &dyn Fn(f64) -> f64,
    other: (f64, f64),
) -> Group {
    let step = if horizontal {
        tick_step(hi - lo, 6.0, FINE_STEPS)
    } else {
        tick_step(hi - lo, 5.0, DECADE_STEPS)
    };
    let decimals = decimals_for(step);
    let mut g = Group::new().set("stroke", "#ddd");
    for i in (lo / step).ceil() as i64..=(hi / step).floor() as i64 {
        let v = i as f64 * step;
        let label = fixed(v, decimals);
        let (line, t) = if horizontal {
            let x = sx(v);
            let line = Line::new()
                .set("x1", x)
                .set("x2", x)
                .set("y1", sy(other.0))
                .set("y2", sy(other.1));
            (line, text(x, sy(other.0) + 16.0, "middle", &label))
        } else {
            let y = sy(v);
            let line = Line::new()
                .set("x1", sx(other.0))
                .set("x2", sx(other.1))
                .set("y1", y)
                .set("y2", y);
            (line, text(sx(other.0) - 6.0, y + 4.0, "end", &label))
        };
        g = g.add(line).add(t.set("stroke", "none").set("fill", "#333"));
    }
    g
}

/// The data range with 6 % margin each side (a small range around a single value).
fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let span = (hi - lo).max(1e-3);
    let mid = (hi + lo) / 2.0;
    (mid - 0.56 * span, mid + 0.56 * span)
}
