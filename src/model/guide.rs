//! Round guides: the posts, rollers or bearings that lead the cable to and from the pulley.
//!
//! Takes a pin's centre and, for a round guide, its wrap radius, wrap sense and far-side travel
//! direction; gives the tangent lines between a guide and a point of the pulley and the angle
//! the cable wraps on the guide. Conventions (PHYSICS.md of the project brief, restated in
//! docs/method.md "Guides"):
//! - a pin is a *point* (an eyelet: the cable centreline passes through it, as in the paper) or
//!   a *round guide*: a circle of wrap radius ρ = (guide diameter + cable diameter) / 2 about the
//!   pin's centre, which the cable turns round in a fixed sense s (+1 counter-clockwise, −1
//!   clockwise) as it runs F → pulley → E;
//! - a directed line with travel direction t and left normal ν (t turned +90°) is ν·x = c; it is
//!   tangent to a guide of sense s when c = ν·P − s·ρ (the centre lies on the line's left for a
//!   counter-clockwise turn), and its moment arm about O is c;
//! - the far-side run (arriving at F, leaving E) keeps its fixed direction u; the cable turns on
//!   the guide from u to the free line's t (at F) or from t to u (at E), in the guide's sense. A
//!   negative turn means the cable would lift off the guide.
//!
//! Everything here is in one frame; the callers turn centre and travel direction into the
//! pulley's body frame (both turn with the fixed frame, counter-clockwise by θ).

use crate::geom::{Point2, Vec2};

/// The sense in which the cable turns round a guide as it runs F → pulley → E.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sense {
    /// Clockwise.
    Cw,
    /// Counter-clockwise.
    Ccw,
}

impl Sense {
    /// s: +1 counter-clockwise, −1 clockwise.
    pub fn sign(self) -> f64 {
        match self {
            Sense::Ccw => 1.0,
            Sense::Cw => -1.0,
        }
    }

    /// The spec's word for it.
    pub fn word(self) -> &'static str {
        match self {
            Sense::Ccw => "ccw",
            Sense::Cw => "cw",
        }
    }
}

/// A round guide at a pin (the pin's position is the guide's centre).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guide {
    /// Post or roller diameter (mm, > 0).
    pub diameter: f64,
    /// Radius at which the cable centreline wraps it: (diameter + cable diameter) / 2 (mm).
    pub wrap_radius: f64,
    /// Sense of the cable's turn round it.
    pub sense: Sense,
    /// Direction of the fixed far-side run (radians, fixed frame): arriving at F, leaving E.
    pub travel: f64,
}

impl Guide {
    /// Unit vector of the far-side run, fixed frame.
    pub fn travel_vector(&self) -> Vec2 {
        Vec2::new(self.travel.cos(), self.travel.sin())
    }
}

/// The two pins' guides; `None` is a point pin (an eyelet).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Guides {
    /// Guide at pin F (incoming side).
    pub f: Option<Guide>,
    /// Guide at pin E (outgoing side).
    pub e: Option<Guide>,
}

impl Guides {
    /// Both pins are points: the paper's model.
    pub const POINTS: Guides = Guides { f: None, e: None };

    /// True when both pins are points.
    pub fn are_points(&self) -> bool {
        self.f.is_none() && self.e.is_none()
    }
}

/// A guide circle in one frame: centre, wrap radius and sense sign (ρ = 0 for a point pin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre (mm).
    pub centre: Point2,
    /// Wrap radius ρ (mm, ≥ 0).
    pub radius: f64,
    /// s: +1 counter-clockwise, −1 clockwise.
    pub sign: f64,
}

impl Circle {
    /// A point pin: ρ = 0.
    pub fn point(centre: Point2) -> Circle {
        Circle {
            centre,
            radius: 0.0,
            sign: 1.0,
        }
    }

    /// The signed moment arm c of the directed line with direction angle `psi` tangent to this
    /// circle in its sense: c = ν·P − s·ρ, ν = (−sin ψ, cos ψ).
    pub fn offset(&self, psi: f64) -> f64 {
        let (sin, cos) = psi.sin_cos();
        -sin * self.centre.x + cos * self.centre.y - self.sign * self.radius
    }

    /// The directed line that leaves this circle (in its sense) and passes through `x`, found
    /// without trigonometry: with d = x − P and L = √(|d|² − ρ²), the line's direction is
    /// t = (L·d + s·ρ·d⊥)/|d|² (d⊥ = d turned +90°) and its tangent point x − L·t. `None` when
    /// `x` is not outside the circle.
    pub fn leaving_to(&self, x: Point2) -> Option<Span> {
        let (dir, free) = self.direction(x - self.centre, self.sign * self.radius)?;
        Some(Span {
            dir,
            touch: x - dir * free,
            free,
        })
    }

    /// The directed line from `x` that arrives tangentially at this circle (to turn round it in
    /// its sense): with d = P − x, t = (L·d − s·ρ·d⊥)/|d|², tangent point x + L·t.
    pub fn arriving_from(&self, x: Point2) -> Option<Span> {
        let (dir, free) = self.direction(self.centre - x, -self.sign * self.radius)?;
        Some(Span {
            dir,
            touch: x + dir * free,
            free,
        })
    }

