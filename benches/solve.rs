//! One solve of the paper's optimum at N = 90 and N = 450 (targets on a 2-core machine:
//! ≤ 20 µs and ≤ 100 µs in release). `cargo bench --bench solve` prints the figures.

use criterion::{Criterion, criterion_group, criterion_main};
use pulleygen::{Design, SolverOptions, profile};
use std::hint::black_box;

fn solve(c: &mut Criterion) {
    let design = Design::paper_optimum();
    for n in [90, 450] {
        let options = SolverOptions {
            steps: n,
            ..SolverOptions::default()
        };
        c.bench_function(&format!("solve paper optimum N={n} (full profile)"), |b| {
            b.iter(|| profile::solve(black_box(&design), black_box(&options)))
        });
        c.bench_function(
            &format!("evaluate paper optimum N={n} (summary only)"),
            |b| b.iter(|| profile::evaluate(black_box(&design), black_box(&options))),
        );
    }
}

criterion_group!(benches, solve);
criterion_main!(benches);
