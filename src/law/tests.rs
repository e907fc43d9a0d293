//! The spool law against computations that share no code with the synthesis or the check.

use super::*;
use crate::geom::Point2;
use crate::model::law::{GuideS, Spring, Target};

/// A 0.5 kg link at 150 mm, 30° past the vertical at θ = 0, over 120°; an eyelet S.
fn gravity_arm() -> SpoolLaw {
    SpoolLaw {
        range: 120f64.to_radians(),
        target: Target::Gravity {
            mass_kg: 0.5,
            arm_mm: 150.0,
            at: 30f64.to_radians(),
        },
        spring: Spring {
            stiffness: 0.5,
            preload: 10.0,
        },
        guide: GuideS {
            at: Point2::new(0.0, 50.0),
            guide: None,
        },
        core_radius: 5.0,
        steps: 360,
    }
}

/// The cable from an eyelet at `s` (body frame) over a counter-clockwise convex polygon,
/// anchored at vertex `anchor`, by brute force: the vertex with every other vertex on the right
/// of the line from `s` through it (the farthest from `s` among collinear ones: the length is the
/// same), the polygon's edges summed counter-clockwise from the anchor to it. Gives the length
/// and the line's moment arm about O.
fn brute_force(polygon: &[Point2], anchor: usize, s: Point2) -> (f64, f64) {
    let n = polygon.len();
    let right_of = |v: Point2| {
        polygon.iter().all(|w| {
            let (a, b) = (v - s, *w - s);
            a.x * b.y - a.y * b.x <= 1e-9 * a.norm() * b.norm()
        })
    };
    let contact = (0..n)
        .filter(|&i| right_of(polygon[i]))
        .max_by(|&i, &j| (polygon[i] - s).norm().total_cmp(&(polygon[j] - s).norm()))
        .expect("a tangent vertex");
    let mut wound = 0.0;
    let mut k = anchor;
    while k != contact {
        let next = (k + 1) % n;
        wound += (polygon[next] - polygon[k]).norm();
        k = next;
    }
    let free = polygon[contact] - s;
    let arm = (free.x * polygon[contact].y - free.y * polygon[contact].x) / free.norm();
    (free.norm() + wound, arm)
}

fn turned(p: Point2, theta: f64) -> Point2 {
    let (sin, cos) = theta.sin_cos();
    Point2::new(cos * p.x - sin * p.y, sin * p.x + cos * p.y)
}

#[test]
fn the_checks_length_and_torque_are_the_polygons() {
    let law = gravity_arm();
    let a = analyse(law.clone(), 0.01).expect("the gravity arm is feasible");
    let (poly, anchor) = (&a.spool.polygon, a.spool.anchor);
    let (l0, _) = brute_force(poly, anchor, law.guide.at);
    let x0 = law.spring.preload / law.spring.stiffness;
    let scale = a.check.samples.last().unwrap().length;
    for s in a.check.samples.iter().step_by(7) {
        let (l, arm) = brute_force(poly, anchor, turned(law.guide.at, s.theta));
        let torque = law.spring.stiffness * (x0 + l - l0) * arm;
        assert!(
            (s.length - (l - l0)).abs() <= 1e-6 * scale,
            "θ {}: {} vs {}",
            s.theta,
            s.length,
            l - l0
        );
        assert!(
            (s.torque - torque).abs() <= 1e-6 * torque.abs(),
            "θ {}: {} vs {torque}",
            s.theta,
            s.torque
        );
    }
}

/// ∫ τ dθ over the range is the spring's energy change ½k·(x(Θ)² − x0²) (the moment-arm law
/// dℓ/dθ = p makes τ dθ = k·x dx); the trapezoid rule on the check's samples.
#[test]
fn the_torques_work_is_the_springs_energy() {
    let law = gravity_arm();
    let a = analyse(law.clone(), 0.01).unwrap();
    let s = &a.check.samples;
    let work: f64 = s
        .windows(2)
        .map(|w| 0.5 * (w[0].torque + w[1].torque) * (w[1].theta - w[0].theta))
        .sum();
    let k = law.spring.stiffness;
    let x0 = law.spring.preload / k;
    let x = x0 + s.last().unwrap().length;
    let energy = 0.5 * k * (x * x - x0 * x0);
    assert!(
        (work - energy).abs() <= 1e-5 * energy,
        "work {work} vs energy {energy}"
    );
}

/// The target's work over the range is m·g·a·(cos 30° − cos 150°) = 735.49875 N·mm · √3; the
/// outline as exported gives the torque within 0.1 % of the target's peak m·g·a.
#[test]
fn the_gravity_arm_meets_its_target() {
    let a = analyse(gravity_arm(), 0.01).unwrap();
    let peak = 0.5 * 9.80665 * 150.0;
    assert!((a.check.target_peak - peak).abs() < 1e-9);
    assert!(
        a.check.torque_error_percent() < 0.1,
        "{} % ({} N·mm at {}°)",
        a.check.torque_error_percent(),
        a.check.torque_error.0,
        a.check.torque_error.1.to_degrees()
    );
    assert!(a.check.past_wound_end < 1e-9, "{}", a.check.past_wound_end);
}

#[test]
fn infeasible_laws_name_the_step_and_constraint() {
    let mut law = gravity_arm();
    law.target = Target::Gravity {
        mass_kg: 0.5,
        arm_mm: 150.0,
        at: -10f64.to_radians(),
    };
    assert!(matches!(
        analyse(law, 0.01),
        Err(SpoolError::NoTorque { theta, .. }) if theta == 0.0
    ));
    let mut law = gravity_arm();
    law.core_radius = 12.0;
    assert!(matches!(
        analyse(law, 0.01),
        Err(SpoolError::CoreTooLarge { .. })
    ));
    let mut law = gravity_arm();
    law.guide.at = Point2::new(0.0, 10.0);
    assert!(matches!(
        analyse(law, 0.01),
        Err(SpoolError::GuideTooClose { .. })
    ));
}