    /// (L·d + k·d⊥)/|d|² and L = √(|d|² − ρ²); `None` when |d| ≤ ρ.
    fn direction(&self, d: Vec2, k: f64) -> Option<(Vec2, f64)> {
        let dd = d.norm_squared();
        let rr = self.radius * self.radius;
        if dd <= rr {
            return None;
        }
        let free = (dd - rr).sqrt();
        Some((
            Vec2::new(free * d.x - k * d.y, k * d.x + free * d.y) / dd,
            free,
        ))
    }

    /// Direction angle of the directed line that leaves this circle (in its sense) and passes
    /// through `x`, and the length of its free span from the tangent point to `x`. `None` when
    /// `x` is not outside the circle.
    pub fn line_to(&self, x: Point2) -> Option<(f64, f64)> {
        let d = x - self.centre;
        let dd = d.norm();
        if dd <= self.radius {
            return None;
        }
        // ν·(x − P) = −s·ρ: sin(α − ψ) = −s·ρ/|d|.
        let psi = d.y.atan2(d.x) + (self.sign * self.radius / dd).asin();
        Some((psi, (dd * dd - self.radius * self.radius).sqrt()))
    }

    /// Direction angle of the directed line from `x` that arrives at this circle tangentially
    /// (to turn round it in its sense), and the free span from `x` to the tangent point. `None`
    /// when `x` is not outside the circle.
    pub fn line_from(&self, x: Point2) -> Option<(f64, f64)> {
        let d = self.centre - x;
        let dd = d.norm();
        if dd <= self.radius {
            return None;
        }
        // ν·(P − x) = s·ρ: sin(α − ψ) = s·ρ/|d|.
        let psi = d.y.atan2(d.x) - (self.sign * self.radius / dd).asin();
        Some((psi, (dd * dd - self.radius * self.radius).sqrt()))
    }

    /// The point where a directed line of direction `psi` tangent to this circle touches it.
    pub fn tangent_point(&self, psi: f64) -> Point2 {
        let nu = Vec2::new(-psi.sin(), psi.cos());
        self.centre - nu * (self.sign * self.radius)
    }
}

/// A free span between a guide circle and a point: its unit direction of travel, its tangent
/// point on the circle and its length (mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// Unit direction of travel.
    pub dir: Vec2,
    /// Tangent point on the circle.
    pub touch: Point2,
    /// Length from the tangent point to the point (mm).
    pub free: f64,
}

/// The turn from direction `from` to direction `to` (radians) in the sense `sign`, taken in
/// [−π/2, 3π/2): a guide can be wrapped by more than half a turn, and a small negative turn is
/// a lift-off to report, not a near-full turn.
pub fn turn(from: f64, to: f64, sign: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, TAU};
    (sign * (to - from) + FRAC_PI_2).rem_euclid(TAU) - FRAC_PI_2
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn tangent_lines_touch_the_circle_and_pass_through_the_point() {
        for sign in [1.0, -1.0] {
            let c = Circle {
                centre: Point2::new(-40.0, 3.0),
                radius: 2.0,
                sign,
            };
            let x = Point2::new(10.0, 25.0);
            let (leave, arrive) = (c.leaving_to(x).unwrap(), c.arriving_from(x).unwrap());
            for (span, (psi, _)) in [
                (leave, c.line_to(x).unwrap()),
                (arrive, c.line_from(x).unwrap()),
            ] {
                assert_near!(span.dir.x, psi.cos(), 1e-12);
                assert_near!(span.dir.y, psi.sin(), 1e-12);
                assert_near!((span.touch - c.tangent_point(psi)).norm(), 0.0, 1e-12);
            }
            for (psi, free) in [c.line_to(x).unwrap(), c.line_from(x).unwrap()] {
                let nu = Vec2::new(-psi.sin(), psi.cos());
                // x lies on the line ν·x = c, and the circle's centre is ρ from it.
                assert_near!(nu.dot(&x.coords), c.offset(psi), 1e-12);
                assert_near!((nu.dot(&c.centre.coords) - c.offset(psi)).abs(), 2.0, 1e-12);
                let t = c.tangent_point(psi);
                assert_near!((t - c.centre).norm(), 2.0, 1e-12);
                assert_near!((x - t).norm(), free, 1e-12);
            }
        }
    }

    #[test]
    fn the_centre_is_on_the_left_of_a_counter_clockwise_turn() {
        let c = Circle {
            centre: Point2::new(0.0, 0.0),
            radius: 1.0,
            sign: 1.0,
        };
        // Leaving the circle towards (10, 0) while turning counter-clockwise: the cable leaves
        // from below the centre, travelling slightly up, so the centre is on its left.
        let (psi, _) = c.line_to(Point2::new(10.0, 0.0)).unwrap();
        assert!(psi > 0.0);
        assert!(c.tangent_point(psi).y < 0.0);
    }

    #[test]
    fn turns_in_either_sense() {
        use std::f64::consts::FRAC_PI_2;
        assert_near!(turn(0.0, FRAC_PI_2, 1.0), FRAC_PI_2, 1e-15);
        assert_near!(
            turn(0.0, FRAC_PI_2, -1.0),
            3.0 * FRAC_PI_2 - std::f64::consts::TAU,
            1e-15
        );
        assert_near!(turn(0.0, -0.1, 1.0), -0.1, 1e-15);
        assert_near!(turn(0.0, -0.1, -1.0), 0.1, 1e-15);
        assert_near!(turn(0.0, 3.5, 1.0), 3.5, 1e-15);
    }
}
