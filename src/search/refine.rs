//! Continuous refinement past the grid: Nelder–Mead from the best sets of the last stage.
//!
//! Takes the last stage's spec and result; gives the best set found inside the last stage's
//! ranges (the box of its grid) that satisfies the same filters, ranked by the same metric at
//! the same N. Only parameters that the last stage actually varied are free; Ex keeps
//! following l_oc when it did in the grid. The minimiser works in coordinates scaled to the
//! box, starting with a simplex of one grid step, and restarts from its best point with smaller
//! simplexes until a restart gains nothing (Nelder–Mead stalls on the kinks that the discrete
//! E-side tangent index puts into the error).

use super::evaluate::Evaluated;
use super::grid::ResolvedAxis;
use super::make::{Maker, Unmade};
use super::nelder_mead::{self, Options};
use super::spec::{RefineSpec, SearchSpec, StageSpec};
use super::stage::StageResult;
use super::{Metric, Param, ParamSet, Progress};
use crate::check::Limits;
use crate::geom::eps;
use crate::model::SolverOptions;
use rayon::prelude::*;

/// Each restart's simplex is this fraction of the one before.
const SHRINK: f64 = 0.25;

/// No restart after a simplex of this fraction of a grid step (five restarts at most). A method
/// parameter, not a comparison tolerance (those are `geom::eps`'s).
const LAST_SHRINK: f64 = 1e-3;

/// What the refinement found.
#[derive(Clone, Debug, PartialEq)]
pub struct Refinement {
    /// The figure minimised.
    pub metric: Metric,
    /// Solver steps N of the objective.
    pub steps: usize,
    /// The parameters that were free, with their box.
    pub free: Vec<FreeParam>,
    /// The best grid set (the first start).
    pub grid_best: Evaluated,
    /// The best set found from any start.
    pub best: Evaluated,
    /// Every start and where it ended.
    pub starts: Vec<RefineStart>,
    /// When the best set found cannot be made (`make`): that set and why. `best` is then the
    /// grid optimum and no refined spec is written.
    pub unmade: Option<(Evaluated, Unmade)>,
}

impl Refinement {
    /// |metric| of the grid optimum minus |metric| of the refined one (mm, ≥ 0).
    pub fn improvement(&self) -> f64 {
        self.metric.of(&self.grid_best).abs() - self.metric.of(&self.best).abs()
    }

    /// Objective evaluations over all starts.
    pub fn evaluations(&self) -> usize {
        self.starts.iter().map(|s| s.evaluations).sum()
    }
}

/// One free parameter and its box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeParam {
    /// The parameter.
    pub param: Param,
    /// Lower end of its box.
    pub min: f64,
    /// Upper end of its box.
    pub max: f64,
    /// The last stage's grid step (the first simplex's edge).
    pub step: f64,
}

/// One start of the minimiser.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineStart {
    /// The grid set it started from.
    pub from: Evaluated,
    /// The best set it reached.
    pub to: Evaluated,
    /// Objective evaluations it used.
    pub evaluations: usize,
}

/// Refines from the best `options.starts` kept sets of `last`; `None` if it kept none.
pub fn refine(
    spec: &SearchSpec,
    last_spec: &StageSpec,
    last: &StageResult,
    options: &RefineSpec,
    progress: &dyn Progress,
) -> Option<Refinement> {
    let grid_best = *last.best()?;
    let free = free_params(last);
    let follows = last.axes[Param::Ex.index()] == ResolvedAxis::FollowsLOc;
    let solver = SolverOptions {
        steps: last.steps,
        ..spec.base.solver
    };
    let problem = Objective {
        spec: &spec.base,
        base: spec.base.design,
        solver,
        limits: Limits::from_part(&spec.base.part),
        stage: last_spec,
        free: &free,
        follows,
    };
    let starts: Vec<Evaluated> = last
        .kept
        .iter()
        .take(options.starts)
        .map(|&i| last.sets[i])
        .collect();
    progress.start("refinement", starts.len());
    let runs: Vec<RefineStart> = starts
        .par_iter()
        .map(|from| {
            let r = problem.run(from, options.max_evaluations);
            progress.advance(1);
            r
        })
        .collect();
    progress.finish();
    // Best by |metric|, then by start order (starts are in rank order).
    let best = runs
        .iter()
        .map(|r| r.to)
        .min_by(|a, b| {
            last_spec
                .rank
                .of(a)
                .abs()
                .total_cmp(&last_spec.rank.of(b).abs())
        })
        .unwrap_or(grid_best);
    let unmade = unmade(spec, last.steps, best);
    Some(Refinement {
        metric: last_spec.rank,
        steps: last.steps,
        free,
        grid_best,
        best: if unmade.is_some() { grid_best } else { best },
        starts: runs,
        unmade,
    })
}

