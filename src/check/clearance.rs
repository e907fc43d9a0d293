//! Do the pins clear the turning part? The smallest distance from each pin's centre to the
//! exported polygon over the whole joint range must be at least pin radius + cable radius +
//! clearance (pin radius: half a round guide's diameter; 0 for a point pin).
//!
//! The minimum over the range is exact, not sampled: in the body frame the pin runs along an arc
//! of radius ρ = |O pin|, and the distance from that arc to a point p is |ρ − |p|| when p lies in
//! the arc's angular sector and the distance to the nearer arc end otherwise. So the minimum is
//! the smaller of (a) the distance from the two end positions of the pin to the polygon and
//! (b) the radial gap |ρ − |p|| over the polygon clipped to the sector, whose extremes sit at
//! the clipped edges' ends or at their points nearest to O.
//!
//! Takes the exported polygon, the profile (pins and joint range) and the `Limits`; gives one
//! `PinClearance` per pin (its figures, and its finding through `PinClearance::finding`). Layout:
//! `check`, then the distance helpers (`closest`, the wedge clipping, the arc crossings).

use super::{Check, Finding, Location, Severity, as_degrees};
use crate::geom::{Contour, Point2, Vec2, cross, rotation_ccw};
use crate::model::Pin;
use crate::profile::Profile;
use crate::profile::outline::Section;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, TAU};

/// How close one pin comes to the part.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PinClearance {
    /// Which pin.
    pub pin: Pin,
    /// Diameter of the pin (mm; 0 = a point, and then not written to JSON).
    #[serde(skip_serializing_if = "is_point")]
    pub pin_diameter: f64,
    /// Smallest distance from the pin's centre to the part over the joint range (mm); ≤ the pin
    /// radius when the part runs into the pin, < 0 when the centre starts inside it.
    pub clearance: f64,
    /// pin radius + cable radius + clearance (mm).
    pub required: f64,
    /// Joint angle of the closest approach (radians; degrees in JSON).
    #[serde(rename = "angle_deg", serialize_with = "as_degrees")]
    pub angle: f64,
    /// Part and polygon edge of the closest approach.
    pub part: Section,
    /// Edge index in the exported polygon.
    pub edge: usize,
}

impl PinClearance {
    pub(crate) fn finding(&self) -> Finding {
        let at = format!(
            "{} (edge {}) at {:.3}°",
            self.part.name(),
            self.edge,
            self.angle.to_degrees()
        );
        let pin_radius = 0.5 * self.pin_diameter;
        // A point pin keeps the short wording; a pin of some size says its diameter, that the
        // distance is from its centre and what the requirement is made of.
        let (pin, from, terms) = if is_point(&self.pin_diameter) {
            (
                format!("pin {}", self.pin.name()),
                "",
                "cable radius + clearance",
            )
        } else {
            (
                format!(
                    "pin {} (diameter {:.3} mm)",
                    self.pin.name(),
                    self.pin_diameter
                ),
                " from its centre",
                "pin radius + cable radius + clearance",
            )
        };
        let (severity, message) = if self.clearance <= pin_radius {
            (
                Severity::Error,
                format!(
                    "{pin} collides with the pulley: {at}, {:.3} mm{from}",
                    self.clearance
                ),
            )
        } else if self.clearance < self.required {
            (
                Severity::Error,
                format!(
                    "{pin} clears {at} by {:.3} mm{from}, less than the {:.3} mm required \
                     ({terms})",
                    self.clearance, self.required
                ),
            )
        } else {
            (
                Severity::Info,
                format!(
                    "{pin} clears the pulley by {:.3} mm{from} (required {:.3} mm), closest at {at}",
                    self.clearance, self.required
                ),
            )
        };
        Finding {
            check: Check::PinClearance,
            severity,
            message,
            location: Location {
                angle: Some(self.angle),
                part: Some(self.part),
                ..Location::default()
            },
        }
    }
}

fn is_point(pin_diameter: &f64) -> bool {
    *pin_diameter == 0.0
}

/// Both pins of the design, each a disc of its guide's diameter (a point without a guide),
/// against `poly` over the joint range.
pub(crate) fn check(
    poly: &Contour<Section>,
    profile: &Profile,
    limits: &super::Limits,
) -> Vec<PinClearance> {
    let d = &profile.design;
    [(Pin::F, d.f, d.guides.f), (Pin::E, d.e, d.guides.e)]
        .into_iter()
        .map(|(pin, x, guide)| {
            let pin_radius = guide.map_or(0.0, |g| 0.5 * g.diameter);
            let c = closest(poly, x, d.turn());
            PinClearance {
                pin,
                pin_diameter: 2.0 * pin_radius,
                clearance: c.distance,
                required: pin_radius + limits.cable_radius + limits.clearance,
                angle: c.angle,
                part: poly.tags[c.edge],
                edge: c.edge,
            }
        })
        .collect()
}

