//! The plates that stack into the part when it is cut from sheet stock, laid out side by side.
//!
//! Takes a `Part` and the design's name; gives `Plates`: hub (GT2), flange, core (groove
//! bottom) and flange, in stack order, left to right with a gap, each with its bore and the
//! bolt holes of `bolts::pattern` (on every plate, or on the flanges and core only when the
//! hub is too small for them). Cut contours get the kerf compensation (outside contours
//! outward by kerf/2, holes inward by kerf/2). Engravings: a centre cross (four ticks on the x and y axes just outside the bore —
//! the centre itself is cut away), index marks with the letters C and B on the profile plates
//! (radial ticks inside the edge on +x and +y, to line the plates up when stacking), and the
//! plate's name and thickness inside the plate, clear of every cut and mark: the first of the
//! design's name + plate name + thickness, plate name + thickness, plate name that fits at one
//! of the heights `LABEL_HEIGHTS`, as near as it fits below the centre cross. A plate too small
//! for any of them (a small GT2 hub) carries no name; nothing is engraved on the scrap.

use super::bolts::{self, BoltPattern};
use super::{LayerKind, Part, PartError};
use crate::geom::eps;
use crate::geom::offset;
use crate::geom::{Contour, Point2, Trace, Vec2};
use crate::geom::{bounds, clearance, contains};
use crate::model::Curves;

/// Gap between neighbouring plates on the sheet (mm).
pub const GAP: f64 = 5.0;
/// Heights the plate names are tried at, largest first (mm).
const LABEL_HEIGHTS: [f64; 3] = [2.5, 1.8, 1.2];
/// Step of the grid of places a name is tried at (mm).
const LABEL_STEP: f64 = 0.25;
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
    bolts::clear_of_anchor(part, pattern.as_ref())?;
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
        let labels = [
            format!("{name} {name_of} t{thickness:.2}"),
            format!("{name_of} t{thickness:.2}"),
            name_of.clone(),
        ];
        let mut holes: Vec<Cut> = pattern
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
        holes.extend(
            (part.anchor_hole.as_ref())
                .filter(|h| h.through_hub || layer.kind != LayerKind::Hub)
                .map(|h| Cut::Circle {
                    center: h.center,
                    radius: h.radius() - half_kerf,
                }),
        );
        let plate = layout(part, layer.kind, &outside, &bore_cut, &holes, &labels, tol);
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
    labels: &[String],
    tol: f64,
) -> Layout {
    let poly = outside.flatten(tol).points;
    let bounds = bounds(&poly).unwrap_or((Point2::origin(), Point2::origin()));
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
        for (letter, a) in part.index_marks {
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
    let room = Room {
        poly: &poly,
        bore_radius,
        holes: &circles,
        marks: &engrave,
    };
    let name = labels.iter().find_map(|label| {
        LABEL_HEIGHTS.iter().find_map(|&height| {
            let width = CHAR_WIDTH * height * label.chars().count() as f64;
            let at = room.spot(width, height, -(bore_radius + 2.0 + CLEAR + 0.5 * height))?;
            Some(Engrave::Text {
                at,
                height,
                text: label.clone(),
            })
        })
    });
    engrave.extend(name);
    Layout { engrave, bounds }
}

/// A text box: centre, width and height (mm).
fn text_corners(at: Point2, width: f64, height: f64) -> (Point2, Point2) {
    let (w, h) = (0.5 * width, 0.5 * height);
    (
        Point2::new(at.x - w, at.y - h),
        Point2::new(at.x + w, at.y + h),
    )
}

/// What a plate's name must keep `CLEAR` of: the outside contour (flattened), the bore, the
/// bolt holes and the marks already engraved.
struct Room<'a> {
    poly: &'a [Point2],
    bore_radius: f64,
    holes: &'a [(Point2, f64)],
    marks: &'a [Engrave],
}

impl Room<'_> {
    /// The nearest centre to (0, `y`) on a grid of `LABEL_STEP` where a box of `width` ×
    /// `height` fits; `None` when it fits nowhere.
    fn spot(&self, width: f64, height: f64, y: f64) -> Option<Point2> {
        let (lo, hi) = bounds(self.poly)?;
        let steps =
            |a: f64, b: f64| (a / LABEL_STEP).ceil() as i64..=(b / LABEL_STEP).floor() as i64;
        let mut grid: Vec<Point2> = steps(lo.y, hi.y)
            .flat_map(|j| {
                steps(lo.x, hi.x)
                    .map(move |i| Point2::new(i as f64 * LABEL_STEP, j as f64 * LABEL_STEP))
            })
            .collect();
        let preferred = Point2::new(0.0, y);
        // Each distance once, not twice per comparison; stable, so ties keep the grid's order.
        // Distances are ≥ 0, whose bit patterns sort as the numbers do.
        grid.sort_by_cached_key(|p| (p - preferred).norm().to_bits());
        grid.into_iter()
            .find(|&at| self.fits(text_corners(at, width, height)))
    }

    /// Whether the box `lo..hi`, grown by `CLEAR`, lies inside the outline and meets nothing.
    fn fits(&self, (lo, hi): (Point2, Point2)) -> bool {
        let (lo, hi) = (
            Point2::new(lo.x - CLEAR, lo.y - CLEAR),
            Point2::new(hi.x + CLEAR, hi.y + CLEAR),
        );
        let nearest_o = Point2::new(0.0f64.clamp(lo.x, hi.x), 0.0f64.clamp(lo.y, hi.y));
        let corners = [lo, Point2::new(hi.x, lo.y), hi, Point2::new(lo.x, hi.y)];
        nearest_o.coords.norm() > self.bore_radius
            && !box_meets_holes(lo, hi, self.holes)
            && corners.iter().all(|&c| contains(self.poly, c))
            && (0..self.poly.len()).all(|i| {
                let j = (i + 1) % self.poly.len();
                !segment_meets_box(self.poly[i], self.poly[j], lo, hi)
            })
            && self.marks.iter().all(|m| match m {
                Engrave::Line { start, end } => !segment_meets_box(*start, *end, lo, hi),
                Engrave::Text { at, height, text } => {
                    let w = CHAR_WIDTH * height * text.chars().count() as f64;
                    let (a, b) = text_corners(*at, w, *height);
                    a.x > hi.x || b.x < lo.x || a.y > hi.y || b.y < lo.y
                }
            })
    }
}

/// Whether the segment a–b meets the box `lo..hi` (Liang–Barsky clipping).
fn segment_meets_box(a: Point2, b: Point2, lo: Point2, hi: Point2) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d.x, a.x - lo.x),
        (d.x, hi.x - a.x),
        (-d.y, a.y - lo.y),
        (d.y, hi.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
            continue;
        }
        let t = q / p;
        if p < 0.0 {
            t0 = t0.max(t);
        } else {
            t1 = t1.min(t);
        }
        if t0 > t1 {
            return false;
        }
    }
    true
}

/// Distance from O to the polygon along direction `u` (the farthest crossing); 0 when the ray
/// crosses none of its edges.
pub fn ray_radius(poly: &[Point2], u: Vec2) -> f64 {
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
