//! The `Chart`: a frame on the page and its two axes, and what is drawn in and around it — the
//! grid with the tick labels, the zero line and other lines across, the frame itself, the axis
//! titles, the series and the bands.
//!
//! Takes data in axis units; gives SVG elements, each in the chart's `Look`. A point with no
//! place on an axis (NaN, ±∞) is left out: a line breaks there, a dot or a band's column is not
//! drawn. The caller appends the elements in the order it wants them painted (the frame after
//! the grid, so that no grid line lightens it).

use super::{Look, Paint, PlotAxis, Rect};
use ::svg::Node;
use ::svg::node::element::{Circle, Group, Line, Path, Rectangle, Text};
use std::collections::BTreeSet;

/// A frame on the page with an x and a y axis across it (y up).
#[derive(Clone, Debug)]
pub(crate) struct Chart {
    pub(crate) frame: Rect,
    pub(crate) x: PlotAxis,
    pub(crate) y: PlotAxis,
    pub(crate) look: &'static Look,
}

/// Where an axis title sits along its side of the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Along {
    Middle,
    /// At the right end, ending there.
    End,
}

/// The dots of a series: their radius and paint; dots that land in the same `merge` × `merge`
/// cell of the page are drawn once (0: every dot).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Dots {
    pub(crate) radius: f64,
    pub(crate) paint: Paint,
    pub(crate) merge: f64,
}

/// Points in data units, drawn as a line through them in their order, as dots, or both.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Series<'a> {
    pub(crate) points: &'a [(f64, f64)],
    pub(crate) line: Option<Paint>,
    pub(crate) dots: Option<Dots>,
}

impl Chart {
    /// Where a data point is drawn; `None` when either coordinate has no place on its axis.
    pub(crate) fn map(&self, (x, y): (f64, f64)) -> Option<(f64, f64)> {
        let (fx, fy) = (self.x.fraction(x)?, self.y.fraction(y)?);
        let r = self.frame;
        Some((r.x + r.w * fx, r.y + r.h * (1.0 - fy)))
    }

    fn line(&self, a: (f64, f64), b: (f64, f64), paint: &Paint) -> Line {
        let c = |v| self.look.coord(v);
        paint.on(Line::new()
            .set("x1", c(a.0))
            .set("y1", c(a.1))
            .set("x2", c(b.0))
            .set("y2", c(b.1)))
    }

    /// A grid line and a label at every tick, x first, then y.
    pub(crate) fn grid(&self) -> Group {
        let (r, look) = (self.frame, self.look);
        let mut g = Group::new();
        for (f, label) in self.x.ticks() {
            let sx = r.x + r.w * f;
            g.append(self.line((sx, r.y), (sx, r.bottom()), &Paint::of(look.grid)));
            let t = look.text(sx, r.bottom() + look.below, &look.label(label));
            g.append(
                Paint::of(look.tick_label)
                    .on(t)
                    .set("text-anchor", "middle"),
            );
        }
        for (f, label) in self.y.ticks() {
            let sy = r.y + r.h * (1.0 - f);
            g.append(self.line((r.x, sy), (r.right(), sy), &Paint::of(look.grid)));
            let t = look.text(r.x - look.left, sy + look.drop, &look.label(label));
            g.append(Paint::of(look.tick_label).on(t).set("text-anchor", "end"));
        }
        g
    }

    /// The line y = 0 across the frame, when 0 is on the y axis.
    pub(crate) fn zero_line(&self) -> Option<Line> {
        self.across(0.0, &Paint::of(self.look.zero))
    }

    /// The line at `y` across the frame, when `y` is on the y axis.
    pub(crate) fn across(&self, y: f64, paint: &Paint) -> Option<Line> {
        if !self.y.contains(y) {
            return None;
        }
        let (_, sy) = self.map((self.x.range().0, y))?;
        Some(self.line((self.frame.x, sy), (self.frame.right(), sy), paint))
    }

    /// The frame.
    pub(crate) fn frame_rect(&self) -> Rectangle {
        let (r, c) = (self.frame, |v| self.look.coord(v));
        Paint::of(self.look.frame).on(Rectangle::new()
            .set("x", c(r.x))
            .set("y", c(r.y))
            .set("width", c(r.w))
            .set("height", c(r.h)))
    }

    /// The x axis' title, its baseline `below` the frame.
    pub(crate) fn x_title(&self, title: &str, below: f64, along: Along) -> Text {
        let r = self.frame;
        let (x, anchor) = match along {
            Along::Middle => (r.x + r.w / 2.0, "middle"),
            Along::End => (r.right(), "end"),
        };
        self.look
            .text(x, r.bottom() + below, title)
            .set("text-anchor", anchor)
    }

    /// The y axis' title, turned to read upwards, its baseline `left` of the frame.
    pub(crate) fn y_title(&self, title: &str, left: f64) -> Text {
        let (x, y) = (self.frame.x - left, self.frame.y + self.frame.h / 2.0);
        let turn = format!("rotate(-90 {} {})", self.look.coord(x), self.look.coord(y));
        (self.look.text(x, y, title))
            .set("text-anchor", "middle")
            .set("transform", turn)
    }

