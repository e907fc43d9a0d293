//! "Search around here": a small staged search about a spec's own parameters, run as a job the
//! page polls and can cancel.
//!
//! Takes a validated `Spec`; gives a `SearchJob` whose `Status` says the stage, the sets done of the
//! total, and at the end the winner as a pulley spec (YAML, `spec::emit`). Two stages
//! (`around`): the grid `AXES` about the spec's Fx, Fy, Ey, l_oc and dc at N = 90 keeping the
//! `KEEP` best by |e_peak|, then the box of those at the spec's own N (at most `MAX_STEPS`) on
//! the same grid. Bounded: at most `MAX_SETS` sets a stage (the grid has 3 125) and the job's
//! time limit (`TIME_LIMIT` unless the server says otherwise), counted from the moment the job
//! starts, not from when it was queued; sets are evaluated in chunks of `CHUNK` on the
//! server's one search thread (one core stays free for the page's analyses), and cancel, the
//! time limit or a client that stopped polling (`ABANDONED_AFTER`) stop it between chunks.

use crate::check::Limits;
use crate::model::SolverOptions;
use crate::search::evaluate::Evaluated;
use crate::search::stage::{self};
use crate::search::{self, Axis, Filter, Keep, Metric, PARAM_COUNT, Param, SearchSpec, StageSpec};
use crate::spec::{Spec, emit};
use serde::Serialize;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Half-width and step of each searched parameter's grid (5 values each).
pub const AXES: [(Param, f64, f64); 5] = [
    (Param::Fx, 10.0, 5.0),
    (Param::Fy, 4.0, 2.0),
    (Param::Ey, 10.0, 5.0),
    (Param::LOc, 4.0, 2.0),
    (Param::Dc, 0.04, 0.02),
];
/// Sets of stage 1 whose box stage 2 solves at full N.
pub const KEEP: usize = 8;
/// Largest N of stage 2.
pub const MAX_STEPS: usize = 450;
/// Most sets of one stage.
pub const MAX_SETS: usize = 5_000;
/// Longest a search may run (from its start).
pub const TIME_LIMIT: Duration = Duration::from_secs(60);
/// A search nobody has asked about for this long is stopped: its page was closed.
pub const ABANDONED_AFTER: Duration = Duration::from_secs(30);
/// Sets evaluated between two looks at cancel and the clock.
pub const CHUNK: usize = 64;

/// Where a job is.
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// Waiting for the search thread.
    Queued,
    /// Still evaluating.
    Running,
    /// Finished (with or without a winner).
    Done,
    /// Cancelled by the client.
    Cancelled,
    /// Stopped: over a bound, or no set was satisfied.
    Failed,
}

/// What the page polls.
#[derive(Clone, Debug, Serialize)]
pub struct Status {
    /// Where the job is.
    pub state: State,
    /// The stage (1-based) being run, and its name.
    pub stage: usize,
    /// Its name.
    pub stage_name: String,
    /// Sets done in this stage.
    pub done: usize,
    /// Sets in this stage.
    pub total: usize,
    /// Time since the start, or from the start to the end (ms; 0 while queued).
    pub elapsed_ms: u128,
    /// Why it failed.
    pub message: Option<String>,
    /// The winner, at the end.
    pub best: Option<Best>,
}

/// The winning set.
#[derive(Clone, Debug, Serialize)]
pub struct Best {
    /// fx, fy, ex, ey, l_oc, dc, r1.
    pub params: [f64; PARAM_COUNT],
    /// Its e_peak at stage 2's N (mm; the method's figure, the rotation check's for envelope).
    pub e_peak: f64,
    /// N of stage 2.
    pub steps: usize,
    /// The winner as a pulley spec.
    pub yaml: String,
}

/// A queued, running or finished search.
#[derive(Debug)]
pub struct SearchJob {
    status: Mutex<Status>,
    cancel: AtomicBool,
    time_limit: Duration,
    /// When it started running (`None` while queued).
    started: Mutex<Option<Instant>>,
    /// When its status was last asked for (or it was made).
    seen: Mutex<Instant>,
}

