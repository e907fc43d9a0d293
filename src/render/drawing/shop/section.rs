//! The shop drawing's section A–A: the half of the part on +x cut by the plane y = 0 through
//! the axis, radius r across and height z up, at its own standard scale.
//!
//! Takes the shop input and the sheet's placer; gives the view's group and its scale. Each
//! layer (`Part::layers`) is drawn as its cut face, from the bore's edge to where its outside
//! contour crosses +x (`part::ray_radius` on the contour's polygon), between its z faces. The
//! dimensions: every face's height z at the axis, every layer's thickness beside the stack, the
//! groove's width (the core's thickness) and depth (flange edge − groove bottom at +x), and the
//! bore and hub callouts. Layout: `view`, the layers' faces (`faces`), then the dimensions.

use super::super::view::{Rect, SCALES, View, line, rect, text};
use super::marks::{callout, heading};
use super::{Scaled, ShopInput};
use crate::geom::format::fixed_text;
use crate::geom::{Point2, Vec2};
use crate::part::{Layer, LayerKind, Part, ray_radius};
use crate::render::label::{Anchor, Placer, SMALL, Spot, text_box};
use ::svg::Node;
use ::svg::node::element::Group;
use std::f64::consts::FRAC_PI_4;

const SECTION: Rect = Rect {
    x: 232.0,
    y: 22.0,
    w: 171.0,
    h: 92.0,
};

/// Chord tolerance of the contours' polygons the section is cut from (mm).
const CUT_TOLERANCE: f64 = 1e-3;

/// One layer as cut: its kind, z range and radial extent at +x.
struct CutFace {
    layer: Layer,
    name: String,
    inner: f64,
    outer: f64,
}

/// The layers' names as the plates give them (hub, flange 1, core, …), bottom to top.
fn faces(input: &ShopInput) -> Vec<CutFace> {
    let part = input.part;
    let x = Vec2::new(1.0, 0.0);
    part.layers()
        .into_iter()
        .zip(&input.plates.plates)
        .map(|(layer, plate)| CutFace {
            layer,
            name: plate.name.clone(),
            inner: part.bore.radius,
            outer: ray_radius(&part.contour(layer.kind).flatten(CUT_TOLERANCE).points, x),
        })
        .collect()
}

/// Section A–A with its dimensions.
pub(super) fn view(input: &ShopInput, placer: &mut Placer) -> Scaled {
    let part = input.part;
    let faces = faces(input);
    let r_max = faces.iter().map(|f| f.outer).fold(0.0, f64::max);
    let height = part.height();
    // Room for the z labels left of the axis and the thickness chain right of the stack.
    let inner = Rect {
        x: SECTION.x + 20.0,
        y: SECTION.y + 6.0,
        w: SECTION.w - 20.0 - 44.0,
        h: SECTION.h - 16.0,
    };
    let view = View::fit(Point2::origin(), Point2::new(r_max, height), inner, &SCALES);
    let mut g = Group::new().set("id", "section-view");
    let words = "Section A–A: the plane y = 0 through the axis, +x half (r across, z up)";
    heading(&mut g, placer, SECTION, SECTION.right(), words);
    let axis_top = view.map(Point2::new(0.0, height + 2.0));
    let axis_bottom = view.map(Point2::new(0.0, -2.0));
    g.append(line(axis_top, axis_bottom, "centre"));
    for f in &faces {
        let (a, b) = (
            view.map(Point2::new(f.inner, f.layer.top)),
            view.map(Point2::new(f.outer, f.layer.bottom)),
        );
        let r = Rect {
            x: a.0,
            y: a.1,
            w: b.0 - a.0,
            h: b.1 - a.1,
        };
        g.append(rect(r, "cut-face"));
        placer.block_polyline(&[
            (r.x, r.y),
            (r.right(), r.y),
            (r.right(), r.bottom()),
            (r.x, r.bottom()),
            (r.x, r.y),
        ]);
    }
    heights(&mut g, placer, &faces, &view);
    thicknesses(&mut g, placer, &faces, &view, r_max);
    groove(&mut g, placer, part, &faces, &view);
    let bore_at = view.map(Point2::new(part.bore.radius, 0.0));
    let note = format!("bore ⌀{} through", fixed_text(2.0 * part.bore.radius, 3));
    callout(&mut g, placer, bore_at, 3.0 * FRAC_PI_4, &note);
    Scaled {
        group: g,
        scale: view.scale,
    }
}

