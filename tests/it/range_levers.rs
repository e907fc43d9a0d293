//! The range levers (docs/method.md#range-levers): the belt ratio, the home angle and the Arc BC
//! span, each checked against what it must mean physically rather than against the program's
//! own output.

use crate::common::*;
use pulleygen::analysis;
use pulleygen::spec;
use std::f64::consts::FRAC_PI_2;
use std::path::Path;

fn analyse(text: &str) -> analysis::Analysis {
    let spec = spec::parse(text, Path::new("test.yaml")).expect("valid spec");
    analysis::analyse(spec)
}

fn envelope_optimal() -> String {
    std::fs::read_to_string(root().join("configs/envelope-optimal.yaml")).expect("config")
}

/// A belt of ratio k makes the pulley turn kΘ while the joint pulley pays out r1·Θ, i.e. r1/k
/// per radian of the pulley: the pulley's problem is exactly the 1:1 problem with range kΘ and
/// joint pulley radius r1/k. Θ = 180°, k = 20/40 against Θ = 90°, r1 = 26, 1:1 (k·Θ and r1/k
/// are exact in binary, so the two error curves must agree to the bit).
#[test]
fn a_belt_ratio_is_the_one_to_one_problem_of_the_pulleys_turn() {
    let base = envelope_optimal();
    let belted = base
        .replace("range_deg: 90", "range_deg: 180\n  belt: {joint_teeth: 20}")
        .replace("hub: {teeth: 20,", "hub: {teeth: 40,");
    let direct = base
        .replace("pulley_radius: 13", "pulley_radius: 26")
        .replace("hub: {teeth: 20,", "hub: {teeth: 40,");
    assert_ne!(belted, base, "the edit took");
    let (a, b) = (analyse(&belted), analyse(&direct));
    assert_eq!(a.spec.design.ratio, 0.5);
    assert_eq!(a.spec.design.turn(), FRAC_PI_2);
    let (ca, cb) = (&a.validation.rotation.curve, &b.validation.rotation.curve);
    assert_eq!(ca.len(), cb.len());
    for (p, q) in ca.iter().zip(cb) {
        assert_eq!(p.angle, q.angle);
        assert_eq!(p.error, q.error);
    }
    assert_eq!(a.profile.arc_ab, b.profile.arc_ab);
    // The uncompensated change is the joint's r1·Θ = 13·π, the same as 26·π/2.
    let change = 13.0 * std::f64::consts::PI;
    let fig = pulleygen::report::DerivedFigures::new(&a.spec, &a.profile, &a.reported.errors);
    assert_near!(fig.uncompensated_change, change, 1e-12);
}

/// `joint.home_deg` only relabels: the report's step angles run from home to home + Θ (the
/// joint's angles), and every figure is that of the same spec without it.
#[test]
fn the_home_angle_labels_the_joint_and_changes_no_figure() {
    let base = envelope_optimal();
    let homed = base.replace(
        "upper_pulley_radius: 15",
        "upper_pulley_radius: 15\n  home_deg: -45",
    );
    let dir = tempfile::tempdir().expect("tmp");
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).expect("write");
        p
    };
    let json = |p: &Path| {
        let out = run_in(dir.path(), &["check", "--json", p.to_str().expect("utf-8")]);
        serde_json::from_str::<serde_json::Value>(&stdout(&out)).expect("json")
    };
    let (with, without) = (
        json(&write("homed.yaml", &homed)),
        json(&write("base.yaml", &base)),
    );
    let steps = with["steps"].as_array().expect("steps");
    let first = steps.first().expect("a step")["angle_deg"]
        .as_f64()
        .expect("angle");
    let last = steps.last().expect("a step")["angle_deg"]
        .as_f64()
        .expect("angle");
    assert_near!(first, -45.0 + 90.0 / 450.0, 1e-9);
    assert_near!(last, 45.0, 1e-9);
    assert_eq!(with["e_peak"], without["e_peak"]);
    assert_eq!(
        with["validation"]["rotation"],
        without["validation"]["rotation"]
    );
    assert_eq!(with["spec"]["joint"]["home_deg"].as_f64(), Some(-45.0));
    assert!(
        without["spec"].get("joint").is_none(),
        "the paper's joint adds no section"
    );
}

