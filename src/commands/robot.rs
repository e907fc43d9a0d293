//! `pulleygen robot ROBOT [-o DIR]`: the robot's files (`jobs::robot`), written into
//! DIR/<robot>/: each passing's folder <joint>-<cable>/, shafts/<joint>.stl, robot.json and
//! robot.svg, with what each step found printed as it is written.

use super::Outcome;
use anyhow::Context;
use pulleygen::analysis::pair::PairAnalysis;
use pulleygen::export;
use pulleygen::jobs::robot::{self as job, PassingRun};
use pulleygen::robot;
use std::path::Path;

pub fn run(path: &Path, output: &Path) -> anyhow::Result<Outcome> {
    let robot = robot::spec::load(path)?;
    let run = job::run(&robot)?;
    let dir = output.join(&robot.name);
    for (p, passing) in robot.passings.iter().zip(&run.passings) {
        match &passing.analysis {
            Some(a) => write_passing(passing, a, &dir.join(&passing.name))?,
            None => eprintln!("{}: the search {} kept no set", passing.name, p.spec_file.0),
        }
    }
    for c in &run.collisions {
        eprintln!("pulleygen: error: {}: {c}", robot.file.display());
    }
    for (shaft, part, bore, first, first_bore) in &run.bore_mismatches {
        eprintln!(
            "pulleygen: error: {}: on the {shaft} shaft, {part} has a {bore} mm bore and {first} \
             a {first_bore} mm one (part.bore.diameter): one shaft takes one bore",
            robot.file.display()
        );
    }
    let folder = dir.join("shafts");
    create(&folder)?;
    for f in &run.shafts {
        write(&folder.join(&f.file_name), &f.bytes)?;
    }
    write(&dir.join("robot.json"), &run.json)?;
    write(&dir.join("robot.svg"), run.svg.as_bytes())?;
    for a in &run.angles {
        eprintln!(
            "{}: upper-joint coupling {:.3}° with circular pulleys, {:.5}° designed",
            a.joint, a.before_deg, a.after_deg
        );
    }
    Ok(if run.passed() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

/// Writes a passing's files into `dir` and says how its pair `a` went.
fn write_passing(p: &PassingRun, a: &PairAnalysis, dir: &Path) -> anyhow::Result<()> {
    create(dir)?;
    for f in &p.files {
        write(&dir.join(&f.file_name), &f.bytes)?;
    }
    let status = if p.passed {
        "passed"
    } else {
        "FAILED (report.json has every finding)"
    };
    eprintln!(
        "{}: {status}; e_peak {:+.6} mm, partner {:+.6} mm; wrote {} files to {}",
        a.first.spec.name,
        a.first.validation.rotation.peak.error,
        a.partner.peak.error,
        p.files.len(),
        dir.display()
    );
    Ok(())
}

fn create(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the output folder {}", dir.display()))
}

fn write(file: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    export::write_atomic(file, bytes)
        .with_context(|| format!("cannot write {}", file.display()))?;
    eprintln!("wrote {}", file.display());
    Ok(())
}
