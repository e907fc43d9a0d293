//! The drawing's panel "Both methods on the same pins": the paper's and the envelope method's
//! outlines over each other, their true error curves (rotation check) on one axis with E1
//! marked, and which method to use. Serialiser only: the numbers come from `compare`.

use super::plot::{Axes, TickLabels};
use super::view::{Rect, View, bounds, dot, line, pad, path, polyline_d, rect, text, wrap};
use crate::analysis::compare::{MethodComparison, MethodRun};
use crate::geom::Point2;
use crate::geom::format::{fixed_text, signed};
use crate::model::{Design, Method};
use ::svg::Node;
use ::svg::node::element::Group;

/// The whole panel, below the main error plot (the pair panel takes the same place).
pub(super) const PANEL: Rect = Rect {
    x: 232.0,
    y: 92.0,
    w: 171.0,
    h: 47.0,
};

/// The overlaid outlines.
const PROFILES: Rect = Rect {
    x: 232.0,
    y: 100.0,
    w: 52.0,
    h: 39.0,
};

/// The two error curves.
const CURVES: Rect = Rect {
    x: 300.0,
    y: 101.0,
    w: 103.0,
    h: 31.0,
};

fn class_of(method: Method) -> &'static str {
    match method {
        Method::Paper => "cmp-paper",
        Method::Envelope => "cmp-envelope",
    }
}

pub(super) fn panel(m: &MethodComparison, design: &Design) -> Group {
    let mut g = Group::new().set("id", "methods");
    let title = "Both methods on the same pins (sharp outlines, true error)";
    g.append(text(PANEL.x, PANEL.y, title).set("class", "h2"));
    for (k, l) in wrap(&format!("Use: {}.", m.advice()), 135)
        .iter()
        .enumerate()
    {
        let y = PANEL.y + 3.5 + 2.3 * k as f64;
        g.append(text(PANEL.x, y, l.as_str()).set("class", "tiny"));
    }
    g.append(profiles(m, design));
    g.append(curves(m, design));
    g
}

/// Both outlines at one scale, with O and the pins.
fn profiles(m: &MethodComparison, design: &Design) -> Group {
    let mut g = Group::new().set("class", "mini");
    let runs = [&m.paper, &m.envelope];
    let all = runs.iter().flat_map(|r| r.outline.iter().copied()).chain([
        design.f,
        design.e,
        Point2::origin(),
    ]);
    let (min, max) = pad(bounds(all), 3.0);
    let view = View::fit(min, max, PROFILES, &[]);
    g.append(rect(PROFILES, "box"));
    let o = view.map(Point2::origin());
    g.append(line(
        (PROFILES.x, o.1),
        (PROFILES.x + PROFILES.w, o.1),
        "centre",
    ));
    g.append(line(
        (o.0, PROFILES.y),
        (o.0, PROFILES.y + PROFILES.h),
        "centre",
    ));
    for run in runs {
        if run.outline.is_empty() {
            continue;
        }
        let closed = run.outline.iter().chain(run.outline.first());
        let d = polyline_d(closed.map(|&p| view.map(p)));
        g.append(path(d, class_of(run.method)));
    }
    for (name, p) in [("F", design.f), ("E", design.e)] {
        let s = view.map(p);
        g.append(dot(s, 0.5, "pin"));
        let label = text(s.0 + 1.0, s.1 - 0.8, name).set("class", "tiny");
        g.append(label);
    }
    g.append(dot(o, 0.3, "point"));
    g
}

/// The two runs' true error curves on one axis, with E1.
fn curves(m: &MethodComparison, design: &Design) -> Group {
    let mut g = Group::new();
    let runs = [&m.paper, &m.envelope];
    let values = runs
        .iter()
        .flat_map(|r| r.curve.iter().map(|p| p.error))
        .chain([m.e1]);
    let axes = Axes::fit(values, design.range.to_degrees(), CURVES, 4.0)
        .labelled_from(design.home.to_degrees());
    axes.draw_grid(&mut g, &CURVE_TICKS);
    let e1 = axes.map((0.0, m.e1)).1;
    g.append(line((CURVES.x, e1), (CURVES.x + CURVES.w, e1), "cmp-e1"));
    g.append(rect(CURVES, "box"));
    for run in runs {
        let points = run
            .curve
            .iter()
            .map(|p| axes.map(((p.angle / design.ratio).to_degrees(), p.error)));
        g.append(path(polyline_d(points), class_of(run.method)));
    }
    let x_title = text(
        CURVES.x + CURVES.w,
        CURVES.y + CURVES.h + 6.0,
        "θ (°), error in mm",
    );
    g.append(x_title.set("class", "tiny").set("text-anchor", "end"));
    legend(&mut g, m);
    g
}

/// The curves' tick labels.
const CURVE_TICKS: TickLabels = TickLabels {
    class: "tiny",
    below: 3.0,
    left: 1.0,
    raise: 0.6,
};

fn run_label(run: &MethodRun) -> String {
    match (run.e_peak, run.failure) {
        (Some(e), _) => format!("{}: e_peak {} mm", run.method.name(), signed(e, 4)),
        (None, Some(f)) => format!("{}: unsatisfied at step {}", run.method.name(), f.step),
        (None, None) => format!("{}: no profile", run.method.name()),
    }
}

/// The key, inside the upper left corner of the curves.
fn legend(g: &mut Group, m: &MethodComparison) {
    let rows = [
        (class_of(Method::Paper), run_label(&m.paper)),
        (class_of(Method::Envelope), run_label(&m.envelope)),
        (
            "cmp-e1",
            format!("E1 = {} mm (forced)", fixed_text(m.e1, 4)),
        ),
    ];
    let (lx, ly) = (CURVES.x + 2.0, CURVES.y + 3.0);
    let mut bg = rect(
        Rect {
            x: lx - 1.0,
            y: ly - 2.3,
            w: 48.0,
            h: 7.6,
        },
        "key",
    );
    bg.assign("fill", "#fff");
    g.append(bg);
    for (k, (class, label)) in rows.iter().enumerate() {
        let y = ly + 2.4 * k as f64;
        g.append(line((lx, y - 0.6), (lx + 5.0, y - 0.6), class));
        g.append(text(lx + 6.5, y, label.as_str()).set("class", "tiny"));
    }
}
