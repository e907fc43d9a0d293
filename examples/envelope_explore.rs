//! Explores the envelope method over the paper's ranges and beyond, ranked by the validator's
//! rotation check (what `configs/envelope-search.yaml` is meant to find), and prints what it
//! finds; it asserts nothing.
//!
//! `cargo run --release --example envelope_explore -- WHAT`, WHAT one of
//! - `explore`: the paper's wide grid, then a wider one ("beyond": Fy down to −20, dc −0.3 …
//!   0.1); for each, how many sets pass validation with an outline radius ≤ 40 mm, the 15 best
//!   at N = 90 and the 10 best re-checked at N = 450 (e_peak, E1, radius, F, Ey, l_OC, dc);
//! - `fine`: the same for a refined grid around the envelope optimum;
//! - `against-paper`: on how many of the sets the paper's method satisfies on its wide grid the
//!   envelope's true error is smaller (and how many of those pass validation), and how long one
//!   solve (N = 450) and one evaluation (N = 90, 450) take.
//!
//! Slow: minutes for `explore` on two cores.

use pulleygen::check::{self, Limits};
use pulleygen::profile::{self, outline};
use pulleygen::{Design, Method, Point2, SolverOptions};
use rayon::prelude::*;

fn options(steps: usize) -> SolverOptions {
    SolverOptions {
        method: Method::Envelope,
        steps,
        ..SolverOptions::default()
    }
}

/// (rotation-checked e_peak, outline radius, validation passed, E1).
fn checked(design: &Design, steps: usize) -> (f64, f64, bool, f64) {
    let p = profile::solve(design, &options(steps));
    let o = outline::close(&p);
    let v = check::run(&p, &o, &Limits::default());
    let radius = o
        .contour
        .flatten(0.005)
        .points
        .iter()
        .map(|v| v.coords.norm())
        .fold(0.0, f64::max);
    let e1 = p.envelope.as_ref().map_or(f64::NAN, |d| d.e1);
    (v.rotation.peak.error, radius, v.passed(), e1)
}

fn design(fx: f64, fy: f64, ey: f64, l_oc: f64, dc: f64) -> Design {
    Design {
        f: Point2::new(fx, fy),
        e: Point2::new(l_oc, ey),
        l_oc,
        dc,
        ..Design::paper_optimum()
    }
}

fn steps(min: f64, max: f64, step: f64) -> Vec<f64> {
    let n = ((max - min) / step + 1e-9).floor() as usize;
    (0..=n).map(|i| min + step * i as f64).collect()
}

/// Every set of a grid, rotation-checked at N = 90; the best that pass validation with an
/// outline radius ≤ 40 mm, then re-checked at N = 450.
fn explore_grid(name: &str, sets: Vec<Design>) -> Vec<(f64, f64, f64, Design)> {
    let start = std::time::Instant::now();
    let mut all: Vec<(f64, f64, bool, f64, Design)> = sets
        .par_iter()
        .map(|d| {
            let (e, r, ok, e1) = checked(d, 90);
            (e, r, ok, e1, *d)
        })
        .collect();
    all.retain(|t| t.2 && t.1 <= 40.0);
    all.sort_by(|a, b| a.0.abs().total_cmp(&b.0.abs()));
    println!(
        "{name}: {} sets, {} pass with radius ≤ 40, in {:?}",
        sets.len(),
        all.len(),
        start.elapsed()
    );
    for (e, r, _, e1, d) in all.iter().take(15) {
        println!(
            "  N = 90: e_peak {e:+.6} E1 {e1:.6} radius {r:.2} F {:?} Ey {} l_oc {} dc {:.3}",
            d.f, d.e.y, d.l_oc, d.dc
        );
    }
    let mut fine: Vec<(f64, f64, f64, Design)> = all
        .iter()
        .take(10)
        .map(|(_, _, _, _, d)| {
            let (e, r, _, e1) = checked(d, 450);
            (e, r, e1, *d)
        })
        .collect();
    fine.sort_by(|a, b| a.0.abs().total_cmp(&b.0.abs()));
    for (e, r, e1, d) in &fine {
        println!(
            "  N = 450: e_peak {e:+.6} E1 {e1:.6} radius {r:.2} F {:?} Ey {} l_oc {} dc {:.3}",
            d.f, d.e.y, d.l_oc, d.dc
        );
    }
    fine
}

