//! A linear dimension of a drawing: the dimension line offset from the two points it
//! measures, the extension lines back to them, and its label upright along the line, placed by
//! `render::label`'s placer at the first free spot along it.
//!
//! Takes sheet points (mm, y down) and the label; gives the SVG lines and text. Layout: `Dim`,
//! then its drawing (`lines`) and its label (`label`).

use super::view::{coord, line, text};
use crate::geom::eps;
use crate::render::label::{Anchor, PLAIN, Placer};
use ::svg::Node;
use ::svg::node::element::Group;

/// A linear dimension on the sheet: its line (offset from the points it measures), the
/// extension lines to them, and its label, kept upright along the line.
pub(super) struct Dim {
    a: (f64, f64),
    b: (f64, f64),
    extensions: Vec<[(f64, f64); 2]>,
    label: String,
}

impl Dim {
    /// The dimension between sheet points `a` and `b`, offset by `offset` (sheet mm).
    pub(super) fn new(a: (f64, f64), b: (f64, f64), offset: (f64, f64), label: String) -> Dim {
        let (a2, b2) = (
            (a.0 + offset.0, a.1 + offset.1),
            (b.0 + offset.0, b.1 + offset.1),
        );
        let len = offset.0.hypot(offset.1).max(eps::SAME_POINT);
        let (ux, uy) = (offset.0 / len, offset.1 / len);
        let extensions = if len > 0.5 {
            [(a, a2), (b, b2)]
                .iter()
                .map(|&(p, q)| [(p.0 + ux * 0.8, p.1 + uy * 0.8), (q.0 + ux, q.1 + uy)])
                .collect()
        } else {
            Vec::new()
        };
        Dim {
            a: a2,
            b: b2,
            extensions,
            label,
        }
    }

    /// The line's angle on the sheet (degrees), turned to read from below or from the right.
    fn upright(&self) -> f64 {
        let angle = (self.b.1 - self.a.1)
            .atan2(self.b.0 - self.a.0)
            .to_degrees();
        if angle > 90.0 {
            angle - 180.0
        } else if angle < -90.0 {
            angle + 180.0
        } else {
            angle
        }
    }

    /// Draws the extension lines and the dimension line and blocks them for the labels.
    pub(super) fn lines(&self, g: &mut Group, placer: &mut Placer) {
        for [p, q] in &self.extensions {
            g.append(line(*p, *q, "dim-ext"));
            placer.block_line(*p, *q);
        }
        g.append(line(self.a, self.b, "dim"));
        placer.block_line(self.a, self.b);
    }

    /// The label along the line: over its middle first, then further along, then under it.
    pub(super) fn label(&self, g: &mut Group, placer: &mut Placer) {
        let angle = self.upright();
        let (s, c) = angle.to_radians().sin_cos();
        let spots: Vec<crate::render::label::Spot> = [-0.8, 2.4]
            .iter()
            .flat_map(|&off| {
                [0.5, 0.38, 0.62, 0.26, 0.74].map(|t| crate::render::label::Spot {
                    x: self.a.0 + t * (self.b.0 - self.a.0) - off * s,
                    y: self.a.1 + t * (self.b.1 - self.a.1) + off * c,
                    anchor: Anchor::Middle,
                })
            })
            .collect();
        let at = placer.place_turned(&self.label, PLAIN, &spots, angle);
        let rotate = format!("rotate({} {} {})", coord(angle), coord(at.x), coord(at.y));
        let t = text(at.x, at.y, self.label.as_str()).set("class", "t-dim");
        g.append(t.set("text-anchor", "middle").set("transform", rotate));
    }
}
