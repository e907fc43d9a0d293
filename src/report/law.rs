//! report.json of a spool pulley: its `law` section (PHYSICS.md frames: body frame, the pulley
//! turning clockwise by θ), the outline and the rotation check's figures.
//!
//! Takes a `SpoolAnalysis` (or the law's `SpoolError`); gives pretty JSON (mm, N, N·mm,
//! degrees; numbers in serde_json's shortest round-trip form, −0 normalised). The `curve` rows
//! are the check's at each solver step (every `CHECK_ANGLES_PER_STEP`-th angle).

use crate::geom::format::{degrees, norm_zero};
use crate::law::{CHECK_ANGLES_PER_STEP, SpoolAnalysis, SpoolError};
use crate::model::law::{SpoolLaw, Target};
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

/// report.json of `spec`, analysed (`Ok`) or refused by its law (`Err`).
pub fn spool_report(spec: &SpoolSpec, result: &Result<SpoolAnalysis, SpoolError>) -> Vec<u8> {
    let law = &spec.law;
    let problems = (result.as_ref()).map_or_else(
        |_| Vec::new(),
        |a| a.check.problems(spec.max_torque_error_percent),
    );
    let report = Report {
        name: &spec.name,
        kind: "spool",
        passed: result.is_ok() && problems.is_empty(),
        problems,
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
