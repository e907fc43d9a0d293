//! The connections: accepted on the listener, each served by hyper's HTTP/1 with a header
//! timeout, at most `MAX_CONNECTIONS` open, and all closed within `SHUTDOWN_GRACE` of the stop
//! signal.
//!
//! Takes the listener, the router and a stop signal; gives the accept loop (`serve`) and the
//! figures of the open connections (`Connections`). A client that opens connections and sends
//! nothing (or half a header) must not crowd out the page: at the limit a new connection takes
//! the place of the open one idle the longest (no request in flight: one that never sent a
//! whole header, or a keep-alive connection between requests), and only when every connection
//! is busy is the new one answered 503 and closed. `HEADER_TIMEOUT` closes a connection whose
//! next request header has not arrived in time (also an idle keep-alive one). Each request
//! carries its peer's address (`ConnectInfo`), which the search limits key on.

use axum::Router;
use axum::extract::ConnectInfo;
use hyper::body::Incoming;
use hyper::service::Service as _;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use serde::Serialize;
use std::collections::BTreeMap;
use std::future::Future;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tokio::io::AsyncWriteExt;
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{Notify, watch};
use tokio::task::JoinSet;

/// Most connections open at once (below the usual limit of 1024 open files).
pub const MAX_CONNECTIONS: usize = 256;
/// Longest a request header may take to arrive (from the connection's start, or the end of
/// the previous answer).
pub const HEADER_TIMEOUT: Duration = Duration::from_secs(10);
/// Longest the server waits for answers in flight once it is told to stop.
pub const SHUTDOWN_GRACE: Duration = Duration::from_secs(1);

/// One open connection.
#[derive(Debug, Default)]
struct OpenConnection {
    /// Requests in flight.
    busy: AtomicUsize,
    /// When it was last accepted or sent a request (a tick of `Connections::clock`).
    active: AtomicU64,
    /// Told to close to make room.
    evict: Notify,
}

/// The open connections.
#[derive(Debug, Default)]
pub struct Connections {
    open: Mutex<BTreeMap<u64, Arc<OpenConnection>>>,
    clock: AtomicU64,
    evicted: AtomicU64,
    refused: AtomicU64,
}

/// Their figures now (`GET /api/load`).
#[derive(Debug, Serialize)]
pub struct ConnectionFigures {
    /// Open now.
    pub open: usize,
    /// Most open at once.
    pub limit: usize,
    /// Closed to make room for a new one.
    pub evicted: u64,
    /// Refused because every open one was busy.
    pub refused: u64,
}

impl Connections {
    fn tick(&self) -> u64 {
        self.clock.fetch_add(1, Ordering::SeqCst)
    }

    /// A slot for a new connection, evicting the longest idle one at the limit; `None` when
    /// every open connection is busy.
    fn admit(&self, id: u64) -> Option<Arc<OpenConnection>> {
        let mut open = self.open.lock().unwrap_or_else(|p| p.into_inner());
        if open.len() >= MAX_CONNECTIONS {
            let idle = open
                .iter()
                .filter(|(_, s)| s.busy.load(Ordering::SeqCst) == 0)
                .min_by_key(|(_, s)| s.active.load(Ordering::SeqCst))
                .map(|(k, _)| *k);
            let Some(idle) = idle else {
                self.refused.fetch_add(1, Ordering::SeqCst);
                return None;
            };
            if let Some(slot) = open.remove(&idle) {
                slot.evict.notify_one();
                self.evicted.fetch_add(1, Ordering::SeqCst);
            }
        }
        let slot = Arc::new(OpenConnection::default());
        slot.active.store(self.tick(), Ordering::SeqCst);
        open.insert(id, slot.clone());
        Some(slot)
    }

    fn close(&self, id: u64) {
        self.open
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .remove(&id);
    }

    /// Their figures now.
    pub fn figures(&self) -> ConnectionFigures {
        ConnectionFigures {
            open: self.open.lock().unwrap_or_else(|p| p.into_inner()).len(),
            limit: MAX_CONNECTIONS,
            evicted: self.evicted.load(Ordering::SeqCst),
            refused: self.refused.load(Ordering::SeqCst),
        }
    }
}

