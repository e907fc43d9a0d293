//! The fit of measured runs, through the library, on synthetic logs of configs/optimal.yaml: the
//! simulator deviates the rig, runs the exact cable-length model and adds seeded noise; the fit
//! must recover the deviations it was given (truth from the perturbation itself) within their
//! standard errors and leave a residual at the noise level.

use pulleygen::measured::fit::{self, Fit};
use pulleygen::measured::simulate::{self, Simulation};
use pulleygen::measured::{FitParam, Log, Params, Rig, log};
use pulleygen::{analysis, spec};
use std::path::{Path, PathBuf};

fn rig() -> (Rig, f64) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs/optimal.yaml");
    let analysis = analysis::analyse(spec::load(&path).expect("loads"));
    let range = analysis.spec.design.range;
    (Rig::of(&analysis).expect("a rig"), range)
}

/// The simulated log of `truth`, read back through the CSV reader.
fn run(rig: &Rig, range: f64, truth: Params, noise: f64, seed: u64, both: bool) -> Log {
    let sim = Simulation {
        truth,
        noise_mm: noise,
        seed,
        step_deg: 1.0,
        both_ways: both,
    };
    let text = simulate::simulate(rig, range, &sim, "test").expect("simulates");
    let run = log::parse(Path::new("sim.csv"), &text, range).expect("reads back");
    Log { runs: vec![run] }
}

fn within_two_se(f: &Fit, truth: &Params) {
    for q in &f.asked {
        let e = f.estimates[*q as usize]
            .unwrap_or_else(|| panic!("{} is null: {:?}", q.key(), f.notes));
        let off = (e.value - truth.get(*q)).abs();
        assert!(
            off <= 2.0 * e.std_error,
            "{}: fitted {} ± {}, truth {} ({:.2} standard errors off)",
            q.key(),
            e.value,
            e.std_error,
            truth.get(*q),
            off / e.std_error
        );
    }
}

const ISSUE_SET: [FitParam; 5] = [
    FitParam::PinFDx,
    FitParam::PinFDy,
    FitParam::Phase,
    FitParam::Backlash,
    FitParam::LengthOffset,
];

#[test]
fn recovers_the_perturbation_within_two_standard_errors() {
    let (rig, range) = rig();
    let truth = simulate::parse_perturb("pin_f=+0.2,-0.1;phase=0.3;backlash=0.4").expect("parses");
    let sigma = 0.005;
    let f = fit::fit(&rig, &run(&rig, range, truth, sigma, 7, true), &ISSUE_SET).expect("fits");
    assert_eq!(f.rank, 5, "{:?}", f.notes);
    within_two_se(&f, &truth);
    let ratio = f.residual_rms_mm / sigma;
    assert!(
        (0.8..=1.2).contains(&ratio),
        "residual RMS {} against σ {sigma}",
        f.residual_rms_mm
    );
}

/// Without noise (the log's 1e-6 mm rounding only) the fit lands on the truth: the simulator and
/// the fit share one model, and Gauss–Newton converges on its nonlinearity.
#[test]
fn noise_free_runs_give_the_truth() {
    let (rig, range) = rig();
    let truth =
        simulate::parse_perturb("pin_f=+0.2,-0.1;phase=0.3;backlash=0.4;length_offset=0.01")
            .expect("parses");
    let f = fit::fit(&rig, &run(&rig, range, truth, 0.0, 1, true), &ISSUE_SET).expect("fits");
    for q in ISSUE_SET {
        let e = f.estimates[q as usize].expect("fitted");
        assert!(
            (e.value - truth.get(q)).abs() < 2e-3,
            "{}: {} vs {}",
            q.key(),
            e.value,
            truth.get(q)
        );
    }
    assert!(f.residual_rms_mm < 1e-6, "{}", f.residual_rms_mm);
}

#[test]
fn the_unperturbed_run_leaves_the_noise() {
    let (rig, range) = rig();
    let sigma = 0.005;
    let log = run(&rig, range, Params::default(), sigma, 11, true);
    let f = fit::fit(&rig, &log, &fit::DEFAULT).expect("fits");
    let ratio = f.residual_rms_mm / sigma;
    assert!(
        (0.8..=1.2).contains(&ratio),
        "residual RMS {} against σ {sigma}",
        f.residual_rms_mm
    );
    within_two_se(&f, &Params::default());
    assert!(f.trustworthy, "{:?}", f.notes);
}

/// Both pins turned about O and a phase offset are one deviation: asked together they come out
/// null, with the degeneracy stated; so are a joint-pulley radius change and a linear term.
#[test]
fn degenerate_sets_are_null_and_stated() {
    let (rig, range) = rig();
    let log = run(&rig, range, Params::default(), 0.005, 3, true);
    let asked = [
        FitParam::PinFDx,
        FitParam::PinFDy,
        FitParam::PinEDx,
        FitParam::PinEDy,
        FitParam::Phase,
        FitParam::PulleyRadius,
        FitParam::Linear,
        FitParam::LengthOffset,
    ];
    let f = fit::fit(&rig, &log, &asked).expect("fits");
    assert_eq!(f.rank, asked.len() - 2, "{:?}", f.degeneracies);
    assert!(!f.trustworthy);
    for q in [FitParam::Phase, FitParam::PulleyRadius, FitParam::Linear] {
        assert!(f.estimates[q as usize].is_none(), "{} fitted", q.key());
    }
    let said = f.degeneracies.join("\n");
    assert!(
        said.contains("turning both pins about O by δ is the same as a phase offset δ"),
        "{said}"
    );
    assert!(said.contains("a joint pulley radius change δ"), "{said}");
    assert!(f.estimates[FitParam::LengthOffset as usize].is_some());
}

#[test]
fn backlash_needs_runs_back() {
    let (rig, range) = rig();
    let log = run(&rig, range, Params::default(), 0.005, 5, false);
    let f = fit::fit(&rig, &log, &[FitParam::Backlash, FitParam::LengthOffset]).expect("fits");
    assert!(f.estimates[FitParam::Backlash as usize].is_none());
    assert!(
        f.notes
            .iter()
            .any(|n| n.contains("backlash needs runs back and forth")),
        "{:?}",
        f.notes
    );
}

/// The same seed gives the same bytes; another seed other noise.
#[test]
fn simulation_is_reproducible() {
    let (rig, range) = rig();
    let sim = |seed| Simulation {
        truth: Params::default(),
        noise_mm: 0.005,
        seed,
        step_deg: 1.0,
        both_ways: true,
    };
    let a = simulate::simulate(&rig, range, &sim(7), "t").expect("simulates");
    assert_eq!(
        a,
        simulate::simulate(&rig, range, &sim(7), "t").expect("simulates")
    );
    assert_ne!(
        a,
        simulate::simulate(&rig, range, &sim(8), "t").expect("simulates")
    );
}
