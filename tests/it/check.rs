//! `pulleygen check` and `build` on good and bad specs, through the real binary.

use crate::common::*;

#[test]
fn optimal_is_satisfied_with_the_papers_error() {
    let o = run_in(&root(), &["check", "configs/optimal.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("satisfied"), "{out}");
    // e_peak 0.113497387 mm: docs/method.md "Reference figures" (N = 450).
    assert!(out.contains("e_peak          +0.113497 mm"), "{out}");
    // Both methods on the same pins (envelope 0.08347 mm and E1 0.08346 mm:
    // docs/method.md#envelope-method, to the digits it gives), and the corner at B.
    for line in [
        "    paper     +0.113497 mm, outline radius 36.000 mm",
        "    envelope  +0.0834",
        "    E1        0.0834",
        "    so: the envelope method leaves 1.4× less error here",
        "warning [corners] corner at B: the outline turns 20.1°",
    ] {
        assert!(out.contains(line), "missing {line:?} in\n{out}");
    }
    // 0.136879149 mm at N = 90: docs/method.md "Reference figures".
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
    // The reference table at N = 90 (docs/method.md "Reference figures").
    assert_near!(v["e_peak"].as_f64().expect("num"), 0.136879149, 1e-8);
    assert_eq!(v["steps"].as_array().expect("steps").len(), 90);
    assert_eq!(v["arc_ab"].as_array().expect("arc_ab").len(), 90);
    assert_eq!(v["arc_bc"].as_array().expect("arc_bc").len(), 91);
    let first = &v["steps"][0];
    assert_near!(first["y"].as_f64().expect("y"), 27.618545429, 1e-8);
    let methods = &v["methods"];
    assert_near!(
        methods["paper"]["e_peak"].as_f64().expect("num"),
        0.136879149,
        1e-8
    );
    // The envelope method at N = 90: 0.08395 mm (docs/method.md#envelope-method, ±1e−4 mm).
    assert_near!(
        methods["envelope"]["e_peak"].as_f64().expect("num"),
        0.08395,
        1e-4
    );
    assert!(
        methods["advice"]
            .as_str()
            .expect("text")
            .contains("envelope")
    );
    let corners = &v["validation"]["figures"]["corners"];
    assert_eq!(corners["radius"], 2.0);
    assert_eq!(corners["applied"], false);
}

#[test]
fn rounded_corners_are_exported_and_checked() {
    let o = run_in(&root(), &["check", "--json", "configs/laser-kerf.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let corners = &v["validation"]["figures"]["corners"];
    assert_eq!(corners["applied"], true);
    // The reported error is the rounded outline's true one, which the sharp corner figures
    // predicted; the sharp outline's is the paper's (docs/method.md "Reference figures").
    let e_peak = v["e_peak"].as_f64().expect("num");
    let predicted = corners["rounded_e_peak"].as_f64().expect("num");
    assert_near!(e_peak, predicted, 1e-9);
    let sharp = corners["e_peak"].as_f64().expect("num");
    assert_near!(sharp, 0.113497387, 1e-8);
    // No independent figure exists for the rounded error; it is bounded instead. A fillet of
    // radius R in a corner that turns by φ shortens a cable wrapped over it by at most
    // 2R·tan(φ/2) − R·φ (two tangent lengths replaced by the arc), and by 0 when the cable
    // does not reach it. The error e(θ) = L(θ) − L(0) + r1·θ has both lengths shortened by
    // 0 … that much, so it moves by at most that much. φ is measured here from the report's
    // points: Arc BC's last chord against the chord of Arc AB 1 mm past B (which holds all of
    // the corner and a little of Arc AB's own turn, so the bound is conservative).
    let point = |p: &serde_json::Value| [p[0].as_f64().expect("x"), p[1].as_f64().expect("y")];
    let (bc, ab) = (
        v["arc_bc"].as_array().expect("arc_bc"),
        v["arc_ab"].as_array().expect("arc_ab"),
    );
    let (before, b) = (point(&bc[bc.len() - 2]), point(&bc[bc.len() - 1]));
    let far = ab
        .iter()
        .map(point)
        .position(|p| (p[0] - b[0]).hypot(p[1] - b[1]) > 1.0)
        .expect("Arc AB longer than 1 mm");
    let (p, q) = (point(&ab[far - 1]), point(&ab[far]));
    let heading = |from: [f64; 2], to: [f64; 2]| (to[1] - from[1]).atan2(to[0] - from[0]);
    let phi = (heading(p, q) - heading(before, b)).abs();
    let radius = corners["radius"].as_f64().expect("bend radius");
    let bound = 2.0 * radius * (phi / 2.0).tan() - radius * phi;
    assert!(
        (e_peak - sharp).abs() <= bound && e_peak != sharp,
        "rounded {e_peak} vs sharp {sharp}: beyond the fillet bound {bound} (φ = {}°)",
        phi.to_degrees()
    );
    let findings = v["validation"]["findings"].as_array().expect("findings");
    assert!(
        findings.iter().all(|f| f["severity"] == "info"),
        "{findings:#?}"
    );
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
    // build writes the report only, and says why.
    let o = run_in(
        dir.path(),
        &["build", "steep.yaml", "-o", "o", "--allow-invalid"],
    );
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("no part files written: the design is unsatisfied"),
        "{err}"
    );
    let written: Vec<_> = std::fs::read_dir(dir.path().join("o/optimal"))
        .expect("folder")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(written, ["report.json"]);
}

#[test]
fn build_writes_the_report_atomically_named_by_the_spec() {
    let dir = tempfile::tempdir().expect("tmp");
    let cfg = root().join("configs/optimal-n90.yaml");
    let o = run_in(
        dir.path(),
        &["build", cfg.to_str().expect("utf8"), "-o", "o"],
    );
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

#[test]
fn build_replaces_only_its_own_files_and_is_byte_identical() {
    let dir = tempfile::tempdir().expect("tmp");
    let cfg = root().join("configs/optimal.yaml");
    let cfg = cfg.to_str().expect("utf8");
    let folder = dir.path().join("o/optimal");
    std::fs::create_dir_all(&folder).expect("mkdir");
    std::fs::write(folder.join("notes.txt"), "mine").expect("write");
    assert_eq!(
        run_in(dir.path(), &["build", cfg, "-o", "o"]).status.code(),
        Some(0)
    );
    let first: Vec<_> = files_under(&folder)
        .into_iter()
        .map(|f| (f.clone(), std::fs::read(folder.join(&f)).expect("read")))
        .collect();
    assert_eq!(
        run_in(dir.path(), &["build", cfg, "-o", "o"]).status.code(),
        Some(0)
    );
    for (f, bytes) in &first {
        assert_eq!(
            &std::fs::read(folder.join(f)).expect("read"),
            bytes,
            "{} changed",
            f.display()
        );
    }
    assert_eq!(
        std::fs::read_to_string(folder.join("notes.txt")).expect("kept"),
        "mine"
    );
    assert!(first.len() >= 2, "{first:?}");
}

/// Every spec under tests/bad/ exits 2 for `check` and `build`, naming the file, the key path
/// and location where it has them, and `build` writes nothing.
#[test]
fn bad_spec_corpus_exits_2_naming_file_key_and_location_and_writes_nothing() {
    let specs = corpus("tests/bad", "yaml");
    assert!(specs.len() >= 40, "only {} bad specs", specs.len());
    let dir = tempfile::tempdir().expect("tmp");
    for spec in specs {
        let needles = expectations(&spec);
        assert!(
            !needles.is_empty(),
            "{} has no # expect: line",
            spec.display()
        );
        let name = spec
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        let arg = spec.to_str().expect("utf8");
        for args in [vec!["check", arg], vec!["build", arg, "-o", "out"]] {
            let o = run_in(dir.path(), &args);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{name} ({}): {err}", args[0]);
            assert!(
                err.contains(&name),
                "{name} ({}) does not name the file: {err}",
                args[0]
            );
            for n in &needles {
                assert!(
                    err.contains(n.as_str()),
                    "{name} ({}): {n:?} missing in: {err}",
                    args[0]
                );
            }
            assert!(o.stdout.is_empty(), "{name}: printed to stdout");
            assert!(
                !dir.path().join("out").exists(),
                "{name}: build wrote output"
            );
        }
    }
}

/// Every search spec under tests/bad-search/ exits 2 for `optimize`, naming the file and the
/// key, and writes nothing.
#[test]
fn bad_search_corpus_exits_2_and_writes_nothing() {
    let specs = corpus("tests/bad-search", "yaml");
    assert!(specs.len() >= 10, "only {} bad search specs", specs.len());
    let dir = tempfile::tempdir().expect("tmp");
    for spec in specs {
        let needles = expectations(&spec);
        let name = spec
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        let o = run_in(
            dir.path(),
            &["optimize", spec.to_str().expect("utf8"), "-o", "out"],
        );
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(&name), "{name} does not name the file: {err}");
        for n in &needles {
            assert!(err.contains(n.as_str()), "{name}: {n:?} missing in: {err}");
        }
        assert!(
            !dir.path().join("out").exists(),
            "{name}: optimize wrote output"
        );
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
    assert!(
        stderr(&o).contains("missing.yaml: cannot read"),
        "{}",
        stderr(&o)
    );
}

/// An unreadable input names the OS error once: the error chain (`{:#}`) prints each cause once,
/// so no message repeats its source. (A folder is refused before any read, without an OS error:
/// tests/it/inputs.rs.)
#[test]
fn os_errors_are_printed_once() {
    let dir = tempfile::tempdir().expect("tmp");
    let cases: [(&[&str], &str); 3] = [
        (
            &["check", "missing.yaml"],
            "missing.yaml: cannot read the spec: ",
        ),
        (
            &["optimize", "missing.yaml", "-o", "out"],
            "missing.yaml: cannot read the spec: ",
        ),
        (
            &["diff", "missing.json", "missing.json"],
            "missing.json: cannot read: ",
        ),
    ];
    for (args, message) in cases {
        let o = run_in(dir.path(), args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(message),
            "{args:?}: {message:?} missing in: {err}"
        );
        assert_eq!(err.matches("(os error").count(), 1, "{args:?}: {err}");
    }
}

#[test]
fn every_config_loads() {
    for entry in std::fs::read_dir(root().join("configs")).expect("configs") {
        let path = entry.expect("entry").path();
        let name = path
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        if !name.ends_with(".yaml") || name.contains("search") || name.starts_with("robot-") {
            continue;
        }
        pulleygen::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn null_means_none_and_absent_means_default() {
    let kerf = pulleygen::spec::load(&root().join("configs/laser-kerf.yaml")).expect("loads");
    assert_eq!(kerf.part.bore_d_flat, None);
    assert_eq!(kerf.part.set_screw_diameter, None);
    assert_eq!(kerf.part.kerf, 0.15);
    let optimal = pulleygen::spec::load(&root().join("configs/optimal.yaml")).expect("loads");
    assert_eq!(optimal.part.bore_d_flat, Some(0.5));
    assert_eq!(optimal.part.set_screw_diameter, Some(3.0));
}