    /// Path data through page points, a new subpath after every `None`.
    pub(crate) fn path_d(&self, points: impl IntoIterator<Item = Option<(f64, f64)>>) -> String {
        let mut d = String::new();
        let mut open = false;
        for p in points {
            let Some((x, y)) = p else {
                open = false;
                continue;
            };
            if !d.is_empty() {
                d.push(' ');
            }
            d.push(if open { 'L' } else { 'M' });
            d.push_str(&self.look.coord(x));
            d.push(' ');
            d.push_str(&self.look.coord(y));
            open = true;
        }
        d
    }

    /// The series: its line (when it has a point to draw), then its dots in one group.
    pub(crate) fn series(&self, s: &Series) -> Group {
        let mut g = Group::new();
        let page = || s.points.iter().map(|&p| self.map(p));
        if let Some(paint) = &s.line {
            let d = self.path_d(page());
            if !d.is_empty() {
                g.append(paint.on(Path::new().set("d", d)));
            }
        }
        if let Some(dots) = &s.dots {
            let mut group = dots.paint.on(Group::new());
            let mut seen = BTreeSet::new();
            // Cells of the coordinates as written, so that equal text is one dot.
            let written = 10f64.powi(self.look.decimals as i32);
            for (x, y) in page().flatten() {
                let cell = |v: f64| ((v * written).round() / written / dots.merge).round() as i64;
                if dots.merge > 0.0 && !seen.insert((cell(x), cell(y))) {
                    continue;
                }
                group.append(
                    Circle::new()
                        .set("cx", self.look.coord(x))
                        .set("cy", self.look.coord(y))
                        .set("r", self.look.coord(dots.radius)),
                );
            }
            g.append(group);
        }
        g
    }

    /// `points` thinned for a line drawn at `column` page units of resolution: when there are
    /// more than four points per column across the frame, each column's run of consecutive
    /// points keeps its first, lowest, highest and last (M4 aggregation), so the drawn line
    /// covers the same columns from the same lowest to the same highest value at a few thousand
    /// points instead of a million. A point with no place is kept (it breaks the line). Fewer
    /// points come back unchanged.
    pub(crate) fn thinned(&self, points: &[(f64, f64)], column: f64) -> Vec<(f64, f64)> {
        let columns = (self.frame.w / column).ceil().max(1.0);
        if (points.len() as f64) <= 4.0 * columns {
            return points.to_vec();
        }
        let cell = |p: (f64, f64)| self.map(p).map(|(x, _)| (x / column).floor() as i64);
        let mut out = Vec::new();
        let mut start = 0;
        while start < points.len() {
            let key = cell(points[start]);
            let end = (start..points.len())
                .find(|&i| cell(points[i]) != key || key.is_none() && i > start)
                .unwrap_or(points.len());
            out.extend(extremes(&points[start..end]));
            start = end;
        }
        out
    }

    /// The band between `(x, low, high)` rows, closed; `None` when no row has a place.
    pub(crate) fn band(&self, rows: &[(f64, f64, f64)], paint: &Paint) -> Option<Path> {
        let placed: Vec<((f64, f64), (f64, f64))> = (rows.iter())
            .filter_map(|&(x, lo, hi)| Some((self.map((x, hi))?, self.map((x, lo))?)))
            .collect();
        if placed.is_empty() {
            return None;
        }
        let upper = placed.iter().map(|p| Some(p.0));
        let lower = placed.iter().rev().map(|p| Some(p.1));
        let d = self.path_d(upper.chain(lower)) + " Z";
        Some(paint.on(Path::new().set("d", d)))
    }
}

