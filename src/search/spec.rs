//! The search spec: a complete pulley spec (the base design) plus a `search:` section.
//!
//! Takes the text of a search spec; gives a `SearchSpec` or a `SpecError` that names the key
//! path, line and column of every problem, as the pulley spec does (`spec::parse_yaml` does
//! the strict deserialising). A parameter that a stage's grid does not name keeps the base
//! design's value; pin E's x follows l_oc of each set when the base gives `e: {y: …}` or the
//! grid says `ex: l_oc`.
//!
//! ```yaml
//! search:
//!   stages:
//!     - name: wide
//!       steps: 90
//!       grid:
//!         fx: {range: [-100, -45], step: 5}   # inclusive range and step
//!         fy: 2                               # a fixed value
//!         ex: l_oc                            # Ex = l_oc of each set
//!       filter:
//!         satisfied: true                     # drop unsatisfied sets (the default)
//!         abs_below: {e_max_eq21: 0.1}        # |e_max_eq21| < 0.1 mm (also e_peak, e_peak_p95)
//!         params: {ey: {min: -30}}            # Ey ≥ −30 mm
//!       rank: e_max_eq21                      # by |metric|, ties by the parameter tuple;
//!                                             # e_peak, or e_peak_p95 (the p95 as built over
//!                                             # the base spec's design tolerances, `robust`)
//!       keep: all                             # or {best: 50}
//!     - steps: 90
//!       grid:
//!         fx: {range: previous, step: 1}      # the ranges the stage before passes on
//! ```

use super::raw::{
    RawAxis, RawAxisWord, RawFilter, RawGrid, RawKeep, RawPareto, RawRange, RawRefine, RawSearch,
    RawSearchSpec, RawStage,
};
use super::{Metric, PARAM_COUNT, Param};
use crate::geom::eps;
use crate::spec::{self, Checker, Spec, SpecError};
use serde_saphyr::Spanned;
use std::path::Path;

/// Most values one parameter's grid may have.
pub const MAX_AXIS_VALUES: usize = 100_000;
/// Most sets one stage may evaluate (memory: about 100 bytes a set): the largest
/// `search.max_sets` allowed.
pub const MAX_SETS: usize = 20_000_000;
/// Most sets one stage evaluates unless `search.max_sets` says otherwise (a stage of this size
/// takes minutes at N = 90 on two cores; past it a typo in a step is more likely than intent).
pub const DEFAULT_MAX_SETS: usize = 200_000;

/// A validated search spec.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSpec {
    /// The base design: name, joint, pins, Arc BC, solver switches and part.
    pub base: Spec,
    /// The stages, run in order.
    pub stages: Vec<StageSpec>,
    /// The continuous refinement after the last stage, if any.
    pub refine: Option<RefineSpec>,
    /// The Pareto front of one stage, if any.
    pub pareto: Option<ParetoSpec>,
    /// Most sets one stage may evaluate (`search.max_sets`, default `DEFAULT_MAX_SETS`): a
    /// literal grid past it is refused at load, a `range: previous` grid when its stage is
    /// planned, before it evaluates anything.
    pub max_sets: usize,
}

impl SearchSpec {
    /// Whether Ex follows l_oc in the last stage (so the found design says `e: {y: …}`).
    pub fn ex_follows_l_oc(&self) -> bool {
        self.stages
            .last()
            .is_some_and(|s| s.axes[Param::Ex.index()] == Axis::FollowsLOc)
    }
}

/// Where one parameter's values come from in a stage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axis {
    /// One value.
    Fixed(f64),
    /// min, min + step, … up to max (inclusive).
    Range {
        /// First value.
        min: f64,
        /// Last value (inclusive).
        max: f64,
        /// Step.
        step: f64,
    },
    /// The range the stage before passes on (the bounding box of what it kept), new step.
    Previous {
        /// Step.
        step: f64,
    },
    /// Ex only: Ex = l_oc of each set (docs/method.md#frames-and-symbols: E straight below C).
    FollowsLOc,
}

