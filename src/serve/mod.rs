//! `pulleygen serve`: the designer in the browser, a local HTTP server over the pipeline.
//!
//! Takes the spec text to start from (and the path it came from, the only file the server
//! reads, once, before it starts); gives a server on a bound `TcpListener` that serves one page
//! (assets compiled in, `assets`) and a JSON API (`api`): the report of a spec exactly as
//! `check --json` prints it, every file `build` writes rendered in memory by the same pipeline,
//! the page's live view (`live`) and a small staged search around a spec (`search`). Nothing
//! here prints or touches files; the command prints the address.
//!
//! Layout: `Config`, `bind` and `run` here; `api` the routes and handlers, `errors` the JSON
//! error bodies, `live` the page's view, `search` the search jobs, `assets` the page.

mod api;
mod assets;
mod errors;
pub mod live;
pub mod search;

pub use api::{BODY_LIMIT, router};

use std::net::{SocketAddr, TcpListener};
use std::path::PathBuf;

/// What the server starts from.
#[derive(Clone, Debug)]
pub struct Config {
    /// The spec text the page opens with.
    pub initial: String,
    /// The file name errors and downloads are named after (the SPEC path, or `spec.yaml`).
    pub file: PathBuf,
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
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        let listener = tokio::net::TcpListener::from_std(listener)?;
        let app = router(config);
        axum::serve(
            listener,
            app.into_make_service_with_connect_info::<SocketAddr>(),
        )
        .with_graceful_shutdown(async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
    })
}
