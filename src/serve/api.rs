//! The routes: the page (`/`, `/app.js`, `/fields.js`, `/draw.js`, `/style.css`) and the JSON API.
//!
//! - `GET /api/spec`: `{"file", "text"}`, the spec the server was started with.
//! - `POST /api/analyze` (body: spec YAML): 200 with exactly what `check --json` prints, or 400
//!   with the located problems (`errors`).
//! - `POST /api/live` (body: spec YAML): the page's view (`live`), the same report without the
//!   tolerance budget plus the drawing's cables and curves.
//! - `POST /api/build?format=F[&allow_invalid=true]`: the file `build` writes in that format,
//!   the same bytes; 409 when `build` would write no part files.
//! - `POST /api/search` (body: spec YAML): 202 `{"id"}`; `GET /api/search/{id}`: its status;
//!   `DELETE /api/search/{id}`: cancel. One running search per client (header
//!   `x-pulleygen-client`, else the peer address): 409 for a second.
//!
//! Bodies over `BODY_LIMIT` get 413; every error answer is JSON `{"error": …}`.

use super::errors::{json_error, spec_error};
use super::search::{self, SearchJob};
use super::{Config, assets, live};
use crate::export::Format;
use crate::jobs::{Job, NoPartFiles};
use crate::spec::{self, Spec};
use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, QueryRejection};
use axum::extract::{ConnectInfo, DefaultBodyLimit, Path, Query, State};
use axum::http::{Extensions, HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use std::collections::BTreeMap;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// Largest request body (1 MiB).
pub const BODY_LIMIT: usize = 1 << 20;
/// Finished searches kept for polling.
const KEPT_JOBS: usize = 16;

struct AppState {
    config: Config,
    jobs: Mutex<BTreeMap<u64, (String, Arc<SearchJob>)>>,
    next_id: AtomicU64,
    pool: rayon::ThreadPool,
}

type Shared = Arc<AppState>;

/// The server's routes over `config`.
pub fn router(config: Config) -> Router {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .thread_name(|_| "pulleygen-search".into())
        .build()
        .expect("invariant: a one-thread pool can be made");
    let state = Arc::new(AppState {
        config,
        jobs: Mutex::new(BTreeMap::new()),
        next_id: AtomicU64::new(1),
        pool,
    });
    Router::new()
        .route(
            "/",
            get(|| asset(assets::INDEX_HTML, "text/html; charset=utf-8")),
        )
        .route("/app.js", get(|| asset(assets::APP_JS, "text/javascript")))
        .route(
            "/fields.js",
            get(|| asset(assets::FIELDS_JS, "text/javascript")),
        )
        .route(
            "/draw.js",
            get(|| asset(assets::DRAW_JS, "text/javascript")),
        )
        .route("/style.css", get(|| asset(assets::STYLE_CSS, "text/css")))
        .route("/api/spec", get(initial))
        .route("/api/analyze", post(analyze))
        .route("/api/live", post(live_view))
        .route("/api/build", post(build))
        .route("/api/search", post(search_start))
        .route("/api/search/{id}", get(search_status).delete(search_cancel))
        .fallback(|| async { json_error(StatusCode::NOT_FOUND, "no such route") })
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(state)
}

async fn asset(text: &'static str, kind: &'static str) -> Response {
    ([(header::CONTENT_TYPE, kind)], text).into_response()
}

async fn initial(State(s): State<Shared>) -> Response {
    Json(serde_json::json!({
        "file": s.config.file.display().to_string(),
        "text": s.config.initial,
    }))
    .into_response()
}

/// The body as text, or the JSON error answer.
fn body_text(body: Result<Bytes, BytesRejection>) -> Result<String, Response> {
    let bytes = body.map_err(|r| json_error(r.status(), &r.body_text()))?;
    String::from_utf8(bytes.to_vec()).map_err(|e| {
        json_error(
            StatusCode::BAD_REQUEST,
            &format!("the body is not UTF-8: {e}"),
        )
    })
}

/// Loads the body as a spec named after the server's file.
fn load(s: &AppState, body: Result<Bytes, BytesRejection>) -> Result<Spec, Response> {
    let text = body_text(body)?;
    spec::parse(&text, &s.config.file).map_err(|e| spec_error(&e))
}

/// Runs CPU work off the async workers.
async fn blocking(work: impl FnOnce() -> Response + Send + 'static) -> Response {
    tokio::task::spawn_blocking(work).await.unwrap_or_else(|e| {
        json_error(
            StatusCode::INTERNAL_SERVER_ERROR,
            &format!("the analysis failed: {e}"),
        )
    })
}

fn json_bytes(bytes: Vec<u8>, passed: bool) -> Response {
    let passed = HeaderValue::from_static(if passed { "true" } else { "false" });
    (
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        )],
        [("x-pulleygen-passed", passed)],
        bytes,
    )
        .into_response()
}

fn internal(e: impl std::fmt::Display) -> Response {
    json_error(StatusCode::INTERNAL_SERVER_ERROR, &e.to_string())
}

async fn analyze(State(s): State<Shared>, body: Result<Bytes, BytesRejection>) -> Response {
    blocking(move || {
        let spec = match load(&s, body) {
            Ok(spec) => spec,
            Err(r) => return r,
        };
        let job = Job::analyse(spec);
        match job.report() {
            Ok(bytes) => json_bytes(bytes, job.passed()),
            Err(e) => internal(e),
        }
    })
    .await
}

