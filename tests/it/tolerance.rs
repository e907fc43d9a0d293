//! The tolerance budget against figures computed another way: two first-order rows by moving
//! the geometry itself and running the rotation check (a moved pin; an outline offset by a mitre
//! rule written here), the joint-pulley row and the backlash loop from their closed forms, the
//! Monte Carlo against the reference figures of the tolerance model (PHYSICS.md of the project
//! brief, "Reference figures": p95 0.225 mm for the paper's optimum), and determinism across
//! thread counts.

use crate::common::assert_near;
use pulleygen::analysis::{self, Analysis};
use pulleygen::check::{self, Limits};
use pulleygen::geom::Contour;
use pulleygen::profile::outline::{Outline, Section};
use std::path::Path;

fn optimal() -> Analysis {
    let spec =
        pulleygen::spec::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/optimal.yaml"))
            .expect("loads");
    analysis::analyse(spec)
}

/// The rotation check's error curve of `a`'s profile, with its pins moved by `dx`, `dy` (pin E)
/// and the polygon replaced by `poly`.
fn curve(a: &Analysis, poly: &Contour<Section>, e_shift: (f64, f64)) -> Vec<f64> {
    let mut p = a.profile.clone();
    p.design.e.x += e_shift.0;
    p.design.e.y += e_shift.1;
    let outline = Outline {
        contour: poly.clone(),
        rounded_to: None,
    };
    check::run(&p, &outline, &Limits::from_part(&a.spec.part))
        .rotation
        .curve
        .iter()
        .map(|c| c.error)
        .collect()
}

fn half_gap(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs() / 2.0))
}

/// Every vertex moved along its bisector so that both neighbouring edges move by `d` (the mitre
/// offset; on the solver's fine polygon it departs from the exact parallel outline by
/// d·(1/cos(turn/2) − 1), under 2e-3 mm at B's 20° corner).
fn mitre(poly: &Contour<Section>, d: f64) -> Contour<Section> {
    let v = &poly.points;
    let n = v.len();
    let normal = |a: pulleygen::geom::Point2, b: pulleygen::geom::Point2| {
        let t = (b - a).normalize();
        pulleygen::geom::Vec2::new(t.y, -t.x)
    };
    let moved = (0..n)
        .map(|i| {
            let (a, b) = (
                normal(v[(i + n - 1) % n], v[i]),
                normal(v[i], v[(i + 1) % n]),
            );
            let bis = (a + b).normalize();
            v[i] + bis * (d / bis.dot(&a))
        })
        .collect();
    Contour::from_edges(moved, poly.tags.clone()).expect("same parts")
}

#[test]
fn first_order_rows_match_the_geometry_moved_directly() {
    let a = optimal();
    let budget = analysis::tolerance_budget(&a).expect("a budget");
    let term = |name: &str| {
        budget
            .first_order
            .iter()
            .find(|t| t.source == name)
            .expect("the source")
            .term_mm
    };
    let poly = a
        .outline
        .contour
        .flatten(a.validation.limits.chord_tolerance);
    let t = a.spec.tolerances;
    let pin = half_gap(
        &curve(&a, &poly, (t.pins, 0.0)),
        &curve(&a, &poly, (-t.pins, 0.0)),
    );
    assert_near!(term("pin_e_x"), pin, 0.05 * pin);
    let outline = half_gap(
        &curve(&a, &mitre(&poly, t.outline), (0.0, 0.0)),
        &curve(&a, &mitre(&poly, -t.outline), (0.0, 0.0)),
    );
    assert_near!(term("outline"), outline, 0.05 * outline);
    // r1 ± δ changes the error by ±δ·θ: the term is δ·Θ exactly.
    let r1_term = t.pulley_radius * a.spec.design.range;
    assert_near!(term("pulley_radius"), r1_term, 1e-9);
    // A backlash b lags the return branch by b, which the joint pulley turns into r1·b.
    let loop_expected = a.spec.design.r1 * t.backlash;
    assert_near!(budget.backlash.loop_mm, loop_expected, 0.05 * loop_expected);
    // PHYSICS.md reference: all-source Monte Carlo p95 0.225 mm (within 10 %).
    assert_near!(budget.monte_carlo.all.p95, 0.225, 0.0225);
}

