//! Property tests over random valid designs: the solver never panics, satisfied results are
//! finite, and a failure always names a step inside the run.

use crate::common::{DesignRanges, valid_design};
use proptest::prelude::*;
use pulleygen::{Design, FirstConvexityPoint, Point2, SolverOptions, Unsolvable, profile};

fn design() -> impl Strategy<Value = Design> {
    valid_design(DesignRanges {
        fx: -120.0..-30.0,
        fy: -15.0..20.0,
        ex: 5.0..60.0,
        ey: -50.0..-3.0,
        l_oc: 10.0..50.0,
        dc: -0.3..0.15,
        r1: 1.0..30.0,
        range_deg: 5.0..180.0,
    })
}

fn options() -> impl Strategy<Value = SolverOptions> {
    (
        2usize..600,
        prop_oneof![
            Just(FirstConvexityPoint::Arc2),
            Just(FirstConvexityPoint::Arc1),
            Just(FirstConvexityPoint::None)
        ],
        prop_oneof![Just(Unsolvable::Clamp), Just(Unsolvable::Fail)],
    )
        .prop_map(|(steps, first_convexity_point, unsolvable)| SolverOptions {
            steps,
            first_convexity_point,
            unsolvable,
            ..SolverOptions::default()
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn solver_never_panics_and_satisfied_results_are_finite(d in design(), o in options()) {
        let p = profile::solve(&d, &o);
        let e = p.summary.errors;
        match p.summary.failure {
            None => {
                prop_assert_eq!(p.steps.len(), o.steps);
                prop_assert_eq!(p.arc_ab.len(), o.steps);
                prop_assert!(e.e_peak.is_finite() && e.e_max_eq21.is_finite() && e.e_final.is_finite());
                prop_assert!(p.arc_ab.iter().all(|q| q.x.is_finite() && q.y.is_finite()));
                prop_assert!(p.steps.iter().all(|s| s.y.is_finite() && s.e_t.is_finite()));
                prop_assert!(e.e_peak.abs() >= e.e_final.abs());
            }
            Some(f) => {
                prop_assert!(f.step >= 1 && f.step <= o.steps);
                prop_assert_eq!(p.steps.len(), f.step - 1);
            }
        }
        prop_assert_eq!(profile::evaluate(&d, &o), p.summary);
    }
}

/// Designs around the paper's search ranges, where most sets are satisfied.
fn paper_like_design() -> impl Strategy<Value = Design> {
    (
        (-100.0..-45.0f64, 0.0..10.0f64),
        (-40.0..-10.0f64, 20.0..40.0f64),
        (-0.2..0.0f64, 8.0..16.0f64),
    )
        .prop_map(|((fx, fy), (ey, l_oc), (dc, r1))| Design {
            ratio: 1.0,
            home: 0.0,
            span: std::f64::consts::FRAC_PI_2,
            range: std::f64::consts::FRAC_PI_2,
            r1,
            f: Point2::new(fx, fy),
            e: Point2::new(l_oc, ey),
            l_oc,
            dc,
            guides: pulleygen::model::guide::Guides::POINTS,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    /// The independent rotation check of the as-exported outline agrees with the method's
    /// running e_t to 1e-6 mm wherever the cable's contacts stay on their arcs.
    #[test]
    fn rotation_check_agrees_with_running_error(d in paper_like_design(), steps in 30usize..200) {
        use pulleygen::profile::outline;
        use pulleygen::check::{self, Check, Limits};
        let o = SolverOptions { steps, ..SolverOptions::default() };
        let p = profile::solve(&d, &o);
        prop_assume!(p.satisfied());
        let v = check::run(&p, &outline::close(&p), &Limits::default());
        let off_arc = v.findings().iter().any(|f| f.check == Check::Contact);
        prop_assume!(!off_arc);
        prop_assert!(
            v.rotation.max_disagreement <= 1e-6,
            "check and e_t differ by {:.3e} mm at step {} for {d:?}",
            v.rotation.max_disagreement,
            v.rotation.max_disagreement_step
        );
    }
}
