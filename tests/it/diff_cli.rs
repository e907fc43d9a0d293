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