/// One stage of the search.
#[derive(Clone, Debug, PartialEq)]
pub struct StageSpec {
    /// Name, for outputs and messages.
    pub name: String,
    /// Solver steps N of this stage.
    pub steps: usize,
    /// Per parameter, in `Param::ALL` order.
    pub axes: [Axis; PARAM_COUNT],
    /// Which sets pass on to ranking.
    pub filter: Filter,
    /// Sets are ranked by |rank| and then by the parameter tuple.
    pub rank: Metric,
    /// How many ranked sets it keeps.
    pub keep: Keep,
    /// Where its grid is in the file, for a stage refused by its size.
    pub grid_at: Option<crate::spec::SpecLocation>,
}

impl StageSpec {
    /// Whether the stage ranks or filters by `metric`.
    pub fn uses(&self, metric: Metric) -> bool {
        self.rank == metric || self.filter.abs_below.iter().any(|(m, _)| *m == metric)
    }
}

/// Which evaluated sets pass on to ranking.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Filter {
    /// Drop unsatisfied sets.
    pub satisfied_only: bool,
    /// |metric| < bound, each.
    pub abs_below: Vec<(Metric, f64)>,
    /// Parameter bounds, each.
    pub params: Vec<ParamBound>,
}

impl Filter {
    /// The same filter without its bounds on `metric`.
    pub fn without(&self, metric: Metric) -> Filter {
        Filter {
            abs_below: self
                .abs_below
                .iter()
                .copied()
                .filter(|(m, _)| *m != metric)
                .collect(),
            ..self.clone()
        }
    }
}

/// min ≤ parameter ≤ max (either may be open).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamBound {
    /// The parameter.
    pub param: Param,
    /// Lower bound, if any.
    pub min: Option<f64>,
    /// Upper bound, if any.
    pub max: Option<f64>,
}

impl ParamBound {
    /// Whether `v` lies within the bounds.
    pub fn holds(&self, v: f64) -> bool {
        self.min.is_none_or(|m| v >= m) && self.max.is_none_or(|m| v <= m)
    }
}

/// What a stage keeps of the ranked sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keep {
    /// Every ranked set.
    All,
    /// The first n ranked sets.
    Best(usize),
}

/// Continuous refinement from the best sets of the last stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RefineSpec {
    /// How many of the best grid sets to start from.
    pub starts: usize,
    /// Objective evaluations allowed per start.
    pub max_evaluations: usize,
}

impl Default for RefineSpec {
    fn default() -> Self {
        RefineSpec {
            starts: 4,
            max_evaluations: 600,
        }
    }
}

/// The Pareto front of |e_peak| against size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParetoSpec {
    /// Stage (0-based) whose satisfied sets within its parameter bounds are the candidates.
    pub stage: usize,
    /// N at which the candidates are solved again.
    pub steps: usize,
}

/// Reads and validates the search spec at `path`.
pub fn load(path: &Path) -> Result<SearchSpec, SpecError> {
    let text = spec::read_text(path)?;
    spec::kind::expect(&text, spec::kind::FileKind::Search, path)?;
    parse(&text, path)
}

/// Validates search spec text; `file` only names it in errors.
pub fn parse(text: &str, file: &Path) -> Result<SearchSpec, SpecError> {
    let raw: RawSearchSpec = spec::parse_yaml(text, file)?;
    let (base_raw, search) = raw.split();
    // An invalid base still lets the search section be checked, so that all problems show.
    let (base, mut problems) = match spec::from_raw(&base_raw, file) {
        Ok(base) => (base, Vec::new()),
        Err(SpecError::Invalid { problems, .. }) => (stand_in_base(), problems),
        Err(other) => return Err(other),
    };
    let mut c = Checker::default();
    let spec = build(&search, &base, &mut c);
    problems.extend(c.problems);
    if problems.is_empty() {
        Ok(spec)
    } else {
        Err(SpecError::Invalid {
            file: file.to_path_buf(),
            problems,
        })
    }
}

/// Stands in for an invalid base spec while the search section is checked.
fn stand_in_base() -> Spec {
    Spec {
        name: String::new(),
        design: crate::model::Design::paper_optimum(),
        e_x_given: false,
        solver: Default::default(),
        upper_pulley_radius: 15.0,
        part: Default::default(),
        tolerances: Default::default(),
        partner: None,
    }
}