impl SearchJob {
    /// A queued job that may run for `time_limit` once it starts.
    pub fn new(time_limit: Duration) -> Self {
        SearchJob {
            status: Mutex::new(Status {
                state: State::Queued,
                stage: 0,
                stage_name: String::new(),
                done: 0,
                total: 0,
                elapsed_ms: 0,
                message: None,
                best: None,
            }),
            cancel: AtomicBool::new(false),
            time_limit,
            started: Mutex::new(None),
            seen: Mutex::new(Instant::now()),
        }
    }

    /// Its status now (asking counts as the client still being there).
    pub fn status(&self) -> Status {
        *lock(&self.seen) = Instant::now();
        let mut s = self.lock().clone();
        if matches!(s.state, State::Running) {
            s.elapsed_ms = self.elapsed().as_millis();
        }
        s
    }

    /// Asks it to stop; a queued or running job says so at once.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::SeqCst);
        self.finish(State::Cancelled, None, None);
    }

    /// Whether it is queued or running.
    pub fn active(&self) -> bool {
        matches!(self.lock().state, State::Queued | State::Running)
    }

    /// Whether it is queued.
    pub fn queued(&self) -> bool {
        matches!(self.lock().state, State::Queued)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Status> {
        lock(&self.status)
    }

    /// Time since it started running (0 while queued).
    fn elapsed(&self) -> Duration {
        lock(&self.started).map_or(Duration::ZERO, |t| t.elapsed())
    }

    /// Moves it from queued to running; false when it was cancelled (or abandoned) first.
    fn start(&self) -> bool {
        if let Some(why) = self.stopped() {
            self.finish(State::Cancelled, Some(why), None);
            return false;
        }
        let mut s = self.lock();
        if !matches!(s.state, State::Queued) {
            return false;
        }
        s.state = State::Running;
        *lock(&self.started) = Some(Instant::now());
        true
    }

    fn stopped(&self) -> Option<String> {
        if self.cancel.load(Ordering::SeqCst) {
            Some("cancelled".into())
        } else if self.elapsed() > self.time_limit {
            let limit = self.time_limit.as_secs_f64();
            Some(format!("over the time limit of {limit} s"))
        } else if lock(&self.seen).elapsed() > ABANDONED_AFTER {
            let after = ABANDONED_AFTER.as_secs();
            Some(format!(
                "abandoned: nobody asked for its status for {after} s"
            ))
        } else {
            None
        }
    }

    fn finish(&self, state: State, message: Option<String>, best: Option<Best>) {
        let mut s = self.lock();
        if matches!(s.state, State::Queued | State::Running) {
            s.state = state;
            s.elapsed_ms = self.elapsed().as_millis();
            s.message = message.or(s.message.take());
            s.best = best;
        }
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// The two stages about `base`'s parameters (pin E's x follows l_oc when the spec says so).
pub fn around(base: &Spec) -> SearchSpec {
    let here = search::ParamSet::of_design(&base.design);
    let mut axes = here.0.map(Axis::Fixed);
    for (p, half, step) in AXES {
        let v = here.get(p);
        axes[p.index()] = Axis::Range {
            min: v - half,
            max: v + half,
            step,
        };
    }
    if !base.e_x_given {
        axes[Param::Ex.index()] = Axis::FollowsLOc;
    }
    let mut fine = axes;
    for (p, _, step) in AXES {
        fine[p.index()] = Axis::Previous { step };
    }
    let stage = |name: &str, steps: usize, axes, keep| StageSpec {
        name: name.into(),
        steps,
        axes,
        filter: Filter {
            satisfied_only: true,
            ..Filter::default()
        },
        rank: Metric::EPeak,
        keep,
        grid_at: None,
    };
    SearchSpec {
        base: base.clone(),
        stages: vec![
            stage("around", base.solver.steps.min(90), axes, Keep::Best(KEEP)),
            stage("confirm", base.solver.steps.min(MAX_STEPS), fine, Keep::All),
        ],
        refine: None,
        pareto: None,
        max_sets: search::spec::DEFAULT_MAX_SETS,
    }
}

/// The sets of `spec`'s first stage, or why it cannot run (its grid over `MAX_SETS`). The
/// second stage's box lies inside the first stage's grid, so it has at most as many.
pub fn first_stage_sets(spec: &SearchSpec) -> Result<usize, String> {
    let first = spec.stages.first().ok_or("the search has no stage")?;
    let axes = search::grid::resolve(0, first, None, spec.max_sets).map_err(|e| e.to_string())?;
    let n = search::grid::sets(&axes).len();
    if n > MAX_SETS {
        return Err(format!("stage 1 has {n} sets, more than {MAX_SETS}"));
    }
    Ok(n)
}

/// Runs `spec`'s stages on the calling thread, reporting into `job` (nothing when the job was
/// cancelled or abandoned while it was queued).
pub fn run(spec: &SearchSpec, job: &SearchJob) {
    if !job.start() {
        return;
    }
    let mut previous = None;
    let mut last = None;
    for (i, stage_spec) in spec.stages.iter().enumerate() {
        match run_stage(spec, i, stage_spec, previous.as_ref(), job) {
            Ok(result) => {
                previous = result.ranges;
                last = Some(result);
            }
            Err(why) => return job.finish(State::Failed, Some(why), None),
        }
        if previous.is_none() {
            let why = format!("stage {} kept no satisfied set", i + 1);
            return job.finish(State::Failed, Some(why), None);
        }
    }
    let steps = last.as_ref().map_or(spec.base.solver.steps, |s| s.steps);
    let best = last.as_ref().and_then(|s| s.best().copied());
    job.finish(State::Done, None, best.map(|b| winner(spec, &b, steps)));
}

fn run_stage(
    spec: &SearchSpec,
    index: usize,
    stage_spec: &StageSpec,
    previous: Option<&[search::Interval; PARAM_COUNT]>,
    job: &SearchJob,
) -> Result<search::StageResult, String> {
    let axes = search::grid::resolve(index, stage_spec, previous, spec.max_sets)
        .map_err(|e| e.to_string())?;
    let sets = search::grid::sets(&axes);
    if sets.len() > MAX_SETS {
        return Err(format!(
            "stage {} has {} sets, more than {MAX_SETS}",
            index + 1,
            sets.len()
        ));
    }
    {
        let mut s = job.lock();
        (s.stage, s.stage_name) = (index + 1, stage_spec.name.clone());
        (s.done, s.total) = (0, sets.len());
    }
    let options = SolverOptions {
        steps: stage_spec.steps,
        ..spec.base.solver
    };
    let limits = Limits::from_part(&spec.base.part);
    let mut evaluated: Vec<Evaluated> = Vec::with_capacity(sets.len());
    for chunk in sets.chunks(CHUNK) {
        if let Some(why) = job.stopped() {
            return Err(why);
        }
        evaluated.extend(crate::search::evaluate::evaluate_all(
            chunk,
            &spec.base.design,
            &options,
            &limits,
            &(),
        ));
        job.lock().done = evaluated.len();
    }
    Ok(stage::select(stage_spec, axes, evaluated))
}

fn winner(spec: &SearchSpec, best: &Evaluated, steps: usize) -> Best {
    let found = search::spec_of(spec, &best.set, steps, "-around");
    let comment = format!(
        "Best set of `pulleygen serve`'s search around {} (N = {steps}): e_peak {:+.6} mm",
        spec.base.name, best.errors.e_peak
    );
    Best {
        params: best.set.0,
        e_peak: best.errors.e_peak,
        steps,
        yaml: emit::to_yaml(&found, &comment),
    }
}
