//! report.json of a spool pulley: its `law` section (PHYSICS.md frames: body frame, the pulley
//! turning clockwise by θ), the outline and the rotation check's figures.
//!
//! Takes a `SpoolAnalysis` (or the law's `SpoolError`); gives pretty JSON (mm, N, N·mm,
//! degrees; numbers in serde_json's shortest round-trip form, −0 normalised). The `curve` rows
//! are the check's at each solver step (every `CHECK_ANGLES_PER_STEP`-th angle).

use crate::analysis::BuiltPart;
use crate::geom::format::{degrees, norm_zero};
use crate::law::{CHECK_ANGLES_PER_STEP, SpoolAnalysis, SpoolError};
use crate::model::law::{SpoolLaw, Target};
use crate::part::{Hub, PartError};
use crate::spec::SpoolSpec;
use serde::Serialize;

#[derive(Serialize)]
struct Report<'a> {
    name: &'a str,
    kind: &'static str,
    passed: bool,
    problems: Vec<String>,
    law: LawSection,
    #[serde(skip_serializing_if = "Option::is_none")]
    outline: Option<OutlineSection>,
    #[serde(skip_serializing_if = "Option::is_none")]
    check: Option<CheckSection>,
    #[serde(skip_serializing_if = "Option::is_none")]
    failure: Option<String>,
    /// The built part, when one was made.
    #[serde(skip_serializing_if = "Option::is_none")]
    part: Option<SpoolPartSection<'a>>,
}

/// A spool's part: what a decoupling report's `part` holds, its hub and its anchor hole.
#[derive(Serialize)]
struct SpoolPartSection<'a> {
    #[serde(flatten)]
    common: super::PartOut<'a>,
    hub: HubSection,
    anchor_hole: AnchorHoleSection,
}

#[derive(Serialize)]
struct HubSection {
    /// `gt2` or `plain`.
    kind: &'static str,
    outside_diameter: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    teeth: Option<u32>,
}

#[derive(Serialize)]
struct AnchorHoleSection {
    /// Centre, body frame (mm).
    at: [f64; 2],
    diameter: f64,
    /// Its wall to the groove bottom (mm).
    wall_mm: f64,
    /// Whether it runs through the hub too (else through the flanges and core).
    through_hub: bool,
}

#[derive(Serialize)]
struct LawSection {
    topology: &'static str,
    range_deg: f64,
    guide: GuideSection,
    #[serde(skip_serializing_if = "Option::is_none")]
    anchor: Option<[f64; 2]>,
    spring: SpringSection,
    target: TargetSection,
    curve: Vec<CurveRow>,
}

#[derive(Serialize)]
struct GuideSection {
    at: [f64; 2],
    /// Post diameter (mm; 0 for an eyelet).
    diameter: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    wrap: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    travel_deg: Option<f64>,
}

#[derive(Serialize)]
struct SpringSection {
    stiffness_n_per_mm: f64,
    preload_n: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "lowercase")]
enum TargetSection {
    Gravity {
        mass_kg: f64,
        arm_mm: f64,
        at_deg: f64,
    },
    Constant {
        torque_nmm: f64,
    },
    /// Rows [angle_deg, torque_nmm], interpolated by the monotone cubic (PCHIP).
    Table {
        rows: Vec<[f64; 2]>,
        interpolation: &'static str,
    },
}

#[derive(Serialize)]
struct CurveRow {
    theta_deg: f64,
    length_mm: f64,
    moment_arm_mm: f64,
    tension_n: f64,
    torque_nmm: f64,
    target_nmm: f64,
}

#[derive(Serialize)]
struct OutlineSection {
    vertices: usize,
    /// The closed outline, counter-clockwise (the cable's centre line), body frame.
    points: Vec<[f64; 2]>,
    overall_radius: f64,
    core_radius: f64,
}

#[derive(Serialize)]
struct CheckSection {
    source: &'static str,
    torque_error_nmm: f64,
    torque_error_at_deg: f64,
    torque_error_percent: f64,
    target_peak_nmm: f64,
    length_error_mm: f64,
    length_error_at_deg: f64,
    extension_mm: [f64; 2],
    tension_n: [f64; 2],
}

