//! `<name>-cut.svg`: the plates as a 1:1 laser cut file (LightBurn, Inkscape, Glowforge).
//!
//! Takes `part::Plates` (the same plates, kerf and holes as the DXF) and a writer; gives an SVG
//! whose width and height are in mm with a matching viewBox, so one user unit is one mm and a
//! 10 mm circle measures 10 mm when imported. The sheet's y axis points up, the SVG's down:
//! y is mirrored about the sheet's bounds, and a `margin` of `MARGIN` mm surrounds them.
//!
//! One operation per colour, no fill anywhere: every cut contour is one closed path (`M … Z`)
//! in red `#FF0000` with true arcs as SVG arc commands (a round hole is two half-circle arcs)
//! and the profile's chords as fitted arcs or as chords (`export::arcs`; a `desc` element
//! states which, and the fit's measured deviation);
//! the engravings (centre crosses, index marks, names) are blue `#0000FF` paths and texts.
//! Strokes are `STROKE_WIDTH` (0.01 mm) wide: below the 0.001 in (0.0254 mm) that print-driver
//! lasers (Epilog, Universal) take as a vector cut; LightBurn ignores the width and assigns
//! layers by colour; Inkscape draws it as a thin line (its own hairline style is the
//! `-inkscape-stroke:hairline` property). Numbers have 6 decimals, −0 printed as 0.

use super::arcs;
use crate::geom::format::fixed;
use crate::geom::{Contour, Point2, Vec2};
use crate::part::{Cut, Engrave, Plates};
use std::io::{self, Write};
use svg::Document;
use svg::node::element::{Description, Group, Path, Text};

/// Colour of the cut layer.
pub const CUT_COLOUR: &str = "#FF0000";
/// Colour of the engrave layer.
pub const ENGRAVE_COLOUR: &str = "#0000FF";
/// Stroke width of every line (mm).
pub const STROKE_WIDTH: f64 = 0.01;
/// Free border around the plates (mm).
pub const MARGIN: f64 = 2.0;
/// Chord tolerance used only to find the sheet's bounds (mm); the paths keep their true arcs.
const BOUNDS_TOLERANCE: f64 = 0.001;

/// Sheet → SVG coordinates: x shifted, y mirrored.
struct SheetFrame {
    min_x: f64,
    max_y: f64,
}

impl SheetFrame {
    fn x(&self, x: f64) -> String {
        fixed(x - self.min_x + MARGIN, 6)
    }
    fn y(&self, y: f64) -> String {
        fixed(self.max_y - y + MARGIN, 6)
    }
    fn xy(&self, p: Point2) -> String {
        format!("{} {}", self.x(p.x), self.y(p.y))
    }
}

/// Writes `plates` as a laser cut SVG to `w`.
pub fn write(plates: &Plates, mut w: impl Write) -> io::Result<()> {
    w.write_all(render(plates).as_bytes())?;
    w.flush()
}

/// The cut file as an SVG document.
pub fn render(plates: &Plates) -> String {
    let (lo, hi) = sheet_bounds(plates);
    let frame = SheetFrame {
        min_x: lo.x,
        max_y: hi.y,
    };
    let (width, height) = (hi.x - lo.x + 2.0 * MARGIN, hi.y - lo.y + 2.0 * MARGIN);
    let mut cut = layer("CUT", CUT_COLOUR);
    let mut engrave = layer("ENGRAVE", ENGRAVE_COLOUR);
    for plate in &plates.plates {
        for c in &plate.cut {
            let d = cut_d(c, plates.arc_fit, &frame);
            cut = cut.add(stroked(Path::new().set("d", d), CUT_COLOUR));
        }
        for e in &plate.engrave {
            engrave = match e {
                Engrave::Line { start, end } => {
                    let d = format!("M{} L{}", frame.xy(*start), frame.xy(*end));
                    engrave.add(stroked(Path::new().set("d", d), ENGRAVE_COLOUR))
                }
                Engrave::Text { at, height, text } => {
                    engrave.add(label(&frame, *at, *height, text))
                }
            };
        }
    }
    let doc = Document::new()
        .set("width", format!("{}mm", fixed(width, 6)))
        .set("height", format!("{}mm", fixed(height, 6)))
        .set(
            "viewBox",
            format!("0 0 {} {}", fixed(width, 6), fixed(height, 6)),
        )
        .add(svg::node::element::Title::new(format!(
            "{}: laser cut plates, 1 unit = 1 mm; red CUT, blue ENGRAVE",
            plates.name
        )))
        .add(Description::new().add(svg::node::Text::new(arcs::note(plates))))
        .add(cut)
        .add(engrave);
    format!("{doc}\n")
}

fn layer(id: &str, colour: &str) -> Group {
    Group::new()
        .set("id", id)
        .set("stroke", colour)
        .set("stroke-width", fixed(STROKE_WIDTH, 3))
        .set("fill", "none")
}

/// The style on the element itself as well as on its layer: some laser tools read no
/// inherited style.
fn stroked<T: svg::Node>(mut node: T, colour: &str) -> T {
    node.assign("stroke", colour);
    node.assign("stroke-width", fixed(STROKE_WIDTH, 3));
    node.assign("fill", "none");
    node
}

fn label(frame: &SheetFrame, at: Point2, height: f64, text: &str) -> Text {
    stroked(Text::new(text), ENGRAVE_COLOUR)
        .set("x", frame.x(at.x))
        .set("y", frame.y(at.y))
        .set("font-family", "sans-serif")
        .set("font-size", fixed(height, 6))
        .set("text-anchor", "middle")
        .set("dominant-baseline", "central")
}