fn build(raw: &RawSearch, base: &Spec, c: &mut Checker) -> SearchSpec {
    if raw.stages.is_empty() {
        c.report_at("search.stages", None, "[]", "at least one stage");
    }
    let max_sets = match &raw.max_sets {
        Some(v) => c.integer_in(
            "search.max_sets",
            v,
            1..=MAX_SETS as i64,
            "a number of sets",
        ),
        None => DEFAULT_MAX_SETS,
    };
    let stages: Vec<StageSpec> = raw
        .stages
        .iter()
        .enumerate()
        .map(|(i, s)| stage(i, s, base, max_sets, c))
        .collect();
    let last_steps = stages.last().map_or(base.solver.steps, |s| s.steps);
    SearchSpec {
        refine: raw.refine.as_ref().map(|r| refine(r, c)),
        pareto: raw
            .pareto
            .as_ref()
            .map(|p| pareto(p, stages.len(), last_steps, c)),
        base: base.clone(),
        stages,
        max_sets,
    }
}

fn stage(i: usize, raw: &RawStage, base: &Spec, max_sets: usize, c: &mut Checker) -> StageSpec {
    let at = format!("search.stages[{i}]");
    let name = match &raw.name {
        Some(n) => {
            let ok = !n.value.trim().is_empty() && n.value.len() <= 100;
            if !ok {
                c.report_at(
                    &format!("{at}.name"),
                    Some(&n.referenced),
                    format!("{:?}", n.value),
                    "a name of 1 to 100 characters",
                );
            }
            n.value.clone()
        }
        None => format!("stage-{}", i + 1),
    };
    let steps = c.steps(&format!("{at}.steps"), &raw.steps);
    let axes = Param::ALL.map(|p| axis(i, p, raw.grid.get(p), base, c));
    let filter = raw.filter.as_ref().map_or_else(
        || Filter {
            satisfied_only: true,
            ..Filter::default()
        },
        |f| filter(&at, f, c),
    );
    let keep = match raw.keep.value {
        RawKeep::All => Keep::All,
        RawKeep::Best(k) => {
            if !(1..=MAX_SETS as i64).contains(&k) {
                c.report_at(
                    &format!("{at}.keep.best"),
                    Some(&raw.keep.referenced),
                    k,
                    "a positive number of sets",
                );
            }
            Keep::Best(k.clamp(1, MAX_SETS as i64) as usize)
        }
    };
    check_literal_size(&at, &axes, &raw.grid, max_sets, c);
    StageSpec {
        name,
        steps,
        axes,
        filter,
        rank: raw.rank.value,
        keep,
        grid_at: grid_location(&raw.grid).and_then(crate::spec::SpecLocation::of),
    }
}

/// One parameter's axis: the grid's entry, or the base design's value.
fn axis(
    stage: usize,
    p: Param,
    raw: Option<&Spanned<RawAxis>>,
    base: &Spec,
    c: &mut Checker,
) -> Axis {
    let path = format!("search.stages[{stage}].grid.{}", p.name());
    let Some(raw) = raw else {
        return match p {
            Param::Ex if !base.e_x_given => Axis::FollowsLOc,
            _ => Axis::Fixed(super::ParamSet::of_design(&base.design).get(p)),
        };
    };
    let loc = Some(&raw.referenced);
    let axis = match &raw.value {
        RawAxis::Fixed(v) => {
            c.finite(&path, loc, *v);
            Axis::Fixed(*v)
        }
        RawAxis::Word(RawAxisWord::LOc) => {
            if p != Param::Ex {
                c.report_at(
                    &path,
                    loc,
                    "l_oc",
                    "a number or {range: …, step: …} (only ex may follow l_oc)",
                );
            }
            Axis::FollowsLOc
        }
        RawAxis::Grid(g) => {
            if !(g.step.is_finite() && g.step > 0.0) {
                c.report_at(&format!("{path}.step"), loc, g.step, "a positive step");
            }
            match g.range {
                RawRange::Previous(_) => {
                    if stage == 0 {
                        c.report_at(
                            &format!("{path}.range"),
                            loc,
                            "previous",
                            "[min, max] (the first stage has no stage before it)",
                        );
                    }
                    Axis::Previous { step: g.step }
                }
                RawRange::Bounds([min, max]) => range_axis(&path, loc, min, max, g.step, c),
            }
        }
    };
    check_sign(&path, loc, p, &axis, c);
    if p == Param::Span
        && base.solver.method == crate::model::Method::Paper
        && axis != Axis::Fixed(super::PAPER_SPAN_DEG)
    {
        c.report_at(
            &path,
            loc,
            raw_text(&raw.value),
            "90 with method: paper (the paper's method puts B on +y; another span is the \
             envelope method's)",
        );
    }
    if p == Param::Span {
        check_span_room(&path, loc, &axis, base, c);
    }
    axis
}

