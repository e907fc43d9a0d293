//! Both methods on the same pins: the paper's step-by-step synthesis and the envelope synthesis.
//!
//! Takes a design and the solver options; gives, for each method, its outline as that method
//! closes it (sharp, not rounded), the independent rotation check's true error curve over it
//! and the figures, and E1 — the error no convex Arc AB can avoid with these pins and Arc BC.
//! The drawing, `check` and the report show them side by side, so that the choice of method is
//! made on measured numbers. Uses `profile` and `check`; no I/O.
//!
//! Layout: `compare` solves and checks both methods; `compare_with` takes the pipeline's own
//! solved, closed and rotation-checked profile and solves only the other method. Each method's
//! result is a `MethodRun`; `MethodComparison::advice` puts the choice in one sentence.

use crate::cable::CurvePoint;
use crate::check::RotationCheck;
use crate::check::rotation;
use crate::geom::{Contour, Point2};
use crate::model::{Design, Method, SolverOptions};
use crate::profile::outline::{self, Section};
use crate::profile::{self, Failure, Profile};
use serde::Serialize;

/// One method's result on the pins.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MethodRun {
    /// Which method this is.
    pub method: Method,
    /// Where the method gave up (the paper's method only); `None` when satisfied.
    pub failure: Option<Failure>,
    /// The closed outline as exported (body frame), counter-clockwise from C.
    #[serde(skip)]
    pub outline: Vec<Point2>,
    /// True length error (rotation check) at every checked angle; empty when unsatisfied.
    #[serde(skip)]
    pub curve: Vec<CurvePoint>,
    /// Signed true e_peak (mm); `None` when unsatisfied.
    pub e_peak: Option<f64>,
    /// Largest radial distance of the outline from O (mm): the part's size.
    pub outline_radius: f64,
}

impl MethodRun {
    /// Whether the method solved the pins to the end.
    pub fn satisfied(&self) -> bool {
        self.failure.is_none()
    }
}

/// The two methods on one set of pins.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MethodComparison {
    /// The paper's step-by-step method.
    pub paper: MethodRun,
    /// The envelope method.
    pub envelope: MethodRun,
    /// ∫ max(0, p_low − p_E + r1) dθ (mm): the error forced on any convex Arc AB.
    pub e1: f64,
}

/// "1.4× less error", or "over 1000× less error" past that (a ratio of two errors one of which
/// is at the rounding floor says nothing more).
fn ratio_words(worse: f64, better: f64) -> String {
    const CAP: f64 = 1000.0;
    let ratio = worse / better.max(f64::MIN_POSITIVE);
    if ratio > CAP {
        format!("over {CAP:.0}× less error")
    } else {
        format!("{ratio:.1}× less error")
    }
}

impl MethodComparison {
    /// Which method to use for these pins, in one sentence.
    pub fn advice(&self) -> String {
        match (self.paper.e_peak, self.envelope.e_peak) {
            (Some(p), Some(e)) if e.abs() < p.abs() => format!(
                "the envelope method leaves {} here ({:.4} against {:.4} mm; \
                 these pins and Arc BC force E1 = {:.4} mm on any convex Arc AB): use it for \
                 parts, the paper's method to reproduce the paper",
                ratio_words(p.abs(), e.abs()),
                e.abs(),
                p.abs(),
                self.e1
            ),
            (Some(p), Some(e)) => format!(
                "the paper's method does as well or better here ({:.4} against {:.4} mm): use it",
                p.abs(),
                e.abs()
            ),
            (None, Some(e)) => format!(
                "the paper's method cannot synthesise these pins; the envelope method leaves \
                 {:.4} mm (E1 = {:.4} mm)",
                e.abs(),
                self.e1
            ),
            (Some(p), None) => format!(
                "only the paper's method gives a profile here ({:.4} mm)",
                p.abs()
            ),
            (None, None) => "neither method gives a profile for these pins".to_string(),
        }
    }
}

/// Whether the paper's method takes `design`: it puts B on +y, so Arc BC must span 90°.
pub fn paper_can_run(design: &Design) -> bool {
    design.span == std::f64::consts::FRAC_PI_2
}

