//! report.json: the spec echo, the solver's outcome and step record, the derived figures.
//!
//! Takes a `Spec` and its `Profile`; gives JSON (lengths in mm, angles in degrees). Keys are
//! stable; numbers are printed by serde_json (shortest round-trip form) with −0 normalised.

pub mod law;
pub mod measured;
pub mod robot;
pub(crate) mod search;

pub use search::figures;

use crate::analysis::compare::MethodComparison;
use crate::geom::Point2;
use crate::geom::format::norm_zero;
use crate::model::{FirstConvexityPoint, Method, Unsolvable};
use crate::profile::{Bound, ErrorFigures, Failure, Profile};
use crate::spec::Spec;
use serde::Serialize;
use std::io::{self, Write};

/// Figures derived from a run that `check` prints and the report stores.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DerivedFigures {
    /// r1·Θ: cable change on Pulley 2 without compensation.
    pub uncompensated_change: f64,
    /// Predicted upper-joint coupling angle (degrees): e_peak / upper_pulley_radius.
    pub coupling_angle_deg: f64,
    /// Coupling angle a circular pulley would leave (degrees): r1·Θ / upper_pulley_radius.
    pub uncompensated_coupling_angle_deg: f64,
    /// Steps whose y_n the lower bound b_l held.
    pub steps_on_lower_bound: usize,
    /// Steps whose y_n the upper bound min(b_u, l_OPcp) held.
    pub steps_on_upper_bound: usize,
    /// Steps whose y_n lay strictly between the bounds.
    pub steps_free: usize,
}

impl DerivedFigures {
    /// The figures of `profile`, with the coupling angle from the reported `errors`.
    pub fn new(spec: &Spec, profile: &Profile, errors: &ErrorFigures) -> Self {
        let (lower, upper, free) = profile.bound_counts();
        let change = spec.design.r1 * spec.design.range;
        DerivedFigures {
            uncompensated_change: change,
            coupling_angle_deg: (errors.e_peak / spec.upper_pulley_radius).to_degrees(),
            uncompensated_coupling_angle_deg: (change / spec.upper_pulley_radius).to_degrees(),
            steps_on_lower_bound: lower,
            steps_on_upper_bound: upper,
            steps_free: free,
        }
    }
}

/// The spec as the solver saw it, in file units.
#[derive(Serialize)]
struct SpecEcho {
    name: String,
    range_deg: f64,
    pulley_radius: f64,
    upper_pulley_radius: f64,
    f: [f64; 2],
    e: [f64; 2],
    l_oc: f64,
    dc: f64,
    method: Method,
    steps: usize,
    first_convexity_point: FirstConvexityPoint,
    unsolvable: Unsolvable,
    /// The range levers, when any is not the paper's (docs/method.md#range-levers).
    #[serde(skip_serializing_if = "Option::is_none")]
    joint: Option<JointEcho>,
}

/// The joint as the pulley sees it: belt, home angle and Arc BC span. Step angles in the report
/// are the joint's (home + θ/k); the rotation check's curve angles are the pulley's θ.
#[derive(Serialize)]
struct JointEcho {
    home_deg: f64,
    joint_teeth: u32,
    hub_teeth: u32,
    belt_ratio: f64,
    pulley_turn_deg: f64,
    rate_mm_per_rad: f64,
    arc_bc_span_deg: f64,
}

impl JointEcho {
    fn of(spec: &Spec) -> Option<Self> {
        let d = &spec.design;
        (!d.is_paper_joint()).then(|| JointEcho {
            home_deg: d.home.to_degrees(),
            joint_teeth: (d.ratio * spec.part.hub_teeth as f64).round() as u32,
            hub_teeth: spec.part.hub_teeth,
            belt_ratio: d.ratio,
            pulley_turn_deg: d.turn().to_degrees(),
            rate_mm_per_rad: d.rate(),
            arc_bc_span_deg: d.span.to_degrees(),
        })
    }
}

#[derive(Serialize)]
struct StepOut {
    n: usize,
    angle_deg: f64,
    y: f64,
    e_n: f64,
    e_t: f64,
    bound: Option<Bound>,
    b_l: f64,
    b_u: Option<f64>,
    l_opcp: Option<f64>,
    q_index: usize,
}

