//! The cable length with round guides computed a second way, sharing no code with the rotation
//! check: the free lines are found by bisection on the polygon's support function (a brute-force
//! maximum over every vertex, no hull, no tangent walk), the pulley wrap is summed over the
//! vertices sorted by polar angle about their centroid, and the guide wraps come from the free
//! lines' directions. It must agree with the rotation check's curve to 1e-6 mm.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A guide circle in the fixed frame (ρ = 0: a point pin).
#[derive(Clone, Copy, Debug)]
pub struct Post {
    pub centre: (f64, f64),
    pub rho: f64,
    /// +1 counter-clockwise, −1 clockwise.
    pub sense: f64,
    /// Far-side run direction (radians).
    pub travel: f64,
}

fn turn_ccw((x, y): (f64, f64), a: f64) -> (f64, f64) {
    (x * a.cos() - y * a.sin(), x * a.sin() + y * a.cos())
}

/// max over vertices of ν(ψ)·v, ν = (−sin ψ, cos ψ).
fn support(poly: &[(f64, f64)], psi: f64) -> (f64, usize) {
    let (nx, ny) = (-psi.sin(), psi.cos());
    let mut best = (f64::NEG_INFINITY, 0);
    for (k, &(x, y)) in poly.iter().enumerate() {
        let h = nx * x + ny * y;
        if h > best.0 {
            best = (h, k);
        }
    }
    best
}

fn bisect(mut lo: f64, mut hi: f64, g: impl Fn(f64) -> f64) -> f64 {
    let glo = g(lo);
    assert!(glo * g(hi) <= 0.0, "no sign change on [{lo}, {hi}]");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (g(mid) > 0.0) == (glo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Turn from `from` to `to` in `sense`, in [−π/2, 3π/2).
fn wrap_turn(from: f64, to: f64, sense: f64) -> f64 {
    let mut a = sense * (to - from);
    while a < -FRAC_PI_2 {
        a += TAU;
    }
    while a >= 3.0 * FRAC_PI_2 {
        a -= TAU;
    }
    a
}

/// Cable length (up to the fixed runs' constant) with the pulley turned clockwise by `theta`:
/// the frame (pins, far-side directions) turned counter-clockwise by θ about the body.
pub fn length(poly: &[(f64, f64)], f: Post, e: Post, theta: f64) -> f64 {
    let n = poly.len() as f64;
    let centroid = poly
        .iter()
        .fold((0.0, 0.0), |s, p| (s.0 + p.0 / n, s.1 + p.1 / n));
    let pf = turn_ccw(f.centre, theta);
    let pe = turn_ccw(e.centre, theta);
    let arm = |p: (f64, f64), psi: f64, post: Post| {
        -psi.sin() * p.0 + psi.cos() * p.1 - post.sense * post.rho
    };
    // F line: direction ψ from the guide towards the pulley, the pulley on its right.
    let a_f = (centroid.1 - pf.1).atan2(centroid.0 - pf.0);
    let psi_f = bisect(a_f, a_f + FRAC_PI_2, |psi| {
        support(poly, psi).0 - arm(pf, psi, f)
    });
    // E line: from the pulley towards guide E.
    let a_e = (pe.1 - centroid.1).atan2(pe.0 - centroid.0);
    let psi_e = bisect(a_e - FRAC_PI_2, a_e, |psi| {
        support(poly, psi).0 - arm(pe, psi, e)
    });
    let xf = poly[support(poly, psi_f).1];
    let xe = poly[support(poly, psi_e).1];
    let touch = |p: (f64, f64), post: Post, psi: f64| {
        let s = post.sense * post.rho;
        (p.0 + s * psi.sin(), p.1 - s * psi.cos())
    };
    let tf = touch(pf, f, psi_f);
    let te = touch(pe, e, psi_e);
    let d = |a: (f64, f64), b: (f64, f64)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
    let guide_wrap = |post: Post, from: f64, to: f64| {
        if post.rho > 0.0 {
            post.rho * wrap_turn(from, to, post.sense)
        } else {
            0.0
        }
    };
    guide_wrap(f, f.travel + theta, psi_f)
        + d(tf, xf)
        + clockwise_chain(poly, centroid, xf, xe)
        + d(xe, te)
        + guide_wrap(e, psi_e, e.travel + theta)
}

/// Boundary length going clockwise from vertex `a` to vertex `b` of the convex polygon, with the
/// vertices ordered by polar angle about `centroid`.
fn clockwise_chain(poly: &[(f64, f64)], centroid: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let angle = |p: &(f64, f64)| (p.1 - centroid.1).atan2(p.0 - centroid.0);
    let mut sorted: Vec<(f64, f64)> = poly.to_vec();
    sorted.sort_by(|p, q| angle(q).total_cmp(&angle(p))); // decreasing angle: clockwise
    sorted.dedup();
    let ia = sorted.iter().position(|&p| p == a).expect("a is a vertex");
    let ib = sorted.iter().position(|&p| p == b).expect("b is a vertex");
    let m = sorted.len();
    let mut k = ia;
    let mut run = 0.0;
    while k != ib {
        let next = (k + 1) % m;
        let (p, q) = (sorted[k], sorted[next]);
        run += ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt();
        k = next;
    }
    let _ = PI;
    run
}
