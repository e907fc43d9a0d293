//! The README's round-guide table: for each config, the true e_peak of the outline designed for
//! point pins but built with posts (the rotation check with the cable wrapped on them), and of
//! the outline the same method designs for the posts. Posts at both pins, routing A (the cable
//! arrives at F travelling +x and turns counter-clockwise round it; turns clockwise round E and
//! leaves travelling −y).
//!
//! `cargo run --release --example guides_table` prints it.

use pulleygen::guide::{Guide, Guides, Sense};
use pulleygen::profile::{self, outline};
use pulleygen::validate::{self, Limits};
use std::path::Path;

fn posts(diameter: f64, cable: f64) -> Guides {
    let guide = |sense, travel_deg: f64| Guide {
        diameter,
        wrap_radius: 0.5 * (diameter + cable),
        sense,
        travel: travel_deg.to_radians(),
    };
    Guides {
        f: Some(guide(Sense::Ccw, 0.0)),
        e: Some(guide(Sense::Cw, -90.0)),
    }
}

fn main() {
    println!(
        "| config | method | guides | point-designed outline, built with posts | designed for the posts |"
    );
    println!("|---|---|---|---|---|");
    for config in ["optimal", "envelope-optimal"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("configs/{config}.yaml"));
        let spec = pulleygen::spec::load(&path).expect("config loads");
        let limits = Limits::from_part(&spec.part);
        // (post diameter, cable diameter): wrap radius 0.5, 1 and 2 mm.
        for (diameter, cable) in [(0.5, 0.5), (1.0, 1.0), (3.0, 1.0)] {
            let guides = posts(diameter, cable);
            let point = profile::solve(&spec.design, &spec.solver);
            let mut built = point.clone();
            built.design.guides = guides;
            let as_built = validate::run(&built, &outline::close(&point), &limits);
            let designed_design = pulleygen::Design {
                guides,
                ..spec.design
            };
            let designed = profile::solve(&designed_design, &spec.solver);
            let checked = validate::run(&designed, &outline::close(&designed), &limits);
            let show = |v: &validate::Validation| {
                let e = v.rotation.peak.error;
                if v.passed() {
                    format!("{e:+.6} mm")
                } else {
                    format!("{e:+.6} mm (fails validation)")
                }
            };
            println!(
                "| {config} | {} | {diameter} mm post, {cable} mm cable (wrap radius {} mm) | {} | {} |",
                spec.solver.method.name(),
                0.5 * (diameter + cable),
                show(&as_built),
                show(&checked)
            );
        }
    }
}
