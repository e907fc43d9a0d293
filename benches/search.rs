//! Wall time of the search configs' stages including their CSV output, in release:
//! `cargo bench --bench search`. Targets on a 2-core machine: paper ≤ 0.3 s, envelope ≤ 3 s.
//!
//! A plain `main` rather than criterion: one run is a fraction of a second to a few seconds,
//! and what matters is the whole pipeline's wall time, per stage, best and median of a few runs.
//! A config is benched by adding one line to `CONFIGS`.

use pulleygen::export::csv as table;
use pulleygen::export::write_atomic;
use pulleygen::search::{self, stage};
use std::path::Path;
use std::time::{Duration, Instant};

/// Each search config (relative to the package) and how many runs it gets.
const CONFIGS: &[(&str, usize)] = &[
    ("configs/paper-search.yaml", 7),
    ("configs/envelope-search.yaml", 3),
    ("configs/posts-search.yaml", 3),
];

fn main() {
    let dir = match tempfile::tempdir() {
        Ok(d) => d,
        Err(e) => {
            eprintln!("search bench: no temporary folder: {e}");
            std::process::exit(2);
        }
    };
    for &(config, runs) in CONFIGS {
        bench(config, runs, dir.path());
    }
}

/// Runs every stage of `config` `runs` times and prints the times.
fn bench(config: &str, runs: usize, dir: &Path) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(config);
    let spec = match search::spec::load(&path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("search bench: {e}");
            std::process::exit(2);
        }
    };
    println!(
        "{} ({config}), {} threads, {runs} runs (stages include their CSV output)",
        spec.base.name,
        rayon::current_num_threads()
    );
    let mut totals = Vec::new();
    let mut csv_times = Vec::new();
    let mut per_stage: Vec<Vec<Duration>> = vec![Vec::new(); spec.stages.len()];
    let cpu_start = cpu_ms();
    for _ in 0..runs {
        let start = Instant::now();
        let mut csv = Duration::ZERO;
        let mut previous = None;
        for (i, st) in spec.stages.iter().enumerate() {
            let t = Instant::now();
            let result = stage::run_one(&spec, i, st, previous.as_ref(), &())
                .unwrap_or_else(|e| panic!("stage {}: {e}", i + 1));
            let file = dir.join(format!("stage-{}.csv", i + 1));
            let c = Instant::now();
            write_atomic(&file, &table::stage_bytes(&result))
                .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            csv += c.elapsed();
            per_stage[i].push(t.elapsed());
            previous = result.ranges;
        }
        totals.push(start.elapsed());
        csv_times.push(csv);
    }
    let cpu = cpu_ms().map(|end| (end - cpu_start.unwrap_or(end)) / runs as f64);
    for (i, times) in per_stage.iter_mut().enumerate() {
        let (best, median) = best_median(times);
        println!(
            "  stage {} ({:6}): best {:7.1} ms, median {:7.1} ms",
            i + 1,
            spec.stages[i].name,
            ms(best),
            ms(median)
        );
    }
    let (best, median) = best_median(&mut totals);
    println!(
        "  {} stages + CSV: best {:7.1} ms, median {:7.1} ms",
        spec.stages.len(),
        ms(best),
        ms(median)
    );
    let (best, median) = best_median(&mut csv_times);
    println!(
        "  of which CSV (render + atomic write with fsync): best {:5.1} ms, median {:5.1} ms",
        ms(best),
        ms(median)
    );
    if let Some(cpu) = cpu {
        println!(
            "  CPU time per run, all threads: {cpu:.1} ms (wall on an otherwise idle machine ≈ CPU / threads + fsync)"
        );
    }
}

/// CPU time of all threads of this process so far (Linux schedstat, ns precision).
fn cpu_ms() -> Option<f64> {
    let tasks = std::fs::read_dir("/proc/self/task").ok()?;
    let mut total = 0.0;
    for t in tasks.flatten() {
        let text = std::fs::read_to_string(t.path().join("schedstat")).ok()?;
        total += text.split_whitespace().next()?.parse::<f64>().ok()?;
    }
    Some(total / 1e6)
}

fn best_median(t: &mut [Duration]) -> (Duration, Duration) {
    t.sort();
    (t[0], t[t.len() / 2])
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
