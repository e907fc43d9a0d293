//! `measured` and `simulate-run` through the real binary: the bad logs of tests/bad-runs/ exit 2
//! with the file, line, column and message each states; a simulated run compares and writes
//! measured.svg and measured.json with the keys the conventions fix; the simulator's bytes
//! depend only on the seed.

use crate::common::{corpus, expectations, root};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn pulleygen(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pulleygen"))
        .args(args)
        .output()
        .expect("runs")
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr)
}

fn temp(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("pulleygen-measured-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

#[test]
fn bad_runs_are_refused_with_file_line_and_column() {
    let spec = root().join("configs/optimal.yaml");
    let logs = corpus("tests/bad-runs", "csv");
    assert!(logs.len() >= 12, "{logs:?}");
    let out_dir = temp("bad");
    for log in logs {
        let expected = expectations(&log);
        assert!(
            !expected.is_empty(),
            "{} states no expectation",
            log.display()
        );
        let o = pulleygen(&[
            "measured".as_ref(),
            spec.as_os_str(),
            log.as_os_str(),
            "-o".as_ref(),
            out_dir.as_os_str(),
        ]);
        let said = text(&o);
        assert_eq!(o.status.code(), Some(2), "{}: {said}", log.display());
        assert!(
            said.contains(&log.display().to_string()),
            "{}: no file name in {said}",
            log.display()
        );
        for words in &expected {
            assert!(
                said.contains(words.as_str()),
                "{}: {words:?} missing in:\n{said}",
                log.display()
            );
        }
    }
    assert!(
        !out_dir.join("optimal").exists(),
        "a refused log wrote outputs"
    );
}

fn simulate(dir: &Path, seed: &str) -> PathBuf {
    let file = dir.join(format!("run-{seed}.csv"));
    let o = pulleygen(&[
        "simulate-run".as_ref(),
        root().join("configs/optimal.yaml").as_os_str(),
        "--perturb".as_ref(),
        "pin_f=+0.2,-0.1;phase=0.3;backlash=0.4".as_ref(),
        "--noise".as_ref(),
        "0.005".as_ref(),
        "--seed".as_ref(),
        seed.as_ref(),
        "-o".as_ref(),
        file.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    file
}

#[test]
fn a_simulated_run_is_compared_and_written() {
    let dir = temp("run");
    let run = simulate(&dir, "7");
    let again = simulate(&dir, "7x".trim_end_matches('x'));
    assert_eq!(
        std::fs::read(&run).expect("run"),
        std::fs::read(&again).expect("again")
    );
    let o = pulleygen(&[
        "measured".as_ref(),
        root().join("configs/optimal.yaml").as_os_str(),
        run.as_os_str(),
        "-o".as_ref(),
        dir.as_os_str(),
        "--fit".as_ref(),
        "pin_f,phase,backlash,length_offset".as_ref(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("optimal/measured.json")).expect("json"))
            .expect("parses");
    let stats = json["stats"].as_object().expect("stats");
    let keys: Vec<&str> = stats.keys().map(String::as_str).collect();
    let mut want = vec![
        "max_abs_mm",
        "mean_abs_mm",
        "rms_mm",
        "final_mm",
        "hysteresis_mm",
    ];
    want.sort();
    let mut got = keys.clone();
    got.sort();
    assert_eq!(got, want);
    let fit = json["fit"].as_object().expect("fit");
    let mut got: Vec<&str> = fit.keys().map(String::as_str).collect();
    got.sort();
    let mut want = vec![
        "pin_f_dx",
        "pin_f_dy",
        "pin_e_dx",
        "pin_e_dy",
        "outline_offset",
        "pulley_radius_delta",
        "phase_deg",
        "backlash_deg",
        "length_offset",
        "linear_mm_per_deg",
        "residual_rms_mm",
    ];
    want.sort();
    assert_eq!(got, want);
    assert!(fit["pin_e_dx"].is_null());
    assert!(fit["backlash_deg"]["std_error"].as_f64().expect("se") > 0.0);
    let notes = json["fit_notes"].as_array().expect("notes");
    assert!(
        notes
            .iter()
            .any(|n| n.as_str().is_some_and(|s| s.starts_with("pin_e_dx: null")))
    );
    let svg = std::fs::read_to_string(dir.join("optimal/measured.svg")).expect("svg");
    assert!(svg.starts_with("<svg") && svg.contains("upper joint"));
}

#[test]
fn an_unknown_fit_name_is_bad_input() {
    let dir = temp("name");
    let run = simulate(&dir, "1");
    let o = pulleygen(&[
        "measured".as_ref(),
        root().join("configs/optimal.yaml").as_os_str(),
        run.as_os_str(),
        "--fit".as_ref(),
        "pin_f,kerf".as_ref(),
        "-o".as_ref(),
        dir.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("`kerf` is not a deviation"),
        "{}",
        text(&o)
    );
}

/// A log with lengths of ±1e308 mm (a wild value, not a parse error) terminates and draws
/// them: the panels' axes reach ±1e308 with scientific tick labels, and no coordinate or figure
/// of the SVG is NaN or infinite.
#[test]
fn a_log_with_wild_lengths_still_draws() {
    let dir = temp("wild");
    let run = simulate(&dir, "3");
    let body = std::fs::read_to_string(&run).expect("run");
    let mut data = 0;
    let wild: Vec<String> = (body.lines())
        .map(|line| {
            if line.starts_with('#') || line.starts_with("joint_deg") {
                return line.to_string();
            }
            data += 1;
            let mut cells: Vec<String> = line.split(',').map(str::to_string).collect();
            match data {
                30 => cells[2] = "1e308".into(),
                60 => cells[2] = "-1e308".into(),
                _ => {}
            }
            cells.join(",")
        })
        .collect();
    let log = dir.join("wild.csv");
    std::fs::write(&log, wild.join("\n") + "\n").expect("writes");
    let mut child = Command::new(env!("CARGO_BIN_EXE_pulleygen"))
        .args([
            "measured".as_ref(),
            root().join("configs/optimal.yaml").as_os_str(),
        ])
        .args([log.as_os_str(), "-o".as_ref(), dir.as_os_str()])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("runs");
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waits") {
            break status;
        }
        if start.elapsed() > std::time::Duration::from_secs(60) {
            let _ = child.kill();
            panic!("measured did not finish within 60 s on a log with ±1e308");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    assert_eq!(status.code(), Some(0));
    let svg = std::fs::read_to_string(dir.join("optimal/measured.svg")).expect("svg");
    for label in ["1.0e308", "-1.0e308", "0"] {
        assert!(
            svg.lines().any(|l| l.trim() == label),
            "no tick label {label}"
        );
    }
    for bad in ["NaN", "inf"] {
        assert!(!svg.contains(bad), "{bad} in measured.svg");
    }
}

/// A million-row log (a run back and forth at 0.00018° steps, the case) is compared,
/// fitted and drawn: the fit finds the simulated phase within four standard errors, and the
/// drawing stays a drawing a viewer opens (rsvg refuses more than a million elements; it was
/// 226 MB with three million, and the hysteresis scan took hours before that).
#[test]
fn a_million_row_log_is_fitted_and_drawn() {
    let dir = temp("million");
    let log = dir.join("run.csv");
    let spec = root().join("configs/optimal.yaml");
    let o = pulleygen(&[
        "simulate-run".as_ref(),
        spec.as_os_str(),
        "--step-deg".as_ref(),
        "0.00018".as_ref(),
        "--noise".as_ref(),
        "0.01".as_ref(),
        "--perturb".as_ref(),
        "phase=0.05".as_ref(),
        "-o".as_ref(),
        log.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let rows = std::fs::read_to_string(&log).expect("log").lines().count();
    assert!(rows > 1_000_000, "{rows} lines");
    let o = pulleygen(&[
        "measured".as_ref(),
        spec.as_os_str(),
        log.as_os_str(),
        "-o".as_ref(),
        dir.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("optimal/measured.json")).unwrap())
            .expect("measured.json");
    let phase = &json["fit"]["phase_deg"];
    let (value, se) = (
        phase["value"].as_f64().unwrap(),
        phase["std_error"].as_f64().unwrap(),
    );
    assert!(
        (value - 0.05).abs() < 4.0 * se && se < 0.01,
        "phase {value} ± {se}"
    );
    let svg = std::fs::read_to_string(dir.join("optimal/measured.svg")).expect("svg");
    let elements = svg.matches('<').count();
    assert!(
        svg.len() < 16_000_000 && elements < 300_000,
        "{} bytes, {elements} elements",
        svg.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
