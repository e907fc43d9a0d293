//! Who may drive the server: the Host every request names, the Origin of every request that
//! changes something, and the time a request body may take to arrive.
//!
//! A web page on another site can make a browser send requests here in two ways: by DNS
//! rebinding (its own name made to resolve to 127.0.0.1, so the browser sends
//! `Host: evil.example` and lets the page read every answer), and by a cross-origin POST, which
//! a browser sends without asking first when its body is `text/plain`. So:
//! - a Host other than localhost, 127.0.0.1, [::1], the bound address or an `--allow-host`
//!   name gets 421 (a browser always sends the Host it resolved; no Host at all is refused too);
//! - a POST or DELETE whose `Origin` is not this server's own (`http://` and the request's
//!   Host), or whose `Sec-Fetch-Site` says another site sent it, gets 403. A request with
//!   neither header comes from no browser page (curl, a script) and passes, as it does on the
//!   dev servers this follows (Vite's `server.allowedHosts`, Jupyter's local-host check).
//!
//! Takes the bound address and the extra names; gives the middleware (`check`) and the body
//! reader (`read_body`: `BODY_TIMEOUT`, `BODY_LIMIT`).

use super::errors::json_error;
use axum::body::{Body, Bytes};
use axum::extract::{Request, State};
use axum::http::{HeaderMap, Method, StatusCode, header};
use axum::middleware::Next;
use axum::response::Response;
use http_body_util::{BodyExt, LengthLimitError, Limited};
use std::net::{IpAddr, SocketAddr};
use std::sync::Arc;
use std::time::Duration;

/// Largest request body (1 MiB).
pub const BODY_LIMIT: usize = 1 << 20;
/// Longest a request body may take to arrive once its header has.
pub const BODY_TIMEOUT: Duration = Duration::from_secs(10);

/// The host names a request may name (lower case, IPv6 in brackets, no port).
#[derive(Clone, Debug)]
pub struct Hosts {
    names: Vec<String>,
}

impl Hosts {
    /// localhost, 127.0.0.1, [::1], the bound address unless it is 0.0.0.0 or [::], and `extra`.
    pub fn new(bound: SocketAddr, extra: &[String]) -> Hosts {
        let mut names: Vec<String> = ["localhost", "127.0.0.1", "[::1]"].map(String::from).into();
        if !bound.ip().is_unspecified() {
            names.push(ip_name(bound.ip()));
        }
        for e in extra {
            names.push(match e.parse::<IpAddr>() {
                Ok(ip) => ip_name(ip),
                Err(_) => normal(host_part(e)),
            });
        }
        names.sort();
        names.dedup();
        Hosts { names }
    }

    /// Whether a Host header's value (`name[:port]`) names this server.
    pub fn allows(&self, host: &str) -> bool {
        let name = normal(host_part(host));
        self.names.contains(&name)
    }

    /// The names, for messages.
    pub fn names(&self) -> &[String] {
        &self.names
    }
}

fn ip_name(ip: IpAddr) -> String {
    match ip {
        IpAddr::V4(v4) => v4.to_string(),
        IpAddr::V6(v6) => format!("[{v6}]"),
    }
}

/// `name` of `name:port` (`[v6]` of `[v6]:port`).
fn host_part(host: &str) -> &str {
    if host.starts_with('[') {
        return host.find(']').map_or(host, |end| &host[..=end]);
    }
    match host.rsplit_once(':') {
        Some((name, port)) if port.bytes().all(|b| b.is_ascii_digit()) => name,
        _ => host,
    }
}

/// Lower case, without the root's trailing dot (`LocalHost.` is `localhost`).
fn normal(name: &str) -> String {
    name.trim_end_matches('.').to_ascii_lowercase()
}

/// The Host a request names: its absolute URI's authority, else its Host header.
fn request_host<'a>(uri: &'a axum::http::Uri, headers: &'a HeaderMap) -> Option<&'a str> {
    if let Some(a) = uri.authority() {
        return Some(a.as_str());
    }
    headers.get(header::HOST).and_then(|v| v.to_str().ok())
}

/// Why a request that changes something is refused: a browser says another site sent it.
fn foreign(headers: &HeaderMap, host: &str) -> Option<String> {
    let text = |name| {
        headers
            .get(name)
            .map(|v| v.to_str().unwrap_or("(not text)"))
    };
    if let Some(site) = text("sec-fetch-site") {
        if site.eq_ignore_ascii_case("cross-site") || site.eq_ignore_ascii_case("same-site") {
            return Some(format!(
                "a request from another site (Sec-Fetch-Site: {site}) may not drive this server"
            ));
        }
    }
    let origin = text(header::ORIGIN.as_str())?;
    let own = format!("http://{host}");
    if origin.eq_ignore_ascii_case(&own) {
        return None;
    }
    Some(format!(
        "a request from the page at Origin {origin} may not drive this server (only its own \
         page, {own}, may)"
    ))
}

