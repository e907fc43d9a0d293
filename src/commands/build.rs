//! `pulleygen build SPEC [-o DIR] [--format …] [--allow-invalid]`: every output rendered in
//! memory first, then each file written atomically into DIR/<name>/.

use super::Outcome;
use anyhow::Context;
use pulleygen::export;
use pulleygen::pipeline::{self, Format};
use pulleygen::spec;
use std::path::Path;

pub fn run(
    path: &Path,
    output: &Path,
    formats: &[Format],
    allow_invalid: bool,
) -> anyhow::Result<Outcome> {
    let analysis = pipeline::analyse(spec::load(path)?);
    let part_files = analysis.made.is_some() && (analysis.passed() || allow_invalid);
    let files = pipeline::render(&analysis, formats, part_files)?;
    let dir = output.join(&analysis.spec.name);
    std::fs::create_dir_all(&dir)
        .with_context(|| format!("cannot create the output folder {}", dir.display()))?;
    eprint!("{}", super::check::summary(&analysis));
    for f in &files {
        let file = dir.join(&f.file_name);
        export::write_atomic(&file, &f.bytes)
            .with_context(|| format!("cannot write {}", file.display()))?;
        eprintln!("wrote {}", file.display());
    }
    if !part_files {
        eprintln!(
            "no part files written: the design {} (report.json says why{})",
            if analysis.profile.satisfied() {
                "failed validation"
            } else {
                "is unsatisfied"
            },
            if analysis.profile.satisfied() {
                "; --allow-invalid writes them anyway"
            } else {
                ""
            }
        );
    }
    Ok(super::check::outcome(&analysis))
}
