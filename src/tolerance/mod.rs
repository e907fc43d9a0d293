//! The error a built part will show: the tolerance budget, the backlash loop and the rate trim
//! (PHYSICS.md "Tolerance model" of the project brief, restated in docs/method.md).
//!
//! Takes a `Model` (the exact cable-length model of one design, able to move its pins, offset
//! its outline and change r1 and the cable) and the spec's `Tolerances`; gives a `Budget`:
//! - the one-at-a-time table: each source's first-order term max_θ |Δ(+t) − Δ(−t)| / 2 and its
//!   kind (*design*: pins, outline, phase — a pulley shape can make the error immune to them;
//!   *rig*: joint pulley radius, cable diameter — the same for every design);
//! - the Monte Carlo of every source at once (uniform in ±t, independent, seeded per sample so
//!   that the result does not depend on the thread count): p50, p95 and max of |e_peak| for the
//!   design sources and for all (backlash apart), and the p5–p95 band of Δ(θ) for the drawing;
//! - the backlash loop (the return branch's pulley lags by b) and its width;
//! - the rate trim: the slope that best removes a linear error, for the nominal part and for
//!   each sampled part (what a calibrated feed-forward or a slotted pin can take out).
//!
//! Layout: `model` (the exact cable-length model of a built design), `offset` (the exact
//! parallel outline), `stats` (percentiles, the rate trim), `linear` (the design sources' spread
//! from the one-at-a-time curves alone: what a robust search ranks by, `design_p95`); this file
//! (sources, sampler, budget).

pub mod linear;
pub mod model;
pub mod stats;

pub use model::RigModel;

use crate::geom::Vec2;
pub use crate::model::Tolerances;
use linear::{LinearModel, SourceCurves};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

/// How the built rig departs from the spec.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deviation {
    /// Pin F's real position minus the spec's (mm).
    pub pin_f: Vec2,
    /// Pin E's (mm).
    pub pin_e: Vec2,
    /// Uniform outline offset, + outward (mm).
    pub outline: f64,
    /// Pulley angle minus joint angle at the start (radians).
    pub phase: f64,
    /// r1 change (mm).
    pub pulley_radius: f64,
    /// Cable diameter change (mm): the centreline moves out by half of it on the pulley, on the
    /// joint pulley and on round guides.
    pub cable_diameter: f64,
}

/// The exact cable-length model of one design.
pub trait Model: Sync {
    /// The pulley angles at which the error is evaluated (radians, from 0 to kΘ).
    fn angles(&self) -> &[f64];
    /// The joint pulley's radius r1 (mm).
    fn pulley_radius(&self) -> f64;
    /// The belt ratio k: the joint turns θ/k while the pulley turns θ, so the joint pulley pays
    /// out (r1 + δr1 + δc/2)/k per radian of the pulley.
    fn belt_ratio(&self) -> f64;
    /// The cable length (up to a constant) with the pulley at each of `pulley_angles`, for the
    /// rig deviated by `d` (r1 is not part of it). `None` when the deviated rig has no cable
    /// path at some angle (a pin inside the pulley).
    fn lengths(&self, d: &Deviation, pulley_angles: &[f64]) -> Option<Vec<f64>>;
}

/// Whether a source is set by the pulley design or by the rig.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SourceKind {
    /// Pins, outline, phase: a design can be made immune to them.
    Design,
    /// Joint pulley radius, cable diameter: the same for every design.
    Rig,
}

/// One source of the one-at-a-time table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Term {
    /// `pin_f_x`, `pin_f_y`, `pin_e_x`, `pin_e_y`, `outline`, `phase`, `pulley_radius`,
    /// `cable_diameter`.
    pub source: &'static str,
    /// ± tolerance (mm; degrees for the phase).
    pub tolerance: f64,
    /// max over θ of |Δ(+t) − Δ(−t)| / 2 (mm).
    pub term_mm: f64,
    /// Share of the RSS: term² / Σ term².
    pub share: f64,
    /// Design or rig.
    pub kind: SourceKind,
}

/// p50, p95 and max of |e_peak| over the Monte Carlo samples (mm).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Spread {
    /// Median (mm).
    pub p50: f64,
    /// 95th percentile (mm).
    pub p95: f64,
    /// Its 95 % confidence interval from the sample's order statistics (mm;
    /// `stats::quantile_interval`): how far another seed's p95 may fall.
    #[serde(rename = "p95_ci95")]
    pub p95_interval: [f64; 2],
    /// Largest (mm).
    pub max: f64,
}

