//! `pulleygen serve` against the clients it must refuse or bound (issue 23), through the real
//! binary: Hosts other than its own names (DNS rebinding) and requests from other sites' pages
//! are refused, scripts and its own page are not; specs over the server's caps get located
//! 422s; searches are limited per peer address whatever id a client sends; connections that
//! send nothing do not crowd out the page; a client that leaves does not start its queued work;
//! headers and bodies that never arrive are cut off; Ctrl-C stops it with work in flight.
//!
//! The figures the tests expect (the caps, 256 connections, 32 waiting analyses, 10 s header
//! and body timeouts) are the ones docs/serve.md states.

use crate::common::*;
use crate::serve_support::{RawAnswer, Server};
use std::io::{Read, Write};
use std::net::{IpAddr, Ipv4Addr, TcpStream};
use std::time::{Duration, Instant};

const WAIT: Duration = Duration::from_secs(20);

fn optimal() -> Vec<u8> {
    std::fs::read(root().join("configs/optimal.yaml")).expect("config")
}

/// A search of ≈ 12 s on an idle core (the envelope method's 3 125 + 60 sets).
fn slow_search() -> Vec<u8> {
    std::fs::read(root().join("configs/envelope-optimal.yaml")).expect("config")
}

/// configs/optimal.yaml with a budget of 20 000 samples: tens of CPU-seconds, within the caps.
fn heavy() -> Vec<u8> {
    let mut text = optimal();
    text.extend_from_slice(b"tolerances: {samples: 20000}\n");
    text
}

fn get(server: &Server, path: &str, host: &str) -> RawAnswer {
    server.raw(&format!("GET {path} HTTP/1.1\r\nHost: {host}"), b"", WAIT)
}

/// A POST as a browser page sends it without asking first (`text/plain`), with `headers`.
fn post(server: &Server, path: &str, headers: &str, body: &[u8]) -> RawAnswer {
    let head = format!(
        "POST {path} HTTP/1.1\r\nHost: {}\r\nContent-Type: text/plain;charset=UTF-8{headers}",
        server.addr
    );
    server.raw(&head, body, WAIT)
}

fn text(a: &RawAnswer) -> String {
    String::from_utf8_lossy(&a.body).into_owned()
}

/// A DNS-rebinding page's requests name its own host: refused (421), the spec's text and path
/// never sent; the server's own names are answered.
#[test]
fn foreign_hosts_get_421_and_never_the_spec() {
    let server = Server::start(&root(), Some("configs/optimal.yaml"));
    let port = server.addr.port();
    let with_port = format!("evil.example:{port}");
    for host in [
        "evil.example",
        &with_port,
        "127.0.0.2",
        "localhost.evil.example",
    ] {
        let a = get(&server, "/api/spec", host);
        assert_eq!(a.status, Some(421), "Host {host}: {}", text(&a));
        let e = a.error();
        assert!(e.contains(host) && e.contains("--allow-host"), "{e}");
        assert!(!text(&a).contains("optimal"), "the refusal carries no spec");
    }
    let page = get(&server, "/", "evil.example");
    assert_eq!(page.status, Some(421));
    let a = post(&server, "/api/analyze", "", &optimal());
    assert_eq!(a.status, Some(200), "the test's own POST is answered");
    let head = format!("POST /api/analyze HTTP/1.1\r\nHost: evil.example:{port}");
    assert_eq!(server.raw(&head, &optimal(), WAIT).status, Some(421));
    // The absolute form names the host in the request line.
    let head =
        format!("GET http://evil.example:{port}/api/spec HTTP/1.1\r\nHost: 127.0.0.1:{port}");
    assert_eq!(server.raw(&head, b"", WAIT).status, Some(421));
    assert_eq!(
        server.raw("GET /api/spec HTTP/1.0", b"", WAIT).status,
        Some(421)
    );
    let own = [
        format!("127.0.0.1:{port}"),
        format!("localhost:{port}"),
        format!("[::1]:{port}"),
        "LocalHost".to_string(),
    ];
    for host in own {
        let a = get(&server, "/api/spec", &host);
        assert_eq!(a.status, Some(200), "Host {host}: {}", text(&a));
        assert_eq!(a.json()["file"], "configs/optimal.yaml");
    }
}

