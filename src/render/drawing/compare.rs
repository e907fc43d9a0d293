//! The drawing's panel "Both methods on the same pins": the paper's and the envelope method's
//! outlines over each other, their true error curves (rotation check) on one axis with E1
//! marked, and which method to use. Serialiser only: the numbers come from `compare`.

use super::plot::curves_panel;
use super::view::{Rect, outlines_view, text, wrap};
use crate::analysis::compare::{MethodComparison, MethodRun};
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
    let outlines = [&m.paper, &m.envelope].map(|r| (&r.outline[..], class_of(r.method)));
    let pins = [("F".to_string(), design.f), ("E".to_string(), design.e)];
    outlines_view(PROFILES, &outlines, &pins)
}

/// The two runs' true error curves on one axis, with E1.
fn curves(m: &MethodComparison, design: &Design) -> Group {
    let curves = [&m.paper, &m.envelope].map(|r| (&r.curve[..], class_of(r.method)));
    let rows = [
        (class_of(Method::Paper), run_label(&m.paper)),
        (class_of(Method::Envelope), run_label(&m.envelope)),
        (
            "cmp-e1",
            format!("E1 = {} mm (forced)", fixed_text(m.e1, 4)),
        ),
    ];
    curves_panel(CURVES, design, &curves, &[(m.e1, "cmp-e1")], &rows, 48.0)
}

fn run_label(run: &MethodRun) -> String {
    match (run.e_peak, run.failure) {
        (Some(e), _) => format!("{}: e_peak {} mm", run.method.name(), signed(e, 4)),
        (None, Some(f)) => format!("{}: unsatisfied at step {}", run.method.name(), f.step),
        (None, None) => format!("{}: no profile", run.method.name()),
    }
}
