//! stage-N-<param>.svg and pareto-*.svg: scatter plots of the search, |error| against a
//! parameter for a stage's satisfied sets (the paper's Figs. 11 and 12) and the Pareto front
//! against size.
//!
//! Takes results; gives the SVG text (the command writes it). Dots that would land on the same
//! half pixel are drawn once, so tens of thousands of sets give a small file; coordinates are
//! rounded to 0.01 px, so the text is the same on every run. Layout: the page geometry, the
//! `Chart` a plot is made of, the two plots of the search, `render`, then the axes: linear
//! ticks on `geom::format`'s rule (1, 2, 5 × 10^k) and the log axis' own ticks.

use crate::geom::eps;
use crate::geom::format::{DECADE_STEPS, decimals_for, fixed, norm_zero, tick_step};
use crate::search::pareto::ParetoFront;
use crate::search::stage::StageResult;
use crate::search::{Metric, Param};
use std::collections::BTreeSet;
use svg::Document;
use svg::node::element::{Circle, Group, Line, Polyline, Rectangle, Text};

const WIDTH: f64 = 760.0;
const HEIGHT: f64 = 480.0;
const LEFT: f64 = 84.0;
const RIGHT: f64 = 24.0;
const TOP: f64 = 54.0;
const BOTTOM: f64 = 60.0;

/// One set of dots (and optionally the line through them, in the given order).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub label: String,
    pub color: &'static str,
    pub radius: f64,
    pub points: Vec<(f64, f64)>,
    pub line: bool,
}

/// A scatter chart.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// A logarithmic y axis (values below 1e−6 are drawn at 1e−6).
    pub log_y: bool,
    pub series: Vec<Series>,
}

/// |rank metric| against `param` for the stage's satisfied sets, the kept ones on top.
pub fn stage_error_against(
    stage: &StageResult,
    number: usize,
    metric: Metric,
    param: Param,
) -> String {
    let dot = |i: usize| {
        let e = &stage.sets[i];
        (e.set.get(param), metric.of(e).abs())
    };
    // A set without the figure (e_peak_p95 where a deviated rig had no cable path) is not drawn.
    let satisfied: Vec<(f64, f64)> = (0..stage.sets.len())
        .filter(|&i| stage.sets[i].satisfied())
        .map(dot)
        .filter(|d| d.1.is_finite())
        .collect();
    let kept: Vec<(f64, f64)> = stage.kept.iter().map(|&i| dot(i)).collect();
    let chart = Chart {
        title: format!(
            "Stage {number} ({}), N = {}: |{}| against {} — {} satisfied sets, {} kept",
            stage.name,
            stage.steps,
            metric.name(),
            param.name(),
            satisfied.len(),
            kept.len()
        ),
        x_label: axis_label(param),
        y_label: format!("|{}| (mm)", metric.name()),
        log_y: false,
        series: vec![
            Series {
                label: "satisfied".into(),
                color: "#6b8fb8",
                radius: 1.6,
                points: satisfied,
                line: false,
            },
            Series {
                label: "kept".into(),
                color: "#d9822b",
                radius: 2.0,
                points: kept,
                line: false,
            },
        ],
    };
    render(&chart)
}

/// Which size the Pareto plot puts on x.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Size {
    BoundingRadius,
    AbsEy,
}

/// |e_peak| against a size figure: every candidate, and the front on top.
pub fn pareto_against(front: &ParetoFront, size: Size) -> String {
    let x =
        |k: usize| front.points[k].objectives()[if size == Size::BoundingRadius { 1 } else { 2 }];
    let dot = |k: usize| (x(k), front.points[k].objectives()[0]);
    let all: Vec<(f64, f64)> = (0..front.points.len()).map(dot).collect();
    let mut on_front: Vec<(f64, f64)> = front.front.iter().map(|&k| dot(k)).collect();
    on_front.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let (name, label) = match size {
        Size::BoundingRadius => ("bounding radius", "bounding radius over the motion (mm)"),
        Size::AbsEy => ("|Ey|", "|Ey| (mm)"),
    };
    let chart = Chart {
        title: format!(
            "Pareto front, N = {}: |e_peak| against {name} — {} of {} sets on the front (|e_peak|, radius, |Ey|)",
            front.steps,
            front.front.len(),
            front.points.len()
        ),
        x_label: label.into(),
        y_label: "|e_peak| (mm)".into(),
        log_y: true,
        series: vec![
            Series {
                label: "satisfied candidates".into(),
                color: "#9aa5b1",
                radius: 1.6,
                points: all,
                line: false,
            },
            Series {
                label: "on the front".into(),
                color: "#c0392b",
                radius: 2.6,
                points: on_front,
                line: false,
            },
        ],
    };
    render(&chart)
}

