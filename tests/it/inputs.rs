//! Inputs with bounds (src/spec/input.rs): every file the user names is refused quickly when it
//! is not a regular file (a FIFO, /dev/zero, a folder) or is too large, a 3MF whose model part
//! inflates to gigabytes is refused before it is inflated, the numbers of `simulate-run` are
//! bounded before anything is allocated, and a bench log with a UTF-8 byte order mark reads.

use crate::common::{root, run_in, stderr};
use std::path::{Path, PathBuf};

use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Runs `pulleygen args…` in `dir`, killed when it takes longer than 20 s (a FIFO that hangs).
fn run_bounded(dir: &Path, args: &[&str]) -> (Output, Duration) {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_pulleygen"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("pulleygen {args:?} still runs after 20 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    (child.wait_with_output().expect("output"), start.elapsed())
}

fn fifo(path: &Path) {
    let made = Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo runs");
    assert!(made.success());
}

/// Asserts a refusal: exit 2 within 5 s, stderr holding every needle.
fn refused(dir: &Path, args: &[&str], needles: &[&str]) {
    let (o, took) = run_bounded(dir, args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(took < Duration::from_secs(5), "{args:?} took {took:?}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {n:?} missing in {err}");
    }
}

#[test]
fn a_spec_that_is_not_a_regular_file_or_too_large_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    fifo(&dir.path().join("fifo.yaml"));
    let expected = ", not a regular file: expected a spec file";
    for (spec, what) in [
        ("/dev/zero", "a character device"),
        ("fifo.yaml", "a FIFO (named pipe)"),
        (".", "a folder"),
    ] {
        let needle = format!("{spec}: cannot read the spec: {what}{expected}");
        refused(dir.path(), &["check", spec], &[&needle]);
        refused(dir.path(), &["optimize", spec, "-o", "out"], &[&needle]);
        refused(dir.path(), &["robot", spec, "-o", "out"], &[&needle]);
    }
    let big = "# padding\n".repeat(210_000);
    std::fs::write(dir.path().join("big.yaml"), big).expect("write");
    refused(
        dir.path(),
        &["check", "big.yaml"],
        &[
            "big.yaml: cannot read the spec: 2100000 bytes is more than the 1 MiB a spec file may have",
        ],
    );
}

#[test]
fn a_robot_passing_whose_spec_is_dev_zero_or_a_fifo_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    fifo(&dir.path().join("fifo.yaml"));
    let robot = std::fs::read_to_string(root().join("configs/robot-arm3.yaml")).expect("robot");
    let arm = root().join("configs/arm3");
    let arm = arm.to_str().expect("utf8");
    for (spec, what) in [
        ("/dev/zero", "a character device"),
        ("fifo.yaml", "a FIFO (named pipe)"),
    ] {
        let text = robot
            .replace("arm3/", &format!("{arm}/"))
            .replace(&format!("{arm}/shoulder-elbow.yaml"), spec);
        std::fs::write(dir.path().join("robot.yaml"), text).expect("write");
        let needle = format!("{spec}: cannot read the spec: {what}, not a regular file");
        refused(
            dir.path(),
            &["robot", "robot.yaml", "-o", "out"],
            &[&needle],
        );
        assert!(!dir.path().join("out").exists());
    }
}

