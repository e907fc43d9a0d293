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
//!   `DELETE /api/search/{id}`: cancel. One search per peer address (`searches`): 409 for a
//!   second, 429 when the queue is full.
//! - `GET /api/load`: the connections, workers and searches now (`Load`).
//!
//! Every request passes `guard` first (421 for a foreign Host, 403 for a foreign Origin, 408 and
//! 413 for a slow or large body). A spec over the server's caps gets 422 (`caps`). The work runs
//! on two lanes of workers (`pool`): `analyze` (analyze, build) and `live` (live, the search's
//! loading), so the page's live view never waits behind the full analyses; each request has
//! `DEADLINE` from its arrival. Every error answer is JSON `{"error": …}`.

use super::caps::{self, AnswerCap};
use super::errors::{json_error, over_caps, spec_error};
use super::net::{ConnectionFigures, Connections};
use super::pool::{Lane, LaneFigures};
use super::search::{self};
use super::searches::{SearchFigures, Searches};
use super::{Config, assets, guard, live};
use crate::analysis::Stop;
use crate::export::Format;
use crate::jobs::{Job, NoPartFiles};
use crate::spec::{self, Spec};
use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, QueryRejection};
use axum::extract::{ConnectInfo, DefaultBodyLimit, Path, Query, State};
use axum::http::{Extensions, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::Serialize;
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

/// Longest a request may wait for a worker and work, from its arrival.
pub const DEADLINE: Duration = Duration::from_secs(120);
/// Requests that may wait for the analyze workers.
pub const ANALYZE_WAITING: usize = 32;
/// Requests that may wait for the live workers.
pub const LIVE_WAITING: usize = 16;

/// What the routes share.
pub(super) struct AppState {
    config: Config,
    analyze: Lane,
    live: Lane,
    /// The server's searches.
    pub searches: Searches,
    connections: Arc<Connections>,
}

type Shared = Arc<AppState>;

/// The server's load now (`GET /api/load`).
#[derive(Serialize)]
struct Load {
    connections: ConnectionFigures,
    analyze: LaneFigures,
    live: LaneFigures,
    searches: SearchFigures,
}

impl AppState {
    /// The state of a server over `config` whose connections are `connections`.
    pub fn new(config: Config, connections: Arc<Connections>) -> AppState {
        let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
        let searches = Searches::new(config.search_time_limit);
        AppState {
            config,
            analyze: Lane::new("analyze", cores, ANALYZE_WAITING),
            live: Lane::new("live", cores, LIVE_WAITING),
            searches,
            connections,
        }
    }
}

/// The server's routes over `state`, answering to `hosts`.
pub(super) fn router(state: Shared, hosts: guard::Hosts) -> Router {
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
        .route("/api/load", get(load_now))
        .route("/api/analyze", post(analyze))
        .route("/api/live", post(live_view))
        .route("/api/build", post(build))
        .route("/api/search", post(search_start))
        .route("/api/search/{id}", get(search_status).delete(search_cancel))
        .fallback(|| async { json_error(StatusCode::NOT_FOUND, "no such route") })
        .layer(DefaultBodyLimit::max(guard::BODY_LIMIT))
        .layer(axum::middleware::from_fn(guard::read_body))
        .layer(axum::middleware::from_fn_with_state(
            Arc::new(hosts),
            guard::check,
        ))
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

/// Loads the body as a spec named after the server's file (400), within the caps (422).
fn load(s: &AppState, body: Result<Bytes, BytesRejection>) -> Result<(Spec, AnswerCap), Response> {
    let text = body_text(body)?;
    let file = &s.config.file;
    let raw: spec::raw::RawSpec = spec::parse_yaml(&text, file).map_err(|e| spec_error(&e))?;
    let spec = spec::from_raw(&raw, file).map_err(|e| spec_error(&e))?;
    caps::check(&raw, spec, file).map_err(|e| over_caps(&e))
}

/// The body's spec (`load`) analysed, its budget given up when `stop` is raised.
fn analysed(
    s: &AppState,
    body: Result<Bytes, BytesRejection>,
    stop: &Stop,
) -> Result<(Job, AnswerCap), Response> {
    let (spec, cap) = load(s, body)?;
    let job = Job::analyse(spec);
    job.stop_when(stop);
    Ok((job, cap))
}

/// `answer` if its body is within the answer cap, else 422 located at the spec's steps.
fn sized(
    s: &AppState,
    cap: &AnswerCap,
    bytes: Vec<u8>,
    answer: impl FnOnce(Vec<u8>) -> Response,
) -> Response {
    match caps::answer(cap, bytes.len(), &s.config.file) {
        Ok(()) => answer(bytes),
        Err(e) => over_caps(&e),
    }
}

fn deadline() -> tokio::time::Instant {
    tokio::time::Instant::now() + DEADLINE
}

async fn load_now(State(s): State<Shared>) -> Response {
    Json(Load {
        connections: s.connections.figures(),
        analyze: s.analyze.figures(),
        live: s.live.figures(),
        searches: s.searches.figures(),
    })
    .into_response()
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
    let shared = s.clone();
    s.analyze
        .run(deadline(), move |stop| {
            let (job, cap) = match analysed(&shared, body, stop) {
                Ok(analysed) => analysed,
                Err(r) => return r,
            };
            match job.report() {
                Ok(bytes) => sized(&shared, &cap, bytes, |b| json_bytes(b, job.passed())),
                Err(e) => internal(e),
            }
        })
        .await
}

async fn live_view(State(s): State<Shared>, body: Result<Bytes, BytesRejection>) -> Response {
    let shared = s.clone();
    s.live
        .run(deadline(), move |stop| {
            let (job, cap) = match analysed(&shared, body, stop) {
                Ok(analysed) => analysed,
                Err(r) => return r,
            };
            match live::answer(&job) {
                Ok(bytes) => sized(&shared, &cap, bytes, |b| json_bytes(b, job.passed())),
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
    let shared = s.clone();
    s.analyze
        .run(deadline(), move |stop| {
            match analysed(&shared, body, stop) {
                Ok((job, cap)) => build_file(&shared, &cap, &job, format, q.allow_invalid),
                Err(r) => r,
            }
        })
        .await
}

/// The file `build` writes in `format`, with `build`'s rule for part files.
fn build_file(
    s: &AppState,
    cap: &AnswerCap,
    job: &Job,
    format: Format,
    allow_invalid: bool,
) -> Response {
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
    sized(s, cap, file.bytes, |bytes| {
        (
            [
                (header::CONTENT_TYPE, content_type(format).to_string()),
                (header::CONTENT_DISPOSITION, disposition),
            ],
            bytes,
        )
            .into_response()
    })
}

fn content_type(f: Format) -> &'static str {
    match f {
        Format::Dxf => "image/vnd.dxf",
        Format::Stl => "model/stl",
        Format::Svg | Format::CutSvg | Format::Shop => "image/svg+xml",
        Format::Json => "application/json",
        Format::Step => "model/step",
        Format::ThreeMf => "model/3mf",
    }
}

/// The address a search is counted against: the connection's peer (never a header, which a
/// client could change with every request).
fn peer(ext: &Extensions) -> String {
    ext.get::<ConnectInfo<SocketAddr>>()
        .map_or_else(|| "local".to_string(), |c| c.0.ip().to_string())
}

async fn search_start(
    State(s): State<Shared>,
    ext: Extensions,
    body: Result<Bytes, BytesRejection>,
) -> Response {
    let shared = s.clone();
    let who = peer(&ext);
    s.live
        .run(deadline(), move |_| {
            let (spec, _) = match load(&shared, body) {
                Ok(loaded) => loaded,
                Err(r) => return r,
            };
            let plan = search::around(&spec);
            if let Err(why) = search::first_stage_sets(&plan) {
                return json_error(StatusCode::UNPROCESSABLE_ENTITY, &why);
            }
            match shared.searches.start(who, plan) {
                Ok(id) => {
                    let url = format!("/api/search/{id}");
                    let body = serde_json::json!({ "id": id, "status_url": url });
                    (StatusCode::ACCEPTED, Json(body)).into_response()
                }
                Err((status, why)) => json_error(status, &why),
            }
        })
        .await
}

fn find_job(s: &AppState, id: &str) -> Result<Arc<search::SearchJob>, Response> {
    s.searches
        .get(id)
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
