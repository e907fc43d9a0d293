//! One stage: evaluate the full grid, filter, rank, keep, and pass ranges on.
//!
//! Takes the search spec and the ranges of the stage before; gives a `StageResult` with every
//! evaluated set in tuple order. The sets are evaluated in parallel (rayon) in chunks whose
//! results are put back in grid order, so nothing downstream depends on the thread count.

use super::evaluate::{Evaluated, SetFailureReason, evaluate_all, passes};
use super::grid::{self, Interval, ResolvedAxis};
use super::make::{Maker, Unmade};
use super::spec::{Keep, SearchSpec, StageSpec};
use super::{Metric, PARAM_COUNT, Param, ParamSet, Progress, SearchError};
use crate::check::Limits;
use crate::model::SolverOptions;
use rayon::prelude::*;

/// What one stage gave.
#[derive(Clone, Debug)]
pub struct StageResult {
    /// The stage's name.
    pub name: String,
    /// Solver steps N.
    pub steps: usize,
    /// The values each parameter took.
    pub axes: [ResolvedAxis; PARAM_COUNT],
    /// Every set, sorted by the parameter tuple.
    pub sets: Vec<Evaluated>,
    /// Sets solved to the end.
    pub satisfied: usize,
    /// Sets that passed every filter.
    pub passed: usize,
    /// Indices into `sets` of the kept sets, best first.
    pub kept: Vec<usize>,
    /// Bounding box of the kept sets (what a later `range: previous` uses); `None` if none.
    pub ranges: Option<[Interval; PARAM_COUNT]>,
    /// Whether the stage computed `e_peak_p95` (it ranks or filters by it).
    pub robust: bool,
    /// The sets checked for being made (`make`) that cannot be, by set index.
    pub unmade: Vec<Unmade>,
    /// The figure the stage ranks by.
    pub rank: Metric,
}

impl StageResult {
    /// The best kept set.
    pub fn best(&self) -> Option<&Evaluated> {
        self.kept.first().map(|&i| &self.sets[i])
    }

    /// The best-ranked set found not makeable (the stage's ranking order: |rank figure|, then
    /// the parameter tuple).
    pub fn first_unmade(&self) -> Option<&Unmade> {
        // `unmade` is in set order; the best-ranked is the one of smallest figure.
        self.unmade.iter().min_by(|a, b| {
            let f = |u: &Unmade| self.rank_figure(u.set);
            f(a).total_cmp(&f(b)).then(a.set.cmp(&b.set))
        })
    }

    fn rank_figure(&self, set: usize) -> f64 {
        self.rank.of(&self.sets[set]).abs()
    }

    /// The parameters whose value in the stage's best set is the first or last of a grid of more
    /// than one value, with that value and whether it is the upper end: the optimum may lie
    /// past the grid, which a wider range would show.
    pub fn best_on_edges(&self) -> Vec<GridEdge> {
        let Some(best) = self.best() else {
            return Vec::new();
        };
        Param::ALL
            .iter()
            .filter_map(|&p| {
                let values = self.axes[p.index()].values()?;
                let (&first, &last) = (values.first()?, values.last()?);
                let v = best.set.get(p);
                (values.len() > 1 && (v == first || v == last)).then_some(GridEdge {
                    param: p,
                    value: v,
                    upper: v == last,
                    range: [first, last],
                })
            })
            .collect()
    }

    /// Why set `i` cannot be made, when it was checked and cannot.
    pub fn unmade_of(&self, i: usize) -> Option<&Unmade> {
        let k = self.unmade.binary_search_by_key(&i, |u| u.set).ok()?;
        Some(&self.unmade[k])
    }

    /// How many sets ended how.
    pub fn outcomes(&self) -> Outcomes {
        let mut o = Outcomes::default();
        for (i, e) in self.sets.iter().enumerate() {
            let reason = self
                .unmade_of(i)
                .map(|u| u.reason)
                .or(e.failure.map(|f| f.reason));
            let count = match reason {
                None => &mut o.satisfied,
                Some(SetFailureReason::Screened) => &mut o.screened,
                Some(SetFailureReason::Invalid) => &mut o.invalid,
                Some(SetFailureReason::Unbuildable) => &mut o.unbuildable,
                Some(_) => &mut o.unsatisfied,
            };
            *count += 1;
        }
        o.made = self.sets.iter().filter(|e| e.made == Some(true)).count();
        o
    }
}

