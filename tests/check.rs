//! `pulleygen check` and `build` on good and bad specs, through the real binary.

mod common;
use common::*;

#[test]
fn optimal_is_satisfied_with_the_papers_error() {
    let o = run_in(&root(), &["check", "configs/optimal.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("satisfied"), "{out}");
    assert!(out.contains("e_peak          +0.113497 mm"), "{out}");
    let o = run_in(&root(), &["check", "configs/optimal-n90.yaml"]);
    assert!(stdout(&o).contains("+0.136879 mm"), "{}", stdout(&o));
}

#[test]
fn check_json_is_the_report() {
    let o = run_in(&root(), &["check", "--json", "configs/optimal-n90.yaml"]);
    assert_eq!(o.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["status"], "satisfied");
    assert!(v["failure"].is_null());
    assert!((v["e_peak"].as_f64().expect("num") - 0.136879149).abs() < 1e-8);
    assert_eq!(v["steps"].as_array().expect("steps").len(), 90);
    assert_eq!(v["arc_ab"].as_array().expect("arc_ab").len(), 90);
    assert_eq!(v["arc_bc"].as_array().expect("arc_bc").len(), 91);
    let first = &v["steps"][0];
    assert!((first["y"].as_f64().expect("y") - 27.618545429).abs() < 1e-8);
}

#[test]
fn unsatisfied_exits_1_and_names_step_and_constraint() {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = dir.path().join("steep.yaml");
    std::fs::write(&spec, optimal_with("dc: -0.09", "dc: -0.2")).expect("write");
    let o = run_in(dir.path(), &["check", "steep.yaml"]);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(out.contains("unsatisfied"), "{out}");
    assert!(out.contains("failed at step 1 of 450"), "{out}");
    assert!(out.contains("bounds"), "{out}");
    let o = run_in(dir.path(), &["check", "--json", "steep.yaml"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["failure"]["step"], 1);
    assert_eq!(v["failure"]["reason"], "bounds");
}

#[test]
fn build_writes_the_report_atomically_named_by_the_spec() {
    let dir = tempfile::tempdir().expect("tmp");
    let cfg = root().join("configs/optimal-n90.yaml");
    let o = run_in(dir.path(), &["build", cfg.to_str().expect("utf8"), "-o", "o"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report = dir.path().join("o/optimal-n90/report.json");
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&report).expect("report")).expect("json");
    assert_eq!(v["status"], "satisfied");
    // No temporary file is left behind.
    let left: Vec<_> = files_under(&dir.path().join("o"))
        .into_iter()
        .filter(|p| p.to_string_lossy().contains(".tmp"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// (description, spec text, strings the error must contain)
fn bad_specs() -> Vec<(&'static str, String, Vec<&'static str>)> {
    vec![
        ("version", optimal_with("pulleygen: 1", "pulleygen: 2"), vec!["pulleygen = 2", "line 3 column 12", "expected 1"]),
        ("unknown key", optimal_with("  dc: -0.09", "  dc: -0.09\n  dcc: 1"), vec!["arc_bc.dcc", "unknown field `dcc`", "line 15"]),
        ("duplicate key", optimal_with("  dc: -0.09", "  dc: -0.09\n  dc: 1"), vec!["duplicate mapping key", "dc", "line 15 column 3"]),
        ("missing key", optimal_with("  dc: -0.09", ""), vec!["arc_bc", "missing field `dc`"]),
        ("wrong type", optimal_with("  dc: -0.09", "  dc: steep"), vec!["arc_bc.dc", "line 14 column 7", "invalid floating point"]),
        ("nan", optimal_with("  dc: -0.09", "  dc: .nan"), vec!["arc_bc.dc = NaN", "line 14 column 7"]),
        ("infinity", optimal_with("l_oc: 36 ", "l_oc: .inf "), vec!["arc_bc.l_oc = inf", "line 13"]),
        ("steps 1", optimal_with("steps: 450", "steps: 1"), vec!["solver.steps = 1", "2..=100000"]),
        ("steps huge", optimal_with("steps: 450", "steps: 10000000000"), vec!["solver.steps = 10000000000"]),
        ("range 0", optimal_with("range_deg: 90", "range_deg: 0"), vec!["joint.range_deg = 0", "(0, 180]"]),
        ("range 181", optimal_with("range_deg: 90", "range_deg: 181"), vec!["joint.range_deg = 181"]),
        ("negative radius", optimal_with("pulley_radius: 13", "pulley_radius: -13"), vec!["joint.pulley_radius = -13"]),
        ("radius law turns negative", optimal_with("dc: -0.09", "dc: -0.5"), vec!["arc_bc.dc = -0.5", "r(90°)", "positive"]),
        ("pin F inside", optimal_with("f: [-45, 2]", "f: [-20, 2]"), vec!["pins.f", "outside the pulley", "line 10 column 6"]),
        ("pin E inside", optimal_with("e: [36, -20]", "e: [10, -20]"), vec!["pins.e", "outside the pulley"]),
        ("pin F on the wrong side", optimal_with("f: [-45, 2]", "f: [45, 2]"), vec!["pins.f", "Fx < 0"]),
        ("pin with three numbers", optimal_with("f: [-45, 2]", "f: [-45, 2, 3]"), vec!["pins.f", "invalid length 3"]),
        ("name with slash", optimal_with("name: optimal", "name: a/b"), vec!["name = \"a/b\"", "[A-Za-z0-9._-]"]),
        ("name with dots", optimal_with("name: optimal", "name: .."), vec!["name = \"..\""]),
        ("unknown method", optimal_with("method: paper", "method: magic"), vec!["solver.method", "unknown variant `magic`"]),
        ("unknown switch", optimal_with("unsolvable: clamp", "unsolvable: maybe"), vec!["solver.unsolvable", "maybe"]),
        ("tab indentation", optimal_with("  l_oc: 36", "\tl_oc: 36"), vec!["line 13"]),
        ("broken yaml", optimal_with("f: [-45, 2]", "f: [-45, 2"), vec!["line"]),
        ("groove narrower than cable", optimal_with("  unsolvable: clamp", "  unsolvable: clamp\npart:\n  cable: {diameter: 2}\n  groove: {width: 1.5}"), vec!["part.groove.width = 1.5", "line 22 column 19"]),
        ("bore larger than hub", optimal_with("  unsolvable: clamp", "  unsolvable: clamp\npart:\n  bore: {diameter: 12}"), vec!["part.bore.diameter = 12", "root diameter"]),
        ("empty", String::new(), vec!["empty"]),
    ]
}

#[test]
fn bad_specs_exit_2_naming_file_key_and_location_and_write_nothing() {
    let dir = tempfile::tempdir().expect("tmp");
    for (what, text, needles) in bad_specs() {
        let spec = dir.path().join("bad.yaml");
        std::fs::write(&spec, &text).expect("write");
        for cmd in ["check", "build"] {
            let o = run_in(dir.path(), &[cmd, "bad.yaml", "-o", "out"][..if cmd == "check" { 2 } else { 4 }]);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{what} ({cmd}): {err}");
            assert!(err.contains("bad.yaml"), "{what} ({cmd}) does not name the file: {err}");
            for n in &needles {
                assert!(err.contains(n), "{what} ({cmd}): {n:?} missing in: {err}");
            }
            assert!(!dir.path().join("out").exists(), "{what}: build wrote output");
        }
    }
}

#[test]
fn binary_and_missing_files_are_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("bin.yaml"), [0u8, 159, 146, 150, 255]).expect("write");
    let o = run_in(dir.path(), &["check", "bin.yaml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("bin.yaml: not UTF-8"), "{}", stderr(&o));
    let o = run_in(dir.path(), &["check", "missing.yaml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("missing.yaml: cannot read"), "{}", stderr(&o));
}

#[test]
fn every_config_loads() {
    for entry in std::fs::read_dir(root().join("configs")).expect("configs") {
        let path = entry.expect("entry").path();
        let name = path.file_name().expect("name").to_string_lossy().into_owned();
        if !name.ends_with(".yaml") || name.contains("search") {
            continue;
        }
        pulleygen::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
    }
}
