//! Whether a set can be made: its spec run through the one pipeline (`analysis::analyse`) as
//! `build` runs it, so that no winner of a search is a part that `build` refuses.
//!
//! Takes the search spec, a stage's N and its sets in rank order; gives, for the first sets in
//! that order until enough can be made, whether each one can: its profile solved, its
//! validation passed (convexity, contact, pins, curvature) and its part made (hub, bore,
//! flanges, plates, bolts, print stack). A set that cannot is marked (`Evaluated::made`), and
//! why is kept: `Invalid` when a check of the outline fails, `Unbuildable` when the part cannot
//! be made from a valid outline, with the first error finding, for the summary and the CSV.
//!
//! Only sets that could be kept are checked, in rank order, in batches of `BATCH` (in
//! parallel); the batches depend on the ranking only, so the outputs do not depend on the
//! thread count. Sets past the last one needed are left unchecked.

use super::evaluate::{Evaluated, SetFailureReason};
use super::{ParamSet, SearchSpec};
use crate::check::{Check, Severity};
use rayon::prelude::*;
use std::sync::Mutex;

/// Sets checked between two looks at how many can be made.
const BATCH: usize = 8;

/// Why a checked set cannot be made.
#[derive(Clone, Debug, PartialEq)]
pub struct Unmade {
    /// Index of the set in its stage.
    pub set: usize,
    /// `Invalid` or `Unbuildable`.
    pub reason: SetFailureReason,
    /// The check that failed first.
    pub check: Check,
    /// Its message.
    pub message: String,
}

/// The spec a set of `spec` gives at `steps` solver steps (what best.yaml holds).
fn set_spec(spec: &SearchSpec, set: &ParamSet, steps: usize) -> crate::spec::Spec {
    super::spec_of(spec, set, steps, "-best")
}

/// Why a set cannot be made: its failure reason, the check and its message.
type Cause = (SetFailureReason, Check, String);

/// `None` when the set can be made; otherwise why not.
fn check(spec: &SearchSpec, set: &ParamSet, steps: usize) -> Option<Cause> {
    let a = crate::analysis::analyse(set_spec(spec, set, steps));
    if a.passed() && a.built.is_some() {
        return None;
    }
    let first = a.validation.at_least(Severity::Error).next();
    let (check, message) = first
        .map_or((Check::Solver, "the profile is unsatisfied".into()), |f| {
            (f.check, f.message.clone())
        });
    let reason = if check == Check::Part {
        SetFailureReason::Unbuildable
    } else {
        SetFailureReason::Invalid
    };
    Some((reason, check, message))
}

/// The make check of one stage: the search spec, the stage's N and every set it found that
/// cannot be made.
pub struct Maker<'a> {
    spec: &'a SearchSpec,
    steps: usize,
    unmade: Mutex<Vec<Unmade>>,
}

impl<'a> Maker<'a> {
    /// The make check of a stage of `spec` at `steps` solver steps.
    pub fn new(spec: &'a SearchSpec, steps: usize) -> Self {
        Maker {
            spec,
            steps,
            unmade: Mutex::new(Vec::new()),
        }
    }

    /// Checks the sets `ranked` (indices into `sets`, best first) in order until `need` of them
    /// can be made (`None`: all of them); marks each checked set (`made`) and keeps why those
    /// that cannot be made cannot (their `failure` stays the solver's). Sets already checked are
    /// not checked again.
    pub fn check_in_order(&self, sets: &mut [Evaluated], ranked: &[usize], need: Option<usize>) {
        let need = need.unwrap_or(usize::MAX);
        let mut made = 0;
        let mut next = 0;
        while made < need && next < ranked.len() {
            let end = ranked.len().min(next + BATCH);
            let todo = &ranked[next..end];
            let results: Vec<Option<Cause>> = todo
                .par_iter()
                .map(|&i| match sets[i].made {
                    Some(true) => None,
                    _ => check(self.spec, &sets[i].set, self.steps),
                })
                .collect();
            for (&i, result) in todo.iter().zip(results) {
                if made >= need {
                    break;
                }
                match result {
                    None => {
                        sets[i].made = Some(true);
                        made += 1;
                    }
                    Some(cause) => self.mark(&mut sets[i], i, cause),
                }
            }
            next = end;
        }
    }

    fn mark(&self, e: &mut Evaluated, set: usize, (reason, check, message): Cause) {
        e.made = Some(false);
        self.unmade
            .lock()
            .expect("invariant: no check panicked")
            .push(Unmade {
                set,
                reason,
                check,
                message,
            });
    }

    /// Every set found that cannot be made, by set index.
    pub fn into_unmade(self) -> Vec<Unmade> {
        let mut v = self
            .unmade
            .into_inner()
            .expect("invariant: no check panicked");
        v.sort_by_key(|u| u.set);
        v
    }
}
