//! A prescribed cable law for a spool pulley (PHYSICS.md "Prescribed laws", restated in
//! docs/laws.md): what a `law:` spec becomes.
//!
//! The cable is anchored on the pulley, winds on its outline as the pulley turns clockwise by
//! θ, leaves it tangentially towards a fixed guide S and runs on to a linear extension spring.
//! The law is a torque target τ*(θ) ≥ 0 (N·mm) over 0 ≤ θ ≤ Θ; the spring stores its work, so
//! the extension is x(θ) = √(x0² + 2W(θ)/k) with W = ∫₀^θ τ* and x0 = T0/k, and the free line's
//! moment arm about O is p(θ) = τ*/(k·x). Plain data and these closed forms; no solving, no I/O.
//! Lengths in mm, forces in N, torques in N·mm, angles in radians.

use crate::geom::Pchip;
use crate::geom::Point2;
use crate::model::guide::Guide;

/// Standard gravity (m/s²): a mass in kg times it is a weight in N.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The torque the pulley must give, as a function of its turn θ.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// A link of `mass_kg` whose centre of mass is `arm_mm` from the joint axis, at `at` (rad)
    /// past the vertical when θ = 0: τ* = m·g·a·sin(θ + at).
    Gravity {
        /// The link's mass (kg).
        mass_kg: f64,
        /// Its centre of mass's distance from the joint axis (mm).
        arm_mm: f64,
        /// Its angle past the vertical at θ = 0 (rad).
        at: f64,
    },
    /// The same torque at every angle (N·mm).
    Constant {
        /// τ* (N·mm).
        torque_nmm: f64,
    },
    /// A torque–angle table, interpolated by the monotone cubic (`geom::Pchip`).
    Table(Pchip),
}

impl Target {
    /// τ*(θ) (N·mm).
    pub fn torque(&self, theta: f64) -> f64 {
        match self {
            Target::Gravity {
                mass_kg,
                arm_mm,
                at,
            } => mass_kg * STANDARD_GRAVITY * arm_mm * (theta + at).sin(),
            Target::Constant { torque_nmm } => *torque_nmm,
            Target::Table(t) => t.value(theta),
        }
    }

    /// W(θ) = ∫₀^θ τ* (N·mm, per radian: the work the spring stores), in closed form.
    pub fn work(&self, theta: f64) -> f64 {
        match self {
            Target::Gravity {
                mass_kg,
                arm_mm,
                at,
            } => mass_kg * STANDARD_GRAVITY * arm_mm * (at.cos() - (theta + at).cos()),
            Target::Constant { torque_nmm } => torque_nmm * theta,
            Target::Table(t) => t.integral(0.0, theta),
        }
    }
}

/// A linear extension spring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spring {
    /// Stiffness k (N/mm, > 0).
    pub stiffness: f64,
    /// Preload T0 at θ = 0 (N, ≥ 0).
    pub preload: f64,
}

/// The guide S the cable runs over from the pulley to the spring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideS {
    /// Its centre, fixed frame (mm).
    pub at: Point2,
    /// Its round guide (`None`: an eyelet, the cable's centre line passes through `at`). The
    /// far-side run is the one to the spring, its `travel` the direction it arrives at S.
    pub guide: Option<Guide>,
}

/// A spool pulley's law: everything its synthesis takes.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoolLaw {
    /// The pulley's turn Θ (rad, up to 300°: one layer of wraps).
    pub range: f64,
    /// The torque target.
    pub target: Target,
    /// The spring.
    pub spring: Spring,
    /// The guide S.
    pub guide: GuideS,
    /// Radius of the disc about O that the closed outline keeps round the shaft (mm): the
    /// outline is the wound part's hull with this disc.
    pub core_radius: f64,
    /// Steps over the range: the outline has one edge per step on its wound part.
    pub steps: usize,
}

/// The law at one angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringState {
    /// θ (rad).
    pub theta: f64,
    /// τ*(θ) (N·mm).
    pub torque: f64,
    /// The spring's extension x(θ) (mm).
    pub extension: f64,
    /// The cable's tension k·x (N).
    pub tension: f64,
    /// The free line's moment arm about O, p = τ*/(k·x) (mm).
    pub moment_arm: f64,
}

impl SpoolLaw {
    /// x0 = T0/k (mm).
    pub fn initial_extension(&self) -> f64 {
        self.spring.preload / self.spring.stiffness
    }

    /// The law at θ; `None` where the spring cannot store the work (x0² + 2W/k ≤ 0).
    pub fn at(&self, theta: f64) -> Option<SpringState> {
        let k = self.spring.stiffness;
        let x0 = self.initial_extension();
        let squared = x0 * x0 + 2.0 * self.target.work(theta) / k;
        if squared <= 0.0 {
            return None;
        }
        let extension = squared.sqrt();
        let torque = self.target.torque(theta);
        Some(SpringState {
            theta,
            torque,
            extension,
            tension: k * extension,
            moment_arm: torque / (k * extension),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// The closed-form work is the integral of the torque (Simpson's rule on 2 000 panels).
    #[test]
    fn work_integrates_the_torque() {
        let table = Pchip::new(&[-0.1, 0.5, 1.2, 2.2], &[100.0, 300.0, 350.0, 900.0]).unwrap();
        for target in [
            Target::Gravity {
                mass_kg: 0.5,
                arm_mm: 150.0,
                at: 0.5,
            },
            Target::Constant { torque_nmm: 420.0 },
            Target::Table(table),
        ] {
            let theta = 2.0;
            let n = 2000;
            let h = theta / n as f64;
            let simpson: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * target.torque(i as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0;
            assert_near!(target.work(theta), simpson, 1e-8 * simpson.abs())
        }
    }

    /// ½k·x² − ½k·x0² is the work, and τ* = T·p.
    #[test]
    fn the_spring_stores_the_work() {
        let law = SpoolLaw {
            range: 2.0,
            target: Target::Gravity {
                mass_kg: 0.5,
                arm_mm: 150.0,
                at: 0.5,
            },
            spring: Spring {
                stiffness: 0.8,
                preload: 5.0,
            },
            guide: GuideS {
                at: Point2::new(0.0, 80.0),
                guide: None,
            },
            core_radius: 5.0,
            steps: 100,
        };
        let p = law.at(1.3).unwrap();
        let x0 = law.initial_extension();
        assert_near!(
            0.5 * 0.8 * (p.extension * p.extension - x0 * x0),
            law.target.work(1.3),
            1e-9
        );
        assert_near!(p.tension * p.moment_arm, p.torque, 1e-9);
    }
}
