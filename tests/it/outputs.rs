//! Where and how the commands write (src/export/write/): never outside `-o` (names that would
//! climb out, absolute names, names with a newline or markup are refused at load, nothing
//! written); a folder holds the previous set or the new one, never a mix, whenever the process
//! is killed (SIGKILL at every step of the write phase of build, optimize and robot, through
//! `PULLEYGEN_TEST_PAUSE_AT`); a signal during the write phase removes the staging folder and
//! exits 130 or 143; the next run removes what a killed one left; the previous run's own files
//! that the new one does not make are removed and named, the user's files kept.

use crate::common::{files_under, optimal_with, root, run_in, small_search, stderr};
use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStderr, Command, Stdio};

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

/// Every file under `dir` with its bytes, leftovers of pulleygen (`.pulleygen-*`) included.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    files_under(dir)
        .into_iter()
        .map(|f| {
            let bytes = std::fs::read(dir.join(&f)).expect("read");
            (f, bytes)
        })
        .collect()
}

/// Puts exactly `set` at `dir`.
fn restore(dir: &Path, set: &BTreeMap<PathBuf, Vec<u8>>) {
    let _ = std::fs::remove_dir_all(dir);
    for (f, bytes) in set {
        let path = dir.join(f);
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        std::fs::write(path, bytes).expect("write");
    }
}

/// Starts `pulleygen args` in `cwd`, to pause before write step `k`; gives the child and its
/// stderr's lines.
fn paused_at(
    cwd: &Path,
    args: &[&str],
    k: usize,
) -> (Child, std::io::Lines<BufReader<ChildStderr>>) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pulleygen"))
        .args(args)
        .current_dir(cwd)
        .env("PULLEYGEN_TEST_PAUSE_AT", k.to_string())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let lines = BufReader::new(child.stderr.take().expect("stderr")).lines();
    (child, lines)
}

/// Runs `args` in `cwd` paused before write step `k` and kills it there with SIGKILL; `None`
/// then, and the run's stderr when it ended before reaching step `k` (it has fewer steps).
fn kill_at(cwd: &Path, args: &[&str], k: usize) -> Option<String> {
    let (mut child, lines) = paused_at(cwd, args, k);
    let mut err = String::new();
    for line in lines {
        let line = line.expect("line");
        if line.starts_with("pulleygen: paused before write step") {
            child.kill().expect("SIGKILL");
            child.wait().expect("wait");
            return None;
        }
        err += &line;
        err.push('\n');
    }
    let status = child.wait().expect("wait");
    assert!(status.code().is_some_and(|c| c <= 1), "{err}");
    Some(err)
}

/// The leftovers of pulleygen in `out` (staging folders, temporary files).
fn leftovers(out: &Path) -> Vec<PathBuf> {
    files_under(out)
        .into_iter()
        .filter(|f| f.to_string_lossy().contains(".pulleygen-"))
        .collect()
}

/// Kills the run `new` (into `folder`, under `cwd/out`) at every step of its write phase over
/// the set `old` made: after each kill the folder holds exactly the old set or exactly the new
/// one; the next run removes what the killed one left.
fn killed_at_every_step(cwd: &Path, old: &[&str], new: &[&str], folder: &str) {
    let out = cwd.join("out");
    let dir = out.join(folder);
    let o = run_in(cwd, old);
    assert!(o.status.code().is_some_and(|c| c <= 1), "{}", stderr(&o));
    let old_set = snapshot(&dir);
    let o = run_in(cwd, new);
    assert!(o.status.code().is_some_and(|c| c <= 1), "{}", stderr(&o));
    let new_set = snapshot(&dir);
    assert_ne!(old_set, new_set, "the two runs must differ");
    let (mut olds, mut news) = (0, 0);
    for k in 1.. {
        restore(&dir, &old_set);
        if let Some(err) = kill_at(cwd, new, k) {
            // The run past the last step: it removed what the killed one left.
            assert!(k > 2, "{err}");
            assert!(
                err.contains("removed what interrupted runs left: "),
                "{err}"
            );
            assert_eq!(leftovers(&out), Vec::<PathBuf>::new());
            assert_eq!(snapshot(&dir), new_set, "the run not paused");
            break;
        }
        let now = snapshot(&dir);
        if now == old_set {
            olds += 1;
        } else if now == new_set {
            news += 1;
        } else {
            let names: Vec<_> = now.keys().collect();
            panic!("killed before write step {k}: {folder} holds a mix: {names:?}");
        }
    }
    assert!(olds > 0 && news > 0, "{olds} old, {news} new");
}

#[test]
fn a_build_killed_anywhere_in_its_write_leaves_the_old_set_or_the_new() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(
        dir.path().join("old.yaml"),
        optimal_with("l_oc: 36 ", "l_oc: 35.5 "),
    )
    .expect("write");
    let new = root().join("configs/optimal.yaml");
    let new = new.to_str().expect("utf8");
    killed_at_every_step(
        dir.path(),
        &["build", "old.yaml", "-o", "out", "--no-budget"],
        &["build", new, "-o", "out", "--no-budget"],
        "optimal",
    );
}

