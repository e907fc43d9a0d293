use super::*;
use crate::geom::tests::assert_near;
use std::f64::consts::PI;

/// A contour of `points` with every segment `Sampled`, closed.
fn sampled(points: Vec<Point2>) -> Contour<Trace> {
    let n = points.len();
    Contour::straight(points, vec![Trace::Sampled; n])
}

/// The largest tangent-angle jump (radians) between consecutive arcs of `c`, over the joins
/// where both neighbours are arcs.
fn largest_tangent_jump(c: &Contour) -> f64 {
    let segs: Vec<Segment> = c.segments().collect();
    let n = segs.len();
    (0..n)
        .filter(|&i| segs[i].bulge() != 0.0 && segs[(i + 1) % n].bulge() != 0.0)
        .map(|i| signed_angle(segs[i].end_tangent(), segs[(i + 1) % n].start_tangent()).abs())
        .fold(0.0, f64::max)
}

/// Distance from `q` to the curve `curve(θ)` (derivative `d`), by Newton on (C(θ) − q)·C′(θ) = 0
/// from the nearest of `guesses` parameters.
fn curve_distance(
    q: Point2,
    curve: impl Fn(f64) -> Point2,
    d: impl Fn(f64) -> Vec2,
    dd: impl Fn(f64) -> Vec2,
    guesses: &[f64],
) -> f64 {
    let mut t = guesses
        .iter()
        .copied()
        .min_by(|a, b| (curve(*a) - q).norm().total_cmp(&(curve(*b) - q).norm()))
        .expect("guesses");
    for _ in 0..20 {
        let r = curve(t) - q;
        let f = r.dot(&d(t));
        let df = d(t).dot(&d(t)) + r.dot(&dd(t));
        t -= f / df;
    }
    (curve(t) - q).norm()
}

/// Points along every segment of `c`, 64 per segment.
fn along(c: &Contour) -> Vec<Point2> {
    along_segments(c.segments())
}

fn along_segments(segments: impl Iterator<Item = Segment>) -> Vec<Point2> {
    segments
        .flat_map(|s| match s {
            Segment::Line { start, end } => (0..=64)
                .map(|k| start + (end - start) * (k as f64 / 64.0))
                .collect(),
            Segment::Arc(a) => (0..=64)
                .map(|k| a.point_at(k as f64 / 64.0))
                .collect::<Vec<_>>(),
        })
        .collect()
}

fn contour_distance(p: Point2, c: &Contour) -> f64 {
    c.segments()
        .map(|s| segment_distance(p, &s))
        .fold(f64::INFINITY, f64::min)
}

/// An ellipse of semi-axes 30 and 18 sampled at 20 000 points (chords within 1e-6 mm of it):
/// the fit's own measure and the closed form both put every arc within the tolerance, the arcs
/// join with one tangent, and there are few of them.
#[test]
fn an_ellipse_fits_within_the_tolerance_of_its_closed_form() {
    let (a, b, tol) = (30.0, 18.0, 0.005);
    let m = 20_000;
    let curve = |t: f64| Point2::new(a * t.cos(), b * t.sin());
    let d = |t: f64| Vec2::new(-a * t.sin(), b * t.cos());
    let dd = |t: f64| Vec2::new(-a * t.cos(), -b * t.sin());
    let params: Vec<f64> = (0..m).map(|k| TAU * k as f64 / m as f64).collect();
    let fit = fit_arcs(&sampled(params.iter().map(|&t| curve(t)).collect()), tol);
    assert!(fit.deviation <= tol, "deviation {}", fit.deviation);
    assert_eq!(fit.lines, 0);
    assert!(
        fit.arcs < 80 && fit.arcs == fit.contour.len(),
        "{} arcs",
        fit.arcs
    );
    let coarse: Vec<f64> = (0..720).map(|k| TAU * k as f64 / 720.0).collect();
    let off_curve = along(&fit.contour)
        .into_iter()
        .map(|q| curve_distance(q, curve, d, dd, &coarse))
        .fold(0.0, f64::max);
    assert!(
        off_curve <= tol + 1e-6,
        "arcs {off_curve} mm from the ellipse"
    );
    let off_arcs = params
        .iter()
        .step_by(7)
        .map(|&t| contour_distance(curve(t), &fit.contour))
        .fold(0.0, f64::max);
    assert!(
        off_arcs <= tol + 1e-6,
        "ellipse {off_arcs} mm from the arcs"
    );
    // The measured deviation is a real one, not a bound far above it.
    assert!(off_curve > 0.1 * tol, "{off_curve}");
    let jump = largest_tangent_jump(&fit.contour);
    assert!(jump <= 1e-9, "tangent jump {jump} rad");
    assert!(fit.contour.bulges.iter().all(|b| b.abs() < 1.0));
    assert_near!(fit.contour.area(), PI * a * b, 2.0 * PI * a * tol);
}

