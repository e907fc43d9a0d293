//! The staged parameter search of section 3.1 of the paper (docs/method.md#staged-search),
//! and what goes past its grid.
//!
//! Takes a validated `SearchSpec` (a base pulley spec plus a list of stages, `spec`); gives a
//! `SearchResult`: every evaluated set of every stage sorted by its parameter tuple, what each
//! stage keeps and the ranges it passes on, the best set, a continuous refinement from the best
//! grid points (`refine`) and a Pareto front of error against size (`pareto`). The writers of
//! the CSV tables, summary and plots are in `report::search`, `export::csv` and `render::search` (`jobs::optimize` lists them); the library never prints and
//! never touches files.
//!
//! Every set is evaluated on its own (rayon over sets) and results are put back in grid order,
//! so the outputs are the same bytes whatever the number of threads.

pub mod evaluate;
pub(crate) mod grid;
pub mod make;
pub(crate) mod nelder_mead;
pub mod pareto;
mod raw;
pub mod refine;
pub mod robust;
pub mod screen;
pub mod spec;
pub mod stage;

pub use evaluate::{Evaluated, SetFailure, SetFailureReason};
pub use grid::{Interval, ResolvedAxis};
pub use pareto::{ParetoFront, ParetoPoint};
pub use refine::Refinement;
pub use spec::{Axis, Filter, Keep, ParamBound, ParetoSpec, RefineSpec, SearchSpec, StageSpec};
pub use stage::StageResult;

use crate::geom::Point2;
use crate::model::Design;
use std::cmp::Ordering;

/// A searched parameter, in the order of the CSV columns and of the sorting tuple.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Param {
    /// x of pin F.
    Fx,
    /// y of pin F.
    Fy,
    /// x of pin E.
    Ex,
    /// y of pin E.
    Ey,
    /// l_OC, the radius at C.
    LOc,
    /// dc, the radius law slope (mm per degree).
    Dc,
    /// r1, the joint pulley radius.
    R1,
    /// The Arc BC span (degrees; envelope method only, 90 in the paper).
    Span,
}

/// Number of searched parameters.
pub const PARAM_COUNT: usize = 8;

/// The Arc BC span of the paper (degrees): outputs leave out a span column that only holds it.
pub const PAPER_SPAN_DEG: f64 = 90.0;

impl Param {
    /// All parameters in tuple order.
    pub const ALL: [Param; PARAM_COUNT] = [
        Param::Fx,
        Param::Fy,
        Param::Ex,
        Param::Ey,
        Param::LOc,
        Param::Dc,
        Param::R1,
        Param::Span,
    ];

    /// The name used in search specs and CSV headers.
    pub fn name(self) -> &'static str {
        match self {
            Param::Fx => "fx",
            Param::Fy => "fy",
            Param::Ex => "ex",
            Param::Ey => "ey",
            Param::LOc => "l_oc",
            Param::Dc => "dc",
            Param::R1 => "r1",
            Param::Span => "span_deg",
        }
    }

    /// Position in the tuple.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// One set of the eight parameters (mm; dc in mm per degree, the span in degrees), in
/// `Param::ALL` order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSet(pub [f64; PARAM_COUNT]);

/// "fx -45, fy 2, …, span_deg 90": each parameter with up to six decimals.
impl std::fmt::Display for ParamSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (k, p) in Param::ALL.iter().enumerate() {
            let sep = if k == 0 { "" } else { ", " };
            write!(
                f,
                "{sep}{} {}",
                p.name(),
                crate::geom::format::short(self.get(*p), 6)
            )?;
        }
        Ok(())
    }
}

impl ParamSet {
    /// The value of `p`.
    pub fn get(&self, p: Param) -> f64 {
        self.0[p.index()]
    }

    /// Sets `p` to `v`.
    pub fn set(&mut self, p: Param, v: f64) {
        self.0[p.index()] = v;
    }

