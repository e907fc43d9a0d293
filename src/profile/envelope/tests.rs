//! The envelope method's reference figures (docs/method.md#envelope-method), the rate law and convexity, checked against the true length error of the cable model (`cable::sweep`, the
//! physics the rotation check reads).

use super::*;
use crate::cable::cable_path;
use crate::geom::tests::assert_near;
use crate::geom::{Contour, Vec2, cross, signed_angle};
use crate::model::{Method, PartParams};
use crate::profile::outline;

fn options(steps: usize) -> SolverOptions {
    SolverOptions {
        method: Method::Envelope,
        steps,
        ..SolverOptions::default()
    }
}

fn diagnostics(p: &Profile) -> &Diagnostics {
    p.envelope.as_ref().expect("envelope diagnostics")
}

/// Sub-steps per solver step of the rotation checks here (docs/method.md#rotation-check asks
/// for ≤ Δθ/10).
const CHECK_SUBSTEPS: usize = 10;

/// The exported polygon (the default part's chord tolerance).
fn polygon(p: &Profile) -> Contour<outline::Section> {
    outline::close(p)
        .contour
        .flatten(PartParams::default().chord_tolerance)
}

/// The true length error of largest magnitude, signed: the cable laid on the exported polygon
/// over the range (`cable::sweep`), its length plus the rate times the angle, less the same at
/// θ = 0.
fn checked_peak(p: &Profile) -> f64 {
    let sweep = crate::cable::sweep(
        &polygon(p).points,
        &p.design,
        p.options.steps,
        CHECK_SUBSTEPS,
    );
    let base = sweep.samples.first().map_or(0.0, |s| s.length);
    let rate = p.design.rate();
    sweep
        .samples
        .iter()
        .map(|s| s.length + rate * s.angle - base)
        .fold(
            0.0,
            |best: f64, e| if e.abs() > best.abs() { e } else { best },
        )
}

/// Distance from O of the line through `a` and `b`.
fn line_distance(a: Point2, b: Point2) -> f64 {
    cross(a.coords, b - a).abs() / dist(a, b)
}

/// docs/method.md#envelope-method: forced over 0–9.56°, E1 = 0.08346 mm, e_peak 0.08395 (N = 90) and 0.08347
/// (N = 450) by the rotation check of the exported outline.
#[test]
fn paper_optimum_figures() {
    for (n, e_peak) in [(90, 0.08395), (450, 0.08347)] {
        let p = solve(&Design::paper_optimum(), &options(n));
        assert!(p.satisfied());
        let d = diagnostics(&p);
        assert_near!(d.e1, 0.08346, 1e-3);
        assert_eq!(d.forced.len(), 1, "{:?}", d.forced);
        assert_near!(d.forced[0].start, 0.0, 0.0);
        // The end is 9.5785° (checked by brute force on a 20 000-point arc); the method doc
        // rounds it.
        assert_near!(d.forced[0].end.to_degrees(), 9.56, 0.03);
        let checked = checked_peak(&p);
        assert_near!(checked, e_peak, 1e-4);
        // The design law's own figure is E1: the error rises only while forced.
        assert_near!(p.summary.errors.e_peak, d.e1, 1e-12);
        assert!(checked >= d.e1, "{checked} below the lower bound {}", d.e1);
    }
}

/// docs/method.md#envelope-method: dc = 0, r1 = 5: nothing forced, e_peak ≈ 5e−5 mm at N = 450.
#[test]
fn circular_arc_with_small_joint_pulley_is_compensated() {
    let design = Design {
        dc: 0.0,
        r1: 5.0,
        ..Design::paper_optimum()
    };
    let p = solve(&design, &options(450));
    let d = diagnostics(&p);
    assert!(d.forced.is_empty(), "{:?}", d.forced);
    assert_near!(d.e1, 0.0, 0.0);
    let checked = checked_peak(&p);
    assert_near!(checked, 5e-5, 5e-5);
}

/// Geometries for the rate-law and convexity checks: the paper's optimum, corners of its search
/// ranges, and beyond them (Fy below 0, Ey down to −40, Ex ≠ l_OC).
fn geometries() -> Vec<Design> {
    let base = Design::paper_optimum();
    let with = |fx: f64, fy: f64, ex: f64, ey: f64, l_oc: f64, dc: f64, r1: f64| Design {
        f: Point2::new(fx, fy),
        e: Point2::new(ex, ey),
        l_oc,
        dc,
        r1,
        ..base
    };
    vec![
        base,
        with(-45.0, 2.0, 36.0, -20.0, 36.0, 0.0, 5.0),
        with(-65.0, 8.0, 40.0, -30.0, 40.0, -0.15, 13.0),
        with(-100.0, 0.0, 20.0, -10.0, 20.0, 0.0, 13.0),
        with(-50.0, -6.0, 34.0, -40.0, 34.0, -0.05, 13.0),
        with(-80.0, 10.0, 38.0, -25.0, 36.0, -0.2, 10.0),
    ]
}

/// The rate law: the rotation-checked length error changes at r1 + p_F − p_E, where p_F and
/// p_E are the distances from O of the free cable lines (finite difference, several angles).
#[test]
fn rate_law_holds_on_the_rotation_check() {
    let h = 1e-6;
    for design in geometries() {
        for method in [Method::Paper, Method::Envelope] {
            let opts = SolverOptions {
                method,
                steps: 90,
                ..SolverOptions::default()
            };
            let p = crate::profile::solve(&design, &opts);
            if p.arc_ab.is_empty() {
                continue;
            }
            let poly = polygon(&p);
            let span = p.steps.len() as f64 * p.step_angle();
            let path = |t: f64| cable_path(&poly.points, &design, t).expect("the cable wraps");
            for k in 1..8 {
                let theta = span * (k as f64 + 0.37) / 8.5;
                let length = |t: f64| path(t).length + design.r1 * t;
                let slope = (length(theta + h) - length(theta - h)) / (2.0 * h);
                let at = path(theta);
                let (first, last) = (at.wrap[0], at.wrap[at.wrap.len() - 1]);
                let p_f = line_distance(design.f, first);
                let p_e = line_distance(last, design.e);
                assert_near!(slope, design.r1 + p_f - p_e, 1e-5);
            }
        }
    }
}

