//! drawing.svg: the annotated drawing of one design on an A3 sheet (`templates/sheet.svg`).
//!
//! Takes a `DrawingInput`: the profile, its closed outline, its validation and the cable laid
//! on that outline at the routing angles; gives an SVG in millimetres (width and height in mm,
//! viewBox in mm, 1 user unit = 1 mm on paper). The sheet shows:
//! - the profile at a standard scale with its four parts told apart by colour and line style
//!   and labelled, the points O, A, B, C, D and the pins E, F, the cable at θ = 0 and the key
//!   dimensions (l_OC, r at B, |OA|, pin coordinates);
//! - the cable routing at 0°, 45° and 90° of joint rotation (or 0, Θ/2, Θ), as the validator's
//!   rotation check lays it on the outline as exported;
//! - e_n and the running e_t against the joint angle with e_peak marked (the paper's Fig. 14),
//!   and the rotation check's true length error over it, behind them the as-built band (p5–p95
//!   of the tolerance budget's Monte Carlo);
//! - the parameter table, the predicted upper-joint coupling angle and the validation summary;
//! - with round guides: the posts with the cable wrapped on them in every view, and the wrap
//!   table (wrap angles on the guides and the pulley, capstan ratios);
//! - both methods on the same pins, when given;
//! - the tolerance budget, when given: one bar per source and the as-built p95 figures.
//!
//! Serialiser only: the geometry comes from `profile`, `outline` and `check` through the
//! input; this module maps it to the sheet. Deterministic: every number has a fixed number of
//! decimals (`geom::format`), −0 is printed as 0, nothing depends on time or environment.
//!
//! Layout: this file takes the input and puts the panels on the page; `sheet` fills the
//! template's fields; `view` maps the model to the sheet and holds the small SVG builders every
//! panel uses; `guides` draws the cable's path and the round guides for both views; then one
//! file per panel: `profile_view` (the main view), `routing` (the three routing cells), `plot`
//! (the error plot and its axes), `table` (parameter table, wrap table and findings),
//! `compare` (both methods) and `budget` (the tolerance budget's bars); `dim` the linear
//! dimensions both sheets draw. `shop` is the second sheet, the shop drawing of the built part,
//! on the same template and with the same builders.

mod budget;
mod compare;
mod dim;
mod guides;
mod pair;
mod plot;
mod profile_view;
mod routing;
mod sheet;
pub mod shop;
pub mod spool;
mod table;
mod view;

pub use pair::{PairGroove, PairPanel};
pub use routing::routing_angles;

use crate::analysis::compare::MethodComparison;
use crate::cable::CableAt;
use crate::check::{Severity, Validation};
use crate::profile::outline::Outline;
use crate::profile::{ErrorFigures, Profile};
use crate::tolerance::Budget;
use ::svg::node::element::Group;
use std::io::{self, Write};

/// Everything the drawing shows.
#[derive(Clone, Copy, Debug)]
pub struct DrawingInput<'a> {
    /// Design name for the title block.
    pub name: &'a str,
    /// The solved profile: design, step record and error figures.
    pub profile: &'a Profile,
    /// The closed outline as exported.
    pub outline: &'a Outline,
    /// The error figures reported for `outline` (`check::Reported`).
    pub errors: &'a ErrorFigures,
    /// The validation of `outline`: findings, rotation check and corner figures.
    pub validation: &'a Validation,
    /// The cable on `outline`'s polygon at the validation's chord tolerance, at the angles of
    /// `routing_angles` (θ = 0 first): the main view draws the one at θ = 0, the routing
    /// panel one cell per angle.
    pub cables: &'a [CableAt],
    /// Radius of the upper joint's pulley (mm) for the predicted coupling angle (15 by default).
    pub upper_pulley_radius: f64,
    /// Both methods on the same pins, for the comparison panel (left out when `None`).
    pub methods: Option<&'a MethodComparison>,
    /// Coefficient of friction μ of the cable (spec `part.cable.friction`), for the capstan
    /// ratios of the wrap table (drawn with round guides only).
    pub friction: f64,
    /// The tolerance budget of `outline` (`Analysis::budget`): the band on the error
    /// plot and the budget's bar chart (both left out when `None`).
    pub tolerance: Option<&'a Budget>,
    /// Both grooves of an antagonistic pair: drawn in place of the panel of both methods.
    pub pair: Option<&'a PairPanel<'a>>,
}

/// Writes the drawing as SVG.
pub fn write(drawing: &DrawingInput, mut w: impl Write) -> io::Result<()> {
    w.write_all(render(drawing).as_bytes())
}

