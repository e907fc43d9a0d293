//! The one chart every plot of the SVG pictures is drawn with: the drawing's error plots, the
//! search's scatter plots and measured.svg's panels (robot.svg's shaft stacks use its axis for
//! their axial scale).
//!
//! Takes a frame on the page, two axes fitted to the data and the series; gives SVG elements.
//! A `Chart` maps data into its frame (`PlotAxis` says where a value falls, `None` for NaN and
//! ±∞, which are never drawn) and draws the grid with the tick labels, the zero line, the
//! frame, the axis titles, the series (lines with gaps where a value has no place, dots, bands)
//! and a legend. How the elements look is the caller's `Look`: the drawing styles them by the
//! classes of its sheet's stylesheet and writes coordinates with three decimals (mm), the
//! pixel pages set colours on the elements and round to 0.01 px.
//!
//! Layout: this file holds the page's pieces (`Rect`, `Paint`, `Look`, `page`); `axis` the
//! ranges and ticks; `frame` the `Chart` and what it draws; `legend` the key.

mod axis;
mod frame;
mod legend;

pub(crate) use axis::{PlotAxis, TickRule};
pub(crate) use frame::{Along, Chart, Dots, Series};
pub(crate) use legend::{KeyBox, Legend, Swatch};

use crate::geom::format::{fixed, short};
use ::svg::Document;
use ::svg::Node;
use ::svg::node::element::{Rectangle, Text};
use std::borrow::Cow;

/// A rectangle on the page (page units, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rect {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) w: f64,
    pub(crate) h: f64,
}

impl Rect {
    pub(crate) fn right(&self) -> f64 {
        self.x + self.w
    }

    pub(crate) fn bottom(&self) -> f64 {
        self.y + self.h
    }
}

/// Attributes (name, value) set on an element.
pub(crate) type Attrs = &'static [(&'static str, &'static str)];

/// How an element is painted: the attributes set on it (a class on the drawing, presentation
/// attributes on the pixel pages).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Paint(Cow<'static, [(&'static str, &'static str)]>);

impl Paint {
    pub(crate) const fn of(attributes: Attrs) -> Paint {
        Paint(Cow::Borrowed(attributes))
    }

    pub(crate) fn class(name: &'static str) -> Paint {
        Paint(Cow::Owned(vec![("class", name)]))
    }

    /// The same paint with one more attribute.
    pub(crate) fn and(self, name: &'static str, value: &'static str) -> Paint {
        let mut attributes = self.0.into_owned();
        attributes.push((name, value));
        Paint(Cow::Owned(attributes))
    }

    /// `node` with the paint's attributes set.
    pub(crate) fn on<T: Node>(&self, mut node: T) -> T {
        for &(name, value) in self.0.iter() {
            node.assign(name, value);
        }
        node
    }
}

/// How a chart's elements look on one kind of page.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Look {
    /// Decimals of every coordinate written; `trim` drops trailing zeros.
    pub(crate) decimals: usize,
    pub(crate) trim: bool,
    /// Tick labels with a true minus sign (U+2212) instead of the ASCII one.
    pub(crate) true_minus: bool,
    pub(crate) grid: Attrs,
    pub(crate) tick_label: Attrs,
    pub(crate) frame: Attrs,
    pub(crate) zero: Attrs,
    /// Tick labels: the x labels' baseline below the frame, the y labels' end left of it and
    /// their baseline below their tick.
    pub(crate) below: f64,
    pub(crate) left: f64,
    pub(crate) drop: f64,
}

impl Look {
    /// A coordinate or length as written.
    pub(crate) fn coord(&self, v: f64) -> String {
        if self.trim {
            short(v, self.decimals)
        } else {
            fixed(v, self.decimals)
        }
    }

    /// A text at (x, y).
    pub(crate) fn text(&self, x: f64, y: f64, content: &str) -> Text {
        Text::new(content)
            .set("x", self.coord(x))
            .set("y", self.coord(y))
    }

    /// A tick label as shown.
    fn label(&self, label: &str) -> String {
        if self.true_minus {
            label.replace('-', "\u{2212}")
        } else {
            label.to_string()
        }
    }
}

/// The pixel pages' look (search plots, measured.svg): grey grid, dark labels and frame, 0.01 px.
pub(crate) const PAGE: Look = Look {
    decimals: 2,
    trim: true,
    true_minus: false,
    grid: &[("stroke", "#ddd")],
    tick_label: &[("fill", "#333")],
    frame: &[("fill", "none"), ("stroke", "#333")],
    zero: &[("stroke", "#999")],
    below: 18.0,
    left: 6.0,
    drop: 4.0,
};

/// A white pixel page of `width` × `height` in a 12 px sans-serif.
pub(crate) fn page(width: f64, height: f64) -> Document {
    let (w, h) = (PAGE.coord(width), PAGE.coord(height));
    Document::new()
        .set("xmlns", "http://www.w3.org/2000/svg")
        .set("viewBox", format!("0 0 {w} {h}"))
        .set("width", w.clone())
        .set("height", h.clone())
        .set("font-family", "sans-serif")
        .set("font-size", 12)
        .add(
            Rectangle::new()
                .set("width", w)
                .set("height", h)
                .set("fill", "white"),
        )
}
