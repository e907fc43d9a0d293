//! `pulleygen serve`: the designer in the browser, a local HTTP server over the pipeline.
//!
//! Takes the spec text to start from (and the path it came from, the only file the server
//! reads, once, before it starts); gives a server on a bound `TcpListener` that serves one page
//! (assets compiled in, `assets`) and a JSON API (`api`): the report of a spec exactly as
//! `check --json` prints it, every file `build` writes rendered in memory by the same pipeline,
//! the page's live view (`live`) and a small staged search around a spec (`search`). Nothing
//! here prints or touches files; the command prints the address.
//!
//! Bounded for any client that reaches it (docs/serve.md says what is refused): `guard` lets
//! only this server's own names and page drive it, `caps` refuses specs over the server's caps,
//! `pool` runs the work on a few workers with a queue and deadlines, `net` limits the
//! connections and their header time, `searches` keys the search limits on the peer address;
//! Ctrl-C stops it within `net::SHUTDOWN_GRACE`.
//!
//! Layout: `Config`, `bind` and `run` here; `api` the routes and handlers, `errors` the JSON
//! error bodies, `live` the page's view, `search` a search job, `searches` the server's jobs,
//! `assets` the page.

mod api;
mod assets;
pub mod caps;
mod errors;
pub mod guard;
pub mod live;
pub mod net;
mod pool;
pub mod search;
pub mod searches;

pub use api::DEADLINE;
pub use guard::BODY_LIMIT;

use std::net::{SocketAddr, TcpListener};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

/// What the server starts from.
#[derive(Clone, Debug)]
pub struct Config {
    /// The spec text the page opens with.
    pub initial: String,
    /// The file name errors and downloads are named after (the SPEC path, or `spec.yaml`).
    pub file: PathBuf,
    /// Host names the server answers to besides localhost, 127.0.0.1, [::1] and the bound
    /// address (`--allow-host`).
    pub allowed_hosts: Vec<String>,
    /// Longest a search may run, from its start (`search::TIME_LIMIT`).
    pub search_time_limit: Duration,
}

impl Config {
    /// A server over `initial` (named `file`) with the default limits and no extra host names.
    pub fn new(initial: String, file: PathBuf) -> Config {
        Config {
            initial,
            file,
            allowed_hosts: Vec::new(),
            search_time_limit: search::TIME_LIMIT,
        }
    }
}

/// Binds `addr` (port 0: any free port).
pub fn bind(addr: SocketAddr) -> std::io::Result<TcpListener> {
    let listener = TcpListener::bind(addr)?;
    listener.set_nonblocking(true)?;
    Ok(listener)
}

/// Whether serving on `host` exposes the designer beyond this machine.
pub fn is_loopback(addr: &SocketAddr) -> bool {
    addr.ip().is_loopback()
}

/// Serves `config` on `listener` until the process is interrupted (Ctrl-C).
pub fn run(listener: TcpListener, config: Config) -> std::io::Result<()> {
    run_until(listener, config, async {
        let _ = tokio::signal::ctrl_c().await;
    })
}

/// Serves `config` on `listener` until `stop` completes: then the answers in flight get
/// `net::SHUTDOWN_GRACE`, searches are cancelled, and it returns without waiting for work still
/// running (a process that then ends takes it along).
pub fn run_until(
    listener: TcpListener,
    config: Config,
    stop: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let bound = listener.local_addr()?;
    let hosts = guard::Hosts::new(bound, &config.allowed_hosts);
    let connections = Arc::new(net::Connections::default());
    let state = Arc::new(api::AppState::new(config, connections.clone()));
    let served = runtime.block_on({
        let state = state.clone();
        async move {
            let listener = tokio::net::TcpListener::from_std(listener)?;
            net::serve(listener, api::router(state, hosts), connections, stop).await;
            Ok(())
        }
    });
    state.searches.cancel_all();
    runtime.shutdown_background();
    served
}