/// Where the law is free the exported profile gives the design lines: the measured p_F and
/// p_E agree with the law's at the step angles up to the polygon's discretisation.
#[test]
fn exported_profile_follows_the_law() {
    let design = Design {
        dc: 0.0,
        r1: 5.0,
        ..Design::paper_optimum()
    };
    let p = solve(&design, &options(450));
    let law = Law::new(&design, &p.arc_bc);
    let poly = polygon(&p);
    for step in p.steps.iter().step_by(37) {
        let theta = step.n as f64 * p.step_angle();
        let at = cable_path(&poly.points, &design, theta).expect("the cable wraps");
        let (first, last) = (at.wrap[0], at.wrap[at.wrap.len() - 1]);
        let law_at = law.at(theta).expect("law");
        assert_near!(line_distance(last, design.e), law_at.e.p, 1e-9);
        assert_near!(line_distance(design.f, first), law_at.p, 1e-9);
    }
}

/// Turns of a closed polygon: every one left (or straight), and once round in total.
fn assert_convex(poly: &[Point2], what: &str) {
    let n = poly.len();
    let mut total = 0.0;
    for i in 0..n {
        let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        let (u, v): (Vec2, Vec2) = (b - a, c - b);
        assert!(u.norm() > 0.0, "{what}: repeated vertex {i}");
        assert!(
            cross(u, v) >= -1e-12 * u.norm() * v.norm(),
            "{what}: right turn at vertex {i} ({b:?})"
        );
        total += signed_angle(u, v);
    }
    assert_near!(total, std::f64::consts::TAU, 1e-9);
}

#[test]
fn envelope_outlines_are_convex() {
    for design in geometries() {
        for n in [90, 450] {
            let p = solve(&design, &options(n));
            assert!(p.satisfied());
            assert!(diagnostics(&p).closure_convex);
            let poly = polygon(&p).points;
            let what = format!("{design:?} N = {n}");
            assert_convex(&poly, &what);
            // No part of the pulley reaches as far from O as a pin.
            let reach = poly.iter().map(|v| v.coords.norm()).fold(0.0, f64::max);
            let pins = design.f.coords.norm().min(design.e.coords.norm());
            assert!(
                reach < pins,
                "{what}: outline radius {reach} ≥ pin distance {pins}"
            );
        }
    }
}

/// A is where the last design line meets −x (Θ = 90°); B starts Arc AB, so `arc_ab` leaves it
/// out; the corner at B spans the forced interval.
#[test]
fn ends_and_corners_of_the_paper_optimum() {
    let p = solve(&Design::paper_optimum(), &options(90));
    let a = *p.arc_ab.last().expect("A");
    assert_near!(a.y, 0.0, 1e-12);
    assert!(a.x < 0.0);
    assert!(dist(p.arc_ab[0], p.arc_bc.b()) > crate::geom::eps::SAME_POINT);
    let d = diagnostics(&p);
    let at_b = d.corners[0];
    assert_eq!(at_b.between.0, Source::TangentAtB);
    assert_near!(dist(at_b.position, p.arc_bc.b()), 0.0, 1e-9);
    assert_near!(at_b.normals.0, d.psi_b, 0.0);
    assert!(at_b.turn > 0.4);
    // Every corner turns the outline the right way.
    assert!(d.corners.iter().all(|c| c.turn > 0.0));
    assert_eq!(p.steps.len(), 90);
    assert!(p.steps.iter().all(|s| s.bound.is_none() && s.b_u.is_nan()));
}

#[test]
fn evaluate_agrees_with_solve() {
    for design in geometries() {
        let p = solve(&design, &options(90));
        assert_eq!(evaluate(&design, &options(90)), p.summary);
        assert_near!(
            p.steps.last().expect("steps").e_t,
            p.summary.errors.e_final,
            0.0
        );
    }
}

/// Issue 23: for an Arc BC span other than 90° the lines "through B" (the tangent at B and the
/// E-side limit) pass through B itself, so the first corner of Arc AB lies on the tangent of
/// Arc BC at B, not on a parallel line through (0, B_y). The range-120 layout
/// (configs/range-120.yaml) with spans of 120°, 100° and 105°.
#[test]
fn lines_through_b_pass_through_b_for_any_span() {
    for (range, span) in [(120.0f64, 120.0f64), (100.0, 100.0), (120.0, 105.0)] {
        let design = Design {
            range: range.to_radians(),
            span: span.to_radians(),
            f: Point2::new(-30.0, -40.0),
            e: Point2::new(36.0, -25.0),
            l_oc: 36.0,
            dc: 0.0,
            ..Design::paper_optimum()
        };
        let p = solve(&design, &options(450));
        let d = diagnostics(&p);
        let at_b = d.corners[0];
        assert_eq!(at_b.between.0, Source::TangentAtB, "span {span}°");
        let b = p.arc_bc.b();
        assert_near!(b.coords.norm(), 36.0, 1e-9);
        let normal = Vec2::new(at_b.normals.0.cos(), at_b.normals.0.sin());
        // The corner's offset from B across the tangent at B.
        assert_near!(normal.dot(&(at_b.position - b)), 0.0, 1e-9);
    }
}
