//! Checks on a finished profile and its closed outline: `Profile` + `Outline` + `Limits` →
//! `Validation` (data, not `Err`).
//!
//! Every check reports all its findings, each with a severity, a message and a location. An
//! outline without error findings is simple and convex, carries the cable only on Arc AB and
//! Arc BC, clears the pins and bends the cable no tighter than allowed, so every exporter
//! succeeds on it. The checks:
//! - `guides`: the round guides are wrapped the way the cable turns (`rotation.rs` finds a
//!   guide whose wrap would be negative at every angle: wrapped on the wrong side);
//! - `solver`: the method found a contact point at every step;
//! - `convexity` (`convexity.rs`): the closed polygon as exported is simple and convex;
//! - `rotation` (`rotation.rs`, on the convex hull of `hull.rs`): the independent length check,
//!   which rotates that polygon and lays the real cable at every sub-step, against the method's
//!   running e_t;
//! - `contact` (`contact.rs`): at every checked angle the cable touches only Arc AB on the F
//!   side and Arc BC on the E side;
//! - `pin_clearance` (`clearance.rs`): the pins stay clear of the turning part;
//! - `curvature` (`curvature.rs`): the smallest radius of curvature the cable is bent around;
//! - `corners` (`corners.rs`): corners tighter than the cable's bend radius where the cable
//!   touches them, and the true error of the outline rounded to that radius.
//!
//! Layout: `finding.rs` holds the findings (`Finding`, `Severity`, `Check`, `Location`); this
//! file the `Limits` they are measured against, the `Validation` that keeps them in order (`push`, the one
//! way findings are added) and the entry points: `run` for any outline, `run_sharp` for a sharp
//! outline whose rounding (`round_to_bend`) the caller made once, `run_rounded` for an outline
//! rounded from a sharp one. `reported.rs` picks the error figures a design reports (the step
//! record's or the rotation check's). Each check lives in its own file and gives its findings
//! and figures; none edits another's. `causes.rs` groups the findings by cause for the printed
//! text (repeats counted, findings that follow from an earlier error set aside).

pub mod causes;
mod clearance;
mod contact;
mod convexity;
mod corners;
mod curvature;
mod finding;
pub mod pair_clearance;
mod reported;
pub(crate) mod rotation;

pub use clearance::PinClearance;
pub use corners::{CORNER_DEPTH, Corner, CornerFigures, round_to_bend};
pub use curvature::{Curvature, Region};
pub use finding::{Check, Finding, Location, Severity};
pub use reported::{FigureSource, Reported};
pub use rotation::RotationCheck;

use crate::geom::format::{as_degrees, norm_zero};
use crate::geom::{Contour, Point2};
use crate::model::PartParams;
use crate::profile::Profile;
use crate::profile::outline::{Outline, Section};
use crate::profile::rounding::{Rounded, RoundingError};
use serde::{Serialize, Serializer};

/// What the checks are measured against (mm).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Half the cable diameter.
    pub cable_radius: f64,
    /// Required gap between the pin's cable and the part, beyond the cable radius.
    pub clearance: f64,
    /// The cable's smallest allowed bend radius.
    pub min_bend_radius: f64,
    /// Sagitta tolerance of true arcs in the exported polygon (as the DXF exporter gets it).
    pub chord_tolerance: f64,
    /// Rotation-check angles per solver step (at least 10: the check's step is ≤ Δθ/10).
    pub substeps: usize,
    /// Arc length on each side of a vertex over which the radius of curvature is measured.
    pub curvature_span: f64,
}

impl Limits {
    /// The limits of the spec's `part:` section: its cable, pins, clearance and chord tolerance,
    /// with the checks' own sampling (`substeps`, `curvature_span`).
    pub fn from_part(part: &PartParams) -> Self {
        Limits {
            cable_radius: part.cable_radius(),
            clearance: part.clearance,
            min_bend_radius: part.cable_min_bend_radius,
            chord_tolerance: part.chord_tolerance,
            substeps: 10,
            curvature_span: 1.0,
        }
    }
}

impl Default for Limits {
    /// The limits of the default part (`PartParams::default`).
    fn default() -> Self {
        Limits::from_part(&PartParams::default())
    }
}

