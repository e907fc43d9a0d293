//! The cable's path on the sheet and the round guides it wraps.
//!
//! Takes a `CablePath` (world frame, with its guide arcs) or the design's guides and a `View`;
//! gives the path data of the cable (far-side run, arc on guide F, free line, the touched
//! vertices, free line, arc on guide E, far-side run; with point pins just F, the vertices, E)
//! and the guide marks: the post at its diameter, the cable centreline's wrap radius dashed and
//! the centre. Layout: the far-side runs, `cable_d` and its arcs, then the marks.

use super::view::{View, coord, dot, polyline_d};
use crate::cable::{CablePath, GuideArc};
use crate::geom::{Point2, Vec2};
use crate::model::Design;
use crate::model::guide::Guide;
use ::svg::Node;
use ::svg::node::element::{Circle, Group};

/// Length of the far-side run drawn beyond each guide (model mm).
const FAR_RUN: f64 = 12.0;

/// Style of the dashed circle at the cable centreline's wrap radius (the sheet's template has
/// no class for it, and the template stays as it is for drawings without guides).
const WRAP_STYLE: &str =
    "fill: none; stroke: #b36b00; stroke-width: 0.12; stroke-dasharray: 0.8 0.5";

/// Where the far-side run meets a guide (fixed in the fixed frame: the run's direction is) and
/// where its drawn piece ends away from the guide; `f_side` runs arrive, E-side runs leave.
fn far_run(centre: Point2, g: &Guide, f_side: bool) -> (Point2, Point2) {
    let polar = g.travel - g.sense.sign() * std::f64::consts::FRAC_PI_2;
    let on = centre + Vec2::new(polar.cos(), polar.sin()) * g.wrap_radius;
    let u = g.travel_vector();
    (
        on,
        if f_side {
            on - u * FAR_RUN
        } else {
            on + u * FAR_RUN
        },
    )
}

/// Model points the drawing of the guides reaches (for the views' boxes): the posts' extreme
/// points and the far ends of the runs; empty with point pins.
pub(super) fn extent(design: &Design) -> Vec<Point2> {
    let mut out = Vec::new();
    for (centre, guide, f_side) in [
        (design.f, design.guides.f, true),
        (design.e, design.guides.e, false),
    ] {
        let Some(g) = guide else { continue };
        let r = g.wrap_radius.max(0.5 * g.diameter);
        out.extend([
            centre + Vec2::new(r, r),
            centre - Vec2::new(r, r),
            far_run(centre, &g, f_side).1,
        ]);
    }
    out
}

/// The cable at its angle as path data (world frame mapped by `view`).
pub(super) fn cable_d(path: &CablePath, view: &View) -> String {
    let mut d = match path.f_arc {
        Some(arc) => {
            let (far, on) = far_run_of(&arc, true);
            let mut d = polyline_d([view.map(far), view.map(on)]);
            d.push_str(&arc_to(&arc, path.f_touch, view));
            d
        }
        None => polyline_d(std::iter::once(view.map(path.f_touch))),
    };
    for &p in path.wrap.iter().chain(std::iter::once(&path.e_touch)) {
        let (x, y) = view.map(p);
        d.push_str(&format!(" L{} {}", coord(x), coord(y)));
    }
    if let Some(arc) = path.e_arc {
        let (far, on) = far_run_of(&arc, false);
        d.push_str(&arc_to(&arc, on, view));
        let (x, y) = view.map(far);
        d.push_str(&format!(" L{} {}", coord(x), coord(y)));
    }
    d
}

/// The far-side run of an arc: its far end and the point where it meets the guide.
fn far_run_of(arc: &GuideArc, f_side: bool) -> (Point2, Point2) {
    let u = Vec2::new(arc.travel.cos(), arc.travel.sin());
    let on = arc.point(if f_side { arc.start } else { arc.end });
    (
        if f_side {
            on - u * FAR_RUN
        } else {
            on + u * FAR_RUN
        },
        on,
    )
}

/// An SVG arc command along `arc` to the model point `to`. Counter-clockwise in the model is
/// counter-clockwise on the sheet too (y is flipped), SVG's sweep-flag 0.
fn arc_to(arc: &GuideArc, to: Point2, view: &View) -> String {
    let turn = arc.sense.sign() * arc.wrap;
    let large = u8::from(arc.wrap.abs() > std::f64::consts::PI);
    let sweep = u8::from(turn < 0.0);
    let r = coord(arc.radius * view.scale);
    let (x, y) = view.map(to);
    format!(" A{r} {r} 0 {large} {sweep} {} {}", coord(x), coord(y))
}

/// The round guides of `design`: each post at its diameter (white, over the cable), the wrap
/// radius dashed and the centre; `None` with point pins.
pub(super) fn guide_marks(design: &Design, view: &View) -> Option<Group> {
    if design.guides.are_points() {
        return None;
    }
    let mut g = Group::new().set("class", "guides");
    for (centre, guide) in [(design.f, design.guides.f), (design.e, design.guides.e)] {
        let Some(guide) = guide else { continue };
        let s = view.map(centre);
        g.append(dot(s, 0.5 * guide.diameter * view.scale, "pin"));
        let wrap = Circle::new()
            .set("cx", coord(s.0))
            .set("cy", coord(s.1))
            .set("r", coord(guide.wrap_radius * view.scale))
            .set("style", WRAP_STYLE);
        g.append(wrap);
        g.append(dot(s, 0.2, "point"));
    }
    Some(g)
}

/// The sheet radius a pin's mark takes: the wrap radius of its guide, or 0 for a point.
pub(super) fn mark_radius(guide: Option<Guide>, view: &View) -> f64 {
    guide.map_or(0.0, |g| g.wrap_radius.max(0.5 * g.diameter) * view.scale)
}