/// The closest approach of the pin `x` (fixed frame) to `poly` turning clockwise by 0…`range`.
#[derive(Clone, Copy, Debug)]
struct Closest {
    distance: f64,
    angle: f64,
    edge: usize,
}

impl Closest {
    fn keep(&mut self, distance: f64, angle: f64, edge: usize) {
        if distance < self.distance {
            *self = Closest {
                distance,
                angle,
                edge,
            };
        }
    }
}

fn closest(poly: &Contour<Section>, x: Point2, range: f64) -> Closest {
    let mut best = Closest {
        distance: f64::INFINITY,
        angle: 0.0,
        edge: 0,
    };
    let edges = || (0..poly.len()).map(|i| (i, poly.points[i], poly.points[poly.next(i)]));
    // (a) The pin at both ends of the range (body frame: rotated the other way).
    for angle in [0.0, range] {
        let xb = rotation_ccw(angle) * x;
        for (i, a, b) in edges() {
            best.keep((xb - nearest_on_segment(xb, a, b)).norm(), angle, i);
        }
    }
    // (b) The radial gap inside the swept sector, in wedges of at most 90°.
    let rho = x.coords.norm();
    let phi0 = x.y.atan2(x.x);
    let wedges = (range / FRAC_PI_2).ceil().clamp(1.0, 8.0) as usize;
    let width = range / wedges as f64;
    let joint_angle = |p: Point2| (p.y.atan2(p.x) - phi0).rem_euclid(TAU).min(range);
    for w in 0..wedges {
        let from = phi0 + w as f64 * width;
        let (ua, ub) = (unit(from), unit(from + width));
        for (i, a, b) in edges() {
            let Some((pa, pb)) = clip_to_wedge(a, b, ua, ub) else {
                continue;
            };
            let q = nearest_on_segment(Point2::origin(), pa, pb);
            let (r_min, r_a, r_b) = (q.coords.norm(), pa.coords.norm(), pb.coords.norm());
            let (far, r_max) = if r_a >= r_b { (pa, r_a) } else { (pb, r_b) };
            if r_min <= rho && rho <= r_max {
                best.keep(
                    0.0,
                    joint_angle(circle_crossing(pa, pb, rho).unwrap_or(far)),
                    i,
                );
            } else if rho > r_max {
                best.keep(rho - r_max, joint_angle(far), i);
            } else {
                best.keep(r_min - rho, joint_angle(q), i);
            }
        }
    }
    if inside(poly, x) {
        best.distance = -best.distance;
    }
    best
}

fn unit(angle: f64) -> Vec2 {
    let (s, c) = angle.sin_cos();
    Vec2::new(c, s)
}

/// The part of segment [a, b] in the wedge from direction `ua` counter-clockwise to `ub`
/// (less than 180° wide), by clipping against the two half-planes through O.
fn clip_to_wedge(a: Point2, b: Point2, ua: Vec2, ub: Vec2) -> Option<(Point2, Point2)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    // Inside when g ≥ 0: left of ua, right of ub.
    for (ga, gb) in [
        (cross(ua, a.coords), cross(ua, b.coords)),
        (-cross(ub, a.coords), -cross(ub, b.coords)),
    ] {
        if ga < 0.0 && gb < 0.0 {
            return None;
        }
        if ga < 0.0 {
            t0 = t0.max(ga / (ga - gb));
        } else if gb < 0.0 {
            t1 = t1.min(ga / (ga - gb));
        }
    }
    (t0 <= t1).then(|| (a + (b - a) * t0, a + (b - a) * t1))
}

fn nearest_on_segment(x: Point2, a: Point2, b: Point2) -> Point2 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return a;
    }
    a + ab * ((x - a).dot(&ab) / len2).clamp(0.0, 1.0)
}

/// A point of [a, b] at distance `rho` from O.
fn circle_crossing(a: Point2, b: Point2, rho: f64) -> Option<Point2> {
    let d = b - a;
    let (qa, qb, qc) = (
        d.norm_squared(),
        2.0 * a.coords.dot(&d),
        a.coords.norm_squared() - rho * rho,
    );
    let disc = qb * qb - 4.0 * qa * qc;
    if qa == 0.0 || disc < 0.0 {
        return None;
    }
    [
        (-qb + disc.sqrt()) / (2.0 * qa),
        (-qb - disc.sqrt()) / (2.0 * qa),
    ]
    .into_iter()
    .find(|t| (0.0..=1.0).contains(t))
    .map(|t| a + d * t)
}