/// The numbers behind the findings, for reports and drawings.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figures {
    /// Vertices of the exported polygon.
    pub vertices: usize,
    /// Chord tolerance the polygon was made with (mm).
    pub chord_tolerance: f64,
    /// Simple and convex.
    pub convex: bool,
    /// Smallest and largest turning angle at a vertex (degrees; > 0 turns left).
    pub min_turn_deg: f64,
    /// Largest turning angle at a vertex (degrees).
    pub max_turn_deg: f64,
    /// How close each pin comes to the part.
    pub pins: Vec<PinClearance>,
    /// Smallest radius of curvature per cable part (Arc BC, Arc AB and across B).
    pub curvature: Vec<Curvature>,
    /// Checked angles at which the cable touched something other than its own parts.
    pub contact_violations: usize,
    /// Corners tighter than the bend radius and the error of the outline rounded to it.
    pub corners: CornerFigures,
}

/// Everything the validator found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Validation {
    /// The limits the checks measured against.
    pub limits: Limits,
    /// Sorted by severity (errors first), then check; within one check in the order it made
    /// them. Added through `push` only.
    findings: Vec<Finding>,
    /// The rotation check, the source of the true error figures.
    pub rotation: RotationCheck,
    /// The numbers behind the findings.
    pub figures: Figures,
}

impl Validation {
    /// The findings, errors first (see `push` for the order).
    pub fn findings(&self) -> &[Finding] {
        &self.findings
    }

    /// Adds `finding` in its place: after every finding of a higher severity, and after those of
    /// its severity whose check comes before its own or is its own.
    pub fn push(&mut self, finding: Finding) {
        let rank = finding.rank();
        let at = self.findings.partition_point(|f| f.rank() <= rank);
        self.findings.insert(at, finding);
    }

    /// Pushes every finding of `findings`, in order.
    pub fn extend(&mut self, findings: impl IntoIterator<Item = Finding>) {
        for finding in findings {
            self.push(finding);
        }
    }

    /// No error findings: every exporter succeeds.
    pub fn passed(&self) -> bool {
        self.count(Severity::Error) == 0
    }

    /// How many findings have `severity`.
    pub fn count(&self, severity: Severity) -> usize {
        self.findings
            .iter()
            .filter(|f| f.severity == severity)
            .count()
    }

    /// The findings of at least `severity`.
    pub fn at_least(&self, severity: Severity) -> impl Iterator<Item = &Finding> {
        self.findings.iter().filter(move |f| f.severity >= severity)
    }
}

/// Runs every check on `profile` and its closed `outline`. A sharp outline is rounded here for
/// the corner check; the corners of a rounded one are not measured (they are those of the outline
/// it was rounded from: `run_rounded`).
pub fn run(profile: &Profile, outline: &Outline, limits: &Limits) -> Validation {
    let poly = outline.contour.flatten(limits.chord_tolerance);
    match outline.rounded_to {
        None => {
            let rounding = round_to_bend(&poly, limits);
            checks(profile, outline, &poly, Some(&rounding), limits)
        }
        Some(_) => checks(profile, outline, &poly, None, limits),
    }
}

/// Runs every check on a sharp `outline` whose rounding to the bend radius the caller made
/// (`round_to_bend` of its polygon at `limits.chord_tolerance`), so that it is made once for
/// the corner check and for an export of the rounded outline.
pub fn run_sharp(
    profile: &Profile,
    outline: &Outline,
    poly: &Contour<Section>,
    rounding: &Result<Rounded, RoundingError>,
    limits: &Limits,
) -> Validation {
    debug_assert!(
        outline.rounded_to.is_none(),
        "run_sharp takes a sharp outline"
    );
    checks(profile, outline, poly, Some(rounding), limits)
}

/// Runs every check on an outline `rounded` from a sharp one whose corner figures are
/// `sharp_corners`: those stay the figures of the corners (what the rounding changed), marked as
/// applied.
pub fn run_rounded(
    profile: &Profile,
    rounded: &Outline,
    poly: &Contour<Section>,
    sharp_corners: CornerFigures,
    limits: &Limits,
) -> Validation {
    debug_assert!(
        rounded.rounded_to.is_some(),
        "run_rounded takes a rounded outline"
    );
    let mut validation = checks(profile, rounded, poly, None, limits);
    validation.figures.corners = CornerFigures {
        applied: true,
        ..sharp_corners
    };
    validation
}

