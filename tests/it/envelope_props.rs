//! Property tests of the envelope method over random valid designs: it never panics, its
//! figures are finite, Arc AB always turns one way from Arc BC on (convex by construction), and
//! the closed outline is convex whenever the default closure's D lies inside Arc AB's lines
//! (and Arc BC meets Arc CD convexly at C, dc ≤ 0).

use crate::common::{DesignRanges, valid_design};
use proptest::prelude::*;
use pulleygen::geom::cross;
use pulleygen::profile::{self, outline};
use pulleygen::{Design, Method, Point2, SolverOptions};

fn design() -> impl Strategy<Value = Design> {
    valid_design(DesignRanges {
        fx: -120.0..-30.0,
        fy: -20.0..20.0,
        ex: 5.0..60.0,
        ey: -50.0..-3.0,
        l_oc: 10.0..50.0,
        dc: -0.3..0.15,
        r1: 1.0..30.0,
        range_deg: 20.0..150.0,
    })
}

/// Smallest cross product of consecutive unit edges along `points` (> 0: every turn left).
fn min_turn(points: &[Point2], closed: bool) -> f64 {
    let n = points.len();
    let count = if closed { n } else { n.saturating_sub(2) };
    (0..count)
        .map(|i| {
            let (a, b, c) = (points[i], points[(i + 1) % n], points[(i + 2) % n]);
            let (u, v) = (b - a, c - b);
            cross(u / u.norm(), v / v.norm())
        })
        .fold(f64::INFINITY, f64::min)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn envelope_is_finite_and_convex(d in design(), steps in 4usize..400) {
        let options = SolverOptions { method: Method::Envelope, steps, ..SolverOptions::default() };
        let p = profile::solve(&d, &options);
        prop_assert!(p.satisfied());
        prop_assert_eq!(p.steps.len(), steps);
        let e = p.summary.errors;
        prop_assert!(e.e_peak.is_finite() && e.e_max_eq21.is_finite() && e.e_final.is_finite());
        prop_assert!(p.arc_ab.iter().all(|q| q.x.is_finite() && q.y.is_finite()));
        let diag = p.envelope.as_ref().expect("diagnostics");
        prop_assert!(diag.e1.is_finite() && diag.e1 >= 0.0);
        // The last chord of Arc BC, B, then Arc AB: left turns only.
        let n = p.arc_bc.points.len();
        let mut chain = vec![p.arc_bc.points[n - 2], p.arc_bc.b()];
        chain.extend_from_slice(&p.arc_ab);
        prop_assert!(min_turn(&chain, false) >= -1e-12, "{:?}", chain);
        // With dc > 0 Arc BC leaves C turning right from Arc CD, whatever Arc AB is.
        if diag.closure_convex && d.dc <= 0.0 {
            let poly = outline::close(&p).contour.flatten(0.005).points;
            prop_assert!(min_turn(&poly, true) >= -1e-9);
        }
        prop_assert_eq!(profile::evaluate(&d, &options), p.summary);
    }
}
