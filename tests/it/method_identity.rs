//! The running error of the paper's method recomputed from the profile's geometry alone.
//!
//! Summing equations 7, 10, 11 and 20 over steps 1..n telescopes (docs/method.md "Error
//! figures", the running error as a sum of lengths): with P_k^(o) the body-frame contacts
//! (P_0^(o) = B) and Q_n the E-side contact,
//!
//! e_t(n) = r1·n·Δθ + |F P_n| − |F B| + Σ_{k=1..n} |P_k^(o) P_{k−1}^(o)| + |Q_n E| − |C E| − S_{j_n}.
//!
//! Only y_n and j_n are taken from the solver; Arc BC, its cumulated chords, the rotations and
//! every length are computed here with their own code. When Arc BC is a circle about O (dc = 0,
//! Θ = 90°) and E is straight below C, the E side has a closed form: the rotation by Δθ maps
//! the Arc BC points onto their neighbours, so j_n = n, |Q_n E| = |C E| and
//! S_n = n·2·l_OC·sin(Δθ/2).

use crate::common::*;
use pulleygen::{Design, SolverOptions, profile};

type P = (f64, f64);

fn rot_cw(p: P, a: f64) -> P {
    (
        a.cos() * p.0 + a.sin() * p.1,
        -a.sin() * p.0 + a.cos() * p.1,
    )
}

fn rot_ccw(p: P, a: f64) -> P {
    rot_cw(p, -a)
}

fn dist(a: P, b: P) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Arc BC points R_0 (C) … R_N (B) of the radius law r(β) = l_OC + dc·β_deg, and their
/// cumulated chords S_m (equation 9).
fn arc_bc(d: &Design, n: usize) -> (Vec<P>, Vec<f64>) {
    let points: Vec<P> = (0..=n)
        .map(|m| {
            let beta = m as f64 * std::f64::consts::FRAC_PI_2 / n as f64;
            let r = d.l_oc + d.dc * beta.to_degrees();
            if m == n {
                (0.0, r)
            } else {
                (r * beta.cos(), r * beta.sin())
            }
        })
        .collect();
    let mut s = vec![0.0];
    for w in points.windows(2) {
        s.push(s.last().expect("S_0") + dist(w[0], w[1]));
    }
    (points, s)
}

/// e_t(n) for every step, from the identity above, with the solver's y_n and j_n.
fn running_error(d: &Design, p: &profile::Profile) -> Vec<f64> {
    let n_steps = p.options.steps;
    let dtheta = d.range / n_steps as f64;
    let (bc, s) = arc_bc(d, n_steps);
    let (f, e) = ((d.f.x, d.f.y), (d.e.x, d.e.y));
    let (c, b) = (bc[0], bc[n_steps]);
    let mut wrapped = 0.0;
    let mut previous = b;
    p.steps
        .iter()
        .map(|step| {
            let angle = step.n as f64 * dtheta;
            let contact = (0.0, step.y);
            let body = rot_ccw(contact, angle);
            wrapped += dist(body, previous);
            previous = body;
            let q = rot_cw(bc[step.q_index], angle);
            d.r1 * angle + dist(f, contact) - dist(f, b) + wrapped + dist(q, e)
                - dist(c, e)
                - s[step.q_index]
        })
        .collect()
}

/// The signed value of largest magnitude among the e_n (differences of the running error) and
/// the running e_t (docs/method.md "Error figures").
fn e_peak(running: &[f64]) -> f64 {
    let mut candidates = running.to_vec();
    candidates.extend(running.windows(2).map(|w| w[1] - w[0]));
    candidates.push(running[0]);
    candidates
        .into_iter()
        .max_by(|a, b| a.abs().total_cmp(&b.abs()))
        .expect("steps")
}

fn solve(design: &Design, steps: usize) -> profile::Profile {
    let p = profile::solve(
        design,
        &SolverOptions {
            steps,
            ..SolverOptions::default()
        },
    );
    assert!(p.satisfied(), "{:?}", p.summary);
    p
}

/// The identity on the paper's optimum, whose e_peak the reference table gives
/// (docs/method.md "Reference figures": 0.136879149 mm at N = 90, 0.113497387 mm at N = 450).
#[test]
fn running_error_is_the_sum_of_lengths_on_the_paper_optimum() {
    for (steps, cited) in [(90, 0.136879149), (450, 0.113497387)] {
        let d = Design::paper_optimum();
        let p = solve(&d, steps);
        let running = running_error(&d, &p);
        for (step, e_t) in p.steps.iter().zip(&running) {
            assert_near!(step.e_t, *e_t, 1e-9);
        }
        assert_near!(p.summary.errors.e_peak, e_peak(&running), 1e-9);
        assert_near!(e_peak(&running), cited, 1e-9);
    }
}

/// Arc BC a circle about O: the E side in closed form, and the error peak derived from it.
#[test]
fn circle_arc_bc_error_from_the_closed_form() {
    let d = Design {
        dc: 0.0,
        ..Design::paper_optimum()
    };
    let steps = 90;
    let p = solve(&d, steps);
    let dtheta = d.range / steps as f64;
    let (f, b) = ((d.f.x, d.f.y), (0.0, d.l_oc));
    let chord = 2.0 * d.l_oc * (dtheta / 2.0).sin();
    let mut wrapped = 0.0;
    let mut previous = b;
    let mut running = Vec::new();
    for step in &p.steps {
        assert_eq!(
            step.q_index, step.n,
            "the E contact moves one point per step"
        );
        let angle = step.n as f64 * dtheta;
        let body = rot_ccw((0.0, step.y), angle);
        wrapped += dist(body, previous);
        previous = body;
        let e_t =
            d.r1 * angle + dist(f, (0.0, step.y)) - dist(f, b) + wrapped - step.n as f64 * chord;
        assert_near!(step.e_t, e_t, 1e-9);
        running.push(e_t);
    }
    assert_near!(p.summary.errors.e_peak, e_peak(&running), 1e-9);
}