/// Path data of one closed cut.
fn cut_d(cut: &Cut, arc_fit: Option<f64>, frame: &SheetFrame) -> String {
    match cut {
        Cut::Contour(c) => contour_d(&arcs::written(c, arc_fit), frame),
        Cut::Circle { center, radius } => contour_d(&Contour::circle(*center, *radius), frame),
    }
}

/// `M` at the first vertex, one `L` or `A` per segment, `Z`. A bulge b spans 4·atan(b): the
/// radius is chord·(1 + b²) / (4|b|), the large-arc flag is |b| > 1, and with y mirrored a
/// counter-clockwise arc (b > 0) is drawn with sweep flag 0.
fn contour_d(c: &Contour, frame: &SheetFrame) -> String {
    let mut d = String::new();
    for (i, (&point, &b)) in c.points.iter().zip(&c.bulges).enumerate() {
        let next = c.points[c.next(i)];
        if i == 0 {
            d.push_str(&format!("M{}", frame.xy(point)));
        }
        if b == 0.0 {
            d.push_str(&format!(" L{}", frame.xy(next)));
        } else {
            let chord = (next - point).norm();
            let r = fixed(chord * (1.0 + b * b) / (4.0 * b.abs()), 6);
            let large = u8::from(b.abs() > 1.0);
            let sweep = u8::from(b < 0.0);
            d.push_str(&format!(" A{r} {r} 0 {large} {sweep} {}", frame.xy(next)));
        }
    }
    d.push_str(" Z");
    d
}

/// Lower-left and upper-right corners of everything on the sheet (texts by their
/// `plates::CHAR_WIDTH` box).
fn sheet_bounds(plates: &Plates) -> (Point2, Point2) {
    let mut points: Vec<Point2> = Vec::new();
    for plate in &plates.plates {
        for c in &plate.cut {
            match c {
                Cut::Contour(contour) => points.extend(contour.flatten(BOUNDS_TOLERANCE).points),
                Cut::Circle { center, radius } => {
                    let r = Vec2::new(*radius, *radius);
                    points.extend([center - r, center + r]);
                }
            }
        }
        for e in &plate.engrave {
            match e {
                Engrave::Line { start, end } => points.extend([*start, *end]),
                Engrave::Text { at, height, text } => {
                    let half_w = 0.5
                        * crate::part::plates::CHAR_WIDTH
                        * height
                        * text.chars().count() as f64;
                    let half_h = 0.5 * height;
                    points.push(Point2::new(at.x - half_w, at.y - half_h));
                    points.push(Point2::new(at.x + half_w, at.y + half_h));
                }
            }
        }
    }
    crate::geom::bounds(&points).unwrap_or((Point2::origin(), Point2::origin()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Trace;
    use crate::part::{LayerKind, Plate};

    fn sheet(cuts: Vec<Cut>) -> Plates {
        Plates {
            name: "t".into(),
            plates: vec![Plate {
                name: "p".into(),
                kind: LayerKind::Core,
                thickness: 1.0,
                center: Point2::origin(),
                cut: cuts,
                engrave: vec![],
            }],
            bolts: None,
            arc_fit: None,
        }
    }

    #[test]
    fn a_circle_is_one_closed_path_of_two_half_arcs_sized_in_mm() {
        let svg = render(&sheet(vec![Cut::Circle {
            center: Point2::new(10.0, 5.0),
            radius: 5.0,
        }]));
        // The sheet is the 10 mm circle plus the margin each side.
        let side = fixed(10.0 + 2.0 * MARGIN, 6);
        assert!(svg.contains(&format!("width=\"{side}mm\"")), "{svg}");
        assert!(
            svg.contains(&format!("viewBox=\"0 0 {side} {side}\"")),
            "{svg}"
        );
        // Starts at the rightmost point (x = 12 → 10 + margin; y = 5 → margin + 5).
        let d = "M12.000000 7.000000 A5.000000 5.000000 0 0 0 2.000000 7.000000 \
                 A5.000000 5.000000 0 0 0 12.000000 7.000000 Z";
        assert!(svg.contains(d), "{svg}");
    }

    #[test]
    fn a_clockwise_quarter_arc_gets_sweep_flag_one_and_lines_stay_lines() {
        // The quarter disc of radius 2 about O, once counter-clockwise (line, arc, line) and
        // once clockwise; a quarter turn has bulge tan(π/8).
        let b = (std::f64::consts::PI / 8.0).tan();
        let contour = |vertices: [(f64, f64, f64); 3]| {
            let mut c = Contour::default();
            for (x, y, bulge) in vertices {
                c.push(Point2::new(x, y), bulge, ());
            }
            c
        };
        let ccw = contour([(0.0, 0.0, 0.0), (2.0, 0.0, b), (0.0, 2.0, 0.0)]).tagged(Trace::Exact);
        let svg = render(&sheet(vec![Cut::Contour(ccw)]));
        assert!(svg.contains(" A2.000000 2.000000 0 0 0 "), "{svg}");
        let cw = contour([(0.0, 0.0, 0.0), (0.0, 2.0, -b), (2.0, 0.0, 0.0)]).tagged(Trace::Exact);
        let svg = render(&sheet(vec![Cut::Contour(cw)]));
        assert!(svg.contains(" A2.000000 2.000000 0 0 1 "), "{svg}");
        assert_eq!(svg.matches(" L").count(), 2);
    }
}
