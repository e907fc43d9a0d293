//! Model to sheet, and the small SVG builders every panel of the drawing uses.
//!
//! Takes model points (mm, y up) and sheet positions (mm, y down); gives SVG elements whose
//! numbers are written by `coord` (three decimals, −0 as 0). Layout: `View` and `Rect` (the
//! mapping and the boxes it maps into), the standard scales, bounding boxes; then the element
//! builders (`text`, `line`, `path`, `dot`, `rect`), the outline's paths, and the text
//! helpers (`label_away`, `wrap`).

use crate::geom::eps;
use crate::geom::format::{self, fixed_text};
use crate::geom::{Point2, Segment, rotation_cw};
use crate::profile::outline::{Outline, Section};
use ::svg::Node;
use ::svg::node::element::{Circle, Group, Line, Path, Rectangle, Text};

/// A sheet coordinate or length for markup: three decimals, ASCII minus, −0 as 0.
pub(super) fn coord(v: f64) -> String {
    format::fixed(v, 3)
}

/// Model (mm, y up) → sheet (mm, y down): sheet = origin + scale·(x, −y).
#[derive(Clone, Copy, Debug)]
pub(super) struct View {
    pub(super) ox: f64,
    pub(super) oy: f64,
    pub(super) scale: f64,
}

impl View {
    pub(super) fn map(&self, p: Point2) -> (f64, f64) {
        (self.ox + self.scale * p.x, self.oy - self.scale * p.y)
    }

    /// The largest scale of `scales` at which the model box fits the sheet box, centred.
    pub(super) fn fit(min: Point2, max: Point2, sheet: Rect, scales: &[f64]) -> View {
        let (w, h) = (
            (max.x - min.x).max(eps::SAME_POINT),
            (max.y - min.y).max(eps::SAME_POINT),
        );
        let fits = |s: f64| s * w <= sheet.w && s * h <= sheet.h;
        let scale = scales
            .iter()
            .copied()
            .find(|&s| fits(s))
            .unwrap_or_else(|| (sheet.w / w).min(sheet.h / h));
        let (cx, cy) = (0.5 * (min.x + max.x), 0.5 * (min.y + max.y));
        View {
            ox: sheet.x + 0.5 * sheet.w - scale * cx,
            oy: sheet.y + 0.5 * sheet.h + scale * cy,
            scale,
        }
    }
}

/// A rectangle on the sheet (mm, y down).
pub(super) use crate::render::chart::Rect;

/// Standard drawing scales, largest first.
pub(super) const SCALES: [f64; 9] = [10.0, 5.0, 4.0, 2.5, 2.0, 1.5, 1.0, 0.5, 0.4];

pub(super) fn scale_label(s: f64) -> String {
    if s >= 1.0 {
        format!("{}:1", fixed_text(s, if s.fract() == 0.0 { 0 } else { 1 }))
    } else {
        format!(
            "1:{}",
            fixed_text(1.0 / s, if (1.0 / s).fract() == 0.0 { 0 } else { 1 })
        )
    }
}

pub(super) fn bounds(points: impl IntoIterator<Item = Point2>) -> (Point2, Point2) {
    let mut min = Point2::new(f64::INFINITY, f64::INFINITY);
    let mut max = Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in points {
        min = Point2::new(min.x.min(p.x), min.y.min(p.y));
        max = Point2::new(max.x.max(p.x), max.y.max(p.y));
    }
    if !min.x.is_finite() {
        return (Point2::origin(), Point2::origin());
    }
    (min, max)
}

pub(super) fn pad(b: (Point2, Point2), margin: f64) -> (Point2, Point2) {
    (
        Point2::new(b.0.x - margin, b.0.y - margin),
        Point2::new(b.1.x + margin, b.1.y + margin),
    )
}

pub(super) fn text(x: f64, y: f64, content: impl Into<String>) -> Text {
    Text::new(content.into())
        .set("x", coord(x))
        .set("y", coord(y))
}

pub(super) fn line(a: (f64, f64), b: (f64, f64), class: &str) -> Line {
    Line::new()
        .set("class", class)
        .set("x1", coord(a.0))
        .set("y1", coord(a.1))
        .set("x2", coord(b.0))
        .set("y2", coord(b.1))
}

pub(super) fn polyline_d(points: impl IntoIterator<Item = (f64, f64)>) -> String {
    let mut d = String::new();
    for (k, (x, y)) in points.into_iter().enumerate() {
        d.push_str(if k == 0 { "M" } else { " L" });
        d.push_str(&format!("{} {}", coord(x), coord(y)));
    }
    d
}

pub(super) fn path(d: String, class: &str) -> Path {
    Path::new().set("class", class).set("d", d)
}

pub(super) fn dot(p: (f64, f64), r: f64, class: &str) -> Circle {
    Circle::new()
        .set("class", class)
        .set("cx", coord(p.0))
        .set("cy", coord(p.1))
        .set("r", coord(r))
}

