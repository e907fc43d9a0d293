//! Solves the paper's optimum at N = 450, validates it and writes the drawing.
//!
//! `cargo run --release --example draw [-- OUT.svg [N]]` (default /tmp/pulleygen-optimal.svg).

use pulleygen::export::svg::{DrawingInput, write};
use pulleygen::profile::{self, outline};
use pulleygen::validate::{self, Limits};
use pulleygen::{Design, SolverOptions};
use std::io::BufWriter;

fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .unwrap_or_else(|| "/tmp/pulleygen-optimal.svg".to_string());
    let steps = args.next().and_then(|s| s.parse().ok()).unwrap_or(450);
    let p = profile::solve(
        &Design::paper_optimum(),
        &SolverOptions {
            steps,
            ..SolverOptions::default()
        },
    );
    let o = outline::close(&p);
    let v = validate::run(&p, &o, &Limits::default());
    let input = DrawingInput {
        name: "optimal",
        profile: &p,
        outline: &o,
        validation: &v,
        upper_pulley_radius: 15.0,
    };
    write(&input, BufWriter::new(std::fs::File::create(&out)?))?;
    println!("{out}");
    Ok(())
}