/// The height z of every face, left of the axis, with a tick from the axis.
fn heights(g: &mut Group, placer: &mut Placer, faces: &[CutFace], view: &View) {
    let mut zs: Vec<f64> = faces.iter().map(|f| f.layer.bottom).collect();
    zs.extend(faces.last().map(|f| f.layer.top));
    for z in zs {
        let at = view.map(Point2::new(0.0, z));
        g.append(line((at.0 - 6.0, at.1), (at.0 - 0.5, at.1), "dim-ext"));
        let label = format!("z {}", fixed_text(z, 3));
        let spot = Spot {
            x: at.0 - 7.0,
            y: at.1 + 0.7,
            anchor: Anchor::End,
        };
        let spots = [
            spot,
            Spot {
                y: spot.y - 1.2,
                ..spot
            },
            Spot {
                y: spot.y + 1.2,
                ..spot
            },
        ];
        let spot = placer.place(&label, SMALL, &spots);
        g.append(
            text(spot.x, spot.y, label)
                .set("class", "small t-dim")
                .set("text-anchor", "end"),
        );
    }
}

/// Each layer's thickness: a chain of dimension lines right of the stack, each labelled
/// beside it with the plate's name.
fn thicknesses(g: &mut Group, placer: &mut Placer, faces: &[CutFace], view: &View, r_max: f64) {
    let x = view.map(Point2::new(r_max, 0.0)).0 + 6.0;
    for f in faces {
        let (top, bottom) = (
            view.map(Point2::new(r_max, f.layer.top)).1,
            view.map(Point2::new(r_max, f.layer.bottom)).1,
        );
        g.append(line((x - 1.5, top), (x + 1.5, top), "dim-ext"));
        g.append(line((x - 1.5, bottom), (x + 1.5, bottom), "dim-ext"));
        g.append(line((x, top), (x, bottom), "dim"));
        placer.block_line((x, top), (x, bottom));
        let t = f.layer.top - f.layer.bottom;
        let what = match f.layer.kind {
            LayerKind::Core | LayerKind::PartnerCore => " = groove width",
            _ => "",
        };
        let label = format!("{} {}{what}", f.name, fixed_text(t, 3));
        let mid = 0.5 * (top + bottom) + 0.7;
        let spot = Spot {
            x: x + 2.5,
            y: mid,
            anchor: Anchor::Start,
        };
        placer.block(text_box(&label, SMALL, spot));
        g.append(text(spot.x, spot.y, label).set("class", "small t-dim"));
    }
}

/// The groove's depth at +x: from the groove bottom (the core's edge) to the flange's edge,
/// drawn across the groove with a callout.
fn groove(g: &mut Group, placer: &mut Placer, part: &Part, faces: &[CutFace], view: &View) {
    let core = faces.iter().find(|f| f.layer.kind == LayerKind::Core);
    let flange = faces.iter().find(|f| f.layer.kind == LayerKind::Flange);
    let (Some(core), Some(flange)) = (core, flange) else {
        return;
    };
    let z = 0.5 * (core.layer.bottom + core.layer.top);
    let (a, b) = (
        view.map(Point2::new(core.outer, z)),
        view.map(Point2::new(flange.outer, z)),
    );
    g.append(line(a, b, "dim"));
    placer.block_line(a, b);
    let note = format!(
        "groove depth {} at +x; cable ⌀{}",
        fixed_text(flange.outer - core.outer, 3),
        fixed_text(part.params.cable_diameter, 3)
    );
    callout(g, placer, b, -FRAC_PI_4, &note);
}
