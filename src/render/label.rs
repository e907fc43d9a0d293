//! Labels on a sheet without overlaps: the box a text takes, and a placer that puts each label
//! at the first of its candidate positions where it meets nothing drawn or placed before.
//!
//! Takes texts (string, `TextStyle`, candidate positions with their text-anchor) and obstacles
//! (point markers as circles, drawn lines as segments, fixed texts as boxes), all in sheet mm
//! (y down); gives the position chosen for each label. Boxes are estimates, not measurements:
//! the width is the sum of per-character advances of DejaVu Sans (the sheet's first font) in
//! four classes (narrow 0.34 em: space, punctuation, i, j, l, f, t, r, I; wide 0.92 em: m, w, M,
//! W; other capitals 0.74 em; the rest 0.64 em), bold 10 % wider; the height is the font's
//! ascent, 0.78 em above the baseline, and its descent, 0.26 em below. Every class is at or
//! above the font's own advances for its letters, so a label kept clear here is clear on paper.
//!
//! Layout: `TextStyle` and the sheet's styles, `width` and `text_box`, `Quad` (a convex
//! quadrilateral and the separating-axis test), `around` (candidates about a point), then
//! `Placer`. Deterministic: candidates are tried in the order given, ties keep the first.

/// How a text is set: font size (mm) and weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TextStyle {
    /// Font size (mm on the sheet).
    pub(crate) size: f64,
    /// Bold.
    pub(crate) bold: bool,
}

/// The sheet's `h2` class: 3.5 mm bold.
pub(crate) const H2: TextStyle = TextStyle {
    size: 3.5,
    bold: true,
};
/// The sheet's plain text: 2.5 mm.
pub(crate) const PLAIN: TextStyle = TextStyle {
    size: 2.5,
    bold: false,
};
/// The sheet's `small` class: 2 mm.
pub(crate) const SMALL: TextStyle = TextStyle {
    size: 2.0,
    bold: false,
};
/// The sheet's `small` class with a bold colour class (`t-warning`, `t-error`).
pub(crate) const SMALL_BOLD: TextStyle = TextStyle {
    size: 2.0,
    bold: true,
};

/// Ascent and descent of the font (em).
const ASCENT: f64 = 0.78;
const DESCENT: f64 = 0.26;
/// Free space kept around a placed label (mm).
const PAD: f64 = 0.3;

/// Estimated advance of `c` (em), by the classes of the module doc.
fn advance(c: char) -> f64 {
    match c {
        ' ' | '.' | ',' | ':' | ';' | '\'' | '|' | '!' | '(' | ')' | '[' | ']' | 'i' | 'j'
        | 'l' | 'f' | 't' | 'r' | 'I' | '·' => 0.34,
        'm' | 'w' | 'M' | 'W' => 0.92,
        c if c.is_uppercase() => 0.74,
        _ => 0.64,
    }
}

/// Estimated width of `s` set in `style` (mm).
pub(crate) fn width(s: &str, style: TextStyle) -> f64 {
    let em: f64 = s.chars().map(advance).sum();
    em * style.size * if style.bold { 1.1 } else { 1.0 }
}

/// The text-anchor of an SVG text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Anchor {
    /// `start`: the text begins at x.
    Start,
    /// `middle`: centred on x.
    Middle,
    /// `end`: the text ends at x.
    End,
}

impl Anchor {
    /// The attribute's value.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Where a text may go: its baseline point and anchor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Spot {
    /// x of the anchor (mm).
    pub(crate) x: f64,
    /// y of the baseline (mm).
    pub(crate) y: f64,
    /// The text-anchor.
    pub(crate) anchor: Anchor,
}

