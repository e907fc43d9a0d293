//! A chart's key: rows of a swatch (a line, a band or a dot in its series' paint) and a label,
//! down a column or along a line, optionally on a box.
//!
//! Takes the rows; gives one group. The geometry is the caller's (`Legend`), in page units
//! from the first row's origin: the swatch's left end on the row's baseline.

use super::{Look, Paint, Rect};
use ::svg::Node;
use ::svg::node::element::{Circle, Group, Line, Rectangle};

/// What a row of the key shows of its series.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Swatch {
    /// A short line in the series' paint.
    Line(Paint),
    /// A filled rectangle (a band).
    Band(Paint),
    /// A dot.
    Dot(Paint),
}

/// The box behind a key: its paint and width, and how far it reaches left of the rows'
/// origin, above the first row's baseline and below the last one's.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct KeyBox {
    pub(crate) paint: Paint,
    pub(crate) width: f64,
    pub(crate) left: f64,
    pub(crate) above: f64,
    pub(crate) below: f64,
}

/// Where a key sits and how its rows are laid out.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Legend {
    /// The first row's origin.
    pub(crate) at: (f64, f64),
    /// From one row's origin to the next: (0, pitch) for a column, (pitch, 0) for a line.
    pub(crate) pitch: (f64, f64),
    /// The swatch's width, its middle's height above the baseline, and the height of a band
    /// swatch (a dot's diameter).
    pub(crate) swatch: f64,
    pub(crate) mid: f64,
    pub(crate) size: f64,
    /// The label's start right of the row's origin.
    pub(crate) gap: f64,
    pub(crate) text: Paint,
    pub(crate) key_box: Option<KeyBox>,
}

impl Legend {
    /// The key of `rows` in `look`'s coordinates.
    pub(crate) fn draw(&self, look: &Look, rows: &[(Swatch, String)]) -> Group {
        let c = |v: f64| look.coord(v);
        let mut g = Group::new();
        let (x0, y0) = self.at;
        if let Some(b) = &self.key_box {
            let last = rows.len().saturating_sub(1) as f64;
            let r = Rect {
                x: x0 - b.left,
                y: y0 - b.above,
                w: b.width,
                h: b.above + self.pitch.1 * last + b.below,
            };
            g.append(
                b.paint.on(Rectangle::new()
                    .set("x", c(r.x))
                    .set("y", c(r.y))
                    .set("width", c(r.w))
                    .set("height", c(r.h))),
            );
        }
        for (k, (swatch, label)) in rows.iter().enumerate() {
            let (x, y) = (x0 + self.pitch.0 * k as f64, y0 + self.pitch.1 * k as f64);
            let mid = y - self.mid;
            match swatch {
                Swatch::Line(paint) => g.append(
                    paint.on(Line::new()
                        .set("x1", c(x))
                        .set("y1", c(mid))
                        .set("x2", c(x + self.swatch))
                        .set("y2", c(mid))),
                ),
                Swatch::Band(paint) => g.append(
                    paint.on(Rectangle::new()
                        .set("x", c(x))
                        .set("y", c(mid - self.size / 2.0))
                        .set("width", c(self.swatch))
                        .set("height", c(self.size))),
                ),
                Swatch::Dot(paint) => g.append(
                    paint.on(Circle::new()
                        .set("cx", c(x + self.swatch / 2.0))
                        .set("cy", c(mid))
                        .set("r", c(self.size / 2.0))),
                ),
            }
            g.append(self.text.on(look.text(x + self.gap, y, label)));
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::super::PAGE;
    use super::*;

    #[test]
    fn rows_down_a_column_on_a_box() {
        let legend = Legend {
            at: (10.0, 20.0),
            pitch: (0.0, 3.0),
            swatch: 7.0,
            mid: 1.0,
            size: 2.0,
            gap: 9.0,
            text: Paint::class("t"),
            key_box: Some(KeyBox {
                paint: Paint::class("key"),
                width: 50.0,
                left: 1.5,
                above: 3.0,
                below: 1.0,
            }),
        };
        let rows = [
            (Swatch::Line(Paint::class("a")), "a".to_string()),
            (Swatch::Band(Paint::class("b")), "b".to_string()),
        ];
        let svg = legend.draw(&PAGE, &rows).to_string();
        // The box from 3 above the first baseline (17) to 1 below the second (24): 7 high.
        assert!(
            svg.contains(r#"class="key" height="7" width="50" x="8.5" y="17""#),
            "{svg}"
        );
        // The band's swatch, 2 high, is centred 1 above the second baseline (23): 21 … 23.
        assert!(
            svg.contains(r#"class="b" height="2" width="7" x="10" y="21""#),
            "{svg}"
        );
        assert!(
            svg.contains(r#"class="a" x1="10" x2="17" y1="19" y2="19""#),
            "{svg}"
        );
        assert_eq!(svg.matches("<text").count(), 2);
    }
}
