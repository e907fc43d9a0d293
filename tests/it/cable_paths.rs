//! The cable as drawn (`cable::cable_path`) on a solved outline with round guides.

use crate::common::{assert_near, root};
use pulleygen::profile::{self, outline};

/// With the posts of configs/posts-optimal.yaml the drawn cable is continuous: each guide
/// arc ends where the free line starts, and starts on the far-side run.
#[test]
fn guide_arcs_meet_the_free_lines() {
    let spec = pulleygen::spec::load(&root().join("configs/posts-optimal.yaml"))
        .expect("the config loads");
    let p = profile::solve(&spec.design, &spec.solver);
    let poly = outline::close(&p).contour.flatten(0.005);
    for angle in [0.0, 0.5, spec.design.range] {
        let path = pulleygen::cable::cable_path(&poly.points, &spec.design, angle)
            .expect("the cable wraps");
        let (fa, ea) = (path.f_arc.expect("guide F"), path.e_arc.expect("guide E"));
        assert_near!((fa.point(fa.end) - path.f_touch).norm(), 0.0, 1e-9);
        assert_near!((ea.point(ea.start) - path.e_touch).norm(), 0.0, 1e-9);
        assert!(fa.wrap > 0.0 && ea.wrap > 0.0);
        // The far-side run at F arrives along its travel direction, tangent at the start.
        let radial = fa.point(fa.start) - fa.centre;
        let u = pulleygen::Vec2::new(fa.travel.cos(), fa.travel.sin());
        assert_near!(radial.dot(&u), 0.0, 1e-9);
    }
}
