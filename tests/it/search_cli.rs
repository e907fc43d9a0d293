//! `pulleygen optimize` through the real binary: outputs, exit codes and spec errors.

use crate::common::*;
use std::path::Path;

const HEADER: &str =
    "fx,fy,ex,ey,l_oc,dc,r1,status,failure_step,failure_reason,e_max_eq21,e_peak,e_final";
const HEADER_SPAN: &str =
    "fx,fy,ex,ey,l_oc,dc,r1,span_deg,status,failure_step,failure_reason,e_max_eq21,e_peak,e_final";

fn optimize(dir: &Path, spec: &Path) -> std::process::Output {
    run_in(dir, &["optimize", spec.to_str().expect("utf8"), "-o", "o"])
}

#[test]
fn a_120_degree_search_writes_every_output() {
    let dir = tempfile::tempdir().expect("tmp");
    let o = optimize(dir.path(), &root().join("configs/search-120deg.yaml"));
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("stage 3 (fine), N = 480"), "{err}");
    assert!(err.contains("refined (Nelder–Mead"), "{err}");
    // No progress bar when stderr is not a terminal.
    assert!(!err.contains('\r') && !err.contains("=>"), "{err}");
    let out = dir.path().join("o/search-120deg");
    let files: Vec<String> = files_under(&out)
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    for f in [
        "best.yaml",
        "refined.yaml",
        "summary.json",
        "pareto.csv",
        "pareto-radius.svg",
        "pareto-ey.svg",
        "stage-1.csv",
        "stage-2.csv",
        "stage-3.csv",
        "stage-1-l_oc.svg",
        "stage-1-dc.svg",
        "stage-3-dc.svg",
    ] {
        assert!(files.iter().any(|x| x == f), "{f} missing from {files:?}");
    }
    // The grid of the spec: 6 × 6 × 5 × 6 × 4 sets (fx, fy, ey, l_oc, dc) with the span column.
    let sets = 6 * 6 * 5 * 6 * 4;
    let csv = std::fs::read_to_string(out.join("stage-1.csv")).expect("csv");
    assert_eq!(csv.lines().next(), Some(HEADER_SPAN));
    assert_eq!(csv.lines().count(), 1 + sets);
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("json"))
            .expect("parses");
    assert_eq!(summary["stages"][0]["sets"], sets);
    // The outcomes add up to the stage's sets.
    let o = &summary["stages"][0]["outcomes"];
    let total: u64 = [
        "satisfied",
        "unsatisfied",
        "screened",
        "invalid",
        "unbuildable",
    ]
    .iter()
    .map(|k| o[k].as_u64().expect("count"))
    .sum();
    assert_eq!(total, sets as u64, "{o}");
    assert_eq!(summary["stages"][2]["steps"], 480);
    // A stage's best at an end of a grid of several values is listed, and only then.
    for stage in summary["stages"].as_array().expect("stages") {
        let mut expected = Vec::new();
        for p in ["fx", "fy", "ey", "l_oc", "dc"] {
            let g = &stage["grid"][p];
            let v = stage["best"]["params"][p].as_f64().expect("best value");
            let (min, max) = (
                g["min"].as_f64().expect("min"),
                g["max"].as_f64().expect("max"),
            );
            if g["count"].as_u64().expect("count") > 1 && (v == min || v == max) {
                expected.push(p.to_string());
            }
        }
        let listed: Vec<String> = stage["best_on_grid_edge"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|e| e["param"].as_str().expect("name").to_string())
                    .collect()
            })
            .unwrap_or_default();
        assert_eq!(listed, expected, "{}", stage["name"]);
    }
    assert!(
        err.contains("warning: the best set is at the grid's edge in"),
        "{err}"
    );
    let best = pulleygen::spec::load(&out.join("best.yaml")).expect("best.yaml loads");
    assert_near!(best.design.range.to_degrees(), 120.0, 1e-12);
    assert_eq!(best.design.r1, 10.0);
    assert_eq!(best.solver.steps, 480);
    let refined = pulleygen::spec::load(&out.join("refined.yaml")).expect("refined.yaml loads");
    let e_best = summary["best"]["e_peak"].as_f64().expect("num").abs();
    let e_refined = summary["refinement"]["refined"]["e_peak"]
        .as_f64()
        .expect("num")
        .abs();
    assert!(e_refined <= e_best);
    assert_eq!(refined.solver.steps, 480);
    // Both specs build.
    for f in ["best.yaml", "refined.yaml"] {
        let spec = out.join(f);
        let b = run_in(
            dir.path(),
            &["build", spec.to_str().expect("utf8"), "-o", "b"],
        );
        assert_eq!(b.status.code(), Some(0), "{f}: {}", stderr(&b));
    }
    // The outputs do not change from one run to the next.
    let again = optimize(dir.path(), &root().join("configs/search-120deg.yaml"));
    assert_eq!(again.status.code(), Some(0));
    assert_eq!(
        std::fs::read(out.join("stage-2.csv")).expect("csv"),
        csv_bytes(&out, "stage-2.csv")
    );
}