/// The checks on `poly`, the polygon of `outline`; the corner check runs when the outline's
/// `rounding` is given.
fn checks(
    profile: &Profile,
    outline: &Outline,
    poly: &Contour<Section>,
    rounding: Option<&Result<Rounded, RoundingError>>,
    limits: &Limits,
) -> Validation {
    let shape = convexity::check(poly);
    let sweep = rotation::sweep_of(poly, profile, limits.substeps.max(10));
    let rotation = rotation::check(&sweep, profile);
    // The step record describes the outline only when the method's own outline is exported.
    let other_record = if outline.rounded_to.is_some() {
        Some("the method's running e_t (of its sharp outline)")
    } else if !profile.design.guides.are_points()
        && profile.options.method == crate::model::Method::Paper
    {
        Some("the paper method's running e_t (which takes the pins as points)")
    } else if profile.options.method == crate::model::Method::Envelope {
        Some("the design law's predicted e_t")
    } else {
        None
    };
    let rotation_findings = rotation::findings(
        &rotation,
        profile.steps.len(),
        other_record,
        &profile.design.guides,
    );
    let contact = contact::check(poly, &sweep);
    let pins = clearance::check(poly, profile, limits);
    let curvature = curvature::check(poly, limits);
    let corners = match rounding {
        Some(rounding) => {
            corners::check(poly, rounding, &sweep, profile, rotation.peak.error, limits)
        }
        None => corners::CornerCheck::default(),
    };
    let pin_findings: Vec<Finding> = pins.iter().map(PinClearance::finding).collect();
    let mut validation = Validation {
        limits: *limits,
        findings: Vec::new(),
        rotation,
        figures: Figures {
            vertices: poly.len(),
            chord_tolerance: limits.chord_tolerance,
            convex: shape.convex,
            min_turn_deg: shape.min_turn.to_degrees(),
            max_turn_deg: shape.max_turn.to_degrees(),
            pins,
            curvature: curvature.per_part,
            contact_violations: contact.violations,
            corners: corners.figures,
        },
    };
    validation.extend(solver_findings(profile));
    validation.extend(shape.findings);
    validation.extend(rotation_findings);
    validation.extend(contact.findings);
    validation.extend(pin_findings);
    validation.extend(curvature.findings);
    validation.extend(corners.findings);
    validation
}

fn solver_findings(profile: &Profile) -> Vec<Finding> {
    match profile.summary.failure {
        Some(failure) => vec![Finding {
            check: Check::Solver,
            severity: Severity::Error,
            message: format!(
                "the set is unsatisfied at step {}: {}; Arc AB stops after {} of {} points",
                failure.step,
                failure.reason.describe(),
                profile.arc_ab.len(),
                profile.options.steps
            ),
            location: Location::at_step(failure.step),
        }],
        None => Vec::new(),
    }
}

fn opt_degrees<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(v) => as_degrees(v, s),
        None => s.serialize_none(),
    }
}

