//! `pulleygen serve`'s API through the real binary and an HTTP client: every endpoint gives
//! the CLI's bytes and messages (check --json, build's files, the loader's located errors),
//! and refuses oversized and malformed requests with JSON errors.

use crate::common::*;
use crate::serve_support::Server;
use std::time::{Duration, Instant};

/// A config's path relative to the repository, as the CLI is given it.
fn in_repo(config: &std::path::Path) -> String {
    let relative = config.strip_prefix(root()).expect("in the repo");
    relative.display().to_string()
}

fn optimal() -> Vec<u8> {
    std::fs::read(root().join("configs/optimal.yaml")).expect("config")
}

/// Every pulley config (pairs and Arc BC spans other than 90° included): `/api/analyze`
/// answers `check --json`'s bytes (200, whether the design passed or not, as `check` exits 0
/// or 1).
#[test]
fn analyze_answers_check_json_byte_for_byte() {
    let server = Server::start(&root(), None);
    let configs = pulley_configs();
    for needed in ["pair.yaml", "range-120.yaml", "posts-optimal.yaml"] {
        assert!(
            configs.iter().any(|c| c.ends_with(needed)),
            "{needed}: {configs:?}"
        );
    }
    std::thread::scope(|scope| {
        for config in &configs {
            let server = &server;
            scope.spawn(move || {
                let name = in_repo(config);
                let text = std::fs::read(config).expect("config");
                let a = server.post("/api/analyze", &text);
                assert_eq!(a.content_type, "application/json", "{name}");
                let cli = run_in(&root(), &["check", "--json", &name]);
                let passed = cli.status.code() == Some(0);
                assert!(
                    passed || cli.status.code() == Some(1),
                    "{name}: {}",
                    stderr(&cli)
                );
                assert_eq!(a.status, 200, "{name} (passed: {passed})");
                assert!(
                    a.body == cli.stdout,
                    "{name}: the API's report differs from check --json"
                );
            });
        }
    });
}

/// Every spec of the bad corpus, posted as `spec.yaml`'s text, gets 400 with the message the
/// CLI prints for the file spec.yaml (after `pulleygen: error: `), each problem located.
#[test]
fn analyze_refuses_bad_specs_with_the_clis_located_messages() {
    let dir = tempfile::tempdir().expect("tmp");
    let server = Server::start(dir.path(), None);
    let mut located = 0;
    for entry in std::fs::read_dir(root().join("tests/bad")).expect("tests/bad") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "yaml") {
            continue;
        }
        let text = std::fs::read(&path).expect("bad spec");
        std::fs::write(dir.path().join("spec.yaml"), &text).expect("write");
        let cli = run_in(dir.path(), &["check", "spec.yaml"]);
        assert_eq!(cli.status.code(), Some(2), "{}", path.display());
        let cli_message = stderr(&cli);
        let cli_message = cli_message
            .trim_end()
            .strip_prefix("pulleygen: error: ")
            .expect("the CLI's error line");
        let a = server.post("/api/analyze", &text);
        assert_eq!(a.status, 400, "{}", path.display());
        let v = a.json();
        assert_eq!(v["error"], cli_message, "{}", path.display());
        assert_eq!(v["file"], "spec.yaml");
        let problems = v["problems"].as_array().expect("problems");
        assert!(!problems.is_empty(), "{}", path.display());
        for p in problems {
            let message = p["message"].as_str().expect("message");
            assert!(
                cli_message.contains(message),
                "{message:?} not in {cli_message:?}"
            );
            if let (Some(line), Some(column)) = (p["line"].as_u64(), p["column"].as_u64()) {
                assert!(message.starts_with(&format!("line {line} column {column}: ")));
                located += 1;
            }
        }
    }
    assert!(located >= 60, "only {located} located problems");
}

#[test]
fn oversized_and_malformed_bodies_get_json_errors() {
    let server = Server::start(&root(), None);
    let mut big = optimal();
    big.resize(pulleygen::serve::BODY_LIMIT + 1, b'\n');
    for path in [
        "/api/analyze",
        "/api/live",
        "/api/build?format=stl",
        "/api/search",
    ] {
        let a = server.post(path, &big);
        assert_eq!(a.status, 413, "{path}");
        assert!(
            a.json()["error"]
                .as_str()
                .expect("error")
                .contains("length limit")
        );
    }
    // A body of exactly the limit is read (here: the spec padded with blank lines).
    let mut at_limit = optimal();
    at_limit.resize(pulleygen::serve::BODY_LIMIT, b'\n');
    assert_eq!(server.post("/api/live", &at_limit).status, 200);
    let a = server.post("/api/analyze", b"pulleygen: 1\nname: \xff\xfe\n");
    assert_eq!(a.status, 400);
    assert!(
        a.json()["error"]
            .as_str()
            .expect("error")
            .contains("not UTF-8")
    );
    let a = server.post("/api/analyze", b"{ this is: [not yaml");
    assert_eq!(a.status, 400);
    assert!(
        a.json()["problems"][0]["line"].as_u64().is_some(),
        "{}",
        a.json()
    );
    let a = server.post("/api/build?format=png", &optimal());
    assert_eq!(a.status, 400);
    let e = a.json()["error"].as_str().expect("error").to_string();
    assert!(e.contains("format = png") && e.contains("cut-svg"), "{e}");
    let a = server.post("/api/build", &optimal());
    assert_eq!(a.status, 400);
    assert!(
        a.json()["error"]
            .as_str()
            .expect("error")
            .contains("format")
    );
    let a = server.get("/api/nothing");
    assert_eq!(a.status, 404);
    assert_eq!(a.json()["error"], "no such route");
    assert_eq!(server.get("/api/search/77").status, 404);
    assert_eq!(server.get("/api/search/x").json()["error"], "no search x");
}

