//! A `pulleygen serve` process for the API tests: started on a free port in a folder, stopped
//! when dropped, with a plain HTTP client (ureq) that reads any status as an answer, and raw
//! HTTP/1.1 requests (`raw`, `raw_from`) for the headers a client library sets itself (Host,
//! Origin) and for a peer address other than 127.0.0.1.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{IpAddr, SocketAddr, TcpStream};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

pub struct Server {
    child: Child,
    pub url: String,
    /// `127.0.0.1:port`.
    pub addr: SocketAddr,
    agent: ureq::Agent,
}

/// The answer to a raw request: status and body (`None`: no answer within the timeout, or
/// the connection closed without one).
#[derive(Debug)]
pub struct RawAnswer {
    pub status: Option<u16>,
    pub body: Vec<u8>,
}

impl RawAnswer {
    pub fn json(&self) -> serde_json::Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&self.body)))
    }

    pub fn error(&self) -> String {
        self.json()["error"].as_str().unwrap_or("").to_string()
    }
}

/// A TCP connection to `to` from the address `from` (any of 127.0.0.0/8 reaches the loopback).
pub fn connect_from(from: IpAddr, to: SocketAddr) -> TcpStream {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_io()
        .build()
        .expect("runtime");
    let stream = runtime.block_on(async {
        let socket = tokio::net::TcpSocket::new_v4().expect("socket");
        socket.bind(SocketAddr::new(from, 0)).expect("bind");
        socket.connect(to).await.expect("connect")
    });
    let _guard = runtime.enter();
    let stream = stream.into_std().expect("std stream");
    stream.set_nonblocking(false).expect("blocking");
    stream
}

/// Sends `head` (request line and headers, without the blank line; `Connection: close` and
/// `Content-Length` are added) and `body` on `stream`, and reads the answer within `timeout`.
pub fn send(mut stream: TcpStream, head: &str, body: &[u8], timeout: Duration) -> RawAnswer {
    stream.set_read_timeout(Some(timeout)).expect("timeout");
    let request = format!(
        "{head}\r\nConnection: close\r\nContent-Length: {}\r\n\r\n",
        body.len()
    );
    let mut bytes = request.into_bytes();
    bytes.extend_from_slice(body);
    if stream.write_all(&bytes).is_err() {
        return RawAnswer {
            status: None,
            body: Vec::new(),
        };
    }
    let mut answer = Vec::new();
    let _ = stream.read_to_end(&mut answer);
    let text = String::from_utf8_lossy(&answer);
    let status = text
        .strip_prefix("HTTP/1.")
        .and_then(|t| t.get(2..5))
        .and_then(|c| c.parse().ok());
    let body = match answer.windows(4).position(|w| w == b"\r\n\r\n") {
        Some(end) => answer[end + 4..].to_vec(),
        None => Vec::new(),
    };
    RawAnswer { status, body }
}

/// An answer: status, content type and body.
pub struct Answer {
    pub status: u16,
    pub content_type: String,
    pub disposition: String,
    pub body: Vec<u8>,
}

impl Answer {
    pub fn json(&self) -> serde_json::Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&self.body)))
    }
}

impl Server {
    /// `pulleygen serve [spec] --port 0` run in `dir`.
    pub fn start(dir: &Path, spec: Option<&str>) -> Server {
        Server::start_with(dir, spec, &[])
    }

    /// `pulleygen serve [spec] --port 0 extra…` run in `dir`.
    pub fn start_with(dir: &Path, spec: Option<&str>, extra: &[&str]) -> Server {
        let mut args = vec!["serve", "--port", "0"];
        args.extend(spec);
        args.extend(extra);
        let mut child = Command::new(env!("CARGO_BIN_EXE_pulleygen"))
            .args(&args)
            .current_dir(dir)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("pulleygen serve starts");
        let mut line = String::new();
        BufReader::new(child.stdout.take().expect("stdout"))
            .read_line(&mut line)
            .expect("the address line");
        let url = line
            .split_whitespace()
            .find(|w| w.starts_with("http://"))
            .unwrap_or_else(|| panic!("no address in {line:?}"))
            .trim_end_matches('/')
            .to_string();
        let addr = url
            .trim_start_matches("http://")
            .parse()
            .unwrap_or_else(|e| panic!("{url}: {e}"));
        let agent = ureq::Agent::config_builder()
            .http_status_as_error(false)
            .build()
            .into();
        Server {
            child,
            url,
            addr,
            agent,
        }
    }

    /// A raw request from 127.0.0.1 (see `send`).
    pub fn raw(&self, head: &str, body: &[u8], timeout: Duration) -> RawAnswer {
        let stream = TcpStream::connect(self.addr).expect("connect");
        send(stream, head, body, timeout)
    }

    /// A raw request from `from` (see `send`).
    pub fn raw_from(&self, from: IpAddr, head: &str, body: &[u8], timeout: Duration) -> RawAnswer {
        send(connect_from(from, self.addr), head, body, timeout)
    }

    /// Sends SIGINT (what Ctrl-C sends) and gives the time until the process has exited, or
    /// `None` when it has not within `limit` (it is then killed by `drop`).
    pub fn interrupt(&mut self, limit: Duration) -> Option<Duration> {
        let start = std::time::Instant::now();
        let pid = self.child.id().to_string();
        let sent = Command::new("kill").args(["-INT", &pid]).status();
        assert!(sent.is_ok_and(|s| s.success()), "kill -INT {pid}");
        while start.elapsed() < limit {
            if let Ok(Some(_)) = self.child.try_wait() {
                return Some(start.elapsed());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }

    fn answer(r: Result<ureq::http::Response<ureq::Body>, ureq::Error>) -> Answer {
        let r = r.expect("the server answers");
        let header = |name| {
            r.headers()
                .get(name)
                .and_then(|v| v.to_str().ok())
                .unwrap_or("")
                .to_string()
        };
        let (content_type, disposition) = (header("content-type"), header("content-disposition"));
        let status = r.status().as_u16();
        let body = r
            .into_body()
            .with_config()
            .limit(1 << 30)
            .read_to_vec()
            .expect("the body");
        Answer {
            status,
            content_type,
            disposition,
            body,
        }
    }

    pub fn post(&self, path: &str, body: &[u8]) -> Answer {
        Self::answer(self.agent.post(format!("{}{path}", self.url)).send(body))
    }

    pub fn post_as(&self, path: &str, body: &[u8], client: &str) -> Answer {
        let r = self.agent.post(format!("{}{path}", self.url));
        Self::answer(r.header("x-pulleygen-client", client).send(body))
    }

    pub fn get(&self, path: &str) -> Answer {
        Self::answer(self.agent.get(format!("{}{path}", self.url)).call())
    }

    pub fn delete(&self, path: &str) -> Answer {
        Self::answer(self.agent.delete(format!("{}{path}", self.url)).call())
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
