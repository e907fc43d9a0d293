//! The whole pipeline for one spec: solve → close the outline → round it → validate → choose
//! the outline to export → make the part → render the outputs.
//!
//! Takes a validated `Spec`; gives an `Analysis` and, from it, the bytes of every requested
//! output file. Each step owns its result: the solver's `Profile` (its figures stay the
//! solver's), the rounding's `Result<Rounded, RoundingError>` (made once, measured by the corner
//! check and exported with `part.round_corners`), the `Validation` (findings added through
//! `Validation::push` only), the `Reported` error figures beside the solver's, and the part.
//! Nothing is written here: the caller writes the files (atomically) once all of them rendered,
//! so a failure leaves nothing half-made.
//!
//! Layout: `analyse` and its steps (`export_rounded`, `make_part`), then `Format` and `render`
//! with one renderer per format.

pub mod compare;
pub mod evaluate;
pub mod pair;
pub mod pair_transform;
pub mod spool;

use crate::check::{self, Check, Finding, Limits, Location, Reported, Severity, Validation};
use crate::geom::Contour;
use crate::part::{self, Part, Plates};
use crate::profile::outline::{self, Outline, Section};
use crate::profile::rounding::{Rounded, RoundingError};
use crate::profile::{self, Profile};
use crate::solid::{PrintSummary, Solid};
use crate::spec::Spec;
use crate::tolerance::Budget;
use compare::MethodComparison;

/// A solved and checked spec.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// The spec that was run.
    pub spec: Spec,
    /// The profile as the solver gave it (its step record and figures).
    pub profile: Profile,
    /// The outline as exported: sharp, or rounded with `part.round_corners`.
    pub outline: Outline,
    /// Its polygon at the part's chord tolerance: what the checks, the report, the drawing and
    /// the tolerance budget read.
    pub polygon: Contour<Section>,
    /// The error figures reported for the exported outline, and their source.
    pub reported: Reported,
    /// Validation findings, including the part's when it could not be made.
    pub validation: Validation,
    /// The manufacturable part (`None` when unsatisfied or when it could not be made).
    pub built: Option<BuiltPart>,
    /// Both methods on the same pins, each on its own sharp outline; `None` when the paper's
    /// method cannot take the design (an Arc BC span other than 90°).
    pub methods: Option<MethodComparison>,
    /// The tolerance budget, made the first time it is asked for (`Analysis::budget`) and kept,
    /// so the report, the drawing and the summary share one Monte Carlo.
    budget: std::sync::OnceLock<Option<Budget>>,
    /// Raised when no one waits for the outputs any more (`Analysis::stop_when`).
    stop: std::sync::OnceLock<Stop>,
}

/// A flag that work no one waits for any more checks: the server raises it when a client
/// leaves while its budget is made. Clones share the flag.
#[derive(Clone, Debug, Default)]
pub struct Stop(std::sync::Arc<std::sync::atomic::AtomicBool>);

impl Stop {
    /// Raises the flag.
    pub fn raise(&self) {
        self.0.store(true, std::sync::atomic::Ordering::Relaxed);
    }

    /// Whether it was raised.
    pub fn raised(&self) -> bool {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }
}

/// The part and what the exporters serialise: the 3D solid and the sheet plates.
#[derive(Clone, Debug)]
pub struct BuiltPart {
    /// The part: contours of every layer, hub and bore.
    pub part: Part,
    /// The 3D solid: its boundary (STEP) and that boundary's mesh (STL, 3MF).
    pub solid: Solid,
    /// The sheet plates (for DXF).
    pub plates: Plates,
    /// The solid as printed: its stack, placement and down-facing area (made once, for the
    /// report and the command's message).
    pub print: PrintSummary,
    /// The part's overall radius and bounding box (made once, for the report and `check`).
    pub extent: part::Extent,
}

impl BuiltPart {
    /// `part` with its solid, its plates (engraved with `name`), its print summary and extent.
    pub fn of(part: Part, name: &str) -> Result<BuiltPart, part::PartError> {
        let solid = crate::solid::solid(&part)?;
        let plates = part::plates(&part, name)?;
        let print = crate::solid::print::summary(&part, &solid.brep.stack, &solid.mesh);
        let extent = part.extent();
        Ok(BuiltPart {
            part,
            solid,
            plates,
            print,
            extent,
        })
    }
}