/// The first, lowest, highest and last of `run` (by y), each once, in their order.
fn extremes(run: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let by_y = |a: &&(usize, &(f64, f64)), b: &&(usize, &(f64, f64))| a.1.1.total_cmp(&b.1.1);
    let indexed: Vec<(usize, &(f64, f64))> = run.iter().enumerate().collect();
    let low = indexed.iter().min_by(by_y).map_or(0, |p| p.0);
    let high = indexed.iter().max_by(by_y).map_or(0, |p| p.0);
    let mut keep = vec![0, low, high, run.len().saturating_sub(1)];
    keep.sort_unstable();
    keep.dedup();
    keep.into_iter()
        .filter_map(|i| run.get(i).copied())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::{PAGE, TickRule};
    use super::*;

    const RULE: TickRule = TickRule::decade(6.0);

    fn chart(ys: &[f64]) -> Chart {
        Chart {
            frame: Rect {
                x: 100.0,
                y: 50.0,
                w: 600.0,
                h: 300.0,
            },
            x: PlotAxis::exact(0.0, 10.0, RULE),
            y: PlotAxis::padded(ys.iter().copied(), 0.04, RULE),
            look: &PAGE,
        }
    }

    /// Every number in the attributes `names` of `svg`.
    fn numbers(svg: &str, names: &[&str]) -> Vec<f64> {
        let mut out = Vec::new();
        for name in names {
            for part in svg.split(&format!(" {name}=\"")).skip(1) {
                let value = part.split('"').next().expect("closed");
                out.push(value.parse::<f64>().expect("a number"));
            }
        }
        out
    }

    #[test]
    fn ticks_and_labels_stay_in_and_beside_the_frame() {
        for ys in [
            vec![-1e308, 1e308],
            vec![0.0, 1e-300],
            vec![5.0, 5.0],
            vec![-0.08, 0.1135],
        ] {
            let c = chart(&ys);
            let grid = c.grid().to_string();
            // Six x ticks (0, 2, …, 10) and at least three y ticks.
            assert!(grid.matches("<line").count() >= 6 + 3, "{ys:?}: {grid}");
            assert!(grid.matches("<line").count() <= 2 * 12, "{ys:?}");
            for x in numbers(&grid, &["x1", "x2"]) {
                assert!((100.0..=700.0).contains(&x), "{ys:?}: x {x}");
            }
            for y in numbers(&grid, &["y1", "y2"]) {
                assert!((50.0..=350.0).contains(&y), "{ys:?}: y {y}");
            }
            assert!(!grid.contains("NaN") && !grid.contains("inf"), "{grid}");
        }
    }

    #[test]
    fn non_finite_points_are_skipped_and_break_the_line() {
        let c = Chart {
            y: PlotAxis::exact(0.0, 1.0, RULE),
            ..chart(&[])
        };
        let s = Series {
            points: &[
                (0.0, 0.0),
                (1.0, f64::NAN),
                (2.0, 1.0),
                (3.0, 0.5),
                (f64::INFINITY, 0.5),
                (4.0, f64::NEG_INFINITY),
            ],
            line: Some(Paint::class("l")),
            dots: Some(Dots {
                radius: 2.0,
                paint: Paint::class("d"),
                merge: 0.0,
            }),
        };
        let svg = c.series(&s).to_string();
        // Three points drawn, as a dot each; the line breaks after the first.
        assert_eq!(svg.matches("<circle").count(), 3, "{svg}");
        let d = svg.split("d=\"").nth(1).expect("a path").split('"').next();
        assert_eq!(d, Some("M100 350 M220 50 L280 200"));
        // No point with a place: no path, no dots.
        let none = Series {
            points: &[(f64::NAN, 0.0)],
            ..s
        };
        let svg = c.series(&none).to_string();
        assert!(!svg.contains("<path") && !svg.contains("<circle"), "{svg}");
    }

    #[test]
    fn dots_in_one_cell_are_drawn_once() {
        let c = chart(&[0.0, 1.0]);
        let s = Series {
            points: &[(0.0, 0.0), (0.0, 0.0), (5.0, 1.0), (5.0, 1.0 + 1e-9)],
            line: None,
            dots: Some(Dots {
                radius: 1.0,
                paint: Paint::class("d"),
                merge: 0.5,
            }),
        };
        assert_eq!(c.series(&s).to_string().matches("<circle").count(), 2);
    }

    #[test]
    fn the_zero_line_only_when_zero_is_on_the_axis() {
        assert!(chart(&[-1.0, 1.0]).zero_line().is_some());
        assert!(chart(&[1.0, 2.0]).zero_line().is_none());
        let band = chart(&[0.0, 1.0]).band(&[(f64::NAN, 0.0, 1.0)], &Paint::class("b"));
        assert!(band.is_none());
    }
    /// A million noisy points thin to at most four per column, keeping each column's extremes
    /// and the ends; a short series comes back as it was.
    #[test]
    fn a_long_line_keeps_each_columns_extremes() {
        let c = chart(&[-1.0, 1.0]);
        let n = 1_000_000;
        let points: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let x = i as f64 / n as f64;
                (x, ((i * 7919) % 1000) as f64 / 500.0 - 1.0)
            })
            .collect();
        let thin = c.thinned(&points, 0.5);
        let columns = (600.0f64 / 0.5) as usize;
        assert!(thin.len() <= 4 * (columns + 1), "{}", thin.len());
        assert_eq!(thin.first(), points.first());
        assert_eq!(thin.last(), points.last());
        // Every column's lowest and highest value survives.
        let column = |p: &(f64, f64)| (c.map(*p).unwrap().0 / 0.5).floor() as i64;
        let mut span = std::collections::BTreeMap::new();
        for p in &points {
            let e = span.entry(column(p)).or_insert((f64::MAX, f64::MIN));
            *e = (e.0.min(p.1), e.1.max(p.1));
        }
        let mut kept = std::collections::BTreeMap::new();
        for p in &thin {
            let e = kept.entry(column(p)).or_insert((f64::MAX, f64::MIN));
            *e = (e.0.min(p.1), e.1.max(p.1));
        }
        assert_eq!(span, kept);
        let short = &points[..4000];
        assert_eq!(c.thinned(short, 0.5), short.to_vec());
    }
}
