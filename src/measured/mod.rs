//! From the bench back to the model: logs of a built part's runs against the spec's prediction,
//! and the physical deviations that explain the difference.
//!
//! Takes a design's exact cable-length model (`tolerance::RigModel`, the rotation check's wrap
//! model with movable pins, offset outline and changed r1) and bench logs (`log`: CSV, one file
//! per run); gives the paper's statistics of measured and predicted error (`stats`), a least-
//! squares fit of deviations with standard errors and identifiability (`fit`), synthetic logs
//! of a deviated rig with seeded noise (`simulate`), the drawing (`svg`) and `measured.json`
//! (`json`).
//!
//! Conventions (fixed for everyone who writes logs or reads fits):
//! - `length_mm` is the cable length change from the first row of the first run (the wire
//!   encoder's reading = the compensation error); `upper_joint_deg` the driven joint's turn from
//!   its first row, Δ / r_upper (positive when the cable lengthens).
//! - The pulley's angle is `joint + phase` on rows with direction +1 and `joint + phase +
//!   backlash` on rows with direction −1, except within the backlash of the turning point (the
//!   first row of a −1 segment), where the pulley has not moved yet: min(joint + phase + b,
//!   turn + phase) (PHYSICS.md: min(θ + b, Θ)). Degrees, clockwise positive like θ.
//! - A pin offset is where the real pin is minus where the spec puts it.
//!
//! This file: the deviations (`FitParam`, `Params`), the samples of a log (`Sample`, `Log`) and the
//! forward model (`Rig::predict`) that the simulator and the fit share.

pub mod compare;
pub mod fit;
pub mod log;
pub mod simulate;
pub mod stats;

use crate::analysis::Analysis;
use crate::geom::{Point2, Vec2};
use crate::tolerance::{Deviation, Model, RigModel};
use std::path::PathBuf;

/// One physical deviation the fit can estimate (and the simulator can apply).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FitParam {
    /// Pin F's x offset (mm).
    PinFDx,
    /// Pin F's y offset (mm).
    PinFDy,
    /// Pin E's x offset (mm).
    PinEDx,
    /// Pin E's y offset (mm).
    PinEDy,
    /// Uniform outline offset, + outward (kerf, print) (mm).
    OutlineOffset,
    /// Joint pulley radius change (mm).
    PulleyRadius,
    /// Pulley angle minus joint angle (degrees).
    Phase,
    /// The drive's backlash (degrees).
    Backlash,
    /// A constant offset of the length reading (mm).
    LengthOffset,
    /// A term linear in the joint angle (cable stretch under a changing load) (mm per degree).
    Linear,
}

/// How many deviations there are.
pub const PARAMS: usize = 10;

impl FitParam {
    /// Every deviation, in the order of `measured.json`'s `fit`.
    pub const ALL: [FitParam; PARAMS] = [
        FitParam::PinFDx,
        FitParam::PinFDy,
        FitParam::PinEDx,
        FitParam::PinEDy,
        FitParam::OutlineOffset,
        FitParam::PulleyRadius,
        FitParam::Phase,
        FitParam::Backlash,
        FitParam::LengthOffset,
        FitParam::Linear,
    ];

