//! Helpers shared by the integration tests: run the real binary in a temporary folder, compare
//! numbers (`assert_near!`), draw random valid designs.

/// Asserts |a − b| ≤ tol, printing both expressions, their values and the difference.
macro_rules! assert_near {
    ($a:expr, $b:expr, $tol:expr) => {{
        let (a, b, tol): (f64, f64, f64) = ($a, $b, $tol);
        assert!(
            (a - b).abs() <= tol,
            "assert_near failed: {} = {a:.12}, {} = {b:.12}, difference {:.3e} > tol {tol:.1e}",
            stringify!($a),
            stringify!($b),
            (a - b).abs()
        );
    }};
}
pub(crate) use assert_near;

use proptest::prelude::*;
use pulleygen::{Design, Point2};
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root (where configs/ lives).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs `pulleygen args…` with `dir` as the working directory.
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pulleygen"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The files of the corpus folder `dir` (relative to the repository) whose extension is `ext`,
/// sorted.
pub fn corpus(dir: &str, ext: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    files.sort();
    files
}

/// What a corpus file expects: its `# expect: …` lines, or those of `NAME.expect` beside it.
pub fn expectations(path: &Path) -> Vec<String> {
    let sidecar = path.with_extension("expect");
    let text = std::fs::read_to_string(if sidecar.exists() { &sidecar } else { path })
        .expect("readable corpus file");
    text.lines()
        .filter_map(|l| l.strip_prefix("# expect: "))
        .map(str::to_string)
        .collect()
}

/// configs/paper-search.yaml's base with one small stage (12 sets) over `l_oc`.
pub fn small_search(l_oc: &str) -> String {
    let text = std::fs::read_to_string(root().join("configs/paper-search.yaml")).expect("cfg");
    let start = text.find("\nsearch:").expect("search section") + 1;
    format!(
        "{}search:
  stages:
    - steps: 450
      grid:
        fx: {{range: [-50, -45], step: 5}}
        fy: {{range: [1, 3], step: 1}}
        ey: -20
        l_oc: {l_oc}
        dc: {{range: [-0.1, -0.09], step: 0.01}}
      rank: e_peak
      keep: all
",
        &text[..start]
    )
}

/// The paper's optimum spec text with `from` replaced by `to`.
pub fn optimal_with(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(root().join("configs/optimal.yaml")).expect("config");
    assert!(text.contains(from), "configs/optimal.yaml has no {from:?}");
    text.replacen(from, to, 1)
}

/// Every file under `dir`, relative, sorted.
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(dir).expect("under dir").to_path_buf());
            }
        }
    }
    out.sort();
    out
}

/// Where the random designs of the property tests are drawn from (mm, degrees, dc in mm per
/// degree).
pub struct DesignRanges {
    pub fx: Range<f64>,
    pub fy: Range<f64>,
    pub ex: Range<f64>,
    pub ey: Range<f64>,
    pub l_oc: Range<f64>,
    pub dc: Range<f64>,
    pub r1: Range<f64>,
    pub range_deg: Range<f64>,
}

/// Random designs from `ranges` that the spec would accept (no frame problem: positive radius
/// law, pins on their sides and outside the pulley).
pub fn valid_design(ranges: DesignRanges) -> impl Strategy<Value = Design> {
    let r = ranges;
    (
        (r.fx, r.fy),
        (r.ex, r.ey),
        (r.l_oc, r.dc),
        (r.r1, r.range_deg),
    )
        .prop_map(|((fx, fy), (ex, ey), (l_oc, dc), (r1, range_deg))| Design {
            range: range_deg.to_radians(),
            r1,
            ratio: 1.0,
            home: 0.0,
            span: std::f64::consts::FRAC_PI_2,
            f: Point2::new(fx, fy),
            e: Point2::new(ex, ey),
            l_oc,
            dc,
            guides: pulleygen::model::guide::Guides::POINTS,
        })
        .prop_filter("valid spec: no frame problem", |d| {
            d.frame_problems().is_empty()
        })
}

/// The pulley specs under configs/ (every `*.yaml` but the search specs), sorted.
/// A robot spec (`configs/robot-*.yaml`), not a pulley spec.
pub fn is_robot(path: &Path) -> bool {
    path.file_name()
        .is_some_and(|n| n.to_string_lossy().starts_with("robot-"))
}

pub fn pulley_configs() -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(root().join("configs"))
        .expect("configs/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .filter(|p| !p.to_string_lossy().contains("search"))
        .filter(|p| !is_robot(p))
        .collect();
    paths.sort();
    paths
}