/// The Monte Carlo of every source at once.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MonteCarlo {
    /// Samples drawn.
    pub samples: usize,
    /// Samples whose rig had a cable path at every angle (the figures are over these).
    pub feasible: usize,
    /// Pins, outline and phase only.
    pub design: Spread,
    /// The design sources' p95 as the one-at-a-time model predicts it over the same samples
    /// (`linear`; what `rank: e_peak_p95` ranks by), to compare with `design.p95`.
    pub design_model_p95: f64,
    /// Every source but backlash.
    pub all: Spread,
}

/// The p5 and p95 of Δ at one joint angle over the all-source samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BandPoint {
    #[serde(
        rename = "angle_deg",
        serialize_with = "crate::geom::format::as_degrees"
    )]
    /// Joint angle (radians; degrees in JSON).
    pub angle: f64,
    /// 5th percentile of Δ (mm).
    pub p5: f64,
    /// 95th percentile of Δ (mm).
    pub p95: f64,
}

/// The backlash hysteresis loop.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Backlash {
    #[serde(serialize_with = "crate::geom::format::as_degrees")]
    /// Backlash b (radians; degrees in JSON): the pulley's lag, the belt's slack over the hub's
    /// pitch radius.
    pub backlash_deg: f64,
    /// The belt's slack at the hub's pitch line it comes from (mm).
    pub belt_slack_mm: f64,
    /// Largest gap between the return branch and the forward branch (mm).
    pub loop_mm: f64,
    /// Smallest gap over the angles where the return branch still lags by the whole backlash.
    pub loop_min_mm: f64,
    /// Δ on the forward branch and on the return branch (pulley angle min(θ + b, Θ)) (mm).
    #[serde(skip)]
    pub forward: Vec<f64>,
    #[serde(skip)]
    /// Δ on the return branch (mm).
    pub back: Vec<f64>,
}

/// What a rate trim (linear feed-forward, slotted pin) leaves.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Trim {
    /// The nominal part's best slope (mm of cable per degree of joint).
    pub mm_per_deg: f64,
    /// The same as upper-joint degrees per lower-joint degree (÷ the upper pulley radius).
    pub upper_deg_per_deg: f64,
    /// The nominal part's |e_peak| after it (mm).
    pub nominal_after_mm: f64,
    /// p95 over the all-source samples of |e_peak| after each part's own best trim (mm).
    pub p95_after_mm: f64,
    /// Its 95 % confidence interval (mm).
    #[serde(rename = "p95_after_ci95_mm")]
    pub p95_after_interval: [f64; 2],
    /// p95 of |each sampled part's slope − the nominal slope| (mm per degree): how far a
    /// calibration must reach.
    pub p95_slope_spread_mm_per_deg: f64,
}

/// The whole budget of one design.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Budget {
    /// The nominal part's |e_peak| (mm) in this model.
    pub nominal_mm: f64,
    /// One row per source.
    pub first_order: Vec<Term>,
    /// √Σ term² over all sources (mm).
    pub rss_mm: f64,
    /// Σ term (mm).
    pub worst_case_mm: f64,
    /// Every source at once.
    pub monte_carlo: MonteCarlo,
    /// The backlash loop.
    pub backlash: Backlash,
    /// What a rate trim leaves.
    pub trim: Trim,
    /// p5–p95 of Δ(θ), all sources but backlash.
    pub band: Vec<BandPoint>,
}

/// Why no budget could be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BudgetError {
    #[error("the nominal rig has no cable path at some angle")]
    /// The spec as given has no cable path.
    Nominal,
    #[error("with {name} at {sign}{tolerance} the rig has no cable path at some angle")]
    /// A source at one end of its tolerance has no cable path.
    Source {
        /// The source.
        name: &'static str,
        /// `+` or `-`.
        sign: char,
        /// Its tolerance.
        tolerance: f64,
    },
    #[error("the Monte Carlo was given up: no one waits for it")]
    /// Given up on request (`budget_until`).
    Stopped,
}

/// One source: its name, kind, tolerance in its file unit and the deviation at +1 of it.
struct BudgetSource {
    name: &'static str,
    kind: SourceKind,
    tolerance: f64,
    shown: f64,
    at: fn(f64) -> Deviation,
}

