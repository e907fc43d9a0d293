//! A pulley spec as every door runs it (the CLI's `check` and `build`, the server's
//! `/api/analyze` and `/api/build`, a robot's passings): one groove, or an antagonistic pair
//! when the spec has a `partner:`. One place decides how a spec is analysed, which files it
//! gives and when the part files may be written.

use crate::analysis::pair::{self, PairAnalysis};
use crate::analysis::{self, Analysis};
use crate::export::{Format, Rendered};
use crate::jobs::RenderError;
use crate::jobs::build::Exported;
use crate::spec::Spec;

/// A solved and checked spec.
#[derive(Debug)]
pub enum Job {
    /// One groove.
    Single(Box<Analysis>),
    /// Two grooves on one hub.
    Pair(Box<PairAnalysis>),
}

/// Why the part files of a job are not written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoPartFiles {
    /// A groove's profile is unsatisfied.
    Unsatisfied,
    /// The part could not be made (an error finding says why).
    NoPart,
    /// The design failed validation and invalid parts were not asked for.
    Invalid,
}

impl Job {
    /// Solves and checks `spec`, as a pair when it has a partner.
    pub fn analyse(spec: Spec) -> Job {
        match spec.partner {
            Some(partner) => Job::Pair(Box::new(pair::analyse(spec, partner))),
            None => Job::Single(Box::new(analysis::analyse(spec))),
        }
    }

    /// Leaves the tolerance budget out of every output (`Analysis::skip_budget`).
    pub fn skip_budget(&self) {
        self.first().skip_budget();
    }

    /// Gives up the tolerance budget once `stop` is raised (`Analysis::stop_when`).
    pub fn stop_when(&self, stop: &crate::analysis::Stop) {
        self.first().stop_when(stop);
    }

    /// The (first) groove's analysis, as a single groove.
    pub fn first(&self) -> &Analysis {
        match self {
            Job::Single(a) => a,
            Job::Pair(p) => &p.first,
        }
    }

    /// What the job's files are rendered from: the first groove's analysis with the job's
    /// findings and part (a pair's: the pair's validation and its two-groove part).
    pub fn exported(&self) -> Exported<'_> {
        match self {
            Job::Single(a) => Exported::of(a),
            Job::Pair(p) => crate::jobs::pair::exported(p),
        }
    }

    /// Every groove satisfied and valid.
    pub fn passed(&self) -> bool {
        match self {
            Job::Single(a) => a.passed(),
            Job::Pair(p) => p.passed(),
        }
    }

    /// Every groove's profile satisfied.
    pub fn satisfied(&self) -> bool {
        match self {
            Job::Single(a) => a.profile.satisfied(),
            Job::Pair(p) => p.first.profile.satisfied() && p.partner.standard.profile.satisfied(),
        }
    }

    /// Whether the part files may be written: the part was made and the job passed, or
    /// `allow_invalid` asks for them anyway.
    pub fn part_files(&self, allow_invalid: bool) -> Result<(), NoPartFiles> {
        let built = self.exported().built.is_some();
        if built && (self.passed() || allow_invalid) {
            Ok(())
        } else if !self.satisfied() {
            Err(NoPartFiles::Unsatisfied)
        } else if !built {
            Err(NoPartFiles::NoPart)
        } else {
            Err(NoPartFiles::Invalid)
        }
    }

    /// report.json and, when `part_files`, the part files among `formats`, in the order of
    /// `Format::ALL`.
    pub fn render(
        &self,
        formats: &[Format],
        part_files: bool,
    ) -> Result<Vec<Rendered>, RenderError> {
        match self {
            Job::Single(a) => crate::jobs::render(a, formats, part_files),
            Job::Pair(p) => crate::jobs::pair::render(p, formats, part_files),
        }
    }

    /// report.json (what `check --json` prints and `/api/analyze` answers).
    pub fn report(&self) -> Result<Vec<u8>, RenderError> {
        match self {
            Job::Single(a) => crate::jobs::render_report(a).map_err(|e| RenderError::Io("json", e)),
            Job::Pair(p) => crate::jobs::pair::report(p),
        }
    }
}
