//! One design evaluated for the search, at the fidelity a stage asks for: the cheapest
//! evaluation that still ranks it truly (docs/method.md#staged-search).
//!
//! Takes a design, the stage's solver options and the validator's limits (the base spec's
//! part); gives its error figures and why it is unsatisfied. `Fidelity::Rank` is the figure a
//! stage ranks by: the paper method's step record, or for the envelope method the rotation check
//! of the closed outline, a set that fails validation being unsatisfied. `Fidelity::Screen` is
//! the envelope outline checked at the step angles only (a bound on the rank figure,
//! `search::screen`). `e_peak_p95` is the robust figure over the design tolerances.

use crate::check::{Limits, rotation};
use crate::model::{Design, FrameProblem, Method, SolverOptions, Tolerances};
use crate::profile::{self, ErrorFigures, FailureReason, outline};
use crate::tolerance::{self, BUDGET_ANGLES_PER_STEP, RigModel};

/// How far a design is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fidelity {
    /// The envelope outline checked at the step angles only (its failure is `Screened`).
    Screen,
    /// The figure a stage ranks by (module docs).
    Rank,
}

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
    /// A set whose closed outline fails validation (convexity, cable contact, pins, curvature)
    /// against the base spec's part: its cable, clearance and pin diameter. An envelope set is
    /// validated when it is evaluated; any set a stage could keep, when it is checked for
    /// being made (`search::make`).
    Invalid,
    /// An envelope set that was not evaluated in full because it cannot be among the sets the
    /// stage keeps (`search::screen`); its figures are those of the rotation check at the step
    /// angles.
    Screened,
    /// A set whose outline is valid but whose part cannot be made (hub, bore, flanges, plates,
    /// bolts, print stack: `search::make`).
    Unbuildable,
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
            SetFailureReason::Unbuildable => "unbuildable",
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

/// A design's figures at one fidelity; the errors cover the steps computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// Error figures over the steps computed.
    pub errors: ErrorFigures,
    /// Where it failed; `None` when satisfied.
    pub failure: Option<SetFailure>,
}

/// The first frame rule the design breaks (`Design::frame_problems`, the pulley spec's rules),
/// if any, in words.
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

/// `design` evaluated at `options` and `fidelity` (module docs).
pub fn evaluate(
    design: &Design,
    options: &SolverOptions,
    limits: &Limits,
    fidelity: Fidelity,
) -> Evaluation {
    if fidelity == Fidelity::Screen {
        return screen(design, options, limits);
    }
    if geometry_problem(design).is_some() {
        return Evaluation {
            errors: ErrorFigures::default(),
            failure: Some(SetFailure {
                step: 0,
                reason: SetFailureReason::Geometry,
            }),
        };
    }
    if options.method == Method::Envelope {
        return envelope(design, options, limits);
    }
    let s = profile::evaluate(design, options);
    Evaluation {
        errors: s.errors,
        failure: s.failure.map(|f| SetFailure {
            step: f.step,
            reason: match f.reason {
                FailureReason::Bounds => SetFailureReason::Bounds,
                FailureReason::Unsolvable => SetFailureReason::Unsolvable,
            },
        }),
    }
}

/// The envelope method's own figures are its design law; a design is ranked by the independent
/// rotation check of its closed outline, and one that fails validation is unsatisfied.
fn envelope(design: &Design, options: &SolverOptions, limits: &Limits) -> Evaluation {
    let p = profile::envelope::solve_outline(design, options);
    let v = crate::check::run(&p, &outline::close(&p), limits);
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
    Evaluation {
        errors: v.rotation.error_figures(),
        failure,
    }
}

/// The envelope outline's shape checked at the step angles only.
fn screen(design: &Design, options: &SolverOptions, limits: &Limits) -> Evaluation {
    let p = profile::envelope::solve_shape(design, options);
    let poly = outline::close(&p).contour.flatten(limits.chord_tolerance);
    let check = rotation::of(&poly, &p, 1);
    Evaluation {
        errors: check.error_figures(),
        failure: Some(SetFailure {
            step: 0,
            reason: SetFailureReason::Screened,
        }),
    }
}

/// The robust figure of a design, `e_peak_p95`: the p95 of |e_peak| over the design tolerances
/// (pins, outline, phase) of `tolerances`, by the one-at-a-time model (`tolerance::design_p95`,
/// checked against the Monte Carlo in every budget as `monte_carlo.design_model_p95`), from
/// the design's sharp closed outline at the chord tolerance of `limits`. `None` when the
/// profile is unsatisfied or a deviated rig has no cable path.
pub fn e_peak_p95(
    design: &Design,
    options: &SolverOptions,
    limits: &Limits,
    tolerances: &Tolerances,
) -> Option<f64> {
    let p = profile::solve(design, options);
    if !p.satisfied() {
        return None;
    }
    let tolerance = limits.chord_tolerance;
    let poly = outline::close(&p).contour.flatten(tolerance);
    let model = RigModel::new(&poly.points, design, options.steps, BUDGET_ANGLES_PER_STEP);
    tolerance::design_p95(&model, tolerances).ok()
}
