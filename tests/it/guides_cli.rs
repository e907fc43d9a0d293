//! Round guides through the real binary: the guided configs build and pass, and the guided
//! designs that cannot work (tests/bad-guides/: a cable that lifts off a post, a post wrapped on
//! the wrong side, a roller that reaches into the pulley) exit 1 with the finding that says why
//! (`# expect: …` lines) and without what follows from it (`# absent: …` lines).

use crate::common::{corpus, expectations, root};
use std::path::Path;
use std::process::Command;

fn check(spec: &Path) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_pulleygen"))
        .arg("check")
        .arg(spec)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr),
    )
}

#[test]
fn impossible_guides_exit_1_and_say_why() {
    let specs = corpus("tests/bad-guides", "yaml");
    assert!(specs.len() >= 3, "{specs:?}");
    for spec in specs {
        let text = std::fs::read_to_string(&spec).expect("reads");
        let expected = expectations(&spec);
        assert!(
            !expected.is_empty(),
            "{} states no expectation",
            spec.display()
        );
        let (code, out) = check(&spec);
        assert_eq!(code, 1, "{}: {out}", spec.display());
        for words in &expected {
            assert!(
                out.contains(words.as_str()),
                "{}: {words:?} missing in:\n{out}",
                spec.display()
            );
        }
        // `# absent: …`: what follows from the cause and must not be listed beside it.
        for words in text.lines().filter_map(|l| l.strip_prefix("# absent: ")) {
            assert!(
                !out.contains(words),
                "{}: {words:?} printed in:\n{out}",
                spec.display()
            );
        }
        assert!(
            !out.contains("()"),
            "{}: an empty () in:\n{out}",
            spec.display()
        );
    }
}

#[test]
fn posts_optimal_passes_with_both_posts_wrapped() {
    let (code, out) = check(&root().join("configs/posts-optimal.yaml"));
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("validation      passed"), "{out}");
    // Issue 11's bar for 3 mm posts: rotation-checked |e_peak| ≤ 0.005 mm (goal 0.002).
    let e_peak: f64 = out
        .lines()
        .find_map(|l| {
            let rest = l.trim().strip_prefix("e_peak ")?;
            rest.split_whitespace().next()?.parse().ok()
        })
        .expect("an e_peak line");
    assert!(e_peak.abs() <= 0.005, "{e_peak}");
}
