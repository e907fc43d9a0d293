//! `pulleygen robot ROBOT [-o DIR]`: the robot's files (`jobs::robot`), written as one set into
//! DIR/<robot>/ (`output::write_set`): each passing's folder <joint>-<cable>/,
//! shafts/<joint>.stl, robot.json and robot.svg; then what each step found, in that order.

use super::{Outcome, output};
use pulleygen::analysis::pair::PairAnalysis;
use pulleygen::export::write::OutputSet;
use pulleygen::jobs::robot::{self as job, PassingRun};
use pulleygen::robot;
use std::path::Path;

pub fn run(path: &Path, out: &Path) -> anyhow::Result<Outcome> {
    output::install();
    let robot = robot::spec::load(path)?;
    let run = job::run(&robot)?;
    let set = OutputSet {
        name: &robot.name,
        files: run.files(),
        owns: &job::owns,
    };
    let written = output::write_set(out, &set)?;
    let dir = &written.folder;
    for (p, passing) in robot.passings.iter().zip(&run.passings) {
        match &passing.analysis {
            Some(a) => say_passing(passing, a, &dir.join(&passing.name)),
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
    for f in &run.shafts {
        eprintln!("wrote {}", dir.join("shafts").join(&f.file_name).display());
    }
    eprintln!("wrote {}", dir.join("robot.json").display());
    eprintln!("wrote {}", dir.join("robot.svg").display());
    for a in &run.angles {
        eprintln!(
            "{}: upper-joint coupling {:.3}° with circular pulleys, {:.5}° designed",
            a.joint, a.before_deg, a.after_deg
        );
    }
    output::report(&written);
    Ok(if run.passed() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

/// Says which files of a passing are in `dir` and how its pair `a` went.
fn say_passing(p: &PassingRun, a: &PairAnalysis, dir: &Path) {
    for f in &p.files {
        eprintln!("wrote {}", dir.join(&f.file_name).display());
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
}