/// report.json of `spec`, analysed (`Ok`) or refused by its law (`Err`), with its part (made,
/// or why not) when the law gave an outline.
pub fn spool_report(
    spec: &SpoolSpec,
    result: &Result<SpoolAnalysis, SpoolError>,
    part: Option<Result<&BuiltPart, &PartError>>,
) -> Vec<u8> {
    let law = &spec.law;
    let mut problems = (result.as_ref()).map_or_else(
        |_| Vec::new(),
        |a| a.check.problems(spec.max_torque_error_percent),
    );
    if let Some(Err(e)) = part {
        problems.push(format!("the part cannot be made: {e}"));
    }
    let report = Report {
        name: &spec.name,
        kind: "spool",
        passed: result.is_ok() && problems.is_empty(),
        problems,
        part: part.and_then(|p| p.ok()).map(part_section),
        law: law_section(law, result.as_ref().ok()),
        outline: result.as_ref().ok().map(|a| OutlineSection {
            vertices: a.spool.polygon.len(),
            points: (a.spool.polygon.iter())
                .map(|p| [norm_zero(p.x), norm_zero(p.y)])
                .collect(),
            overall_radius: a.overall_radius(),
            core_radius: law.core_radius,
        }),
        check: result.as_ref().ok().map(check_section),
        failure: result.as_ref().err().map(|e| e.to_string()),
    };
    let mut bytes = serde_json::to_vec_pretty(&report).expect("invariant: plain data serialises");
    bytes.push(b'\n');
    bytes
}

fn part_section(b: &BuiltPart) -> SpoolPartSection<'_> {
    let hub = match b.part.hub {
        Hub::Gt2(g) => HubSection {
            kind: "gt2",
            outside_diameter: g.outside_diameter(),
            teeth: Some(g.teeth),
        },
        Hub::Plain { diameter } => HubSection {
            kind: "plain",
            outside_diameter: diameter,
            teeth: None,
        },
    };
    let h = b
        .part
        .anchor_hole
        .expect("invariant: a spool's part has its anchor hole");
    SpoolPartSection {
        common: super::PartOut::of(&b.print, b.extent),
        hub,
        anchor_hole: AnchorHoleSection {
            at: [norm_zero(h.center.x), norm_zero(h.center.y)],
            diameter: h.diameter,
            wall_mm: h.wall,
            through_hub: h.through_hub,
        },
    }
}

fn law_section(law: &SpoolLaw, a: Option<&SpoolAnalysis>) -> LawSection {
    let g = law.guide;
    LawSection {
        topology: "spool",
        range_deg: degrees(law.range),
        guide: GuideSection {
            at: [g.at.x, g.at.y],
            diameter: g.guide.map_or(0.0, |g| g.diameter),
            wrap: g.guide.map(|g| g.sense.word()),
            travel_deg: g.guide.map(|g| degrees(g.travel)),
        },
        anchor: a.map(|a| {
            let p = a.spool.polygon[a.spool.anchor];
            [norm_zero(p.x), norm_zero(p.y)]
        }),
        spring: SpringSection {
            stiffness_n_per_mm: law.spring.stiffness,
            preload_n: law.spring.preload,
        },
        target: match &law.target {
            Target::Gravity {
                mass_kg,
                arm_mm,
                at,
            } => TargetSection::Gravity {
                mass_kg: *mass_kg,
                arm_mm: *arm_mm,
                at_deg: degrees(*at),
            },
            Target::Constant { torque_nmm } => TargetSection::Constant {
                torque_nmm: *torque_nmm,
            },
            Target::Table(t) => TargetSection::Table {
                rows: t.rows().map(|(a, v)| [degrees(a), v]).collect(),
                interpolation: "pchip (monotone piecewise cubic Hermite, Fritsch–Carlson)",
            },
        },
        curve: a.map_or_else(Vec::new, curve),
    }
}

fn curve(a: &SpoolAnalysis) -> Vec<CurveRow> {
    (a.check.samples.iter().step_by(CHECK_ANGLES_PER_STEP))
        .map(|s| CurveRow {
            theta_deg: degrees(s.theta),
            length_mm: norm_zero(s.length),
            moment_arm_mm: norm_zero(s.moment_arm),
            tension_n: norm_zero(s.tension),
            torque_nmm: norm_zero(s.torque),
            target_nmm: norm_zero(s.target),
        })
        .collect()
}

fn check_section(a: &SpoolAnalysis) -> CheckSection {
    let c = &a.check;
    let x0 = a.law.initial_extension();
    let (first, last) = (
        c.samples.first().map_or(0.0, |s| s.length),
        c.samples.last().map_or(0.0, |s| s.length),
    );
    let k = a.law.spring.stiffness;
    CheckSection {
        source: "rotation check of the outline as exported",
        torque_error_nmm: c.torque_error.0,
        torque_error_at_deg: norm_zero(c.torque_error.1.to_degrees()),
        torque_error_percent: c.torque_error_percent(),
        target_peak_nmm: c.target_peak,
        length_error_mm: c.length_error.0,
        length_error_at_deg: norm_zero(c.length_error.1.to_degrees()),
        extension_mm: [x0 + first, x0 + last],
        tension_n: [k * (x0 + first), k * (x0 + last)],
    }
}