/// Every pulley config: every file `build` writes, the same bytes through `/api/build` (a
/// pair's two-groove part included), and no part file where `build` writes none.
#[test]
fn build_gives_builds_files_byte_for_byte() {
    let out = tempfile::tempdir().expect("tmp");
    let server = Server::start(&root(), None);
    let formats = [
        "dxf", "stl", "svg", "json", "step", "3mf", "cut-svg", "shop",
    ];
    std::thread::scope(|scope| {
        for config in pulley_configs() {
            let (server, out) = (&server, out.path());
            scope.spawn(move || {
                let name = in_repo(&config);
                let o = run_in(&root(), &["build", &name, "-o", &out.display().to_string()]);
                assert!(
                    matches!(o.status.code(), Some(0 | 1)),
                    "{name}: {}",
                    stderr(&o)
                );
                let stem = config
                    .file_stem()
                    .expect("stem")
                    .to_string_lossy()
                    .to_string();
                let text = std::fs::read(&config).expect("config");
                for format in formats {
                    let file = match format {
                        "json" => "report.json".to_string(),
                        "cut-svg" => format!("{stem}-cut.svg"),
                        "shop" => format!("{stem}-shop.svg"),
                        ext => format!("{stem}.{ext}"),
                    };
                    let a = server.post(&format!("/api/build?format={format}"), &text);
                    match std::fs::read(out.join(&stem).join(&file)) {
                        Ok(built) => {
                            assert_eq!(a.status, 200, "{name} {format}");
                            assert_eq!(a.disposition, format!("attachment; filename=\"{file}\""));
                            assert!(
                                a.body == built,
                                "{name} {format}: {} bytes against build's {}",
                                a.body.len(),
                                built.len()
                            );
                        }
                        Err(_) => {
                            assert_eq!(a.status, 409, "{name} {format}: build wrote no {file}")
                        }
                    }
                }
            });
        }
    });
}

/// A design that fails validation gets no part files (409), as `build` writes none; with
/// allow_invalid the bytes are `build --allow-invalid`'s.
#[test]
fn build_of_a_failing_design_follows_builds_rule() {
    let text = optimal_with("l_oc: 36 ", "l_oc: 33 ");
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("spec.yaml"), &text).expect("write");
    let o = run_in(
        dir.path(),
        &["build", "spec.yaml", "-o", "out", "--allow-invalid"],
    );
    let server = Server::start(dir.path(), None);
    let a = server.post("/api/build?format=stl", text.as_bytes());
    if o.status.code() == Some(0) {
        panic!("the test's design passes validation: pick another");
    }
    assert_eq!(a.status, 409, "{}", String::from_utf8_lossy(&a.body));
    assert!(
        a.json()["error"]
            .as_str()
            .expect("error")
            .starts_with("no part files")
    );
    let stl = dir.path().join("out/optimal/optimal.stl");
    let a = server.post("/api/build?format=stl&allow_invalid=true", text.as_bytes());
    if stl.exists() {
        assert_eq!(a.status, 200);
        assert!(a.body == std::fs::read(&stl).expect("stl"));
    } else {
        assert_eq!(a.status, 409, "build wrote no STL, the API gives none");
    }
    let json = server.post("/api/build?format=json", text.as_bytes());
    assert_eq!(json.status, 200, "the report is always written");
}

