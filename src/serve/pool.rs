//! The workers: a route's CPU work runs on tokio's blocking threads, at most `size` at a time per
//! lane, with at most `max_waiting` requests queued behind them, each with a deadline.
//!
//! Takes the work as a closure and the request's deadline; gives its answer, or 503 when the
//! queue is full, when no worker came free before the deadline, or when the work ran past it.
//! A request whose client leaves while it waits is dropped with its future, so its work never
//! starts (the waiting count goes down with it). One whose client leaves while it runs raises
//! the work's `Stop`: the tolerance Monte Carlo, the bulk of an analysis, gives up at its next
//! sample and the worker comes free; the rest (solve, checks, part) runs on, bounded by the spec
//! caps (`caps`).

use super::errors::json_error;
use crate::analysis::Stop;
use axum::http::StatusCode;
use axum::response::Response;
use serde::Serialize;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use tokio::sync::Semaphore;
use tokio::time::Instant;

/// One lane of workers.
#[derive(Debug)]
pub struct Lane {
    name: &'static str,
    size: usize,
    permits: Arc<Semaphore>,
    max_waiting: usize,
    waiting: AtomicUsize,
    started: AtomicU64,
    refused: AtomicU64,
}

/// A lane's figures now (`GET /api/load`).
#[derive(Debug, Serialize)]
pub struct LaneFigures {
    /// Workers.
    pub size: usize,
    /// Workers busy.
    pub busy: usize,
    /// Requests waiting for a worker.
    pub waiting: usize,
    /// Most requests that may wait.
    pub max_waiting: usize,
    /// Work started since the server started.
    pub started: u64,
    /// Requests answered 503 (queue full, or past their deadline).
    pub refused: u64,
}

/// Raises its `Stop` when dropped: when the request's future goes (its client left, or the
/// answer is sent; then the work is done and nothing reads the flag).
struct RaiseOnDrop(Stop);

impl Drop for RaiseOnDrop {
    fn drop(&mut self) {
        self.0.raise();
    }
}

/// Counts a request as waiting until it is dropped or gets a worker.
struct Waiting<'a>(&'a AtomicUsize);

impl Drop for Waiting<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

impl Lane {
    /// `size` workers (at least one) named `name` in messages, with `max_waiting` queued.
    pub fn new(name: &'static str, size: usize, max_waiting: usize) -> Lane {
        let size = size.max(1);
        Lane {
            name,
            size,
            permits: Arc::new(Semaphore::new(size)),
            max_waiting,
            waiting: AtomicUsize::new(0),
            started: AtomicU64::new(0),
            refused: AtomicU64::new(0),
        }
    }

    /// Runs `work` on a worker once one is free, if that is before `deadline`.
    pub async fn run(
        &self,
        deadline: Instant,
        work: impl FnOnce(&Stop) -> Response + Send + 'static,
    ) -> Response {
        if self.waiting.fetch_add(1, Ordering::SeqCst) >= self.max_waiting {
            self.waiting.fetch_sub(1, Ordering::SeqCst);
            return self.refuse(format!(
                "the server is busy: {} {} requests are waiting for its {} workers; try again \
                 shortly",
                self.max_waiting, self.name, self.size
            ));
        }
        let waiting = Waiting(&self.waiting);
        let acquired = tokio::time::timeout_at(deadline, self.permits.clone().acquire_owned());
        let permit = match acquired.await {
            Ok(Ok(permit)) => permit,
            Ok(Err(_)) => return self.refuse("the server is stopping".into()),
            Err(_) => return self.refuse(format!("no {} worker came free in time", self.name)),
        };
        drop(waiting);
        self.started.fetch_add(1, Ordering::SeqCst);
        let stop = Stop::default();
        let _left = RaiseOnDrop(stop.clone());
        let task = tokio::task::spawn_blocking(move || {
            let answer = work(&stop);
            drop(permit);
            answer
        });
        match tokio::time::timeout_at(deadline, task).await {
            Ok(Ok(answer)) => answer,
            Ok(Err(e)) => json_error(
                StatusCode::INTERNAL_SERVER_ERROR,
                &format!("the {} work failed: {e}", self.name),
            ),
            Err(_) => self.refuse(format!(
                "the {} work did not finish before the request's deadline",
                self.name
            )),
        }
    }

    fn refuse(&self, why: String) -> Response {
        self.refused.fetch_add(1, Ordering::SeqCst);
        let mut r = json_error(StatusCode::SERVICE_UNAVAILABLE, &why);
        r.headers_mut().insert(
            axum::http::header::RETRY_AFTER,
            axum::http::HeaderValue::from_static("1"),
        );
        r
    }

    /// Its figures now.
    pub fn figures(&self) -> LaneFigures {
        LaneFigures {
            size: self.size,
            busy: self.size - self.permits.available_permits(),
            waiting: self.waiting.load(Ordering::SeqCst),
            max_waiting: self.max_waiting,
            started: self.started.load(Ordering::SeqCst),
            refused: self.refused.load(Ordering::SeqCst),
        }
    }
}
