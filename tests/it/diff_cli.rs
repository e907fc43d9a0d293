//! `pulleygen diff A B [--tol MM]` through the real binary in a temporary folder: exit 0 on
//! equal files, 1 with a message naming what differs, 2 on unreadable files, mismatched kinds
//! or a bad tolerance.

use crate::common::*;
use std::path::Path;

fn golden(file: &str) -> String {
    root()
        .join("tests/golden/optimal")
        .join(file)
        .to_string_lossy()
        .into_owned()
}

fn diff(dir: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let mut all = vec!["diff"];
    all.extend_from_slice(args);
    let o = run_in(dir, &all);
    (o.status.code(), stdout(&o), stderr(&o))
}

#[test]
fn equal_files_exit_0() {
    let dir = tempfile::tempdir().expect("tmp");
    for file in ["report.json", "optimal.stl", "optimal.dxf", "optimal.svg"] {
        let copy = dir.path().join(file);
        std::fs::copy(golden(file), &copy).expect("copy");
        let (code, out, err) = diff(dir.path(), &[&golden(file), file]);
        assert_eq!(code, Some(0), "{file}: {out}{err}");
        assert!(out.starts_with("same within 0.000001"), "{file}: {out}");
    }
}

#[test]
fn a_changed_number_exits_1_and_is_named() {
    let dir = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(golden("report.json")).expect("golden");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("json");
    let e = v["e_peak"].as_f64().expect("e_peak");
    v["e_peak"] = (e + 1e-4).into();
    std::fs::write(dir.path().join("b.json"), v.to_string()).expect("write");
    let (code, out, err) = diff(dir.path(), &[&golden("report.json"), "b.json"]);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.contains("differ beyond 0.000001:"), "{out}");
    assert!(out.contains("  e_peak: "), "{out}");
    // A tolerance above the change accepts it.
    let (code, out, _) = diff(
        dir.path(),
        &[&golden("report.json"), "b.json", "--tol", "0.001"],
    );
    assert_eq!(code, Some(0), "{out}");
}

#[test]
fn a_moved_svg_shape_exits_1_and_is_named() {
    let dir = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(golden("optimal.svg")).expect("golden");
    std::fs::write(
        dir.path().join("b.svg"),
        text.replacen(
            "</svg>",
            "<line x1=\"0\" y1=\"0\" x2=\"1\" y2=\"1\"/></svg>",
            1,
        ),
    )
    .expect("write");
    let (code, out, err) = diff(dir.path(), &[&golden("optimal.svg"), "b.svg"]);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.contains("shapes"), "{out}");
}

#[test]
fn unreadable_and_mismatched_files_exit_2() {
    let dir = tempfile::tempdir().expect("tmp");
    let (code, _, err) = diff(dir.path(), &[&golden("report.json"), "missing.json"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("missing.json: cannot read"), "{err}");
    // The OS error is printed once, as the cause.
    assert_eq!(err.matches("os error").count(), 1, "{err}");
    let (code, _, err) = diff(
        dir.path(),
        &[&golden("report.json"), &golden("optimal.stl")],
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("not files of one known kind"), "{err}");
    std::fs::write(dir.path().join("bad.stl"), "not an stl").expect("write");
    let (code, _, err) = diff(dir.path(), &[&golden("optimal.stl"), "bad.stl"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("bad.stl: not a valid STL file"), "{err}");
    let (code, _, err) = diff(
        dir.path(),
        &[&golden("report.json"), &golden("report.json"), "--tol=-1"],
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--tol -1"), "{err}");
}

/// The STEP of `config` built into `dir/out` (`out/<name>/<name>.step`).
fn built_step(dir: &Path, config: &str, out: &str) -> String {
    let cfg = root().join(config);
    let o = run_in(
        dir,
        &[
            "build",
            &cfg.to_string_lossy(),
            "-o",
            out,
            "--format",
            "step",
        ],
    );
    assert!(o.status.success(), "{config}: {}", stderr(&o));
    let name = Path::new(config)
        .file_stem()
        .expect("a config file")
        .to_string_lossy()
        .into_owned();
    format!("{out}/{name}/{name}.step")
}

/// Two builds of configs/optimal.yaml give the same solid (largest difference 0, also under
/// the `.STP` name); against configs/range-120.yaml the faces and the box are named; a
/// truncated file is a located error.
#[test]
fn step_files_compare_by_geometry() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = built_step(dir.path(), "configs/optimal.yaml", "a");
    let b = built_step(dir.path(), "configs/optimal.yaml", "b");
    let wide = built_step(dir.path(), "configs/range-120.yaml", "c");
    let (code, out, err) = diff(dir.path(), &[&a, &b]);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(
        out.starts_with("same within 0.000001 (largest difference 0.000e0)"),
        "{out}"
    );
    std::fs::copy(dir.path().join(&a), dir.path().join("COPY.STP")).expect("copy");
    let (code, out, err) = diff(dir.path(), &[&a, "COPY.STP"]);
    assert_eq!(code, Some(0), "{out}{err}");
    let (code, out, err) = diff(dir.path(), &[&a, &wide]);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.contains("differ beyond 0.000001:"), "{out}");
    assert!(out.contains("B-spline faces"), "{out}");
    assert!(out.contains("  bounding boxes differ by "), "{out}");
    assert!(out.contains("  largest edge distance "), "{out}");
    let text = std::fs::read_to_string(dir.path().join(&a)).expect("step");
    std::fs::write(dir.path().join("cut.step"), &text[..text.len() / 3]).expect("write");
    let (code, _, err) = diff(dir.path(), &[&a, "cut.step"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("cut.step: not a valid STEP file: #"), "{err}");
    assert!(err.contains("truncated?"), "{err}");
}