#[test]
fn allow_host_adds_names_the_server_answers_to() {
    let extra = ["--allow-host", "pulley.lan", "--allow-host", "10.1.2.3"];
    let server = Server::start_with(&root(), None, &extra);
    let port = server.addr.port();
    for host in [
        format!("pulley.lan:{port}"),
        "PULLEY.lan".into(),
        format!("10.1.2.3:{port}"),
    ] {
        assert_eq!(get(&server, "/api/spec", &host).status, Some(200), "{host}");
    }
    let a = get(&server, "/api/spec", "other.lan");
    assert_eq!(a.status, Some(421));
    assert!(a.error().contains("pulley.lan"), "{}", a.error());
    let o = run_in(&root(), &["serve", "--port", "0", "--allow-host", "a/b"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--allow-host \"a/b\""),
        "{}",
        stderr(&o)
    );
}

/// A page on another site (or on another port of this machine) may not make the browser run
/// work here: every POST and DELETE with a foreign Origin or Sec-Fetch-Site gets 403 before any
/// work starts.
#[test]
fn requests_from_other_sites_pages_get_403() {
    let server = Server::start(&root(), None);
    let port = server.addr.port();
    let foreign = [
        "\r\nOrigin: http://evil.example".to_string(),
        "\r\nOrigin: http://localhost:3000".to_string(),
        "\r\nOrigin: null".to_string(),
        "\r\nSec-Fetch-Site: cross-site".to_string(),
        format!("\r\nOrigin: http://127.0.0.1:{port}\r\nSec-Fetch-Site: same-site"),
    ];
    let routes = [
        "/api/analyze",
        "/api/live",
        "/api/build?format=stl",
        "/api/search",
    ];
    for route in routes {
        for headers in &foreign {
            let a = post(&server, route, headers, &optimal());
            assert_eq!(
                a.status,
                Some(403),
                "{route} with {headers:?}: {}",
                text(&a)
            );
            assert!(
                a.error().contains("may not drive this server"),
                "{}",
                a.error()
            );
        }
    }
    let id = server.post("/api/search", &optimal()).json()["id"]
        .as_u64()
        .expect("the test's own search");
    let head = format!(
        "DELETE /api/search/{id} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nOrigin: http://evil.example"
    );
    assert_eq!(server.raw(&head, b"", WAIT).status, Some(403));
    let s = server.get(&format!("/api/search/{id}")).json();
    assert_ne!(
        s["state"], "cancelled",
        "the foreign DELETE cancelled nothing: {s}"
    );
    assert_eq!(server.delete(&format!("/api/search/{id}")).status, 200);
}

/// curl and scripts send no Origin; the server's own page sends its own: both are answered.
#[test]
fn scripts_and_the_servers_own_page_may_post() {
    let server = Server::start(&root(), None);
    let port = server.addr.port();
    assert_eq!(post(&server, "/api/live", "", &optimal()).status, Some(200));
    let own = format!("\r\nOrigin: http://127.0.0.1:{port}\r\nSec-Fetch-Site: same-origin");
    assert_eq!(
        post(&server, "/api/live", &own, &optimal()).status,
        Some(200)
    );
    let typed = "\r\nSec-Fetch-Site: none";
    assert_eq!(
        post(&server, "/api/live", typed, &optimal()).status,
        Some(200)
    );
    let head = format!(
        "POST /api/live HTTP/1.1\r\nHost: localhost:{port}\r\nOrigin: http://localhost:{port}"
    );
    assert_eq!(server.raw(&head, &optimal(), WAIT).status, Some(200));
}

/// The line of `key:` in configs/optimal.yaml (1-based).
fn optimal_line(key: &str) -> u64 {
    let text = String::from_utf8(optimal()).expect("utf-8");
    text.lines()
        .position(|l| l.trim_start().starts_with(key))
        .expect("key") as u64
        + 1
}