#[test]
fn the_budget_does_not_depend_on_the_thread_count() {
    let a = optimal();
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| analysis::tolerance_budget(&a).expect("a budget"))
    };
    assert_eq!(on(1), on(4));
}

/// The one-at-a-time model a robust search ranks by (`tolerance::design_p95`) against the
/// budget's own Monte Carlo of the exact cable model, on a design whose spread is mostly the
/// outline (the paper's optimum) and one whose spread is mostly the pins (the envelope optimum).
#[test]
fn the_search_model_of_the_design_spread_matches_the_monte_carlo() {
    for config in ["optimal", "envelope-optimal"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("configs/{config}.yaml"));
        let a = analysis::analyse(pulleygen::spec::load(&path).expect("loads"));
        let budget = analysis::tolerance_budget(&a).expect("a budget");
        let mc = budget.monte_carlo.design.p95;
        assert_near!(budget.monte_carlo.design_model_p95, mc, 0.05 * mc);
    }
}

/// configs/robust-optimal.yaml (the winner of configs/robust-search.yaml) meets the robust
/// design's goal of the tolerance model: design-source p95 ≤ 0.001 mm by the Monte Carlo of the
/// exact cable model, validation passed and a part made.
#[test]
fn the_robust_optimum_does_not_care_about_the_design_tolerances() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/robust-optimal.yaml");
    let a = analysis::analyse(pulleygen::spec::load(&path).expect("loads"));
    assert!(a.validation.passed());
    assert!(a.built.is_some());
    let budget = analysis::tolerance_budget(&a).expect("a budget");
    let p95 = budget.monte_carlo.design.p95;
    assert!(p95 <= 0.001, "{p95}");
    // What is left is the rig's: within 5 % of r1's exact term δr1·Θ (the cable's adds to it).
    assert!(budget.monte_carlo.all.p95 >= 0.95 * 0.05 * a.spec.design.range);
}

/// configs/optimal.yaml on a hub of `teeth` teeth with `tolerances` (YAML flow map).
fn optimal_on(
    teeth: u32,
    tolerances: &str,
) -> Result<pulleygen::spec::Spec, pulleygen::spec::SpecError> {
    let text = std::fs::read_to_string(crate::common::root().join("configs/optimal.yaml"))
        .expect("config")
        + &format!("part:\n  hub: {{teeth: {teeth}}}\ntolerances: {tolerances}\n");
    pulleygen::spec::parse(&text, Path::new("slack.yaml"))
}

fn with_slack(teeth: u32, slack: f64) -> pulleygen::spec::Spec {
    optimal_on(teeth, &format!("{{belt_slack: {slack}}}")).expect("parses")
}

/// PHYSICS.md "Tolerance model": a belt's backlash is a slack s at the hub's pitch line, so the
/// hub of pitch radius r_h = teeth·2/(2π) mm lags b = s/r_h: 0.5° for 1/18 mm on 20 teeth, half
/// that on 40. The loop is about r1·b (its closed form above), so it halves too.
#[test]
fn a_belt_slack_is_a_length_at_the_hub_pitch_line() {
    let (twenty, forty) = (with_slack(20, 1.0 / 18.0), with_slack(40, 1.0 / 18.0));
    assert_near!(twenty.tolerances.backlash.to_degrees(), 0.5, 1e-12);
    assert_near!(forty.tolerances.backlash.to_degrees(), 0.25, 1e-12);
    let a = analysis::analyse(with_slack(40, 0.1));
    let budget = analysis::tolerance_budget(&a).expect("a budget");
    let b = 0.1 / (40.0 * 2.0 / std::f64::consts::TAU);
    assert_near!(budget.backlash.backlash_deg, b, 1e-12);
    assert_near!(budget.backlash.belt_slack_mm, 0.1, 0.0);
    let loop_expected = a.spec.design.r1 * b;
    assert_near!(budget.backlash.loop_mm, loop_expected, 0.05 * loop_expected);
    // Both, or neither, is refused by name.
    let err = optimal_on(20, "{backlash_deg: 0.5, belt_slack: 0.05}").expect_err("refused");
    assert!(err.to_string().contains("tolerances.belt_slack"), "{err}");
    assert!(err.to_string().contains("not both"), "{err}");
}