fn opt_point<S: Serializer>(v: &Option<Point2>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(p) => [norm_zero(p.x), norm_zero(p.y)].serialize(s),
        None => s.serialize_none(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Arc;
    use crate::model::{Design, SolverOptions};
    use crate::profile::{self, outline};

    /// A hand-made outline: quarter-circle Arc BC of radius 30, Arc AB given, Line DA, Arc CD.
    pub(crate) fn hand_made(arc_ab: Vec<Point2>) -> Outline {
        let arc_bc: Vec<Point2> = (0..=30)
            .map(|k| {
                let a = k as f64 * std::f64::consts::FRAC_PI_2 / 30.0;
                Point2::new(30.0 * a.cos(), 30.0 * a.sin())
            })
            .map(|p| {
                if p.x.abs() < 1e-12 {
                    Point2::new(0.0, p.y)
                } else {
                    p
                }
            })
            .collect();
        let (b, c) = (arc_bc[30], arc_bc[0]);
        let a = arc_ab[arc_ab.len() - 1];
        let d = Point2::new(0.0, -30.0);
        let mut contour = Contour::default();
        for &p in &arc_bc[..30] {
            contour.push(p, 0.0, Section::ArcBc);
        }
        for &p in std::iter::once(&b).chain(&arc_ab[..arc_ab.len() - 1]) {
            contour.push(p, 0.0, Section::ArcAb);
        }
        contour.push(a, 0.0, Section::LineDa);
        let arc_cd = Arc::new(Point2::origin(), d, c, true);
        contour.push(d, arc_cd.bulge(), Section::ArcCd);
        Outline {
            contour,
            rounded_to: None,
        }
    }

    use crate::profile::paper_optimum_at as paper;

    #[test]
    fn paper_optimum_passes() {
        for steps in [90, 450] {
            let p = paper(steps);
            let v = run(&p, &outline::close(&p), &Limits::default());
            let errors: Vec<_> = v.at_least(Severity::Warning).collect();
            // The one warning: the corner at B, where Arc AB starts at an angle to Arc BC.
            assert_eq!(errors.len(), 1, "N = {steps}: {errors:#?}");
            assert_eq!(errors[0].check, Check::Corners);
            assert!(errors[0].message.starts_with("corner at B"), "{errors:#?}");
            assert!(v.figures.convex);
            assert_eq!(v.figures.contact_violations, 0);
        }
    }

    /// Point pins get a note on how far the cable's direction turns there; with round guides
    /// the wraps are modelled and the note gives their ranges instead.
    #[test]
    fn pin_swing_note_for_points_and_wrap_ranges_for_guides() {
        let p = paper(450);
        let o = outline::close(&p);
        let about = |v: &Validation| {
            v.findings()
                .iter()
                .find(|f| f.message.contains("cable's direction turns"))
                .cloned()
                .expect("a pin swing finding")
        };
        let points = run(&p, &o, &Limits::default());
        assert_eq!(about(&points).severity, Severity::Info);
        assert!(about(&points).message.contains("(eyelets)"));
        let mut guided = p.clone();
        guided.design.guides = crate::model::guide::Guides {
            f: Some(crate::model::guide::Guide {
                diameter: 0.0,
                wrap_radius: 0.5,
                sense: crate::model::guide::Sense::Ccw,
                travel: 0.0,
            }),
            e: None,
        };
        let v = run(&guided, &o, &Limits::default());
        let note = about(&v);
        assert_eq!(note.severity, Severity::Info);
        assert!(note.message.contains("guide F"), "{}", note.message);
        assert!(
            note.message.contains("guide E — (a point)"),
            "{}",
            note.message
        );
        let wraps = v.rotation.wraps.expect("wraps with a guide");
        assert!(wraps.guide_f.expect("guide F").min > 0.0);
        assert!(wraps.lift_off.is_empty());
    }

    /// The limits follow every field of the part they are made from.
    #[test]
    fn limits_follow_the_part() {
        let part = PartParams {
            cable_diameter: 1.6,
            cable_min_bend_radius: 3.5,
            clearance: 0.25,
            chord_tolerance: 0.002,
            ..PartParams::default()
        };
        let limits = Limits::from_part(&part);
        assert_eq!(limits.cable_radius, 0.8);
        assert_eq!(limits.min_bend_radius, 3.5);
        assert_eq!(limits.clearance, 0.25);
        assert_eq!(limits.chord_tolerance, 0.002);
    }

    /// `push` keeps the findings in order whatever order they come in, and a finding of the
    /// same rank goes after those already there.
    #[test]
    fn push_keeps_findings_in_order() {
        let p = paper(90);
        let mut v = run(&p, &outline::close(&p), &Limits::default());
        let finding = |check, severity, message: &str| Finding {
            check,
            severity,
            message: message.to_string(),
            location: Location::default(),
        };
        v.push(finding(Check::Part, Severity::Error, "part"));
        v.push(finding(Check::Convexity, Severity::Error, "first"));
        v.push(finding(Check::Solver, Severity::Info, "solver"));
        v.push(finding(Check::Convexity, Severity::Error, "second"));
        let ranks: Vec<_> = v.findings().iter().map(Finding::rank).collect();
        assert!(ranks.windows(2).all(|w| w[0] <= w[1]), "{ranks:?}");
        let messages: Vec<&str> = v.findings()[..3].iter().map(|f| &f.message[..]).collect();
        assert_eq!(messages, ["first", "second", "part"]);
        let infos = v
            .at_least(Severity::Info)
            .filter(|f| f.severity == Severity::Info);
        assert_eq!(infos.map(|f| f.check).next(), Some(Check::Solver));
    }

    #[test]
    fn unsatisfied_set_is_an_error() {
        let design = Design {
            dc: -0.2,
            ..Design::paper_optimum()
        };
        let p = profile::solve(&design, &SolverOptions::default());
        let v = run(&p, &outline::close(&p), &Limits::default());
        assert!(!v.passed());
        assert_eq!(v.findings()[0].check, Check::Solver);
        assert_eq!(v.findings()[0].location.step, Some(1));
    }

    #[test]
    fn serialises_with_degrees() {
        let p = paper(90);
        let v = run(&p, &outline::close(&p), &Limits::default());
        let json = serde_json::to_value(&v).expect("serialisable");
        let last = &json["rotation"]["curve"][900];
        assert!((last["angle_deg"].as_f64().expect("number") - 90.0).abs() < 1e-9);
        assert!(json["findings"][0]["check"].is_string());
    }
}
