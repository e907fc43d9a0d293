//! `pulleygen serve`'s analyze round trip for configs/optimal.yaml (N = 450) over HTTP on
//! 127.0.0.1 (goal ≤ 20 ms on the 2-core machine): the page's `POST /api/live` (the report
//! without the tolerance budget, plus the drawing's cables and curves) and `POST /api/analyze`
//! (check --json's bytes, which carry the budget's 1000-sample Monte Carlo), and the live answer
//! made in-process without HTTP. `cargo bench --bench serve` prints the figures.

use criterion::{Criterion, criterion_group, criterion_main};
use pulleygen::serve::{self, Config};
use std::net::SocketAddr;
use std::path::{Path, PathBuf};

fn start() -> String {
    let listener = serve::bind(SocketAddr::from(([127, 0, 0, 1], 0))).expect("bind");
    let url = format!("http://{}", listener.local_addr().expect("address"));
    let config = Config::new(String::new(), PathBuf::from("spec.yaml"));
    std::thread::spawn(move || serve::run(listener, config));
    url
}

fn round_trip(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/optimal.yaml");
    let text = std::fs::read(&path).expect("config");
    let url = start();
    let agent: ureq::Agent = ureq::Agent::config_builder().build().into();
    let post = |route: &str| {
        let r = agent
            .post(format!("{url}{route}"))
            .send(&text[..])
            .expect("200");
        r.into_body()
            .with_config()
            .limit(1 << 30)
            .read_to_vec()
            .expect("body")
    };
    let mut group = c.benchmark_group("serve configs/optimal.yaml (N = 450)");
    group.sample_size(20);
    group.bench_function("POST /api/live round trip (goal ≤ 20 ms)", |b| {
        b.iter(|| post("/api/live"))
    });
    group.bench_function(
        "POST /api/analyze round trip (check --json, with the budget)",
        |b| b.iter(|| post("/api/analyze")),
    );
    let spec = pulleygen::spec::parse(std::str::from_utf8(&text).expect("utf-8"), &path)
        .expect("config loads");
    group.bench_function("live answer in-process (analyse + JSON, no HTTP)", |b| {
        b.iter(|| serve::live::answer(&pulleygen::jobs::Job::analyse(spec.clone())).expect("json"))
    });
    group.finish();
}

criterion_group!(benches, round_trip);
criterion_main!(benches);
