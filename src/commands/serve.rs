//! `pulleygen serve [SPEC] [--port 8080] [--host 127.0.0.1] [--allow-host NAME]… [--open]`: the
//! designer in the browser. Reads SPEC once (the only file the server touches; without one the page opens on
//! configs/optimal.yaml, compiled in), binds, prints the address and serves until Ctrl-C.

use super::Outcome;
use anyhow::Context;
use pulleygen::serve;
use std::io::Write;
use std::net::{SocketAddr, ToSocketAddrs};
use std::path::{Path, PathBuf};

/// The spec the page opens with when no SPEC is given.
const STARTER: &str = include_str!("../../configs/optimal.yaml");

pub fn run(
    spec: Option<&Path>,
    host: &str,
    port: u16,
    allow_host: &[String],
    open: bool,
) -> anyhow::Result<Outcome> {
    let mut config = match spec {
        Some(path) => serve::Config::new(pulleygen::spec::read_text(path)?, path.to_path_buf()),
        None => serve::Config::new(STARTER.to_string(), PathBuf::from("spec.yaml")),
    };
    for name in allow_host {
        let ok = !name.is_empty() && !name.contains(|c: char| c.is_whitespace() || c == '/');
        anyhow::ensure!(ok, "--allow-host {name:?}: expected a host name or address");
    }
    config.allowed_hosts = allow_host.to_vec();
    let addr = address(host, port)?;
    if !serve::is_loopback(&addr) {
        eprintln!(
            "pulleygen: warning: serving on {addr}, which other machines may reach; the \
             designer has no authentication (the default --host 127.0.0.1 keeps it local)"
        );
    }
    let listener = serve::bind(addr).with_context(|| format!("cannot listen on {addr}"))?;
    let url = format!("http://{}/", listener.local_addr()?);
    let mut out = std::io::stdout().lock();
    writeln!(out, "pulleygen serve: {url} (Ctrl-C stops)")?;
    out.flush()?;
    drop(out);
    if open {
        open_browser(&url);
    }
    serve::run(listener, config).context("the server stopped")?;
    Ok(Outcome::Success)
}

fn address(host: &str, port: u16) -> anyhow::Result<SocketAddr> {
    (host, port)
        .to_socket_addrs()
        .with_context(|| format!("--host {host}: not an address or a known host name"))?
        .next()
        .with_context(|| format!("--host {host}: no address"))
}

fn open_browser(url: &str) {
    if let Err(e) = std::process::Command::new("xdg-open").arg(url).spawn() {
        eprintln!("pulleygen: warning: --open: cannot run xdg-open: {e}; open {url} by hand");
    }
}
