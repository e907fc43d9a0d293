use super::*;
use std::cell::Cell;

/// A command that owns `a.txt`, `b.txt`, `sub/c.txt` and the folder `sub/`.
fn owns(path: &str) -> bool {
    matches!(path, "a.txt" | "b.txt" | "sub/c.txt" | "sub/")
}

fn set<'a>(files: &[(&str, &'a [u8])]) -> OutputSet<'a> {
    OutputSet {
        name: "d",
        files: files.iter().map(|(p, b)| (p.to_string(), *b)).collect(),
        owns: &owns,
    }
}

/// Every file and folder under `dir`, relative and sorted, folders ending in '/'.
fn tree(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        for e in std::fs::read_dir(dir).expect("dir").flatten() {
            let p = e.path();
            let rel = p
                .strip_prefix(root)
                .expect("under")
                .to_string_lossy()
                .into_owned();
            if e.file_type().expect("type").is_dir() {
                out.push(format!("{rel}/"));
                walk(root, &p, out);
            } else {
                out.push(rel);
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).expect("read")
}

#[test]
fn a_new_folder_gets_the_whole_set_and_nothing_else() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    let w = write_set(&out, &set(&[("a.txt", b"1"), ("sub/c.txt", b"2")]), &()).expect("write");
    assert_eq!(tree(&out), ["d/", "d/a.txt", "d/sub/", "d/sub/c.txt"]);
    assert_eq!(w.folder, out.join("d"));
    assert!(w.removed.is_empty() && w.kept.is_empty() && w.stale.is_empty());
}

#[test]
fn the_previous_sets_own_files_go_and_the_users_stay() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    write_set(
        &out,
        &set(&[("a.txt", b"old"), ("b.txt", b"old"), ("sub/c.txt", b"old")]),
        &(),
    )
    .expect("first");
    let d = out.join("d");
    std::fs::write(d.join("notes.md"), "mine").expect("user file");
    std::fs::create_dir(d.join("empty")).expect("user folder");
    std::fs::write(d.join("sub/mine.txt"), "mine too").expect("user file");
    std::fs::write(d.join(".pulleygen-AbC123.tmp"), "junk").expect("old temporary");
    let w = write_set(&out, &set(&[("a.txt", b"new")]), &()).expect("second");
    assert_eq!(
        tree(&out),
        [
            "d/",
            "d/a.txt",
            "d/empty/",
            "d/notes.md",
            "d/sub/",
            "d/sub/mine.txt"
        ]
    );
    assert_eq!(read(&d.join("a.txt")), "new");
    assert_eq!(read(&d.join("sub/mine.txt")), "mine too");
    assert_eq!(w.removed, ["b.txt", "sub/c.txt"]);
    assert_eq!(w.kept, ["notes.md", "sub/mine.txt"]);
    assert_eq!(
        w.stale,
        [d.join(".pulleygen-AbC123.tmp").display().to_string()]
    );
}

#[test]
fn an_owned_folder_left_empty_goes() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    write_set(&out, &set(&[("sub/c.txt", b"old")]), &()).expect("first");
    write_set(&out, &set(&[("a.txt", b"new")]), &()).expect("second");
    assert_eq!(tree(&out), ["d/", "d/a.txt"]);
}

#[test]
fn paths_that_could_leave_the_folder_are_refused_before_anything_is_made() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    for bad in [
        "../x.txt",
        "/abs/x.txt",
        "sub/../../x.txt",
        "a\n<b>.txt",
        ".hidden",
        "a//b",
        "",
    ] {
        let e = write_set(&out, &set(&[("a.txt", b"1"), (bad, b"2")]), &()).unwrap_err();
        assert!(matches!(e, WriteError::Name { .. }), "{bad:?}: {e}");
    }
    for bad in ["..", "/abs", "a/b"] {
        let s = OutputSet {
            name: bad,
            ..set(&[])
        };
        let e = write_set(&out, &s, &()).unwrap_err();
        assert!(matches!(e, WriteError::Name { .. }), "{bad:?}: {e}");
    }
    assert!(!out.exists());
    assert_eq!(tree(tmp.path()), Vec::<String>::new());
}

#[test]
fn a_folder_reached_through_a_link_outside_is_refused() {
    let tmp = tempfile::tempdir().expect("tmp");
    let (root, away) = (tmp.path().join("root"), tmp.path().join("away"));
    std::fs::create_dir_all(&root).expect("root");
    std::fs::create_dir_all(&away).expect("away");
    #[cfg(unix)]
    std::os::unix::fs::symlink(&away, root.join("link")).expect("link");
    let root = root.canonicalize().expect("canonical");
    assert!(contained(&root, &root).is_ok());
    #[cfg(unix)]
    assert!(matches!(
        contained(&root, &root.join("link")),
        Err(WriteError::Escapes { .. })
    ));
}

#[test]
fn something_else_in_the_folders_place_is_refused_and_left_alone() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    std::fs::create_dir_all(&out).expect("out");
    std::fs::write(out.join("d"), "a file").expect("file");
    let e = write_set(&out, &set(&[("a.txt", b"1")]), &()).unwrap_err();
    assert!(matches!(e, WriteError::InTheWay(..)), "{e}");
    assert_eq!(tree(&out), ["d"]);
    #[cfg(unix)]
    {
        std::fs::remove_file(out.join("d")).expect("rm");
        std::os::unix::fs::symlink(tmp.path(), out.join("d")).expect("link");
        let e = write_set(&out, &set(&[("a.txt", b"1")]), &()).unwrap_err();
        assert!(e.to_string().contains("symbolic link"), "{e}");
        assert_eq!(tree(&out), ["d"]);
    }
}

