//! The serde mirror of the search spec file: the pulley spec's keys (`spec::raw`) plus
//! `search:`.
//!
//! Nothing here is checked beyond its type; `search::spec::parse` turns a `RawSearchSpec` into a
//! `SearchSpec`.

use super::{Metric, Param};
use crate::spec::raw::{Num, RawSpec};
use serde::Deserialize;
use serde_saphyr::Spanned;

crate::spec::raw::spec_file! {
    /// The whole file: the pulley spec's keys plus `search` (no `partner`: a search designs one
    /// groove).
    pub struct RawSearchSpec {
        pub search: RawSearch,
    }
}

impl RawSearchSpec {
    /// The base pulley spec and the search section.
    pub fn split(self) -> (RawSpec, RawSearch) {
        let spec = RawSpec {
            pulleygen: self.pulleygen,
            name: self.name,
            joint: self.joint,
            pins: self.pins,
            arc_bc: self.arc_bc,
            solver: self.solver,
            part: self.part,
            tolerances: self.tolerances,
            partner: None,
        };
        (spec, self.search)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSearch {
    pub stages: Vec<RawStage>,
    /// Most sets one stage may evaluate (`search.max_sets`).
    #[serde(default)]
    pub max_sets: Option<Spanned<i64>>,
    #[serde(default)]
    pub refine: Option<RawRefine>,
    #[serde(default)]
    pub pareto: Option<RawPareto>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStage {
    #[serde(default)]
    pub name: Option<Spanned<String>>,
    pub steps: Spanned<i64>,
    #[serde(default)]
    pub grid: RawGrid,
    #[serde(default)]
    pub filter: Option<RawFilter>,
    pub rank: Spanned<Metric>,
    pub keep: Spanned<RawKeep>,
}

/// One entry per parameter; a missing one keeps the base design's value. A stage's `grid`
/// (`RawGrid`: axes) and a filter's `bounds` (`RawParamBounds`) share it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, bound(deserialize = "T: Deserialize<'de>"))]
pub struct RawParams<T> {
    #[serde(default)]
    pub fx: Option<Spanned<T>>,
    #[serde(default)]
    pub fy: Option<Spanned<T>>,
    #[serde(default)]
    pub ex: Option<Spanned<T>>,
    #[serde(default)]
    pub ey: Option<Spanned<T>>,
    #[serde(default)]
    pub l_oc: Option<Spanned<T>>,
    #[serde(default)]
    pub dc: Option<Spanned<T>>,
    #[serde(default)]
    pub r1: Option<Spanned<T>>,
    #[serde(default)]
    pub span_deg: Option<Spanned<T>>,
}

/// A stage's grid: an axis per parameter.
pub type RawGrid = RawParams<RawAxis>;

/// A filter's `bounds:`: a range per parameter.
pub type RawParamBounds = RawParams<RawBounds>;

impl<T> Default for RawParams<T> {
    fn default() -> Self {
        RawParams {
            fx: None,
            fy: None,
            ex: None,
            ey: None,
            l_oc: None,
            dc: None,
            r1: None,
            span_deg: None,
        }
    }
}

impl<T> RawParams<T> {
    /// The entry of `p`, if given.
    pub fn get(&self, p: Param) -> Option<&Spanned<T>> {
        match p {
            Param::Fx => self.fx.as_ref(),
            Param::Fy => self.fy.as_ref(),
            Param::Ex => self.ex.as_ref(),
            Param::Ey => self.ey.as_ref(),
            Param::LOc => self.l_oc.as_ref(),
            Param::Dc => self.dc.as_ref(),
            Param::R1 => self.r1.as_ref(),
            Param::Span => self.span_deg.as_ref(),
        }
    }
}

/// `2`, `{range: [min, max], step: s}`, `{range: previous, step: s}` or `l_oc` (ex only).
#[derive(Debug, Deserialize)]
#[serde(
    untagged,
    expecting = "expected a number, {range: [min, max], step: s}, {range: previous, step: s} (no other keys) or, for ex only, l_oc"
)]
pub enum RawAxis {
    Fixed(f64),
    Grid(RawGridAxis),
    Word(RawAxisWord),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGridAxis {
    pub range: RawRange,
    pub step: f64,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum RawRange {
    Bounds([f64; 2]),
    Previous(RawPrevious),
}

#[derive(Debug, Deserialize)]
pub enum RawPrevious {
    #[serde(rename = "previous")]
    Previous,
}

#[derive(Debug, Deserialize)]
pub enum RawAxisWord {
    #[serde(rename = "l_oc")]
    LOc,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFilter {
    #[serde(default)]
    pub satisfied: Option<Spanned<bool>>,
    #[serde(default)]
    pub abs_below: Option<RawAbsBelow>,
    #[serde(default)]
    pub params: Option<RawParamBounds>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAbsBelow {
    #[serde(default)]
    pub e_max_eq21: Option<Num>,
    #[serde(default)]
    pub e_peak: Option<Num>,
    #[serde(default)]
    pub e_peak_p95: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBounds {
    #[serde(default)]
    pub min: Option<f64>,
    #[serde(default)]
    pub max: Option<f64>,
}

/// `all` or `{best: K}`.
#[derive(Debug, Deserialize)]
pub enum RawKeep {
    #[serde(rename = "all")]
    All,
    #[serde(rename = "best")]
    Best(i64),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRefine {
    #[serde(default)]
    pub starts: Option<Spanned<i64>>,
    #[serde(default)]
    pub max_evaluations: Option<Spanned<i64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPareto {
    pub stage: Spanned<i64>,
    #[serde(default)]
    pub steps: Option<Spanned<i64>>,
}