fn assert_capped(a: &RawAnswer, path: &str, value: &str, cap: &str, line: u64) {
    assert_eq!(a.status, Some(422), "{path} = {value}: {}", text(a));
    let v = a.json();
    let p = &v["problems"][0];
    assert_eq!(p["path"], path, "{v}");
    assert_eq!(p["line"].as_u64(), Some(line), "{v}");
    assert!(p["column"].as_u64().is_some(), "{v}");
    let message = p["message"].as_str().expect("message");
    let named = format!("{path} = {value}: expected ");
    assert!(
        message.contains(&named) && message.contains(cap),
        "{message}"
    );
    assert!(v["error"].as_str().expect("error").contains(message), "{v}");
}

/// Steps and samples over the server's caps (which the CLI takes) get 422 on every route, each
/// problem naming the field, its value and the cap at the field's line, in the spec error's
/// shape; a spec at the step cap is answered.
#[test]
fn specs_over_the_caps_get_located_422s() {
    let server = Server::start(&root(), None);
    let steps_line = optimal_line("steps:");
    let steps = optimal_with("steps: 450", "steps: 100000");
    for route in [
        "/api/analyze",
        "/api/live",
        "/api/build?format=stl",
        "/api/search",
    ] {
        let a = post(&server, route, "", steps.as_bytes());
        assert_capped(
            &a,
            "solver.steps",
            "100000",
            "at most 2000 steps",
            steps_line,
        );
    }
    let text = String::from_utf8(optimal()).expect("utf-8");
    let end = text.lines().count() as u64 + 1;
    let samples = format!("{text}tolerances: {{samples: 100000}}\n");
    let a = post(&server, "/api/analyze", "", samples.as_bytes());
    assert_capped(
        &a,
        "tolerances.samples",
        "100000",
        "at most 20000 samples",
        end,
    );
    // Each within its cap, the budget's work (samples x steps) not: at N = 1000, 10 000 samples.
    let both = format!(
        "{}tolerances: {{samples: 15000}}\n",
        optimal_with("steps: 450", "steps: 1000")
    );
    let a = post(&server, "/api/build?format=json", "", both.as_bytes());
    assert_capped(
        &a,
        "tolerances.samples",
        "15000",
        "at most 10000 samples",
        end,
    );
    let at_cap = optimal_with("steps: 450", "steps: 2000");
    assert_eq!(
        post(&server, "/api/live", "", at_cap.as_bytes()).status,
        Some(200)
    );
}

/// "One search per client" keyed on `x-pulleygen-client` let rotating ids queue without end:
/// the limit is the peer address, one search queued or running each, so every further id from
/// 127.0.0.1 is refused, while another address may queue one.
#[test]
fn rotating_client_ids_are_refused() {
    let server = Server::start(&root(), None);
    let first = server.post_as("/api/search", &slow_search(), "rotating-0");
    assert_eq!(first.status, 202);
    let id = first.json()["id"].as_u64().expect("id");
    for i in 1..6 {
        let a = server.post_as("/api/search", &slow_search(), &format!("rotating-{i}"));
        assert_eq!(a.status, 409, "id rotating-{i} was accepted: {}", a.json());
        let e = a.json()["error"].as_str().expect("error").to_string();
        assert!(
            e.contains(&format!(
                "search {id} is still queued or running for 127.0.0.1"
            )),
            "{e}"
        );
    }
    assert_eq!(
        server.post("/api/search", &optimal()).status,
        409,
        "no id at all"
    );
    let other = IpAddr::V4(Ipv4Addr::new(127, 0, 0, 2));
    let head = format!("POST /api/search HTTP/1.1\r\nHost: {}", server.addr);
    let a = server.raw_from(other, &head, &optimal(), WAIT);
    assert_eq!(
        a.status,
        Some(202),
        "another address may search: {}",
        text(&a)
    );
    let queued = a.json()["id"].as_u64().expect("id");
    assert_eq!(
        server.get(&format!("/api/search/{queued}")).json()["state"],
        "queued"
    );
    assert_eq!(
        server.raw_from(other, &head, &optimal(), WAIT).status,
        Some(409)
    );
    assert_eq!(server.delete(&format!("/api/search/{id}")).status, 200);
    assert_eq!(
        server.post_as("/api/search", &optimal(), "again").status,
        202
    );
}

