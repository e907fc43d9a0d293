//! One line per cause, for the printed text of `check` and `build`: the findings of a
//! `Validation` grouped by what caused them.
//!
//! - Findings of one kind (the same check and severity, and the same message up to its first
//!   `": "` once the numbers in it are set aside) are one cause: the first is shown, with how
//!   many more there are and the span of their angles or vertices.
//! - Findings that follow from an earlier error are counted under it instead of shown: after a
//!   guide wrapped on the wrong side every other finding (the outline was laid or designed with
//!   the cable on the wrong side); after an unsatisfied solver or a convexity error, the
//!   contact, curvature, corner and part findings of the outline it left (a part that cannot
//!   be triangulated because its outline crosses itself says nothing new).
//!
//! report.json keeps every finding as the checks made them (docs/validation.md).

use super::{Check, Finding, Severity};

/// One cause: its first finding and how many more of its kind there are.
#[derive(Clone, Debug, PartialEq)]
pub struct FindingCause<'a> {
    /// The first finding of the kind.
    pub first: &'a Finding,
    /// How many more findings of the same kind.
    pub more: usize,
    /// Where all of them lie: "12.100°–88.000°", "vertices 754–773" (empty when unknown).
    pub span: String,
}

/// The findings of at least a severity, by cause.
#[derive(Clone, Debug, PartialEq)]
pub struct Causes<'a> {
    /// The causes, in the findings' order.
    pub listed: Vec<FindingCause<'a>>,
    /// The error the others follow from, if any.
    pub root: Option<&'a Finding>,
    /// The findings that follow from `root`, not listed.
    pub following: Vec<&'a Finding>,
}

/// The findings of at least `severity` among `findings` (sorted, errors first), by cause.
pub fn of(findings: &[Finding], severity: Severity) -> Causes<'_> {
    let shown: Vec<&Finding> = findings.iter().filter(|f| f.severity >= severity).collect();
    let root = shown.iter().copied().find(|f| is_root(f));
    let (following, rest): (Vec<&Finding>, Vec<&Finding>) = shown.into_iter().partition(|f| {
        root.is_some_and(|r| {
            !std::ptr::eq(*f, r) && f.severity >= Severity::Warning && follows(r, f)
        })
    });
    let mut groups: Vec<(String, Vec<&Finding>)> = Vec::new();
    for f in rest {
        let k = kind(f);
        match groups.iter_mut().find(|(g, _)| *g == k) {
            Some((_, members)) => members.push(f),
            None => groups.push((k, vec![f])),
        }
    }
    Causes {
        listed: groups
            .into_iter()
            .map(|(_, members)| FindingCause {
                first: members[0],
                more: members.len() - 1,
                span: span(&members),
            })
            .collect(),
        root,
        following,
    }
}

/// An error other findings may follow from.
fn is_root(f: &Finding) -> bool {
    f.severity == Severity::Error
        && matches!(f.check, Check::Guides | Check::Solver | Check::Convexity)
}

/// Whether `f` follows from the error `root`.
fn follows(root: &Finding, f: &Finding) -> bool {
    match root.check {
        Check::Guides => f.check != Check::Guides,
        Check::Solver | Check::Convexity => {
            matches!(
                f.check,
                Check::Convexity | Check::Contact | Check::Curvature | Check::Corners | Check::Part
            ) && f.check != root.check
        }
        _ => false,
    }
}

/// The kind of a finding: check, severity and its message up to the first ": ", with every
/// number in it replaced by `#`.
fn kind(f: &Finding) -> String {
    let head = f.message.split(": ").next().unwrap_or(&f.message);
    let mut k = format!("{:?} {:?} ", f.check, f.severity);
    let mut in_number = false;
    for ch in head.chars() {
        let numeric = ch.is_ascii_digit() || (in_number && (ch == '.' || ch == '-'));
        if numeric || (ch == '-' && !in_number) {
            if !in_number {
                k.push('#');
            }
            in_number = true;
        } else {
            in_number = false;
            k.push(ch);
        }
    }
    k
}

