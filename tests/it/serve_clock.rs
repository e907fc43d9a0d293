//! A search's time limit counts from its own start, not from when it was queued: with a limit
//! of 3 s, a search queued behind one that runs its full 3 s still runs and finishes. (Counted
//! from creation, the queued search failed "over the time limit" with 0 sets done the moment it
//! started.) The server runs in this process, with `Config::search_time_limit` set; the second
//! search comes from another peer address (127.0.0.2), as one address has one search at a time.

use crate::common::*;
use crate::serve_support::send;
use pulleygen::serve::{self, Config};
use std::net::{IpAddr, Ipv4Addr, SocketAddr, TcpStream};
use std::path::PathBuf;
use std::time::{Duration, Instant};

const LIMIT: Duration = Duration::from_secs(3);

fn search(addr: SocketAddr, from: Ipv4Addr, config: &str) -> u64 {
    let body = std::fs::read(root().join(config)).expect("config");
    let head = format!("POST /api/search HTTP/1.1\r\nHost: {addr}");
    let stream = crate::serve_support::connect_from(IpAddr::V4(from), addr);
    let a = send(stream, &head, &body, Duration::from_secs(20));
    assert_eq!(a.status, Some(202), "{}", String::from_utf8_lossy(&a.body));
    a.json()["id"].as_u64().expect("id")
}

fn status(addr: SocketAddr, id: u64) -> serde_json::Value {
    let head = format!("GET /api/search/{id} HTTP/1.1\r\nHost: {addr}");
    let stream = TcpStream::connect(addr).expect("connect");
    send(stream, &head, b"", Duration::from_secs(20)).json()
}

#[test]
fn the_search_time_limit_counts_from_its_start() {
    let listener = serve::bind(SocketAddr::from(([127, 0, 0, 1], 0))).expect("bind");
    let addr = listener.local_addr().expect("address");
    let mut config = Config::new(String::new(), PathBuf::from("spec.yaml"));
    config.search_time_limit = LIMIT;
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = std::thread::spawn(move || {
        serve::run_until(listener, config, async {
            let _ = stopped.await;
        })
    });
    // ≈ 12 s of sets on an idle core: it runs into the limit.
    let long = search(
        addr,
        Ipv4Addr::new(127, 0, 0, 1),
        "configs/envelope-optimal.yaml",
    );
    let queued = search(addr, Ipv4Addr::new(127, 0, 0, 2), "configs/optimal.yaml");
    assert_eq!(status(addr, queued)["state"], "queued");
    let start = Instant::now();
    let (long_end, queued_end) = loop {
        let (l, q) = (status(addr, long), status(addr, queued));
        if !["queued", "running"]
            .iter()
            .any(|s| l["state"] == *s || q["state"] == *s)
        {
            break (l, q);
        }
        assert!(start.elapsed() < Duration::from_secs(60), "{l} {q}");
        std::thread::sleep(Duration::from_millis(100));
    };
    assert_eq!(long_end["state"], "failed", "{long_end}");
    assert_eq!(
        long_end["message"], "over the time limit of 3 s",
        "{long_end}"
    );
    assert!(long_end["done"].as_u64() > Some(0), "{long_end}");
    let ran_ms = long_end["elapsed_ms"].as_u64().expect("ms");
    assert!(ran_ms >= 3000, "{long_end}");
    assert_eq!(
        queued_end["state"], "done",
        "queued behind {ran_ms} ms: {queued_end}"
    );
    assert_eq!(queued_end["done"], queued_end["total"], "{queued_end}");
    assert!(
        queued_end["elapsed_ms"].as_u64() < Some(3000),
        "{queued_end}"
    );
    drop(stop);
    server.join().expect("server thread").expect("served");
}
