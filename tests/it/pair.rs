//! An antagonistic pair checked by a length computation of its real geometry that shares
//! nothing with the program's transform or its rotation check: `pulleygen check --json
//! configs/pair.yaml` gives both exported outlines in the part's frame and both cables' pins;
//! here the pulley is turned clockwise by θ, the taut cable is the boundary chain of the convex
//! hull of the turned outline and the two pins (on the pulley's right for the first cable, which
//! runs F → over the top → E clockwise; on its left for the partner, which runs the other way),
//! and the error is the route's change less r1·θ (first cable, shortened by the joint pulley's
//! lengthening) or plus it (partner).

use crate::common::{self, assert_near, root, run_in, stdout};
use serde_json::Value;

type P = (f64, f64);

fn cross(o: P, a: P, b: P) -> f64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

/// Convex hull, counter-clockwise (Andrew's monotone chain).
fn hull(mut pts: Vec<P>) -> Vec<P> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut h: Vec<P> = Vec::new();
    for pass in [pts.clone(), pts.into_iter().rev().collect()] {
        let floor = h.len();
        for p in pass {
            while h.len() >= floor + 2 && cross(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
                h.pop();
            }
            h.push(p);
        }
        h.pop();
    }
    h
}

/// Length of the counter-clockwise boundary chain of hull(body ∪ {from, to}) from `from` to
/// `to`: the taut cable with the body on its left.
fn chain(body: &[P], from: P, to: P) -> f64 {
    let mut pts = body.to_vec();
    pts.extend([from, to]);
    let h = hull(pts);
    let at = |q: P| {
        h.iter()
            .position(|&p| p == q)
            .expect("the pin is on the hull")
    };
    let (mut k, end) = (at(from), at(to));
    let mut len = 0.0;
    while k != end {
        let (a, b) = (h[k], h[(k + 1) % h.len()]);
        len += ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        k = (k + 1) % h.len();
    }
    len
}

fn turned_cw(body: &[P], t: f64) -> Vec<P> {
    let (s, c) = t.sin_cos();
    body.iter()
        .map(|&(x, y)| (c * x + s * y, -s * x + c * y))
        .collect()
}

fn points(v: &Value) -> Vec<P> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|p| (p[0].as_f64().expect("x"), p[1].as_f64().expect("y")))
        .collect()
}

fn pin(v: &Value) -> P {
    (v[0].as_f64().expect("x"), v[1].as_f64().expect("y"))
}

/// The largest |error| over `samples` + 1 angles of a route over [0, Θ]: `sign` = +1 when the
/// joint pulley lengthens the cable (the groove must shorten it), −1 when it shortens it.
fn peak(route: impl Fn(f64) -> f64, r1: f64, range: f64, sign: f64, samples: usize) -> f64 {
    let l0 = route(0.0);
    (0..=samples)
        .map(|k| {
            let t = range * k as f64 / samples as f64;
            route(t) - l0 + sign * r1 * t
        })
        .fold(0.0f64, |m, e| if e.abs() > m.abs() { e } else { m })
}

/// What the tests read from a pair's report: r1, Θ, the check's sampling (10 angles per solver
/// step) and the partner groove's outline and pins.
struct Partner {
    r1: f64,
    range: f64,
    samples: usize,
    outline: Vec<P>,
    f: P,
    e: P,
}

impl Partner {
    fn of(r: &Value) -> Partner {
        let partner = &r["partner"];
        Partner {
            r1: r["spec"]["pulley_radius"].as_f64().expect("r1"),
            range: r["spec"]["range_deg"].as_f64().expect("range").to_radians(),
            samples: 10 * r["spec"]["steps"].as_u64().expect("N") as usize,
            outline: points(&partner["outline"]),
            f: pin(&partner["pins"]["f"]),
            e: pin(&partner["pins"]["e"]),
        }
    }

    /// The error peak of `outline` on the partner's cable (which the joint pulley shortens),
    /// over `samples` + 1 angles.
    fn peak_of(&self, outline: &[P], samples: usize) -> f64 {
        let route = |t| chain(&turned_cw(outline, t), self.f, self.e);
        peak(route, self.r1, self.range, -1.0, samples)
    }
}

fn report() -> Value {
    report_of(&root().join("configs/pair.yaml"))
}

