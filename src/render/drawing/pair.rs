//! The drawing's panel of an antagonistic pair: both grooves' outlines in the part's frame at
//! θ = 0 with both cables' pins, and both true error curves on one axis. It takes the place of
//! the panel of both methods. Serialiser only: the numbers come from `pair`.

use super::compare::PANEL;
use super::plot::{Axes, TickLabels};
use super::view::{Rect, View, bounds, dot, line, pad, path, polyline_d, rect, text};
use crate::cable::CurvePoint;
use crate::geom::Point2;
use crate::geom::format::signed;
use ::svg::Node;
use ::svg::node::element::Group;

/// One groove of the pair as the panel draws it.
#[derive(Clone, Copy, Debug)]
pub struct PairGroove<'a> {
    /// Its exported outline, part frame at θ = 0.
    pub outline: &'a [Point2],
    /// Its pins F and E.
    pub pins: [Point2; 2],
    /// Its true error curve over the range.
    pub curve: &'a [CurvePoint],
    /// Its signed e_peak (mm).
    pub e_peak: f64,
}

/// Both grooves of a pair: the first cable's and its partner's.
#[derive(Clone, Copy, Debug)]
pub struct PairPanel<'a> {
    /// The first cable's groove (shortened by the pulley as the joint lengthens it).
    pub first: PairGroove<'a>,
    /// The partner's (lengthened by the pulley).
    pub partner: PairGroove<'a>,
}

const PROFILES: Rect = Rect {
    x: 232.0,
    y: 97.0,
    w: 60.0,
    h: 42.0,
};

const CURVES: Rect = Rect {
    x: 300.0,
    y: 97.0,
    w: 103.0,
    h: 35.0,
};

const CLASSES: [&str; 2] = ["cmp-envelope", "cmp-paper"];

const TICKS: TickLabels = TickLabels {
    class: "tiny",
    below: 3.0,
    left: 1.0,
    raise: 0.6,
};

/// The whole panel.
pub(super) fn panel(p: &PairPanel, design: &crate::model::Design) -> Group {
    let mut g = Group::new().set("id", "pair");
    let title = "Antagonistic pair: groove 1 (hub side) and groove 2 (partner), true error";
    g.append(text(PANEL.x, PANEL.y, title).set("class", "h2"));
    g.append(profiles(p));
    g.append(curves(p, design));
    g
}

fn profiles(p: &PairPanel) -> Group {
    let mut g = Group::new().set("class", "mini");
    let grooves = [&p.first, &p.partner];
    let all = grooves
        .iter()
        .flat_map(|gr| gr.outline.iter().copied().chain(gr.pins))
        .chain([Point2::origin()]);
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
    for (k, gr) in grooves.iter().enumerate() {
        if !gr.outline.is_empty() {
            let closed = gr.outline.iter().chain(gr.outline.first());
            g.append(path(polyline_d(closed.map(|&q| view.map(q))), CLASSES[k]));
        }
        for (name, q) in ["F", "E"].iter().zip(gr.pins) {
            let s = view.map(q);
            g.append(dot(s, 0.5, "pin"));
            let label = format!("{name}{}", k + 1);
            g.append(text(s.0 + 1.0, s.1 - 0.8, label).set("class", "tiny"));
        }
    }
    g.append(dot(o, 0.3, "point"));
    g
}

fn curves(p: &PairPanel, design: &crate::model::Design) -> Group {
    let mut g = Group::new();
    let grooves = [&p.first, &p.partner];
    let values = grooves
        .iter()
        .flat_map(|gr| gr.curve.iter().map(|c| c.error));
    let axes = Axes::fit(values, design.range.to_degrees(), CURVES, 4.0)
        .labelled_from(design.home.to_degrees());
    axes.draw_grid(&mut g, &TICKS);
    g.append(rect(CURVES, "box"));
    for (k, gr) in grooves.iter().enumerate() {
        let points = gr
            .curve
            .iter()
            .map(|c| axes.map(((c.angle / design.ratio).to_degrees(), c.error)));
        g.append(path(polyline_d(points), CLASSES[k]));
    }
    let x_title = text(
        CURVES.x + CURVES.w,
        CURVES.y + CURVES.h + 6.0,
        "θ (°), error in mm",
    );
    g.append(x_title.set("class", "tiny").set("text-anchor", "end"));
    let rows = [
        format!("groove 1: e_peak {} mm", signed(p.first.e_peak, 4)),
        format!(
            "groove 2 (partner): e_peak {} mm",
            signed(p.partner.e_peak, 4)
        ),
    ];
    let (lx, ly) = (CURVES.x + 2.0, CURVES.y + 3.0);
    let mut bg = rect(
        Rect {
            x: lx - 1.0,
            y: ly - 2.3,
            w: 52.0,
            h: 5.2,
        },
        "key",
    );
    bg.assign("fill", "#fff");
    g.append(bg);
    for (k, label) in rows.iter().enumerate() {
        let y = ly + 2.4 * k as f64;
        g.append(line((lx, y - 0.6), (lx + 5.0, y - 0.6), CLASSES[k]));
        g.append(text(lx + 6.5, y, label.as_str()).set("class", "tiny"));
    }
    g
}