/// Arc BC with `span_deg`: R(β) = (l_OC + dc·β_deg)·(cos β, sin β) for β in [0, span], so B is at
/// polar angle span with radius l_OC + dc·span.
#[test]
fn the_span_places_b() {
    let text = envelope_optimal()
        .replace("range_deg: 90", "range_deg: 120")
        .replace("  dc: -0.03", "  dc: -0.03\n  span_deg: 120");
    let a = analyse(&text);
    let arc = &a.profile.arc_bc;
    let b = arc.b();
    assert_near!(b.y.atan2(b.x).to_degrees(), 120.0, 1e-9);
    assert_near!(b.coords.norm(), 35.0 - 0.03 * 120.0, 1e-9);
    for (m, p) in arc.points.iter().enumerate() {
        let beta = 120f64.to_radians() * m as f64 / (arc.points.len() - 1) as f64;
        assert_near!(p.y.atan2(p.x), beta, 1e-12);
        assert_near!(p.coords.norm(), 35.0 - 0.03 * beta.to_degrees(), 1e-9);
    }
}

/// Two concentric arcs over a 120° joint (docs/method.md#two-concentric-arcs): with dc = 0 and an
/// Arc BC spanning the range, p_E = R at every angle and the F lines at R − r1 cancel r1 exactly
/// while both contacts stay on their arcs, so the true error is only the polygon's (chord
/// tolerance 0.005 mm) and the part validates. A 90° span on the same pins cannot hold the E
/// contact over 120°, and the error is then far larger.
#[test]
fn a_span_as_wide_as_the_range_compensates_a_120_degree_joint() {
    let text = envelope_optimal()
        .replace("range_deg: 90", "range_deg: 120")
        .replace("f: [-45, -16]", "f: [-30, -40]")
        .replace("e: {y: -40}", "e: {y: -25}")
        .replace("l_oc: 35", "l_oc: 36")
        .replace("  dc: -0.03", "  dc: 0\n  span_deg: 120");
    let a = analyse(&text);
    assert!(a.passed(), "{:?}", a.validation.findings());
    assert!(
        a.reported.errors.e_peak.abs() < 0.001,
        "{}",
        a.reported.errors.e_peak
    );
    let narrow = analyse(&text.replace("span_deg: 120", "span_deg: 90"));
    assert!(
        narrow.reported.errors.e_peak.abs() > 10.0 * a.reported.errors.e_peak.abs(),
        "{} vs {}",
        narrow.reported.errors.e_peak,
        a.reported.errors.e_peak
    );
}

/// A search over `span_deg` (one small stage): the table gains the span column after r1, every
/// row carries one of the grid's spans, and the winner's spec (best.yaml) gives, when checked,
/// the e_peak the table ranked it by. A table without a span keeps its seven parameter columns
/// (configs/*-search.yaml, compared byte for byte by the golden and search tests).
#[test]
fn a_search_can_vary_the_span() {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = dir.path().join("span-search.yaml");
    let text =
        std::fs::read_to_string(root().join("configs/range/120-1to1-points.yaml")).expect("config");
    let head = text.split("search:").next().expect("base");
    let search = "search:
  stages:
    - name: spans
      steps: 450
      grid:
        fx: -30
        fy: -40
        ey: -25
        l_oc: 36
        dc: 0
        span_deg: {range: [100, 120], step: 10}
      filter:
        satisfied: true
      rank: e_peak
      keep: all
";
    std::fs::write(&spec, format!("{head}{search}")).expect("write");
    let out = run_in(dir.path(), &["optimize", "span-search.yaml", "-o", "out"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let folder = dir.path().join("out/range-120-1to1-points");
    let csv = std::fs::read_to_string(folder.join("stage-1.csv")).expect("csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    assert_eq!(
        &header[..8],
        ["fx", "fy", "ex", "ey", "l_oc", "dc", "r1", "span_deg"]
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let spans: Vec<&str> = rows.iter().map(|r| r[7]).collect();
    assert_eq!(spans, ["100", "110", "120"]);
    let e_peak_col = header.iter().position(|h| *h == "e_peak").expect("e_peak");
    let best = rows
        .iter()
        .min_by(|a, b| {
            let v = |r: &Vec<&str>| r[e_peak_col].parse::<f64>().expect("number").abs();
            v(a).total_cmp(&v(b))
        })
        .expect("a row");
    let best_yaml = std::fs::read_to_string(folder.join("best.yaml")).expect("best.yaml");
    assert!(
        best_yaml.contains(&format!("span_deg: {}", best[7])),
        "{best_yaml}"
    );
    let checked = run_in(&folder, &["check", "--json", "best.yaml"]);
    let report: serde_json::Value = serde_json::from_str(&stdout(&checked)).expect("json");
    let table: f64 = best[e_peak_col].parse().expect("number");
    assert_near!(report["e_peak"].as_f64().expect("e_peak"), table, 1e-9);
}
