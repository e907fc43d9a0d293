//! The plates that stack into the part when it is cut from sheet stock, laid out side by side.
//!
//! Takes a `Part` and the design's name; gives `Plates`: hub (GT2), flange, core (groove
//! bottom) and flange, in stack order, left to right with a gap, each with its bore and the
//! bolt holes of `bolts::pattern` (on every plate, or on the flanges and core only when the
//! hub is too small for them). Cut contours get the kerf compensation (outside contours
//! outward by kerf/2, holes inward by kerf/2). Engravings: a centre cross (four ticks on the x and y axes just outside the bore —
//! the centre itself is cut away), index marks with the letters C and B on the profile plates
//! (radial ticks inside the edge on +x and +y, to line the plates up when stacking), and the
//! plate's name and thickness, inside the plate where it fits clear of the bolt holes, else below
//! it on the sheet.

use super::bolts::{self, BoltPattern};
use super::{LayerKind, Part, PartError};
use crate::geom::eps;
use crate::geom::offset;
use crate::geom::{Contour, Point2, Trace, Vec2};
use crate::geom::{bounds, clearance, is_ccw};
use crate::model::Curves;

/// Gap between neighbouring plates on the sheet (mm).
pub const GAP: f64 = 5.0;
/// Height of the plate names (mm).
const LABEL_HEIGHT: f64 = 2.5;
/// Height of the index letters (mm).
const LETTER_HEIGHT: f64 = 1.5;
/// Width of a character relative to its height, used to keep text clear of the cuts (an
/// upper bound for the usual CAD fonts).
pub(crate) const CHAR_WIDTH: f64 = 0.8;
/// Clearance between engravings and cut lines (mm).
const CLEAR: f64 = 0.6;

/// A closed cut.
#[derive(Clone, Debug, PartialEq)]
pub enum Cut {
    /// A contour of lines and arcs (written as one closed LWPOLYLINE); its `Sampled` segments
    /// are the chords an exporter may replace by fitted arcs.
    Contour(Contour<Trace>),
    /// A round hole (written as a CIRCLE).
    Circle {
        /// Centre.
        center: Point2,
        /// Radius (mm).
        radius: f64,
    },
}

/// An engraving.
#[derive(Clone, Debug, PartialEq)]
pub enum Engrave {
    /// A straight engraved line.
    Line {
        /// Start point.
        start: Point2,
        /// End point.
        end: Point2,
    },
    /// Text centred (horizontally and vertically) on `at`.
    Text {
        /// Centre of the text.
        at: Point2,
        /// Letter height (mm).
        height: f64,
        /// The text.
        text: String,
    },
}

/// One plate, in sheet coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Plate {
    /// "hub", "flange 1", "core", "flange 2".
    pub name: String,
    /// Which layer of the stack the plate is.
    pub kind: LayerKind,
    /// Sheet thickness to cut it from (mm).
    pub thickness: f64,
    /// Where the part's axis O lies on the sheet.
    pub center: Point2,
    /// The outside contour first, then the bore, then the bolt holes.
    pub cut: Vec<Cut>,
    /// What is engraved on it (labels, marks).
    pub engrave: Vec<Engrave>,
}

/// All plates of one part.
#[derive(Clone, Debug, PartialEq)]
pub struct Plates {
    /// The design name, for the labels.
    pub name: String,
    /// The plates, bottom to top.
    pub plates: Vec<Plate>,
    /// The bolt holes' pattern about O, when there is one.
    pub bolts: Option<BoltPattern>,
    /// The tolerance (mm) within which the exporters replace the contours' `Sampled` chords by
    /// fitted arcs: the chord tolerance for `part.export.curves: arcs`; `None` (`polylines`):
    /// they write the chords.
    pub arc_fit: Option<f64>,
}

