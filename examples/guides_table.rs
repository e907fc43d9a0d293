//! The round-guide table of docs/guides.md: for each config, the true e_peak of the outline designed for
//! point pins but built with posts (the rotation check with the cable wrapped on them), and of
//! the outline the same method designs for the posts, each with what it becomes when built (the
//! tolerance budget's design-source and all-source Monte Carlo p95, the spec's `tolerances:`). Posts at both pins, routing A (the cable
//! arrives at F travelling +x and turns counter-clockwise round it; turns clockwise round E and
//! leaves travelling −y).
//!
//! `cargo run --release --example guides_table` prints it.

use pulleygen::check::{self, Limits};
use pulleygen::model::guide::{Guide, Guides, Sense};
use pulleygen::profile::{self, Profile, outline};
use pulleygen::spec::Spec;
use pulleygen::tolerance::BUDGET_ANGLES_PER_STEP;
use pulleygen::tolerance::{self, RigModel};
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

/// "p95 design / all" of `outline_of`'s closed outline built with `design`'s guides.
fn as_built(spec: &Spec, outline_of: &Profile, design: &pulleygen::Design) -> String {
    let tolerance = Limits::from_part(&spec.part).chord_tolerance;
    let poly = outline::close(outline_of).contour.flatten(tolerance);
    let model = RigModel::new(
        &poly.points,
        design,
        spec.solver.steps,
        BUDGET_ANGLES_PER_STEP,
    );
    match tolerance::budget(&model, &spec.tolerances, spec.upper_pulley_radius) {
        Ok(b) => format!(
            "p95 {:.4} / {:.4} mm",
            b.monte_carlo.design.p95, b.monte_carlo.all.p95
        ),
        Err(e) => format!("no budget: {e}"),
    }
}

fn main() {
    println!("true e_peak; in brackets the design-source / all-source p95 as built\n");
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
            let as_built_check = check::run(&built, &outline::close(&point), &limits);
            let designed_design = pulleygen::Design {
                guides,
                ..spec.design
            };
            let designed = profile::solve(&designed_design, &spec.solver);
            let checked = check::run(&designed, &outline::close(&designed), &limits);
            let show = |v: &check::Validation, built: String| {
                let e = v.rotation.peak.error;
                if v.passed() {
                    format!("{e:+.6} mm ({built})")
                } else {
                    format!("{e:+.6} mm (fails validation; {built})")
                }
            };
            println!(
                "| {config} | {} | {diameter} mm post, {cable} mm cable (wrap radius {} mm) | {} | {} |",
                spec.solver.method.name(),
                0.5 * (diameter + cable),
                show(&as_built_check, as_built(&spec, &point, &designed_design)),
                show(&checked, as_built(&spec, &designed, &designed_design))
            );
        }
    }
}
