//! One set of a search evaluated: its design solved, its outline closed and checked, its figures
//! and why it failed, at the fidelity a stage asks for. Shared by the stages (`stage`) and the
//! screening of envelope stages (`screen`).

use super::spec::Filter;
use super::{ParamSet, Progress};
use crate::check::Limits;
use crate::model::{Design, FrameProblem, SolverOptions};
use crate::profile::{self, ErrorFigures, FailureReason};
use rayon::prelude::*;

/// Sets evaluated between two progress reports.
pub(super) const CHUNK: usize = 32;

/// Why a set is unsatisfied.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetFailureReason {
    /// No admissible contact point (the solver's `bounds`).
    Bounds,
    /// Equation 12 has no root and `unsolvable: fail` was chosen.
    Unsolvable,
    /// The set breaks a frame rule before any step: a pin inside the pulley, Fx ≥ 0, Ey ≥ 0,
    /// or an Arc BC radius that is not positive.
    Geometry,
    /// An envelope set whose closed outline fails validation (convexity, cable contact, pins,
    /// curvature) against the base spec's part: its cable, clearance and pin diameter.
    Invalid,
    /// An envelope set that was not evaluated in full because it cannot be among the sets the
    /// stage keeps (`screen`); its figures are those of the rotation check at the step angles.
    Screened,
}

impl SetFailureReason {
    /// The word in the CSV `failure_reason` column.
    pub fn name(self) -> &'static str {
        match self {
            SetFailureReason::Bounds => "bounds",
            SetFailureReason::Unsolvable => "unsolvable",
            SetFailureReason::Geometry => "geometry",
            SetFailureReason::Invalid => "invalid",
            SetFailureReason::Screened => "screened",
        }
    }
}

/// The step (0 for `geometry`) and reason of an unsatisfied set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SetFailure {
    /// The step it failed at.
    pub step: usize,
    /// Why it failed.
    pub reason: SetFailureReason,
}

/// One evaluated set; the errors cover the steps computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluated {
    /// The parameters.
    pub set: ParamSet,
    /// Error figures over the steps computed.
    pub errors: ErrorFigures,
    /// Where it failed; `None` when satisfied.
    pub failure: Option<SetFailure>,
    /// p95 of |e_peak| over the design tolerances (`robust`), computed only in a stage that
    /// ranks or filters by it and only for the sets that pass its other filters.
    pub e_peak_p95: Option<f64>,
}

impl Evaluated {
    /// Whether the set was solved to the end.
    pub fn satisfied(&self) -> bool {
        self.failure.is_none()
    }
}

/// The first frame rule the set breaks (`Design::frame_problems`, the pulley spec's rules), if
/// any, in words.
pub fn geometry_problem(d: &Design) -> Option<&'static str> {
    let reason = match d.frame_problems().first()? {
        FrameProblem::NotFinite => "a parameter is not finite",
        FrameProblem::ArcStartNotPositive | FrameProblem::RadiusLawNotPositive { .. } => {
            "Arc BC radius not positive"
        }
        FrameProblem::PulleyRadiusNotPositive => "r1 not positive",
        FrameProblem::WrongSide(_) => "pin on the wrong side (Fx ≥ 0 or Ey ≥ 0)",
        FrameProblem::PinInside { .. } => "pin inside the largest Arc BC radius",
    };
    Some(reason)
}

/// Solves one set at `options` (joint range and guides from `base`).
/// `limits` are the validator's (the base spec's part), used by the envelope method's sets.
pub fn evaluate_set(
    set: &ParamSet,
    base: &Design,
    options: &SolverOptions,
    limits: &Limits,
) -> Evaluated {
    let design = set.design(base);
    if geometry_problem(&design).is_some() {
        return Evaluated {
            set: *set,
            errors: ErrorFigures::default(),
            failure: Some(SetFailure {
                step: 0,
                reason: SetFailureReason::Geometry,
            }),
            e_peak_p95: None,
        };
    }
    if options.method == crate::model::Method::Envelope {
        return evaluate_envelope(set, &design, options, limits);
    }
    let s = profile::evaluate(&design, options);
    Evaluated {
        set: *set,
        errors: s.errors,
        failure: s.failure.map(|f| SetFailure {
            step: f.step,
            reason: match f.reason {
                FailureReason::Bounds => SetFailureReason::Bounds,
                FailureReason::Unsolvable => SetFailureReason::Unsolvable,
            },
        }),
        e_peak_p95: None,
    }
}

/// The envelope method's own figures are its design law; a set is ranked by the independent
/// rotation check of its closed outline, and one that fails validation is unsatisfied.
fn evaluate_envelope(
    set: &ParamSet,
    design: &crate::model::Design,
    options: &SolverOptions,
    limits: &Limits,
) -> Evaluated {
    let p = profile::envelope::solve_outline(design, options);
    let v = crate::check::run(&p, &crate::profile::outline::close(&p), limits);
    let failure = match p.summary.failure {
        Some(f) => Some(SetFailure {
            step: f.step,
            reason: SetFailureReason::Bounds,
        }),
        None if !v.passed() => Some(SetFailure {
            step: 0,
            reason: SetFailureReason::Invalid,
        }),
        None => None,
    };
    Evaluated {
        set: *set,
        errors: v.rotation.error_figures(),
        failure,
        e_peak_p95: None,
    }
}

/// Whether a set passes a stage's filters (a screened set never does).
pub fn passes(filter: &Filter, e: &Evaluated) -> bool {
    let screened = e
        .failure
        .is_some_and(|f| f.reason == SetFailureReason::Screened);
    !screened
        && (!filter.satisfied_only || e.satisfied())
        && filter
            .abs_below
            .iter()
            .all(|(m, bound)| m.of(e).abs() < *bound)
        && filter.params.iter().all(|b| b.holds(e.set.get(b.param)))
}

/// Evaluates `sets` in parallel; the result is in the order of `sets`.
pub fn evaluate_all(
    sets: &[ParamSet],
    base: &Design,
    options: &SolverOptions,
    limits: &Limits,
    progress: &dyn Progress,
) -> Vec<Evaluated> {
    let chunks: Vec<Vec<Evaluated>> = sets
        .par_chunks(CHUNK)
        .map(|chunk| {
            let out: Vec<Evaluated> = chunk
                .iter()
                .map(|s| evaluate_set(s, base, options, limits))
                .collect();
            progress.advance(chunk.len());
            out
        })
        .collect();
    chunks.concat()
}