fn report_of(cfg: &std::path::Path) -> Value {
    let dir = tempfile::tempdir().expect("tmp");
    let o = run_in(
        dir.path(),
        &["check", "--json", cfg.to_str().expect("utf8")],
    );
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("json")
}

/// Partner pins that are not the first cable's mirrored: the partner's own standard problem,
/// turned and mirrored, still gives its real geometry's error (−0.169 mm for these pins, the
/// same to 1e-6 by both computations).
#[test]
fn a_partner_with_its_own_pins_is_its_own_standard_problem() {
    let dir = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(root().join("configs/pair.yaml"))
        .expect("pair.yaml")
        .replace(
            "    f: [45, -16]\n    e: [-35, -40]",
            "    f: [50, -12]\n    e: [-30, -42]",
        );
    assert!(text.contains("[50, -12]"));
    let cfg = dir.path().join("own.yaml");
    std::fs::write(&cfg, text).expect("write");
    let r = report_of(&cfg);
    let partner = &r["partner"];
    assert_eq!(
        partner["standard_pins"]["f"],
        serde_json::json!([-50.0, -12.0])
    );
    let p = Partner::of(&r);
    let second = p.peak_of(&p.outline, p.samples);
    eprintln!("own partner pins: e_peak {second:+.6} mm");
    assert_near!(
        second,
        partner["e_peak"].as_f64().expect("partner e_peak"),
        1e-6
    );
    // These pins are no optimum: what matters is that the two computations agree.
    assert!(second.abs() > 0.01, "partner e_peak {second}");
}

#[test]
fn both_grooves_of_the_pair_turn_within_a_hundredth_of_a_millimetre() {
    let r = report();
    let p = Partner::of(&r);
    let (r1, range) = (p.r1, p.range);
    let one = points(&r["outline"]);
    let (f, e) = (pin(&r["spec"]["f"]), pin(&r["spec"]["e"]));
    let first = peak(
        |t| chain(&turned_cw(&one, t), e, f),
        r1,
        range,
        1.0,
        p.samples,
    );
    let second = p.peak_of(&p.outline, p.samples);
    let partner = &r["partner"];
    assert!(first.abs() <= 0.01, "first cable e_peak {first}");
    assert!(second.abs() <= 0.01, "partner e_peak {second}");
    // The program's figures are the same curves.
    assert_near!(
        first,
        r["validation"]["rotation"]["peak"]["error"]
            .as_f64()
            .expect("e"),
        1e-6
    );
    assert_near!(
        second,
        partner["e_peak"].as_f64().expect("partner e_peak"),
        1e-6
    );
    // A plain mirror of the first outline is not the partner's groove, nor is the mirror of
    // the first outline turned the other way.
    let mirror = |b: Vec<P>| -> Vec<P> { b.into_iter().map(|(x, y)| (-x, y)).collect() };
    let plain_outline = mirror(one.clone());
    let plain = p.peak_of(&plain_outline, 90);
    let ccw = p.peak_of(&mirror(turned_cw(&one, -range)), 90);
    eprintln!(
        "e_peak: first {first:+.6}, partner {second:+.6}, plain mirror {plain:+.3}, turned ccw {ccw:+.3} mm"
    );
    assert!(plain.abs() > 1.0, "a plain mirror leaves only {plain} mm");
    assert!(ccw.abs() > 1.0, "the other turn leaves only {ccw} mm");
}

/// With the default partner pins (the first cable's mirrored) the partner's groove is the first
/// outline turned clockwise by Θ and mirrored: the same polygon, vertex for vertex.
#[test]
fn the_default_partner_groove_is_the_first_turned_by_the_range_and_mirrored() {
    let r = report();
    let range = r["spec"]["range_deg"].as_f64().expect("range").to_radians();
    let one = points(&r["outline"]);
    let two = points(&r["partner"]["outline"]);
    assert_eq!(one.len(), two.len());
    let expected: Vec<P> = turned_cw(&one, range)
        .into_iter()
        .map(|(x, y)| (-x, y))
        .collect();
    for q in &two {
        let nearest = expected
            .iter()
            .map(|p| ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-9,
            "partner vertex {q:?} is {nearest} mm from the turned mirror"
        );
    }
}
