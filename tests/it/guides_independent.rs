//! The cable length with round guides computed a second way, sharing no code with the rotation
//! check: the free lines are found by bisection on the polygon's support function (a brute-force
//! maximum over every vertex, no hull, no tangent walk), the pulley wrap is summed over the
//! vertices sorted by polar angle about their centroid, and the guide wraps come from the free
//! lines' directions. It must agree with the rotation check's curve to 1e-6 mm.

use std::f64::consts::{FRAC_PI_2, TAU};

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
    run
}

fn spec_text(
    method: &str,
    f: (f64, f64),
    e: (f64, f64),
    posts: Option<(f64, &str, f64, &str, f64)>,
) -> String {
    let pins = match posts {
        None => format!("  f: [{}, {}]\n  e: [{}, {}]\n", f.0, f.1, e.0, e.1),
        Some((d, wf, tf, we, te)) => format!(
            "  f: {{at: [{}, {}], diameter: {d}, wrap: {wf}, travel_deg: {tf}}}\n  e: {{at: [{}, {}], diameter: {d}, wrap: {we}, travel_deg: {te}}}\n",
            f.0, f.1, e.0, e.1
        ),
    };
    format!(
        "pulleygen: 1\nname: t\njoint: {{range_deg: 90, pulley_radius: 13}}\npins:\n{pins}arc_bc: {{l_oc: 36, dc: -0.09}}\nsolver: {{method: {method}, steps: 90}}\npart: {{cable: {{diameter: 1}}}}\n"
    )
}

/// Compares the rotation check's curve with the independent length at every checked angle.
fn compare(text: &str) -> Option<f64> {
    let spec = pulleygen::spec::parse(text, std::path::Path::new("t.yaml")).expect("valid spec");
    let d = spec.design;
    let a = pulleygen::analysis::analyse(spec);
    if !a.profile.satisfied() {
        return None;
    }
    let poly = a
        .outline
        .contour
        .flatten(a.validation.limits.chord_tolerance);
    let pts: Vec<(f64, f64)> = poly.points.iter().map(|p| (p.x, p.y)).collect();
    let post = |c: pulleygen::geom::Point2, g: Option<pulleygen::model::guide::Guide>| Post {
        centre: (c.x, c.y),
        rho: g.map_or(0.0, |g| g.wrap_radius),
        sense: g.map_or(1.0, |g| g.sense.sign()),
        travel: g.map_or(0.0, |g| g.travel),
    };
    let (f, e) = (post(d.f, d.guides.f), post(d.e, d.guides.e));
    let curve = &a.validation.rotation.curve;
    let base = length(&pts, f, e, 0.0);
    let mut worst: f64 = 0.0;
    for p in curve.iter().step_by(7) {
        let independent = length(&pts, f, e, p.angle) + d.r1 * p.angle - base;
        worst = worst.max((independent - p.error).abs());
    }
    Some(worst)
}

/// Point pins, the paper's optimum: the independent length is the rotation check's.
#[test]
fn point_pins_agree() {
    let worst = compare(&spec_text("paper", (-45.0, 2.0), (36.0, -20.0), None)).expect("solves");
    assert!(worst <= 1e-6, "{worst:e} mm");
}

/// Random pins near the paper's optimum, random post diameters, both methods and both wrap
/// senses at F (arriving +x and turning counter-clockwise, or arriving +y and turning
/// clockwise) and at E (leaving −y clockwise, or leaving +x counter-clockwise): the rotation
/// check agrees with the independent length to 1e-6 mm wherever the cable wraps.
#[test]
fn random_guided_designs_agree() {
    // A small linear congruential generator: the designs are reproducible and need no crate.
    let mut state: u64 = 12345;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut compared = 0;
    for k in 0..24 {
        let f = (-45.0 - 10.0 * next(), 2.0 + 6.0 * next() - 3.0);
        let e = (36.0 + 4.0 * next(), -20.0 - 8.0 * next());
        let d = 0.5 + 3.0 * next();
        let (wf, tf) = if k % 2 == 0 {
            ("ccw", 0.0)
        } else {
            ("cw", 90.0)
        };
        let (we, te) = if k % 4 < 2 {
            ("cw", -90.0)
        } else {
            ("ccw", 0.0)
        };
        let method = if k % 3 == 0 { "paper" } else { "envelope" };
        let text = spec_text(method, f, e, Some((d, wf, tf, we, te)));
        if let Some(worst) = compare(&text) {
            assert!(worst <= 1e-6, "{worst:e} mm for\n{text}");
            compared += 1;
        }
    }
    assert!(compared >= 12, "only {compared} designs solved");
}