#[test]
fn a_robot_killed_anywhere_in_its_write_leaves_the_old_set_or_the_new() {
    let dir = tempfile::tempdir().expect("tmp");
    two_joint_robot(dir.path(), "shoulder");
    let passing = std::fs::read_to_string(dir.path().join("shoulder-elbow.yaml")).expect("read");
    let moved = passing.replace("f: [-45, -16]", "f: [-45, -17]");
    assert_ne!(moved, passing);
    std::fs::write(dir.path().join("shoulder-elbow-2.yaml"), moved).expect("write");
    let robot = std::fs::read_to_string(dir.path().join("robot.yaml")).expect("read");
    let moved = robot.replace("spec: shoulder-elbow.yaml", "spec: shoulder-elbow-2.yaml");
    std::fs::write(dir.path().join("robot-2.yaml"), moved).expect("write");
    killed_at_every_step(
        dir.path(),
        &["robot", "robot.yaml", "-o", "out"],
        &["robot", "robot-2.yaml", "-o", "out"],
        "r2",
    );
}

#[test]
fn a_search_killed_anywhere_in_its_write_leaves_the_old_set_or_the_new() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("old.yaml"), small_search("36")).expect("write");
    // Two stages: the new set has files the old one has not.
    let two = small_search("36")
        + "    - steps: 450\n      grid:\n        fx: {range: [-50, -45], step: 5}\n        fy: 2\n        ey: -20\n        l_oc: 36\n        dc: -0.09\n      rank: e_peak\n      keep: all\n";
    std::fs::write(dir.path().join("new.yaml"), two).expect("write");
    killed_at_every_step(
        dir.path(),
        &["optimize", "old.yaml", "-o", "out"],
        &["optimize", "new.yaml", "-o", "out"],
        "paper-search",
    );
}

/// Runs `args` paused before write step `k`, then sends it `signal` (`kill -s`); gives the exit
/// code and stderr.
fn signalled_at(cwd: &Path, args: &[&str], k: usize, signal: &str) -> (Option<i32>, String) {
    let (mut child, mut lines) = paused_at(cwd, args, k);
    let mut err = String::new();
    for line in lines.by_ref() {
        let line = line.expect("line");
        err += &line;
        err.push('\n');
        if line.starts_with("pulleygen: paused before write step") {
            let sent = Command::new("kill")
                .args(["-s", signal, &child.id().to_string()])
                .status()
                .expect("kill runs");
            assert!(sent.success());
            break;
        }
    }
    for line in lines {
        err += &line.expect("line");
        err.push('\n');
    }
    (child.wait().expect("wait").code(), err)
}

#[test]
fn a_signal_in_the_write_phase_keeps_the_old_set_and_leaves_nothing_behind() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(
        dir.path().join("old.yaml"),
        optimal_with("l_oc: 36 ", "l_oc: 35.5 "),
    )
    .expect("write");
    let o = run_in(
        dir.path(),
        &["build", "old.yaml", "-o", "out", "--no-budget"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = dir.path().join("out");
    let old_set = snapshot(&out);
    let new = root().join("configs/optimal.yaml");
    let args = [
        "build",
        new.to_str().expect("utf8"),
        "-o",
        "out",
        "--no-budget",
    ];
    // Step 3: two files staged; step 8: all seven staged, before the swap.
    for (k, signal, code) in [(3, "TERM", 143), (8, "INT", 130)] {
        let (got, err) = signalled_at(dir.path(), &args, k, signal);
        assert_eq!(got, Some(code), "SIG{signal} at step {k}: {err}");
        assert!(
            err.contains("pulleygen: error: interrupted before the new files were in place: out/optimal is as it was"),
            "{err}"
        );
        assert_eq!(snapshot(&out), old_set, "SIG{signal} at step {k}");
    }
}

#[test]
fn a_build_that_fails_removes_the_previous_part_files_and_keeps_the_users() {
    let dir = tempfile::tempdir().expect("tmp");
    let good = root().join("configs/optimal.yaml");
    let o = run_in(
        dir.path(),
        &["build", good.to_str().expect("utf8"), "-o", "out"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let folder = dir.path().join("out/optimal");
    std::fs::write(folder.join("notes.md"), "mine").expect("user file");
    // l_oc 33 fails validation (tests/it/serve.rs): report.json only.
    std::fs::write(
        dir.path().join("bad.yaml"),
        optimal_with("l_oc: 36 ", "l_oc: 33 "),
    )
    .expect("write");
    let o = run_in(dir.path(), &["build", "bad.yaml", "-o", "out"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(
        files_under(&folder),
        [PathBuf::from("notes.md"), PathBuf::from("report.json")]
    );
    assert!(
        err.contains(
            "removed from out/optimal the files of an earlier run that this run does not make: \
             optimal-cut.svg, optimal-shop.svg, optimal.3mf, optimal.dxf, optimal.step, optimal.stl, \
             optimal.svg"
        ),
        "{err}"
    );
    assert!(
        err.contains("kept in out/optimal the files this run does not make: notes.md"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(folder.join("notes.md")).expect("kept"),
        "mine"
    );
}

#[test]
fn a_file_where_the_output_folder_goes_is_refused_and_kept() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::create_dir_all(dir.path().join("out")).expect("out");
    std::fs::write(dir.path().join("out/optimal"), "mine").expect("file");
    let good = root().join("configs/optimal.yaml");
    let o = run_in(
        dir.path(),
        &["build", good.to_str().expect("utf8"), "-o", "out"],
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("out/optimal is a file: expected a folder"),
        "{err}"
    );
    assert_eq!(
        files_under(&dir.path().join("out")),
        [PathBuf::from("optimal")]
    );
}
