//! The sets of a stage evaluated (`analysis::evaluate` of each set's design, in parallel, in
//! grid order) and the stage's filters. Shared by the stages (`stage`) and the screening of
//! envelope stages (`screen`).

use super::spec::Filter;
use super::{Metric, ParamSet, Progress};
use crate::analysis::evaluate::{Evaluation, Fidelity, evaluate};
pub use crate::analysis::evaluate::{SetFailure, SetFailureReason, geometry_problem};
use crate::check::Limits;
use crate::model::{Design, SolverOptions};
use crate::profile::ErrorFigures;
use rayon::prelude::*;

/// Sets evaluated between two progress reports.
pub(super) const CHUNK: usize = 32;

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
    /// Whether the set can be made (`make`): `None` until checked, which is done only for the
    /// sets a stage could keep, in rank order.
    pub made: Option<bool>,
}

impl Evaluated {
    /// `set` with the figures of its design's evaluation.
    pub fn of(set: &ParamSet, e: Evaluation) -> Evaluated {
        Evaluated {
            set: *set,
            errors: e.errors,
            failure: e.failure,
            e_peak_p95: None,
            made: None,
        }
    }

    /// Whether the set was solved to the end.
    pub fn satisfied(&self) -> bool {
        self.failure.is_none()
    }
}

/// Solves one set at `options` (joint range and guides from `base`) at the fidelity stages
/// rank by. `limits` are the validator's (the base spec's part), used by the envelope method's
/// sets.
pub fn evaluate_set(
    set: &ParamSet,
    base: &Design,
    options: &SolverOptions,
    limits: &Limits,
) -> Evaluated {
    Evaluated::of(
        set,
        evaluate(&set.design(base), options, limits, Fidelity::Rank),
    )
}

/// Whether a set passes a stage's filters (a screened set never does, nor one found not to be
/// makeable).
pub fn passes(filter: &Filter, e: &Evaluated) -> bool {
    let screened = e
        .failure
        .is_some_and(|f| f.reason == SetFailureReason::Screened);
    !screened
        && e.made != Some(false)
        && (!filter.satisfied_only || e.satisfied())
        && filter
            .abs_below
            .iter()
            .all(|(m, bound)| m.of(e).abs() < *bound)
        && filter.params.iter().all(|b| b.holds(e.set.get(b.param)))
}

/// The sets that pass `filter`, best first by |`rank` figure| (ties by the parameter tuple: the
/// sets are in tuple order and the sort is stable).
pub fn ranked(filter: &Filter, rank: Metric, sets: &[Evaluated]) -> Vec<usize> {
    let mut ranked: Vec<usize> = (0..sets.len())
        .filter(|&i| passes(filter, &sets[i]))
        .collect();
    ranked.sort_by(|&a, &b| rank.of(&sets[a]).abs().total_cmp(&rank.of(&sets[b]).abs()));
    ranked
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