async fn live_view(State(s): State<Shared>, body: Result<Bytes, BytesRejection>) -> Response {
    blocking(move || {
        let spec = match load(&s, body) {
            Ok(spec) => spec,
            Err(r) => return r,
        };
        let job = Job::analyse(spec);
        match live::answer(&job) {
            Ok(bytes) => json_bytes(bytes, job.passed()),
            Err(e) => internal(e),
        }
    })
    .await
}

#[derive(serde::Deserialize)]
struct BuildQuery {
    format: String,
    #[serde(default)]
    allow_invalid: bool,
}

async fn build(
    State(s): State<Shared>,
    query: Result<Query<BuildQuery>, QueryRejection>,
    body: Result<Bytes, BytesRejection>,
) -> Response {
    let q = match query {
        Ok(Query(q)) => q,
        Err(r) => return json_error(StatusCode::BAD_REQUEST, &r.body_text()),
    };
    let Some(format) = Format::ALL.into_iter().find(|f| f.name() == q.format) else {
        let names: Vec<_> = Format::ALL.iter().map(|f| f.name()).collect();
        let why = format!(
            "format = {}: expected one of {}",
            q.format,
            names.join(", ")
        );
        return json_error(StatusCode::BAD_REQUEST, &why);
    };
    blocking(move || {
        let spec = match load(&s, body) {
            Ok(spec) => spec,
            Err(r) => return r,
        };
        build_file(&Job::analyse(spec), format, q.allow_invalid)
    })
    .await
}

/// The file `build` writes in `format`, with `build`'s rule for part files.
fn build_file(job: &Job, format: Format, allow_invalid: bool) -> Response {
    let allowed = job.part_files(allow_invalid);
    if let (true, Err(no)) = (format != Format::Json, allowed) {
        let why = match no {
            NoPartFiles::Unsatisfied => "the design is unsatisfied",
            NoPartFiles::NoPart => "the part cannot be made (the report's part error says why)",
            NoPartFiles::Invalid => {
                "the design failed validation; allow_invalid=true builds it anyway"
            }
        };
        return json_error(StatusCode::CONFLICT, &format!("no part files: {why}"));
    }
    let file = match job.render(&[format], allowed.is_ok()) {
        Ok(mut files) if files.len() == 1 => files.remove(0),
        Ok(_) => return internal("the format rendered no file"),
        Err(e) => return internal(format!("{e:#}")),
    };
    let disposition = format!("attachment; filename=\"{}\"", file.file_name);
    (
        [
            (header::CONTENT_TYPE, content_type(format).to_string()),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        file.bytes,
    )
        .into_response()
}

fn content_type(f: Format) -> &'static str {
    match f {
        Format::Dxf => "image/vnd.dxf",
        Format::Stl => "model/stl",
        Format::Svg | Format::CutSvg => "image/svg+xml",
        Format::Json => "application/json",
        Format::Step => "model/step",
        Format::ThreeMf => "model/3mf",
    }
}

/// The client a search belongs to: the page's own id, else the peer address.
fn client(headers: &HeaderMap, ext: &Extensions) -> String {
    if let Some(id) = headers
        .get("x-pulleygen-client")
        .and_then(|v| v.to_str().ok())
    {
        return format!("id:{id}");
    }
    ext.get::<ConnectInfo<SocketAddr>>()
        .map_or_else(|| "local".to_string(), |c| format!("ip:{}", c.0.ip()))
}

async fn search_start(
    State(s): State<Shared>,
    headers: HeaderMap,
    ext: Extensions,
    body: Result<Bytes, BytesRejection>,
) -> Response {
    let spec = match load(&s, body) {
        Ok(spec) => spec,
        Err(r) => return r,
    };
    let who = client(&headers, &ext);
    let job = Arc::new(SearchJob::new());
    let id = {
        let mut jobs = s.jobs.lock().unwrap_or_else(|p| p.into_inner());
        if let Some((id, _)) = jobs.iter().find(|(_, (c, j))| *c == who && j.running()) {
            let why = format!("search {id} is still running for this client; cancel it first");
            return json_error(StatusCode::CONFLICT, &why);
        }
        let id = s.next_id.fetch_add(1, Ordering::SeqCst);
        jobs.insert(id, (who, job.clone()));
        while jobs.len() > KEPT_JOBS {
            let Some(old) = jobs
                .iter()
                .find(|(_, (_, j))| !j.running())
                .map(|(k, _)| *k)
            else {
                break;
            };
            jobs.remove(&old);
        }
        id
    };
    let plan = search::around(&spec);
    s.pool.spawn(move || search::run(&plan, &job));
    let url = format!("/api/search/{id}");
    (
        StatusCode::ACCEPTED,
        Json(serde_json::json!({ "id": id, "status_url": url })),
    )
        .into_response()
}

fn find_job(s: &AppState, id: &str) -> Result<Arc<SearchJob>, Response> {
    let jobs = s.jobs.lock().unwrap_or_else(|p| p.into_inner());
    id.parse::<u64>()
        .ok()
        .and_then(|id| jobs.get(&id))
        .map(|(_, j)| j.clone())
        .ok_or_else(|| json_error(StatusCode::NOT_FOUND, &format!("no search {id}")))
}

async fn search_status(State(s): State<Shared>, Path(id): Path<String>) -> Response {
    match find_job(&s, &id) {
        Ok(job) => Json(job.status()).into_response(),
        Err(r) => r,
    }
}

async fn search_cancel(State(s): State<Shared>, Path(id): Path<String>) -> Response {
    match find_job(&s, &id) {
        Ok(job) => {
            job.cancel();
            Json(job.status()).into_response()
        }
        Err(r) => r,
    }
}