/// The plates of `part`, named after the design `name`.
pub fn plates(part: &Part, name: &str) -> Result<Plates, PartError> {
    let tol = part.params.chord_tolerance;
    let half_kerf = 0.5 * part.params.kerf;
    let bore_cut = if part.bore.is_round() {
        Cut::Circle {
            center: Point2::origin(),
            radius: part.bore.radius - half_kerf,
        }
    } else {
        Cut::Contour(offset(
            &part.bore.contour().tagged(Trace::Exact),
            -half_kerf,
            tol,
        )?)
    };
    let pattern = bolts::pattern(part, part.params.bolts)?;
    super::pair::check_bolts(part, pattern.as_ref())?;
    let mut plates = Vec::with_capacity(4);
    let mut cursor = 0.0;
    let mut flange_count = 0;
    for layer in part.layers() {
        let name_of = match layer.kind {
            LayerKind::Hub => "hub".to_string(),
            LayerKind::Core if part.partner.is_some() => "core 1".to_string(),
            LayerKind::Core => "core".to_string(),
            LayerKind::Separator => "separator".to_string(),
            LayerKind::PartnerCore => "core 2".to_string(),
            LayerKind::Flange | LayerKind::PartnerFlange => {
                flange_count += 1;
                format!("flange {flange_count}")
            }
        };
        let outside = offset(part.contour(layer.kind), half_kerf, tol)?;
        let thickness = layer.top - layer.bottom;
        let label = format!("{name} {name_of} t{thickness:.2}");
        let holes: Vec<Cut> = pattern
            .as_ref()
            .filter(|p| p.through_hub || layer.kind != LayerKind::Hub)
            .map(|p| {
                p.centers
                    .iter()
                    .map(|&center| Cut::Circle {
                        center,
                        radius: 0.5 * p.diameter - half_kerf,
                    })
                    .collect()
            })
            .unwrap_or_default();
        let plate = layout(part, layer.kind, &outside, &bore_cut, &holes, &label, tol);
        let (lo, hi) = plate.bounds;
        let shift = Vec2::new(cursor - lo.x, 0.0);
        cursor += hi.x - lo.x + GAP;
        plates.push(Plate {
            name: name_of,
            kind: layer.kind,
            thickness,
            center: Point2::origin() + shift,
            cut: [Cut::Contour(outside.clone()), bore_cut.clone()]
                .iter()
                .chain(&holes)
                .map(|c| translate_cut(c, shift))
                .collect(),
            engrave: plate
                .engrave
                .iter()
                .map(|e| translate_engrave(e, shift))
                .collect(),
        });
    }
    Ok(Plates {
        name: name.to_string(),
        plates,
        bolts: pattern,
        arc_fit: match part.params.curves {
            Curves::Arcs => Some(tol),
            Curves::Polylines => None,
        },
    })
}

/// Engravings of one plate about O and the bounds of everything on it.
struct Layout {
    engrave: Vec<Engrave>,
    bounds: (Point2, Point2),
}

fn layout(
    part: &Part,
    kind: LayerKind,
    outside: &Contour<Trace>,
    bore: &Cut,
    holes: &[Cut],
    label: &str,
    tol: f64,
) -> Layout {
    let poly = outside.flatten(tol).points;
    let (mut lo, mut hi) = bounds(&poly).unwrap_or((Point2::origin(), Point2::origin()));
    let bore_radius = match bore {
        Cut::Circle { radius, .. } => *radius,
        Cut::Contour(_) => part.bore.radius,
    };
    let circles = circles_of(holes);
    let nearest_hole = circles
        .iter()
        .map(|(c, r)| c.coords.norm() - r)
        .fold(f64::INFINITY, f64::min);
    let room = clearance(&poly).min(nearest_hole);
    let mut engrave = Vec::new();
    // Centre cross: ticks from just outside the bore, as long as the material allows.
    let (t0, t1) = (bore_radius + CLEAR, (bore_radius + 2.0).min(room - CLEAR));
    if t1 > t0 {
        for k in 0..4 {
            let a = k as f64 * std::f64::consts::FRAC_PI_2;
            let u = Vec2::new(a.cos(), a.sin());
            engrave.push(Engrave::Line {
                start: Point2::origin() + u * t0,
                end: Point2::origin() + u * t1,
            });
        }
    }
    if kind != LayerKind::Hub {
        for (letter, a) in [("C", 0.0), ("B", part.b_angle)] {
            let u = Vec2::new(f64::cos(a), f64::sin(a));
            let edge = ray_radius(&poly, u);
            engrave.push(Engrave::Line {
                start: Point2::origin() + u * (edge - CLEAR - 1.5),
                end: Point2::origin() + u * (edge - CLEAR),
            });
            engrave.push(Engrave::Text {
                at: Point2::origin() + u * (edge - CLEAR - 1.5 - CLEAR - LETTER_HEIGHT),
                height: LETTER_HEIGHT,
                text: letter.to_string(),
            });
        }
    }
    let width = CHAR_WIDTH * LABEL_HEIGHT * label.chars().count() as f64;
    let at = label_spot(&poly, bore_radius, width, &circles).unwrap_or_else(|| {
        let at = Point2::new(0.5 * (lo.x + hi.x), lo.y - CLEAR - LABEL_HEIGHT);
        lo = Point2::new(lo.x.min(at.x - 0.5 * width), at.y - 0.5 * LABEL_HEIGHT);
        hi = Point2::new(hi.x.max(at.x + 0.5 * width), hi.y);
        at
    });
    engrave.push(Engrave::Text {
        at,
        height: LABEL_HEIGHT,
        text: label.to_string(),
    });
    Layout {
        engrave,
        bounds: (lo, hi),
    }
}

