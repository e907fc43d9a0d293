//! What the commands print of a `jobs::Job` (one groove or an antagonistic pair) and the exit
//! status it gives.

use super::Outcome;
use pulleygen::jobs::Job;

/// Exit status: success when every groove is satisfied and valid.
pub fn outcome(job: &Job) -> Outcome {
    if job.passed() {
        Outcome::Success
    } else {
        Outcome::Failure
    }
}

/// The human summary: the first groove's, then the partner's.
pub fn summary(job: &Job) -> String {
    let g = job.exported();
    let mut s = super::summary::summary(g.analysis, g.validation);
    if let Job::Pair(p) = job {
        s += &pulleygen::jobs::pair::summary(p);
    }
    s
}
