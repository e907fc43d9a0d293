//! The error figures a design reports for the outline it exports, and where they come from.
//!
//! Takes the solved `Profile`, the exported `Outline` and the rotation check laid on it; gives
//! `Reported`: the solver's step-record figures (`profile.summary.errors`, which stay as the
//! solver gave them) when that record describes the exported outline, or the rotation check's
//! otherwise, with a `FigureSource` that says which. Reports, `check` and drawings print these.

use super::RotationCheck;
use crate::profile::outline::Outline;
use crate::profile::{ErrorFigures, Profile};

/// Which computation the reported error figures come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureSource {
    /// The method's own step record (e_n, running e_t).
    StepRecord,
    /// The independent rotation check of the exported polygon.
    RotationCheck,
}

/// The error figures reported for the exported outline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reported {
    /// The figures.
    pub errors: ErrorFigures,
    /// Which computation they come from.
    pub source: FigureSource,
}

impl Reported {
    /// The figures for `outline`, checked by `rotation`. When the step record does not describe
    /// the outline (`Profile::record_describes`: the envelope method, whose record is its design
    /// law, or a rounded outline) the rotation check's figures are reported, provided the profile
    /// is satisfied; an unsatisfied profile reports its step record up to where it stopped.
    pub fn of(profile: &Profile, outline: &Outline, rotation: &RotationCheck) -> Self {
        if profile.satisfied() && !profile.record_describes(outline) {
            Reported {
                errors: rotation.error_figures(),
                source: FigureSource::RotationCheck,
            }
        } else {
            Reported {
                errors: profile.summary.errors,
                source: FigureSource::StepRecord,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::{self, Limits};
    use crate::model::{Design, Method, SolverOptions};
    use crate::profile::{self, outline};

    fn reported(method: Method) -> (Profile, Reported, RotationCheck) {
        let options = SolverOptions {
            method,
            ..SolverOptions::default()
        };
        let p = profile::solve(&Design::paper_optimum(), &options);
        let o = outline::close(&p);
        let v = check::run(&p, &o, &Limits::default());
        let r = Reported::of(&p, &o, &v.rotation);
        (p, r, v.rotation)
    }

    #[test]
    fn the_paper_method_reports_its_step_record() {
        let (p, r, _) = reported(Method::Paper);
        assert_eq!(r.source, FigureSource::StepRecord);
        assert_eq!(r.errors, p.summary.errors);
    }

    /// The envelope method's record is its design law: the true figures are the check's, and
    /// the solver's figures are left as they were.
    #[test]
    fn the_envelope_method_reports_the_rotation_check() {
        let (p, r, rotation) = reported(Method::Envelope);
        assert_eq!(r.source, FigureSource::RotationCheck);
        assert_eq!(r.errors, rotation.error_figures());
        let again = profile::solve(&p.design, &p.options);
        assert_eq!(p.summary.errors, again.summary.errors);
    }
}
