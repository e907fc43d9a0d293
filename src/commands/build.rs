//! `pulleygen build SPEC [-o DIR]`: every output rendered in memory first, then each file
//! written atomically into DIR/<name>/.

use super::Outcome;
use anyhow::Context;
use pulleygen::export::{self, report};
use pulleygen::profile;
use pulleygen::spec;
use std::path::Path;

pub fn run(path: &Path, output: &Path) -> anyhow::Result<Outcome> {
    let spec = spec::load(path)?;
    let profile = profile::solve(&spec.design, &spec.solver);
    let mut json = Vec::new();
    report::write::<()>(&spec, &profile, None, &mut json)?;
    json.push(b'\n');
    let dir = output.join(&spec.name);
    std::fs::create_dir_all(&dir)
        .with_context(|| format!("cannot create the output folder {}", dir.display()))?;
    let file = dir.join("report.json");
    export::write_atomic(&file, &json)
        .with_context(|| format!("cannot write {}", file.display()))?;
    eprint!("{}", super::check::summary(&spec, &profile));
    eprintln!("wrote {}", file.display());
    Ok(if profile.satisfied() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}