/// The box of `s` in `style` set at `spot`, upright.
pub(crate) fn text_box(s: &str, style: TextStyle, spot: Spot) -> Quad {
    let w = width(s, style);
    let x0 = match spot.anchor {
        Anchor::Start => spot.x,
        Anchor::Middle => spot.x - 0.5 * w,
        Anchor::End => spot.x - w,
    };
    let (top, bottom) = (spot.y - ASCENT * style.size, spot.y + DESCENT * style.size);
    Quad::rect(x0, top, x0 + w, bottom)
}

/// A convex quadrilateral on the sheet, corners in order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Quad(pub(crate) [(f64, f64); 4]);

impl Quad {
    /// The axis-aligned box from (x0, y0) to (x1, y1).
    pub(crate) fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Quad {
        Quad([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
    }

    /// Turned by `degrees` (SVG's sense: clockwise on the sheet) about `c`.
    pub(crate) fn rotated(self, degrees: f64, c: (f64, f64)) -> Quad {
        let (s, k) = degrees.to_radians().sin_cos();
        Quad(self.0.map(|(x, y)| {
            (
                c.0 + k * (x - c.0) - s * (y - c.1),
                c.1 + s * (x - c.0) + k * (y - c.1),
            )
        }))
    }

    /// Grown by `d` on every side (about its centre, along its own axes).
    fn grown(self, d: f64) -> Quad {
        let [a, b, _, dd] = self.0;
        let unit = |p: (f64, f64), q: (f64, f64)| {
            let (x, y) = (q.0 - p.0, q.1 - p.1);
            let n = x.hypot(y).max(1e-12);
            (x / n * d, y / n * d)
        };
        let (u, v) = (unit(a, b), unit(a, dd));
        let [p0, p1, p2, p3] = self.0;
        Quad([
            (p0.0 - u.0 - v.0, p0.1 - u.1 - v.1),
            (p1.0 + u.0 - v.0, p1.1 + u.1 - v.1),
            (p2.0 + u.0 + v.0, p2.1 + u.1 + v.1),
            (p3.0 - u.0 + v.0, p3.1 - u.1 + v.1),
        ])
    }

    /// Whether the quad meets the convex polygon (or segment) `other`.
    pub(crate) fn meets(&self, other: &[(f64, f64)]) -> bool {
        !separated(&self.0, other)
    }

    /// Whether the quad comes within `r` of `c`.
    fn meets_circle(&self, c: (f64, f64), r: f64) -> bool {
        let inside = (0..4).all(|i| {
            let (a, b) = (self.0[i], self.0[(i + 1) % 4]);
            cross(a, b, c) >= 0.0
        }) || (0..4).all(|i| {
            let (a, b) = (self.0[i], self.0[(i + 1) % 4]);
            cross(a, b, c) <= 0.0
        });
        inside || (0..4).any(|i| segment_distance(c, self.0[i], self.0[(i + 1) % 4]) < r)
    }
}

fn cross(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

fn segment_distance(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = (dx * dx + dy * dy).max(1e-24);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0);
    (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
}

/// Separating-axis test of two convex polygons (a segment counts as one): true when some edge
/// normal of either separates them.
fn separated(p: &[(f64, f64)], q: &[(f64, f64)]) -> bool {
    let axes = |poly: &[(f64, f64)]| {
        (0..poly.len())
            .map(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                (b.1 - a.1, a.0 - b.0)
            })
            .collect::<Vec<_>>()
    };
    axes(p).into_iter().chain(axes(q)).any(|(nx, ny)| {
        let span = |poly: &[(f64, f64)]| {
            poly.iter()
                .map(|&(x, y)| nx * x + ny * y)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                })
        };
        let ((a0, a1), (b0, b1)) = (span(p), span(q));
        (nx != 0.0 || ny != 0.0) && (a1 <= b0 || b1 <= a0)
    })
}

