//! The parts on each joint's shaft: their axial layout, collisions and the shaft's STL.
//!
//! Takes the robot and each passing's part height (its solid's height in the body frame, hub at
//! the bottom); gives one `Shaft` per joint that has parts: every part's axial span, placed at
//! the robot file's `z` when it gives one, else stacked above the one before with
//! `shaft_clearance` between them; and the `Collision`s: neighbours closer than the clearance.
//! `bore_mismatches` finds parts of one shaft made for another shaft diameter. `assembly` joins the parts' solids, each in its body frame moved up to its span, into the
//! shaft's mesh (one closed body per part).

use super::spec::Robot;
use crate::geom::eps;
use crate::part::{Part, PartError};
use crate::solid::Mesh;
use crate::spec::SpecLocation;
use serde::Serialize;

/// One part on a shaft.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Placed {
    /// `<joint>-<cable>`.
    pub part: String,
    /// Index of its passing in `Robot::passings`.
    #[serde(skip)]
    pub passing: usize,
    /// Its hub face on the shaft (mm).
    pub bottom: f64,
    /// Its far face (mm).
    pub top: f64,
}

/// The parts on one joint's shaft, bottom to top.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Shaft {
    /// The joint's name.
    pub joint: String,
    /// Its parts.
    pub parts: Vec<Placed>,
}

/// Two parts of one shaft closer than the clearance.
#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    /// The joint.
    pub joint: String,
    /// The lower part and the upper one.
    pub parts: (String, String),
    /// The upper part's bottom and the lower part's top (mm).
    pub at: (f64, f64),
    /// The clearance (mm).
    pub clearance: f64,
    /// How far the upper starts below the lower's top plus the clearance (mm).
    pub overlap: f64,
    /// Where the upper part's passing is in the robot file.
    pub location: Option<SpecLocation>,
}

impl std::fmt::Display for Collision {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(l) = self.location {
            write!(f, "line {} column {}: ", l.line, l.column)?;
        }
        write!(
            f,
            "on the {} shaft, {} (from z = {:.3} mm) overlaps {} (to {:.3} mm) and the {:.3} mm \
             clearance by {:.3} mm",
            self.joint,
            self.parts.1,
            self.at.0,
            self.parts.0,
            self.at.1,
            self.clearance,
            self.overlap
        )
    }
}

/// The shafts of `robot`, with `heights[i]` the height of passing i's part (`None`: no part).
pub fn shafts(robot: &Robot, heights: &[Option<f64>]) -> (Vec<Shaft>, Vec<Collision>) {
    let gap = robot.shaft_clearance;
    let mut shafts = Vec::new();
    let mut collisions = Vec::new();
    for (j, joint) in robot.joints.iter().enumerate() {
        let mut parts: Vec<Placed> = Vec::new();
        let mut next = 0.0;
        for (i, p) in robot
            .passings
            .iter()
            .enumerate()
            .filter(|(_, p)| p.joint == j)
        {
            let Some(h) = heights[i] else { continue };
            let bottom = p.z.unwrap_or(next);
            next = bottom + h + gap;
            parts.push(Placed {
                part: robot.passing_name(p),
                passing: i,
                bottom,
                top: bottom + h,
            });
        }
        if parts.is_empty() {
            continue;
        }
        parts.sort_by(|a, b| a.bottom.total_cmp(&b.bottom));
        for w in parts.windows(2) {
            let overlap = w[0].top + gap - w[1].bottom;
            if overlap > eps::TOUCH {
                collisions.push(Collision {
                    joint: joint.name.clone(),
                    parts: (w[0].part.clone(), w[1].part.clone()),
                    at: (w[1].bottom, w[0].top),
                    clearance: gap,
                    overlap,
                    location: robot.passings[w[1].passing].location,
                });
            }
        }
        shafts.push(Shaft {
            joint: joint.name.clone(),
            parts,
        });
    }
    (shafts, collisions)
}

/// The parts of one shaft whose bores differ from its first part's: (shaft, part, its bore,
/// the first part, its bore), mm. `bores[i]` is passing i's bore diameter.
pub fn bore_mismatches(
    shafts: &[Shaft],
    bores: &[Option<f64>],
) -> Vec<(String, String, f64, String, f64)> {
    let mut out = Vec::new();
    for s in shafts {
        let mut parts = s.parts.iter().filter_map(|p| Some((p, bores[p.passing]?)));
        let Some((first, bore)) = parts.next() else {
            continue;
        };
        for (p, b) in parts {
            if b != bore {
                out.push((s.joint.clone(), p.part.clone(), b, first.part.clone(), bore));
            }
        }
    }
    out
}

/// The body-frame solid of `part` (hub face at z = 0), whatever its print placement.
pub fn body_frame_solid(part: &Part) -> Result<Mesh, PartError> {
    let mut body = part.clone();
    body.params.print.orientation = crate::model::Orientation::Design;
    Ok(crate::solid::solid(&body)?.mesh)
}

/// The shaft's mesh: each `(solid, bottom)` moved up by `bottom`, one body each.
pub fn assembly(solids: &[(Mesh, f64)]) -> Mesh {
    let mut out = Mesh::default();
    for (mesh, bottom) in solids {
        let base = out.vertices.len() as u32;
        out.vertices.extend(
            mesh.vertices
                .iter()
                .map(|v| nalgebra::Point3::new(v.x, v.y, v.z + bottom)),
        );
        out.triangles
            .extend(mesh.triangles.iter().map(|t| t.map(|k| k + base)));
    }
    out
}