fn sources(t: &Tolerances) -> [BudgetSource; 8] {
    let s = |name, kind, tolerance: f64, shown, at| BudgetSource {
        name,
        kind,
        tolerance,
        shown,
        at,
    };
    [
        s("pin_f_x", SourceKind::Design, t.pins, t.pins, |v| {
            Deviation {
                pin_f: Vec2::new(v, 0.0),
                ..Default::default()
            }
        }),
        s("pin_f_y", SourceKind::Design, t.pins, t.pins, |v| {
            Deviation {
                pin_f: Vec2::new(0.0, v),
                ..Default::default()
            }
        }),
        s("pin_e_x", SourceKind::Design, t.pins, t.pins, |v| {
            Deviation {
                pin_e: Vec2::new(v, 0.0),
                ..Default::default()
            }
        }),
        s("pin_e_y", SourceKind::Design, t.pins, t.pins, |v| {
            Deviation {
                pin_e: Vec2::new(0.0, v),
                ..Default::default()
            }
        }),
        s("outline", SourceKind::Design, t.outline, t.outline, |v| {
            Deviation {
                outline: v,
                ..Default::default()
            }
        }),
        s(
            "phase",
            SourceKind::Design,
            t.phase,
            t.phase.to_degrees(),
            |v| Deviation {
                phase: v,
                ..Default::default()
            },
        ),
        s(
            "pulley_radius",
            SourceKind::Rig,
            t.pulley_radius,
            t.pulley_radius,
            |v| Deviation {
                pulley_radius: v,
                ..Default::default()
            },
        ),
        s(
            "cable_diameter",
            SourceKind::Rig,
            t.cable_diameter,
            t.cable_diameter,
            |v| Deviation {
                cable_diameter: v,
                ..Default::default()
            },
        ),
    ]
}

/// Δ(θ) of the rig deviated by `d`: L(θ + φ0) − L(φ0) + (r1 + δr1 + δc/2)·θ/k (θ the
/// pulley's angle, k the belt ratio).
pub fn error_curve(model: &dyn Model, d: &Deviation) -> Option<Vec<f64>> {
    let angles = model.angles();
    let mut pulley: Vec<f64> = angles.iter().map(|t| t + d.phase).collect();
    pulley.push(d.phase);
    let lengths = model.lengths(d, &pulley)?;
    let base = lengths[angles.len()];
    let r1 =
        (model.pulley_radius() + d.pulley_radius + d.cable_diameter / 2.0) / model.belt_ratio();
    Some(
        angles
            .iter()
            .zip(&lengths)
            .map(|(t, l)| l - base + r1 * t)
            .collect(),
    )
}

/// The whole budget of `model` under `t`; `upper_radius` converts the trim to upper-joint
/// degrees.
pub fn budget(model: &dyn Model, t: &Tolerances, upper_radius: f64) -> Result<Budget, BudgetError> {
    budget_until(model, t, upper_radius, &|| false)
}

/// `budget`, given up (`BudgetError::Stopped`) as soon as `stop()` says so: the Monte Carlo
/// asks before each sample.
pub fn budget_until(
    model: &dyn Model,
    t: &Tolerances,
    upper_radius: f64,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Budget, BudgetError> {
    let nominal = error_curve(model, &Deviation::default()).ok_or(BudgetError::Nominal)?;
    let (first_order, curves) = first_order(model, t)?;
    let sum_sq: f64 = first_order.iter().map(|x| x.term_mm * x.term_mm).sum();
    let mut monte = monte_carlo(model, t, stop)?;
    monte.figures.design_model_p95 = model_p95(&nominal, curves, t);
    let trim = trim(model, &nominal, &monte, upper_radius);
    Ok(Budget {
        nominal_mm: stats::peak_abs(&nominal),
        rss_mm: sum_sq.sqrt(),
        worst_case_mm: first_order.iter().map(|x| x.term_mm).sum(),
        first_order,
        band: band(model.angles(), &monte.all_curves),
        monte_carlo: monte.figures,
        backlash: backlash(model, &nominal, t)?,
        trim,
    })
}

/// The one-at-a-time table, and the ±t curves of the design sources for `linear`.
fn first_order(
    model: &dyn Model,
    t: &Tolerances,
) -> Result<(Vec<Term>, Vec<SourceCurves>), BudgetError> {
    let mut terms = Vec::new();
    let mut curves = Vec::new();
    for s in sources(t) {
        let (plus, minus) = source_curves(model, &s)?;
        let term = plus
            .iter()
            .zip(&minus)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs() / 2.0));
        terms.push(Term {
            source: s.name,
            tolerance: s.shown,
            term_mm: term,
            share: 0.0,
            kind: s.kind,
        });
        if s.kind == SourceKind::Design {
            curves.push(SourceCurves {
                plus,
                minus,
                tolerance: s.tolerance,
            });
        }
    }
    let sum_sq: f64 = terms.iter().map(|x| x.term_mm * x.term_mm).sum();
    for x in &mut terms {
        x.share = if sum_sq > 0.0 {
            x.term_mm * x.term_mm / sum_sq
        } else {
            0.0
        };
    }
    Ok((terms, curves))
}