/// Distance from O to the polygon along direction `u` (the farthest crossing).
fn ray_radius(poly: &[Point2], u: Vec2) -> f64 {
    let n = poly.len();
    let mut best: f64 = 0.0;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let ab = b - a;
        let den = crate::geom::cross(u, ab);
        if den.abs() < eps::DIVISOR {
            continue;
        }
        let s = crate::geom::cross(a.coords, ab) / den;
        let t = crate::geom::cross(a.coords, u) / den;
        if s > 0.0 && (0.0..=1.0).contains(&t) {
            best = best.max(s);
        }
    }
    best
}

/// x range of the polygon along the horizontal line at `y` (min and max crossing).
fn span_at(poly: &[Point2], y: f64) -> Option<(f64, f64)> {
    let n = poly.len();
    let xs: Vec<f64> = (0..n)
        .filter_map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            ((a.y > y) != (b.y > y)).then(|| a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y))
        })
        .collect();
    let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (xs.len() == 2 && lo < hi).then_some((lo, hi))
}

/// Centres and radii of the round holes among `cuts`.
fn circles_of(cuts: &[Cut]) -> Vec<(Point2, f64)> {
    cuts.iter()
        .filter_map(|c| match c {
            Cut::Circle { center, radius } => Some((*center, *radius)),
            Cut::Contour(_) => None,
        })
        .collect()
}

/// True when the box `lo..hi` comes within `CLEAR` of one of the `holes`.
fn box_meets_holes(lo: Point2, hi: Point2, holes: &[(Point2, f64)]) -> bool {
    holes.iter().any(|(c, r)| {
        let nearest = Point2::new(c.x.clamp(lo.x, hi.x), c.y.clamp(lo.y, hi.y));
        (nearest - c).norm() < r + CLEAR
    })
}

/// A centre for a label of `width` inside the (convex) plate below the bore, clear of the cuts,
/// the bolt `holes` and the index marks; `None` when it does not fit.
fn label_spot(
    poly: &[Point2],
    bore_radius: f64,
    width: f64,
    holes: &[(Point2, f64)],
) -> Option<Point2> {
    if !is_ccw(poly) {
        return None;
    }
    let (lo, _) = bounds(poly)?;
    let half = 0.5 * LABEL_HEIGHT + CLEAR;
    let mut y = -(bore_radius + 2.0 + CLEAR + half);
    while y - half > lo.y {
        let a = span_at(poly, y - half);
        let b = span_at(poly, y + half);
        if let (Some((a0, a1)), Some((b0, b1))) = (a, b) {
            let (x0, x1) = (a0.max(b0) + CLEAR, a1.min(b1) - CLEAR);
            if x1 - x0 >= width {
                let x = (0.0f64).clamp(x0 + 0.5 * width, x1 - 0.5 * width);
                let h = 0.5 * LABEL_HEIGHT;
                let (lo, hi) = (
                    Point2::new(x - 0.5 * width, y - h),
                    Point2::new(x + 0.5 * width, y + h),
                );
                if !box_meets_holes(lo, hi, holes) {
                    return Some(Point2::new(x, y));
                }
            }
        }
        y -= 0.5 * LABEL_HEIGHT;
    }
    None
}

fn translate_cut(c: &Cut, by: Vec2) -> Cut {
    match c {
        Cut::Contour(contour) => Cut::Contour(contour.translated(by)),
        Cut::Circle { center, radius } => Cut::Circle {
            center: center + by,
            radius: *radius,
        },
    }
}

fn translate_engrave(e: &Engrave, by: Vec2) -> Engrave {
    match e {
        Engrave::Line { start, end } => Engrave::Line {
            start: start + by,
            end: end + by,
        },
        Engrave::Text { at, height, text } => Engrave::Text {
            at: at + by,
            height: *height,
            text: text.clone(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::model::PartParams;

    #[test]
    fn four_plates_side_by_side_with_kerf() {
        let params = PartParams {
            kerf: 0.2,
            ..PartParams::default()
        };
        let part = crate::part::tests::paper_part(90, &params);
        let sheet = plates(&part, "optimal").expect("plates");
        let names: Vec<&str> = sheet.plates.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["hub", "flange 1", "core", "flange 2"]);
        let mut right_edge = f64::NEG_INFINITY;
        for p in &sheet.plates {
            let Cut::Contour(outside) = &p.cut[0] else {
                panic!("outside is a contour")
            };
            let (lo, hi) = bounds(&outside.flatten(0.005).points).expect("bounds");
            assert!(
                lo.x >= right_edge + GAP - eps::TOUCH,
                "{} overlaps its neighbour",
                p.name
            );
            right_edge = hi.x;
            // Kerf: outside grows by 0.1 mm all round.
            let exact = part.contour(p.kind).translated(p.center.coords);
            let grown = offset(&exact, 0.1, 0.005).expect("offset");
            assert_near!(outside.area(), grown.area(), 1e-9);
            assert!(outside.area() > exact.area());
        }
        let Cut::Contour(bore) = &sheet.plates[0].cut[1] else {
            panic!("D-flat bore is a contour")
        };
        assert!(bore.area() < part.bore.contour().area());
    }
}