pub(super) fn rect(r: Rect, class: &str) -> Rectangle {
    Rectangle::new()
        .set("class", class)
        .set("x", coord(r.x))
        .set("y", coord(r.y))
        .set("width", coord(r.w))
        .set("height", coord(r.h))
}

pub(super) fn part_class(part: Section) -> &'static str {
    match part {
        Section::ArcBc => "arc-bc",
        Section::ArcAb => "arc-ab",
        Section::LineDa => "line-da",
        Section::ArcCd => "arc-cd",
    }
}

/// The outline turned clockwise by `angle`, one path per section, true arcs as SVG arcs.
pub(super) fn outline_paths(outline: &Outline, view: &View, angle: f64) -> Group {
    let rot = rotation_cw(angle);
    let map = |p: Point2| view.map(rot * p);
    let contour = &outline.contour;
    let mut g = Group::new();
    for part in Section::ALL {
        let vertices: Vec<usize> = contour.indices_of(part).collect();
        let mut d = String::new();
        for (k, &i) in vertices.iter().enumerate() {
            let (x, y) = map(contour.points[i]);
            if k == 0 {
                d.push_str(&format!("M{} {}", coord(x), coord(y)));
                continue;
            }
            match contour.segment(vertices[k - 1]) {
                Segment::Line { .. } => d.push_str(&format!(" L{} {}", coord(x), coord(y))),
                Segment::Arc(arc) => {
                    // Counter-clockwise in the model is counter-clockwise on the sheet too (y
                    // is flipped), which is SVG's negative sweep direction: sweep-flag 0.
                    let large = u8::from(arc.sweep.abs() > std::f64::consts::PI);
                    let sweep = u8::from(!arc.ccw());
                    let r = coord(arc.radius * view.scale);
                    let (x, y) = (coord(x), coord(y));
                    d.push_str(&format!(" A{r} {r} 0 {large} {sweep} {x} {y}"));
                }
            }
        }
        g.append(path(d, part_class(part)));
    }
    g
}

/// The panels' small profile view: outlines (model frame, each a closed polygon in its class)
/// over each other at one scale in `frame`, boxed, with the centre lines through O, the pins
/// (label, point) and O.
pub(super) fn outlines_view(
    frame: Rect,
    outlines: &[(&[Point2], &'static str)],
    pins: &[(String, Point2)],
) -> Group {
    let mut g = Group::new().set("class", "mini");
    let all = (outlines.iter().flat_map(|o| o.0.iter().copied()))
        .chain(pins.iter().map(|p| p.1))
        .chain([Point2::origin()]);
    let (min, max) = pad(bounds(all), 3.0);
    let view = View::fit(min, max, frame, &[]);
    g.append(rect(frame, "box"));
    let o = view.map(Point2::origin());
    g.append(line((frame.x, o.1), (frame.right(), o.1), "centre"));
    g.append(line((o.0, frame.y), (o.0, frame.bottom()), "centre"));
    for &(outline, class) in outlines {
        if !outline.is_empty() {
            let closed = outline.iter().chain(outline.first());
            g.append(path(polyline_d(closed.map(|&p| view.map(p))), class));
        }
    }
    for (name, p) in pins {
        let s = view.map(*p);
        g.append(dot(s, 0.5, "pin"));
        g.append(text(s.0 + 1.0, s.1 - 0.8, name.as_str()).set("class", "tiny"));
    }
    g.append(dot(o, 0.3, "point"));
    g
}

/// A label placed beside a point, away from O: anchored so that the text grows outwards.
pub(super) fn label_away(
    p: (f64, f64),
    from: (f64, f64),
    gap: f64,
    content: &str,
    class: &str,
) -> Text {
    let (dx, dy) = (p.0 - from.0, p.1 - from.1);
    let n = dx.hypot(dy).max(eps::SAME_POINT);
    let (ux, uy) = (dx / n, dy / n);
    let anchor = if ux > 0.35 {
        "start"
    } else if ux < -0.35 {
        "end"
    } else {
        "middle"
    };
    // Baseline shift so that labels below a point do not sit on it.
    let y = p.1 + gap * uy + if uy > 0.35 { 2.0 } else { 0.6 };
    text(p.0 + gap * ux, y, content)
        .set("class", class)
        .set("text-anchor", anchor)
}

/// Wraps `s` into lines of at most `width` characters, at spaces.
pub(super) fn wrap(s: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut current = String::new();
    for word in s.split_whitespace() {
        if !current.is_empty() && current.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut current));
        }
        if !current.is_empty() {
            current.push(' ');
        }
        current.push_str(word);
    }
    if !current.is_empty() {
        lines.push(current);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_and_scales() {
        assert_eq!(coord(-0.0004), "0.000");
        assert_eq!(coord(-1.5), "-1.500");
        assert_eq!(scale_label(2.0), "2:1");
        assert_eq!(scale_label(0.5), "1:2");
        assert_eq!(scale_label(2.5), "2.5:1");
    }
}
