//! configs/concentric.yaml: two concentric arcs (dc = 0, p_F = R − r1), whose Arc AB runs past
//! the paper's D, so that its closure is the one cut by the cable lines.
//!
//! Independently of the program's closure and rotation check, this file lays the cable by brute
//! force on the exported polygon's Arc BC and Arc AB vertices at 4N angles (the tangent from each
//! pin is the vertex with every other on one side), and checks: the outline is convex, every
//! closure vertex is inside every cable line (the end points A and C are on the cable's parts),
//! the default closure's D would not be, and the cable length so found, with r1·θ, does not
//! change by more than 0.001 mm over the range.

use crate::common::*;
use pulleygen::check::{self, Limits};
use pulleygen::geom::{Contour, Point2, Segment, Vec2, cross, rot_ccw};
use pulleygen::part;
use pulleygen::profile::outline::Section;
use pulleygen::profile::{self, outline};

/// A cable line: the pulley lies where `n·x ≤ p`.
struct Line {
    n: Vec2,
    p: f64,
}

impl Line {
    /// The line through `a` and `b` with the pulley on the right of a → b.
    fn through(a: Point2, b: Point2) -> Line {
        let u = (b - a) / (b - a).norm();
        let n = Vec2::new(-u.y, u.x);
        Line {
            n,
            p: n.dot(&a.coords),
        }
    }

    fn slack(&self, x: Point2) -> f64 {
        self.p - self.n.dot(&x.coords)
    }
}

/// The cable over `cable` (the Arc BC and Arc AB vertices, counter-clockwise) at joint angle
/// `theta`: the F and E lines and the cable length from F to E.
fn lay(cable: &[Point2], f: Point2, e: Point2, theta: f64) -> (Line, Line, f64) {
    let (f, e) = (rot_ccw(f, theta), rot_ccw(e, theta));
    // From F the cable wraps clockwise: every vertex on the right of F → contact.
    let mut tf = 0;
    for (k, &v) in cable.iter().enumerate() {
        if cross(cable[tf] - f, v - f) > 0.0 {
            tf = k;
        }
    }
    // Towards E: every vertex on the right of contact → E, i.e. on the left seen from E.
    let mut te = 0;
    for (k, &v) in cable.iter().enumerate() {
        if cross(cable[te] - e, v - e) < 0.0 {
            te = k;
        }
    }
    assert!(
        te < tf,
        "the E contact comes before the F contact counter-clockwise"
    );
    let chain: f64 = (te..tf).map(|k| (cable[k + 1] - cable[k]).norm()).sum();
    let length = (cable[tf] - f).norm() + chain + (e - cable[te]).norm();
    (
        Line::through(f, cable[tf]),
        Line::through(cable[te], e),
        length,
    )
}

fn vertices_of(poly: &Contour<Section>, parts: &[Section]) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::new();
    for &part in parts {
        for i in poly.indices_of(part) {
            if out.last() != Some(&i) {
                out.push(i);
            }
        }
    }
    out
}

#[test]
fn concentric_closure_is_convex_clear_of_the_cable_and_exact() {
    let spec = pulleygen::spec::load(&root().join("configs/concentric.yaml")).expect("loads");
    let design = spec.design;
    let p = profile::solve(&design, &spec.solver);
    assert!(p.satisfied());
    let outline = outline::close(&p);
    let poly = outline.contour.flatten(spec.part.chord_tolerance);
    let v = &poly.points;
    let n = v.len();

    // Convex: every turn left, one full turn in all.
    let mut total = 0.0;
    for i in 0..n {
        let (a, b, c) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
        let (u, w) = (b - a, c - b);
        let turn = cross(u, w).atan2(u.dot(&w));
        assert!(
            turn >= -1e-12,
            "turns right by {turn} rad at vertex {i} {b:?}"
        );
        total += turn;
    }
    assert_near!(total, std::f64::consts::TAU, 1e-9);

    // Arc CD survives as a true arc of radius l_OC, from a D that is not the paper's.
    let corners = outline.corners();
    let arc_cd: Vec<usize> = outline.contour.indices_of(Section::ArcCd).collect();
    assert_eq!(arc_cd.len(), 2, "Arc CD is one segment");
    match outline.contour.segment(arc_cd[0]) {
        Segment::Arc(arc) => assert_near!(arc.radius, design.l_oc, 1e-12),
        other => panic!("Arc CD is {other:?}"),
    }
    assert!(corners.d.x > 1.0, "D = {:?}", corners.d);

    // The cable by brute force at 4N angles.
    let cable: Vec<Point2> = vertices_of(&poly, &[Section::ArcBc, Section::ArcAb])
        .iter()
        .map(|&i| v[i])
        .collect();
    let closure: Vec<usize> = vertices_of(&poly, &[Section::LineDa, Section::ArcCd]);
    let (a, c) = (closure[0], *closure.last().expect("C"));
    assert_eq!((v[a], v[c]), (corners.a, corners.c));
    let angles = 4 * spec.solver.steps;
    let r1 = design.r1;
    let mut base = None;
    let mut worst_error: f64 = 0.0;
    let mut default_d_cut = false;
    for j in 0..=angles {
        let theta = design.range * j as f64 / angles as f64;
        let (f_line, e_line, length) = lay(&cable, design.f, design.e, theta);
        let base = *base.get_or_insert(length);
        worst_error = worst_error.max((length - base + r1 * theta).abs());
        for line in [&f_line, &e_line] {
            for &i in &closure {
                let slack = line.slack(v[i]);
                if i == a || i == c {
                    assert!(slack >= -1e-9, "end {i} outside by {slack} at {theta}");
                } else {
                    assert!(
                        slack > 1e-6,
                        "closure vertex {i} {:?}: {slack} at {theta}",
                        v[i]
                    );
                }
            }
            default_d_cut |= line.slack(Point2::new(0.0, -design.l_oc)) < -1.0;
        }
    }
    assert!(default_d_cut, "the paper's D lies across a cable line");
    assert!(worst_error <= 1e-3, "length error {worst_error} mm");

    // The program's own checks agree: validation passes and the rotation check's error is small,
    // and the part (bore, set screw, hub inside the groove bottom) builds.
    let validation = check::run(&p, &outline, &Limits::default());
    let errors: Vec<_> = validation.at_least(check::Severity::Error).collect();
    assert!(validation.passed(), "{errors:?}");
    assert!(validation.rotation.peak.error.abs() <= 1e-3);
    assert!(part::build(&outline, &spec.part, spec.design.span).is_ok());
}