/// A parameter of a stage's best set at an end of its grid (`StageResult::best_on_edges`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct GridEdge {
    /// The parameter.
    #[serde(serialize_with = "param_name")]
    pub param: Param,
    /// The best set's value.
    pub value: f64,
    /// Whether it is the grid's last value (else its first).
    pub upper: bool,
    /// The grid's first and last values.
    pub range: [f64; 2],
}

fn param_name<S: serde::Serializer>(p: &Param, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(p.name())
}

/// A stage's sets counted by how they ended; the first five add up to the stage's sets.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Outcomes {
    /// Evaluated in full and solved to the end, and not found unmakeable (`StageResult::
    /// satisfied` counts the sets the solver satisfied, the paper's figure).
    pub satisfied: usize,
    /// The solver failed (no contact point, no root) or a frame rule was broken.
    pub unsatisfied: usize,
    /// Not evaluated in full: they cannot be among the sets the stage keeps (`screen`).
    pub screened: usize,
    /// Their outline fails validation (envelope sets, and any set checked for being made).
    pub invalid: usize,
    /// Valid outlines whose part cannot be made.
    pub unbuildable: usize,
    /// Of the satisfied sets, those checked and found makeable (`make`: only the sets the
    /// stage could keep are checked, in rank order).
    pub made: usize,
}

/// Runs every stage in order.
pub fn run_all(
    spec: &SearchSpec,
    progress: &dyn Progress,
) -> Result<Vec<StageResult>, SearchError> {
    let mut out: Vec<StageResult> = Vec::with_capacity(spec.stages.len());
    for (i, stage) in spec.stages.iter().enumerate() {
        // A previous stage that kept nothing is an error when an axis asks for its ranges.
        let previous = out.last().and_then(|s: &StageResult| s.ranges.as_ref());
        let result = run_one(spec, i, stage, previous, progress).map_err(|e| match e {
            SearchError::NothingKept { ref why, .. } if why.is_empty() => {
                with_why(e, out.last().map_or(String::new(), nothing_made))
            }
            e => e,
        })?;
        out.push(result);
    }
    Ok(out)
}

/// `e` (`NothingKept`) with its `why`.
fn with_why(e: SearchError, reason: String) -> SearchError {
    match e {
        SearchError::NothingKept {
            stage,
            name,
            param,
            previous,
            ..
        } => SearchError::NothingKept {
            stage,
            name,
            param,
            previous,
            why: reason,
        },
        e => e,
    }
}

/// Why a stage that kept nothing kept nothing, when its sets could not be made: how many and
/// the best-ranked one's first failed check; "" otherwise.
fn nothing_made(stage: &StageResult) -> String {
    match stage.first_unmade() {
        Some(u) => format!(
            ": the {} sets that passed its filters cannot be made; the best-ranked ({}): {}: {}",
            stage.unmade.len(),
            stage.sets[u.set].set,
            u.check.name(),
            u.message
        ),
        None => String::new(),
    }
}

/// Runs stage `index` (0-based) of `spec` with the ranges the stage before passed on.
pub fn run_one(
    spec: &SearchSpec,
    index: usize,
    stage: &StageSpec,
    previous: Option<&[Interval; PARAM_COUNT]>,
    progress: &dyn Progress,
) -> Result<StageResult, SearchError> {
    let axes = grid::resolve(index, stage, previous, spec.max_sets)?;
    let sets = grid::sets(&axes);
    let options = SolverOptions {
        steps: stage.steps,
        ..spec.base.solver
    };
    progress.start(
        &format!("stage {} ({}), N = {}", index + 1, stage.name, stage.steps),
        sets.len(),
    );
    let limits = Limits::from_part(&spec.base.part);
    let base = &spec.base.design;
    let maker = Maker::new(spec, stage.steps);
    let sets = match screened_keep(spec, index, stage) {
        Some(keep) => super::screen::evaluate(
            &sets,
            base,
            &options,
            &limits,
            (&stage.filter, stage.rank),
            keep,
            Some(&maker),
            progress,
        ),
        None => evaluate_all(&sets, base, &options, &limits, progress),
    };
    progress.finish();
    let mut sets = if stage.uses(Metric::EPeakP95) {
        with_p95(spec, stage, &options, sets, progress)
    } else {
        sets
    };
    let ranked = ranked(stage, &sets);
    maker.check_in_order(&mut sets, &ranked, needed(spec, index, stage));
    let mut result = select(stage, axes, sets);
    result.unmade = maker.into_unmade();
    Ok(result)
}

