//! Grids of one stage: each parameter's values, and every set in tuple order.
//!
//! Takes a stage's axes and the ranges the stage before passes on; gives the values of each
//! parameter and the sets. Values are generated from integer indices, `min + i·step` rounded
//! to 1e−9, so that float steps give exactly the inclusive counts of the paper (0.01 over
//! −0.15 … −0.05 is 11 values, not 10 or 12) and print as written.

use super::spec::{Axis, StageSpec};
use super::{PARAM_COUNT, Param, ParamSet, SearchError, clean_value};
use crate::geom::eps;
use serde::Serialize;

/// A closed range of one parameter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Interval {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
}

impl Interval {
    /// The interval holding `v` only.
    pub fn point(v: f64) -> Self {
        Interval { min: v, max: v }
    }

    /// The smallest interval holding both.
    pub fn hull(self, v: f64) -> Self {
        Interval {
            min: self.min.min(v),
            max: self.max.max(v),
        }
    }
}

/// One parameter's values in a stage.
#[derive(Clone, Debug, PartialEq)]
pub enum ResolvedAxis {
    /// Ascending values; `step` is `None` for a fixed value.
    Values {
        /// The values.
        values: Vec<f64>,
        /// Their step.
        step: Option<f64>,
    },
    /// Ex = l_oc of each set.
    FollowsLOc,
}

impl ResolvedAxis {
    /// Number of values this axis contributes (1 when it follows l_oc).
    pub fn len(&self) -> usize {
        match self {
            ResolvedAxis::Values { values, .. } => values.len(),
            ResolvedAxis::FollowsLOc => 1,
        }
    }

    /// Whether the axis has no value.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values, when the axis has its own.
    pub fn values(&self) -> Option<&[f64]> {
        match self {
            ResolvedAxis::Values { values, .. } => Some(values),
            ResolvedAxis::FollowsLOc => None,
        }
    }
}

/// min, min + step, … up to max: `floor((max − min)/step) + 1` values, from integer indices.
pub fn inclusive_values(min: f64, max: f64, step: f64) -> Vec<f64> {
    // The tolerance lets (−0.05 − −0.15)/0.01 = 9.999999999999998 count as 10 intervals.
    let intervals = ((max - min) / step + eps::GRID_COUNT).floor().max(0.0) as usize;
    (0..=intervals)
        .map(|i| clean_value(min + i as f64 * step))
        .collect()
}

/// Resolves the axes of stage `stage` (0-based), `spec`; `previous` is what the stage before
/// passes on. A grid of more than `max_sets` sets (`search.max_sets`) is refused before any of
/// it is evaluated.
pub fn resolve(
    stage: usize,
    spec: &StageSpec,
    previous: Option<&[Interval; PARAM_COUNT]>,
    max_sets: usize,
) -> Result<[ResolvedAxis; PARAM_COUNT], SearchError> {
    let (name, axes) = (&spec.name, &spec.axes);
    let mut out: [ResolvedAxis; PARAM_COUNT] = std::array::from_fn(|_| ResolvedAxis::FollowsLOc);
    for p in Param::ALL {
        out[p.index()] = match axes[p.index()] {
            Axis::Fixed(v) => ResolvedAxis::Values {
                values: vec![clean_value(v)],
                step: None,
            },
            Axis::Range { min, max, step } => ResolvedAxis::Values {
                values: inclusive_values(min, max, step),
                step: Some(step),
            },
            Axis::Previous { step } => {
                let range = previous.ok_or_else(|| SearchError::NothingKept {
                    stage: stage + 1,
                    name: name.to_string(),
                    param: p.name(),
                    previous: stage,
                    why: String::new(),
                })?[p.index()];
                ResolvedAxis::Values {
                    values: inclusive_values(range.min, range.max, step),
                    step: Some(step),
                }
            }
            Axis::FollowsLOc => ResolvedAxis::FollowsLOc,
        };
    }
    let sets: u128 = out.iter().map(|a| a.len() as u128).product();
    if sets > max_sets as u128 {
        return Err(SearchError::TooManySets {
            stage: stage + 1,
            name: name.to_string(),
            at: spec.grid_at,
            sets,
            limit: max_sets,
        });
    }
    Ok(out)
}

/// Every set of the grid, sorted by the tuple (fx, fy, ex, ey, l_oc, dc, r1).
///
/// The sets are generated in nesting order fx, fy, ex, ey, l_oc, dc, r1 (outermost first) over
/// ascending values, which is the tuple order; when Ex follows l_oc, l_oc takes Ex's place in
/// the nesting, as its value does in the tuple.
pub fn sets(axes: &[ResolvedAxis; PARAM_COUNT]) -> Vec<ParamSet> {
    let follows = axes[Param::Ex.index()] == ResolvedAxis::FollowsLOc;
    let nesting: Vec<Param> = if follows {
        vec![
            Param::Fx,
            Param::Fy,
            Param::LOc,
            Param::Ey,
            Param::Dc,
            Param::R1,
            Param::Span,
        ]
    } else {
        Param::ALL.to_vec()
    };
    let columns: Vec<(Param, &[f64])> = nesting
        .iter()
        .filter_map(|&p| axes[p.index()].values().map(|v| (p, v)))
        .collect();
    let total: usize = columns.iter().map(|(_, v)| v.len()).product();
    let mut out = Vec::with_capacity(total);
    let mut index = vec![0usize; columns.len()];
    for _ in 0..total {
        let mut set = ParamSet([0.0; PARAM_COUNT]);
        for (k, (p, values)) in columns.iter().enumerate() {
            set.set(*p, values[index[k]]);
        }
        if follows {
            set.set(Param::Ex, set.get(Param::LOc));
        }
        out.push(set);
        // Odometer: the last column turns fastest.
        for k in (0..columns.len()).rev() {
            index[k] += 1;
            if index[k] < columns[k].1.len() {
                break;
            }
            index[k] = 0;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_steps_give_the_inclusive_counts() {
        assert_eq!(inclusive_values(-0.15, -0.05, 0.01).len(), 11);
        assert_eq!(inclusive_values(-0.11, -0.08, 0.01).len(), 4);
        assert_eq!(inclusive_values(-0.2, 0.0, 0.05).len(), 5);
        assert_eq!(inclusive_values(34.5, 40.0, 0.5).len(), 12);
        assert_eq!(inclusive_values(-100.0, -45.0, 5.0).len(), 12);
        let dc = inclusive_values(-0.15, -0.05, 0.01);
        assert_eq!(dc[6], -0.09);
        assert_eq!(dc[10], -0.05);
        assert_eq!(inclusive_values(3.0, 3.0, 1.0), vec![3.0]);
        // A range that is not a multiple of the step stops at or below max.
        assert_eq!(inclusive_values(0.0, 1.0, 0.3), vec![0.0, 0.3, 0.6, 0.9]);
    }

    #[test]
    fn sets_are_in_tuple_order_and_ex_follows_l_oc() {
        let v = |values: Vec<f64>| ResolvedAxis::Values { values, step: None };
        let axes = [
            v(vec![-50.0, -45.0]),
            v(vec![0.0, 2.0]),
            ResolvedAxis::FollowsLOc,
            v(vec![-30.0, -20.0]),
            v(vec![34.0, 36.0]),
            v(vec![-0.1]),
            v(vec![13.0]),
            v(vec![90.0]),
        ];
        let sets = sets(&axes);
        assert_eq!(sets.len(), 16);
        assert!(sets.windows(2).all(|w| w[0].cmp_tuple(&w[1]).is_lt()));
        assert!(sets.iter().all(|s| s.get(Param::Ex) == s.get(Param::LOc)));
    }
}