/// Candidate spots for a text of `style` beside the point `p`, `gap` mm from it, first in the
/// direction `first` (sheet radians, y down) and then turning away from it both ways in steps
/// of 45°: the anchor follows the direction so that the text grows away from the point, and
/// the baseline is moved so that the box, not the baseline, keeps the gap above and below.
pub(crate) fn around(p: (f64, f64), first: f64, gap: f64, style: TextStyle) -> Vec<Spot> {
    let step = std::f64::consts::FRAC_PI_4;
    [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 4.0]
        .iter()
        .map(|k| {
            let (uy, ux) = (first + k * step).sin_cos();
            let anchor = if ux > 0.35 {
                Anchor::Start
            } else if ux < -0.35 {
                Anchor::End
            } else {
                Anchor::Middle
            };
            let shift = if uy > 0.35 {
                ASCENT * style.size
            } else if uy < -0.35 {
                -DESCENT * style.size
            } else {
                0.5 * (ASCENT - DESCENT) * style.size
            };
            Spot {
                x: p.0 + gap * ux,
                y: p.1 + gap * uy + shift,
                anchor,
            }
        })
        .collect()
}

/// Weight of meeting a text or a marker against meeting a drawn line: a label goes over a line
/// only where every spot meets one, and over a text or a marker only where every spot does.
const HARD: usize = 1000;

/// The labels placed so far and what else is on the sheet.
#[derive(Clone, Debug, Default)]
pub(crate) struct Placer {
    boxes: Vec<Quad>,
    circles: Vec<((f64, f64), f64)>,
    lines: Vec<[(f64, f64); 2]>,
    /// The area labels must stay in, (x0, y0, x1, y1); anywhere when `None`.
    frame: Option<(f64, f64, f64, f64)>,
}

impl Placer {
    /// An empty sheet.
    pub(crate) fn new() -> Placer {
        Placer::default()
    }

    /// An empty sheet whose labels must stay inside the box (x0, y0)–(x1, y1), as hard as a
    /// text.
    pub(crate) fn within(x0: f64, y0: f64, x1: f64, y1: f64) -> Placer {
        Placer {
            frame: Some((x0, y0, x1, y1)),
            ..Placer::default()
        }
    }

    /// A text or any other area nothing may cover.
    pub(crate) fn block(&mut self, q: Quad) {
        self.boxes.push(q);
    }

    /// A point marker of radius `r`.
    pub(crate) fn block_marker(&mut self, c: (f64, f64), r: f64) {
        self.circles.push((c, r));
    }

    /// A drawn line, avoided where the candidates allow.
    pub(crate) fn block_line(&mut self, a: (f64, f64), b: (f64, f64)) {
        self.lines.push([a, b]);
    }

    /// Every edge of a polyline, avoided where the candidates allow.
    pub(crate) fn block_polyline(&mut self, points: &[(f64, f64)]) {
        for w in points.windows(2) {
            self.block_line(w[0], w[1]);
        }
    }

    /// What a label in `q` would meet: `HARD` per text or marker and for leaving the frame, 1
    /// per line.
    fn cost(&self, q: &Quad) -> usize {
        let grown = q.grown(PAD);
        let texts = self.boxes.iter().filter(|b| grown.meets(&b.0)).count();
        let markers = (self.circles.iter())
            .filter(|(c, r)| grown.meets_circle(*c, *r))
            .count();
        let lines = self.lines.iter().filter(|l| q.meets(&l[..])).count();
        let out = self.frame.is_some_and(|(x0, y0, x1, y1)| {
            (q.0.iter()).any(|&(x, y)| x < x0 || x > x1 || y < y0 || y > y1)
        });
        HARD * (texts + markers + usize::from(out)) + lines
    }

    /// Places `s` in `style` at the first of `spots` that meets nothing, else at the one that
    /// meets least (texts and markers before lines), and keeps its box. `spots` is not empty.
    pub(crate) fn place(&mut self, s: &str, style: TextStyle, spots: &[Spot]) -> Spot {
        self.place_turned(s, style, spots, 0.0)
    }

