//! Spool pulleys (configs/laws/, docs/laws.md) through the binary: every config passes, and its
//! report.json agrees with a recomputation from the exported outline and guide S alone, with
//! the energy the spring stores, and with the target within the stated error; bad spool specs
//! are refused with their key and location.

use crate::common::*;
use serde_json::Value;
use std::path::Path;

fn report(path: &Path) -> Value {
    let dir = tempfile::tempdir().expect("tmp");
    let o = run_in(
        dir.path(),
        &["check", "--json", path.to_str().expect("utf8")],
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}: {}",
        path.display(),
        stderr(&o)
    );
    serde_json::from_slice(&o.stdout).expect("JSON")
}

fn xy(v: &Value) -> [f64; 2] {
    [v[0].as_f64().expect("x"), v[1].as_f64().expect("y")]
}

/// The cable from an eyelet at `s` over the counter-clockwise convex outline `poly`, anchored
/// at `anchor`: the vertex every other vertex lies right of, seen from `s`, and the outline's
/// edges summed from the anchor counter-clockwise to it; and the line's distance from O.
fn cable(poly: &[[f64; 2]], anchor: usize, s: [f64; 2]) -> (f64, f64) {
    let n = poly.len();
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let sub = |a: [f64; 2], b: [f64; 2]| [a[0] - b[0], a[1] - b[1]];
    let norm = |a: [f64; 2]| a[0].hypot(a[1]);
    let mut best: Option<usize> = None;
    for i in 0..n {
        let d = sub(poly[i], s);
        let all_right = poly
            .iter()
            .all(|w| cross(d, sub(*w, s)) <= 1e-9 * norm(d) * norm(sub(*w, s)));
        let farther = best.is_none_or(|b| norm(d) > norm(sub(poly[b], s)));
        if all_right && farther {
            best = Some(i);
        }
    }
    let contact = best.expect("a tangent vertex");
    let (mut wound, mut k) = (0.0, anchor);
    while k != contact {
        wound += norm(sub(poly[(k + 1) % n], poly[k]));
        k = (k + 1) % n;
    }
    let free = sub(poly[contact], s);
    (norm(free) + wound, cross(free, poly[contact]) / norm(free))
}

/// S at θ in the body frame: turned counter-clockwise by θ.
fn turned(s: [f64; 2], theta_deg: f64) -> [f64; 2] {
    let (sin, cos) = theta_deg.to_radians().sin_cos();
    [cos * s[0] - sin * s[1], sin * s[0] + cos * s[1]]
}

#[test]
fn every_law_config_agrees_with_its_outline_and_its_spring() {
    let configs = corpus("configs/laws", "yaml");
    assert!(configs.len() >= 3, "{configs:?}");
    for path in configs {
        let r = report(&path);
        let name = path.display().to_string();
        assert_eq!(r["passed"], true, "{name}");
        let law = &r["law"];
        let poly: Vec<[f64; 2]> = (r["outline"]["points"].as_array().expect("points"))
            .iter()
            .map(xy)
            .collect();
        let anchor_at = xy(&law["anchor"]);
        let anchor = poly
            .iter()
            .position(|p| *p == anchor_at)
            .expect("anchor vertex");
        let s = xy(&law["guide"]["at"]);
        let k = law["spring"]["stiffness_n_per_mm"].as_f64().expect("k");
        let x0 = law["spring"]["preload_n"].as_f64().expect("T0") / k;
        let curve = law["curve"].as_array().expect("curve");
        let (l0, _) = cable(&poly, anchor, s);
        let f = |row: &Value, key: &str| row[key].as_f64().expect(key);
        let mut worst: f64 = 0.0;
        for row in curve {
            let theta = f(row, "theta_deg");
            let (l, arm) = cable(&poly, anchor, turned(s, theta));
            let torque = k * (x0 + l - l0) * arm;
            let scale = f(&curve[curve.len() - 1], "length_mm");
            assert!(
                (f(row, "length_mm") - (l - l0)).abs() <= 1e-6 * scale,
                "{name} θ {theta}"
            );
            assert!(
                (f(row, "torque_nmm") - torque).abs() <= 1e-6 * torque,
                "{name} θ {theta}: {} vs {torque}",
                f(row, "torque_nmm")
            );
            worst = worst.max((torque - f(row, "target_nmm")).abs());
        }
        // The stated error is the largest over all the check's angles, these rows among them.
        let check = &r["check"];
        let stated = f(check, "torque_error_nmm");
        assert!(worst <= stated * (1.0 + 1e-6), "{name}: {worst} > {stated}");
        assert!(f(check, "torque_error_percent") <= 0.1, "{name}");
        // ∫ τ dθ (trapezoid over the rows) is the spring's energy change ½k(x² − x0²).
        let work: f64 = curve
            .windows(2)
            .map(|w| {
                let dt = (f(&w[1], "theta_deg") - f(&w[0], "theta_deg")).to_radians();
                0.5 * (f(&w[0], "torque_nmm") + f(&w[1], "torque_nmm")) * dt
            })
            .sum();
        let x = x0 + f(&curve[curve.len() - 1], "length_mm");
        let energy = 0.5 * k * (x * x - x0 * x0);
        assert!(
            (work - energy).abs() <= 1e-5 * energy,
            "{name}: {work} vs {energy}"
        );
    }
}

/// The gravity arm's target is m·g·a·sin(θ + 30°) with g = 9.80665 m/s²: its peak is at
/// θ = 60°, 0.5 · 9.80665 · 150 N·mm.
#[test]
fn the_gravity_arm_reports_its_target() {
    let r = report(&root().join("configs/laws/gravity-arm.yaml"));
    let peak = 0.5 * 9.80665 * 150.0;
    let check = &r["check"];
    assert!((check["target_peak_nmm"].as_f64().unwrap() - peak).abs() < 1e-9);
    assert!(r["outline"]["overall_radius"].as_f64().unwrap() <= 40.0);
    let row = &r["law"]["curve"][180];
    assert_eq!(row["theta_deg"].as_f64(), Some(60.0));
    assert!((row["target_nmm"].as_f64().unwrap() - peak).abs() < 1e-9);
}

/// A law no convex outline can give exits 1 and names the step and the constraint.
#[test]
fn an_infeasible_law_names_its_step() {
    let dir = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(root().join("configs/laws/gravity-arm.yaml")).unwrap();
    std::fs::write(
        dir.path().join("s.yaml"),
        text.replace("core_radius: 8", "core_radius: 12"),
    )
    .unwrap();
    let o = run_in(dir.path(), &["check", "s.yaml"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("core_radius 12.000 mm reaches the free line at θ = 120.000°"),
        "{out}"
    );
    assert!(out.contains("validation: FAILED"), "{out}");
}

/// Every spool spec under tests/bad-laws/ exits 2 for `check`, naming the file and its
/// `# expect:` lines.
#[test]
fn bad_spool_specs_name_their_key() {
    let specs = corpus("tests/bad-laws", "yaml");
    assert!(specs.len() >= 8, "only {}", specs.len());
    let dir = tempfile::tempdir().expect("tmp");
    for spec in specs {
        let needles = expectations(&spec);
        assert!(!needles.is_empty(), "{}", spec.display());
        let o = run_in(dir.path(), &["check", spec.to_str().unwrap()]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{}: {err}", spec.display());
        let name = spec.file_name().unwrap().to_string_lossy().into_owned();
        assert!(err.contains(&name), "{name}: {err}");
        for n in needles {
            assert!(err.contains(&n), "{name}: {n:?} missing in {err}");
        }
    }
}