/// Every span of the axis leaves A before D: span + pulley turn + margin < 270°.
fn check_span_room(
    path: &str,
    loc: Option<&serde_saphyr::Location>,
    axis: &Axis,
    base: &Spec,
    c: &mut Checker,
) {
    let hi = match *axis {
        Axis::Fixed(v) => v,
        Axis::Range { max, .. } => max,
        Axis::Previous { .. } | Axis::FollowsLOc => return,
    };
    let rest = (base.design.turn() + base.solver.margin).to_degrees();
    if base.solver.method == crate::model::Method::Envelope && hi + rest >= 270.0 {
        c.report_at(
            path,
            loc,
            hi,
            &format!(
                "spans below {:.3}° (span + pulley turn {:.3}° + margin must stay below 270°, A before D)",
                270.0 - rest,
                base.design.turn().to_degrees()
            ),
        );
    }
}

/// A grid entry as the user wrote it, for messages.
fn raw_text(raw: &RawAxis) -> String {
    match raw {
        RawAxis::Fixed(v) => v.to_string(),
        RawAxis::Word(_) => "l_oc".to_string(),
        RawAxis::Grid(g) => match g.range {
            RawRange::Previous(_) => format!("{{range: previous, step: {}}}", g.step),
            RawRange::Bounds([a, b]) => format!("{{range: [{a}, {b}], step: {}}}", g.step),
        },
    }
}

fn range_axis(
    path: &str,
    loc: Option<&serde_saphyr::Location>,
    min: f64,
    max: f64,
    step: f64,
    c: &mut Checker,
) -> Axis {
    let range = format!("[{min}, {max}]");
    if !(min.is_finite() && max.is_finite()) || min > max {
        c.report_at(
            &format!("{path}.range"),
            loc,
            &range,
            "[min, max] with finite min ≤ max",
        );
    } else if step.is_finite() && step > 0.0 {
        let count = (max - min) / step;
        if count >= MAX_AXIS_VALUES as f64 {
            c.report_at(
                &format!("{path}.step"),
                loc,
                step,
                &format!("a step that gives at most {MAX_AXIS_VALUES} values over {range}"),
            );
        }
    }
    Axis::Range { min, max, step }
}

/// Sign rules of the method that hold for whole ranges (the rest is checked per set).
fn check_sign(
    path: &str,
    loc: Option<&serde_saphyr::Location>,
    p: Param,
    axis: &Axis,
    c: &mut Checker,
) {
    let (lo, hi) = match *axis {
        Axis::Fixed(v) => (v, v),
        Axis::Range { min, max, .. } => (min, max),
        Axis::Previous { .. } | Axis::FollowsLOc => return,
    };
    let (ok, expected) = match p {
        Param::Fx => (
            hi < 0.0,
            "Fx < 0 for every set (pin F is on the incoming side, left of O)",
        ),
        Param::Ey => (
            hi < 0.0,
            "Ey < 0 for every set (pin E is on the outgoing side, below O)",
        ),
        Param::LOc => (lo > 0.0, "l_oc > 0 for every set"),
        Param::R1 => (lo > 0.0, "r1 > 0 for every set"),
        Param::Span => (
            (10.0..=150.0).contains(&lo) && (10.0..=150.0).contains(&hi),
            "an Arc BC span in [10, 150] degrees for every set",
        ),
        Param::Fy | Param::Ex | Param::Dc => (true, ""),
    };
    if !ok && lo.is_finite() && hi.is_finite() {
        c.report_at(path, loc, format!("{lo}..{hi}"), expected);
    }
}

/// Where a stage's grid is: its first parameter's entry.
fn grid_location(grid: &RawGrid) -> Option<&serde_saphyr::Location> {
    Param::ALL
        .iter()
        .find_map(|&p| grid.get(p))
        .map(|s| &s.referenced)
}