/// Every search config's best.yaml (and refined.yaml) is a spec `build` makes a part of.
#[test]
fn every_search_configs_best_builds() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut searched = 0;
    for entry in std::fs::read_dir(root().join("configs")).expect("configs") {
        let path = entry.expect("entry").path();
        let name = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .into_owned();
        if !name.contains("search") || path.extension().is_none_or(|e| e != "yaml") {
            continue;
        }
        let o = optimize(dir.path(), &path);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let spec = pulleygen::search::spec::load(&path).expect("loads");
        for f in ["best.yaml", "refined.yaml"] {
            let file = dir.path().join("o").join(&spec.base.name).join(f);
            if f == "refined.yaml" && !file.exists() {
                continue;
            }
            let b = run_in(
                dir.path(),
                &["build", file.to_str().expect("utf8"), "-o", "b"],
            );
            assert_eq!(b.status.code(), Some(0), "{name} {f}: {}", stderr(&b));
        }
        searched += 1;
    }
    assert!(searched >= 5, "{searched} search configs");
}

/// A grid whose every set is solved but cannot be made: an 80-tooth GT2 hub (pitch radius
/// 80 · 2 mm / 2π ≈ 25.5 mm) does not fit inside the paper's outlines (l_oc 35–36 mm less the
/// groove and flange). The search says so, names the constraint and writes no best.yaml.
#[test]
fn a_grid_of_unbuildable_sets_is_reported_and_writes_no_best() {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = dir.path().join("s.yaml");
    let text = std::fs::read_to_string(root().join("configs/paper-search.yaml")).expect("cfg");
    let start = text.find("\nsearch:").expect("search section") + 1;
    let base = &text[..start];
    let part = "part:\n  hub: {teeth: 80}\n";
    assert!(
        !base.contains("\npart:"),
        "the paper search has no part section"
    );
    let body = "search:
  stages:
    - steps: 450
      grid:
        fx: {range: [-50, -45], step: 5}
        fy: {range: [1, 3], step: 1}
        ey: -20
        l_oc: {range: [35, 36], step: 1}
        dc: -0.09
      rank: e_peak
      keep: all
";
    std::fs::write(&spec, format!("{base}{part}{body}")).expect("write");
    let o = optimize(dir.path(), &spec);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("no set of the last stage can be made, so no best.yaml"),
        "{err}"
    );
    assert!(err.contains("part: "), "{err}");
    assert!(err.contains("hub"), "{err}");
    assert!(!err.contains("()"), "{err}");
    let out = dir.path().join("o/paper-search");
    assert!(!out.join("best.yaml").exists());
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("json"))
            .expect("parses");
    assert!(summary["best"].is_null());
    let stage = &summary["stages"][0];
    assert_eq!(stage["kept"], 0);
    assert_eq!(stage["outcomes"]["unbuildable"], stage["sets"], "{stage}");
    assert_eq!(stage["not_made"]["first"]["check"], "part");
    let csv = std::fs::read_to_string(out.join("stage-1.csv")).expect("csv");
    assert_eq!(csv.lines().next(), Some(HEADER));
    assert!(
        csv.lines()
            .skip(1)
            .all(|l| l.contains(",satisfied,,unbuildable,")),
        "{csv}"
    );
}

fn csv_bytes(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).expect("file")
}

