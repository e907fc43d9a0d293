//! `build` of configs/optimal.yaml with every format, in memory (target ≤ 0.2 s in release):
//! load + solve + close + validate (rotation check) + part (solid, plates) + render
//! DXF/STL/SVG/JSON (the report carries the tolerance budget), and the budget alone.
//! `cargo bench --bench build` prints the figures.

use criterion::{Criterion, criterion_group, criterion_main};
use pulleygen::analysis::{self};
use pulleygen::export::Format;
use std::hint::black_box;
use std::path::Path;

fn build(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/optimal.yaml");
    let mut group = c.benchmark_group("build configs/optimal.yaml");
    group.sample_size(20);
    group.bench_function("load + analyse + render all formats", |b| {
        b.iter(|| {
            let spec = pulleygen::spec::load(black_box(&path)).expect("config loads");
            let analysis = analysis::analyse(spec);
            pulleygen::jobs::render(&analysis, &Format::ALL, true).expect("renders")
        })
    });
    let analysis = analysis::analyse(pulleygen::spec::load(&path).expect("config loads"));
    group.bench_function("analyse only (solve, validate, make part)", |b| {
        b.iter(|| analysis::analyse(black_box(analysis.spec.clone())))
    });
    group.bench_function(
        "tolerance budget (N = 450, 1000 samples; target ≤ 2 s)",
        |b| b.iter(|| analysis::tolerance_budget(black_box(&analysis))),
    );
    for format in Format::ALL {
        group.bench_function(format!("render {}", format.name()), |b| {
            b.iter(|| {
                pulleygen::jobs::render(black_box(&analysis), &[format], true).expect("renders")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, build);
criterion_main!(benches);