    /// `place` for a text turned by `degrees` about its anchor point (a dimension's label).
    pub(crate) fn place_turned(
        &mut self,
        s: &str,
        style: TextStyle,
        spots: &[Spot],
        degrees: f64,
    ) -> Spot {
        let quad = |spot: &Spot| text_box(s, style, *spot).rotated(degrees, (spot.x, spot.y));
        let mut best: Option<(usize, Spot)> = None;
        for spot in spots {
            let cost = self.cost(&quad(spot));
            if best.is_none_or(|(c, _)| cost < c) {
                best = Some((cost, *spot));
            }
            if cost == 0 {
                break;
            }
        }
        let (_, spot) = best.expect("invariant: a label has at least one spot");
        self.block(quad(&spot));
        spot
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_follow_the_anchor() {
        // "Arc" at 2 mm: A 0.74 + r 0.34 + c 0.64 = 1.72 em = 3.44 mm.
        let near = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() + (a.1 - b.1).abs() < 1e-12;
        let w = width("Arc", SMALL);
        assert!((w - 3.44).abs() < 1e-12, "{w}");
        let spot = |anchor| Spot {
            x: 10.0,
            y: 5.0,
            anchor,
        };
        // Ascent 0.78 · 2 = 1.56 mm above the baseline, descent 0.26 · 2 = 0.52 below.
        let [a, _, c, _] = text_box("Arc", SMALL, spot(Anchor::End)).0;
        assert!(near(a, (10.0 - 3.44, 5.0 - 1.56)), "{a:?}");
        assert!(near(c, (10.0, 5.0 + 0.52)), "{c:?}");
        let [m, ..] = text_box("Arc", SMALL, spot(Anchor::Middle)).0;
        assert!(near(m, (10.0 - 1.72, 5.0 - 1.56)), "{m:?}");
    }

    #[test]
    fn separating_axes() {
        let a = Quad::rect(0.0, 0.0, 2.0, 1.0);
        assert!(a.meets(&Quad::rect(1.0, 0.5, 3.0, 2.0).0));
        assert!(!a.meets(&Quad::rect(2.5, 0.0, 3.0, 1.0).0));
        // A diamond whose bounding box overlaps the box's corner but which does not.
        let diamond = [(3.0, 0.0), (4.0, 1.0), (3.0, 2.0), (2.0, 1.0)];
        assert!(!Quad::rect(0.0, 1.6, 2.3, 3.0).meets(&diamond));
        assert!(a.meets(&[(-1.0, 0.5), (3.0, 0.5)]));
        assert!(!a.meets(&[(-1.0, 1.5), (3.0, 1.5)]));
        // Turned by 90° about its corner, the box stands left of x = 0.
        let t = a.rotated(90.0, (0.0, 0.0));
        assert!(t.0.iter().all(|p| p.0 <= 1e-12));
    }

    #[test]
    fn the_placer_takes_the_first_free_spot() {
        let mut placer = Placer::new();
        placer.block_marker((0.0, 0.0), 1.0);
        let spots = around((0.0, 0.0), 0.0, 0.5, PLAIN);
        // 0.5 mm from the marker's centre every spot's box meets the marker of radius 1: the
        // first is kept.
        let first = placer.place("A", PLAIN, &spots);
        assert_eq!(first, spots[0]);
        // A second "A" 2 mm out: the first's box spans y −1.3 … 1.3 (baseline 0.65, ascent
        // 1.95, descent 0.65) and x 0.5 … 2.35. To the right (x 2 …) and at ±45° (the box's
        // near edge 1.41 mm off the axis, 1.11 with the 0.3 mm pad) it meets that box; straight
        // down (y 2.0 … 4.6, x ±0.925) it is clear of it and of the marker.
        let spots = around((0.0, 0.0), 0.0, 2.0, PLAIN);
        let second = placer.place("A", PLAIN, &spots);
        assert_eq!(second, spots[3]);
        assert_eq!(second.anchor, Anchor::Middle);
    }
}
