//! The one cable lay, for point pins and round guides alike (a point pin is a guide of radius
//! 0): fixed run → wrap on guide F → free tangent → clockwise wrap
//! on the pulley's hull → free tangent → wrap on guide E → fixed run (PHYSICS.md "Guides").
//!
//! Takes the hull (body frame) and the two guide circles and far-side directions already turned
//! into the body frame for one angle; gives the contacts, the free lines' directions, the wrap
//! angles and the cable length (up to a constant: the fixed runs' projections do not change as
//! the pulley turns, because their entry points on the guides are fixed in the fixed frame).
//! With point pins (ρ = 0) the length is the paper's: |F X_F| + hull chain + |X_E E|.
//!
//! The tangent points on the hull are walked on from the previous angle, as for point pins, so
//! a sweep costs O(angles + vertices).

use crate::geom::eps;
use crate::geom::hull::Hull;
use crate::geom::{Point2, cross, dist};
use crate::geom::{Vec2, angle_of, signed_angle};
use crate::model::guide::{Circle, Span, turn};
use crate::model::{Design, Pin};

/// A guide at one angle, body frame: its circle and its far-side direction (radians; unused for
/// a point pin).
#[derive(Clone, Copy, Debug)]
pub(crate) struct GuideAt {
    pub circle: Circle,
    pub travel: f64,
}

/// How the cable lies at one angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Laid {
    /// It wraps the pulley between hull vertices `f` and `e` (hull indices).
    Wrapped(Wrapped),
    /// The free line between the guides misses the pulley.
    Straight,
    /// The pin is inside the hull, or its guide's circle reaches a hull vertex: no tangent
    /// exists.
    Inside(Pin),
}

/// The cable wrapped on the pulley, body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Wrapped {
    /// Hull vertices where the cable meets and leaves the pulley.
    pub f: usize,
    pub e: usize,
    /// Unit directions of the free lines (F guide → pulley, pulley → E guide), body frame
    /// (their angles: `psi_f`, `psi_e`).
    pub dir_f: Vec2,
    pub dir_e: Vec2,
    /// Turns of the cable on guide F, on the pulley (clockwise) and on guide E (radians; a
    /// negative guide turn is a lift-off; 0 for a point pin).
    pub wrap_f: f64,
    pub wrap_pulley: f64,
    pub wrap_e: f64,
    /// Cable length up to the constant of the fixed runs (mm).
    pub length: f64,
}

/// Lays the cable from guide `f` over the hull grown by `grow` (mm, ≥ 0; see `Grown`) to
/// guide `e`, walking the hull tangent points on from `cursor` (hull indices of the F and E
/// contacts, updated).
pub(crate) fn lay(
    hull: &Hull,
    grow: Grown,
    f: &GuideAt,
    e: &GuideAt,
    cursor: &mut (usize, usize),
) -> Laid {
    let (wf, we) = (grow.walked(&f.circle), grow.walked(&e.circle));
    let Some((tf, span_f)) = walk(hull, cursor.0, |v| wf.leaving_to(v)) else {
        return Laid::Inside(Pin::F);
    };
    let Some((te, span_e)) = walk(hull, cursor.1, |v| we.arriving_from(v)) else {
        return Laid::Inside(Pin::E);
    };
    let (dir_f, free_f) = (span_f.dir, span_f.free);
    let (dir_e, free_e) = (span_e.dir, span_e.free);
    *cursor = (tf, te);
    // The clockwise turn from the F line to the E line, from the two directions at once (one
    // arctangent: the Monte Carlo lays a million of these).
    let wrap_pulley = turn(0.0, signed_angle(dir_f, dir_e), -1.0);
    if wrap_pulley < 0.0 {
        return Laid::Straight;
    }
    // A point pin (ρ = 0) has no wrap, and its line's angle is not needed here.
    let wrap_f = if f.circle.radius > 0.0 {
        turn(f.travel, angle_of(dir_f), f.circle.sign)
    } else {
        0.0
    };
    let wrap_e = if e.circle.radius > 0.0 {
        turn(angle_of(dir_e), e.travel, e.circle.sign)
    } else {
        0.0
    };
    let length = f.circle.radius * wrap_f
        + free_f
        + grow.on_pulley(hull.chain(te, tf), wrap_pulley)
        + free_e
        + e.circle.radius * wrap_e;
    Laid::Wrapped(Wrapped {
        f: tf,
        e: te,
        dir_f,
        dir_e,
        wrap_f,
        wrap_pulley,
        wrap_e,
        length,
    })
}

