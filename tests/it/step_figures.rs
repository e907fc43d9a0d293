//! The STEP solid's figures against independent computations, on the paper's optimum (its part
//! as designed, not turned over, so the file's frame is the part's):
//! - its volume, from the faces as tests/it/step.rs integrates them, against the layer stack's
//!   areas × thicknesses: each layer's contour area less the bore's, times its thickness; each
//!   V-flank between a flange F and a groove bottom C (points of equal outward normal joined) is
//!   the Minkowski mix (1 − t)F + tC over its height a, of area (1 − t)²A_F + 2t(1 − t)M + t²A_C
//!   with M the mixed area ½ Σ h_F(n_e)·|e| over C's edges, so its volume is a(A_F + M + A_C)/3;
//!   less the set-screw hole, ∫ 2√(ρ² − w²)·(s_hub(w) − s_bore(w)) dw across it (s the reach of
//!   the hub's and the bore's contours along its axis at offset w), by the midpoint rule.
//!   Contours flattened at 1e-5 mm. Within 0.01 %.
//! - the mesh (STL, 3MF) against the STEP's volume: within 0.01 %;
//! - the profile walls' B-spline curves against the part's contours (the solver's outline offset
//!   by −r and +h): every degree-3 curve of the file sampled 16 times per knot span lies within
//!   1 µm of the nearer contour.

use crate::step_bspline::{Spline, knot_vector, lists};
use pulleygen::geom::{Point2, Segment};
use pulleygen::model::{Design, Orientation, PartParams, PrintParams, SolverOptions};
use pulleygen::part::{self, Part};
use pulleygen::profile::{self, outline};

fn part() -> Part {
    let p = profile::solve(&Design::paper_optimum(), &SolverOptions::default());
    let params = PartParams {
        print: PrintParams {
            orientation: Orientation::Design,
            ..PrintParams::default()
        },
        ..PartParams::default()
    };
    part::build(&outline::close(&p), &params, p.design.span).expect("part")
}

fn step_text(part: &Part) -> String {
    let brep = pulleygen::solid::brep::build(part).expect("brep");
    let mut bytes = Vec::new();
    pulleygen::export::step::write(&brep, "figures", &mut bytes).expect("step");
    String::from_utf8(bytes).expect("utf8")
}

#[test]
fn step_volume_is_the_layer_stack_areas_times_thicknesses() {
    let part = part();
    let text = step_text(&part);
    let solid = crate::step::check_brep_volume(&text);
    let want = crate::part_support::independent_volume(&part);
    assert!(
        (solid - want).abs() <= 1e-4 * want,
        "STEP {solid} mm³, layers {want} mm³ ({:+.2e})",
        (solid - want) / want
    );
}

#[test]
fn the_mesh_has_the_step_solids_volume() {
    // The STL and 3MF are the mesh of the STEP's boundary: within 0.01 % of its volume.
    let part = part();
    let step = crate::step::check_brep_volume(&step_text(&part));
    let mesh = pulleygen::solid::solid(&part).expect("solid").mesh.volume();
    assert!(
        (step - mesh).abs() <= 1e-4 * step,
        "mesh {mesh} mm³, STEP {step} mm³ ({:+.2e})",
        (mesh - step) / step
    );
}

#[test]
fn step_profile_curves_lie_within_a_micrometre_of_the_part_contours() {
    let part = part();
    let text = step_text(&part);
    let segments: Vec<Segment> = part.core.segments().chain(part.flange.segments()).collect();
    let mut worst: f64 = 0.0;
    let mut curves = 0;
    for statement in text.split(";\n") {
        let Some(at) = statement.find("=B_SPLINE_CURVE_WITH_KNOTS(") else {
            continue;
        };
        let args = &statement[at + "=B_SPLINE_CURVE_WITH_KNOTS".len()..];
        if !args.starts_with("('',3,") {
            continue;
        }
        curves += 1;
        let l = lists(args);
        let points = crate::step::points_of(&text, &l[0]);
        let spline = Spline {
            degree: 3,
            knots: knot_vector(&l[1], &l[2]),
            points,
        };
        for p in spline.samples(16) {
            let q = Point2::new(p[0], p[1]);
            let d = segments
                .iter()
                .map(|s| s.distance(q))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(d);
        }
    }
    assert!(curves > 0, "no B-spline curves");
    assert!(
        worst <= 1e-3,
        "a profile curve lies {worst:e} mm from the contours"
    );
}
