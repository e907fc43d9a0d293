//! A `pulleygen serve` process for the API tests: started on a free port in a folder, stopped
//! when dropped, with a plain HTTP client (ureq) that reads any status as an answer.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};

pub struct Server {
    child: Child,
    pub url: String,
    agent: ureq::Agent,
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
        let mut args = vec!["serve", "--port", "0"];
        args.extend(spec);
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
        let agent = ureq::Agent::config_builder()
            .http_status_as_error(false)
            .build()
            .into();
        Server { child, url, agent }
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