/// How many of a stage's ranked sets must be makeable (`make`): its K best, or with `keep: all`
/// every set unless it is the last stage, whose winner and refinement starts are all that is
/// read. `None`: every set.
fn needed(spec: &SearchSpec, index: usize, stage: &StageSpec) -> Option<usize> {
    match stage.keep {
        Keep::Best(k) => Some(k),
        Keep::All if index + 1 == spec.stages.len() => {
            Some(spec.refine.map_or(1, |r| r.starts.max(1)))
        }
        Keep::All => None,
    }
}

/// The sets that pass the stage's filters, best first (`evaluate::ranked`).
pub fn ranked(stage: &StageSpec, sets: &[Evaluated]) -> Vec<usize> {
    super::evaluate::ranked(&stage.filter, stage.rank, sets)
}

/// How many of stage `index`'s best sets later code reads, when the stage may be screened
/// (`screen`): envelope sets only (the paper's method has no costly validation), never the
/// Pareto front's stage (it reads every satisfied set). A `best: K` stage passes on the box of
/// its K best; the last stage's `keep: all` is read only for the winner and the refinement's
/// starts. `None`: evaluate every set in full.
pub fn screened_keep(spec: &SearchSpec, index: usize, stage: &StageSpec) -> Option<usize> {
    if spec.base.solver.method != crate::model::Method::Envelope
        || spec.pareto.as_ref().is_some_and(|p| p.stage == index)
        || stage.uses(Metric::EPeakP95)
    {
        return None;
    }
    match stage.keep {
        Keep::Best(0) => None,
        Keep::Best(k) => Some(k),
        Keep::All if index + 1 == spec.stages.len() => {
            Some(spec.refine.map_or(1, |r| r.starts.max(1)))
        }
        Keep::All => None,
    }
}

/// `sets` with `e_peak_p95` computed (`robust`) for those that pass the stage's other filters.
fn with_p95(
    spec: &SearchSpec,
    stage: &StageSpec,
    options: &SolverOptions,
    mut sets: Vec<Evaluated>,
    progress: &dyn Progress,
) -> Vec<Evaluated> {
    let others = stage.filter.without(Metric::EPeakP95);
    let todo: Vec<usize> = (0..sets.len())
        .filter(|&i| passes(&others, &sets[i]))
        .collect();
    progress.start(
        &format!("{}: e_peak_p95 of {} sets", stage.name, todo.len()),
        todo.len(),
    );
    let p95: Vec<Option<f64>> = todo
        .par_iter()
        .map(|&i| {
            let p = super::robust::e_peak_p95(&sets[i].set, &spec.base, options);
            progress.advance(1);
            p
        })
        .collect();
    progress.finish();
    for (&i, p) in todo.iter().zip(p95) {
        sets[i].e_peak_p95 = p;
    }
    sets
}

/// Filters, ranks and keeps (docs/method.md#staged-search: ties broken by the parameter tuple).
pub fn select(
    stage: &StageSpec,
    axes: [ResolvedAxis; PARAM_COUNT],
    sets: Vec<Evaluated>,
) -> StageResult {
    let satisfied = sets.iter().filter(|e| e.satisfied()).count();
    let mut ranked = ranked(stage, &sets);
    let passed = ranked.len();
    if let Keep::Best(k) = stage.keep {
        ranked.truncate(k);
    }
    let ranges = bounding_box(ranked.iter().map(|&i| &sets[i].set));
    StageResult {
        name: stage.name.clone(),
        steps: stage.steps,
        axes,
        sets,
        satisfied,
        passed,
        kept: ranked,
        ranges,
        robust: stage.uses(Metric::EPeakP95),
        unmade: Vec::new(),
        rank: stage.rank,
    }
}

