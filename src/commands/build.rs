//! `pulleygen build SPEC [-o DIR] [--format …] [--allow-invalid] [--no-budget]`: every output (the list is
//! `export::outputs`) rendered in memory first, then written as one set into DIR/<name>/
//! (`output::write_set`: all or nothing; the previous build's files that this one does not
//! make, such as the part files of a design that now fails, are removed and listed).

use super::Outcome;
use super::output;
use pulleygen::analysis::BuiltPart;
use pulleygen::check::{Check, Severity, causes};
use pulleygen::export::outputs::Format;
use pulleygen::export::write::OutputSet;
use pulleygen::jobs::{Checkable, Job, NoPartFiles, SpoolJob};
use std::path::Path;

pub fn run(
    path: &Path,
    out: &Path,
    formats: &[Format],
    allow_invalid: bool,
    no_budget: bool,
) -> anyhow::Result<Outcome> {
    output::install();
    let job = match Checkable::load(path)? {
        Checkable::Pulley(job) => job,
        Checkable::Spool(spool) => return spool_build(&spool, out, formats, allow_invalid),
    };
    let needs_budget = formats
        .iter()
        .any(|f| matches!(f, Format::Json | Format::Svg));
    if no_budget || !needs_budget {
        job.skip_budget();
    }
    let analysis = job.first();
    let allowed = job.part_files(allow_invalid);
    let part_files = allowed.is_ok();
    let mut files = job.render(formats, part_files)?;
    // A satisfied design that fails validation or cannot be made is still drawn, with its
    // failures marked, when --allow-invalid asks for its files.
    let drawing_only = !part_files && allow_invalid && job.satisfied();
    if drawing_only && formats.contains(&Format::Svg) {
        files.splice(0..0, job.render(&[Format::Svg], true)?);
    }
    eprint!("{}", super::pair::summary(&job));
    if let Some(b) = job.exported().built {
        eprintln!("{}", print_line(b));
    }
    let name = &analysis.spec.name;
    let owns = |path: &str| Format::owns(name, path);
    let written = output::write_set(out, &OutputSet::of(name, &files, &owns))?;
    for f in &files {
        eprintln!("wrote {}", written.folder.join(&f.file_name).display());
    }
    if let Err(no) = allowed {
        let json = formats.contains(&Format::Json);
        let drawn = drawing_only && formats.contains(&Format::Svg);
        eprintln!("{}", no_part_files(&job, no, json, drawn));
    }
    output::report(&written);
    Ok(super::pair::outcome(&job))
}

/// A spool spec: its check's summary, its files written as a decoupling build's are.
fn spool_build(
    job: &SpoolJob,
    out: &Path,
    formats: &[Format],
    allow_invalid: bool,
) -> anyhow::Result<Outcome> {
    let allowed = job.part_files(allow_invalid);
    let files = job.render(formats, allowed.is_ok())?;
    eprint!("{}", super::check::spool_summary(job));
    if let Some(b) = job.part() {
        eprintln!("{}", print_line(b));
    }
    let name = &job.spec.name;
    let owns = |path: &str| Format::owns(name, path);
    let written = output::write_set(out, &OutputSet::of(name, &files, &owns))?;
    for f in &files {
        eprintln!("wrote {}", written.folder.join(&f.file_name).display());
    }
    if let Err(no) = allowed {
        let why = match no {
            NoPartFiles::Unsatisfied => "the law gives no outline".to_string(),
            NoPartFiles::NoPart => match &job.built {
                Some(Err(e)) => format!("the part cannot be made: {e}"),
                _ => "the part cannot be made".to_string(),
            },
            NoPartFiles::Invalid => {
                "the design failed its check; --allow-invalid writes them anyway".to_string()
            }
        };
        eprintln!("no part files written: {why} (report.json has every problem)");
    }
    output::report(&written);
    Ok(if job.passed() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

/// What the print summary of the built part says: the placement and the area to support.
fn print_line(b: &BuiltPart) -> String {
    {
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
        format!(
            "STL {placed}: down-facing area steeper than {}° above z = {} mm: {:.3} mm² to \
             support, {bridge}",
            d.overhang_deg, d.first_layer, d.rest
        )
    }
}

/// Why the part files were not written, and where to read more: the part error, or the error it
/// follows from (a part that cannot be triangulated because its outline crosses itself).
fn no_part_files(job: &Job, no: NoPartFiles, json: bool, drawn: bool) -> String {
    let v = job.exported().validation;
    let why = match no {
        NoPartFiles::Unsatisfied => "the design is unsatisfied".to_string(),
        NoPartFiles::NoPart => {
            let by_cause = causes::of(v.findings(), Severity::Error);
            let part = v.at_least(Severity::Error).find(|f| f.check == Check::Part);
            match (part, by_cause.root) {
                (Some(p), Some(root)) if by_cause.following.iter().any(|f| std::ptr::eq(*f, p)) => {
                    format!(
                        "the part cannot be made from this outline (it follows from the {} error above)",
                        root.check.name()
                    )
                }
                (Some(p), _) => p.message.clone(),
                (None, _) => "the part cannot be made".to_string(),
            }
        }
        NoPartFiles::Invalid => {
            "the design failed validation; --allow-invalid writes them anyway".to_string()
        }
    };
    let drawing = match (no, drawn) {
        (NoPartFiles::Unsatisfied, _) => "",
        (_, true) => "; the drawing is written with the failures marked",
        (NoPartFiles::NoPart, false) => {
            "; --allow-invalid writes the drawing with the failures marked"
        }
        (NoPartFiles::Invalid, false) => "",
    };
    let more = if json {
        " (report.json has every finding)"
    } else {
        " (`pulleygen check --json` lists every finding)"
    };
    format!("no part files written: {why}{drawing}{more}")
}
