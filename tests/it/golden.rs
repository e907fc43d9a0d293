//! Golden files: every case under tests/golden/<case>/ is configs/<case>.yaml built afresh and
//! compared with the committed files by geometry (`pulleygen::diff`; the STEP as a B-rep: faces by
//! type, box, volume, edges), with tolerances.
//! `PULLEYGEN_BLESS=1 cargo test --release --test it golden::` rewrites them; a missing golden file
//! fails instead of being created silently.

use crate::common::*;
use std::path::Path;

/// Tolerance per kind: report numbers, DXF/STL geometry (mm), SVG (parsed as f32, mm).
fn tolerance(file: &Path) -> f64 {
    match file.extension().and_then(|e| e.to_str()) {
        Some("json") => 1e-9,
        Some("svg") => 1e-3,
        _ => 1e-6,
    }
}

fn bless() -> bool {
    std::env::var_os("PULLEYGEN_BLESS").is_some_and(|v| v == "1")
}

fn check_case(case: &str) -> Vec<String> {
    let golden = root().join("tests/golden").join(case);
    let config = root().join("configs").join(format!("{case}.yaml"));
    let tmp = tempfile::tempdir().expect("tmp");
    let o = run_in(
        tmp.path(),
        &["build", config.to_str().expect("utf8"), "-o", "."],
    );
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{case}: build failed: {}",
        stderr(&o)
    );
    let built_dir = tmp.path().join(case);
    let built = files_under(&built_dir);
    let mut problems = Vec::new();
    if bless() {
        std::fs::create_dir_all(&golden).expect("golden dir");
        for f in files_under(&golden) {
            std::fs::remove_file(golden.join(f)).expect("remove old golden");
        }
        for f in &built {
            std::fs::copy(built_dir.join(f), golden.join(f)).expect("bless");
        }
        return problems;
    }
    let expected = files_under(&golden);
    if expected.is_empty() {
        problems.push(format!(
            "{case}: no golden files in {} (run PULLEYGEN_BLESS=1 cargo test --release --test it golden::)",
            golden.display()
        ));
    }
    for f in &expected {
        if !built.contains(f) {
            problems.push(format!("{case}: build no longer writes {}", f.display()));
        }
    }
    for f in &built {
        if !expected.contains(f) {
            problems.push(format!(
                "{case}: {} has no golden file (bless to add it)",
                f.display()
            ));
            continue;
        }
        match pulleygen::diff::compare(&golden.join(f), &built_dir.join(f), tolerance(f)) {
            Ok(d) if d.within_tolerance() => {}
            Ok(d) => problems.push(format!(
                "{case}/{}: {}",
                f.display(),
                d.differences.join("; ")
            )),
            Err(e) => problems.push(format!("{case}/{}: {e}", f.display())),
        }
    }
    problems
}

#[test]
fn golden_cases_match() {
    let mut cases: Vec<String> = std::fs::read_dir(root().join("tests/golden"))
        .expect("tests/golden exists")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    cases.sort();
    assert!(
        cases.len() >= 2,
        "expected at least two golden cases, found {cases:?}"
    );
    let problems: Vec<String> = cases.iter().flat_map(|c| check_case(c)).collect();
    assert!(
        problems.is_empty(),
        "golden differences:\n{}",
        problems.join("\n")
    );
}