/// Serves `app` on `listener` until `stop` completes, then gives the answers in flight
/// `SHUTDOWN_GRACE` and drops every connection.
pub async fn serve(
    listener: TcpListener,
    app: Router,
    connections: Arc<Connections>,
    stop: impl Future<Output = ()>,
) {
    let (stopping, stop_rx) = watch::channel(false);
    let mut tasks = JoinSet::new();
    let mut next_id = 0u64;
    tokio::pin!(stop);
    loop {
        let accepted = tokio::select! {
            a = listener.accept() => a,
            () = &mut stop => break,
        };
        while tasks.try_join_next().is_some() {}
        let (stream, peer) = match accepted {
            Ok(a) => a,
            // Out of file descriptors (or a connection reset before it was accepted): wait a
            // moment instead of spinning on the error.
            Err(_) => {
                tokio::time::sleep(Duration::from_millis(50)).await;
                continue;
            }
        };
        next_id += 1;
        let Some(slot) = connections.admit(next_id) else {
            tasks.spawn(refuse(stream));
            continue;
        };
        let (app, connections, stop_rx) = (app.clone(), connections.clone(), stop_rx.clone());
        let id = next_id;
        tasks.spawn(async move {
            connection(stream, peer, app, connections.clone(), slot, stop_rx).await;
            connections.close(id);
        });
    }
    let _ = stopping.send(true);
    let _ = tokio::time::timeout(SHUTDOWN_GRACE, async {
        while tasks.join_next().await.is_some() {}
    })
    .await;
    tasks.abort_all();
}

/// Counts a request in flight on its connection until it is answered or dropped.
struct InFlight(Arc<OpenConnection>);

impl Drop for InFlight {
    fn drop(&mut self) {
        self.0.busy.fetch_sub(1, Ordering::SeqCst);
    }
}

async fn connection(
    stream: TcpStream,
    peer: SocketAddr,
    app: Router,
    connections: Arc<Connections>,
    slot: Arc<OpenConnection>,
    mut stop: watch::Receiver<bool>,
) {
    let router = TowerToHyperService::new(app);
    let counted = slot.clone();
    let service = hyper::service::service_fn(move |mut request: hyper::Request<Incoming>| {
        counted.busy.fetch_add(1, Ordering::SeqCst);
        counted.active.store(connections.tick(), Ordering::SeqCst);
        let in_flight = InFlight(counted.clone());
        request.extensions_mut().insert(ConnectInfo(peer));
        let answer = router.call(request);
        async move {
            let answer = answer.await;
            drop(in_flight);
            answer
        }
    });
    let mut builder = hyper::server::conn::http1::Builder::new();
    builder
        .timer(TokioTimer::new())
        .header_read_timeout(HEADER_TIMEOUT);
    let conn = builder.serve_connection(TokioIo::new(stream), service);
    tokio::pin!(conn);
    let mut stopping = false;
    loop {
        tokio::select! {
            _ = conn.as_mut() => return,
            () = slot.evict.notified() => return,
            changed = stop.changed(), if !stopping => {
                stopping = true;
                if changed.is_ok() {
                    conn.as_mut().graceful_shutdown();
                }
            }
        }
    }
}

/// 503 to a connection over the limit, then close it.
async fn refuse(mut stream: TcpStream) {
    let body = format!(
        "{{\"error\":\"the server has {MAX_CONNECTIONS} connections open, all busy; try again \
         shortly\"}}"
    );
    let answer = format!(
        "HTTP/1.1 503 Service Unavailable\r\ncontent-type: application/json\r\n\
         content-length: {}\r\nretry-after: 1\r\nconnection: close\r\n\r\n{body}",
        body.len()
    );
    let _ = tokio::time::timeout(Duration::from_secs(1), stream.write_all(answer.as_bytes())).await;
}