/// An open spiral r = 10 + 2θ (θ ∈ [0, 3π]) sampled at 3 000 points, closed by an exact line:
/// the line is kept as it is, the spiral's arcs are within the tolerance of its closed form and
/// tangent-continuous, and a smaller tolerance takes more arcs.
#[test]
fn a_spiral_run_fits_and_the_exact_line_stays() {
    let r = |t: f64| 10.0 + 2.0 * t;
    let curve = |t: f64| Point2::new(r(t) * t.cos(), r(t) * t.sin());
    let d = |t: f64| {
        Vec2::new(
            2.0 * t.cos() - r(t) * t.sin(),
            2.0 * t.sin() + r(t) * t.cos(),
        )
    };
    let dd = |t: f64| {
        Vec2::new(
            -4.0 * t.sin() - r(t) * t.cos(),
            4.0 * t.cos() - r(t) * t.sin(),
        )
    };
    let m = 3000;
    let params: Vec<f64> = (0..=m).map(|k| 3.0 * PI * k as f64 / m as f64).collect();
    let mut c = Contour::default();
    for &t in &params[..m] {
        c.push(curve(t), 0.0, Trace::Sampled);
    }
    c.push(curve(params[m]), 0.0, Trace::Exact);
    let mut arcs = Vec::new();
    for tol in [0.005, 0.0005] {
        let fit = fit_arcs(&c, tol);
        assert!(fit.deviation <= tol, "deviation {}", fit.deviation);
        assert_eq!(fit.lines, 0);
        let last = fit.contour.len() - 1;
        assert_eq!(fit.contour.points[last], curve(params[m]));
        assert_eq!(fit.contour.bulges[last], 0.0);
        assert_eq!(fit.contour.points[0], curve(0.0));
        let guesses: Vec<f64> = (0..=900).map(|k| 3.0 * PI * k as f64 / 900.0).collect();
        let off = along_segments(fit.contour.segments().take(last))
            .into_iter()
            .map(|q| curve_distance(q, curve, d, dd, &guesses))
            .fold(0.0, f64::max);
        assert!(
            off <= tol + 1e-5,
            "tol {tol}: arcs {off} mm from the spiral"
        );
        assert!(largest_tangent_jump(&fit.contour) <= 1e-9);
        arcs.push(fit.arcs);
    }
    assert!(arcs[1] > arcs[0], "{arcs:?}");
}

/// A 120° arc of radius 7 sampled at 200 points, between two exact lines to its centre: one
/// biarc of two arcs on the circle. A whole circle sampled all round: four quarter arcs.
#[test]
fn a_sampled_circle_fits_to_arcs_of_its_radius() {
    let (r, tol) = (7.0, 0.005);
    let at = |t: f64| Point2::new(r * t.cos(), r * t.sin());
    let mut c = Contour::default();
    for k in 0..200 {
        c.push(at(2.0 * PI / 3.0 * k as f64 / 199.0), 0.0, Trace::Sampled);
    }
    c.tags[199] = Trace::Exact;
    c.push(Point2::origin(), 0.0, Trace::Exact);
    let fit = fit_arcs(&c, tol);
    assert_eq!((fit.arcs, fit.lines, fit.contour.len()), (2, 0, 4));
    for s in fit.contour.segments().take(2) {
        let Segment::Arc(a) = s else { panic!("{s:?}") };
        assert_near!(a.radius, r, 1e-9);
        assert_near!(a.center.coords.norm(), 0.0, 1e-9);
        assert_near!(a.sweep, PI / 3.0, 1e-9);
    }
    // The arcs lie on the circle: the deviation is the chords' own sagitta at their midpoints.
    let sagitta = r * (1.0 - (PI / 3.0 / 199.0).cos());
    assert_near!(fit.deviation, sagitta, 1e-9);

    let circle = sampled((0..1000).map(|k| at(TAU * k as f64 / 1000.0)).collect());
    let fit = fit_arcs(&circle, tol);
    assert_eq!((fit.arcs, fit.lines), (4, 0));
    for s in fit.contour.segments() {
        let Segment::Arc(a) = s else { panic!("{s:?}") };
        assert_near!(a.radius, r, 1e-9);
        assert_near!(a.sweep, PI / 2.0, 1e-9);
    }
}

/// Corners cannot be fitted tangent-continuously: a sampled square keeps its corner chords as
/// lines, stays within the tolerance, and a contour with no sampled segment is returned as it is.
#[test]
fn corners_and_exact_contours() {
    let tol = 0.005;
    let mut square = Vec::new();
    for side in 0..4 {
        let (o, dir) = match side {
            0 => (Point2::new(0.0, 0.0), Vec2::new(1.0, 0.0)),
            1 => (Point2::new(10.0, 0.0), Vec2::new(0.0, 1.0)),
            2 => (Point2::new(10.0, 10.0), Vec2::new(-1.0, 0.0)),
            _ => (Point2::new(0.0, 10.0), Vec2::new(0.0, -1.0)),
        };
        square.extend((0..20).map(|k| o + dir * (k as f64 * 0.5)));
    }
    let fit = fit_arcs(&sampled(square.clone()), tol);
    assert!(fit.deviation <= tol, "{}", fit.deviation);
    assert!(fit.lines > 0);
    let off = along(&fit.contour)
        .into_iter()
        .map(|p| contour_distance(p, &Contour::polygon(square.clone())))
        .fold(0.0, f64::max);
    assert!(off <= tol, "{off}");
    let exact = Contour::circle(Point2::new(1.0, 2.0), 3.0);
    let tagged = Contour {
        points: exact.points.clone(),
        bulges: exact.bulges.clone(),
        tags: vec![Trace::Exact; 2],
    };
    let fit = fit_arcs(&tagged, tol);
    assert_eq!(fit.contour, exact);
    assert_eq!((fit.arcs, fit.lines, fit.deviation), (0, 0, 0.0));
}

#[test]
fn distance_to_an_arc_inside_and_outside_its_span() {
    // The upper half of the unit circle, counter-clockwise, and the lower half clockwise.
    for (bulge, inside) in [(1.0, Point2::new(0.0, 2.0)), (-1.0, Point2::new(0.0, -2.0))] {
        let s = Segment::Arc(Arc::from_bulge(
            Point2::new(1.0, 0.0),
            Point2::new(-1.0, 0.0),
            bulge,
        ));
        assert_near!(segment_distance(inside, &s), 1.0, 1e-12);
        let outside = Point2::new(0.0, -inside.y);
        assert_near!(segment_distance(outside, &s), (1.0f64 + 4.0).sqrt(), 1e-12);
    }
}
