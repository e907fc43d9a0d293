//! A spool spec's job (docs/laws.md): the law analysed once, its report and verdict; and the one
//! loader every door uses to take either kind of spec `check` takes.
//!
//! Takes a `SpoolSpec` (or spec text); gives the `SpoolJob` (the synthesis and rotation check,
//! or the law's refusal; the part made from the outline, `analysis::spool`), its files (through
//! the one renderer, `build::render_set`: report.json and the drawing are the spool's, the part
//! files the same as a decoupling pulley's) and whether it passed. `Checkable::load_text`
//! reads a pulley spec or a spool spec from the same text, so that `check` and the Python
//! module answer both alike.

use super::build::{DesignFiles, PartFiles, render_set, status_word};
use super::{Job, NoPartFiles, RenderError};
use crate::analysis::BuiltPart;
use crate::export::{Format, Rendered};
use crate::law::{self, SpoolAnalysis, SpoolError};
use crate::part::PartError;
use crate::spec::{self, SpecError, SpoolSpec, kind::FileKind};
use std::path::Path;

/// A spool spec, analysed, and its part.
#[derive(Clone, Debug)]
pub struct SpoolJob {
    /// The spec.
    pub spec: SpoolSpec,
    /// Its outline and check, or why its law gives none.
    pub result: Result<SpoolAnalysis, SpoolError>,
    /// The part made from the outline (`None` when the law gave none), or why it cannot be made.
    pub built: Option<Result<BuiltPart, PartError>>,
}

impl SpoolJob {
    /// Synthesises and checks `spec`'s law, and makes its part.
    pub fn analyse(spec: SpoolSpec) -> SpoolJob {
        let result = law::analyse(spec.law.clone(), spec.part.chord_tolerance);
        let built = (result.as_ref().ok()).map(|a| crate::analysis::spool::make_part(&spec, a));
        SpoolJob {
            spec,
            result,
            built,
        }
    }

    /// What the check finds wrong (empty when it passes): the law's refusal when it gave no
    /// outline, the check's problems and the part's.
    pub fn problems(&self) -> Vec<String> {
        let mut out = match &self.result {
            Ok(a) => a.check.problems(self.spec.max_torque_error_percent),
            Err(e) => vec![e.to_string()],
        };
        if let Some(Err(e)) = &self.built {
            out.push(format!("the part cannot be made: {e}"));
        }
        out
    }

    /// Whether an outline and its part were made and the check passed.
    pub fn passed(&self) -> bool {
        self.result.is_ok() && self.problems().is_empty()
    }

    /// The part, when it was made.
    pub fn part(&self) -> Option<&BuiltPart> {
        self.built.as_ref().and_then(|b| b.as_ref().ok())
    }

    /// Whether the part files may be written: the part was made and the job passed, or
    /// `allow_invalid` asks for them anyway.
    pub fn part_files(&self, allow_invalid: bool) -> Result<(), NoPartFiles> {
        match (self.part(), &self.result) {
            (_, Err(_)) => Err(NoPartFiles::Unsatisfied),
            (None, _) => Err(NoPartFiles::NoPart),
            (Some(_), _) if self.passed() || allow_invalid => Ok(()),
            (Some(_), _) => Err(NoPartFiles::Invalid),
        }
    }

    /// report.json.
    pub fn report(&self) -> Vec<u8> {
        let part = self.built.as_ref().map(|b| b.as_ref());
        crate::report::law::spool_report(&self.spec, &self.result, part)
    }

    /// report.json, the drawing and, when `part_files`, the part files among `formats`, in
    /// the order of `Format::ALL`.
    pub fn render(
        &self,
        formats: &[Format],
        part_files: bool,
    ) -> Result<Vec<Rendered>, RenderError> {
        let part = PartFiles {
            name: &self.spec.name,
            built: self.part(),
            status: status_word(self.passed(), self.problems().len()),
        };
        render_set(&part, formats, part_files, self)
    }
}

impl DesignFiles for SpoolJob {
    fn report(&self) -> std::io::Result<Vec<u8>> {
        Ok(SpoolJob::report(self))
    }

    fn drawing(&self) -> std::io::Result<Vec<u8>> {
        let input = crate::render::drawing::spool::SpoolDrawing {
            spec: &self.spec,
            analysis: self.result.as_ref(),
            built: self.part(),
            problems: self.problems(),
        };
        let mut bytes = Vec::new();
        crate::render::drawing::spool::write(&input, &mut bytes)?;
        Ok(bytes)
    }
}

/// A spec `check` takes: a pulley spec or a spool spec.
#[derive(Debug)]
pub enum Checkable {
    /// A pulley spec's job (one groove or a pair).
    Pulley(Job),
    /// A spool spec's job.
    Spool(Box<SpoolJob>),
}

impl Checkable {
    /// Reads spec `text` named `file` as the kind its keys say, and analyses it.
    pub fn load_text(text: &str, file: &Path) -> Result<Checkable, SpecError> {
        Ok(if spec::kind::sniff(text).0 == FileKind::Spool {
            Checkable::Spool(Box::new(SpoolJob::analyse(spec::parse_spool(text, file)?)))
        } else {
            Checkable::Pulley(Job::analyse(spec::load_text(text, file)?))
        })
    }

    /// Reads and analyses the spec at `path`.
    pub fn load(path: &Path) -> Result<Checkable, SpecError> {
        Checkable::load_text(&spec::read_text(path)?, path)
    }
}
