//! The drawing's panel of an antagonistic pair: both grooves' outlines in the part's frame at
//! θ = 0 with both cables' pins, and both true error curves on one axis. It takes the place of
//! the panel of both methods. Serialiser only: the numbers come from `pair`.

use super::compare::PANEL;
use super::plot::curves_panel;
use super::view::{Rect, outlines_view, text};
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

/// Narrower than the panel's left column so that the curves' y labels (four decimals) clear it.
const PROFILES: Rect = Rect {
    x: 232.0,
    y: 97.0,
    w: 55.0,
    h: 42.0,
};

const CURVES: Rect = Rect {
    x: 300.0,
    y: 97.0,
    w: 103.0,
    h: 35.0,
};

const CLASSES: [&str; 2] = ["cmp-envelope", "cmp-paper"];

/// The whole panel.
pub(super) fn panel(p: &PairPanel, design: &crate::model::Design) -> Group {
    let mut g = Group::new().set("id", "pair");
    let title = "Antagonistic pair: groove 1 (hub side) and groove 2 (partner), true error";
    g.append(text(PANEL.x, PANEL.y, title).set("class", "h2"));
    g.append(profiles(p));
    g.append(curves(p, design));
    g
}

/// Both grooves' outlines at one scale, with O and their pins F1, E1, F2, E2.
fn profiles(p: &PairPanel) -> Group {
    let grooves = [&p.first, &p.partner];
    let outlines = [0, 1].map(|k| (grooves[k].outline, CLASSES[k]));
    let pins: Vec<(String, Point2)> = (grooves.iter().enumerate())
        .flat_map(|(k, gr)| {
            ["F", "E"]
                .iter()
                .zip(gr.pins)
                .map(move |(name, q)| (format!("{name}{}", k + 1), q))
        })
        .collect();
    outlines_view(PROFILES, &outlines, &pins)
}

/// Both grooves' true error curves on one axis.
fn curves(p: &PairPanel, design: &crate::model::Design) -> Group {
    let curves = [(p.first.curve, CLASSES[0]), (p.partner.curve, CLASSES[1])];
    let rows = [
        (
            CLASSES[0],
            format!("groove 1: e_peak {} mm", signed(p.first.e_peak, 4)),
        ),
        (
            CLASSES[1],
            format!(
                "groove 2 (partner): e_peak {} mm",
                signed(p.partner.e_peak, 4)
            ),
        ),
    ];
    curves_panel(CURVES, design, &curves, &[], &rows, 52.0)
}
