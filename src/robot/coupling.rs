//! The robot's coupling: how much each cable's length changes when a joint below the one it
//! drives turns over its range, before and after compensation, and the upper-joint coupling
//! angles that follow (the paper's Fig. 19 quantity).
//!
//! Takes the robot and each passing's two true e_peaks (its first cable's and its partner's);
//! gives `Coupling`: rows are the cables (each pair as `<cable>` and `<cable> partner`), columns
//! the joints, entries mm over the joint's whole range. Before: a circular (plain) pulley on the
//! joint leaves the joint pulley's r·Θ, + for the cable it lengthens, − for its partner. After:
//! the passing's peak residual. The joint a cable drives is `null` (that is its drive, not
//! coupling), a joint above it 0 (the cable does not reach it). `angles` divides by the driven
//! joint's pulley radius: the angle the driven joint is dragged when all joints below turn their
//! whole ranges (the worst case, summing magnitudes) and for each joint below alone.

use super::spec::Robot;
use serde::Serialize;

/// The two true e_peaks of one passing: its first cable's and its partner's (mm).
pub type Residuals = (f64, f64);

/// `coupling` of robot.json: mm of length change over each joint's range.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Coupling {
    /// Column names, base → tip.
    pub joints: Vec<String>,
    /// Row names.
    pub cables: Vec<String>,
    /// With circular pulleys: ±r·Θ of each joint passed.
    pub before: Vec<Vec<Option<f64>>>,
    /// With the designed pulleys: each passing's peak residual.
    pub after: Vec<Vec<Option<f64>>>,
}

/// A driven joint's predicted coupling angles.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CouplingAngles {
    /// The driven joint.
    pub joint: String,
    /// Its pulley radius (mm), which turns a length into its angle.
    pub pulley_radius: f64,
    /// Every joint below turning its whole range, circular pulleys (degrees).
    pub before_deg: f64,
    /// The same with the designed pulleys (degrees).
    pub after_deg: f64,
    /// Each joint below alone: (joint, before, after), degrees.
    pub per_joint: Vec<(String, f64, f64)>,
}

/// The coupling matrices of `robot` with `residuals[i]` those of passing i (`None`: no design).
pub fn coupling(robot: &Robot, residuals: &[Option<Residuals>]) -> Coupling {
    let mut cables = Vec::new();
    let (mut before, mut after) = (Vec::new(), Vec::new());
    for (k, &driven) in robot.cables.iter().enumerate() {
        for (side, sign) in [(0, 1.0), (1, -1.0)] {
            let name = robot.cable_name(k);
            cables.push(if side == 0 {
                name.to_string()
            } else {
                format!("{name} partner")
            });
            let row = |f: &dyn Fn(usize) -> Option<f64>| -> Vec<Option<f64>> {
                (0..robot.joints.len())
                    .map(|j| match j.cmp(&driven) {
                        std::cmp::Ordering::Less => f(j),
                        std::cmp::Ordering::Equal => None,
                        std::cmp::Ordering::Greater => Some(0.0),
                    })
                    .collect()
            };
            before.push(row(&|j| {
                let joint = &robot.joints[j];
                Some(sign * joint.pulley_radius * joint.range)
            }));
            after.push(row(&|j| {
                let i = robot
                    .passings
                    .iter()
                    .position(|p| p.joint == j && p.cable == k)?;
                residuals[i].map(|r| if side == 0 { r.0 } else { r.1 })
            }));
        }
    }
    Coupling {
        joints: robot.joints.iter().map(|j| j.name.clone()).collect(),
        cables,
        before,
        after,
    }
}

/// The coupling angles of every driven joint from `c` (rows in `coupling`'s order).
pub fn angles(robot: &Robot, c: &Coupling) -> Vec<CouplingAngles> {
    robot
        .cables
        .iter()
        .enumerate()
        .map(|(k, &driven)| {
            let r = robot.joints[driven].pulley_radius;
            let deg = |mm: f64| (mm / r).to_degrees();
            // The larger magnitude of the pair's two cables at joint j.
            let worst = |m: &[Vec<Option<f64>>], j: usize| {
                m[2 * k][j]
                    .unwrap_or(0.0)
                    .abs()
                    .max(m[2 * k + 1][j].unwrap_or(0.0).abs())
            };
            let per_joint: Vec<(String, f64, f64)> = (0..driven)
                .map(|j| {
                    let name = robot.joints[j].name.clone();
                    (name, deg(worst(&c.before, j)), deg(worst(&c.after, j)))
                })
                .collect();
            CouplingAngles {
                joint: robot.joints[driven].name.clone(),
                pulley_radius: r,
                before_deg: per_joint.iter().map(|p| p.1).sum(),
                after_deg: per_joint.iter().map(|p| p.2).sum(),
                per_joint,
            }
        })
        .collect()
}