fn grid(fx: &[f64], fy: &[f64], ey: &[f64], l_oc: &[f64], dc: &[f64]) -> Vec<Design> {
    let mut sets = Vec::new();
    for &a in fx {
        for &b in fy {
            for &c in ey {
                for &l in l_oc {
                    for &k in dc {
                        sets.push(design(a, b, c, l, k));
                    }
                }
            }
        }
    }
    sets
}

fn explore() {
    explore_grid(
        "paper's wide grid",
        grid(
            &steps(-100.0, -45.0, 5.0),
            &steps(0.0, 10.0, 2.0),
            &steps(-40.0, -10.0, 5.0),
            &steps(20.0, 40.0, 2.0),
            &steps(-0.2, 0.0, 0.05),
        ),
    );
    explore_grid(
        "beyond",
        grid(
            &steps(-100.0, -40.0, 5.0),
            &steps(-20.0, 10.0, 2.0),
            &steps(-40.0, -10.0, 5.0),
            &steps(20.0, 40.0, 2.0),
            &steps(-0.3, 0.1, 0.05),
        ),
    );
}

fn explore_fine() {
    explore_grid(
        "refined",
        grid(
            &steps(-90.0, -40.0, 5.0),
            &steps(-20.0, 6.0, 2.0),
            &steps(-40.0, -30.0, 5.0),
            &steps(35.0, 40.0, 1.0),
            &steps(-0.14, -0.06, 0.01),
        ),
    );
}

/// The envelope against the paper's method on the paper's wide grid (N = 90): how often the
/// rotation-checked envelope beats the paper's e_peak on the sets that method satisfies, then
/// the time of one solve and one evaluation.
fn against_the_paper() {
    let sets = grid(
        &steps(-100.0, -45.0, 5.0),
        &steps(0.0, 10.0, 2.0),
        &steps(-40.0, -10.0, 5.0),
        &steps(20.0, 40.0, 2.0),
        &steps(-0.2, 0.0, 0.05),
    );
    let paper = SolverOptions {
        steps: 90,
        ..SolverOptions::default()
    };
    let rows: Vec<(f64, f64, bool)> = sets
        .par_iter()
        .filter_map(|d| {
            let s = profile::evaluate(d, &paper);
            s.satisfied().then(|| {
                let (e, _, ok, _) = checked(d, 90);
                (s.errors.e_peak, e, ok)
            })
        })
        .collect();
    let better = rows.iter().filter(|r| r.1.abs() < r.0.abs()).count();
    let better_valid = rows.iter().filter(|r| r.2 && r.1.abs() < r.0.abs()).count();
    println!(
        "paper satisfies {} sets; the envelope is better on {better} ({better_valid} of them pass validation)",
        rows.len()
    );
    let start = std::time::Instant::now();
    for _ in 0..20 {
        std::hint::black_box(profile::solve(&Design::paper_optimum(), &options(450)));
    }
    println!("solve N = 450: {:?} each", start.elapsed() / 20);
    let start = std::time::Instant::now();
    for _ in 0..20 {
        std::hint::black_box(profile::evaluate(&Design::paper_optimum(), &options(90)));
    }
    println!("evaluate N = 90: {:?} each", start.elapsed() / 20);
    let start = std::time::Instant::now();
    for _ in 0..20 {
        std::hint::black_box(profile::evaluate(&Design::paper_optimum(), &options(450)));
    }
    println!("evaluate N = 450: {:?} each", start.elapsed() / 20);
}

fn main() {
    let what = std::env::args().nth(1).unwrap_or_default();
    match what.as_str() {
        "explore" => explore(),
        "fine" => explore_fine(),
        "against-paper" => against_the_paper(),
        _ => {
            eprintln!("usage: envelope_explore explore | fine | against-paper");
            std::process::exit(2);
        }
    }
}
