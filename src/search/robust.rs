//! The robust figure of a search set, `e_peak_p95`: the p95 of |e_peak| over the design
//! tolerances (pins, outline, phase) of the spec's `tolerances:`, by the one-at-a-time model
//! (`tolerance::design_p95`, checked against the Monte Carlo in every budget as
//! `monte_carlo.design_model_p95`).
//!
//! Takes a set, the search's base spec and the stage's solver options; gives the figure, or
//! `None` when the set's profile is unsatisfied or a deviated rig has no cable path. A stage
//! that ranks or filters by it computes it after the other filters, for the sets that passed
//! them only (13 cable-length curves per set), from the set's sharp closed outline — the one its
//! e_peak is checked on.

use super::ParamSet;
use crate::check::Limits;
use crate::model::SolverOptions;
use crate::spec::Spec;

/// `e_peak_p95` of `set` on `base` at `options` (module docs; `analysis::evaluate::e_peak_p95`).
pub fn e_peak_p95(set: &ParamSet, base: &Spec, options: &SolverOptions) -> Option<f64> {
    crate::analysis::evaluate::e_peak_p95(
        &set.design(&base.design),
        options,
        &Limits::from_part(&base.part),
        &base.tolerances,
    )
}