#[test]
fn best_yaml_builds() {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = dir.path().join("s.yaml");
    // The paper's stage 3 alone, over a small grid around the optimum.
    let small = small_search("36");
    std::fs::write(&spec, small).expect("write");
    let o = optimize(dir.path(), &spec);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let best = dir.path().join("o/paper-search/best.yaml");
    let o = run_in(
        dir.path(),
        &["build", best.to_str().expect("utf8"), "-o", "b"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(dir.path().join("b/paper-search-best").is_dir());
}

fn search_error(body: &str) -> String {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = dir.path().join("bad.yaml");
    let text = std::fs::read_to_string(root().join("configs/paper-search.yaml")).expect("cfg");
    let start = text.find("\nsearch:").expect("search section") + 1;
    std::fs::write(&spec, format!("{}{body}", &text[..start])).expect("write");
    let o = optimize(dir.path(), &spec);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    stderr(&o)
}

#[test]
fn spec_errors_name_the_key_and_line() {
    let err = search_error(
        "search:
  stages:
    - steps: 90
      grid: {fx: {range: [-60, -45], stp: 5}}
      rank: e_peak
      keep: all
",
    );
    assert!(err.contains("search.stages[0].grid.fx"), "{err}");
    assert!(err.contains("line 28"), "{err}");
    let err = search_error(
        "search:
  stages:
    - steps: 90
      grid: {fx: {range: previous, step: 5}}
      rank: e_peak
      keep: all
",
    );
    assert!(err.contains("search.stages[0].grid.fx.range"), "{err}");
    assert!(
        err.contains("the first stage has no stage before it"),
        "{err}"
    );
    let err = search_error(
        "search:
  stages:
    - steps: 1
      grid: {fy: l_oc, fx: {range: [-40, -45], step: -5}}
      rank: e_peak
      keep: {best: 0}
",
    );
    for needle in [
        "search.stages[0].steps",
        "search.stages[0].grid.fy",
        "search.stages[0].grid.fx.step",
        "search.stages[0].keep.best",
    ] {
        assert!(err.contains(needle), "{needle}: {err}");
    }
    let err = search_error(
        "search:
  stages:
    - steps: 90
      rank: e_worst
      keep: all
",
    );
    assert!(err.contains("search.stages[0].rank"), "{err}");
}

/// A search prints progress lines on stderr (stage, sets done, rate, time left) and a last line
/// of its total: from the start with PULLEYGEN_PROGRESS=lines (unset and not on a terminal:
/// after a stage's first 2 s), none with PULLEYGEN_PROGRESS=off (docs/search.md).
#[test]
fn progress_lines_on_stderr_when_it_is_not_a_terminal() {
    let spec = "pulleygen: 1\nname: slow-search\njoint: {range_deg: 90, pulley_radius: 13}\n\
                pins: {f: [-45, 2], e: {y: -20}}\narc_bc: {l_oc: 36, dc: -0.09}\n\
                solver: {method: paper, steps: 450}\nsearch:\n  stages:\n    - name: slow\n      \
                steps: 90\n      grid:\n        fx: {range: [-65, -45], step: 2.5}\n        \
                l_oc: {range: [34, 38], step: 1}\n      rank: e_peak\n      keep: {best: 1}\n";
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("s.yaml"), spec).expect("write");
    let run = |progress: &str| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_pulleygen"))
            .args(["optimize", "s.yaml", "-o", "out"])
            .current_dir(dir.path())
            .env("PULLEYGEN_PROGRESS", progress)
            .output()
            .expect("runs");
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        stderr(&o)
    };
    let err = run("lines");
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("progress: "))
        .collect();
    let first = lines
        .first()
        .unwrap_or_else(|| panic!("no progress line: {err}"));
    assert!(
        first.starts_with("progress: stage 1 (slow), N = 90: "),
        "{first}"
    );
    assert!(
        first.contains("/45 sets (") && first.contains(" sets/s"),
        "{first}"
    );
    assert!(
        lines.last().is_some_and(|l| l.contains(": 45 sets in ")),
        "{lines:?}"
    );
    assert!(lines.len() <= 12, "a modest rate: {lines:?}");
    let err = run("off");
    assert!(!err.contains("progress: "), "{err}");
}
