//! Prescribed cable laws: spool pulleys whose cable, wound on the outline and led to a spring
//! over a guide S, gives a prescribed torque (gravity compensation, constant torque, a
//! torque–angle table). PHYSICS.md "Prescribed laws"; docs/laws.md.
//!
//! Takes a `model::law::SpoolLaw`; gives a `SpoolAnalysis`: the outline synthesised from the law
//! (`synthesis`: the envelope of the prescribed free lines, closed round a core disc), and the
//! independent rotation check of that outline as exported (`check`: the real cable laid on the
//! polygon, its length, tension and torque against the target). A law that cannot be built
//! gives the `SpoolError` of the first step whose constraint fails.

pub mod check;
pub mod synthesis;

pub use check::{SpoolCheck, WindSample};
pub use synthesis::{FreeLine, Spool};

use crate::model::law::SpoolLaw;
use thiserror::Error;

/// Chord tolerance of the core disc's arc in the closed outline (mm): the part's default.
pub const CHORD_TOLERANCE: f64 = 0.005;

/// Check angles per solver step (Δθ/4: between the steps the polygon's vertices carry the
/// cable, and that is where the torque departs from the law).
pub const CHECK_ANGLES_PER_STEP: usize = 4;

/// Why a law gives no pulley, at the first step that fails. Every `theta` is the pulley's turn
/// where it fails (rad).
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum SpoolError {
    /// The spring's extension would be imaginary.
    #[error(
        "the spring cannot store the target's work at θ = {:.3}°: x0² + 2·W(θ)/k ≤ 0 (more preload, or a torque target that does not give back more than the preload stores)",
        .theta.to_degrees()
    )]
    Energy {
        /// Where.
        theta: f64,
    },
    /// The target asks the cable to push.
    #[error(
        "the target torque at θ = {:.3}° is {torque:.6} N·mm: a cable can only pull, so the target must stay above 0 over the range",
        .theta.to_degrees()
    )]
    NoTorque {
        /// Where.
        theta: f64,
        /// τ* there (N·mm).
        torque: f64,
    },
    /// No line tangent to S has the moment arm the law asks.
    #[error(
        "guide S is {distance:.3} mm from O, too close for the moment arm {moment_arm:.3} mm the law asks at θ = {:.3}°: move S farther from O, or use a stiffer spring",
        .theta.to_degrees()
    )]
    GuideTooClose {
        /// Where.
        theta: f64,
        /// The law's moment arm (mm).
        moment_arm: f64,
        /// S's distance from O (mm).
        distance: f64,
    },
    /// The free line's normal turns backwards from one step to the next.
    #[error(
        "the free line turns backwards at θ = {:.3}° (by {:.6}°): the law's moment arm falls faster than S turns round the pulley, which no convex outline can give",
        .theta.to_degrees(), .turn.to_degrees()
    )]
    TurnsBack {
        /// Where.
        theta: f64,
        /// The normal's turn over the step (rad, ≤ 0).
        turn: f64,
    },
    /// The wound part would wrap the pulley more than once.
    #[error(
        "the wound part would turn by {:.1}°, more than one turn: the cable would meet its own wraps (shorten the range)",
        .turn.to_degrees()
    )]
    MoreThanATurn {
        /// The normal's whole turn (rad).
        turn: f64,
    },
    /// A line keeps no edge of the chain.
    #[error(
        "the law asks for a concave outline at θ = {:.3}° (the line's edge is {edge:.6} mm long): its radius of curvature is negative there",
        .theta.to_degrees()
    )]
    Concave {
        /// Where.
        theta: f64,
        /// The edge's signed length (mm).
        edge: f64,
    },
    /// The core disc crosses a free line.
    #[error(
        "core_radius {core_radius:.3} mm reaches the free line at θ = {:.3}°, whose moment arm is {moment_arm:.3} mm: lower core_radius below it, or move S (a larger moment arm)",
        .theta.to_degrees()
    )]
    CoreTooLarge {
        /// Where the moment arm is least.
        theta: f64,
        /// That moment arm (mm).
        moment_arm: f64,
        /// The core's radius (mm).
        core_radius: f64,
    },
    /// Part of the outline lies across a free line.
    #[error(
        "the outline reaches {by:.3} mm across the free line at θ = {:.3}° (at ({:.3}, {:.3}) mm): the cable would bear there instead of on its wound part; a wound part that turns this far must not spiral so steeply (a stiffer spring or more preload keeps the moment arm steadier)",
        .theta.to_degrees(), .at[0], .at[1]
    )]
    Crossed {
        /// The free line's θ.
        theta: f64,
        /// How far across (mm).
        by: f64,
        /// The vertex farthest across (mm).
        at: [f64; 2],
    },
    /// The anchor fell off the hull: an invariant of the synthesis.
    #[error("the anchor is not a vertex of the outline's hull")]
    AnchorLost,
    /// The check finds no free line.
    #[error(
        "no free line from guide S to the outline at θ = {:.3}°: S is inside the outline or its circle reaches it",
        .theta.to_degrees()
    )]
    NoTangent {
        /// Where.
        theta: f64,
    },
}

/// A spool law, its outline and the check of that outline.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoolAnalysis {
    /// The law that was run.
    pub law: SpoolLaw,
    /// Its outline.
    pub spool: Spool,
    /// The rotation check of the outline as exported.
    pub check: SpoolCheck,
}

impl SpoolAnalysis {
    /// The outline's largest distance from O (mm).
    pub fn overall_radius(&self) -> f64 {
        (self.spool.polygon.iter()).fold(0.0, |m, p| m.max(p.coords.norm()))
    }
}

/// Synthesises `law`'s outline (core disc and closure at `chord_tolerance`, mm) and checks it.
pub fn analyse(law: SpoolLaw, chord_tolerance: f64) -> Result<SpoolAnalysis, SpoolError> {
    let spool = synthesis::synthesise(&law, chord_tolerance)?;
    let check = check::check(
        &spool.polygon,
        spool.anchor,
        spool.wound_length(),
        &law,
        CHECK_ANGLES_PER_STEP,
    )?;
    Ok(SpoolAnalysis { law, spool, check })
}

#[cfg(test)]
mod tests;
