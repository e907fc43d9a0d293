//! The shop drawing's small builders: a part contour as an SVG path with its true arcs, a
//! contour's polygon on the sheet (for the placer), and a callout (a leader from a feature to
//! its note, the note placed by `render::label`), a view's heading.
//!
//! Takes model contours (mm, y up) through a `View`, or sheet points (mm, y down); gives SVG
//! elements.

use super::super::view::{Rect, View, coord, path, text};
use crate::geom::{Contour, Segment};
use crate::render::label::{Anchor, Placer, Quad, SMALL, Spot, around, width};
use ::svg::Node;
use ::svg::node::element::{Group, Path};

/// Chord tolerance of the polygons blocked for the placer (mm of model): a sampling of the
/// drawn curve for label placement only.
const BLOCK_TOLERANCE: f64 = 0.05;

/// A view's heading on the baseline 3 mm above `view`, its line up to x = `right` kept clear of
/// labels.
pub(super) fn heading(g: &mut Group, placer: &mut Placer, view: Rect, right: f64, words: &str) {
    g.append(text(view.x, view.y - 3.0, words).set("class", "h2"));
    placer.block(Quad::rect(view.x, view.y - 6.0, right, view.y - 1.5));
}

/// `contour` as one closed path of `class`, its arcs as SVG arcs.
pub(super) fn contour_path<T: Clone>(contour: &Contour<T>, view: &View, class: &str) -> Path {
    let mut d = String::new();
    for (i, segment) in contour.segments().enumerate() {
        let (sx, sy) = view.map(segment.start());
        if i == 0 {
            d.push_str(&format!("M{} {}", coord(sx), coord(sy)));
        }
        let (x, y) = view.map(segment.end());
        match segment {
            Segment::Line { .. } => d.push_str(&format!(" L{} {}", coord(x), coord(y))),
            Segment::Arc(arc) => {
                // Counter-clockwise in the model is counter-clockwise on the sheet too (y is
                // flipped), which is SVG's negative sweep direction: sweep-flag 0.
                let large = u8::from(arc.sweep.abs() > std::f64::consts::PI);
                let sweep = u8::from(!arc.ccw());
                let r = coord(arc.radius * view.scale);
                d.push_str(&format!(
                    " A{r} {r} 0 {large} {sweep} {} {}",
                    coord(x),
                    coord(y)
                ));
            }
        }
    }
    d.push_str(" Z");
    path(d, class)
}

/// The contour's polygon on the sheet, closed (first point repeated), for `Placer::block_polyline`.
pub(super) fn sheet_polygon<T: Clone>(contour: &Contour<T>, view: &View) -> Vec<(f64, f64)> {
    let points = contour
        .flatten(BLOCK_TOLERANCE / view.scale.max(1.0))
        .points;
    let mut sheet: Vec<(f64, f64)> = points.iter().map(|&p| view.map(p)).collect();
    if let Some(&first) = sheet.first() {
        sheet.push(first);
    }
    sheet
}

/// A note for the feature at `at` (sheet mm): the note placed around it, `first` the preferred
/// direction (sheet radians, y down), 12 mm out or farther, and a leader from the note to the
/// feature with an arrow at the feature; in the sheet's `small` text.
pub(super) fn callout(g: &mut Group, placer: &mut Placer, at: (f64, f64), first: f64, note: &str) {
    let style = SMALL;
    let spots: Vec<Spot> = [12.0, 18.0, 26.0, 34.0]
        .iter()
        .flat_map(|&gap| around(at, first, gap, style))
        .collect();
    let spot = placer.place(note, style, &spots);
    // The leader leaves the note at its baseline's end nearest the feature.
    let w = width(note, style);
    let x0 = match spot.anchor {
        Anchor::Start => spot.x,
        Anchor::Middle => spot.x - 0.5 * w,
        Anchor::End => spot.x - w,
    };
    let from_x = if (at.0 - x0).abs() < (at.0 - (x0 + w)).abs() {
        x0
    } else {
        x0 + w
    };
    let from = (from_x, spot.y + 0.6);
    let d = format!(
        "M{} {} L{} {}",
        coord(from.0),
        coord(from.1),
        coord(at.0),
        coord(at.1)
    );
    g.append(path(d, "leader"));
    placer.block_line(from, at);
    g.append(
        text(spot.x, spot.y, note)
            .set("class", "small t-dim")
            .set("text-anchor", spot.anchor.name()),
    );
}