    /// Its key in `measured.json`.
    pub fn key(self) -> &'static str {
        match self {
            FitParam::PinFDx => "pin_f_dx",
            FitParam::PinFDy => "pin_f_dy",
            FitParam::PinEDx => "pin_e_dx",
            FitParam::PinEDy => "pin_e_dy",
            FitParam::OutlineOffset => "outline_offset",
            FitParam::PulleyRadius => "pulley_radius_delta",
            FitParam::Phase => "phase_deg",
            FitParam::Backlash => "backlash_deg",
            FitParam::LengthOffset => "length_offset",
            FitParam::Linear => "linear_mm_per_deg",
        }
    }

    /// Its name on the command line (`--fit`, `--perturb`).
    pub fn name(self) -> &'static str {
        match self {
            FitParam::PulleyRadius => "pulley_radius",
            FitParam::Phase => "phase",
            FitParam::Backlash => "backlash",
            FitParam::Linear => "linear",
            other => other.key(),
        }
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        match self {
            FitParam::Phase | FitParam::Backlash => "°",
            FitParam::Linear => "mm/°",
            _ => "mm",
        }
    }

    /// The largest deviation `simulate-run --perturb` takes (in its unit): 100 mm, 180°, 1 mm
    /// per degree; past these the rig is no longer the spec's.
    pub fn perturb_limit(self) -> f64 {
        match self {
            FitParam::Phase | FitParam::Backlash => 180.0,
            FitParam::Linear => 1.0,
            _ => 100.0,
        }
    }

    /// The finite-difference step of its sensitivity (in its unit): small against the
    /// deviations of interest, large against the model's rounding (lengths to ~1e-12 mm).
    pub fn step(self) -> f64 {
        match self {
            FitParam::Phase | FitParam::Backlash => 0.01,
            FitParam::Linear => 1e-4,
            _ => 0.01,
        }
    }

    /// The parameters a command-line name stands for: `pin_f` and `pin_e` are both coordinates;
    /// every parameter also answers to its `measured.json` key.
    pub fn parse_name(name: &str) -> Option<Vec<FitParam>> {
        match name {
            "pin_f" => Some(vec![FitParam::PinFDx, FitParam::PinFDy]),
            "pin_e" => Some(vec![FitParam::PinEDx, FitParam::PinEDy]),
            "outline" => Some(vec![FitParam::OutlineOffset]),
            _ => FitParam::ALL
                .into_iter()
                .find(|p| p.name() == name || p.key() == name)
                .map(|p| vec![p]),
        }
    }

    /// The names `parse_name` takes, for messages.
    pub fn names() -> String {
        "pin_f, pin_e, pin_f_dx, pin_f_dy, pin_e_dx, pin_e_dy, outline_offset, pulley_radius, \
         phase, backlash, length_offset, linear"
            .to_string()
    }
}

/// A value for every deviation, in its unit (mm, degrees, mm per degree).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params(pub [f64; PARAMS]);

impl Params {
    /// The value of `p`.
    pub fn get(&self, p: FitParam) -> f64 {
        self.0[p as usize]
    }

    /// Sets the value of `p`.
    pub fn set(&mut self, p: FitParam, v: f64) {
        self.0[p as usize] = v;
    }

    /// The geometric part as the tolerance model's deviation (radians inside).
    pub fn deviation(&self) -> Deviation {
        Deviation {
            pin_f: Vec2::new(self.get(FitParam::PinFDx), self.get(FitParam::PinFDy)),
            pin_e: Vec2::new(self.get(FitParam::PinEDx), self.get(FitParam::PinEDy)),
            outline: self.get(FitParam::OutlineOffset),
            phase: self.get(FitParam::Phase).to_radians(),
            pulley_radius: self.get(FitParam::PulleyRadius),
            cable_diameter: 0.0,
        }
    }
}

/// Which way the joint turns on a row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Joint angle increasing (+1).
    Forward,
    /// Joint angle decreasing (−1): the pulley lags by the backlash.
    Back,
}

/// One row of a log.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The joint angle (radians).
    pub joint: f64,
    /// Which way the joint turns.
    pub direction: Direction,
    /// The joint angle where this row's direction began (radians): the turning point.
    pub turn: f64,
    /// The cable length change (mm), when logged.
    pub length: Option<f64>,
    /// The upper joint's turn (radians), when logged.
    pub upper: Option<f64>,
    /// The row's line in its file (from 1).
    pub line: usize,
}

/// One bench run (one file).
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The file it was read from (or the simulator's name for it).
    pub file: PathBuf,
    /// Its rows in file order.
    pub samples: Vec<Sample>,
}

/// Every run of one comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Log {
    /// The runs in command-line order; the first row of the first run is the reference.
    pub runs: Vec<Run>,
}

impl Log {
    /// Every sample, run after run.
    pub fn samples(&self) -> impl Iterator<Item = &Sample> {
        self.runs.iter().flat_map(|r| r.samples.iter())
    }