/// Even-odd test of `x` against the polygon.
fn inside(poly: &Contour<Section>, x: Point2) -> bool {
    let mut odd = false;
    for i in 0..poly.len() {
        let (a, b) = (poly.points[i], poly.points[poly.next(i)]);
        if (a.y > x.y) != (b.y > x.y) {
            let at = a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if x.x < at {
                odd = !odd;
            }
        }
    }
    odd
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::check::Limits;
    use crate::geom::tests::assert_near;
    use crate::profile::{self, outline};

    /// The paper's optimum at N = 90 and its polygon as exported (0.005 mm chords). Shared
    /// with the contact check's tests.
    pub(crate) fn paper_n90() -> (Profile, Contour<Section>) {
        let p = profile::paper_optimum_at(90);
        let poly = outline::close(&p).contour.flatten(0.005);
        (p, poly)
    }

    /// Brute force: the pin against the polygon at many angles.
    fn sampled(poly: &Contour<Section>, x: Point2, range: f64, n: usize) -> f64 {
        (0..=n)
            .map(|k| {
                let xb = rotation_ccw(range * k as f64 / n as f64) * x;
                (0..poly.len())
                    .map(|i| {
                        (xb - nearest_on_segment(xb, poly.points[i], poly.points[poly.next(i)]))
                            .norm()
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn exact_minimum_matches_fine_sampling() {
        let (p, poly) = paper_n90();
        let pins = check(&poly, &p, &Limits::default());
        for (pin, x) in [(0, p.design.f), (1, p.design.e)] {
            let brute = sampled(&poly, x, p.design.range, 20_000);
            // The sampled minimum is above the exact one by at most ρ·δ²/… — tiny here.
            assert!(
                pins[pin].clearance <= brute + 1e-12,
                "{:?} vs {brute}",
                pins[pin]
            );
            assert_near!(pins[pin].clearance, brute, 1e-4);
        }
        // E is √1696 = 41.18 mm from O, and the points of radius 36 (C and Arc CD) pass it.
        assert_near!(pins[1].clearance, 1696f64.sqrt() - 36.0, 1e-9);
        assert!(
            matches!(pins[1].part, Section::ArcCd | Section::ArcBc),
            "{:?}",
            pins[1]
        );
    }

    #[test]
    fn a_pin_inside_or_too_close_is_an_error() {
        let (mut p, poly) = paper_n90();
        // E right beside C: 0.2 mm outside Arc BC's start at θ = 0.
        p.design.e = Point2::new(36.2, -0.0);
        let near = check(&poly, &p, &Limits::default())[1];
        assert!(near.clearance > 0.0 && near.clearance < 0.21, "{near:?}");
        assert_eq!(near.finding().severity, Severity::Error);
        // F inside the pulley.
        p.design.f = Point2::new(-5.0, 2.0);
        let inside = check(&poly, &p, &Limits::default())[0];
        assert!(inside.clearance < 0.0, "{inside:?}");
        assert!(inside.finding().message.contains("collides"));
    }

    #[test]
    fn a_pin_that_clears_as_a_point_fails_with_its_diameter() {
        let (p, poly) = paper_n90();
        let limits = Limits::default();
        // Pin E's centre comes within √1696 − 36 = 5.183 mm of the part.
        let point = check(&poly, &p, &limits)[1];
        assert_near!(point.required, 0.8, 1e-12);
        assert_eq!(point.finding().severity, Severity::Info);
        assert!(point.finding().message.starts_with("pin E clears"));
        // A 10 mm pin (radius 5) needs 5 + 0.5 + 0.3 mm.
        let with_pin = |pin_radius: f64| {
            let mut q = p.clone();
            q.design.guides.e = Some(crate::model::guide::Guide {
                diameter: 2.0 * pin_radius,
                wrap_radius: pin_radius + 0.5,
                sense: crate::model::guide::Sense::Cw,
                travel: -FRAC_PI_2,
            });
            q
        };
        let thick = check(&poly, &with_pin(5.0), &limits)[1];
        assert_eq!(thick.clearance, point.clearance);
        assert_near!(thick.required, 5.8, 1e-12);
        let finding = thick.finding();
        assert_eq!(finding.severity, Severity::Error);
        for words in [
            "pin E (diameter 10.000 mm)",
            "5.183 mm from its centre",
            "less than the 5.800 mm required (pin radius + cable radius + clearance)",
        ] {
            assert!(finding.message.contains(words), "{}", finding.message);
        }
        // A 12 mm pin overlaps the part.
        let collides = check(&poly, &with_pin(6.0), &limits)[1].finding();
        assert_eq!(collides.severity, Severity::Error);
        assert!(
            collides.message.contains("(diameter 12.000 mm) collides"),
            "{}",
            collides.message
        );
    }

    #[test]
    fn point_pins_write_no_diameter_to_json() {
        let (p, poly) = paper_n90();
        let json = |pin_radius: f64| {
            let mut q = p.clone();
            if pin_radius > 0.0 {
                q.design.guides.f = Some(crate::model::guide::Guide {
                    diameter: 2.0 * pin_radius,
                    wrap_radius: pin_radius + 0.5,
                    sense: crate::model::guide::Sense::Ccw,
                    travel: 0.0,
                });
            }
            serde_json::to_value(check(&poly, &q, &Limits::default())[0]).expect("serialisable")
        };
        assert!(json(0.0).get("pin_diameter").is_none());
        assert_eq!(json(1.5)["pin_diameter"], 3.0);
    }
}