#[derive(Serialize)]
struct ReportOut<'a, V: Serialize> {
    pulleygen_version: &'static str,
    spec: SpecEcho,
    status: &'static str,
    failure: Option<Failure>,
    /// The true e_peak of the built part: the exported outline as a cable of the spec's bend
    /// radius lies on it (`CornerFigures::built_peak`); null when it cannot be rounded.
    e_peak_built: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    e_peak_built_source: Option<String>,
    /// The error figures of the ideal cable (no bend radius) on the exported outline.
    e_peak: f64,
    e_max_eq21: f64,
    e_final: f64,
    figures: DerivedFigures,
    steps: Vec<StepOut>,
    arc_ab: Vec<[f64; 2]>,
    arc_bc: Vec<[f64; 2]>,
    /// The closed outline as exported, counter-clockwise from C, body frame.
    #[serde(skip_serializing_if = "Option::is_none")]
    outline: Option<Vec<[f64; 2]>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    validation: Option<&'a V>,
    /// Both methods on the same pins.
    #[serde(skip_serializing_if = "Option::is_none")]
    methods: Option<MethodsOut<'a>>,
    /// Pins F and E: points or round guides.
    pins: [PinOut; 2],
    /// With round guides: the wrap angles and the capstan tension ratios.
    #[serde(skip_serializing_if = "Option::is_none")]
    wraps: Option<WrapsOut<'a>>,
    /// The error as built: first-order terms, Monte Carlo, backlash, trim.
    #[serde(skip_serializing_if = "Option::is_none")]
    tolerance: Option<&'a crate::tolerance::Budget>,
    /// The built part: the printed solid's placement and steep down-facing area.
    #[serde(skip_serializing_if = "Option::is_none")]
    part: Option<PartOut<'a>>,
    /// An antagonistic pair's second groove (`jobs::pair::report_section`).
    #[serde(skip_serializing_if = "Option::is_none")]
    partner: Option<&'a serde_json::Value>,
}

/// The built part's section: its size and its print summary.
#[derive(Serialize)]
pub(crate) struct PartOut<'a> {
    /// The largest distance of the part from its axis (mm).
    overall_radius: f64,
    /// Its bounding box in the body frame, `[x_min, y_min, x_max, y_max]` (mm).
    bounds: [f64; 4],
    print: &'a crate::solid::PrintSummary,
}

impl PartOut<'_> {
    /// The section of a part of `extent` printed as `print` says.
    pub(crate) fn of(
        print: &crate::solid::PrintSummary,
        extent: crate::part::Extent,
    ) -> PartOut<'_> {
        PartOut {
            overall_radius: extent.overall_radius,
            bounds: extent.bounds.map(norm_zero),
            print,
        }
    }
}

/// One pin as built: a point the cable passes through, or a round guide it wraps.
#[derive(Serialize)]
struct PinOut {
    pin: &'static str,
    /// `point` or `guide`.
    kind: &'static str,
    centre: [f64; 2],
    /// Post or roller diameter (mm; guides only).
    #[serde(skip_serializing_if = "Option::is_none")]
    diameter: Option<f64>,
    /// (diameter + cable diameter) / 2: where the cable centreline wraps (mm; guides only).
    #[serde(skip_serializing_if = "Option::is_none")]
    wrap_radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wrap: Option<crate::model::guide::Sense>,
    /// Direction of the fixed far-side run (degrees; guides only).
    #[serde(skip_serializing_if = "Option::is_none")]
    travel_deg: Option<f64>,
}

impl PinOut {
    fn of(pin: &'static str, centre: &Point2, guide: Option<crate::model::guide::Guide>) -> Self {
        PinOut {
            pin,
            kind: if guide.is_some() { "guide" } else { "point" },
            centre: xy(centre),
            diameter: guide.map(|g| g.diameter),
            wrap_radius: guide.map(|g| g.wrap_radius),
            wrap: guide.map(|g| g.sense),
            travel_deg: guide.map(|g| norm_zero(g.travel.to_degrees())),
        }
    }
}

/// The wraps and e^(μ·total wrap) at θ = 0 and θ = Θ.
#[derive(Serialize)]
struct WrapsOut<'a> {
    #[serde(flatten)]
    wraps: &'a crate::cable::Wraps,
    /// μ of part.cable.friction.
    friction: f64,
    capstan_ratio_at_start: f64,
    capstan_ratio_at_end: f64,
}

#[derive(Serialize)]
struct MethodsOut<'a> {
    #[serde(flatten)]
    comparison: &'a MethodComparison,
    advice: String,
}

fn xy(p: &Point2) -> [f64; 2] {
    [norm_zero(p.x), norm_zero(p.y)]
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(norm_zero(v))
}

