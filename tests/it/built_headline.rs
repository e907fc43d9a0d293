//! The headline figure is the built part's: `e_peak_built`, the true error of the exported
//! outline for a cable of the spec's minimum bend radius, and the part's overall radius.

use crate::common::*;
use pulleygen::analysis::analyse;

/// For every pulley config: the sharp export's `e_peak_built` is the rotation check of the same
/// outline exported rounded to the bend radius (`part.round_corners`), laid by that analysis's
/// own validation, and the rounded export's `e_peak_built` is the same figure.
#[test]
fn e_peak_built_is_the_rotation_check_of_the_outline_rounded_to_the_bend_radius() {
    for path in pulley_configs() {
        let spec = pulleygen::spec::load(&path).expect("loads");
        let sharp = analyse(spec.clone());
        if !sharp.profile.satisfied() {
            continue;
        }
        let mut rounded_spec = spec;
        rounded_spec.part.round_corners = true;
        let rounded = analyse(rounded_spec);
        let name = path.display();
        let built = sharp.validation.figures.corners.built_peak();
        let again = rounded.validation.figures.corners.built_peak();
        let (Some((built, _)), Some((again, _))) = (built, again) else {
            panic!("{name}: the outline could not be rounded");
        };
        assert!(rounded.outline.rounded_to.is_some(), "{name}");
        let exported = rounded.validation.rotation.peak.error;
        assert_near!(built, exported, 1e-12);
        assert_near!(again, exported, 1e-12);
    }
}

/// report.json carries `e_peak_built` beside the ideal cable's `e_peak`, which stays the paper's
/// 0.113497 mm for the paper's optimum, and the part's overall radius: for a convex outline
/// the flange is the pitch outline offset out by the flange height, so its largest radius is
/// the outline's largest (l_oc = 36 mm on Arc CD) plus the height (3 mm).
#[test]
fn report_json_has_the_built_figure_and_the_overall_radius() {
    let dir = tempfile::tempdir().expect("tmp");
    let o = run_in(
        dir.path(),
        &[
            "check",
            root().join("configs/optimal.yaml").to_str().expect("utf8"),
            "--json",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_near!(r["e_peak"].as_f64().expect("e_peak"), 0.113497, 5e-7);
    let built = r["e_peak_built"].as_f64().expect("e_peak_built");
    // Rounding the corners moves the outline inward where the cable wraps: the error changes,
    // but by far less than the paper's figure itself.
    assert!((built - 0.113497).abs() < 0.05, "{built}");
    assert!(
        r["e_peak_built_source"]
            .as_str()
            .expect("source")
            .contains("bend radius 2.000 mm")
    );
    let outline_max = r["outline"]
        .as_array()
        .expect("outline")
        .iter()
        .map(|p| p[0].as_f64().expect("x").hypot(p[1].as_f64().expect("y")))
        .fold(0.0, f64::max);
    assert_near!(outline_max, 36.0, 1e-9);
    assert_near!(
        r["part"]["overall_radius"].as_f64().expect("radius"),
        36.0 + 3.0,
        1e-6
    );
    let b: Vec<f64> = r["part"]["bounds"]
        .as_array()
        .expect("bounds")
        .iter()
        .map(|v| v.as_f64().expect("num"))
        .collect();
    // Arc CD is centred on O and spans the lower right, so the flange reaches y = −39 and x = 39.
    assert_near!(b[1], -39.0, 1e-6);
    assert_near!(b[2], 39.0, 1e-6);
}

/// `--no-budget` leaves the Monte Carlo out: no `tolerance` section, no "as built" line; and a
/// build that writes neither report nor drawing does not make it either.
#[test]
fn the_budget_can_be_skipped() {
    let dir = tempfile::tempdir().expect("tmp");
    let cfg = root().join("configs/optimal.yaml");
    let cfg = cfg.to_str().expect("utf8");
    let json = run_in(dir.path(), &["check", cfg, "--json", "--no-budget"]);
    let r: serde_json::Value = serde_json::from_str(&stdout(&json)).expect("json");
    assert!(r.get("tolerance").is_none());
    let with = run_in(dir.path(), &["check", cfg, "--json"]);
    let r: serde_json::Value = serde_json::from_str(&stdout(&with)).expect("json");
    assert!(r.get("tolerance").is_some());
    let text = run_in(dir.path(), &["check", cfg, "--no-budget"]);
    assert!(!stdout(&text).contains("as built"), "{}", stdout(&text));
    let dxf = run_in(dir.path(), &["build", cfg, "-o", "o", "--format", "dxf"]);
    assert_eq!(dxf.status.code(), Some(0), "{}", stderr(&dxf));
    assert!(!stderr(&dxf).contains("as built"), "{}", stderr(&dxf));
    let all = run_in(dir.path(), &["build", cfg, "-o", "o"]);
    assert!(stderr(&all).contains("as built"), "{}", stderr(&all));
}
