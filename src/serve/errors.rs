//! JSON error bodies: `{"error": …}` for a bad request, and for a spec that does not load (or
//! passes the server's caps) the CLI's own message (`error`, what `pulleygen` prints after
//! `error: `) with each problem's key path, line and column (`problems`), which the page marks
//! in the editor.

use crate::spec::SpecError;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::Serialize;

/// One located problem of a spec.
#[derive(Debug, Serialize)]
pub struct Problem {
    /// Key path (`arc_bc.dc`; "" at the top).
    pub path: String,
    /// Line, from 1 (`None` when the loader does not know it).
    pub line: Option<u64>,
    /// Column, from 1.
    pub column: Option<u64>,
    /// The problem as the CLI words it, with its location.
    pub message: String,
}

#[derive(Serialize)]
struct SpecErrorBody<'a> {
    error: String,
    file: String,
    problems: &'a [Problem],
}

#[derive(Serialize)]
struct PlainBody<'a> {
    error: &'a str,
}

/// A JSON error answer.
pub fn json_error(status: StatusCode, message: &str) -> Response {
    (status, axum::Json(PlainBody { error: message })).into_response()
}

/// The problems of a spec error, each located as the loader located it.
pub fn problems(e: &SpecError) -> Vec<Problem> {
    match e {
        SpecError::Read { .. } => vec![Problem {
            path: String::new(),
            line: None,
            column: None,
            message: format!("{e:#}"),
        }],
        SpecError::Syntax { location, .. } => {
            let text = format!("{e}");
            let file = format!("{}: ", e.file().display());
            vec![Problem {
                path: syntax_path(e),
                line: location.map(|l| l.line),
                column: location.map(|l| l.column),
                message: text.strip_prefix(&file).unwrap_or(&text).to_string(),
            }]
        }
        SpecError::Invalid { problems, .. } => problems
            .iter()
            .map(|p| Problem {
                path: p.path.clone(),
                line: p.location.map(|l| l.line),
                column: p.location.map(|l| l.column),
                message: p.to_string(),
            })
            .collect(),
    }
}

fn syntax_path(e: &SpecError) -> String {
    match e {
        SpecError::Syntax { path, .. } => path.clone(),
        _ => String::new(),
    }
}

/// 400 with the spec's located problems and the CLI's message.
pub fn spec_error(e: &SpecError) -> Response {
    spec_error_with(StatusCode::BAD_REQUEST, e)
}

/// 422 with the located problems of a spec the loader takes but the server's caps do not.
pub fn over_caps(e: &SpecError) -> Response {
    spec_error_with(StatusCode::UNPROCESSABLE_ENTITY, e)
}

fn spec_error_with(status: StatusCode, e: &SpecError) -> Response {
    let problems = problems(e);
    let body = SpecErrorBody {
        error: format!("{e:#}"),
        file: e.file().display().to_string(),
        problems: &problems,
    };
    (status, axum::Json(body)).into_response()
}
