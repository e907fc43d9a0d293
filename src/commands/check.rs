//! `pulleygen check SPEC [--json] [--no-budget]`.

use super::Outcome;

use pulleygen::jobs::Job;
use pulleygen::spec;
use std::io::Write;
use std::path::Path;

pub fn run(path: &Path, json: bool, no_budget: bool) -> anyhow::Result<Outcome> {
    let job = Job::analyse(spec::load(path)?);
    if no_budget {
        job.skip_budget();
    }
    let mut out = std::io::stdout().lock();
    if json {
        out.write_all(&job.report()?)?;
    } else {
        write!(out, "{}", super::pair::summary(&job))?;
    }
    Ok(super::pair::outcome(&job))
}