impl Analysis {
    /// True when the profile is satisfied and validation found no error.
    pub fn passed(&self) -> bool {
        self.profile.satisfied() && self.validation.passed()
    }
}

/// Solves, closes, rounds and validates `spec`; with `part.round_corners` the rounded outline is
/// exported and validated in place of the sharp one. The reported error figures are those of
/// the exported outline (`Reported::of`).
pub fn analyse(spec: Spec) -> Analysis {
    let profile = profile::solve(&spec.design, &spec.solver);
    let limits = Limits::from_part(&spec.part);
    let sharp = outline::close(&profile);
    let sharp_poly = sharp.contour.flatten(limits.chord_tolerance);
    let rounding = check::round_to_bend(&sharp_poly, &limits);
    let sharp_validation = check::run_sharp(&profile, &sharp, &sharp_poly, &rounding, &limits);
    let methods = compare::paper_can_run(&spec.design).then(|| {
        compare::compare_with(
            &profile,
            &sharp_poly,
            &sharp_validation.rotation,
            limits.chord_tolerance,
        )
    });
    let (outline, polygon, mut validation) = if spec.part.round_corners && profile.satisfied() {
        export_rounded(
            &profile,
            (sharp, sharp_poly),
            rounding,
            sharp_validation,
            &limits,
        )
    } else {
        (sharp, sharp_poly, sharp_validation)
    };
    let reported = Reported::of(&profile, &outline, &validation.rotation);
    let built = if profile.satisfied() {
        match make_part(&outline, &spec) {
            Ok(built) => Some(built),
            Err(finding) => {
                validation.push(finding);
                None
            }
        }
    } else {
        None
    };
    Analysis {
        spec,
        profile,
        outline,
        polygon,
        reported,
        validation,
        built,
        methods,
        budget: std::sync::OnceLock::new(),
        stop: std::sync::OnceLock::new(),
    }
}

/// The outline, polygon and validation to export with `part.round_corners`: the sharp outline's
/// `rounding`, validated in place of it (`check::run_rounded`: the corner figures stay the
/// sharp outline's). When the outline cannot be rounded the sharp one stays, with an error
/// finding added to its validation.
fn export_rounded(
    profile: &Profile,
    (sharp, sharp_poly): (Outline, Contour<Section>),
    rounding: Result<Rounded, RoundingError>,
    mut sharp_validation: Validation,
    limits: &Limits,
) -> (Outline, Contour<Section>, Validation) {
    let rounded = match rounding {
        Ok(rounded) => rounded,
        Err(why) => {
            sharp_validation.push(Finding {
                check: Check::Corners,
                severity: Severity::Error,
                message: format!("part.round_corners: the outline cannot be rounded: {why}"),
                location: Location::default(),
            });
            return (sharp, sharp_poly, sharp_validation);
        }
    };
    let outline = Outline {
        contour: rounded.polygon,
        rounded_to: Some(rounded.radius),
    };
    let polygon = outline.contour.flatten(limits.chord_tolerance);
    let sharp_peak = sharp_validation.rotation.peak.error;
    let sharp_corners = std::mem::take(&mut sharp_validation.figures.corners);
    let mut validation = check::run_rounded(profile, &outline, &polygon, sharp_corners, limits);
    let message = format!(
        "the outline is exported rounded to the bend radius {:.3} mm (part.round_corners): \
         true e_peak {:+.6} mm, against {:+.6} mm for the method's sharp outline",
        limits.min_bend_radius, validation.rotation.peak.error, sharp_peak
    );
    validation.push(Finding {
        check: Check::Corners,
        severity: Severity::Info,
        message,
        location: Location::default(),
    });
    (outline, polygon, validation)
}