    /// The reference row (the first row of the first run).
    pub fn reference(&self) -> Option<&Sample> {
        self.samples().next()
    }
}

/// A design's rig as the fit and the simulator see it: the exact cable-length model, the joint
/// pulley radius and the upper pulley radius.
pub struct Rig {
    /// The exact cable-length model of the exported outline.
    pub model: RigModel,
    /// r1 (mm).
    pub r1: f64,
    /// The belt ratio k: the pulley turns k·θ while the joint turns θ.
    pub ratio: f64,
    /// The upper joint's pulley radius (mm), for the coupling angle.
    pub upper_radius: f64,
    /// The spec's pin F centre (mm).
    pub pin_f: Point2,
    /// The spec's pin E centre (mm).
    pub pin_e: Point2,
}

/// Check angles per solver step of the rig model (its own angle list is not used here: the
/// fit and the simulator ask for the logged angles).
const ANGLES_PER_STEP: usize = 1;

/// Why a spec has no rig to compare with.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RigError {
    /// The solver could not satisfy the spec.
    #[error("the design is unsatisfied; there is no part to compare with")]
    Unsatisfied,
}

impl Rig {
    /// The rig of an analysed spec: its exported outline, pins and joint pulleys.
    pub fn of(a: &Analysis) -> Result<Rig, RigError> {
        if !a.profile.satisfied() {
            return Err(RigError::Unsatisfied);
        }
        let poly = &a.polygon;
        let design = &a.spec.design;
        Ok(Rig {
            model: RigModel::new(&poly.points, design, a.spec.solver.steps, ANGLES_PER_STEP),
            r1: design.r1,
            ratio: design.ratio,
            upper_radius: a.spec.upper_pulley_radius,
            pin_f: design.f,
            pin_e: design.e,
        })
    }

    /// The pulley angle (radians) of a row for the rig deviated by `p`: k·joint + phase going
    /// forward, k·joint + phase + backlash coming back, held at the turning point until the
    /// backlash is taken up (k the belt ratio; phase and backlash are the pulley's angles).
    pub fn pulley_angle(&self, s: &Sample, p: &Params) -> f64 {
        let phase = p.get(FitParam::Phase).to_radians();
        let (joint, turn) = if self.ratio == 1.0 {
            (s.joint, s.turn)
        } else {
            (self.ratio * s.joint, self.ratio * s.turn)
        };
        match s.direction {
            Direction::Forward => joint + phase,
            Direction::Back => {
                (joint + phase + p.get(FitParam::Backlash).to_radians()).min(turn + phase)
            }
        }
    }

    /// The length reading the rig deviated by `p` gives at every sample, measured from
    /// `reference` (mm): L(ψ) − L(ψ_ref) + (r1 + δr1)·(θ − θ_ref) + offset + linear·(θ − θ_ref)°.
    /// `None` when the deviated rig has no cable path at some row.
    pub fn predict(&self, samples: &[Sample], reference: &Sample, p: &Params) -> Option<Vec<f64>> {
        let mut angles: Vec<f64> = samples.iter().map(|s| self.pulley_angle(s, p)).collect();
        angles.push(self.pulley_angle(reference, p));
        let lengths = self.model.lengths(&p.deviation(), &angles)?;
        let base = lengths[samples.len()];
        let r1 = self.r1 + p.get(FitParam::PulleyRadius);
        let (offset, linear) = (p.get(FitParam::LengthOffset), p.get(FitParam::Linear));
        Some(
            samples
                .iter()
                .zip(&lengths)
                .map(|(s, l)| {
                    let turned = s.joint - reference.joint;
                    l - base + r1 * turned + offset + linear * turned.to_degrees()
                })
                .collect(),
        )
    }

    /// The observation of a row in mm: the length reading, or else the upper joint's turn times
    /// the upper pulley radius.
    pub fn observed(&self, s: &Sample) -> Option<f64> {
        s.length.or(s.upper.map(|u| u * self.upper_radius))
    }
}
