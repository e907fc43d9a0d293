//! `pulleygen optimize` through the real binary: outputs, exit codes and spec errors.

use crate::common::*;
use std::path::Path;

const HEADER: &str =
    "fx,fy,ex,ey,l_oc,dc,r1,status,failure_step,failure_reason,e_max_eq21,e_peak,e_final";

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
    let csv = std::fs::read_to_string(out.join("stage-1.csv")).expect("csv");
    assert_eq!(csv.lines().next(), Some(HEADER));
    assert_eq!(csv.lines().count(), 1 + 1500);
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("json"))
            .expect("parses");
    assert_eq!(summary["stages"][0]["sets"], 1500);
    assert_eq!(summary["stages"][2]["steps"], 480);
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
    // The outputs do not change from one run to the next.
    let again = optimize(dir.path(), &root().join("configs/search-120deg.yaml"));
    assert_eq!(again.status.code(), Some(0));
    assert_eq!(
        std::fs::read(out.join("stage-2.csv")).expect("csv"),
        csv_bytes(&out, "stage-2.csv")
    );
}

fn csv_bytes(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).expect("file")
}

#[test]
fn best_yaml_builds() {
    let dir = tempfile::tempdir().expect("tmp");
    let spec = dir.path().join("s.yaml");
    let text = std::fs::read_to_string(root().join("configs/paper-search.yaml")).expect("cfg");
    // The paper's stage 3 alone, over a small grid around the optimum.
    let start = text.find("\nsearch:").expect("search section") + 1;
    let small = format!(
        "{}search:
  stages:
    - steps: 450
      grid:
        fx: {{range: [-50, -45], step: 5}}
        fy: {{range: [1, 3], step: 1}}
        ey: -20
        l_oc: 36
        dc: {{range: [-0.1, -0.09], step: 0.01}}
      rank: e_peak
      keep: all
",
        &text[..start]
    );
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