impl Wrapped {
    /// Direction angle of the free line F guide → pulley, body frame (radians).
    pub fn psi_f(&self) -> f64 {
        angle_of(self.dir_f)
    }

    /// Direction angle of the free line pulley → E guide, body frame (radians).
    pub fn psi_e(&self) -> f64 {
        angle_of(self.dir_e)
    }
}

/// How far the hull is grown outwards: the pulley the cable lies on is the hull's Minkowski
/// sum with a disc of radius δ (its exact parallel outline at δ, PHYSICS.md "Tolerance model"),
/// every hull vertex a disc of radius δ and every edge moved out by δ.
///
/// The lay on it is exact without building it. A free line tangent to a guide (signed radius
/// s·ρ) with the disc about vertex v on its right, moved right by δ, passes through v and is
/// tangent to the same centre at signed radius s·ρ + δ, so the walk runs on the hull's own
/// vertices with that circle. The moved free span has the same length and direction, so the
/// guide wraps and the free spans are unchanged; on the pulley the cable runs the hull's chain
/// plus, on the vertex discs, δ times its turn there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Grown(pub f64);

impl Grown {
    /// The circle the walk uses for `circle`: the same one when nothing is grown.
    fn walked(self, circle: &Circle) -> Circle {
        if self.0 == 0.0 {
            return *circle;
        }
        let signed = circle.sign * circle.radius + self.0;
        Circle {
            centre: circle.centre,
            radius: signed.abs(),
            sign: if signed < 0.0 { -1.0 } else { 1.0 },
        }
    }

    /// The length on the grown pulley of a cable that runs `chain` (mm) on the hull and turns
    /// by `wrap` (radians) on it.
    fn on_pulley(self, chain: f64, wrap: f64) -> f64 {
        if self.0 == 0.0 {
            chain
        } else {
            chain + self.0 * wrap
        }
    }
}

/// Walks from `start` to the hull vertex whose tangent line (`line(v)`: direction angle and
/// free span) has every hull vertex on its right; among collinear vertices the one with the
/// shorter free span (also when the walk would turn back to the vertex it came from: a tie at
/// the edge of the `TOUCH` band). `None` when a vertex is not outside the guide circle or the
/// walk does not settle (the guide overlaps the hull).
pub(crate) fn walk(
    hull: &Hull,
    start: usize,
    line: impl Fn(Point2) -> Option<Span>,
) -> Option<(usize, Span)> {
    let n = hull.len();
    if n == 0 {
        return None;
    }
    let mut t = start % n;
    let mut span = line(hull.points[t])?;
    let mut came_from = None;
    for _ in 0..=2 * n {
        // Vertices within `eps::TOUCH` of the line count as on it (the line through one of them
        // is recomputed from the circle, so exact ties would flip with rounding); among those
        // the one nearer the guide wins, which makes the walk settle.
        let better = |k: usize| -> Option<bool> {
            let c = cross(span.dir, hull.points[k] - hull.points[t]);
            Some(
                c > eps::TOUCH || (c.abs() <= eps::TOUCH && line(hull.points[k])?.free < span.free),
            )
        };
        let (next, prev) = ((t + 1) % n, (t + n - 1) % n);
        let step = if better(next)? {
            next
        } else if better(prev)? {
            prev
        } else {
            return Some((t, span));
        };
        let next_span = line(hull.points[step])?;
        if came_from == Some(step) {
            // Two vertices each within `TOUCH` of the other's line, where the band's edge falls
            // between the two measures of their offset (each is measured from the other's
            // line, at its own distance from the guide): the tie rule settles it.
            return Some(if next_span.free < span.free {
                (step, next_span)
            } else {
                (t, span)
            });
        }
        (came_from, t, span) = (Some(t), step, next_span);
    }
    None
}

/// A pin in the fixed frame: its centre and its round guide (`None`: a point).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FixedPin {
    pub centre: Point2,
    pub guide: Option<crate::model::guide::Guide>,
}

