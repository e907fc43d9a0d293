//! Screening: which sets of an envelope stage need the full evaluation.
//!
//! Takes a stage's sets, how many of its best sets later code reads (`K`) and the stage's filter
//! and rank; gives every set's `Evaluated`, in the order of the sets, with the first `K` passing
//! sets by rank exactly those of a full evaluation. An envelope set is ranked by the rotation
//! check of its validated outline (`evaluate::evaluate_set`), which costs a solve, a sweep at
//! `Limits::substeps` angles per step and every validation check. A set whose rank figure cannot
//! beat the K-th best found so far does not need it.
//!
//! **The bound.** `step_check` solves the set's outline (`envelope::solve_shape`: the same Arc
//! BC and Arc AB as the full solve, bit for bit, without integrating the design law, which
//! feeds only the step record) and runs the same rotation sweep on the same polygon with one
//! angle per solver step. Its angles are the full check's step angles, the same
//! floating-point numbers (`check::rotation` computes the step angles as n·Δθ whatever the
//! sub-step count), the pins are turned by the same rotations and the cable is laid on the same
//! hull, so each of its errors is the full check's error at that step angle. The walk to the
//! tangent vertices starts from the previous angle's, which is the only difference: where several
//! hull vertices are equally extreme (collinear with the pin) another one may be found, and the
//! length then differs only by rounding, far below `eps::SAME_LENGTH`. Hence, per set,
//! - e_peak: the full check takes the largest magnitude over a superset of these angles, so
//!   |e_peak| ≥ |largest step-angle error| − `eps::SAME_LENGTH`;
//! - e_max_eq21 and e_final: the full check computes them from the step-angle errors alone by the
//!   same formula, so they agree within 2·`eps::SAME_LENGTH` (a difference of two errors).
//!
//! `bound` = |rank figure of the step check| − 2·`eps::SAME_LENGTH` ≤ |rank figure of the full
//! evaluation| for every set, valid or not, solver failure or not (NaN is taken as −∞: always
//! evaluated).
//!
//! **The screening.** Sets that break a frame rule are evaluated in full (no solve; exact).
//! The others are step-checked; those outside the filter's parameter bounds can never pass and
//! stay screened; the rest are evaluated in full in increasing order of `bound` (ties by grid
//! index), `BATCH` at a time. After each batch T is the K-th smallest |rank figure| (total
//! order, as `stage::select` sorts) among the evaluated sets that pass the filter; evaluation
//! stops at the first set whose bound is above T. Every set left has |figure| ≥ bound > T, so
//! at least K passing sets sort strictly before it and it is not among the first K kept: the
//! first K kept sets, their order and their figures are those of a full evaluation. The batches
//! depend only on the sorted bounds, not on the thread count, so the outputs are deterministic.
//!
//! **A screened set's row** has `failure_reason` `screened` (step 0, never satisfied, never
//! passes a filter) and the step check's figures: e_peak over the step angles only (a lower
//! bound on the full figure), e_max_eq21 and e_final as the full check gives them.

use super::Metric;
use super::evaluate::{self, Evaluated, SetFailureReason};
use super::make::Maker;
use super::spec::Filter;
use super::{ParamSet, Progress};
use crate::analysis::evaluate::{self as analysis, Fidelity};
use crate::check::Limits;
use crate::geom::eps;
use crate::model::SolverOptions;
use rayon::prelude::*;

/// Sets evaluated in full between two updates of the threshold.
const BATCH: usize = 64;

/// The set solved and checked at the step angles only; `failure` is `Screened`.
pub fn step_check(
    set: &ParamSet,
    base: &crate::model::Design,
    options: &SolverOptions,
    limits: &Limits,
) -> Evaluated {
    let e = analysis::evaluate(&set.design(base), options, limits, Fidelity::Screen);
    Evaluated::of(set, e)
}

/// A lower bound on |`rank` figure| of the full evaluation of the set `step_check` gave `e`.
pub fn bound(e: &Evaluated, rank: Metric) -> f64 {
    let b = rank.of(e).abs() - 2.0 * eps::SAME_LENGTH;
    if b.is_nan() { f64::NEG_INFINITY } else { b }
}

/// Evaluates `sets` so that the first `keep` passing sets by `rank` are exact (module docs).
/// With a `maker`, the first `keep` passing sets are also the first that can be made: the
/// threshold counts only those (`make`), checked in rank order as the threshold is computed.
#[allow(clippy::too_many_arguments)]
pub fn evaluate(
    sets: &[ParamSet],
    base: &crate::model::Design,
    options: &SolverOptions,
    limits: &Limits,
    (filter, rank): (&Filter, Metric),
    keep: usize,
    maker: Option<&Maker>,
    progress: &dyn Progress,
) -> Vec<Evaluated> {
    let mut out: Vec<Evaluated> = sets
        .par_chunks(evaluate::CHUNK)
        .map(|chunk| {
            let part: Vec<Evaluated> = chunk
                .iter()
                .map(|s| {
                    if crate::search::evaluate::geometry_problem(&s.design(base)).is_some() {
                        crate::search::evaluate::evaluate_set(s, base, options, limits)
                    } else {
                        step_check(s, base, options, limits)
                    }
                })
                .collect();
            progress.advance(chunk.len());
            part
        })
        .collect::<Vec<_>>()
        .concat();
    let mut order: Vec<(f64, usize)> = (0..out.len())
        .filter(|&i| {
            is_screened(&out[i])
                && filter
                    .params
                    .iter()
                    .all(|b| b.holds(out[i].set.get(b.param)))
        })
        .map(|i| (bound(&out[i], rank), i))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut next = 0;
    while next < order.len() {
        let t = threshold(&mut out, (filter, rank), keep, maker);
        let end = (next..order.len().min(next + BATCH))
            .find(|&j| order[j].0.total_cmp(&t).is_gt())
            .unwrap_or(order.len().min(next + BATCH));
        if end == next {
            break;
        }
        let batch: Vec<Evaluated> = order[next..end]
            .par_iter()
            .map(|&(_, i)| crate::search::evaluate::evaluate_set(&sets[i], base, options, limits))
            .collect();
        for (&(_, i), e) in order[next..end].iter().zip(batch) {
            out[i] = e;
        }
        next = end;
    }
    out
}