fn axis_label(p: Param) -> String {
    match p {
        Param::Dc => "dc (mm per degree)".into(),
        other => format!("{} (mm)", other.name()),
    }
}

/// Renders a chart as SVG text.
pub fn render(chart: &Chart) -> String {
    let ty = |y: f64| if chart.log_y { y.max(1e-6).log10() } else { y };
    let pts = || chart.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = padded(pts().map(|p| p.0));
    let (y0, y1) = padded(pts().map(|p| ty(p.1)));
    let plot_w = WIDTH - LEFT - RIGHT;
    let plot_h = HEIGHT - TOP - BOTTOM;
    let sx = |x: f64| round2(LEFT + (x - x0) / (x1 - x0) * plot_w);
    let sy = |y: f64| round2(TOP + plot_h - (y - y0) / (y1 - y0) * plot_h);
    let mut doc = Document::new()
        .set("xmlns", "http://www.w3.org/2000/svg")
        .set("viewBox", (0, 0, WIDTH, HEIGHT))
        .set("width", WIDTH)
        .set("height", HEIGHT)
        .set("font-family", "sans-serif")
        .set("font-size", 12)
        .add(
            Rectangle::new()
                .set("width", WIDTH)
                .set("height", HEIGHT)
                .set("fill", "white"),
        )
        .add(
            Rectangle::new()
                .set("x", LEFT)
                .set("y", TOP)
                .set("width", plot_w)
                .set("height", plot_h)
                .set("fill", "none")
                .set("stroke", "#333"),
        );
    doc = doc.add(ticks(x0, x1, true, &sx, &sy, (y0, y1)));
    // On a log axis `sy` takes log10 y.
    doc = doc.add(if chart.log_y {
        log_ticks(y0, y1, &sx, &sy, (x0, x1))
    } else {
        ticks(y0, y1, false, &sx, &sy, (x0, x1))
    });
    doc = doc
        .add(text(WIDTH / 2.0, 22.0, "middle", &chart.title).set("font-size", 13))
        .add(text(
            LEFT + plot_w / 2.0,
            HEIGHT - 16.0,
            "middle",
            &chart.x_label,
        ))
        .add(text(0.0, 0.0, "middle", &chart.y_label).set(
            "transform",
            format!("translate(18 {}) rotate(-90)", round2(TOP + plot_h / 2.0)),
        ));
    for (k, s) in chart.series.iter().enumerate() {
        let mut g = Group::new().set("fill", s.color).set("fill-opacity", 0.75);
        if s.line && s.points.len() > 1 {
            let path: Vec<String> = s
                .points
                .iter()
                .map(|p| format!("{},{}", sx(p.0), sy(ty(p.1))))
                .collect();
            g = g.add(
                Polyline::new()
                    .set("points", path.join(" "))
                    .set("fill", "none")
                    .set("stroke", s.color),
            );
        }
        let mut seen = BTreeSet::new();
        for &(x, y) in &s.points {
            let (px, py) = (sx(x), sy(ty(y)));
            if seen.insert(((px * 2.0).round() as i64, (py * 2.0).round() as i64)) {
                g = g.add(Circle::new().set("cx", px).set("cy", py).set("r", s.radius));
            }
        }
        doc = doc.add(g);
        // Legend in the top margin, one entry after the other, clear of the data.
        let ly = TOP - 6.0;
        let lx = LEFT + 8.0 + 230.0 * k as f64;
        doc = doc
            .add(
                Circle::new()
                    .set("cx", lx)
                    .set("cy", ly - 4.0)
                    .set("r", 4)
                    .set("fill", s.color),
            )
            .add(text(
                lx + 10.0,
                ly,
                "start",
                &format!("{} ({})", s.label, s.points.len()),
            ));
    }
    let mut out = doc.to_string();
    out.push('\n');
    out
}

