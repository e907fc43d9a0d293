//! The shop drawing's notes: the layers as a table, the part's figures, and how to make it.
//!
//! Takes the shop input and the sheet's placer; gives one group of fixed rows under section
//! A–A (each row's text blocked for the placer). The table: per layer its plate name, thickness,
//! z range and outside size (the bounds of its contour); then the overall figures
//! (`Extent`), the cable and the outline's corners, laser cutting (kerf, index marks, bolts)
//! and printing (`PrintSummary`). Layout: the table (`layer_rows`), the notes (`notes`), then
//! `panel`.

use super::super::view::{Rect, bounds, line, text, wrap};
use super::ShopInput;
use crate::geom::format::fixed_text;
use crate::model::Orientation;
use crate::render::label::{Anchor, Placer, SMALL, Spot, text_box};
use ::svg::Node;
use ::svg::node::element::Group;

const NOTES: Rect = Rect {
    x: 232.0,
    y: 128.0,
    w: 171.0,
    h: 125.0,
};

/// Columns of the layer table (mm from the panel's left edge) and their headings.
const COLUMNS: [(f64, &str); 5] = [
    (0.0, "layer"),
    (26.0, "thickness"),
    (46.0, "z from – to"),
    (80.0, "outside x × y"),
    (118.0, "cut or print from"),
];

/// Line pitch of the notes (mm).
const PITCH: f64 = 3.2;
/// Characters per line of a note.
const NOTE_CHARS: usize = 118;
/// Chord tolerance of the contours' bounds (mm).
const BOUNDS_TOLERANCE: f64 = 1e-3;

fn mm(v: f64) -> String {
    fixed_text(v, 3)
}

/// One row per layer of the stack, bottom to top.
fn layer_rows(input: &ShopInput) -> Vec<[String; 5]> {
    let part = input.part;
    let name = input.name;
    part.layers()
        .iter()
        .zip(&input.plates.plates)
        .map(|(layer, plate)| {
            let c = part.contour(layer.kind).flatten(BOUNDS_TOLERANCE);
            let (lo, hi) = bounds(c.points.iter().copied());
            [
                plate.name.clone(),
                mm(layer.top - layer.bottom),
                format!("{} – {}", mm(layer.bottom), mm(layer.top)),
                format!("{} × {}", mm(hi.x - lo.x), mm(hi.y - lo.y)),
                format!("{name}.dxf plate \"{}\"", plate.name),
            ]
        })
        .collect()
}

/// The notes under the table, unwrapped.
fn notes(input: &ShopInput) -> Vec<String> {
    let part = input.part;
    let p = &part.params;
    let e = &input.extent;
    let b = e.bounds;
    let print = input.print;
    let placed = match print.orientation {
        Orientation::Print => "turned over, the wide flange's outer face on the bed",
        Orientation::Design => "as designed, the hub at z = 0",
    };
    let corners = if p.round_corners {
        format!(
            "rounded to the cable's bend radius {} (part.round_corners)",
            mm(p.cable_min_bend_radius)
        )
    } else {
        "sharp, as the solver closes it".to_string()
    };
    let name = input.name;
    vec![
        format!(
            "Overall: radius R {} about the axis O, {} × {} across x × y (x {} … {}, y {} … {}), height {}.",
            mm(e.overall_radius),
            mm(b[2] - b[0]),
            mm(b[3] - b[1]),
            mm(b[0]),
            mm(b[2]),
            mm(b[1]),
            mm(b[3]),
            mm(part.height())
        ),
        format!(
            "Profile: the cable's centre line is report.json's outline; the groove bottom is it offset in by the cable radius {}, the flange out by {}; corners {corners}.",
            mm(0.5 * p.cable_diameter),
            mm(p.flange_height)
        ),
        format!(
            "Laser cut: {name}.dxf or {name}-cut.svg, one plate per layer, sheet thickness = layer thickness; kerf {} compensated (outsides out, holes in by half); line the plates up by the engraved {} and {} marks.",
            mm(p.kerf),
            part.index_marks[0].0,
            part.index_marks[1].0
        ),
        format!(
            "3D print: {name}.stl or {name}.3mf in one piece, placed {placed}; groove flanks {}° from the axis ({} high), groove bottom {} wide; height {}.",
            fixed_text(print.groove_flank_deg, 1),
            mm(print.flank_height),
            mm(print.groove_bottom_width),
            mm(print.height)
        ),
        "Units mm. The sizes are the model's: fits and kerf are in the geometry, no further tolerances are given here.".to_string(),
    ]
}

/// The table and the notes, at fixed rows.
pub(super) fn panel(input: &ShopInput, placer: &mut Placer) -> Group {
    let mut g = Group::new().set("id", "notes");
    g.append(text(NOTES.x, NOTES.y - 4.0, "Layers and notes").set("class", "h2"));
    let mut y = NOTES.y;
    let mut row = |g: &mut Group, cells: &[String], class: &str, y: f64| {
        for ((dx, _), cell) in COLUMNS.iter().zip(cells) {
            let spot = Spot {
                x: NOTES.x + dx,
                y,
                anchor: Anchor::Start,
            };
            placer.block(text_box(cell, SMALL, spot));
            g.append(text(spot.x, spot.y, cell.as_str()).set("class", class));
        }
    };
    let heads: Vec<String> = COLUMNS.iter().map(|(_, h)| h.to_string()).collect();
    row(&mut g, &heads, "small t-info", y);
    g.append(line((NOTES.x, y + 1.0), (NOTES.right(), y + 1.0), "rule"));
    for cells in layer_rows(input) {
        y += PITCH;
        row(&mut g, &cells, "small", y);
    }
    y += PITCH + 1.5;
    for note in notes(input) {
        for l in wrap(&note, NOTE_CHARS) {
            y += PITCH;
            let spot = Spot {
                x: NOTES.x,
                y,
                anchor: Anchor::Start,
            };
            placer.block(text_box(&l, SMALL, spot));
            g.append(text(spot.x, spot.y, l).set("class", "small"));
        }
        y += 0.8;
    }
    g
}
