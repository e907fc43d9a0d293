//! Solves the paper's optimum at N = 450, validates it and writes the drawing.
//!
//! `cargo run --release --example draw [-- OUT.svg [N [DC]]]` (default /tmp/pulleygen-optimal.svg,
//! N = 450, the paper's dc = −0.09; another dc shows how a failing design is drawn).

use pulleygen::check::{self, Limits};
use pulleygen::profile::{self, outline};
use pulleygen::render::drawing::{DrawingInput, routing_angles, write};
use pulleygen::{Design, SolverOptions};
use std::io::BufWriter;

fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .unwrap_or_else(|| "/tmp/pulleygen-optimal.svg".to_string());
    let steps = args.next().and_then(|s| s.parse().ok()).unwrap_or(450);
    let mut design = Design::paper_optimum();
    if let Some(dc) = args.next().and_then(|s| s.parse().ok()) {
        design.dc = dc;
    }
    let started = std::time::Instant::now();
    let p = profile::solve(
        &design,
        &SolverOptions {
            steps,
            ..SolverOptions::default()
        },
    );
    let o = outline::close(&p);
    let solved = started.elapsed();
    let v = check::run(&p, &o, &Limits::default());
    let validated = started.elapsed();
    let poly = o.contour.flatten(v.limits.chord_tolerance);
    let cables = pulleygen::cable::cable_paths(&poly.points, &design, &routing_angles(&design));
    let input = DrawingInput {
        name: "optimal",
        profile: &p,
        errors: &p.summary.errors,
        outline: &o,
        validation: &v,
        cables: &cables,
        upper_pulley_radius: 15.0,
        methods: None,
        friction: 0.15,
        tolerance: None,
        pair: None,
    };
    write(&input, BufWriter::new(std::fs::File::create(&out)?))?;
    let drawn = started.elapsed();
    println!(
        "{out}: solve {solved:?}, +validate {:?}, +draw {:?}; rotation check: peak {:+.9} mm, \
         |check - e_t| <= {:.2e} mm",
        validated - solved,
        drawn - validated,
        v.rotation.peak.error,
        v.rotation.max_disagreement
    );
    Ok(())
}