/// A text at (x, y) with `anchor`, coordinates rounded like every other (`round2`).
pub(crate) fn text(x: f64, y: f64, anchor: &str, content: &str) -> Text {
    Text::new(content)
        .set("x", round2(x))
        .set("y", round2(y))
        .set("text-anchor", anchor.to_string())
}

/// Tick marks, grid lines and labels along x (`horizontal`) or y.
fn ticks(
    lo: f64,
    hi: f64,
    horizontal: bool,
    sx: &dyn Fn(f64) -> f64,
    sy: &dyn Fn(f64) -> f64,
    other: (f64, f64),
) -> Group {
    let step = tick_step(hi - lo, 6.0, DECADE_STEPS);
    let decimals = decimals_for(step);
    let mut g = Group::new().set("stroke", "#ddd");
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    for i in first..=last {
        let v = i as f64 * step;
        let label = fixed(v, decimals);
        let (line, t) = if horizontal {
            let x = sx(v);
            (
                Line::new()
                    .set("x1", x)
                    .set("x2", x)
                    .set("y1", sy(other.0))
                    .set("y2", sy(other.1)),
                text(x, sy(other.0) + 18.0, "middle", &label),
            )
        } else {
            let y = sy(v);
            (
                Line::new()
                    .set("x1", sx(other.0))
                    .set("x2", sx(other.1))
                    .set("y1", y)
                    .set("y2", y),
                text(sx(other.0) - 6.0, y + 4.0, "end", &label),
            )
        };
        g = g.add(line).add(t.set("stroke", "none").set("fill", "#333"));
    }
    g
}

/// Ticks at 1, 2 and 5 times the powers of ten between 10^lo and 10^hi (log axis): values at
/// the decades, not a step, so this is not `tick_step`'s rule; only 1 × 10^k when the axis
/// spans more than four decades.
fn log_ticks(
    lo: f64,
    hi: f64,
    sx: &dyn Fn(f64) -> f64,
    sy: &dyn Fn(f64) -> f64,
    other: (f64, f64),
) -> Group {
    let mut g = Group::new().set("stroke", "#ddd");
    let multiples: &[f64] = if hi - lo > 4.0 {
        &[1.0]
    } else {
        &[1.0, 2.0, 5.0]
    };
    for k in (lo.floor() as i32)..=(hi.ceil() as i32) {
        for &m in multiples {
            let v = m * 10f64.powi(k);
            let t = v.log10();
            if t < lo || t > hi {
                continue;
            }
            let y = sy(t);
            let decimals = (-k).max(0) as usize;
            let label = fixed(v, decimals);
            g = g
                .add(
                    Line::new()
                        .set("x1", sx(other.0))
                        .set("x2", sx(other.1))
                        .set("y1", y)
                        .set("y2", y),
                )
                .add(
                    text(sx(other.0) - 6.0, y + 4.0, "end", &label)
                        .set("stroke", "none")
                        .set("fill", "#333"),
                );
        }
    }
    g
}

/// The data range with 4 % margin each side (a unit range around a single value).
fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= eps::SAME_VALUE * lo.abs().max(1.0) {
        let pad = (lo.abs() * 0.05).max(0.5);
        return (lo - pad, hi + pad);
    }
    (lo - 0.04 * span, hi + 0.04 * span)
}

/// Rounded to 0.01 px, −0 as 0.
pub(crate) fn round2(v: f64) -> f64 {
    norm_zero((v * 100.0).round() / 100.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_dots_once_per_half_pixel() {
        let chart = Chart {
            title: "t <&>".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            log_y: false,
            series: vec![Series {
                label: "s".into(),
                color: "#000",
                radius: 1.0,
                points: vec![(0.0, 0.0), (0.0, 0.0), (1.0, 1.0), (1.0, 1.0 + 1e-9)],
                line: false,
            }],
        };
        let svg = render(&chart);
        // Two data dots and one legend dot.
        assert_eq!(svg.matches("<circle").count(), 3);
        assert!(svg.contains("t &lt;&amp;&gt;"));
        assert_eq!(svg, render(&chart));
    }
}
