//! `pulleygen measured SPEC RUN.csv… [-o DIR] [--fit …]`: bench runs against the spec's
//! prediction, written as DIR/<name>/measured.svg and measured.json (both rendered in memory
//! first, then written as one set: `output::write_set`); `pulleygen simulate-run SPEC …`: a
//! synthetic log.

use super::{Outcome, output};
use anyhow::Context;
use pulleygen::analysis::{self, Analysis};
use pulleygen::export::Rendered;
use pulleygen::export::write::OutputSet;
use pulleygen::measured::compare::{self, Comparison};
use pulleygen::measured::simulate::{self, Simulation};
use pulleygen::measured::{FitParam, Log, Rig, log};
use pulleygen::render::measured as svg;
use pulleygen::report::measured as json;
use pulleygen::spec;
use std::io::Write;
use std::path::{Path, PathBuf};

fn rig(path: &Path) -> anyhow::Result<(Analysis, Rig)> {
    let analysis = analysis::analyse(spec::load(path)?);
    let rig = Rig::of(&analysis).with_context(|| path.display().to_string())?;
    Ok((analysis, rig))
}

/// The deviations `--fit` names, or what was expected.
fn fit_params(names: &[String]) -> anyhow::Result<Vec<FitParam>> {
    let mut out = Vec::new();
    for name in names {
        let params = FitParam::parse_name(name.trim()).with_context(|| {
            format!(
                "--fit {}: `{name}` is not a deviation: expected one of {}",
                names.join(","),
                FitParam::names()
            )
        })?;
        out.extend(params);
    }
    Ok(out)
}

/// The files `measured` writes into DIR/<name>/.
const SVG: &str = "measured.svg";
const JSON: &str = "measured.json";

pub fn run(
    spec_path: &Path,
    runs: &[PathBuf],
    out: &Path,
    fit: Option<&[String]>,
) -> anyhow::Result<Outcome> {
    output::install();
    let asked = fit.map(fit_params).transpose()?;
    let (analysis, rig) = rig(spec_path)?;
    let range = analysis.spec.design.range;
    let runs: Vec<_> = runs
        .iter()
        .map(|p| log::read(p, range))
        .collect::<Result<_, _>>()?;
    let c = compare::compare(&rig, Log { runs }, range, asked.as_deref())
        .with_context(|| format!("{}: cannot compare the runs", spec_path.display()))?;
    let title = format!(
        "{}: measured against predicted ({} run{})",
        analysis.spec.name,
        c.log.runs.len(),
        if c.log.runs.len() == 1 { "" } else { "s" }
    );
    let files = [
        Rendered::new(SVG, svg::to_string(&c, &title)),
        Rendered::new(JSON, json::to_string(&c)),
    ];
    let owns = |path: &str| path == SVG || path == JSON;
    let written = output::write_set(out, &OutputSet::of(&analysis.spec.name, &files, &owns))?;
    write!(std::io::stdout().lock(), "{}", summary(&analysis, &c))?;
    for f in &files {
        eprintln!("wrote {}", written.folder.join(&f.file_name).display());
    }
    output::report(&written);
    Ok(Outcome::Success)
}

fn summary(a: &Analysis, c: &Comparison) -> String {
    let row = |label: &str, s: &pulleygen::measured::stats::Stats| {
        format!(
            "  {label:<10} max |e| {:.4}  mean |e| {:.4}  RMS {:.4}  final {:+.4}  hysteresis {} mm\n",
            s.max_abs_mm,
            s.mean_abs_mm,
            s.rms_mm,
            s.final_mm,
            s.hysteresis_mm.map_or("-".into(), |h| format!("{h:.4}"))
        )
    };
    let mut s = format!(
        "{}: {} rows in {} run(s) ({} with length, {} with upper joint)\n",
        a.spec.name,
        c.observed.len(),
        c.log.runs.len(),
        c.readings.0,
        c.readings.1
    );
    s += &row("measured", &c.measured);
    s += &row("predicted", &c.predicted_stats);
    s += &row("difference", &c.difference);
    let k = &c.coupling;
    s += &format!(
        "  coupling   measured {}, from the length {}, predicted {:.3}° (circular pulley {:.2}°)\n",
        k.measured_deg
            .map_or("not logged".into(), |d| format!("{d:.3}°")),
        k.from_length_deg.map_or("-".into(), |d| format!("{d:.3}°")),
        k.predicted_deg,
        k.uncompensated_deg
    );
    let f = &c.fit;
    let asked: Vec<&str> = f.asked.iter().map(|p| p.name()).collect();
    s += &format!(
        "  fit ({}{}): rank {}, condition number {}, residual RMS {:.5} mm, σ̂ {:.5} mm{}\n",
        asked.join(","),
        if c.default_fit {
            ", the default set"
        } else {
            ""
        },
        f.rank,
        f.condition_number.map_or("∞".into(), |k| format!("{k:.1}")),
        f.residual_rms_mm,
        f.sigma_mm,
        if f.trustworthy {
            ""
        } else {
            "; NOT trustworthy"
        }
    );
    for p in FitParam::ALL {
        if let Some(e) = f.estimates[p as usize] {
            s += &format!(
                "    {:<20} {:+.5} ± {:.5} {}\n",
                p.key(),
                e.value,
                e.std_error,
                p.unit()
            );
        }
    }
    for d in &f.degeneracies {
        s += &format!("  degeneracy: {d}\n");
    }
    for n in &f.notes {
        s += &format!("  note: {n}\n");
    }
    s
}

/// The settings of `simulate-run`.
pub struct SimulateArgs {
    pub perturb: String,
    pub noise: f64,
    pub seed: u64,
    pub step_deg: f64,
    pub both_ways: bool,
}

pub fn simulate(
    spec_path: &Path,
    args: &SimulateArgs,
    out_file: Option<&Path>,
) -> anyhow::Result<Outcome> {
    output::install();
    let truth = simulate::parse_perturb(&args.perturb)?;
    let (analysis, rig) = rig(spec_path)?;
    let sim = Simulation {
        truth,
        noise_mm: args.noise,
        seed: args.seed,
        step_deg: args.step_deg,
        both_ways: args.both_ways,
    };
    let title = format!(
        "pulleygen simulate-run of {} ({}): a synthetic log, not a measurement",
        spec_path.display(),
        analysis.spec.name
    );
    let text = simulate::simulate(&rig, analysis.spec.design.range, &sim, &title)?;
    match out_file {
        Some(file) => {
            let written = output::write_file(file, text.as_bytes())?;
            eprintln!("wrote {}", file.display());
            output::report(&written);
        }
        None => std::io::stdout().lock().write_all(text.as_bytes())?,
    }
    Ok(Outcome::Success)
}
