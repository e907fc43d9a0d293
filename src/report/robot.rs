//! robot.json: the robot's joints, each passing's folder and figures, the shafts' stacks, the
//! coupling matrices before and after compensation and the upper-joint coupling angles.

use crate::analysis::pair::PairAnalysis;
use crate::robot::{Coupling, CouplingAngles, PassingSource, Robot, Shaft};

/// robot.json's bytes (pretty JSON and a final newline).
pub fn to_bytes(
    robot: &Robot,
    designed: &[Option<&PairAnalysis>],
    shafts: &[Shaft],
    c: &Coupling,
    angles: &[CouplingAngles],
) -> std::io::Result<Vec<u8>> {
    let passings: Vec<serde_json::Value> = robot
        .passings
        .iter()
        .zip(designed)
        .map(|(p, a)| {
            serde_json::json!({
                "joint": robot.joints[p.joint].name,
                "cable": robot.cable_name(p.cable),
                "spec": p.spec_file.0,
                "search": matches!(p.source, PassingSource::Search(_)),
                "folder": robot.passing_name(p),
                "passed": a.is_some_and(|a| a.passed()),
                "e_peak": a.map(|a| a.first.validation.rotation.peak.error),
                "partner_e_peak": a.map(|a| a.partner.peak.error),
            })
        })
        .collect();
    let value = serde_json::json!({
        "robot": robot.name,
        "joints": robot.joints.iter().map(|j| serde_json::json!({
            "name": j.name,
            "pulley_radius": j.pulley_radius,
            "range_deg": j.range.to_degrees(),
        })).collect::<Vec<_>>(),
        "passings": passings,
        "shafts": shafts,
        "coupling": c,
        "coupling_angles": angles,
    });
    let mut bytes = serde_json::to_vec_pretty(&value)?;
    bytes.push(b'\n');
    Ok(bytes)
}
