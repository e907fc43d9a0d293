//! The routing panel of the drawing: the pulley turned to each given joint angle in the fixed
//! frame, with the pins (round guides as posts with the cable wrapped on them), the cable as the
//! validator lays it on the exported outline, its contacts and a caption naming the vertices it
//! meets and the true length error there.
//!
//! Takes the drawing input (its `cables`, one cell each) and the outline's polygon; gives one
//! group. Layout: `routing_angles` (which angles the pipeline lays the cable at), the panel,
//! one cell, and the caption with the paper's vertex names.

use super::DrawingInput;
use super::guides::{cable_d, extent, guide_marks, mark_radius};
use super::view::{
    Rect, View, bounds, dot, label_away, line, outline_paths, pad, path, rect, text, wrap,
};
use crate::cable::{CableAt, CablePath};
use crate::geom::eps;
use crate::geom::format::{fixed_text, signed};
use crate::geom::{Contour, Point2, rotation_cw};
use crate::profile::outline::Section;
use ::svg::Node;
use ::svg::node::element::Group;

const ROUTING: Rect = Rect {
    x: 15.0,
    y: 203.0,
    w: 205.0,
    h: 78.0,
};

/// The pulley angles of the routing cells: 0°, 45° and 90° for a 90° turn, else 0, kΘ/2, kΘ.
pub fn routing_angles(design: &crate::model::Design) -> [f64; 3] {
    let range = design.turn();
    if (range - std::f64::consts::FRAC_PI_2).abs() < eps::ANGLE_TIE {
        [0.0, std::f64::consts::FRAC_PI_4, range]
    } else {
        [0.0, 0.5 * range, range]
    }
}

/// One cell per given cable, side by side at one scale.
pub(super) fn routing_views(drawing: &DrawingInput, poly: &Contour<Section>) -> Group {
    let design = &drawing.profile.design;
    // One box for all cells, so that they share a scale.
    let model = pad(
        bounds(
            drawing
                .cables
                .iter()
                .flat_map(|c| {
                    let rot = rotation_cw(c.angle);
                    poly.points.iter().map(move |&p| rot * p)
                })
                .chain([design.f, design.e])
                .chain(extent(design)),
        ),
        6.0,
    );
    let cells = drawing.cables.len().max(1) as f64;
    let width = (ROUTING.w - (cells - 1.0) * 4.0) / cells;
    let mut g = Group::new().set("id", "routing");
    g.append(
        text(
            ROUTING.x,
            ROUTING.y - 9.0,
            "Cable routing (fixed frame), laid on the outline as exported",
        )
        .set("class", "h2"),
    );
    for (k, cable) in drawing.cables.iter().enumerate() {
        let cell = Rect {
            x: ROUTING.x + k as f64 * (width + 4.0),
            y: ROUTING.y,
            w: width,
            h: ROUTING.h - 12.0,
        };
        g.append(routing_cell(drawing, poly, cable, cell, model));
    }
    g
}

/// One routing view: the pulley turned by `angle`, the pins and the cable with its contacts.
fn routing_cell(
    drawing: &DrawingInput,
    poly: &Contour<Section>,
    cable: &CableAt,
    cell: Rect,
    (min, max): (Point2, Point2),
) -> Group {
    let (design, angle) = (&drawing.profile.design, cable.angle);
    let view = View::fit(min, max, cell, &[]);
    let mut g = Group::new().set("class", "mini");
    let frame = Rect {
        x: cell.x,
        y: cell.y - 6.0,
        w: cell.w,
        h: cell.h + 18.0,
    };
    g.append(rect(frame, "box"));
    let title = format!(
        "θ = {}°",
        fixed_text(design.joint_angle(angle).to_degrees(), 1)
    );
    g.append(text(cell.x + 1.5, cell.y - 2.2, title).set("class", "h2"));
    let o = view.map(Point2::origin());
    let (lo, hi) = (view.map(min), view.map(max));
    g.append(line((lo.0, o.1), (hi.0, o.1), "centre"));
    g.append(line((o.0, hi.1), (o.0, lo.1), "centre"));
    if let Some(route) = &cable.path {
        g.append(path(cable_d(route, &view), "cable"));
    }
    g.append(outline_paths(drawing.outline, &view, angle));
    let (rot, corners) = (rotation_cw(angle), drawing.outline.corners());
    for (name, p) in [("B", corners.b), ("C", corners.c)] {
        let s = view.map(rot * p);
        g.append(dot(s, 0.35, "point"));
        g.append(label_away(s, o, 2.2, name, "small"));
    }
    if let Some(route) = &cable.path {
        for p in [route.wrap[0], route.wrap[route.wrap.len() - 1]] {
            g.append(dot(view.map(p), 0.5, "contact"));
        }
    }
    if let Some(marks) = guide_marks(design, &view) {
        g.append(marks);
    }
    for (name, p, guide) in [
        ("F", design.f, design.guides.f),
        ("E", design.e, design.guides.e),
    ] {
        let s = view.map(p);
        if guide.is_none() {
            g.append(dot(s, 0.6, "pin"));
        }
        let r = mark_radius(guide, &view);
        let label = text(s.0 - 1.0 - r, s.1 - 1.2 - r, name);
        g.append(label.set("class", "small").set("text-anchor", "end"));
    }
    let caption = cable_caption(drawing, poly, angle, cable.path.as_ref());
    for (k, l) in wrap(&caption, 62).iter().enumerate() {
        let y = cell.y + cell.h + 5.5 + 2.4 * k as f64;
        g.append(text(cell.x + 1.5, y, l.as_str()).set("class", "tiny"));
    }
    g
}

/// Where the cable touches at `angle` and the true length error there.
fn cable_caption(
    drawing: &DrawingInput,
    poly: &Contour<Section>,
    angle: f64,
    cable: Option<&CablePath>,
) -> String {
    let Some(route) = cable else {
        return "no cable path: a pin is inside the pulley or the cable misses it".to_string();
    };
    let error = drawing
        .validation
        .rotation
        .curve
        .iter()
        .min_by(|a, b| (a.angle - angle).abs().total_cmp(&(b.angle - angle).abs()))
        .map_or(String::new(), |p| {
            format!(", true length error {} mm", signed(p.error, 4))
        });
    format!(
        "cable from F meets {}, leaves {} to E{error}",
        vertex_name(poly, route.f_contact),
        vertex_name(poly, route.e_contact),
    )
}

/// A polygon vertex in the paper's names: the corners, R_j on Arc BC, P_n on Arc AB.
fn vertex_name(poly: &Contour<Section>, i: usize) -> String {
    let (b, a, d) = (
        poly.start_of(Section::ArcAb),
        poly.start_of(Section::LineDa),
        poly.start_of(Section::ArcCd),
    );
    match i {
        0 => "C (Arc BC)".to_string(),
        _ if i == b => "B".to_string(),
        _ if i == a => "A (Arc AB)".to_string(),
        _ if i == d => "D (Arc CD)".to_string(),
        _ if i < b => format!("R_{i} (Arc BC)"),
        _ if i < a => format!("P_{} (Arc AB)", i - b),
        _ => format!("vertex {i} (Arc CD)"),
    }
}