pub(super) fn is_screened(e: &Evaluated) -> bool {
    e.failure
        .is_some_and(|f| f.reason == SetFailureReason::Screened)
}

/// The `keep`-th smallest |rank figure| among the sets that pass `filter` (and, with a `maker`,
/// can be made: checked here in rank order); +∞ while fewer pass.
fn threshold(
    sets: &mut [Evaluated],
    (filter, rank): (&Filter, Metric),
    keep: usize,
    maker: Option<&Maker>,
) -> f64 {
    let mut ranked = evaluate::ranked(filter, rank, sets);
    if let Some(m) = maker {
        m.check_in_order(sets, &ranked, Some(keep));
        // The check only marks sets that cannot be made; they no longer pass.
        ranked.retain(|&i| sets[i].made != Some(false));
    }
    if keep == 0 || ranked.len() < keep {
        return f64::INFINITY;
    }
    rank.of(&sets[ranked[keep - 1]]).abs()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::profile;

    /// Envelope sets around the envelope search's optimum and far from it: valid, invalid,
    /// forced at rest and free at rest, with solver failures and frame-rule breaks.
    pub(crate) fn sets() -> Vec<ParamSet> {
        let mut out = Vec::new();
        for fx in [-100.0, -70.0, -55.0, -45.0] {
            for fy in [-20.0, -6.0, 0.0, 10.0] {
                for ey in [-40.0, -20.0] {
                    for l_oc in [30.0, 36.0, 39.0] {
                        for dc in [-0.2, -0.08, 0.0] {
                            out.push(ParamSet([fx, fy, l_oc, ey, l_oc, dc, 13.0, 90.0]));
                        }
                    }
                }
            }
        }
        out
    }

    pub(crate) fn options(steps: usize) -> SolverOptions {
        SolverOptions {
            steps,
            method: crate::model::Method::Envelope,
            ..SolverOptions::default()
        }
    }

    /// The bound is below the full evaluation's figure for every set, and the step check's
    /// e_max_eq21 and e_final are the full check's.
    #[test]
    fn bound_is_a_lower_bound_for_every_set() {
        let limits = Limits::default();
        let base = &crate::model::Design::paper_optimum();
        let mut screened = 0;
        for steps in [90, 450] {
            let options = options(steps);
            for set in sets().iter().step_by(if steps == 90 { 1 } else { 7 }) {
                if crate::search::evaluate::geometry_problem(&set.design(base)).is_some() {
                    continue;
                }
                let full = crate::search::evaluate::evaluate_set(set, base, &options, &limits);
                let step = step_check(set, base, &options, &limits);
                screened += 1;
                for rank in [Metric::EPeak, Metric::EMaxEq21] {
                    let (b, f) = (bound(&step, rank), rank.of(&full).abs());
                    assert!(
                        b <= f,
                        "{set:?} N {steps}: bound {b} > |{}| {f}",
                        rank.name()
                    );
                }
                let (a, b) = (step.errors, full.errors);
                assert!(
                    (a.e_final - b.e_final).abs() <= 2.0 * eps::SAME_LENGTH,
                    "{set:?}: {a:?} {b:?}"
                );
                assert!(
                    (a.e_max_eq21 - b.e_max_eq21).abs() <= 2.0 * eps::SAME_LENGTH,
                    "{set:?}"
                );
            }
        }
        assert!(screened > 200, "{screened} sets checked");
    }

    /// The step check's outline is the full solve's, bit for bit (what the bound rests on),
    /// with point pins and with the 2 mm guides of configs/posts-search.yaml.
    #[test]
    fn step_check_solves_the_same_outline() {
        let guide = |sense, travel: f64| crate::model::guide::Guide {
            diameter: 3.0,
            wrap_radius: 2.0,
            sense,
            travel: travel.to_radians(),
        };
        let posts = crate::model::guide::Guides {
            f: Some(guide(crate::model::guide::Sense::Ccw, 0.0)),
            e: Some(guide(crate::model::guide::Sense::Cw, -90.0)),
        };
        let mut solved = 0;
        for guides in [crate::model::guide::Guides::POINTS, posts] {
            let base = &crate::model::Design {
                guides,
                ..crate::model::Design::paper_optimum()
            };
            for (k, set) in sets().iter().enumerate() {
                let options = options(if k % 9 == 0 { 450 } else { 90 });
                let design = set.design(base);
                if crate::search::evaluate::geometry_problem(&design).is_some() {
                    continue;
                }
                let shape = profile::envelope::solve_shape(&design, &options);
                let full = profile::envelope::solve_outline(&design, &options);
                assert_eq!(shape.arc_bc, full.arc_bc);
                assert_eq!(shape.arc_ab, full.arc_ab, "{set:?}");
                assert_eq!(shape.summary.failure, full.summary.failure, "{set:?}");
                solved += 1;
            }
        }
        assert!(solved > 400, "{solved} sets solved");
    }
}