impl FixedPin {
    /// Pin F or E of `design`.
    pub fn of(design: &Design, pin: Pin) -> FixedPin {
        let (centre, guide) = match pin {
            Pin::F => (design.f, design.guides.f),
            Pin::E => (design.e, design.guides.e),
        };
        FixedPin { centre, guide }
    }

    /// Pins F and E of `design`.
    pub fn pair(design: &Design) -> (FixedPin, FixedPin) {
        (FixedPin::of(design, Pin::F), FixedPin::of(design, Pin::E))
    }

    /// The pin in the body frame with the pulley turned clockwise by `angle`: centre and
    /// far-side direction turned counter-clockwise by it.
    pub fn at(&self, angle: f64) -> GuideAt {
        self.turned(&crate::geom::rotation_ccw(angle), angle)
    }

    /// `at(angle)` with its rotation `ccw` (= `rotation_ccw(angle)`) made once for both pins.
    fn turned(&self, ccw: &crate::geom::Rotation, angle: f64) -> GuideAt {
        let centre = ccw * self.centre;
        match self.guide {
            None => GuideAt {
                circle: Circle::point(centre),
                travel: f64::NAN,
            },
            Some(g) => GuideAt {
                circle: Circle {
                    centre,
                    radius: g.wrap_radius,
                    sign: g.sense.sign(),
                },
                travel: g.travel + angle,
            },
        }
    }
}

/// The cable at every one of `angles` (pulley turned clockwise by each), the hull tangents
/// walked on from one angle to the next.
pub(crate) fn lay_all(
    hull: &Hull,
    f: &FixedPin,
    e: &FixedPin,
    angles: impl IntoIterator<Item = f64>,
) -> Vec<(f64, Laid)> {
    lay_all_grown(hull, Grown::default(), f, e, angles)
}

/// `lay_all` on the hull grown by `grow` (see `Grown`).
pub(crate) fn lay_all_grown(
    hull: &Hull,
    grow: Grown,
    f: &FixedPin,
    e: &FixedPin,
    angles: impl IntoIterator<Item = f64>,
) -> Vec<(f64, Laid)> {
    let mut cursor = None;
    angles
        .into_iter()
        .map(|angle| {
            let ccw = crate::geom::rotation_ccw(angle);
            let (fa, ea) = (f.turned(&ccw, angle), e.turned(&ccw, angle));
            let c = cursor.get_or_insert_with(|| {
                (
                    nearest(hull, fa.circle.centre),
                    nearest(hull, ea.circle.centre),
                )
            });
            (angle, lay(hull, grow, &fa, &ea, c))
        })
        .collect()
}

