//! One finding per cause through the real binary: the designs of tests/bad-outlines/ fail
//! validation (exit 1) and `check` and `build` print the cause (`# expect: …` lines) without
//! what follows from it (`# absent: …` lines) or an empty "()"; `build --allow-invalid` draws
//! such a design with its failure ringed, and `build --format svg` without it says how to get
//! the drawing without pointing at a report.json it did not write.

use crate::common::*;

/// The lines of `text` after `prefix`.
fn marked<'a>(text: &'a str, prefix: &'a str) -> impl Iterator<Item = &'a str> {
    text.lines().filter_map(move |l| l.strip_prefix(prefix))
}

#[test]
fn failing_outlines_print_one_finding_per_cause() {
    let mut specs: Vec<_> = std::fs::read_dir(root().join("tests/bad-outlines"))
        .expect("tests/bad-outlines")
        .map(|e| e.expect("entry").path())
        .collect();
    specs.sort();
    assert!(!specs.is_empty());
    let dir = tempfile::tempdir().expect("tmp");
    for spec in specs {
        let text = std::fs::read_to_string(&spec).expect("reads");
        let arg = spec.to_str().expect("utf8");
        for args in [vec!["check", arg], vec!["build", arg, "-o", "out"]] {
            let o = run_in(dir.path(), &args);
            let out = stdout(&o) + &stderr(&o);
            assert_eq!(o.status.code(), Some(1), "{arg} ({}): {out}", args[0]);
            let expected: Vec<&str> = marked(&text, "# expect: ").collect();
            assert!(!expected.is_empty(), "{arg} states no expectation");
            for words in expected {
                assert!(
                    out.contains(words),
                    "{arg} ({}): {words:?} missing in:\n{out}",
                    args[0]
                );
            }
            for words in marked(&text, "# absent: ") {
                assert!(
                    !out.contains(words),
                    "{arg} ({}): {words:?} printed in:\n{out}",
                    args[0]
                );
            }
            assert!(
                !out.contains("()"),
                "{arg} ({}): an empty () in:\n{out}",
                args[0]
            );
        }
    }
}

/// A crossing outline cannot be made: `build` says the part error follows from the convexity
/// error; with --allow-invalid it writes the drawing with the crossing ringed and named.
#[test]
fn allow_invalid_draws_the_failed_design_with_its_failures_marked() {
    let spec = root().join("tests/bad-outlines/crossing.yaml");
    let arg = spec.to_str().expect("utf8");
    let dir = tempfile::tempdir().expect("tmp");
    let o = run_in(dir.path(), &["build", arg, "-o", "out", "--format", "svg"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("it follows from the convexity error above); --allow-invalid writes the drawing with the failures marked"),
        "{err}"
    );
    let said = err
        .lines()
        .find(|l| l.starts_with("no part files written"))
        .unwrap_or_else(|| panic!("no reason given: {err}"));
    assert!(
        !said.contains("report.json"),
        "no report.json was asked for: {said}"
    );
    let o = run_in(dir.path(), &["build", arg, "-o", "out", "--allow-invalid"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("the drawing is written with the failures marked"),
        "{err}"
    );
    let svg = std::fs::read_to_string(dir.path().join("out/range-120/range-120.svg"))
        .expect("the drawing is written");
    assert_eq!(
        svg.matches(r#"class="failure-mark""#).count(),
        1,
        "one cause, one ring"
    );
    assert!(svg.contains("error 1: convexity — the outline intersects itself"));
    assert!(!dir.path().join("out/range-120/range-120.stl").exists());
}