/// Connections that send half a header and then nothing: past the connection limit (256) each
/// new connection closes the one idle the longest, so the page's request is answered at once.
#[test]
fn connections_that_send_nothing_do_not_crowd_out_the_page() {
    let server = Server::start(&root(), None);
    let idle: Vec<TcpStream> = (0..256 + 20)
        .map(|_| {
            let mut s = TcpStream::connect(server.addr).expect("connect");
            s.write_all(b"GET /api/spec HTTP/1.1\r\nHost: 127.0.0.1\r\n")
                .expect("half");
            s
        })
        .collect();
    std::thread::sleep(Duration::from_millis(300));
    let start = Instant::now();
    let a = post(&server, "/api/live", "", &optimal());
    assert_eq!(a.status, Some(200), "{}", text(&a));
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
    let closed = idle[..20]
        .iter()
        .filter(|s| closed_within(s, Duration::from_secs(2)))
        .count();
    assert_eq!(
        closed, 20,
        "the 20 oldest idle connections were closed to make room"
    );
    let newest = idle.last().expect("idle");
    assert!(
        !closed_within(newest, Duration::from_millis(100)),
        "the newest stays open"
    );
}

/// Whether the server closed `s` (end of stream or reset) within `within`.
fn closed_within(mut s: &TcpStream, within: Duration) -> bool {
    s.set_read_timeout(Some(within)).expect("timeout");
    let mut byte = [0u8; 1];
    loop {
        match s.read(&mut byte) {
            Ok(0) => return true,
            Ok(_) => continue,
            Err(e) => {
                return !matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                );
            }
        }
    }
}

/// A header that never ends is cut off after the header timeout (10 s), a body that never
/// arrives gets 408 after the body timeout (10 s).
#[test]
fn headers_and_bodies_that_never_arrive_are_cut_off() {
    let server = Server::start(&root(), None);
    let start = Instant::now();
    let mut header = TcpStream::connect(server.addr).expect("connect");
    header
        .write_all(b"GET /api/spec HTTP/1.1\r\nHost: 127.0.0.1\r\n")
        .expect("half");
    let mut body = TcpStream::connect(server.addr).expect("connect");
    let head = format!(
        "POST /api/live HTTP/1.1\r\nHost: {}\r\nContent-Length: 100\r\n\r\npulleygen: 1\n",
        server.addr
    );
    body.write_all(head.as_bytes()).expect("part of the body");
    assert!(
        closed_within(&header, Duration::from_secs(16)),
        "the half header is still open"
    );
    let cut = start.elapsed();
    assert!(
        cut >= Duration::from_secs(9) && cut < Duration::from_secs(16),
        "{cut:?}"
    );
    body.set_read_timeout(Some(Duration::from_secs(10)))
        .expect("timeout");
    let mut answer = String::new();
    let _ = body.read_to_string(&mut answer);
    assert!(answer.starts_with("HTTP/1.1 408"), "{answer:?}");
    assert!(answer.contains("did not arrive within 10 s"), "{answer:?}");
}

fn load(server: &Server) -> serde_json::Value {
    let a = server.get("/api/load");
    assert_eq!(a.status, 200, "GET /api/load");
    a.json()
}