/// The drawing as an SVG document.
pub fn render(drawing: &DrawingInput) -> String {
    let poly = drawing
        .outline
        .contour
        .flatten(drawing.validation.limits.chord_tolerance);
    let main = profile_view::main_view(drawing, &poly);
    let design = &drawing.profile.design;
    let methods = match drawing.pair {
        Some(p) => Some(pair::panel(p, design)),
        None => drawing.methods.map(|m| compare::panel(m, design)),
    };
    let finding_chars = if drawing.tolerance.is_some() {
        table::FINDING_CHARS_BESIDE_BUDGET
    } else {
        table::FINDING_CHARS
    };
    let content: Vec<String> = [
        main.group,
        routing::routing_views(drawing, &poly),
        plot::error_plot(drawing),
        table::parameter_table(drawing),
        table::findings_panel(drawing.validation, finding_chars),
    ]
    .into_iter()
    .chain(table::wrap_table(drawing))
    .chain(methods)
    .chain(drawing.tolerance.map(budget::panel))
    .collect::<Vec<Group>>()
    .iter()
    .map(|g| g.to_string())
    .collect();
    let status = if drawing.validation.passed() {
        "PASSED".to_string()
    } else {
        format!(
            "FAILED: {} error(s)",
            drawing.validation.count(Severity::Error)
        )
    };
    sheet::page(
        drawing.name,
        &main.scale_label,
        &status,
        &content.join("\n"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::{self, Limits};
    use crate::model::{Design, SolverOptions};
    use crate::profile::{self, outline};
    use crate::tolerance::{RigModel, Tolerances};

    fn drawing_of(design: &Design, steps: usize) -> String {
        drawing_with(design, steps, false, false)
    }

    /// The drawing of `design` at N = `steps`, with the panel of both methods and the tolerance
    /// budget (200 samples) when asked.
    fn drawing_with(design: &Design, steps: usize, both_methods: bool, budget: bool) -> String {
        let options = SolverOptions {
            steps,
            ..SolverOptions::default()
        };
        let p = profile::solve(design, &options);
        let o = outline::close(&p);
        let v = check::run(&p, &o, &Limits::default());
        let m = both_methods.then(|| crate::analysis::compare::compare(design, &options, 0.005));
        let poly = o.contour.flatten(v.limits.chord_tolerance);
        let cables = crate::cable::cable_paths(&poly.points, design, &routing_angles(design));
        let budget = budget.then(|| {
            let model = RigModel::new(&poly.points, design, steps, 2);
            let t = Tolerances {
                samples: 200,
                ..Tolerances::default()
            };
            crate::tolerance::budget(&model, &t, 15.0).expect("the paper's rig has a cable path")
        });
        let input = DrawingInput {
            name: "optimal",
            profile: &p,
            outline: &o,
            errors: &p.summary.errors,
            validation: &v,
            cables: &cables,
            upper_pulley_radius: 15.0,
            methods: m.as_ref(),
            friction: 0.15,
            tolerance: budget.as_ref(),
            pair: None,
        };
        let mut out = Vec::new();
        write(&input, &mut out).expect("writes to memory");
        String::from_utf8(out).expect("utf-8")
    }

    #[test]
    fn drawing_is_complete_and_deterministic() {
        let a = drawing_of(&Design::paper_optimum(), 90);
        let b = drawing_of(&Design::paper_optimum(), 90);
        assert_eq!(a, b);
        assert!(a.starts_with("<?xml"));
        assert!(a.contains(r#"width="420mm" height="297mm" viewBox="0 0 420 297""#));
        assert!(!a.contains("{{"), "unfilled template field");
        for label in [
            "Arc BC (predefined)",
            "Arc AB",
            "(synthesised)",
            "Line DA",
            "Arc CD (R 36.000)",
            "l_OC = 36.000",
            "r_B = 27.900",
            "|OA| = 14.895",
            "(\u{2212}45.000, 2.000)",
            "(36.000, \u{2212}20.000)",
            "e_peak = +0.1369 mm at 90.00°",
            "θ = 45.0°",
            "Validation PASSED",
            "predicted coupling",
        ] {
            assert!(a.contains(label), "missing {label}");
        }
        // Arc CD is a true arc on the sheet.
        assert!(
            a.contains(" A72.000 72.000 0 0 0 "),
            "no arc of radius 36 at 2:1"
        );
        assert!(!a.contains("-0.000"));
    }

    #[test]
    fn both_methods_panel() {
        let s = drawing_with(&Design::paper_optimum(), 90, true, false);
        for label in [
            "Both methods on the same pins",
            "paper: e_peak +0.1369 mm",
            "envelope: e_peak +0.0840 mm",
            "E1 = 0.0835 mm (forced)",
            "Use: the envelope method leaves",
            r#"class="cmp-paper""#,
            r#"class="cmp-envelope""#,
            r#"class="corner-flag""#,
        ] {
            assert!(s.contains(label), "missing {label}");
        }
    }

    /// With a budget: the band behind the curves with its key row, and one bar per source in
    /// the two colours with the as-built figures; without one, neither.
    #[test]
    fn tolerance_band_and_budget_bars() {
        let s = drawing_with(&Design::paper_optimum(), 90, false, true);
        for label in [
            r#"class="band""#,
            "as built: p5–p95 of 200 Monte Carlo samples (all sources but backlash)",
            "Tolerance budget",
            "pin F x ±0.10",
            "phase ±0.50°",
            "r1 ±0.05",
            "0.0785",
            "p95 (95 % CI), mm: design ",
            "backlash loop ",
        ] {
            assert!(s.contains(label), "missing {label}");
        }
        assert_eq!(s.matches(r#"class="bar-design""#).count(), 6 + 1);
        assert_eq!(s.matches(r#"class="bar-rig""#).count(), 2 + 1);
        // The band is drawn before (behind) the curves.
        let band = s.find(r#"class="band""#).expect("band");
        assert!(band < s.find(r#"class="curve-check""#).expect("check curve"));
        let plain = drawing_of(&Design::paper_optimum(), 90);
        assert!(!plain.contains("Tolerance budget") && !plain.contains(r#"class="band""#));
    }

    #[test]
    fn unsatisfied_design_still_draws() {
        let s = drawing_of(
            &Design {
                dc: -0.2,
                ..Design::paper_optimum()
            },
            90,
        );
        assert!(s.contains("Validation FAILED"));
        assert!(s.contains("unsatisfied at step 1"));
    }
}
