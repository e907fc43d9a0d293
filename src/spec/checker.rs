//! The `Checker`: gathers located problems so that every check goes on and all are reported at
//! once. Shared by the pulley spec and the search spec loaders.
//!
//! Takes raw values with their YAML locations; gives the value back (clamped where checking must
//! go on) and pushes a `SpecProblem` naming the key path, line and column, the value and what is
//! allowed. `Allowed` is the range of a number as the messages show it.

use super::MAX_STEPS;
use super::error::{SpecError, SpecLocation, SpecProblem};
use super::raw::{Num, RawBool};
use crate::geom::Point2;
use serde_saphyr::Spanned;
use std::fmt;

/// The range a number must lie in, shown in messages as `in (0, 20]` or `in [0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Allowed {
    /// (0, hi].
    PositiveUpTo(f64),
    /// [lo, hi].
    Between(f64, f64),
}

impl Allowed {
    /// Whether `v` lies in the range (NaN never does).
    pub(crate) fn holds(self, v: f64) -> bool {
        match self {
            Allowed::PositiveUpTo(hi) => v > 0.0 && v <= hi,
            Allowed::Between(lo, hi) => (lo..=hi).contains(&v),
        }
    }
}

impl fmt::Display for Allowed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Allowed::PositiveUpTo(hi) => write!(f, "in (0, {hi}]"),
            Allowed::Between(lo, hi) => write!(f, "in [{lo}, {hi}]"),
        }
    }
}

/// What a number is and where it must lie: "`noun` `allowed` `unit`", e.g. "a radius in
/// (0, 1000] mm".
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rule {
    /// What the value is, with its article: "a radius".
    pub(crate) noun: &'static str,
    pub(crate) allowed: Allowed,
    /// The unit, and any note after it: "mm", "degrees", "mm (0 = pins as points)".
    pub(crate) unit: &'static str,
}

impl Rule {
    /// The message's "expected …" text.
    fn expected(&self) -> String {
        format!("{} {} {}", self.noun, self.allowed, self.unit)
    }
}

/// Gathers problems; every check goes on so that all are reported at once.
#[derive(Default)]
pub(crate) struct Checker {
    pub(crate) problems: Vec<SpecProblem>,
}

impl Checker {
    /// A finite number, whatever else it must be.
    pub(crate) fn finite(&mut self, path: &str, loc: Option<&serde_saphyr::Location>, v: f64) {
        if !v.is_finite() {
            self.report_at(path, loc, v, "a finite number");
        }
    }

    /// Solver steps N in 2..=MAX_STEPS (clamped into range so that checking can go on).
    pub(crate) fn steps(&mut self, path: &str, v: &Spanned<i64>) -> usize {
        self.integer_in(path, v, 2..=MAX_STEPS, "an integer N")
    }

    /// An integer in `range`, "`what` in lo..=hi" when it is not (clamped into range so that
    /// checking can go on).
    pub(crate) fn integer_in(
        &mut self,
        path: &str,
        v: &Spanned<i64>,
        range: std::ops::RangeInclusive<i64>,
        what: &str,
    ) -> usize {
        let (lo, hi) = (*range.start(), *range.end());
        if !range.contains(&v.value) {
            let expected = format!("{what} in {lo}..={hi}");
            self.report_at(path, Some(&v.referenced), v.value, &expected);
        }
        v.value.clamp(lo, hi) as usize
    }

    pub(crate) fn report(
        &mut self,
        path: &str,
        loc: &serde_saphyr::Location,
        value: impl ToString,
        expected: &str,
    ) {
        self.report_at(path, Some(loc), value, expected);
    }

    pub(crate) fn report_at(
        &mut self,
        path: &str,
        loc: Option<&serde_saphyr::Location>,
        value: impl ToString,
        expected: &str,
    ) {
        self.problems.push(SpecProblem {
            path: path.to_string(),
            location: loc.and_then(SpecLocation::of),
            value: value.to_string(),
            expected: expected.to_string(),
        });
    }

    /// A finite number within `rule`; reports and passes the value through otherwise.
    pub(crate) fn num(&mut self, path: &str, v: &Num, rule: Rule) -> f64 {
        if !v.value.is_finite() || !rule.allowed.holds(v.value) {
            self.report(path, &v.referenced, v.value, &rule.expected());
        }
        v.value
    }

    /// `true` or `false`; anything else is reported (and read as false so checking goes on).
    pub(crate) fn flag(&mut self, path: &str, v: &Spanned<RawBool>) -> bool {
        match &v.value {
            RawBool::Bool(b) => *b,
            RawBool::Other(text) => {
                self.report(path, &v.referenced, text, "true or false");
                false
            }
        }
    }

    /// The file's `pulleygen:` format version and its `name:` (which names the output folder).
    pub(crate) fn header(&mut self, version: &Spanned<i64>, name: &Spanned<String>) {
        if version.value != super::FORMAT_VERSION {
            self.report(
                "pulleygen",
                &version.referenced,
                version.value,
                "1 (the only format version this build reads)",
            );
        }
        self.path_name("name", name, "it names the output folder");
    }

    /// `value` when no problem was gathered, else every problem, naming `file`.
    pub(crate) fn finish<T>(self, value: T, file: &std::path::Path) -> Result<T, SpecError> {
        if self.problems.is_empty() {
            Ok(value)
        } else {
            Err(SpecError::Invalid {
                file: file.to_path_buf(),
                problems: self.problems,
            })
        }
    }

    /// A point with finite coordinates within ±10000 mm.
    pub(crate) fn point(
        &mut self,
        path: &str,
        xy: &[f64; 2],
        loc: &serde_saphyr::Location,
    ) -> Point2 {
        if xy.iter().any(|v| !v.is_finite() || v.abs() > 10_000.0) {
            self.report(
                path,
                loc,
                format!("[{}, {}]", xy[0], xy[1]),
                "finite coordinates within ±10000 mm",
            );
        }
        Point2::new(xy[0], xy[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_read_as_in_the_messages() {
        let rule = |allowed| Rule {
            noun: "a size",
            allowed,
            unit: "mm",
        };
        assert_eq!(
            rule(Allowed::PositiveUpTo(20.0)).expected(),
            "a size in (0, 20] mm"
        );
        assert_eq!(
            rule(Allowed::Between(1e-5, 0.1)).expected(),
            "a size in [0.00001, 0.1] mm"
        );
        assert_eq!(
            rule(Allowed::Between(-100.0, 100.0)).expected(),
            "a size in [-100, 100] mm"
        );
    }

    #[test]
    fn range_ends_are_as_shown() {
        assert!(!Allowed::PositiveUpTo(20.0).holds(0.0));
        assert!(Allowed::PositiveUpTo(20.0).holds(20.0));
        assert!(!Allowed::PositiveUpTo(20.0).holds(20.000001));
        assert!(Allowed::Between(0.0, 2.0).holds(0.0));
        assert!(Allowed::Between(0.0, 2.0).holds(2.0));
        assert!(!Allowed::Between(0.0, 2.0).holds(-1e-12));
    }
}