    /// The parameters of a design.
    pub fn of_design(d: &Design) -> Self {
        let span = if d.span == std::f64::consts::FRAC_PI_2 {
            PAPER_SPAN_DEG
        } else {
            d.span.to_degrees()
        };
        ParamSet([d.f.x, d.f.y, d.e.x, d.e.y, d.l_oc, d.dc, d.r1, span])
    }

    /// The design of these parameters on `base`'s joint range and guides (each guide keeps its
    /// diameter, wrap and travel; its centre is the set's pin).
    pub fn design(&self, base: &Design) -> Design {
        Design {
            range: base.range,
            r1: self.get(Param::R1),
            ratio: base.ratio,
            home: base.home,
            span: match self.get(Param::Span) {
                PAPER_SPAN_DEG => std::f64::consts::FRAC_PI_2,
                deg => deg.to_radians(),
            },
            f: Point2::new(self.get(Param::Fx), self.get(Param::Fy)),
            e: Point2::new(self.get(Param::Ex), self.get(Param::Ey)),
            l_oc: self.get(Param::LOc),
            dc: self.get(Param::Dc),
            guides: base.guides,
        }
    }

    /// Lexicographic order of the tuple (fx, fy, ex, ey, l_oc, dc, r1, span): the tie-breaker.
    pub fn cmp_tuple(&self, other: &ParamSet) -> Ordering {
        self.0
            .iter()
            .zip(other.0.iter())
            .map(|(a, b)| a.total_cmp(b))
            .find(|o| o.is_ne())
            .unwrap_or(Ordering::Equal)
    }
}

/// The error figure a stage ranks and filters by (docs/method.md#error-figures).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Metric {
    /// Largest |e_n| or final |e_t| (what the paper's stages 1 and 2 use).
    #[serde(rename = "e_max_eq21")]
    EMaxEq21,
    /// Largest |e_n| or running |e_t| (stage 3, and the physically meaningful one).
    #[serde(rename = "e_peak")]
    EPeak,
    /// p95 of |e_peak| over the design tolerances (pins, outline, phase) of the base spec's
    /// `tolerances:` (`robust`): the error the built part will show, for robust designs.
    #[serde(rename = "e_peak_p95")]
    EPeakP95,
}

impl Metric {
    /// The name used in search specs and outputs.
    pub fn name(self) -> &'static str {
        match self {
            Metric::EMaxEq21 => "e_max_eq21",
            Metric::EPeak => "e_peak",
            Metric::EPeakP95 => "e_peak_p95",
        }
    }

    /// The set's figure (signed for the error figures; NaN for `e_peak_p95` when the stage did
    /// not compute it, which no filter passes).
    pub fn of(self, e: &Evaluated) -> f64 {
        match self {
            Metric::EMaxEq21 => e.errors.e_max_eq21,
            Metric::EPeak => e.errors.e_peak,
            Metric::EPeakP95 => e.e_peak_p95.unwrap_or(f64::NAN),
        }
    }
}

/// Rounds a grid value to 1e−9 so that `lo + i·step` prints as written (−0 becomes 0).
pub fn clean_value(v: f64) -> f64 {
    crate::geom::format::norm_zero((v * 1e9).round() / 1e9)
}

/// Why a search could not run to its end.
#[derive(Debug, thiserror::Error)]
pub enum SearchError {
    /// A stage takes its range from a stage that kept nothing.
    #[error(
        "stage {stage} ({name}) takes its {param} range from stage {previous}, which kept no set{why}"
    )]
    NothingKept {
        /// The stage (1-based).
        stage: usize,
        /// Its name.
        name: String,
        /// The parameter whose range is missing.
        param: &'static str,
        /// The stage it takes the range from (1-based).
        previous: usize,
        /// Why it kept none, when its sets could not be made ("": they did not pass its
        /// filters): ": the N sets that passed its filters cannot be made; the best-ranked: …".
        why: String,
    },
    /// A stage has more sets than `search.max_sets`.
    #[error(
        "{}search.stages[{}].grid: stage {stage} ({name}) has {sets} parameter sets, more than \
         search.max_sets = {limit}; refused before evaluating any: coarser steps, narrower \
         ranges or a larger search.max_sets",
        at.map_or(String::new(), |l| format!("line {} column {}: ", l.line, l.column)),
        stage - 1
    )]
    TooManySets {
        /// The stage (1-based).
        stage: usize,
        /// Its name.
        name: String,
        /// Where its grid is in the file.
        at: Option<crate::spec::SpecLocation>,
        /// How many sets its grid has.
        sets: u128,
        /// The limit.
        limit: usize,
    },
    /// `pareto.stage` names a stage that does not exist.
    #[error("pareto.stage = {stage}: there are only {stages} stages")]
    NoSuchStage {
        /// The stage asked for.
        stage: usize,
        /// How many there are.
        stages: usize,
    },
}

