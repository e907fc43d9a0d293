//! summary.json of a search: per stage the sets, satisfied, kept, grid and ranges passed on;
//! the best set; the refinement and the Pareto front.
//!
//! Takes a `SearchSpec` and its `SearchResult`; gives `SearchSummary`, the file's shape (serde
//! `Serialize`, one struct per JSON object, fields in file order), and `write` serialises it
//! as pretty JSON. Layout: `PerParam` (one value per parameter), one summary per set, stage,
//! refinement and Pareto front, then the whole `SearchSummary` and `write`.

use crate::search::evaluate::Evaluated;
use crate::search::grid::{Interval, ResolvedAxis};
use crate::search::make::Unmade;
use crate::search::pareto::ParetoFront;
use crate::search::refine::Refinement;
use crate::search::spec::{Keep, SearchSpec};
use crate::search::stage::{GridEdge, Outcomes, StageResult};
use crate::search::{Metric, PAPER_SPAN_DEG, PARAM_COUNT, Param, ParamSet, SearchResult};
use serde::Serialize;
use std::io::{self, Write};

/// One value per parameter, in tuple order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PerParam<T> {
    pub fx: T,
    pub fy: T,
    pub ex: T,
    pub ey: T,
    pub l_oc: T,
    pub dc: T,
    pub r1: T,
    /// The Arc BC span, only when it is not the paper's 90°.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub span_deg: Option<T>,
}

/// Whether a per-parameter value is only the paper's span (and so left out of the file).
pub trait PaperSpan {
    /// True when the value says "90°, the paper's span" and nothing else.
    fn is_paper_span(&self) -> bool;
}

impl PaperSpan for f64 {
    fn is_paper_span(&self) -> bool {
        *self == PAPER_SPAN_DEG
    }
}

impl PaperSpan for [f64; 2] {
    fn is_paper_span(&self) -> bool {
        self.iter().all(|v| *v == PAPER_SPAN_DEG)
    }
}

impl PaperSpan for AxisSummary {
    fn is_paper_span(&self) -> bool {
        matches!(self, AxisSummary::Values { min, max, .. } if *min == PAPER_SPAN_DEG && *max == PAPER_SPAN_DEG)
    }
}

impl<T: Clone + PaperSpan> PerParam<T> {
    pub fn from_fn(mut f: impl FnMut(Param) -> T) -> Self {
        let span = f(Param::Span);
        PerParam {
            span_deg: (!span.is_paper_span()).then_some(span),
            fx: f(Param::Fx),
            fy: f(Param::Fy),
            ex: f(Param::Ex),
            ey: f(Param::Ey),
            l_oc: f(Param::LOc),
            dc: f(Param::Dc),
            r1: f(Param::R1),
        }
    }
}

/// The values a parameter took in a stage.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum AxisSummary {
    Values {
        min: f64,
        max: f64,
        step: Option<f64>,
        count: usize,
    },
    Follows {
        follows: &'static str,
    },
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SetSummary {
    pub params: PerParam<f64>,
    pub status: &'static str,
    pub failure_step: Option<usize>,
    pub failure_reason: Option<&'static str>,
    pub e_max_eq21: f64,
    pub e_peak: f64,
    pub e_final: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub e_peak_p95: Option<f64>,
}

impl SetSummary {
    pub fn of(e: &Evaluated) -> Self {
        SetSummary {
            params: params(&e.set),
            status: if e.satisfied() {
                "satisfied"
            } else {
                "unsatisfied"
            },
            failure_step: e.failure.map(|f| f.step),
            failure_reason: e.failure.map(|f| f.reason.name()),
            e_max_eq21: e.errors.e_max_eq21,
            e_peak: e.errors.e_peak,
            e_final: e.errors.e_final,
            e_peak_p95: e.e_peak_p95,
        }
    }
}

fn params(s: &ParamSet) -> PerParam<f64> {
    PerParam::from_fn(|p| s.get(p))
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StageSummary {
    pub stage: usize,
    pub name: String,
    pub steps: usize,
    pub sets: usize,
    pub satisfied: usize,
    /// Every set counted by how it ended.
    pub outcomes: Outcomes,
    pub passed_filters: usize,
    pub kept: usize,
    /// The sets found not makeable, when there are any: how many by check, and the first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub not_made: Option<NotMade>,
    pub rank: &'static str,
    /// `all` or the K of `{best: K}`.
    pub keep: String,
    pub grid: PerParam<AxisSummary>,
    /// Bounding box of the kept sets, `[min, max]` per parameter.
    pub ranges_passed_on: Option<PerParam<[f64; 2]>>,
    pub best: Option<SetSummary>,
    /// The parameters of the best set at an end of their grid: the optimum may lie past it.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub best_on_grid_edge: Vec<GridEdge>,
    pub csv: String,
}

impl StageSummary {
    pub fn of(number: usize, stage: &StageResult, rank: Metric, keep: Keep) -> Self {
        StageSummary {
            stage: number,
            name: stage.name.clone(),
            steps: stage.steps,
            sets: stage.sets.len(),
            satisfied: stage.satisfied,
            outcomes: stage.outcomes(),
            passed_filters: stage.passed,
            kept: stage.kept.len(),
            not_made: NotMade::of(stage),
            rank: rank.name(),
            keep: match keep {
                Keep::All => "all".into(),
                Keep::Best(k) => format!("best {k}"),
            },
            grid: PerParam::from_fn(|p| axis(&stage.axes[p.index()])),
            ranges_passed_on: stage.ranges.as_ref().map(ranges),
            best: stage.best().map(SetSummary::of),
            best_on_grid_edge: stage.best_on_edges(),
            csv: format!("stage-{number}.csv"),
        }
    }
}

/// The sets of a stage that cannot be made.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NotMade {
    /// How many, by the check that failed first (check names, in check order).
    pub by_check: std::collections::BTreeMap<&'static str, usize>,
    /// The best-ranked of them: its parameters, the check and its message.
    pub first: UnmadeSummary,
}