/// min..max of each parameter over `sets`; `None` when there is none.
pub fn bounding_box<'a>(
    mut sets: impl Iterator<Item = &'a ParamSet>,
) -> Option<[Interval; PARAM_COUNT]> {
    let first = sets.next()?;
    let mut b = first.0.map(Interval::point);
    for s in sets {
        for p in Param::ALL {
            b[p.index()] = b[p.index()].hull(s.get(p));
        }
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::Limits;
    use crate::model::Design;
    use crate::profile::ErrorFigures;
    use crate::search::evaluate::{SetFailure, SetFailureReason, geometry_problem};
    use crate::search::screen::tests::{options, sets};
    use crate::search::screen::{self, is_screened};
    use crate::search::spec::{Filter, ParamBound};

    fn evaluated(fx: f64, e: f64, satisfied: bool) -> Evaluated {
        Evaluated {
            set: ParamSet([fx, 2.0, 36.0, -20.0, 36.0, -0.09, 13.0, 90.0]),
            errors: ErrorFigures {
                e_peak: e,
                e_max_eq21: e,
                e_final: e,
            },
            failure: (!satisfied).then_some(SetFailure {
                step: 3,
                reason: SetFailureReason::Bounds,
            }),
            e_peak_p95: None,
            made: None,
        }
    }

    fn stage(keep: Keep) -> StageSpec {
        StageSpec {
            name: "t".into(),
            steps: 90,
            axes: [super::super::spec::Axis::Fixed(0.0); PARAM_COUNT],
            filter: Filter {
                satisfied_only: true,
                abs_below: vec![(Metric::EPeak, 0.5)],
                params: vec![ParamBound {
                    param: Param::Fx,
                    min: Some(-60.0),
                    max: None,
                }],
            },
            rank: Metric::EPeak,
            keep,
            grid_at: None,
        }
    }

    #[test]
    fn filters_rank_with_tuple_ties_and_keeps_the_best() {
        let sets = vec![
            evaluated(-70.0, 0.01, true), // outside the Fx bound
            evaluated(-60.0, -0.2, true),
            evaluated(-55.0, 0.2, true), // ties with −60 in |e|: tuple order decides
            evaluated(-50.0, 0.1, false),
            evaluated(-45.0, 0.6, true), // above the error bound
            evaluated(-40.0, 0.05, true),
        ];
        let axes = std::array::from_fn(|_| ResolvedAxis::FollowsLOc);
        let r = select(&stage(Keep::Best(2)), axes, sets);
        assert_eq!(r.satisfied, 5);
        assert_eq!(r.passed, 3);
        assert_eq!(r.kept, vec![5, 1]);
        let ranges = r.ranges.expect("kept some");
        assert_eq!(
            ranges[Param::Fx.index()],
            Interval {
                min: -60.0,
                max: -40.0
            }
        );
    }

    #[test]
    fn geometry_rules() {
        let ok = Design::paper_optimum();
        assert_eq!(geometry_problem(&ok), None);
        let inside = Design {
            f: crate::geom::Point2::new(-20.0, 2.0),
            ..ok
        };
        assert!(geometry_problem(&inside).is_some());
        let shrunk = Design { dc: -0.5, ..ok };
        assert!(geometry_problem(&shrunk).is_some());
    }

    /// A stage over fixed axes that filters and ranks by e_peak (for the screening test).
    fn screened_stage(keep: Keep, satisfied_only: bool) -> StageSpec {
        StageSpec {
            name: "t".into(),
            steps: 90,
            axes: [crate::search::spec::Axis::Fixed(0.0); PARAM_COUNT],
            filter: Filter {
                satisfied_only,
                abs_below: vec![(Metric::EPeak, 0.5)],
                params: vec![ParamBound {
                    param: Param::Fx,
                    min: Some(-90.0),
                    max: None,
                }],
            },
            rank: Metric::EPeak,
            keep,
            grid_at: None,
        }
    }

    /// Screening keeps exactly what the full evaluation keeps: the same sets in the same order
    /// with the same figures, and every set it evaluated has the full figures.
    #[test]
    fn screening_keeps_what_the_full_evaluation_keeps() {
        let limits = Limits::default();
        let base = &crate::model::Design::paper_optimum();
        let options = options(90);
        let sets = sets();
        let full = crate::search::evaluate::evaluate_all(&sets, base, &options, &limits, &());
        for satisfied_only in [true, false] {
            for k in [1, 3, 20, 200] {
                let spec = screened_stage(Keep::Best(k), satisfied_only);
                let (filter, rank) = (&spec.filter, spec.rank);
                let screened =
                    screen::evaluate(&sets, base, &options, &limits, (filter, rank), k, None, &());
                let axes = std::array::from_fn(|_| crate::search::ResolvedAxis::FollowsLOc);
                let a = select(&spec, axes.clone(), full.clone());
                let b = select(&spec, axes, screened.clone());
                assert_eq!(a.kept, b.kept, "k {k}, satisfied only {satisfied_only}");
                assert_eq!(a.ranges, b.ranges);
                for &i in &b.kept {
                    assert_eq!(full[i], screened[i]);
                }
                for (f, s) in full.iter().zip(&screened) {
                    assert!(is_screened(s) || f == s, "{f:?} vs {s:?}");
                }
                assert!(screened.iter().any(is_screened), "k {k}: nothing screened");
            }
        }
    }
}