/// The middleware: 421 for a Host not allowed, 403 for a POST or DELETE from another site.
pub async fn check(State(hosts): State<Arc<Hosts>>, request: Request, next: Next) -> Response {
    let Some(host) = request_host(request.uri(), request.headers()) else {
        return json_error(StatusCode::MISDIRECTED_REQUEST, "the request names no Host");
    };
    if !hosts.allows(host) {
        let why = format!(
            "Host {host} is not this server's name (it answers to {}); start it with \
             --allow-host NAME to answer to NAME too",
            hosts.names().join(", ")
        );
        return json_error(StatusCode::MISDIRECTED_REQUEST, &why);
    }
    let safe = matches!(
        *request.method(),
        Method::GET | Method::HEAD | Method::OPTIONS
    );
    if !safe {
        if let Some(why) = foreign(request.headers(), host) {
            return json_error(StatusCode::FORBIDDEN, &why);
        }
    }
    next.run(request).await
}

/// The middleware reading a POST's body within `BODY_TIMEOUT` and `BODY_LIMIT` (408, 413).
pub async fn read_body(request: Request, next: Next) -> Response {
    if request.method() != Method::POST {
        return next.run(request).await;
    }
    let (parts, body) = request.into_parts();
    let read = tokio::time::timeout(BODY_TIMEOUT, Limited::new(body, BODY_LIMIT).collect());
    let bytes: Bytes = match read.await {
        Ok(Ok(collected)) => collected.to_bytes(),
        Ok(Err(e)) if e.downcast_ref::<LengthLimitError>().is_some() => {
            let why = format!("the body is over the length limit of {BODY_LIMIT} bytes");
            return json_error(StatusCode::PAYLOAD_TOO_LARGE, &why);
        }
        Ok(Err(e)) => {
            let why = format!("the body could not be read: {e}");
            return json_error(StatusCode::BAD_REQUEST, &why);
        }
        Err(_) => {
            let why = format!(
                "the body did not arrive within {} s",
                BODY_TIMEOUT.as_secs()
            );
            return json_error(StatusCode::REQUEST_TIMEOUT, &why);
        }
    };
    next.run(Request::from_parts(parts, Body::from(bytes)))
        .await
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hosts_are_matched_without_their_port_and_case() {
        let hosts = Hosts::new(
            "127.0.0.1:8080".parse().expect("addr"),
            &["Pulley.LAN".into()],
        );
        for ok in [
            "127.0.0.1:8080",
            "localhost",
            "LOCALHOST:1",
            "[::1]:8080",
            "pulley.lan:8080",
        ] {
            assert!(hosts.allows(ok), "{ok}");
        }
        for no in [
            "evil.example",
            "evil.example:8080",
            "127.0.0.2:8080",
            "localhost.evil.example",
            "",
        ] {
            assert!(!hosts.allows(no), "{no}");
        }
        let any = Hosts::new("0.0.0.0:80".parse().expect("addr"), &["192.168.1.5".into()]);
        assert!(any.allows("192.168.1.5:80") && !any.allows("0.0.0.0:80"));
        let v6 = Hosts::new("[fe80::1]:80".parse().expect("addr"), &["::2".into()]);
        assert!(v6.allows("[fe80::1]:80") && v6.allows("[::2]"));
    }

    #[test]
    fn only_the_servers_own_origin_may_post() {
        let headers = |pairs: &[(&'static str, &'static str)]| {
            let mut h = HeaderMap::new();
            for (k, v) in pairs {
                h.insert(*k, v.parse().expect("value"));
            }
            h
        };
        let host = "127.0.0.1:8080";
        assert!(foreign(&headers(&[]), host).is_none());
        let own = [
            ("origin", "http://127.0.0.1:8080"),
            ("sec-fetch-site", "same-origin"),
        ];
        assert!(foreign(&headers(&own), host).is_none());
        for bad in [
            &[("origin", "http://evil.example")][..],
            &[("origin", "http://localhost:3000")],
            &[("origin", "null")],
            &[("sec-fetch-site", "cross-site")],
            &[
                ("origin", "http://127.0.0.1:8080"),
                ("sec-fetch-site", "same-site"),
            ],
        ] {
            assert!(foreign(&headers(bad), host).is_some(), "{bad:?}");
        }
    }
}
