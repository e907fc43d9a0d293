//! stage-N-<param>.svg and pareto-*.svg: scatter plots of the search, |error| against a
//! parameter for a stage's satisfied sets (the paper's Figs. 11 and 12; a screened stage's
//! screened sets faintly beneath, by their step-angle lower bound) and the Pareto front against
//! size.
//!
//! Takes results; gives the SVG text (the command writes it), drawn with `render::chart` on a
//! pixel page. Dots that would land on the same half pixel are drawn once, so tens of thousands
//! of sets give a small file; coordinates are rounded to 0.01 px, so the text is the same on
//! every run. Layout: the page geometry, the `Scatter` a plot is made of, the two plots of the
//! search, then `render`.

use super::chart::{
    self, Along, Chart, Dots, Legend, PAGE, Paint, PlotAxis, Rect, Series, Swatch, TickRule,
};
use crate::analysis::evaluate::SetFailureReason;
use crate::search::pareto::ParetoFront;
use crate::search::stage::StageResult;
use crate::search::{Metric, Param};

const WIDTH: f64 = 760.0;
const HEIGHT: f64 = 480.0;
const FRAME: Rect = Rect {
    x: 84.0,
    y: 54.0,
    w: WIDTH - 84.0 - 24.0,
    h: HEIGHT - 54.0 - 60.0,
};

/// Both axes: about 6 ticks at 1, 2, 5 × 10^k over the data with 4 % margin.
const RULE: TickRule = TickRule::decade(6.0);
const MARGIN: f64 = 0.04;

/// One set of dots.
#[derive(Clone, Debug, PartialEq)]
pub struct DotSet {
    pub label: String,
    pub color: &'static str,
    pub radius: f64,
    pub points: Vec<(f64, f64)>,
}

/// A scatter plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Scatter {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// A logarithmic y axis (values below 1e−6 are drawn at 1e−6).
    pub log_y: bool,
    pub sets: Vec<DotSet>,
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
    // Screened sets (`search::screen`) by their step-angle figure, a lower bound of the full one:
    // faint, under the rest, those within the satisfied sets' range (the others are screened
    // because they are worse, and would only stretch the axis).
    let top = satisfied
        .iter()
        .chain(&kept)
        .map(|d| d.1)
        .fold(f64::NAN, f64::max);
    let is_screened = |i: &usize| {
        let failure = stage.sets[*i].failure;
        failure.is_some_and(|f| f.reason == SetFailureReason::Screened)
    };
    let all_screened = (0..stage.sets.len()).filter(is_screened).count();
    let screened: Vec<(f64, f64)> = (0..stage.sets.len())
        .filter(is_screened)
        .map(dot)
        .filter(|d| d.1 <= top)
        .collect();
    let screened_note = if all_screened == 0 {
        String::new()
    } else {
        format!("; {all_screened} screened, faint where within that range")
    };
    let mut sets = Vec::new();
    if !screened.is_empty() {
        sets.push(DotSet {
            label: "screened (lower bound)".into(),
            color: "#d5dbe2",
            radius: 1.2,
            points: screened,
        });
    }
    let plot = Scatter {
        title: format!(
            "Stage {number} ({}), N = {}: |{}| against {} — {} satisfied sets, {} kept{screened_note}",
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
        sets: vec![
            DotSet {
                label: "satisfied".into(),
                color: "#6b8fb8",
                radius: 1.6,
                points: satisfied,
            },
            DotSet {
                label: "kept".into(),
                color: "#d9822b",
                radius: 2.0,
                points: kept,
            },
        ],
    };
    sets.extend(plot.sets);
    render(&Scatter { sets, ..plot })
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
    let plot = Scatter {
        title: format!(
            "Pareto front, N = {}: |e_peak| against {name} — {} of {} sets on the front (|e_peak|, radius, |Ey|)",
            front.steps,
            front.front.len(),
            front.points.len()
        ),
        x_label: label.into(),
        y_label: "|e_peak| (mm)".into(),
        log_y: true,
        sets: vec![
            DotSet {
                label: "satisfied candidates".into(),
                color: "#9aa5b1",
                radius: 1.6,
                points: all,
            },
            DotSet {
                label: "on the front".into(),
                color: "#c0392b",
                radius: 2.6,
                points: on_front,
            },
        ],
    };
    render(&plot)
}

