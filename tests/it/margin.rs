//! `solver.margin_deg`: Arc AB synthesised past both ends of the range keeps the F contact on
//! it when the pulley is out of phase with the joint. Checked without the tolerance model: a
//! phase offset δ is the same rig as both pins turned about O by −δ (the pulley frame turns by
//! δ relative to the pins), so the rotation check of the exported outline with the pins turned
//! gives the out-of-phase error directly.

use pulleygen::check::{self, Limits};
use pulleygen::geom::Point2;
use pulleygen::profile::{self, outline};

fn turned(p: Point2, by: f64) -> Point2 {
    let (s, c) = by.sin_cos();
    Point2::new(c * p.x - s * p.y, s * p.x + c * p.y)
}

/// |e_peak| of the concentric design (dc = 0, pin F low) with margin `margin_deg`, its pins
/// turned about O by `by_deg`.
fn peak(margin_deg: f64, by_deg: f64) -> f64 {
    let spec = pulleygen::spec::parse(
        &format!(
            "pulleygen: 1\nname: m\njoint: {{range_deg: 90, pulley_radius: 13}}\n\
             pins: {{f: [-45, -40], e: [30, -20]}}\narc_bc: {{l_oc: 30, dc: 0}}\n\
             solver: {{method: envelope, steps: 450, margin_deg: {margin_deg}}}\n"
        ),
        std::path::Path::new("m.yaml"),
    )
    .expect("spec");
    let p = profile::solve(&spec.design, &spec.solver);
    assert!(p.satisfied());
    let closed = outline::close(&p);
    let mut moved = p.clone();
    moved.design.f = turned(p.design.f, by_deg.to_radians());
    moved.design.e = turned(p.design.e, by_deg.to_radians());
    check::run(&moved, &closed, &Limits::from_part(&spec.part))
        .rotation
        .peak
        .error
        .abs()
}

/// Pins turned −0.5° (at θ = 0 the F contact then lies before the synthesised arc without a
/// margin): the margin takes the error from the B-side
/// transition away. Turned +0.5° the E contact runs past B at the end of the range, which no
/// Arc AB can help (Arc BC spans exactly the range): the error stays, with or without margin.
#[test]
fn a_margin_keeps_the_f_contact_on_arc_ab_out_of_phase() {
    let (plain, widened) = (peak(0.0, -0.5), peak(1.0, -0.5));
    assert!(plain > 5e-4, "{plain}");
    assert!(widened < 1e-4, "{widened}");
    let (plain, widened) = (peak(0.0, 0.5), peak(1.0, 0.5));
    assert!((plain - widened).abs() < 1e-4, "{plain} {widened}");
    // In phase the margin changes nothing the cable touches.
    assert!((peak(0.0, 0.0) - peak(1.0, 0.0)).abs() < 1e-5);
}