/// Δ(θ) with source `s` at +t and at −t.
fn source_curves(model: &dyn Model, s: &BudgetSource) -> Result<(Vec<f64>, Vec<f64>), BudgetError> {
    let curve = |sign: f64| {
        error_curve(model, &(s.at)(sign * s.tolerance)).ok_or(BudgetError::Source {
            name: s.name,
            sign: if sign > 0.0 { '+' } else { '-' },
            tolerance: s.shown,
        })
    };
    Ok((curve(1.0)?, curve(-1.0)?))
}

/// The `linear` model's p95 over the Monte Carlo's own design draws.
fn model_p95(nominal: &[f64], curves: Vec<SourceCurves>, t: &Tolerances) -> f64 {
    let curves: [SourceCurves; linear::DESIGN_SOURCES] = curves
        .try_into()
        .unwrap_or_else(|_| unreachable!("sources() lists six design sources"));
    let model = LinearModel::new(nominal, &curves);
    model.p95((0..t.samples).map(|i| draw(t, i).0))
}

/// The design sources' p95 of |e_peak| by the one-at-a-time model (`linear`): 13 error curves
/// instead of a Monte Carlo. What a robust search ranks a set by.
pub fn design_p95(model: &dyn Model, t: &Tolerances) -> Result<f64, BudgetError> {
    let nominal = error_curve(model, &Deviation::default()).ok_or(BudgetError::Nominal)?;
    let mut curves = Vec::new();
    for s in sources(t).iter().filter(|s| s.kind == SourceKind::Design) {
        let (plus, minus) = source_curves(model, s)?;
        curves.push(SourceCurves {
            plus,
            minus,
            tolerance: s.tolerance,
        });
    }
    Ok(model_p95(&nominal, curves, t))
}

/// A sample's deviations: design sources first, then the rig's, each uniform in ±t. Sample `i`
/// draws from its own ChaCha8 stream, so the draw does not depend on the order of evaluation.
fn draw(t: &Tolerances, i: usize) -> (Deviation, Deviation) {
    let mut rng = ChaCha8Rng::seed_from_u64(t.seed);
    rng.set_stream(i as u64);
    let mut u = |tol: f64| {
        if tol > 0.0 {
            rng.random_range(-tol..=tol)
        } else {
            0.0
        }
    };
    let design = Deviation {
        pin_f: Vec2::new(u(t.pins), u(t.pins)),
        pin_e: Vec2::new(u(t.pins), u(t.pins)),
        outline: u(t.outline),
        phase: u(t.phase),
        ..Default::default()
    };
    let all = Deviation {
        pulley_radius: u(t.pulley_radius),
        cable_diameter: u(t.cable_diameter),
        ..design
    };
    (design, all)
}

struct Sampled {
    figures: MonteCarlo,
    all_curves: Vec<Vec<f64>>,
}

