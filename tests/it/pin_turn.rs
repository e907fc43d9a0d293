//! How far the cable's direction turns at the pins over the joint range (the rotation check's
//! `pin_swing`), computed here by plain trigonometry for the paper's optimum at N = 450.
//!
//! F side: the method puts every contact on the +y axis, P_n = (0, y_n) (docs/method.md "One
//! step", item 6), so the span from F points at atan2(y_n − Fy, −Fx). It runs from
//! y_0 = r(90°) = l_OC + dc·90 = 27.9 mm to y_N = 14.895395845 mm (docs/method.md "Reference
//! figures", N = 450), falling all the way, so the turn is the difference of the two ends.
//!
//! E side: the span from E leaves the right-hand tangent point of Arc BC (the E side touches
//! only Arc BC, docs/method.md "Closing the outline"); found here on a fine sampling of the
//! radius law, at every checked angle.

use crate::common::*;
use pulleygen::check::{self, Limits};
use pulleygen::profile::{self, outline};
use pulleygen::{Design, SolverOptions};

/// Validator's (F, E) turn for the paper's optimum at N = 450, in degrees.
fn validator_turns() -> (f64, f64) {
    let p = profile::solve(
        &Design::paper_optimum(),
        &SolverOptions {
            steps: 450,
            ..SolverOptions::default()
        },
    );
    let v = check::run(&p, &outline::close(&p), &Limits::default());
    let (f, e) = v.rotation.pin_swing;
    (f.to_degrees(), e.to_degrees())
}

#[test]
fn f_turn_from_the_end_contacts() {
    let d = Design::paper_optimum();
    let (y0, y_n) = (d.l_oc + d.dc * 90.0, 14.895395845);
    let direction = |y: f64| (y - d.f.y).atan2(-d.f.x).to_degrees();
    let expected = direction(y0) - direction(y_n);
    assert_near!(validator_turns().0, expected, 1e-6);
}

#[test]
fn e_turn_from_the_tangent_points() {
    let d = Design::paper_optimum();
    let (ex, ey) = (d.e.x, d.e.y);
    let to_o = (-ey).atan2(-ex);
    let wrap = |a: f64| {
        let t = a.rem_euclid(std::f64::consts::TAU);
        if t > std::f64::consts::PI {
            t - std::f64::consts::TAU
        } else {
            t
        }
    };
    let samples = 20_000;
    let arc: Vec<(f64, f64)> = (0..=samples)
        .map(|m| {
            let beta = m as f64 * std::f64::consts::FRAC_PI_2 / samples as f64;
            let r = d.l_oc + d.dc * beta.to_degrees();
            (r * beta.cos(), r * beta.sin())
        })
        .collect();
    // Direction from E of the tangent point after turning clockwise by `theta`: the sampled
    // point whose direction makes the smallest signed angle with E → O.
    let tangent_direction = |theta: f64| {
        let (s, c) = theta.sin_cos();
        arc.iter()
            .map(|&(x, y)| {
                let (qx, qy) = (c * x + s * y, -s * x + c * y);
                wrap((qy - ey).atan2(qx - ex) - to_o)
            })
            .fold(f64::INFINITY, f64::min)
            + to_o
    };
    let angles = 900;
    let directions: Vec<f64> = (0..=angles)
        .map(|k| tangent_direction(k as f64 * d.range / angles as f64).to_degrees())
        .collect();
    let hi = directions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let lo = directions.iter().copied().fold(f64::INFINITY, f64::min);
    // The rotation check samples the as-exported polygon (chords 0.005 mm from the arc); the
    // tangent direction it sees differs by well under 0.01°.
    assert_near!(validator_turns().1, hi - lo, 0.01);
}