/// One set that cannot be made.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct UnmadeSummary {
    pub params: PerParam<f64>,
    pub check: &'static str,
    pub message: String,
}

impl UnmadeSummary {
    pub fn of(set: &ParamSet, u: &Unmade) -> Self {
        UnmadeSummary {
            params: params(set),
            check: u.check.name(),
            message: u.message.clone(),
        }
    }
}

impl NotMade {
    fn of(stage: &StageResult) -> Option<Self> {
        let mut by_check = std::collections::BTreeMap::new();
        for u in &stage.unmade {
            *by_check.entry(u.check.name()).or_insert(0) += 1;
        }
        let first = stage.first_unmade()?;
        Some(NotMade {
            by_check,
            first: UnmadeSummary::of(&stage.sets[first.set].set, first),
        })
    }
}

fn axis(a: &ResolvedAxis) -> AxisSummary {
    match a {
        ResolvedAxis::Values { values, step } => AxisSummary::Values {
            min: values.first().copied().unwrap_or(f64::NAN),
            max: values.last().copied().unwrap_or(f64::NAN),
            step: *step,
            count: values.len(),
        },
        ResolvedAxis::FollowsLOc => AxisSummary::Follows { follows: "l_oc" },
    }
}

/// `[min, max]` per parameter.
pub fn ranges(r: &[Interval; PARAM_COUNT]) -> PerParam<[f64; 2]> {
    PerParam::from_fn(|p| [r[p.index()].min, r[p.index()].max])
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RefinementSummary {
    pub metric: &'static str,
    pub steps: usize,
    pub free: Vec<&'static str>,
    pub starts: usize,
    pub evaluations: usize,
    pub grid_best: SetSummary,
    pub refined: SetSummary,
    /// |metric| of the grid optimum minus that of the refined set (mm).
    pub improvement_mm: f64,
    pub improvement_percent: f64,
    /// When the refinement's optimum cannot be made: that set and why (`refined` is then the
    /// grid optimum and no refined.yaml is written).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub not_made: Option<UnmadeSummary>,
}

impl RefinementSummary {
    pub fn of(r: &Refinement) -> Self {
        let grid = r.metric.of(&r.grid_best).abs();
        RefinementSummary {
            metric: r.metric.name(),
            steps: r.steps,
            free: r.free.iter().map(|f| f.param.name()).collect(),
            starts: r.starts.len(),
            evaluations: r.evaluations(),
            grid_best: SetSummary::of(&r.grid_best),
            refined: SetSummary::of(&r.best),
            improvement_mm: r.improvement(),
            improvement_percent: if grid > 0.0 {
                100.0 * r.improvement() / grid
            } else {
                0.0
            },
            not_made: r.unmade.as_ref().map(|(e, u)| UnmadeSummary::of(&e.set, u)),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParetoSummary {
    pub stage: usize,
    pub steps: usize,
    pub candidates: usize,
    pub satisfied: usize,
    pub on_front: usize,
    pub csv: &'static str,
}

impl ParetoSummary {
    pub fn of(f: &ParetoFront) -> Self {
        ParetoSummary {
            stage: f.stage + 1,
            steps: f.steps,
            candidates: f.candidates,
            satisfied: f.points.len(),
            on_front: f.front.len(),
            csv: "pareto.csv",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SearchSummary {
    pub name: String,
    pub stages: Vec<StageSummary>,
    pub best: Option<SetSummary>,
    pub refinement: Option<RefinementSummary>,
    pub pareto: Option<ParetoSummary>,
}

impl SearchSummary {
    pub fn of(spec: &SearchSpec, r: &SearchResult) -> Self {
        SearchSummary {
            name: spec.base.name.clone(),
            stages: r
                .stages
                .iter()
                .zip(&spec.stages)
                .enumerate()
                .map(|(i, (s, ss))| StageSummary::of(i + 1, s, ss.rank, ss.keep))
                .collect(),
            best: r.best.as_ref().map(SetSummary::of),
            refinement: r.refinement.as_ref().map(RefinementSummary::of),
            pareto: r.pareto.as_ref().map(ParetoSummary::of),
        }
    }
}

/// Writes the summary as pretty JSON with a final newline.
pub fn write(summary: &SearchSummary, out: &mut impl Write) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, summary)?;
    out.write_all(b"\n")
}

/// A set's error figures as one line of text ("e_peak +0.113497 mm, e_max_eq21 …", then
/// "e_peak_p95 …" when its stage computed it), for the comments of the spec files and the
/// command's summary.
pub fn figures(e: &Evaluated) -> String {
    let mut s = format!(
        "e_peak {:+.6} mm, e_max_eq21 {:+.6} mm",
        e.errors.e_peak, e.errors.e_max_eq21
    );
    if let Some(p) = e.e_peak_p95 {
        s += &format!(", e_peak_p95 {p:.6} mm (as built, design tolerances)");
    }
    s
}
