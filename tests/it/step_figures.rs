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
//! - the profile walls' B-spline curves against the part's contours (the solver's outline offset
//!   by −r and +h): every degree-3 curve of the file sampled 16 times per knot span lies within
//!   1 µm of the nearer contour.

use crate::step_bspline::{Spline, knot_vector, lists};
use pulleygen::geom::{Point2, Segment, Vec2, signed_area};
use pulleygen::model::{Design, Orientation, PartParams, PrintParams, SolverOptions};
use pulleygen::part::{self, LayerKind, Part};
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

fn support(poly: &[Point2], n: Vec2) -> f64 {
    poly.iter()
        .map(|p| p.coords.dot(&n))
        .fold(f64::MIN, f64::max)
}

/// ½ Σ h_K(n_e)·|e| over the edges of L.
fn mixed_area(k: &[Point2], l: &[Point2]) -> f64 {
    let m = l.len();
    (0..m)
        .map(|i| {
            let e = l[(i + 1) % m] - l[i];
            0.5 * support(k, Vec2::new(e.y, -e.x) / e.norm()) * e.norm()
        })
        .sum()
}

/// The largest s along `d` where the line s·d + w·t crosses `poly`.
fn reach(poly: &[Point2], (d, t): (Vec2, Vec2), w: f64) -> f64 {
    let n = poly.len();
    (0..n)
        .filter_map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let (wa, wb) = (a.coords.dot(&t) - w, b.coords.dot(&t) - w);
            ((wa < 0.0) != (wb < 0.0)).then(|| (a + (b - a) * (wa / (wa - wb))).coords.dot(&d))
        })
        .fold(f64::MIN, f64::max)
}

fn independent_volume(part: &Part) -> f64 {
    let stack = pulleygen::solid::Stack::of(part).expect("stack");
    let flat = |kind| part.contour(kind).flatten(1e-5).points;
    let bore = part.bore.contour().flatten(1e-5).points;
    let bore_area = signed_area(&bore);
    let layers: f64 = stack
        .layers
        .iter()
        .map(|l| (signed_area(&flat(l.kind)) - bore_area) * (l.top - l.bottom))
        .sum();
    let (f, c) = (flat(LayerKind::Flange), flat(LayerKind::Core));
    let a = stack.flank;
    let flank = a * (signed_area(&f) + mixed_area(&f, &c) + signed_area(&c)) / 3.0 - bore_area * a;
    let s = part.set_screw.expect("set screw");
    let d = Vec2::new(s.angle.cos(), s.angle.sin());
    let axes = (d, Vec2::new(-d.y, d.x));
    let rho = 0.5 * s.diameter;
    let hub = part.hub_contour.flatten(1e-5).points;
    let n = 20_000;
    let step = 2.0 * rho / n as f64;
    let hole: f64 = (0..n)
        .map(|k| {
            let w = -rho + (k as f64 + 0.5) * step;
            2.0 * (rho * rho - w * w).sqrt() * (reach(&hub, axes, w) - reach(&bore, axes, w)) * step
        })
        .sum();
    layers + 2.0 * flank - hole
}

#[test]
fn step_volume_is_the_layer_stack_areas_times_thicknesses() {
    let part = part();
    let text = step_text(&part);
    let solid = crate::step::check_brep_volume(&text);
    let want = independent_volume(&part);
    assert!(
        (solid - want).abs() <= 1e-4 * want,
        "STEP {solid} mm³, layers {want} mm³ ({:+.2e})",
        (solid - want) / want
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
