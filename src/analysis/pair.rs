//! Both grooves of a pair solved, checked and made into one part.
//!
//! Takes a `Spec` with its `Partner`; gives a `PairAnalysis`: the first cable's `Analysis` as a
//! single groove gives it, the pair's validation beside it (the first groove's findings and the
//! pair's own: the partner groove's errors, each cable against the other's pins, the pair part),
//! the pair part with both grooves, and the partner's:
//! its standard problem analysed by the same pipeline (every check of a single groove; they are
//! unchanged by the mirror and the turn that take it to the partner), its exported outline in
//! the part's frame and its true error curve e_p(θ) = e_std(Θ − θ) − e_std(Θ).

use super::pair_transform as transform;
use crate::analysis::{Analysis, BuiltPart};
use crate::cable::CurvePoint;
use crate::check::pair_clearance::{self as clearance, PinToCable};
use crate::check::{Check, Finding, Location, Severity, Validation};
use crate::geom::Point2;
use crate::model::Partner;
use crate::part::{self, Part};
use crate::spec::Spec;

/// A solved and checked pair.
#[derive(Clone, Debug)]
pub struct PairAnalysis {
    /// The first cable's analysis, as a single groove (its part has one groove).
    pub first: Analysis,
    /// The pair's findings: the first groove's, then the partner groove's errors, each cable
    /// against the other's pins and the pair part's.
    pub validation: Validation,
    /// The pair part with both grooves (`None` when a groove is unsatisfied or it cannot be
    /// made).
    pub built: Option<BuiltPart>,
    /// The partner cable's.
    pub partner: PartnerAnalysis,
    /// Each pin's least distance to the other cable (empty when a groove is unsatisfied).
    pub clearance: Vec<PinToCable>,
}

/// The partner groove.
#[derive(Clone, Debug)]
pub struct PartnerAnalysis {
    /// Its pins.
    pub partner: Partner,
    /// Its standard problem (the mirrored pins), analysed as a single groove.
    pub standard: Analysis,
    /// The exported outline in the part's frame at θ = 0, counter-clockwise.
    pub outline: Vec<Point2>,
    /// Its true error over the range (route change less r1·θ; θ = 0 first).
    pub curve: Vec<CurvePoint>,
    /// The signed point of largest magnitude of `curve`.
    pub peak: CurvePoint,
}

impl PairAnalysis {
    /// True when both grooves are satisfied and neither the pair's validation nor the partner
    /// groove's found an error.
    pub fn passed(&self) -> bool {
        self.first.profile.satisfied() && self.validation.passed() && self.partner.standard.passed()
    }
}

/// The standard spec of the partner of `spec`: named `<name>-partner`, its pins mirrored.
pub fn standard_spec(spec: &Spec, partner: &Partner) -> Spec {
    Spec {
        name: format!("{}-partner", spec.name),
        design: transform::standard_design(&spec.design, partner),
        e_x_given: true,
        partner: None,
        ..spec.clone()
    }
}

/// Solves and checks both grooves of `spec` and `partner` and makes the pair part.
pub fn analyse(spec: Spec, partner: Partner) -> PairAnalysis {
    let standard = super::analyse(standard_spec(&spec, &partner));
    let first = super::analyse(spec);
    let mut validation = first.validation.clone();
    let range = transform::pulley_turn(&first.profile.design);
    let std_poly = &standard.polygon;
    let outline = transform::polygon_to_partner(&std_poly.points, range);
    let curve = transform::partner_curve(&standard.validation.rotation.curve);
    let peak = transform::peak(&curve);
    // The partner's errors count against the part: its drawing and exit status say so.
    for f in standard.validation.at_least(Severity::Error) {
        validation.push(Finding {
            message: format!("partner groove: {}", f.message),
            ..f.clone()
        });
    }
    let mut pins = Vec::new();
    if first.profile.satisfied() && standard.profile.satisfied() {
        pins = clearance::pins_to_cables(
            (&first.polygon, &first.profile.design),
            (std_poly, &standard.profile.design),
            &first.spec.part,
        );
        for f in clearance::findings(&pins) {
            validation.push(f);
        }
    }
    let built = match (&first.built, &standard.built) {
        (Some(one), Some(two)) => pair_part(one.part.clone(), &two.part, &first.spec.name, range)
            .map_err(|e| part_error(&mut validation, e))
            .ok(),
        _ => None,
    };
    PairAnalysis {
        first,
        validation,
        built,
        partner: PartnerAnalysis {
            partner,
            standard,
            outline,
            curve,
            peak,
        },
        clearance: pins,
    }
}

/// The pair part: `one` with the groove of `standard` turned into the partner's frame.
fn pair_part(
    one: Part,
    standard: &Part,
    name: &str,
    range: f64,
) -> Result<BuiltPart, part::PartError> {
    let to = |c| transform::contour_to_partner(c, range);
    let part = part::pair::with_partner(
        one,
        to(&standard.pitch),
        to(&standard.core),
        to(&standard.flange),
    )?;
    BuiltPart::of(part, name)
}

fn part_error(validation: &mut Validation, e: part::PartError) {
    validation.push(Finding {
        check: Check::Part,
        severity: Severity::Error,
        message: format!("the pair part cannot be made: {e}"),
        location: Location::default(),
    });
}