/// Refuses a stage whose literal grid alone has more than `max_sets` sets (a `range: previous`
/// axis counts one value here; `grid::resolve` counts it when the stage is planned).
fn check_literal_size(
    at: &str,
    axes: &[Axis; PARAM_COUNT],
    grid: &RawGrid,
    max_sets: usize,
    c: &mut Checker,
) {
    let mut sets: f64 = 1.0;
    for a in axes {
        if let Axis::Range { min, max, step } = *a {
            if min <= max && step > 0.0 {
                sets *= ((max - min) / step + eps::GRID_COUNT).floor() + 1.0;
            }
        }
    }
    if sets > max_sets as f64 {
        c.report_at(
            &format!("{at}.grid"),
            grid_location(grid),
            format!("{sets:.0} sets"),
            &format!(
                "at most {max_sets} sets per stage (search.max_sets): coarser steps or narrower \
                 ranges, or a larger search.max_sets (up to {MAX_SETS})"
            ),
        );
    }
}

fn filter(at: &str, raw: &RawFilter, c: &mut Checker) -> Filter {
    let mut f = Filter {
        satisfied_only: raw.satisfied.as_ref().is_none_or(|s| s.value),
        ..Filter::default()
    };
    if let Some(below) = &raw.abs_below {
        for (metric, v) in [
            (Metric::EMaxEq21, &below.e_max_eq21),
            (Metric::EPeak, &below.e_peak),
            (Metric::EPeakP95, &below.e_peak_p95),
        ] {
            if let Some(v) = v {
                let path = format!("{at}.filter.abs_below.{}", metric.name());
                if !(v.value.is_finite() && v.value > 0.0) {
                    c.report_at(
                        &path,
                        Some(&v.referenced),
                        v.value,
                        "a positive bound in mm",
                    );
                }
                f.abs_below.push((metric, v.value));
            }
        }
    }
    if let Some(params) = &raw.params {
        for p in Param::ALL {
            let Some(b) = params.get(p) else { continue };
            let path = format!("{at}.filter.params.{}", p.name());
            let (min, max) = (b.value.min, b.value.max);
            let finite = min.is_none_or(f64::is_finite) && max.is_none_or(f64::is_finite);
            let ordered = match (min, max) {
                (Some(lo), Some(hi)) => lo <= hi,
                _ => true,
            };
            if !finite || !ordered || (min.is_none() && max.is_none()) {
                c.report_at(
                    &path,
                    Some(&b.referenced),
                    bounds_text(min, max),
                    "{min: a, max: b} with finite a ≤ b (either may be left out, not both)",
                );
            }
            f.params.push(ParamBound { param: p, min, max });
        }
    }
    f
}

/// `{min: a, max: b}` as written (absent keys left out).
fn bounds_text(min: Option<f64>, max: Option<f64>) -> String {
    let parts: Vec<String> = [("min", min), ("max", max)]
        .iter()
        .filter_map(|(k, v)| v.map(|v| format!("{k}: {v}")))
        .collect();
    format!("{{{}}}", parts.join(", "))
}

fn refine(raw: &RawRefine, c: &mut Checker) -> RefineSpec {
    let d = RefineSpec::default();
    let count =
        |c: &mut Checker, path: &str, v: &Option<Spanned<i64>>, default: usize, max: i64| {
            v.as_ref()
                .map_or(default, |v| c.integer_in(path, v, 1..=max, "an integer"))
        };
    RefineSpec {
        starts: count(c, "search.refine.starts", &raw.starts, d.starts, 1000),
        max_evaluations: count(
            c,
            "search.refine.max_evaluations",
            &raw.max_evaluations,
            d.max_evaluations,
            1_000_000,
        ),
    }
}

fn pareto(raw: &RawPareto, stages: usize, last_steps: usize, c: &mut Checker) -> ParetoSpec {
    let s = raw.stage.value;
    if !(1..=stages as i64).contains(&s) {
        c.report_at(
            "search.pareto.stage",
            Some(&raw.stage.referenced),
            s,
            &format!("a stage number in 1..={stages}"),
        );
    }
    ParetoSpec {
        stage: (s.clamp(1, stages.max(1) as i64) - 1) as usize,
        steps: raw
            .steps
            .as_ref()
            .map_or(last_steps, |v| c.steps("search.pareto.steps", v)),
    }
}
