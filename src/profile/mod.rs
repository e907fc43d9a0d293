//! Profile synthesis: `Design` + `SolverOptions` → `Profile` (pure, no I/O).
//!
//! The paper's method (`paper`) synthesises Arc AB step by step against the predefined Arc BC
//! (`arc_bc`), one equation per function in `eq`. A set of parameters is *satisfied* when every
//! step finds a contact point inside its bounds; the running length error is reported either way.
//!
//! Every step of the paper's own optimum sits on a bound: the window b_l … upper is only
//! O(y·Δθ²) wide, so the profile is fixed by F, B and E, and the reported error is the real
//! length error of that profile rather than a quantity the method drives to zero.

pub(crate) mod arc_bc;
pub(crate) mod closure;
pub(crate) mod envelope;
pub(crate) mod eq;
pub mod outline;
pub(crate) mod paper;
pub(crate) mod rounding;

pub use arc_bc::ArcBc;

use crate::geom::Point2;
use crate::model::{Design, Method, SolverOptions};
use serde::Serialize;

/// Which bound held y_n, if any.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Bound {
    /// y_n = b_l.
    Lower,
    /// y_n = min(b_u, l_OPcp).
    Upper,
}

/// Why a set is unsatisfied.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FailureReason {
    /// b_l > min(b_u, l_OPcp): no admissible contact point.
    Bounds,
    /// Equation 12 has no root and `unsolvable: fail` was chosen.
    Unsolvable,
}

impl FailureReason {
    /// The constraint in words, for messages.
    pub fn describe(self) -> &'static str {
        match self {
            FailureReason::Bounds => {
                "bounds: lower bound b_l (cable reaches P_n) is above min(b_u convexity, l_OPcp)"
            }
            FailureReason::Unsolvable => "unsolvable: equation 12 has no root",
        }
    }
}

/// The step and constraint at which a set became unsatisfied.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Failure {
    /// The step n that failed.
    pub step: usize,
    /// Which constraint failed.
    pub reason: FailureReason,
}

/// One step n of the synthesis (fixed frame unless said).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Step {
    /// Step number n (1 … N).
    pub n: usize,
    /// y_n: the new F-side contact P_n = (0, y_n).
    pub y: f64,
    /// e_n (eq. 20), > 0 means the cable got longer.
    pub e_n: f64,
    /// Running error e_t(n) (eq. 21).
    pub e_t: f64,
    /// Which bound held y_n; `None` when it lay between them.
    pub bound: Option<Bound>,
    /// Lower bound b_l.
    pub b_l: f64,
    /// Convexity bound b_u (∞ when there is no point before the last one).
    #[serde(serialize_with = "finite_or_null")]
    pub b_u: f64,
    /// l_OPcp (∞ when the ray misses line F P_{n−1}).
    #[serde(serialize_with = "finite_or_null")]
    pub l_opcp: f64,
    /// Index j of the E-side contact Q_n on Arc BC.
    pub q_index: usize,
}

fn finite_or_null<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_none()
    }
}

/// The error figures of a run (docs/method.md#error-figures), over the steps computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ErrorFigures {
    /// Signed value of largest magnitude among all e_n and every running e_t(n).
    pub e_peak: f64,
    /// Signed value of largest magnitude among all e_n and the final e_t.
    pub e_max_eq21: f64,
    /// e_t after the last computed step.
    pub e_final: f64,
}

/// Running e_peak / e_max_eq21 bookkeeping (docs/method.md#error-figures), shared by the
/// solvers.
#[derive(Default)]
pub(crate) struct ErrorTracker {
    pub(crate) e_t: f64,
    peak: f64,
    max_step: f64,
}

impl ErrorTracker {
    pub(crate) fn add(&mut self, e_n: f64) {
        self.e_t += e_n;
        self.max_step = larger_magnitude(self.max_step, e_n);
        self.peak = larger_magnitude(larger_magnitude(self.peak, e_n), self.e_t);
    }

    pub(crate) fn figures(&self) -> ErrorFigures {
        ErrorFigures {
            e_peak: self.peak,
            e_max_eq21: larger_magnitude(self.max_step, self.e_t),
            e_final: self.e_t,
        }
    }
}

/// The signed value of larger magnitude; the first wins a tie.
pub(crate) fn larger_magnitude(a: f64, b: f64) -> f64 {
    if b.abs() > a.abs() { b } else { a }
}

/// What a run gives without its per-step record: enough for the search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSummary {
    /// Where the run stopped; `None` when satisfied.
    pub failure: Option<Failure>,
    /// Error figures over the steps computed.
    pub errors: ErrorFigures,
    /// Number of steps computed (N when satisfied).
    pub steps_done: usize,
}

impl RunSummary {
    /// Whether every step found a contact point.
    pub fn satisfied(&self) -> bool {
        self.failure.is_none()
    }
}

/// A synthesised profile with its step record.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The design solved.
    pub design: Design,
    /// The solver switches used.
    pub options: SolverOptions,
    /// Arc BC as discretised into N segments.
    pub arc_bc: ArcBc,
    /// P_1^(o) … P_n^(o), body frame (N points when satisfied; A = the last one).
    pub arc_ab: Vec<Point2>,
    /// The step record, steps 1 … n.
    pub steps: Vec<Step>,
    /// Outcome and error figures.
    pub summary: RunSummary,
    /// Diagnostics of the envelope method (`None` for the paper's method).
    pub envelope: Option<envelope::Diagnostics>,
}

impl Profile {
    /// Whether every step found a contact point.
    pub fn satisfied(&self) -> bool {
        self.summary.satisfied()
    }

    /// Steps held by each bound: (lower, upper, free).
    pub fn bound_counts(&self) -> (usize, usize, usize) {
        let count = |b: Option<Bound>| self.steps.iter().filter(|s| s.bound == b).count();
        (
            count(Some(Bound::Lower)),
            count(Some(Bound::Upper)),
            count(None),
        )
    }

    /// Step angle Δθ of the pulley (radians): its turn kΘ over N.
    pub fn step_angle(&self) -> f64 {
        self.design.turn() / self.options.steps as f64
    }

    /// Whether the step record (e_n, running e_t) describes `outline`: the paper's method on
    /// its own, unrounded outline with point pins. Otherwise (the envelope method's design law, a
    /// rounded outline, or round guides the paper's steps do not see) the true figures are the
    /// rotation check's.
    pub fn record_describes(&self, outline: &outline::Outline) -> bool {
        self.options.method == Method::Paper
            && outline.rounded_to.is_none()
            && self.design.guides.are_points()
    }
}

/// Test fixture shared by the modules' tests: the paper's optimum solved at `steps`.
#[cfg(test)]
pub(crate) fn paper_optimum_at(steps: usize) -> Profile {
    solve(
        &Design::paper_optimum(),
        &SolverOptions {
            steps,
            ..SolverOptions::default()
        },
    )
}

/// Synthesises the profile with the method the options name.
pub fn solve(design: &Design, options: &SolverOptions) -> Profile {
    match options.method {
        Method::Paper => paper::solve(design, options),
        Method::Envelope => envelope::solve(design, options),
    }
}

/// Runs the method without keeping the step record (used by the search).
pub fn evaluate(design: &Design, options: &SolverOptions) -> RunSummary {
    match options.method {
        Method::Paper => paper::evaluate(design, options),
        Method::Envelope => envelope::evaluate(design, options),
    }
}