/// Builds the part; a part that cannot be made is an error finding, so that "no errors" keeps
/// promising that every exporter succeeds.
fn make_part(outline: &Outline, spec: &Spec) -> Result<BuiltPart, Finding> {
    let made = part::build(outline, &spec.part, spec.design.span)
        .and_then(|part| BuiltPart::of(part, &spec.name));
    made.map_err(|e| Finding {
        check: Check::Part,
        severity: Severity::Error,
        message: format!("the part cannot be made: {e}"),
        location: Location::default(),
    })
}

impl Analysis {
    /// The tolerance budget of the exported outline with the spec's `tolerances:` (`None` when
    /// the profile is unsatisfied or the nominal rig has no cable path), made once.
    pub fn budget(&self) -> Option<&Budget> {
        self.budget.get_or_init(|| tolerance_budget(self)).as_ref()
    }

    /// Leaves the budget out: `budget` gives `None` from now on, and the outputs that carry it
    /// (report.json's `tolerance`, the drawing's budget panel, the summary's line) go without.
    /// No effect once the budget was made.
    pub fn skip_budget(&self) {
        let _ = self.budget.set(None);
    }

    /// Gives up the budget's Monte Carlo once `stop` is raised: the budget is then `None`, and
    /// the outputs go without it. Set once, before the budget is asked for.
    pub fn stop_when(&self, stop: &Stop) {
        let _ = self.stop.set(stop.clone());
    }
}

/// The tolerance budget of `a`, computed anew (a Monte Carlo of `tolerances.samples` lays);
/// `Analysis::budget` computes it once and keeps it.
pub fn tolerance_budget(a: &Analysis) -> Option<Budget> {
    if !a.profile.satisfied() {
        return None;
    }
    let poly = &a.polygon;
    let model = crate::tolerance::RigModel::new(
        &poly.points,
        &a.spec.design,
        a.spec.solver.steps,
        crate::tolerance::BUDGET_ANGLES_PER_STEP,
    );
    let stop = a.stop.get().cloned().unwrap_or_default();
    let until = move || stop.raised();
    crate::tolerance::budget_until(
        &model,
        &a.spec.tolerances,
        a.spec.upper_pulley_radius,
        &until,
    )
    .ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::FigureSource;
    use crate::model::{Design, PartParams, SolverOptions};

    fn spec(part: PartParams) -> Spec {
        Spec {
            name: "t".into(),
            design: Design::paper_optimum(),
            e_x_given: true,
            solver: SolverOptions {
                steps: 90,
                ..SolverOptions::default()
            },
            upper_pulley_radius: 15.0,
            part,
            tolerances: Default::default(),
            partner: None,
        }
    }

    /// A rounded export reports the rotation check's figures beside the solver's, which stay as
    /// the solver gave them.
    #[test]
    fn a_rounded_outline_reports_the_rotation_check() {
        let s = spec(PartParams {
            round_corners: true,
            ..PartParams::default()
        });
        let a = analyse(s.clone());
        assert_eq!(a.outline.rounded_to, Some(2.0));
        assert!(a.validation.figures.corners.applied);
        assert_eq!(a.reported.source, FigureSource::RotationCheck);
        assert_eq!(a.reported.errors, a.validation.rotation.error_figures());
        let solver = profile::solve(&s.design, &s.solver);
        assert_eq!(a.profile.summary.errors, solver.summary.errors);
        assert_ne!(a.reported.errors, a.profile.summary.errors);
    }

    /// An outline no disc of the bend radius fits in stays sharp, with an error finding in its
    /// place among the findings.
    #[test]
    fn an_outline_that_cannot_be_rounded_stays_sharp() {
        let a = analyse(spec(PartParams {
            round_corners: true,
            cable_min_bend_radius: 60.0,
            ..PartParams::default()
        }));
        assert_eq!(a.outline.rounded_to, None);
        assert_eq!(a.reported.source, FigureSource::StepRecord);
        let errors: Vec<_> = a.validation.at_least(Severity::Error).collect();
        assert!(
            errors
                .iter()
                .any(|f| f.check == Check::Corners && f.message.contains("cannot be rounded")),
            "{errors:#?}"
        );
        let severities: Vec<_> = a.validation.findings().iter().map(|f| f.severity).collect();
        assert!(
            severities.windows(2).all(|w| w[0] >= w[1]),
            "{severities:?}"
        );
    }
}