/// `Some` when `best` cannot be made (`make`): the set and why.
fn unmade(spec: &SearchSpec, steps: usize, best: Evaluated) -> Option<(Evaluated, Unmade)> {
    let maker = Maker::new(spec, steps);
    let mut sets = [best];
    maker.check_in_order(&mut sets, &[0], Some(1));
    maker.into_unmade().pop().map(|u| (best, u))
}

/// The parameters the stage varied, with the box of their values.
fn free_params(stage: &StageResult) -> Vec<FreeParam> {
    Param::ALL
        .iter()
        .filter_map(|&p| match &stage.axes[p.index()] {
            ResolvedAxis::Values {
                values,
                step: Some(step),
            } if values.len() > 1 => Some(FreeParam {
                param: p,
                min: values[0],
                max: values[values.len() - 1],
                step: *step,
            }),
            _ => None,
        })
        .collect()
}

struct Objective<'a> {
    /// The base spec: its tolerances, for `e_peak_p95`.
    spec: &'a crate::spec::Spec,
    /// The base spec's design: joint range and guides.
    base: crate::model::Design,
    solver: SolverOptions,
    /// The validator's limits (the base spec's part), for envelope sets.
    limits: Limits,
    stage: &'a StageSpec,
    free: &'a [FreeParam],
    follows: bool,
}

impl Objective<'_> {
    /// The set at scaled coordinates `u` (0 … 1 over each box) around `base`.
    fn set_at(&self, base: &ParamSet, u: &[f64]) -> ParamSet {
        let mut s = *base;
        for (f, &u) in self.free.iter().zip(u) {
            s.set(f.param, f.min + u * (f.max - f.min));
        }
        if self.follows {
            s.set(Param::Ex, s.get(Param::LOc));
        }
        s
    }

    fn evaluate(&self, set: &ParamSet) -> (Evaluated, f64) {
        let mut e =
            crate::search::evaluate::evaluate_set(set, &self.base, &self.solver, &self.limits);
        let robust = Metric::EPeakP95;
        if self.stage.uses(robust)
            && crate::search::evaluate::passes(&self.stage.filter.without(robust), &e)
        {
            e.e_peak_p95 = super::robust::e_peak_p95(set, self.spec, &self.solver);
        }
        let value = if crate::search::evaluate::passes(&self.stage.filter, &e) && e.satisfied() {
            self.stage.rank.of(&e).abs()
        } else {
            f64::INFINITY
        };
        (e, value)
    }

    fn run(&self, from: &Evaluated, budget: usize) -> RefineStart {
        let n = self.free.len();
        let scale = |f: &FreeParam| (f.max - f.min).max(f64::MIN_POSITIVE);
        let mut u: Vec<f64> = self
            .free
            .iter()
            .map(|f| (from.set.get(f.param) - f.min) / scale(f))
            .collect();
        let (mut best, mut value) = self.evaluate(&from.set);
        let mut evaluations = 1;
        let mut shrink = 1.0;
        while n > 0 && evaluations < budget {
            let options = Options {
                max_evaluations: budget - evaluations,
                x_tolerance: eps::REFINE_SIMPLEX,
                f_tolerance: eps::REFINE_SPREAD,
                initial_step: self
                    .free
                    .iter()
                    .map(|f| shrink * f.step / scale(f))
                    .collect(),
            };
            let m = nelder_mead::minimize(
                |x| self.evaluate(&self.set_at(&from.set, x)).1,
                &u,
                &vec![0.0; n],
                &vec![1.0; n],
                &options,
            );
            evaluations += m.evaluations;
            let gain = value - m.f;
            if m.f < value {
                u = m.x;
                value = m.f;
                best = self.evaluate(&self.set_at(&from.set, &u)).0;
            }
            if gain.is_nan() || gain <= eps::REFINE_GAIN || shrink < LAST_SHRINK {
                break;
            }
            shrink *= SHRINK;
        }
        RefineStart {
            from: *from,
            to: best,
            evaluations,
        }
    }
}