fn monte_carlo(
    model: &dyn Model,
    t: &Tolerances,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Sampled, BudgetError> {
    let runs: Vec<Option<(f64, Vec<f64>)>> = (0..t.samples)
        .into_par_iter()
        .map(|i| {
            if stop() {
                return Err(BudgetError::Stopped);
            }
            let (design, all) = draw(t, i);
            let sample = || {
                let d = error_curve(model, &design)?;
                let a = error_curve(model, &all)?;
                Some((stats::peak_abs(&d), a))
            };
            Ok(sample())
        })
        .collect::<Result<_, _>>()?;
    let ok: Vec<&(f64, Vec<f64>)> = runs.iter().flatten().collect();
    let design: Vec<f64> = ok.iter().map(|r| r.0).collect();
    let all: Vec<f64> = ok.iter().map(|r| stats::peak_abs(&r.1)).collect();
    let spread = |v: &[f64]| Spread {
        p50: stats::percentile(v, 0.5),
        p95: stats::percentile(v, 0.95),
        p95_interval: stats::quantile_interval(v, 0.95),
        max: v.iter().fold(0.0f64, |m, x| m.max(*x)),
    };
    Ok(Sampled {
        figures: MonteCarlo {
            samples: t.samples,
            feasible: ok.len(),
            design: spread(&design),
            design_model_p95: f64::NAN,
            all: spread(&all),
        },
        all_curves: ok.into_iter().map(|r| r.1.clone()).collect(),
    })
}

fn band(angles: &[f64], curves: &[Vec<f64>]) -> Vec<BandPoint> {
    (0..angles.len())
        .map(|k| {
            let at: Vec<f64> = curves.iter().map(|c| c[k]).collect();
            BandPoint {
                angle: angles[k],
                p5: stats::percentile(&at, 0.05),
                p95: stats::percentile(&at, 0.95),
            }
        })
        .collect()
}

/// The loop of the backlash `t.backlash` (from the belt slack `t.belt_slack`).
fn backlash(model: &dyn Model, forward: &[f64], t: &Tolerances) -> Result<Backlash, BudgetError> {
    let b = t.backlash;
    let angles = model.angles();
    let range = angles.last().copied().unwrap_or(0.0);
    let mut pulley: Vec<f64> = angles.iter().map(|t| (t + b).min(range)).collect();
    pulley.push(0.0);
    let lengths = model
        .lengths(&Deviation::default(), &pulley)
        .ok_or(BudgetError::Nominal)?;
    let base = lengths[angles.len()];
    let r1 = model.pulley_radius() / model.belt_ratio();
    let back: Vec<f64> = angles
        .iter()
        .zip(&lengths)
        .map(|(t, l)| l - base + r1 * t)
        .collect();
    let gaps: Vec<(f64, f64)> = angles
        .iter()
        .zip(forward.iter().zip(&back))
        .map(|(t, (f, k))| (*t, (k - f).abs()))
        .collect();
    let loop_mm = gaps.iter().fold(0.0f64, |m, g| m.max(g.1));
    let loop_min_mm = gaps
        .iter()
        .filter(|g| g.0 + b <= range)
        .fold(f64::INFINITY, |m, g| m.min(g.1));
    Ok(Backlash {
        backlash_deg: b,
        belt_slack_mm: t.belt_slack,
        loop_mm,
        loop_min_mm: if loop_min_mm.is_finite() {
            loop_min_mm
        } else {
            0.0
        },
        forward: forward.to_vec(),
        back,
    })
}

fn trim(model: &dyn Model, nominal: &[f64], monte: &Sampled, upper_radius: f64) -> Trim {
    let angles = model.angles();
    let (a, nominal_after) = stats::rate_trim(angles, nominal);
    let per_part: Vec<(f64, f64)> = monte
        .all_curves
        .par_iter()
        .map(|c| stats::rate_trim(angles, c))
        .collect();
    let after: Vec<f64> = per_part.iter().map(|p| p.1).collect();
    let spread: Vec<f64> = per_part.iter().map(|p| (p.0 - a).abs()).collect();
    let per_deg = |mm_per_rad: f64| mm_per_rad * std::f64::consts::PI / 180.0;
    Trim {
        mm_per_deg: per_deg(a),
        upper_deg_per_deg: a / upper_radius,
        nominal_after_mm: nominal_after,
        p95_after_mm: stats::percentile(&after, 0.95),
        p95_after_interval: stats::quantile_interval(&after, 0.95),
        p95_slope_spread_mm_per_deg: per_deg(stats::percentile(&spread, 0.95)),
    }
}

/// Check angles per solver step of the tolerance budget (Δθ/2: its curves need less than the
/// rotation check's Δθ/10, and its Monte Carlo lays each of them a thousand times).
pub const BUDGET_ANGLES_PER_STEP: usize = 2;

#[cfg(test)]
mod tests {
    use super::*;

    /// `linear::coordinates` reads the design sources in the order `sources` lists them.
    #[test]
    fn design_sources_follow_the_model_coordinates() {
        let t = Tolerances::default();
        let design: Vec<BudgetSource> = sources(&t)
            .into_iter()
            .filter(|s| s.kind == SourceKind::Design)
            .collect();
        assert_eq!(design.len(), linear::DESIGN_SOURCES);
        for (i, s) in design.iter().enumerate() {
            let c = linear::coordinates(&(s.at)(1.0));
            for (j, x) in c.iter().enumerate() {
                assert_eq!(*x, if i == j { 1.0 } else { 0.0 }, "{} at {j}", s.name);
            }
        }
    }
}
