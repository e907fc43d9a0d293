//! Findings: what a check found, how bad it is and where.
//!
//! Gives `Finding` (check, severity, message, location), `Severity`, `Check` and `Location`,
//! and the rank that orders findings in a `Validation` (severity, then check). Serialised into
//! report.json as they are; `Location::describe` words a location for messages and drawings.

use super::{norm_zero, opt_degrees, opt_point};
use crate::geom::Point2;
use crate::profile::outline::Section;
use serde::Serialize;
use std::cmp::Reverse;

/// How bad a finding is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Worth knowing; nothing to fix.
    Info,
    /// The part can be made but may not behave as designed.
    Warning,
    /// The outline fails a check; exports are refused unless forced.
    Error,
}

/// Which check made a finding; findings of one severity are listed in this order (the order the
/// checks run in).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Check {
    /// The round guides are wrapped the way the cable runs (a guide wrapped on the wrong side).
    Guides,
    /// The method found a contact point at every step.
    Solver,
    /// The exported polygon is simple and convex.
    Convexity,
    /// The independent rotation check of the length.
    Rotation,
    /// The cable touches only Arc AB and Arc BC.
    Contact,
    /// The pins stay clear of the turning part.
    PinClearance,
    /// The tightest bend of the cable.
    Curvature,
    /// Corners tighter than the cable's bend radius.
    Corners,
    /// The manufacturable part could not be made from the outline (added by the pipeline).
    Part,
}

impl Check {
    /// The name used in messages and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Check::Guides => "guides",
            Check::Solver => "solver",
            Check::Convexity => "convexity",
            Check::Rotation => "rotation",
            Check::Contact => "contact",
            Check::PinClearance => "pin_clearance",
            Check::Curvature => "curvature",
            Check::Corners => "corners",
            Check::Part => "part",
        }
    }
}

/// Where a finding is; every field is optional.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Location {
    /// Solver step n.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step: Option<usize>,
    /// Joint angle (radians; degrees in JSON).
    #[serde(
        rename = "angle_deg",
        skip_serializing_if = "Option::is_none",
        serialize_with = "opt_degrees"
    )]
    pub angle: Option<f64>,
    /// Index of the vertex in the exported polygon (0 = C, counter-clockwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vertex: Option<usize>,
    /// Section of the vertex.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part: Option<Section>,
    /// Body-frame point (mm).
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "opt_point")]
    pub point: Option<Point2>,
}

impl Location {
    /// At solver step `step`.
    pub fn at_step(step: usize) -> Self {
        Location {
            step: Some(step),
            ..Location::default()
        }
    }

    /// At joint angle `angle` (radians).
    pub fn at_angle(angle: f64) -> Self {
        Location {
            angle: Some(angle),
            ..Location::default()
        }
    }

    /// At polygon vertex `vertex` of `part`, at `point`.
    pub fn at_vertex(vertex: usize, part: Section, point: Point2) -> Self {
        Location {
            vertex: Some(vertex),
            part: Some(part),
            point: Some(point),
            ..Location::default()
        }
    }

    /// The location in words for messages and drawings ("step 12, 2.400°, Arc AB vertex 102").
    pub fn describe(&self) -> String {
        let mut words = Vec::new();
        if let Some(n) = self.step {
            words.push(format!("step {n}"));
        }
        if let Some(a) = self.angle {
            words.push(format!("{:.3}°", norm_zero(a.to_degrees())));
        }
        match (self.part, self.vertex) {
            (Some(part), Some(v)) => words.push(format!("{} vertex {v}", part.name())),
            (Some(part), None) => words.push(part.name().to_string()),
            (None, Some(v)) => words.push(format!("vertex {v}")),
            (None, None) => {}
        }
        if let Some(p) = self.point {
            words.push(format!("({:.3}, {:.3})", norm_zero(p.x), norm_zero(p.y)));
        }
        words.join(", ")
    }
}

/// One finding of one check.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finding {
    /// The check that made it.
    pub check: Check,
    /// How bad it is.
    pub severity: Severity,
    /// What was found, in words.
    pub message: String,
    /// Where it is.
    pub location: Location,
}

impl Finding {
    /// Where the finding is listed: by severity (errors first), then by check.
    pub(crate) fn rank(&self) -> (Reverse<Severity>, Check) {
        (Reverse(self.severity), self.check)
    }
}