fn wait_until(what: &str, server: &Server, mut ok: impl FnMut(&serde_json::Value) -> bool) {
    let start = Instant::now();
    loop {
        let l = load(server);
        if ok(&l) {
            return;
        }
        assert!(start.elapsed() < WAIT, "waited {WAIT:?} for {what}: {l}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Requests that wait for a worker are bounded (32; the next gets 503 at once), and one whose
/// client leaves is dropped without its work ever starting.
#[test]
fn queued_work_is_bounded_and_never_starts_for_a_client_that_left() {
    let server = Server::start(&root(), None);
    let size = load(&server)["analyze"]["size"].as_u64().expect("workers") as usize;
    let head = format!("POST /api/analyze HTTP/1.1\r\nHost: {}", server.addr);
    let send = |s: &mut TcpStream| {
        let request = format!("{head}\r\nContent-Length: {}\r\n\r\n", heavy().len());
        s.write_all(request.as_bytes()).expect("head");
        s.write_all(&heavy()).expect("body");
    };
    let mut busy = Vec::new();
    for _ in 0..size {
        let mut s = TcpStream::connect(server.addr).expect("connect");
        send(&mut s);
        busy.push(s);
    }
    wait_until("every worker busy", &server, |l| {
        l["analyze"]["busy"] == size
    });
    let mut waiting = Vec::new();
    for _ in 0..32 {
        let mut s = TcpStream::connect(server.addr).expect("connect");
        send(&mut s);
        waiting.push(s);
    }
    wait_until("32 waiting", &server, |l| l["analyze"]["waiting"] == 32);
    let start = Instant::now();
    let over = post(&server, "/api/analyze", "", &heavy());
    assert_eq!(over.status, Some(503), "{}", text(&over));
    assert!(over.error().contains("busy"), "{}", over.error());
    assert!(
        start.elapsed() < Duration::from_secs(5),
        "refused at once: {:?}",
        start.elapsed()
    );
    drop(waiting);
    wait_until("the waiting requests dropped", &server, |l| {
        l["analyze"]["waiting"] == 0
    });
    let l = load(&server);
    assert_eq!(
        l["analyze"]["started"], size,
        "work started for clients that left: {l}"
    );
    assert_eq!(l["analyze"]["busy"], size, "{l}");
}

/// Ctrl-C (SIGINT) with analyses of tens of CPU-seconds in flight: the process is gone within
/// the shutdown grace (1 s) and a little.
#[test]
fn ctrl_c_stops_it_at_once_with_work_in_flight() {
    let mut server = Server::start(&root(), None);
    let addr = server.addr;
    let streams: Vec<TcpStream> = (0..3)
        .map(|_| {
            let mut s = TcpStream::connect(addr).expect("connect");
            let head = format!(
                "POST /api/analyze HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\n\r\n",
                heavy().len()
            );
            s.write_all(head.as_bytes()).expect("head");
            s.write_all(&heavy()).expect("body");
            s
        })
        .collect();
    std::thread::sleep(Duration::from_secs(1));
    let stopped = server.interrupt(Duration::from_secs(10));
    assert!(
        stopped.is_some_and(|t| t < Duration::from_secs(3)),
        "SIGINT to exit: {stopped:?}"
    );
    drop(streams);
}

/// Analyses whose clients leave while they run give their workers back within seconds: each
/// is a Monte Carlo of 20 000 samples (about 36 CPU-s of lays), which before ran to its end
/// for no one.
#[test]
fn running_work_stops_when_its_client_leaves() {
    let server = Server::start(&root(), None);
    let size = load(&server)["analyze"]["size"].as_u64().expect("workers") as usize;
    let head = format!("POST /api/analyze HTTP/1.1\r\nHost: {}", server.addr);
    let mut busy = Vec::new();
    for _ in 0..size {
        let mut s = TcpStream::connect(server.addr).expect("connect");
        let request = format!("{head}\r\nContent-Length: {}\r\n\r\n", heavy().len());
        s.write_all(request.as_bytes()).expect("head");
        s.write_all(&heavy()).expect("body");
        busy.push(s);
    }
    wait_until("every worker busy", &server, |l| {
        l["analyze"]["busy"] == size
    });
    // Into the Monte Carlo (the analysis before it takes well under a second).
    std::thread::sleep(Duration::from_secs(2));
    let left = Instant::now();
    drop(busy);
    wait_until("the workers free", &server, |l| l["analyze"]["busy"] == 0);
    assert!(
        left.elapsed() < Duration::from_secs(6),
        "the workers came free {:?} after their clients left",
        left.elapsed()
    );
    // And they serve the next request.
    let next = post(&server, "/api/analyze", "", &optimal());
    assert_eq!(next.status, Some(200), "{}", text(&next));
}