/// Status word of a profile.
pub fn status_word(profile: &Profile) -> &'static str {
    if profile.satisfied() {
        "satisfied"
    } else {
        "unsatisfied"
    }
}

/// The optional sections of a report, beside the spec and the profile.
pub struct ReportSections<'a, V> {
    /// The closed outline as exported.
    pub outline: Option<&'a [Point2]>,
    /// Any serialisable findings (the validation, a search summary).
    pub validation: Option<&'a V>,
    /// Both methods on the same pins.
    pub methods: Option<&'a MethodComparison>,
    /// The cable's wraps with round guides (the rotation check's).
    pub wraps: Option<&'a crate::cable::Wraps>,
    /// The tolerance budget of the built part.
    pub tolerance: Option<&'a crate::tolerance::Budget>,
    /// The printed solid's summary and the part's extent.
    pub print: Option<(&'a crate::solid::PrintSummary, crate::part::Extent)>,
    /// The built part's true e_peak and its source (`CornerFigures::built_peak`).
    pub e_peak_built: Option<(f64, String)>,
    /// An antagonistic pair's second groove.
    pub partner: Option<&'a serde_json::Value>,
}

impl<V> Default for ReportSections<'_, V> {
    fn default() -> Self {
        ReportSections {
            outline: None,
            validation: None,
            methods: None,
            wraps: None,
            tolerance: None,
            print: None,
            e_peak_built: None,
            partner: None,
        }
    }
}

/// Writes the report of `profile` with the reported `errors` and the optional `sections` that are given.
pub fn write<V: Serialize>(
    spec: &Spec,
    profile: &Profile,
    errors: &ErrorFigures,
    sections: ReportSections<V>,
    w: impl Write,
) -> io::Result<()> {
    let d = &spec.design;
    let dtheta = profile.step_angle();
    let out = ReportOut {
        pulleygen_version: env!("CARGO_PKG_VERSION"),
        spec: SpecEcho {
            name: spec.name.clone(),
            range_deg: d.range.to_degrees(),
            pulley_radius: d.r1,
            upper_pulley_radius: spec.upper_pulley_radius,
            f: xy(&d.f),
            e: xy(&d.e),
            l_oc: d.l_oc,
            dc: d.dc,
            method: spec.solver.method,
            steps: spec.solver.steps,
            first_convexity_point: spec.solver.first_convexity_point,
            unsolvable: spec.solver.unsolvable,
            joint: JointEcho::of(spec),
        },
        status: status_word(profile),
        failure: profile.summary.failure,
        e_peak_built: sections.e_peak_built.as_ref().map(|b| norm_zero(b.0)),
        e_peak_built_source: sections.e_peak_built.map(|b| b.1),
        e_peak: norm_zero(errors.e_peak),
        e_max_eq21: norm_zero(errors.e_max_eq21),
        e_final: norm_zero(errors.e_final),
        figures: DerivedFigures::new(spec, profile, errors),
        steps: profile
            .steps
            .iter()
            .map(|s| StepOut {
                n: s.n,
                angle_deg: norm_zero(d.joint_angle(s.n as f64 * dtheta).to_degrees()),
                y: norm_zero(s.y),
                e_n: norm_zero(s.e_n),
                e_t: norm_zero(s.e_t),
                bound: s.bound,
                b_l: norm_zero(s.b_l),
                b_u: finite(s.b_u),
                l_opcp: finite(s.l_opcp),
                q_index: s.q_index,
            })
            .collect(),
        arc_ab: profile.arc_ab.iter().map(xy).collect(),
        arc_bc: profile.arc_bc.points.iter().map(xy).collect(),
        outline: sections.outline.map(|o| o.iter().map(xy).collect()),
        validation: sections.validation,
        methods: sections.methods.map(|comparison| MethodsOut {
            comparison,
            advice: comparison.advice(),
        }),
        pins: [
            PinOut::of("f", &d.f, d.guides.f),
            PinOut::of("e", &d.e, d.guides.e),
        ],
        tolerance: sections.tolerance,
        part: sections
            .print
            .map(|(print, extent)| PartOut::of(print, extent)),
        partner: sections.partner,
        wraps: sections.wraps.map(|wraps| {
            let (start, end) = wraps.capstan(spec.part.cable_friction);
            WrapsOut {
                wraps,
                friction: spec.part.cable_friction,
                capstan_ratio_at_start: start,
                capstan_ratio_at_end: end,
            }
        }),
    };
    serde_json::to_writer_pretty(w, &out).map_err(io::Error::other)
}
