//! Raw numbers → a design that the spec loader would accept → solve: never panics, satisfied
//! results are finite. Reaches far corners of the geometry that text fuzzing rarely finds.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pulleygen::{Design, FirstConvexityPoint, Point2, SolverOptions, Unsolvable, profile};

fn unit(b: &[u8], i: usize) -> f64 {
    let mut w = [0u8; 2];
    w.copy_from_slice(&b[2 * i..2 * i + 2]);
    u16::from_le_bytes(w) as f64 / u16::MAX as f64
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 20 {
        return;
    }
    let u = |i| unit(data, i);
    let range = (0.1 + 179.9 * u(0)).to_radians();
    let design = Design {
        range,
        r1: 0.1 + 60.0 * u(1),
        // Belt ratios of GT2 pulleys from 10:40 to 40:10 teeth, the pulley's turn within the
        // loader's 180° for the paper's method; that method keeps B on +y.
        ratio: (0.25 + 3.75 * u(9)).min(std::f64::consts::PI / range),
        home: 0.0,
        span: std::f64::consts::FRAC_PI_2,
        f: Point2::new(-300.0 * u(2) - 1e-3, -150.0 + 300.0 * u(3)),
        e: Point2::new(-150.0 + 300.0 * u(4), -300.0 * u(5) - 1e-3),
        l_oc: 0.5 + 100.0 * u(6),
        dc: -1.0 + 2.0 * u(7),
        guides: pulleygen::model::guide::Guides::POINTS,
    };
    if design.radius_b() <= 0.0
        || design.f.coords.norm() <= design.arc_max_radius()
        || design.e.coords.norm() <= design.arc_max_radius()
    {
        return;
    }
    let options = SolverOptions {
        steps: 2 + (u(8) * 600.0) as usize,
        first_convexity_point: [
            FirstConvexityPoint::Arc2,
            FirstConvexityPoint::Arc1,
            FirstConvexityPoint::None,
        ][(data[18] % 3) as usize],
        unsolvable: [Unsolvable::Clamp, Unsolvable::Fail][(data[19] % 2) as usize],
        ..SolverOptions::default()
    };
    let p = profile::solve(&design, &options);
    if p.satisfied() {
        assert!(p.summary.errors.e_peak.is_finite(), "{design:?} {options:?}");
        assert!(p.arc_ab.iter().all(|q| q.x.is_finite() && q.y.is_finite()));
    }
});
