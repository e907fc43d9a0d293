//! The envelope method (`solver.method: envelope`) through the real binary: its configs check
//! and build, and the figures the report gives are the rotation-checked ones.

use crate::common::*;

fn report(config: &str) -> serde_json::Value {
    let o = run_in(&root(), &["check", "--json", config]);
    assert_eq!(o.status.code(), Some(0), "{config}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("json")
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("a number")
}

/// The paper's pins with the envelope method: 0.08347 mm (N = 450) against the paper method's
/// 0.11350, and E1 = 0.08346 mm, figures computed independently of
/// pulleygen (docs/method.md#envelope-method, tolerances 1e−4 mm on e_peak and 1e−3 mm on E1). E1 bounds the error of any
/// convex Arc AB on these pins from below.
#[test]
fn paper_pins_envelope_figures() {
    let v = report("configs/envelope-paper-pins.yaml");
    assert_eq!(v["status"], "satisfied");
    assert_near!(num(&v["e_peak"]), 0.08347, 1e-4);
    let e1 = num(&v["methods"]["e1"]);
    assert_near!(e1, 0.08346, 1e-3);
    assert!(
        num(&v["e_peak"]).abs() >= e1,
        "{} below E1 {e1}",
        v["e_peak"]
    );
    let rotation = &v["validation"]["rotation"]["peak"]["error"];
    assert_near!(num(&v["e_peak"]), num(rotation), 1e-12);
    assert_eq!(v["steps"].as_array().expect("steps").len(), 450);
    let out = stdout(&run_in(
        &root(),
        &["check", "configs/envelope-paper-pins.yaml"],
    ));
    assert!(out.contains("method envelope"), "{out}");
    assert!(out.contains("E1              0.083"), "{out}");
}

/// The search's winner meets the envelope method's goal (docs/method.md#envelope-method): |e_peak| ≤ 0.01 mm at
/// N = 450, outline radius ≤ 40 mm, |Ey| ≤ 40, and passes validation. No independent figure
/// exists for its e_peak: it is the rotation check's (not the design formula's), and it cannot
/// be below E1, the lower bound for any convex Arc AB on these pins.
#[test]
fn envelope_optimum_meets_the_goal() {
    let v = report("configs/envelope-optimal.yaml");
    assert_eq!(v["status"], "satisfied");
    let e_peak = num(&v["e_peak"]);
    assert!(e_peak.abs() <= 0.01, "{e_peak}");
    assert_near!(
        e_peak,
        num(&v["validation"]["rotation"]["peak"]["error"]),
        1e-12
    );
    assert!(
        e_peak.abs() >= num(&v["methods"]["e1"]),
        "{e_peak} below E1"
    );
    // Arc CD (radius l_oc) and Line DA lie inside Arc BC and Arc AB's reach.
    let radius = v["arc_ab"]
        .as_array()
        .expect("arc_ab")
        .iter()
        .chain(v["arc_bc"].as_array().expect("arc_bc"))
        .map(|p| num(&p[0]).hypot(num(&p[1])))
        .fold(0.0, f64::max);
    assert!(radius <= 40.0, "{radius}");
    assert!(num(&v["spec"]["e"][1]).abs() <= 40.0);
}

#[test]
fn envelope_builds_every_export() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cfg = root().join("configs/envelope-optimal.yaml");
    let o = run_in(
        dir.path(),
        &["build", cfg.to_str().expect("path"), "-o", "out"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for ext in ["dxf", "stl", "svg"] {
        let file = dir
            .path()
            .join(format!("out/envelope-optimal/envelope-optimal.{ext}"));
        assert!(file.is_file(), "{} missing; {}", file.display(), stdout(&o));
    }
    assert!(
        dir.path()
            .join("out/envelope-optimal/report.json")
            .is_file()
    );
}

/// Over a coarse grid of the paper's Table 1 ranges (Fy 0, 10; Fx −100 … −45 by 5; Ey −40 …
/// −10 by 10; l_OC 20, 30, 40; dc −0.2 … 0 by 0.05; N = 90), the envelope method's true error is
/// below the paper method's on nearly every set that method solves, and its best set is about
/// 0.012 mm: the properties docs/method.md#envelope-method states (about 328 of 336
/// sets, 98 %, on a grid it does not give; best about 0.012 mm). How many sets the paper's method solves has no
/// independent figure; only that it solves some is asserted.
#[test]
fn envelope_beats_the_paper_method_on_a_coarse_grid() {
    use pulleygen::analysis::compare::compare;
    use pulleygen::{Design, Point2, SolverOptions};
    use rayon::prelude::*;
    let span = |lo: f64, step: f64, n: usize| (0..n).map(move |k| lo + k as f64 * step);
    let mut sets = Vec::new();
    for fy in span(0.0, 10.0, 2) {
        for fx in span(-100.0, 5.0, 12) {
            for ey in span(-40.0, 10.0, 4) {
                for l_oc in span(20.0, 10.0, 3) {
                    for dc in span(-0.2, 0.05, 5) {
                        sets.push(Design {
                            f: Point2::new(fx, fy),
                            e: Point2::new(l_oc, ey),
                            l_oc,
                            dc,
                            ..Design::paper_optimum()
                        });
                    }
                }
            }
        }
    }
    let options = SolverOptions {
        steps: 90,
        ..SolverOptions::default()
    };
    let results: Vec<(f64, f64)> = sets
        .par_iter()
        .filter(|d| d.frame_problems().is_empty())
        .filter_map(|d| {
            let c = compare(d, &options, 0.005);
            Some((c.paper.e_peak?, c.envelope.e_peak?))
        })
        .collect();
    let solved = results.len();
    let beaten = results.iter().filter(|(p, e)| e.abs() < p.abs()).count();
    let best = results
        .iter()
        .map(|r| r.1.abs())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(sets.len(), 2 * 12 * 4 * 3 * 5, "the grid's size");
    assert!(solved > 0);
    assert!(
        beaten as f64 >= 0.95 * solved as f64,
        "{beaten} of {solved}"
    );
    assert_near!(best, 0.012, 1e-3);
}

/// 3 mm posts wrapped by a 1 mm cable, F (−30, −40), E at y −35, l_OC 37, dc 0, with the Arc BC
/// span equal to the range: the range frontier's 120° winner and the same pins at 100° and 110°.
/// The envelope's lines "through B" passed through (0, B_y) instead (sin(normal)·B_y for n·B),
/// which put a vertex at (0, B_y) where the outline turned right by 146.7° at 120°: each of the
/// three failed validation with a convexity error. Now each validates, with no vertex of the
/// outline near (0, B_y) unless B itself is there.
#[test]
fn posts_designs_with_spans_other_than_90_validate() {
    let dir = std::env::temp_dir().join(format!("pulleygen-span-posts-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for span in [100, 110, 120] {
        let text = format!(
            "pulleygen: 1\nname: posts-{span}\njoint: {{range_deg: {span}, pulley_radius: 13, \
             upper_pulley_radius: 15}}\npins:\n  f: {{at: [-30, -40], diameter: 3, wrap: ccw, \
             travel_deg: 0}}\n  e: {{y: -35, diameter: 3, wrap: cw, travel_deg: -90}}\n\
             arc_bc: {{l_oc: 37, dc: 0, span_deg: {span}}}\nsolver: {{method: envelope, steps: 450}}\n\
             part: {{cable: {{diameter: 1, min_bend_radius: 2}}}}\n"
        );
        let spec = dir.join(format!("posts-{span}.yaml"));
        std::fs::write(&spec, text).expect("spec");
        let o = run_in(
            &root(),
            &["check", "--json", "--no-budget", spec.to_str().unwrap()],
        );
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
        let errors: Vec<&serde_json::Value> = (v["validation"]["findings"].as_array().unwrap())
            .iter()
            .filter(|f| f["severity"] == "error")
            .collect();
        assert!(
            errors.is_empty() && o.status.success(),
            "span {span}: {errors:?}"
        );
        // B is at l_OC from O at the span's end, counter-clockwise from C on the +x axis.
        let b_y = 37.0 * (span as f64).to_radians().sin();
        let spurious = (v["arc_ab"].as_array().into_iter().flatten())
            .filter_map(|p| Some((p[0].as_f64()?, p[1].as_f64()?)))
            .any(|(x, y)| x.abs() < 1e-6 && (y - b_y).abs() < 1e-6);
        assert!(!spurious, "span {span}: a vertex at (0, {b_y:.3})");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
