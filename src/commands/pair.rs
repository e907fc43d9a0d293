//! A pulley spec as the commands run it: one groove, or an antagonistic pair (`partner:`).

use super::Outcome;
use pulleygen::analysis::pair::{self, PairAnalysis};
use pulleygen::analysis::{self, Analysis};
use pulleygen::export::{Format, Rendered};
use pulleygen::spec::Spec;

/// A solved and checked spec.
pub enum Job {
    /// One groove.
    Single(Box<Analysis>),
    /// Two grooves on one hub.
    Pair(Box<PairAnalysis>),
}

impl Job {
    /// Solves and checks `spec`, as a pair when it has a partner.
    pub fn analyse(spec: Spec) -> Job {
        match spec.partner {
            Some(partner) => Job::Pair(Box::new(pair::analyse(spec, partner))),
            None => Job::Single(Box::new(analysis::analyse(spec))),
        }
    }

    /// The (first) groove's analysis; a pair's holds the pair part.
    pub fn first(&self) -> &Analysis {
        match self {
            Job::Single(a) => a,
            Job::Pair(p) => &p.first,
        }
    }

    /// Both grooves satisfied and valid.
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

    /// Exit status.
    pub fn outcome(&self) -> Outcome {
        if self.passed() {
            Outcome::Success
        } else {
            Outcome::Failure
        }
    }

    /// The human summary.
    pub fn summary(&self) -> String {
        let mut s = super::summary::summary(self.first());
        if let Job::Pair(p) = self {
            s += &pulleygen::jobs::pair::summary(p);
        }
        s
    }

    /// The outputs among `formats`.
    pub fn render(&self, formats: &[Format], part_files: bool) -> anyhow::Result<Vec<Rendered>> {
        Ok(match self {
            Job::Single(a) => pulleygen::jobs::render(a, formats, part_files)?,
            Job::Pair(p) => pulleygen::jobs::pair::render(p, formats, part_files)?,
        })
    }

    /// report.json.
    pub fn report(&self) -> anyhow::Result<Vec<u8>> {
        Ok(match self {
            Job::Single(a) => pulleygen::jobs::render_report(a)?,
            Job::Pair(p) => pulleygen::jobs::pair::report(p)?,
        })
    }
}