#[test]
fn a_users_file_where_the_set_puts_a_folder_stops_the_write() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    write_set(&out, &set(&[("a.txt", b"old")]), &()).expect("first");
    std::fs::write(out.join("d/sub"), "mine").expect("user file");
    let e = write_set(&out, &set(&[("a.txt", b"new"), ("sub/c.txt", b"new")]), &()).unwrap_err();
    assert!(matches!(e, WriteError::Clash(..)), "{e}");
    assert_eq!(tree(&out), ["d/", "d/a.txt", "d/sub"]);
    assert_eq!(read(&out.join("d/a.txt")), "old");
}

/// Cancels at step `at`, counting the steps it is told of.
struct CancelAt {
    at: usize,
    seen: Cell<usize>,
}

impl Watch for CancelAt {
    fn step(&self, k: usize, _what: &str) {
        self.seen.set(k);
    }
    fn cancelled(&self) -> bool {
        self.seen.get() >= self.at
    }
}

#[test]
fn a_cancelled_write_leaves_the_previous_set_and_no_staging_folder() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    let old = set(&[("a.txt", b"old"), ("b.txt", b"old")]);
    write_set(&out, &old, &()).expect("first");
    // Steps: write a.txt, write sub/c.txt, swap; a cancel at any of them changes nothing.
    for at in 1..=3 {
        let watch = CancelAt {
            at,
            seen: Cell::new(0),
        };
        let e = write_set(
            &out,
            &set(&[("a.txt", b"new"), ("sub/c.txt", b"new")]),
            &watch,
        )
        .unwrap_err();
        assert!(matches!(e, WriteError::Interrupted(..)), "{at}: {e}");
        assert_eq!(tree(&out), ["d/", "d/a.txt", "d/b.txt"], "{at}");
        assert_eq!(read(&out.join("d/a.txt")), "old");
    }
    // Past the swap (steps: write a.txt, swap, remove the previous) the set is in place; a
    // cancel no longer undoes it.
    let watch = CancelAt {
        at: 4,
        seen: Cell::new(0),
    };
    write_set(&out, &set(&[("a.txt", b"new")]), &watch).expect("past the swap");
    assert_eq!(watch.seen.get(), 3);
    assert_eq!(tree(&out), ["d/", "d/a.txt"]);
}

/// The pid of a process that has ended.
fn dead_pid() -> u32 {
    let mut child = std::process::Command::new("true")
        .spawn()
        .expect("true runs");
    let pid = child.id();
    child.wait().expect("ends");
    pid
}

#[test]
fn leftovers_of_killed_runs_are_removed_or_put_back() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out");
    let pid = dead_pid();
    let stage = out.join(format!(".pulleygen-stage-{pid}-d"));
    std::fs::create_dir_all(&stage).expect("stage");
    std::fs::write(stage.join("a.txt"), "half").expect("half");
    let aside = out.join(format!(".pulleygen-old-{pid}-e"));
    std::fs::create_dir_all(&aside).expect("aside");
    std::fs::write(aside.join("a.txt"), "e's").expect("e");
    let temp = out.join(format!(".pulleygen-{pid}-XyZ.tmp"));
    std::fs::write(&temp, "half").expect("temp");
    // pid 1 always runs: its staging folder is not touched.
    let running = out.join(".pulleygen-stage-1-f");
    std::fs::create_dir_all(&running).expect("running");
    let w = write_set(&out, &set(&[("a.txt", b"new")]), &()).expect("write");
    assert_eq!(read(&out.join("e/a.txt")), "e's");
    assert!(!stage.exists() && !aside.exists() && !temp.exists());
    assert_eq!(w.stale.len(), 3, "{:?}", w.stale);
    assert_eq!(
        tree(&out),
        [".pulleygen-stage-1-f/", "d/", "d/a.txt", "e/", "e/a.txt"]
    );
}

#[test]
fn one_file_replaces_the_previous_whole_and_leaves_no_temporary() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("a.txt");
    write_atomic(&path, b"first, longer content").expect("write");
    write_atomic(&path, b"second").expect("write");
    assert_eq!(read(&path), "second");
    assert_eq!(tree(dir.path()), ["a.txt"]);
    let pid = dead_pid();
    std::fs::write(dir.path().join(format!(".pulleygen-{pid}-AbC.tmp")), "x").expect("tmp");
    let w = write_file(&path, b"third", &()).expect("write");
    assert_eq!(w.stale.len(), 1);
    assert_eq!(tree(dir.path()), ["a.txt"]);
}

#[test]
fn one_file_cancelled_leaves_the_previous_file() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("a.txt");
    write_atomic(&path, b"first").expect("write");
    let watch = CancelAt {
        at: 1,
        seen: Cell::new(0),
    };
    assert!(matches!(
        write_file(&path, b"second", &watch),
        Err(WriteError::Interrupted(..))
    ));
    assert_eq!(read(&path), "first");
    assert_eq!(tree(dir.path()), ["a.txt"]);
}

#[test]
fn one_file_into_a_missing_folder_fails_and_creates_nothing() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("missing/a.txt");
    assert!(write_atomic(&path, b"x").is_err());
    assert!(!dir.path().join("missing").exists());
}
