//! A spool spec's job (docs/laws.md): the law analysed once, its report and verdict; and the one
//! loader every door uses to take either kind of spec `check` takes.
//!
//! Takes a `SpoolSpec` (or spec text); gives the `SpoolJob` (the synthesis and rotation check,
//! or the law's refusal), its report.json bytes and whether it passed. `Checkable::load_text`
//! reads a pulley spec or a spool spec from the same text, so that `check` and the Python
//! module answer both alike.

use super::Job;
use crate::law::{self, SpoolAnalysis, SpoolError};
use crate::spec::{self, SpecError, SpoolSpec, kind::FileKind};
use std::path::Path;

/// A spool spec, analysed.
#[derive(Clone, Debug)]
pub struct SpoolJob {
    /// The spec.
    pub spec: SpoolSpec,
    /// Its outline and check, or why its law gives none.
    pub result: Result<SpoolAnalysis, SpoolError>,
}

impl SpoolJob {
    /// Synthesises and checks `spec`'s law.
    pub fn analyse(spec: SpoolSpec) -> SpoolJob {
        let result = law::analyse(spec.law.clone(), law::CHORD_TOLERANCE);
        SpoolJob { spec, result }
    }

    /// What the check finds wrong (empty when it passes; the law's refusal when it gave no
    /// outline).
    pub fn problems(&self) -> Vec<String> {
        match &self.result {
            Ok(a) => a.check.problems(self.spec.max_torque_error_percent),
            Err(e) => vec![e.to_string()],
        }
    }

    /// Whether an outline was made and its check passed.
    pub fn passed(&self) -> bool {
        self.result.is_ok() && self.problems().is_empty()
    }

    /// report.json.
    pub fn report(&self) -> Vec<u8> {
        crate::report::law::spool_report(&self.spec, &self.result)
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