/// Solves `design` with both methods (the other options as given) and checks each outline.
pub fn compare(design: &Design, options: &SolverOptions, chord_tolerance: f64) -> MethodComparison {
    let p = profile::solve(design, options);
    let poly = outline::close(&p).contour.flatten(chord_tolerance);
    let check = rotation::of(&poly, &p, SUBSTEPS);
    compare_with(&p, &poly, &check, chord_tolerance)
}

/// The comparison for a profile already solved, closed to `poly` and rotation-checked
/// (`check`): only the other method is solved here.
pub fn compare_with(
    profile: &Profile,
    poly: &Contour<Section>,
    check: &RotationCheck,
    chord_tolerance: f64,
) -> MethodComparison {
    let own = run_of(profile, poly, &check.curve);
    let other_method = match profile.options.method {
        Method::Paper => Method::Envelope,
        Method::Envelope => Method::Paper,
    };
    let options = SolverOptions {
        method: other_method,
        ..profile.options
    };
    let other = profile::solve(&profile.design, &options);
    let other_poly = outline::close(&other).contour.flatten(chord_tolerance);
    let other_curve = rotation::of(&other_poly, &other, SUBSTEPS).curve;
    let other_run = run_of(&other, &other_poly, &other_curve);
    let e1 = [profile, &other]
        .iter()
        .find_map(|p| p.envelope.as_ref().map(|d| d.e1))
        .unwrap_or(0.0);
    let (paper, envelope) = match profile.options.method {
        Method::Paper => (own, other_run),
        Method::Envelope => (other_run, own),
    };
    MethodComparison {
        paper,
        envelope,
        e1,
    }
}

/// Rotation-check angles per solver step (as the validator's default).
const SUBSTEPS: usize = 10;

/// One method's run from its profile, its polygon as exported and the true error curve on it.
fn run_of(p: &Profile, poly: &Contour<Section>, curve: &[CurvePoint]) -> MethodRun {
    let failure = p.summary.failure;
    let curve = if failure.is_none() {
        curve.to_vec()
    } else {
        Vec::new()
    };
    let e_peak = (failure.is_none()).then(|| {
        curve
            .iter()
            .map(|c| c.error)
            .fold(0.0, profile::larger_magnitude)
    });
    let outline_radius = poly
        .points
        .iter()
        .map(|v| v.coords.norm())
        .fold(0.0, f64::max);
    MethodRun {
        method: p.options.method,
        failure,
        outline: poly.points.clone(),
        curve,
        e_peak,
        outline_radius,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// The paper's pins: the paper method's 0.113497387 mm (docs/method.md#reference-figures,
    /// N = 450), the envelope's 0.08347 mm and E1 0.08346 mm at their tolerances, 1e−4 and
    /// 1e−3 mm (docs/method.md#envelope-method); 0.1135 / 0.0835 is the advice's 1.4×.
    #[test]
    fn paper_pins_both_methods() {
        let c = compare(&Design::paper_optimum(), &SolverOptions::default(), 0.005);
        assert_near!(c.paper.e_peak.expect("satisfied"), 0.113497387, 1e-6);
        assert_near!(c.envelope.e_peak.expect("satisfied"), 0.08347, 1e-4);
        assert_near!(c.e1, 0.08346, 1e-3);
        assert!(
            c.advice()
                .starts_with("the envelope method leaves 1.4× less error")
        );
        assert_eq!(c.paper.curve.len(), 4501);
    }

    /// 0.2 / 0.1 is 2.0×; a ratio past 1000 (an error at the rounding floor) is capped.
    #[test]
    fn ratios_are_capped() {
        assert_eq!(ratio_words(0.2, 0.1), "2.0× less error");
        assert_eq!(ratio_words(0.139, 1e-7), "over 1000× less error");
        assert_eq!(ratio_words(0.1, 0.0), "over 1000× less error");
    }

    #[test]
    fn unsatisfied_paper_run_has_no_curve() {
        let design = Design {
            dc: -0.2,
            ..Design::paper_optimum()
        };
        let c = compare(&design, &SolverOptions::default(), 0.005);
        assert!(!c.paper.satisfied() && c.paper.curve.is_empty() && c.paper.e_peak.is_none());
        assert!(
            c.advice().starts_with("the paper's method cannot"),
            "{}",
            c.advice()
        );
    }
}
