//! The Pareto front of |e_peak| against the size of the part.
//!
//! Takes one stage's satisfied sets that keep its parameter bounds (its error bounds are left
//! out: error is what is traded here) and solves each again at N = `steps`; gives the sets
//! that are still satisfied with three figures, all to be small: |e_peak|, the bounding radius
//! of the part over the motion and |Ey| (how far pin E sits below the axis, i.e. how long
//! the link must be). The part turns about O, so its bounding radius over the whole motion is
//! the largest distance from O of its outline: of Arc BC and of Arc AB (the closure, Arc CD of
//! radius l_oc and Line DA, lies inside those). A set is on the front when no other set is at
//! least as good in all three figures and better in one.

use super::evaluate::geometry_problem;
use super::spec::{ParetoSpec, SearchSpec};
use super::stage::StageResult;
use super::{Param, ParamSet, Progress, SearchError};
use crate::model::SolverOptions;
use crate::profile::{self, ErrorFigures, Profile};
use rayon::prelude::*;

/// One candidate solved at the front's N.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParetoPoint {
    /// The parameters.
    pub set: ParamSet,
    /// Their error figures at the front's N.
    pub errors: ErrorFigures,
    /// Largest distance from O of Arc BC and Arc AB (mm).
    pub bounding_radius: f64,
}

impl ParetoPoint {
    /// (|e_peak|, bounding radius, |Ey|): the figures to minimise.
    pub fn objectives(&self) -> [f64; 3] {
        [
            self.errors.e_peak.abs(),
            self.bounding_radius,
            self.set.get(Param::Ey).abs(),
        ]
    }
}

/// The candidates and the front among them.
#[derive(Clone, Debug, PartialEq)]
pub struct ParetoFront {
    /// Stage (0-based) the candidates come from.
    pub stage: usize,
    /// Solver steps N the candidates were solved at.
    pub steps: usize,
    /// Sets of that stage that were solved again.
    pub candidates: usize,
    /// The candidates still satisfied at `steps`, in tuple order.
    pub points: Vec<ParetoPoint>,
    /// Indices into `points` of the front, by |e_peak| (then size, then tuple).
    pub front: Vec<usize>,
}

/// Largest distance from O of the profile's Arc BC and Arc AB.
pub fn bounding_radius(p: &Profile) -> f64 {
    p.arc_bc
        .points
        .iter()
        .chain(p.arc_ab.iter())
        .map(|q| q.coords.norm())
        .fold(0.0, f64::max)
}

/// Builds the front the spec asks for.
pub fn front(
    spec: &SearchSpec,
    stages: &[StageResult],
    p: &ParetoSpec,
    progress: &dyn Progress,
) -> Result<ParetoFront, SearchError> {
    let stage = stages.get(p.stage).ok_or(SearchError::NoSuchStage {
        stage: p.stage + 1,
        stages: stages.len(),
    })?;
    let bounds = spec
        .stages
        .get(p.stage)
        .map_or(&[][..], |s| &s.filter.params[..]);
    let candidates: Vec<ParamSet> = stage
        .sets
        .iter()
        .filter(|e| e.satisfied() && bounds.iter().all(|b| b.holds(e.set.get(b.param))))
        .map(|e| e.set)
        .collect();
    let options = SolverOptions {
        steps: p.steps,
        ..spec.base.solver
    };
    let base = spec.base.design;
    progress.start(&format!("pareto front, N = {}", p.steps), candidates.len());
    let solved: Vec<Vec<Option<ParetoPoint>>> = candidates
        .par_chunks(64)
        .map(|chunk| {
            let out = chunk
                .iter()
                .map(|s| solve_point(s, &base, &options))
                .collect();
            progress.advance(chunk.len());
            out
        })
        .collect();
    progress.finish();
    let points: Vec<ParetoPoint> = solved.into_iter().flatten().flatten().collect();
    let front = non_dominated(&points);
    Ok(ParetoFront {
        stage: p.stage,
        steps: p.steps,
        candidates: candidates.len(),
        points,
        front,
    })
}

fn solve_point(
    set: &ParamSet,
    base: &crate::model::Design,
    options: &SolverOptions,
) -> Option<ParetoPoint> {
    let design = set.design(base);
    if geometry_problem(&design).is_some() {
        return None;
    }
    let profile = profile::solve(&design, options);
    profile.satisfied().then(|| ParetoPoint {
        set: *set,
        errors: profile.summary.errors,
        bounding_radius: bounding_radius(&profile),
    })
}

/// Indices of the points no other point dominates, in (objectives, tuple) order.
pub fn non_dominated(points: &[ParetoPoint]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    // Points are in tuple order, so a stable sort leaves ties in tuple order.
    order.sort_by(|&a, &b| {
        let (oa, ob) = (points[a].objectives(), points[b].objectives());
        oa.iter()
            .zip(ob.iter())
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    // In this order a dominating point always comes first, and a point dominated by one off
    // the front is dominated by that one's dominator on the front.
    let mut front: Vec<usize> = Vec::new();
    for i in order {
        let p = points[i].objectives();
        let dominated = front
            .iter()
            .any(|&j| dominates(&points[j].objectives(), &p));
        if !dominated {
            front.push(i);
        }
    }
    front
}

fn dominates(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(e: f64, r: f64, ey: f64) -> ParetoPoint {
        ParetoPoint {
            set: ParamSet([-45.0, 2.0, 36.0, -ey, 36.0, -0.09, 13.0, 90.0]),
            errors: ErrorFigures {
                e_peak: e,
                e_max_eq21: e,
                e_final: e,
            },
            bounding_radius: r,
        }
    }

    #[test]
    fn front_by_brute_force() {
        let pts = vec![
            point(0.1, 40.0, 20.0),
            point(-0.2, 35.0, 20.0),
            point(0.3, 36.0, 20.0), // dominated by the second
            point(0.3, 30.0, 30.0),
            point(0.05, 40.0, 25.0),
            point(0.1, 40.0, 20.0), // equal to the first: neither dominates
            point(0.5, 30.0, 10.0),
        ];
        let front = non_dominated(&pts);
        let brute: Vec<usize> = (0..pts.len())
            .filter(|&i| {
                !(0..pts.len()).any(|j| dominates(&pts[j].objectives(), &pts[i].objectives()))
            })
            .collect();
        let mut sorted = front.clone();
        sorted.sort();
        assert_eq!(sorted, brute);
        assert_eq!(front[0], 4);
        assert!(!front.contains(&2));
    }
}
