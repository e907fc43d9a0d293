//! `pulleygen robot`: the arm3 example builds, its coupling matrix holds the joint pulleys' r·Θ
//! before and each passing's own single-pulley figures after (`pulleygen check --json` of the
//! passing's spec, or of its search's best.yaml); the bad-robot corpus exits 2 (bad input) or
//! 1 (parts that collide on a shaft or take different bores) naming the file, the key, the line
//! and column.

use crate::common::{self, root, run_in, stderr, stdout};
use serde_json::Value;
use std::path::Path;

#[test]
fn bad_robots_exit_with_what_and_where() {
    let specs = common::corpus("tests/bad-robot", "yaml");
    assert!(specs.len() >= 8, "{specs:?}");
    for spec in specs {
        let name = spec
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        let dir = tempfile::tempdir().expect("tmp");
        let o = run_in(
            dir.path(),
            &["robot", spec.to_str().expect("utf8"), "-o", "out"],
        );
        let err = stderr(&o);
        let code = if name.starts_with(|c: char| c.is_ascii_digit()) {
            2
        } else {
            1
        };
        assert_eq!(o.status.code(), Some(code), "{name}: {err}");
        assert!(err.contains(&name), "{name} is not named: {err}");
        let needles = common::expectations(&spec);
        assert!(!needles.is_empty(), "{name} has no # expect: line");
        for n in needles {
            assert!(err.contains(&n), "{name}: {n:?} missing in: {err}");
        }
        if code == 2 {
            assert!(!dir.path().join("out").exists(), "{name}: wrote output");
        }
    }
}

/// `check --json` of `spec` (a pulley spec with `partner:`): (first e_peak, partner e_peak).
fn single(dir: &Path, spec: &Path) -> (f64, f64) {
    let o = run_in(dir, &["check", "--json", spec.to_str().expect("utf8")]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}: {}",
        spec.display(),
        stderr(&o)
    );
    let r: Value = serde_json::from_str(&stdout(&o)).expect("json");
    let first = r["validation"]["rotation"]["peak"]["error"]
        .as_f64()
        .expect("e_peak");
    (
        first,
        r["partner"]["e_peak"].as_f64().expect("partner e_peak"),
    )
}

/// The search's best set as a pulley spec with the default partner.
fn searched(dir: &Path, search: &Path) -> std::path::PathBuf {
    let o = run_in(
        dir,
        &["optimize", search.to_str().expect("utf8"), "-o", "opt"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let found = std::fs::read_dir(dir.join("opt"))
        .expect("opt")
        .map(|e| e.expect("entry").path().join("best.yaml"))
        .find(|p| p.exists())
        .expect("best.yaml");
    let with_partner = dir.join("best-pair.yaml");
    let text = std::fs::read_to_string(found).expect("best.yaml") + "partner: {}\n";
    std::fs::write(&with_partner, text).expect("write");
    with_partner
}

#[test]
fn arm3_builds_and_its_coupling_matches_the_single_pulleys() {
    let dir = tempfile::tempdir().expect("tmp");
    let robot = root().join("configs/robot-arm3.yaml");
    let o = run_in(
        dir.path(),
        &["robot", robot.to_str().expect("utf8"), "-o", "out"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = dir.path().join("out/arm3");
    let r: Value =
        serde_json::from_slice(&std::fs::read(out.join("robot.json")).expect("robot.json"))
            .expect("json");
    let c = &r["coupling"];
    let mut keys: Vec<&str> = c
        .as_object()
        .expect("object")
        .keys()
        .map(|k| k.as_str())
        .collect();
    keys.sort();
    assert_eq!(keys, ["after", "before", "cables", "joints"]);
    assert_eq!(
        c["joints"],
        serde_json::json!(["shoulder", "elbow", "wrist"])
    );
    assert_eq!(
        c["cables"],
        serde_json::json!(["elbow", "elbow partner", "wrist", "wrist partner"])
    );
    // Before: the circular case, r·Θ of the joint passed (robot-arm3.yaml: 13, 10 mm, 90°).
    let quarter = std::f64::consts::FRAC_PI_2;
    let (shoulder, elbow) = (13.0 * quarter, 10.0 * quarter);
    let before = [
        [Some(shoulder), None, Some(0.0)],
        [Some(-shoulder), None, Some(0.0)],
        [Some(shoulder), Some(elbow), None],
        [Some(-shoulder), Some(-elbow), None],
    ];
    for (row, want) in before.iter().enumerate() {
        for (j, w) in want.iter().enumerate() {
            let got = c["before"][row][j].as_f64();
            match (got, w) {
                (Some(g), Some(w)) => common::assert_near!(g, *w, 1e-12),
                (g, w) => assert_eq!(g, *w, "before[{row}][{j}]"),
            }
        }
    }
    // After: each passing's own figures.
    let arm3 = root().join("configs/arm3");
    let se = single(dir.path(), &arm3.join("shoulder-elbow.yaml"));
    let sw = single(
        dir.path(),
        &searched(dir.path(), &arm3.join("shoulder-wrist.yaml")),
    );
    let ew = single(dir.path(), &arm3.join("elbow-wrist.yaml"));
    let after = [
        (0, 0, se.0),
        (1, 0, se.1),
        (2, 0, sw.0),
        (3, 0, sw.1),
        (2, 1, ew.0),
        (3, 1, ew.1),
    ];
    for (row, j, want) in after {
        let got = c["after"][row][j].as_f64().expect("number");
        common::assert_near!(got, want, 1e-12);
        assert!(got.abs() <= 0.01, "after[{row}][{j}] = {got}");
    }
    assert!(c["after"][0][1].is_null() && c["after"][2][2].is_null());
    // The coupling angle of the wrist: both joints below over their ranges, worst of the pair.
    let wrist = &r["coupling_angles"][1];
    let want = (shoulder + elbow) / 8.0;
    common::assert_near!(
        wrist["before_deg"].as_f64().expect("deg"),
        want.to_degrees(),
        1e-9
    );
    let after_mm = sw.0.abs().max(sw.1.abs()) + ew.0.abs().max(ew.1.abs());
    common::assert_near!(
        wrist["after_deg"].as_f64().expect("deg"),
        (after_mm / 8.0).to_degrees(),
        1e-12
    );
    // Every part and both shafts were written.
    for part in ["shoulder-elbow", "shoulder-wrist", "elbow-wrist"] {
        for ext in ["stl", "dxf", "svg", "3mf", "step"] {
            assert!(
                out.join(part).join(format!("{part}.{ext}")).exists(),
                "{part}.{ext}"
            );
        }
    }
    for shaft in ["shoulder", "elbow"] {
        assert!(
            out.join("shafts").join(format!("{shaft}.stl")).exists(),
            "{shaft}.stl"
        );
    }
    assert!(out.join("robot.svg").exists());
}
