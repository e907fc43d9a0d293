//! `pulleygen build SPEC [-o DIR] [--format …] [--allow-invalid] [--no-budget]`: every output (the list is
//! `export::outputs`) rendered in memory first, then written as one set into DIR/<name>/
//! (`output::write_set`: all or nothing; the previous build's files that this one does not
//! make, such as the part files of a design that now fails, are removed and listed).

use super::Outcome;
use super::output;
use pulleygen::export::outputs::Format;
use pulleygen::export::write::OutputSet;
use pulleygen::jobs::{Job, NoPartFiles};
use pulleygen::spec;
use std::path::Path;

pub fn run(
    path: &Path,
    out: &Path,
    formats: &[Format],
    allow_invalid: bool,
    no_budget: bool,
) -> anyhow::Result<Outcome> {
    output::install();
    let job = Job::analyse(spec::load(path)?);
    let needs_budget = formats
        .iter()
        .any(|f| matches!(f, Format::Json | Format::Svg));
    if no_budget || !needs_budget {
        job.skip_budget();
    }
    let analysis = job.first();
    let allowed = job.part_files(allow_invalid);
    let part_files = allowed.is_ok();
    let files = job.render(formats, part_files)?;
    eprint!("{}", super::pair::summary(&job));
    if let Some(b) = job.exported().built {
        let s = &b.print;
        let d = &s.down_facing;
        let bridge = match d.set_screw_bridge_bound {
            Some(bound) => format!(
                "set-screw bridge {:.3} mm² (bound {bound:.3} mm²)",
                d.set_screw_bridge
            ),
            None => "no set-screw hole".to_string(),
        };
        let placed = match s.orientation {
            pulleygen::model::Orientation::Print => "placed for printing",
            pulleygen::model::Orientation::Design => "in the body frame",
        };
        eprintln!(
            "STL {placed}: down-facing area steeper than {}° above z = {} mm: {:.3} mm² to \
             support, {bridge}",
            d.overhang_deg, d.first_layer, d.rest
        );
    }
    let name = &analysis.spec.name;
    let owns = |path: &str| Format::owns(name, path);
    let written = output::write_set(out, &OutputSet::of(name, &files, &owns))?;
    for f in &files {
        eprintln!("wrote {}", written.folder.join(&f.file_name).display());
    }
    if let Err(no) = allowed {
        let why = match no {
            NoPartFiles::Unsatisfied => "the design is unsatisfied".to_string(),
            NoPartFiles::NoPart => job
                .exported()
                .validation
                .at_least(pulleygen::check::Severity::Error)
                .find(|f| f.check == pulleygen::check::Check::Part)
                .map_or("the part cannot be made".to_string(), |f| f.message.clone()),
            NoPartFiles::Invalid => {
                "the design failed validation; --allow-invalid writes them anyway".to_string()
            }
        };
        eprintln!("no part files written: {why} (report.json has every finding)");
    }
    output::report(&written);
    Ok(super::pair::outcome(&job))
}