/// Receives progress of the long loops (the command draws a bar; the library never prints).
pub trait Progress: Sync {
    /// A task of `total` units starts.
    fn start(&self, _task: &str, _total: usize) {}
    /// `done` more units are finished.
    fn advance(&self, _done: usize) {}
    /// The current task is over.
    fn finish(&self) {}
}

/// No progress reporting.
impl Progress for () {}

/// Everything a search gives.
#[derive(Clone, Debug)]
pub struct SearchResult {
    /// Every stage, in order.
    pub stages: Vec<StageResult>,
    /// The first kept set of the last stage, with its stage index (0-based) and outcome.
    pub best: Option<Evaluated>,
    /// The continuous refinement, when asked for.
    pub refinement: Option<Refinement>,
    /// The Pareto front, when asked for.
    pub pareto: Option<ParetoFront>,
}

/// Runs the stages, then the refinement and the Pareto front when the spec asks for them.
pub fn run(spec: &SearchSpec, progress: &dyn Progress) -> Result<SearchResult, SearchError> {
    let stages = stage::run_all(spec, progress)?;
    let best = stages.last().and_then(StageResult::best).copied();
    let refinement = match (&spec.refine, stages.last(), spec.stages.last()) {
        (Some(r), Some(last), Some(last_spec)) => {
            refine::refine(spec, last_spec, last, r, progress)
        }
        _ => None,
    };
    let pareto = match &spec.pareto {
        Some(p) => Some(pareto::front(spec, &stages, p, progress)?),
        None => None,
    };
    Ok(SearchResult {
        stages,
        best,
        refinement,
        pareto,
    })
}

/// The pulley spec of a found design: the base spec with its parameters, N and a new name.
pub fn spec_of(spec: &SearchSpec, set: &ParamSet, steps: usize, suffix: &str) -> crate::spec::Spec {
    let mut s = spec.base.clone();
    let keep = 100usize.saturating_sub(suffix.len());
    let stem: String = s.name.chars().take(keep).collect();
    s.name = format!("{stem}{suffix}");
    s.design = set.design(&spec.base.design);
    s.e_x_given = !spec.ex_follows_l_oc();
    s.solver.steps = steps;
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clean_value_prints_as_written() {
        assert_eq!(clean_value(-0.15 + 6.0 * 0.01).to_string(), "-0.09");
        assert_eq!(clean_value(34.0 + 0.5).to_string(), "34.5");
        assert_eq!(clean_value(-1e-12).to_string(), "0");
    }

    #[test]
    fn param_set_round_trips_a_design() {
        let d = Design::paper_optimum();
        assert_eq!(ParamSet::of_design(&d).design(&d), d);
    }

    #[test]
    fn tuple_order_is_lexicographic() {
        let a = ParamSet([-45.0, 2.0, 36.0, -20.0, 36.0, -0.09, 13.0, 90.0]);
        let mut b = a;
        b.set(Param::R1, 14.0);
        assert_eq!(a.cmp_tuple(&b), Ordering::Less);
        b.set(Param::Fx, -50.0);
        assert_eq!(a.cmp_tuple(&b), Ordering::Greater);
        assert_eq!(a.cmp_tuple(&a), Ordering::Equal);
    }
}
