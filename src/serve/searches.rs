//! The server's searches: who may start one, the queue in front of the search thread, and the
//! finished jobs kept for polling.
//!
//! The limits are keyed on what a client cannot choose: the peer address of its connection.
//! One address may have one search queued or running (every client on this machine is
//! 127.0.0.1, so on the loopback that is one search at a time: a second gets 409 naming the
//! first, whatever `x-pulleygen-client` header it sends); across addresses at most `MAX_QUEUED`
//! wait (429 beyond). Searches run one after another on one thread, each for at most its time
//! limit from its own start, so a queued search loses no time to the ones before it.
//!
//! Takes the peer's address and the search's plan; gives the job's id, or the refusal's status
//! and message.

use super::search::{self, SearchJob};
use crate::search::SearchSpec;
use axum::http::StatusCode;
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// Most searches waiting for the search thread, over all addresses.
pub const MAX_QUEUED: usize = 4;
/// Finished searches kept for polling.
const KEPT_JOBS: usize = 16;

/// The searches of one server.
pub struct Searches {
    jobs: Mutex<BTreeMap<u64, (String, Arc<SearchJob>)>>,
    next_id: AtomicU64,
    pool: rayon::ThreadPool,
    time_limit: Duration,
}

/// Their figures now (`GET /api/load`).
#[derive(Debug, Serialize)]
pub struct SearchFigures {
    /// Running (0 or 1).
    pub running: usize,
    /// Waiting for the search thread.
    pub queued: usize,
    /// Most that may wait.
    pub max_queued: usize,
}

impl Searches {
    /// No searches yet; each will run for at most `time_limit` from its start.
    pub fn new(time_limit: Duration) -> Searches {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .thread_name(|_| "pulleygen-search".into())
            .build()
            .expect("invariant: a one-thread pool can be made");
        Searches {
            jobs: Mutex::new(BTreeMap::new()),
            next_id: AtomicU64::new(1),
            pool,
            time_limit,
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, BTreeMap<u64, (String, Arc<SearchJob>)>> {
        self.jobs.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Queues `plan` for `peer` (its address), or says why not (409: the address has one;
    /// 429: the queue is full).
    pub fn start(&self, peer: String, plan: SearchSpec) -> Result<u64, (StatusCode, String)> {
        let job = Arc::new(SearchJob::new(self.time_limit));
        let id = {
            let mut jobs = self.lock();
            if let Some((id, _)) = jobs.iter().find(|(_, (p, j))| *p == peer && j.active()) {
                let why = format!(
                    "search {id} is still queued or running for {peer} (one search per \
                     address); cancel it (DELETE /api/search/{id}) or wait for it to end"
                );
                return Err((StatusCode::CONFLICT, why));
            }
            let queued = jobs.values().filter(|(_, j)| j.queued()).count();
            if queued >= MAX_QUEUED {
                let why = format!("{queued} searches are waiting; try again when one has ended");
                return Err((StatusCode::TOO_MANY_REQUESTS, why));
            }
            let id = self.next_id.fetch_add(1, Ordering::SeqCst);
            jobs.insert(id, (peer, job.clone()));
            prune(&mut jobs);
            id
        };
        self.pool.spawn(move || search::run(&plan, &job));
        Ok(id)
    }

    /// The job `id` names, if it is kept.
    pub fn get(&self, id: &str) -> Option<Arc<SearchJob>> {
        let jobs = self.lock();
        id.parse::<u64>()
            .ok()
            .and_then(|id| jobs.get(&id))
            .map(|(_, j)| j.clone())
    }

    /// Cancels every queued and running search (the server is stopping).
    pub fn cancel_all(&self) {
        for (_, job) in self.lock().values() {
            job.cancel();
        }
    }

    /// Their figures now.
    pub fn figures(&self) -> SearchFigures {
        let jobs = self.lock();
        let queued = jobs.values().filter(|(_, j)| j.queued()).count();
        let active = jobs.values().filter(|(_, j)| j.active()).count();
        SearchFigures {
            running: active.saturating_sub(queued),
            queued,
            max_queued: MAX_QUEUED,
        }
    }
}

/// Drops the oldest finished jobs beyond `KEPT_JOBS` (active ones are always kept).
fn prune(jobs: &mut BTreeMap<u64, (String, Arc<SearchJob>)>) {
    while jobs.len() > KEPT_JOBS {
        let Some(old) = jobs.iter().find(|(_, (_, j))| !j.active()).map(|(k, _)| *k) else {
            break;
        };
        jobs.remove(&old);
    }
}
