//! Where the commands write: never outside `-o` (names that would climb out, absolute names,
//! names with a newline or markup are refused at load, nothing written).

use crate::common::{files_under, optimal_with, root, run_in, stderr};
use std::path::{Path, PathBuf};

/// A robot of two joints whose one passing is configs/arm3/shoulder-elbow.yaml, its first
/// joint called `joint`; written into `dir` with the passing's spec beside it.
fn two_joint_robot(dir: &Path, joint: &str) -> PathBuf {
    let passing = root().join("configs/arm3/shoulder-elbow.yaml");
    std::fs::copy(passing, dir.join("shoulder-elbow.yaml")).expect("copy");
    let quoted = format!("{joint:?}");
    let text = format!(
        "pulleygen: 1\nrobot: r2\njoints:\n  - {{name: {quoted}, pulley_radius: 13, range_deg: 90}}\n  - {{name: elbow, pulley_radius: 10, range_deg: 90}}\ncables:\n  - {{drives: elbow}}\npassings:\n  - {{joint: {quoted}, cable: elbow, spec: shoulder-elbow.yaml}}\n"
    );
    let path = dir.join("robot.yaml");
    std::fs::write(&path, text).expect("write");
    path
}

#[test]
fn names_that_would_leave_the_output_folder_are_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().expect("tmp");
    let abs = dir.path().join("abs/dir/sh");
    for joint in [
        "../../escape/sh",
        abs.to_str().expect("utf8"),
        "sh\n<b>x</b>",
        ".hidden",
    ] {
        two_joint_robot(dir.path(), joint);
        let o = run_in(dir.path(), &["robot", "robot.yaml", "-o", "out/x"]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{joint:?}: {err}");
        for needle in [
            "robot.yaml: ",
            "line 4 column 12: joints[0].name = ",
            &format!("{joint:?}"),
            "expected 1 to 100 of [A-Za-z0-9._-], not starting with '.' (it names the passing folders",
        ] {
            assert!(
                err.contains(needle),
                "{joint:?}: {needle:?} missing in {err}"
            );
        }
        let files = files_under(dir.path());
        assert_eq!(
            files,
            [
                PathBuf::from("robot.yaml"),
                PathBuf::from("shoulder-elbow.yaml")
            ],
            "{joint:?} wrote something"
        );
    }
    // A design's name follows the same rule.
    let spec = optimal_with("name: optimal", "name: \"../escape\"");
    std::fs::write(dir.path().join("s.yaml"), spec).expect("write");
    let o = run_in(dir.path(), &["build", "s.yaml", "-o", "out"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("name = \"../escape\": expected 1 to 100 of"),
        "{err}"
    );
    assert!(!dir.path().join("out").exists() && !dir.path().join("escape").exists());
}