/// The hull vertex nearest `x`: where the tangent walks of the first angle start (any start
/// gives the same tangent).
pub(crate) fn nearest(hull: &Hull, x: Point2) -> usize {
    (0..hull.len())
        .min_by(|&a, &b| dist(hull.points[a], x).total_cmp(&dist(hull.points[b], x)))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(centre: Point2) -> GuideAt {
        GuideAt {
            circle: Circle::point(centre),
            travel: f64::NAN,
        }
    }

    /// The square (0, 0)–(2, 2) of the hull's tests, with its collinear midpoint and interior
    /// point.
    fn square() -> Hull {
        Hull::new(&crate::geom::hull::tests::square())
    }

    /// The contacts (as polygon indices) of the cable from `f` to `e`, walked from `start`.
    fn contacts(f: Point2, e: Point2, start: (usize, usize)) -> Option<(usize, usize)> {
        let hull = square();
        let mut cursor = start;
        match lay(&hull, Grown::default(), &point(f), &point(e), &mut cursor) {
            Laid::Wrapped(w) => Some((hull.source[w.f], hull.source[w.e])),
            _ => None,
        }
    }

    #[test]
    fn point_pin_tangents_from_any_start() {
        // From the left over the top, down to a point below the square between its sides: it
        // meets the top-left corner (polygon vertex 5) and leaves at the bottom-right one
        // (vertex 2), whatever vertices the walks start from.
        for f in 0..4 {
            for e in 0..4 {
                let got = contacts(Point2::new(-3.0, 1.5), Point2::new(1.5, -3.0), (f, e));
                assert_eq!(got, Some((5, 2)), "start {f} {e}");
            }
        }
        // E right of the right side: the line from the top-right corner (vertex 3) to E already
        // has the whole square on its right.
        assert_eq!(
            contacts(Point2::new(-3.0, 1.5), Point2::new(2.5, -3.0), (0, 0)),
            Some((5, 3))
        );
    }

    /// Pin F at O; vertices t (0, 47.06) and k (about 1e-9, 47.0) nearly on one line from it,
    /// k's offset from the line O→t 0.99936e-9 (inside `TOUCH`: a tie, and k is nearer) and t's
    /// from the line O→k 1.00064e-9 (outside it: t is better). The walk went t, k, t, … until it
    /// gave up, and a million-row log found the pin "inside"; it now settles on k.
    #[test]
    fn a_tie_at_the_edge_of_the_touch_band_settles() {
        let kx = 47.03e-9 / 47.06;
        let t = Point2::new(0.0, 47.06);
        let k = Point2::new(kx, 47.0);
        let hull = Hull::new(&[Point2::new(10.0, 46.9), Point2::new(10.0, 47.2), t, k]);
        let at = |p: Point2| {
            (0..hull.len())
                .find(|&i| hull.points[i] == p)
                .expect("on hull")
        };
        let f = Circle::point(Point2::origin());
        let span = |v: Point2| f.leaving_to(v);
        let offset = |from: Point2, of: Point2| cross(span(from).unwrap().dir, of - from);
        assert!(offset(t, k).abs() <= eps::TOUCH && offset(k, t) > eps::TOUCH);
        let walked = walk(&hull, at(t), span).map(|(v, _)| v);
        assert_eq!(walked, Some(at(k)));
    }

    #[test]
    fn collinear_tangent_takes_the_nearest_vertex() {
        // F on the extension of the top edge: both top corners are tangent; the cable touches
        // the nearer one (vertex 5) first.
        for start in 0..4 {
            let got = contacts(Point2::new(-3.0, 2.0), Point2::new(1.5, -3.0), (start, 0));
            assert_eq!(got.map(|c| c.0), Some(5), "start {start}");
        }
    }

    #[test]
    fn a_pin_inside_the_hull_has_no_tangent() {
        let hull = square();
        let mut cursor = (0, 0);
        let inside = lay(
            &hull,
            Grown::default(),
            &point(Point2::new(1.0, 1.5)),
            &point(Point2::new(2.5, -3.0)),
            &mut cursor,
        );
        assert_eq!(inside, Laid::Inside(Pin::F));
    }
    /// The lay on the hull grown by δ is the lay on its exact parallel outline: the square's
    /// Minkowski sum with a disc, built here as a polygon with its corner arcs sampled to
    /// 40 000 chords each (inscribed, so its lengths are short by under 1e-9 mm), for point
    /// pins and for a round guide F wrapped either way.
    #[test]
    fn the_grown_lay_is_the_lay_on_the_parallel_outline() {
        let delta = 0.3;
        let corners = [(2.0, 0.0), (2.0, 2.0), (0.0, 2.0), (0.0, 0.0)];
        let mut outline = Vec::new();
        for (k, &(x, y)) in corners.iter().enumerate() {
            // The arc about this corner between its two edges' outward normals.
            let start = -std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::FRAC_PI_2;
            for j in 0..=40_000 {
                let a = start + std::f64::consts::FRAC_PI_2 * j as f64 / 40_000.0;
                outline.push(Point2::new(x + delta * a.cos(), y + delta * a.sin()));
            }
        }
        let (fine, square) = (Hull::new(&outline), square());
        let guide = |centre: Point2, radius: f64, sign: f64| GuideAt {
            circle: Circle {
                centre,
                radius,
                sign,
            },
            travel: 0.0,
        };
        let e = point(Point2::new(3.2, -4.0));
        for f in [
            point(Point2::new(-4.0, 3.5)),
            guide(Point2::new(-4.0, 3.5), 0.8, 1.0),
            guide(Point2::new(-4.0, 3.5), 0.8, -1.0),
        ] {
            let length = |hull: &Hull, grow: Grown| match lay(hull, grow, &f, &e, &mut (0, 0)) {
                Laid::Wrapped(w) => w.length,
                other => panic!("{other:?}"),
            };
            let exact = length(&square, Grown(delta));
            crate::geom::tests::assert_near!(exact, length(&fine, Grown::default()), 1e-8);
            // Not the bare square's: the corner discs add δ·turn and move the tangents.
            assert!(exact - length(&square, Grown::default()) > 0.1);
        }
    }
}