#[test]
fn live_is_the_report_without_the_budget_and_the_view() {
    let server = Server::start(&root(), None);
    let a = server.post("/api/live", &optimal());
    assert_eq!(a.status, 200);
    let live = a.json();
    // The report's bytes: check --json's with the budget's section left out.
    let body = String::from_utf8(a.body.clone()).expect("utf-8");
    let report_text = &body["{\"report\":".len()..body.rfind(",\"view\":").expect("view")];
    let cli = run_in(&root(), &["check", "--json", "configs/optimal.yaml"]);
    let cli = String::from_utf8(cli.stdout).expect("utf-8");
    let lines: Vec<&str> = cli.lines().collect();
    let from = lines
        .iter()
        .position(|l| l.starts_with("  \"tolerance\": {"))
        .expect("budget");
    let to = from
        + lines[from..]
            .iter()
            .position(|l| *l == "  },")
            .expect("its end");
    let without = [&lines[..from], &lines[to + 1..]].concat().join("\n");
    assert!(
        report_text == without,
        "the live report is not check --json without the budget"
    );
    let report: serde_json::Value = serde_json::from_str(&cli).expect("json");
    let view = &live["view"];
    assert_eq!(view["passed"], true);
    let cables = view["cables"].as_array().expect("cables");
    assert_eq!(cables.len(), pulleygen::serve::live::CABLE_ANGLES);
    assert_eq!(cables[0]["angle_deg"].as_f64(), Some(0.0));
    assert_near!(
        cables[30]["angle_deg"].as_f64().expect("angle"),
        90.0,
        1e-12
    );
    // Point pins: the free lines start at F and end at E.
    let first = &cables[0]["points"];
    assert_eq!(first[0], serde_json::json!([-45.0, 2.0]));
    let n = first.as_array().expect("points").len();
    assert_eq!(first[n - 1], serde_json::json!([36.0, -20.0]));
    // The paper curve of the paper's own outline peaks at its e_peak.
    let peak = view["paper_curve"]
        .as_array()
        .expect("curve")
        .iter()
        .map(|p| p[1].as_f64().expect("e"))
        .fold(f64::MIN, f64::max);
    assert_near!(
        peak,
        report["validation"]["rotation"]["peak"]["error"]
            .as_f64()
            .expect("peak"),
        1e-9
    );
    assert_eq!(server.post("/api/live", b"pulleygen: 2").status, 400);
}

fn wait_for(server: &Server, id: u64) -> serde_json::Value {
    let start = Instant::now();
    loop {
        let s = server.get(&format!("/api/search/{id}")).json();
        if s["state"] != "running" && s["state"] != "queued" {
            return s;
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "search {id} runs too long: {s}"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn search_runs_one_at_a_time_per_address_and_its_winner_loads() {
    let server = Server::start(&root(), None);
    let a = server.post_as("/api/search", &optimal(), "t1");
    assert_eq!(a.status, 202);
    let id = a.json()["id"].as_u64().expect("id");
    let second = server.post_as("/api/search", &optimal(), "t1");
    let other = server.raw_from(
        std::net::IpAddr::from([127, 0, 0, 2]),
        &format!("POST /api/search HTTP/1.1\r\nHost: {}", server.addr),
        &optimal(),
        Duration::from_secs(20),
    );
    assert_eq!(other.status, Some(202), "another address may search");
    let s = wait_for(&server, id);
    if second.status != 409 {
        panic!(
            "a second search of one address was accepted: {}",
            second.json()
        );
    }
    assert_eq!(s["state"], "done", "{s}");
    assert_eq!(s["stage"], 2);
    assert_eq!(s["done"], s["total"]);
    let best = &s["best"];
    assert_eq!(best["steps"], 450);
    let yaml = best["yaml"].as_str().expect("yaml");
    let report = server.post("/api/analyze", yaml.as_bytes());
    assert_eq!(report.status, 200);
    // The paper's method: the search's figure is the solver's e_peak of the same spec.
    assert_near!(
        report.json()["e_peak"].as_f64().expect("e_peak"),
        best["e_peak"].as_f64().expect("e_peak"),
        1e-12
    );
    let params = best["params"].as_array().expect("params");
    assert_eq!(report.json()["spec"]["f"][0], params[0]);
    wait_for(&server, other.json()["id"].as_u64().expect("id"));
}

#[test]
fn a_search_can_be_cancelled() {
    let server = Server::start(&root(), None);
    let id = server.post_as("/api/search", &optimal(), "c").json()["id"]
        .as_u64()
        .expect("id");
    let a = server.delete(&format!("/api/search/{id}"));
    assert_eq!(a.status, 200);
    assert_eq!(a.json()["state"], "cancelled");
    assert_eq!(wait_for(&server, id)["state"], "cancelled");
    assert_eq!(server.post_as("/api/search", &optimal(), "c").status, 202);
    assert_eq!(server.post("/api/search", b"pulleygen: 2").status, 400);
}

#[test]
fn the_page_and_its_assets_are_served() {
    let server = Server::start(&root(), Some("configs/optimal.yaml"));
    let page = server.get("/");
    assert_eq!(page.status, 200);
    let html = String::from_utf8(page.body).expect("utf-8");
    assert!(html.contains("<textarea id=\"editor\""));
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "no external assets"
    );
    for (path, kind) in [
        ("/app.js", "text/javascript"),
        ("/fields.js", "text/javascript"),
        ("/draw.js", "text/javascript"),
        ("/style.css", "text/css"),
    ] {
        let a = server.get(path);
        assert_eq!((a.status, a.content_type.as_str()), (200, kind), "{path}");
        let text = String::from_utf8(a.body).expect("utf-8");
        assert!(
            !text.contains("https://"),
            "{path} loads nothing from outside"
        );
    }
    let spec = server.get("/api/spec").json();
    assert_eq!(spec["file"], "configs/optimal.yaml");
    assert_eq!(spec["text"].as_str().expect("text").as_bytes(), optimal());
}