fn axis_label(p: Param) -> String {
    match p {
        Param::Dc => "dc (mm per degree)".into(),
        other => format!("{} (mm)", other.name()),
    }
}

/// Renders a scatter plot as SVG text.
pub fn render(plot: &Scatter) -> String {
    let points = || plot.sets.iter().flat_map(|s| s.points.iter());
    let y = if plot.log_y {
        PlotAxis::log(points().map(|p| p.1), 1e-6, MARGIN)
    } else {
        PlotAxis::padded(points().map(|p| p.1), MARGIN, RULE)
    };
    let chart = Chart {
        frame: FRAME,
        x: PlotAxis::padded(points().map(|p| p.0), MARGIN, RULE),
        y,
        look: &PAGE,
    };
    let title = PAGE.text(WIDTH / 2.0, 22.0, &plot.title);
    let mut doc = chart::page(WIDTH, HEIGHT)
        .add(chart.grid())
        .add(chart.frame_rect())
        .add(title.set("text-anchor", "middle").set("font-size", 13))
        .add(chart.x_title(&plot.x_label, HEIGHT - 16.0 - FRAME.bottom(), Along::Middle))
        .add(chart.y_title(&plot.y_label, FRAME.x - 18.0));
    for set in &plot.sets {
        let dots = Dots {
            radius: set.radius,
            paint: Paint::of(&[("fill-opacity", "0.75")]).and("fill", set.color),
            merge: 0.5,
        };
        doc = doc.add(chart.series(&Series {
            points: &set.points,
            line: None,
            dots: Some(dots),
        }));
    }
    // The legend in the top margin, one entry after the other, clear of the data.
    let legend = Legend {
        at: (FRAME.x + 4.0, FRAME.y - 6.0),
        pitch: (230.0, 0.0),
        swatch: 8.0,
        mid: 4.0,
        size: 8.0,
        gap: 14.0,
        text: Paint::of(&[]),
        key_box: None,
    };
    let rows: Vec<(Swatch, String)> = (plot.sets.iter())
        .map(|s| {
            let swatch = Swatch::Dot(Paint::of(&[]).and("fill", s.color));
            (swatch, format!("{} ({})", s.label, s.points.len()))
        })
        .collect();
    let mut out = doc.add(legend.draw(&PAGE, &rows)).to_string();
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_dots_once_per_half_pixel() {
        let plot = Scatter {
            title: "t <&>".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            log_y: false,
            sets: vec![DotSet {
                label: "s".into(),
                color: "#000",
                radius: 1.0,
                points: vec![(0.0, 0.0), (0.0, 0.0), (1.0, 1.0), (1.0, 1.0 + 1e-9)],
            }],
        };
        let svg = render(&plot);
        // Two data dots and one legend dot.
        assert_eq!(svg.matches("<circle").count(), 3);
        assert!(svg.contains("t &lt;&amp;&gt;"));
        assert_eq!(svg, render(&plot));
    }

    /// A set with NaN, ±∞ and ±1e308: the plot is made, the non-finite dots are not drawn and
    /// no coordinate is unreadable.
    #[test]
    fn huge_and_non_finite_values_draw_a_plot() {
        for log_y in [false, true] {
            let plot = Scatter {
                title: "t".into(),
                x_label: "x".into(),
                y_label: "y".into(),
                log_y,
                sets: vec![DotSet {
                    label: "s".into(),
                    color: "#000",
                    radius: 1.0,
                    points: vec![
                        (0.0, 1.0),
                        (1.0, f64::NAN),
                        (f64::INFINITY, 1.0),
                        (2.0, f64::NEG_INFINITY),
                        (-1e308, 1e308),
                        (1e308, -1e308),
                    ],
                }],
            };
            let svg = render(&plot);
            // Three data dots (the last two and the first) and the legend's.
            assert_eq!(svg.matches("<circle").count(), 3 + 1, "{svg}");
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "{svg}");
        }
    }
}