/// The span of a group's angles ("12.100°–88.000°") or else of its vertices ("vertices 3–9"),
/// when it has more than one finding.
fn span(members: &[&Finding]) -> String {
    if members.len() < 2 {
        return String::new();
    }
    let range = |values: Vec<f64>| {
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (!values.is_empty() && values.len() == members.len()).then_some((lo, hi))
    };
    let angles = members.iter().filter_map(|f| f.location.angle).collect();
    if let Some((lo, hi)) = range(angles) {
        return format!("{:.3}°–{:.3}°", lo.to_degrees(), hi.to_degrees());
    }
    let vertices = members
        .iter()
        .filter_map(|f| f.location.vertex.map(|v| v as f64))
        .collect();
    match range(vertices) {
        Some((lo, hi)) => format!("vertices {lo:.0}–{hi:.0}"),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::Location;

    fn finding(check: Check, severity: Severity, message: &str, angle: f64) -> Finding {
        Finding {
            check,
            severity,
            message: message.to_string(),
            location: Location::at_angle(angle.to_radians()),
        }
    }

    /// Runs of one contact fault at different angles are one cause with a count and a span.
    #[test]
    fn repeats_are_one_cause_with_a_count_and_span() {
        let contact = |from: f64| {
            finding(
                Check::Contact,
                Severity::Error,
                &format!(
                    "the cable on the F side touches Arc BC instead of Arc AB from {from:.3}° to {:.3}° (3 checked angles)",
                    from + 0.2
                ),
                from,
            )
        };
        let findings = vec![contact(12.1), contact(40.0), contact(88.0)];
        let c = of(&findings, Severity::Warning);
        assert_eq!(c.listed.len(), 1);
        assert_eq!(c.listed[0].more, 2);
        assert_eq!(c.listed[0].span, "12.100°–88.000°");
        assert!(c.following.is_empty());
    }

    /// After a convexity error the contact and part findings follow from it; pin clearance
    /// and the rotation check do not.
    #[test]
    fn contact_and_part_follow_from_a_convexity_error() {
        let findings = vec![
            finding(
                Check::Convexity,
                Severity::Error,
                "the outline intersects itself: 3 pairs",
                0.0,
            ),
            finding(
                Check::Rotation,
                Severity::Error,
                "the cable lifts off guide E from 1° to 2°: x",
                0.0,
            ),
            finding(
                Check::Contact,
                Severity::Error,
                "the cable on the F side touches Line DA",
                0.0,
            ),
            finding(
                Check::PinClearance,
                Severity::Error,
                "pin F clears Line DA by 0.1 mm",
                0.0,
            ),
            finding(
                Check::Part,
                Severity::Error,
                "the part cannot be made: triangulating",
                0.0,
            ),
        ];
        let c = of(&findings, Severity::Warning);
        let checks: Vec<Check> = c.listed.iter().map(|l| l.first.check).collect();
        assert_eq!(
            checks,
            [Check::Convexity, Check::Rotation, Check::PinClearance]
        );
        let following: Vec<Check> = c.following.iter().map(|f| f.check).collect();
        assert_eq!(following, [Check::Contact, Check::Part]);
        assert_eq!(c.root.map(|r| r.check), Some(Check::Convexity));
    }

    /// Kinds differ by their words, not by their numbers.
    #[test]
    fn kinds_set_numbers_aside() {
        let a = finding(
            Check::Corners,
            Severity::Warning,
            "corner on Arc AB at vertex 452: turns 11°",
            0.0,
        );
        let b = finding(
            Check::Corners,
            Severity::Warning,
            "corner on Arc AB at vertex 481: turns 46°",
            0.0,
        );
        let c = finding(
            Check::Corners,
            Severity::Warning,
            "corner at B: turns 20°",
            0.0,
        );
        assert_eq!(kind(&a), kind(&b));
        assert_ne!(kind(&a), kind(&c));
    }
}