/// A simulated bench run of configs/optimal.yaml, 10° steps, written to `path`.
fn simulated_log(dir: &Path, path: &str) {
    let spec = root().join("configs/optimal.yaml");
    let o = run_in(
        dir,
        &[
            "simulate-run",
            spec.to_str().expect("utf8"),
            "--step-deg",
            "10",
            "-o",
            path,
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn a_bench_log_that_is_not_a_regular_file_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    fifo(&dir.path().join("run.csv"));
    let spec = root().join("configs/optimal.yaml");
    let spec = spec.to_str().expect("utf8");
    for (log, what) in [
        ("/dev/zero", "a character device"),
        ("run.csv", "a FIFO (named pipe)"),
    ] {
        let needle = format!(
            "{log}: cannot read the log: {what}, not a regular file: expected a bench log (CSV)"
        );
        refused(
            dir.path(),
            &["measured", spec, log, "-o", "out"],
            &[&needle],
        );
    }
}

#[test]
fn a_bench_log_with_a_byte_order_mark_reads() {
    let dir = tempfile::tempdir().expect("tmp");
    simulated_log(dir.path(), "run.csv");
    let text = std::fs::read_to_string(dir.path().join("run.csv")).expect("log");
    // Excel's "CSV UTF-8": a byte order mark, then the header (no comment lines).
    let rows: String = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\r\n"))
        .collect();
    std::fs::write(dir.path().join("bom.csv"), format!("\u{feff}{rows}")).expect("write");
    let spec = root().join("configs/optimal.yaml");
    let o = run_in(
        dir.path(),
        &[
            "measured",
            spec.to_str().expect("utf8"),
            "bom.csv",
            "-o",
            "out",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(dir.path().join("out/optimal/measured.json").is_file());
}

#[test]
fn diff_inputs_that_are_not_regular_files_are_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    fifo(&dir.path().join("a.stl"));
    std::fs::create_dir(dir.path().join("b.stl")).expect("dir");
    refused(
        dir.path(),
        &["diff", "a.stl", "b.stl"],
        &["a.stl: cannot read: a FIFO (named pipe), not a regular file: expected an output file"],
    );
    std::fs::remove_file(dir.path().join("a.stl")).expect("rm");
    std::fs::write(dir.path().join("a.stl"), b"").expect("empty");
    refused(
        dir.path(),
        &["diff", "b.stl", "a.stl"],
        &["b.stl: cannot read: a folder, not a regular file"],
    );
}

fn le16(v: u16) -> [u8; 2] {
    v.to_le_bytes()
}

fn le32(v: u32) -> [u8; 4] {
    v.to_le_bytes()
}

/// A 3MF package of about 4 MB whose model part inflates to 3900 MiB of zeros: copies of one
/// raw deflate block (flushed, so byte-aligned, and referring only to the zeros before it) of
/// 1 MiB of zeros, in a ZIP written here (local header, data, central directory, end record).
fn zip_bomb(path: &Path) {
    use flate2::{Compress, Compression, FlushCompress};
    const CHUNKS: u32 = 3900;
    let mut c = Compress::new(Compression::best(), false);
    let mut block = Vec::with_capacity(1 << 16);
    c.compress_vec(&vec![0; 1 << 20], &mut block, FlushCompress::Sync)
        .expect("deflate");
    assert_eq!(c.total_in(), 1 << 20);
    let mut data = block.repeat(CHUNKS as usize);
    data.extend([0x03, 0x00]); // the last block: empty, fixed codes
    let name = b"3D/3dmodel.model";
    let (inflated, deflated) = (CHUNKS << 20, data.len() as u32);
    // version 20, no flags, deflate, 1980-01-01 00:00, CRC left 0 (never reached), sizes, name
    let common = |zip: &mut Vec<u8>| {
        for part in [le16(20), le16(0), le16(8), le16(0), le16(0x21)] {
            zip.extend(part);
        }
        for part in [le32(0), le32(deflated), le32(inflated)] {
            zip.extend(part);
        }
        zip.extend(le16(name.len() as u16));
        zip.extend(le16(0));
    };
    let mut zip = Vec::new();
    zip.extend(le32(0x0403_4b50));
    common(&mut zip);
    zip.extend(name);
    zip.extend(&data);
    let directory = zip.len() as u32;
    zip.extend(le32(0x0201_4b50));
    zip.extend(le16(20));
    common(&mut zip);
    for part in [le16(0), le16(0), le16(0)] {
        zip.extend(part); // comment, disk, internal attributes
    }
    zip.extend(le32(0)); // external attributes
    zip.extend(le32(0)); // offset of the local header
    zip.extend(name);
    let size = zip.len() as u32 - directory;
    zip.extend(le32(0x0605_4b50));
    for part in [le16(0), le16(0), le16(1), le16(1)] {
        zip.extend(part);
    }
    zip.extend(le32(size));
    zip.extend(le32(directory));
    zip.extend(le16(0));
    std::fs::write(path, zip).expect("write");
}

#[test]
fn a_3mf_that_inflates_to_gigabytes_is_refused_at_once() {
    let dir = tempfile::tempdir().expect("tmp");
    let bomb = dir.path().join("bomb.3mf");
    zip_bomb(&bomb);
    let size = std::fs::metadata(&bomb).expect("bomb").len();
    assert!(size < 5 << 20, "{size} bytes");
    let built: PathBuf = dir.path().join("out/optimal/optimal.3mf");
    let spec = root().join("configs/optimal.yaml");
    let o = run_in(
        dir.path(),
        &[
            "build",
            spec.to_str().expect("utf8"),
            "-o",
            "out",
            "--format",
            "3mf",
            "--no-budget",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    refused(
        dir.path(),
        &["diff", "bomb.3mf", built.to_str().expect("utf8")],
        &[
            "bomb.3mf: not a valid 3MF file: 3D/3dmodel.model inflates to 3900 MiB: expected at most 256 MiB",
        ],
    );
}

#[test]
fn simulate_run_numbers_out_of_bounds_are_refused_before_any_work() {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = root().join("configs/optimal.yaml");
    let spec = spec.to_str().expect("utf8");
    let cases: [(&[&str], &str); 5] = [
        (
            &["--step-deg", "1e-9"],
            "--step-deg 0.000000001: 90000000000 rows over the joint range of 90°: expected a step of at least 0.00009°",
        ),
        (
            &["--perturb", "pin_f=1e308,0"],
            "--perturb at character 1: `pin_f=1e308,0`: expected 2 numbers (dx,dy) within ±100 mm",
        ),
        (
            &["--perturb", "phase=1e308"],
            "expected 1 number within ±180 °",
        ),
        (&["--noise", "1e308"], "--noise 100000000000000000000"),
        (
            &["--step-deg", "NaN"],
            "--step-deg NaN: expected a positive number of degrees",
        ),
    ];
    for (args, needle) in cases {
        let mut all = vec!["simulate-run", spec];
        all.extend(args);
        all.extend(["-o", "run.csv"]);
        refused(dir.path(), &all, &[needle]);
        assert!(!dir.path().join("run.csv").exists());
    }
}
