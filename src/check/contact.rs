//! Does the cable touch only its own parts? At every angle of the rotation check the F-side
//! contact must be a point of Arc AB and the E-side contact a point of Arc BC (B belongs to both
//! parts, C and A to their arcs). The method's error figures assume exactly this.
//!
//! Consecutive angles with the same fault make one finding (first angle, last angle, count).
//!
//! Ties: where the free line runs along an edge between the cable's own part and another (the
//! envelope method puts Arc AB's first edge on the last E-side line, up to ~1e−14 mm), the
//! lay's tangent walk settles the tie within `eps::TOUCH` on the vertex nearer the pin, which
//! can be the other part's. A contact on another part whose free line passes within `eps::TOUCH` of
//! a vertex of the cable's own part is such a tie: the cable touches its own part there too,
//! with the same line and length, and no fault is told.
//!
//! Takes the exported polygon and the rotation sweep laid on it; gives `ContactCheck`: the
//! findings and the number of checked angles with a fault. Layout: `faults` of one angle's lay,
//! `check` grouping them into runs, `finding` wording a run.

use super::{Check, Finding, Location, Severity};
use crate::cable::{Lay, Sweep, SweepSample};
use crate::geom::{Contour, Vec2, cross, eps};
use crate::model::Pin;
use crate::profile::outline::Section;

pub(crate) struct ContactCheck {
    pub findings: Vec<Finding>,
    /// Checked angles with a fault.
    pub violations: usize,
}

/// A fault at one angle.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Fault {
    /// The pin's side of the cable touches a vertex of another part.
    Touches {
        pin: Pin,
        part: Section,
        vertex: usize,
    },
    PinInside(Pin),
    Straight,
}

impl Fault {
    /// Faults of the same kind at neighbouring angles are one finding.
    fn same_kind(&self, other: &Fault) -> bool {
        match (self, other) {
            (
                Fault::Touches { pin, part, .. },
                Fault::Touches {
                    pin: p2, part: q2, ..
                },
            ) => pin == p2 && part == q2,
            (a, b) => a == b,
        }
    }

    fn describe(&self) -> String {
        match self {
            Fault::Touches { pin, part, .. } => format!(
                "the cable on the {} side touches {} instead of {}",
                pin.name(),
                part.name(),
                own_part(*pin).name()
            ),
            Fault::PinInside(pin) => format!("pin {} is inside the pulley", pin.name()),
            Fault::Straight => {
                "the cable runs straight from F to E without touching the pulley".to_string()
            }
        }
    }
}

/// The part the cable on `pin`'s side must touch.
fn own_part(pin: Pin) -> Section {
    match pin {
        Pin::F => Section::ArcAb,
        Pin::E => Section::ArcBc,
    }
}

/// Whether the free line on `pin`'s side, through `vertex` along `direction` (body frame,
/// radians), passes within `eps::TOUCH` of a vertex of the cable's own part.
fn ties_with_own_part(poly: &Contour<Section>, pin: Pin, vertex: usize, direction: f64) -> bool {
    let along = Vec2::new(direction.cos(), direction.sin());
    let at = poly.points[vertex];
    poly.indices_of(own_part(pin))
        .any(|k| cross(along, poly.points[k] - at).abs() <= eps::TOUCH)
}

fn faults(poly: &Contour<Section>, sample: &SweepSample) -> Vec<Fault> {
    match sample.lay {
        Lay::Wrapped { f, e } => {
            // The free spans' directions in the body frame.
            let (dir_f, dir_e) = (
                sample.directions.0 + sample.angle,
                sample.directions.1 + sample.angle,
            );
            let mut out = Vec::new();
            // From the F contact the cable wraps back over the edge arriving there; from the E
            // contact it came over the edge leaving it. That edge's part is the one touched.
            if !poly.vertex_in(f, own_part(Pin::F)) && !ties_with_own_part(poly, Pin::F, f, dir_f) {
                out.push(Fault::Touches {
                    pin: Pin::F,
                    part: poly.parts_at(f).0,
                    vertex: f,
                });
            }
            if !poly.vertex_in(e, own_part(Pin::E)) && !ties_with_own_part(poly, Pin::E, e, dir_e) {
                out.push(Fault::Touches {
                    pin: Pin::E,
                    part: poly.parts_at(e).1,
                    vertex: e,
                });
            }
            out
        }
        Lay::Straight => vec![Fault::Straight],
        Lay::PinInside(pin) => vec![Fault::PinInside(pin)],
    }
}

/// An open run of one fault over consecutive angles.
struct FaultRun {
    fault: Fault,
    first: f64,
    last: f64,
    count: usize,
    /// Index of the last sample in the run.
    at: usize,
}

pub(crate) fn check(poly: &Contour<Section>, sweep: &Sweep) -> ContactCheck {
    let mut done: Vec<FaultRun> = Vec::new();
    let mut open: Vec<FaultRun> = Vec::new();
    let mut violations = 0;
    for (i, sample) in sweep.samples.iter().enumerate() {
        let here = faults(poly, sample);
        violations += usize::from(!here.is_empty());
        // Runs that do not go on at this angle are finished.
        let (going, ended): (Vec<FaultRun>, Vec<FaultRun>) = open
            .into_iter()
            .partition(|run| run.at + 1 == i && here.iter().any(|f| f.same_kind(&run.fault)));
        done.extend(ended);
        open = going;
        for fault in here {
            match open.iter_mut().find(|r| r.fault.same_kind(&fault)) {
                Some(run) => {
                    run.last = sample.angle;
                    run.count += 1;
                    run.at = i;
                }
                None => open.push(FaultRun {
                    fault,
                    first: sample.angle,
                    last: sample.angle,
                    count: 1,
                    at: i,
                }),
            }
        }
    }
    done.extend(open);
    done.sort_by(|a, b| a.first.total_cmp(&b.first));
    let findings = done.iter().map(|run| finding(poly, run)).collect();
    ContactCheck {
        findings,
        violations,
    }
}

fn finding(poly: &Contour<Section>, run: &FaultRun) -> Finding {
    let span = if run.count == 1 {
        format!("at {:.3}°", run.first.to_degrees())
    } else {
        format!(
            "from {:.3}° to {:.3}° ({} checked angles)",
            run.first.to_degrees(),
            run.last.to_degrees(),
            run.count
        )
    };
    let mut location = Location::at_angle(run.first);
    if let Fault::Touches { part, vertex, .. } = run.fault {
        location = Location {
            angle: Some(run.first),
            ..Location::at_vertex(vertex, part, poly.points[vertex])
        };
    }
    Finding {
        check: Check::Contact,
        severity: Severity::Error,
        message: format!("{} {span}", run.fault.describe()),
        location,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::clearance::tests::paper_n90;
    use crate::check::rotation::sweep_of as sweep;
    use crate::check::tests::hand_made;
    use crate::geom::{Point2, rotation_ccw};
    use crate::profile::Profile;

    #[test]
    fn paper_optimum_touches_only_its_arcs() {
        let (p, poly) = paper_n90();
        let c = check(&poly, &sweep(&poly, &p, 10));
        assert_eq!(c.violations, 0);
        assert!(c.findings.is_empty());
    }

    /// A hand-made pulley whose Arc AB ends early at A (120°) and whose Arc BC is a circle
    /// too far from E, turned through 143°: the E side runs onto Arc AB, the F side onto Line DA.
    #[test]
    fn foreign_parts_are_reported_by_side_and_angle() {
        let (mut p, _) = paper_n90();
        p.design.range = 2.5;
        let on_circle = |deg: f64| {
            let a = deg.to_radians();
            Point2::new(30.0 * a.cos(), 30.0 * a.sin())
        };
        let poly = hand_made(vec![on_circle(105.0), on_circle(120.0)])
            .contour
            .flatten(0.005);
        let c = check(&poly, &sweep(&poly, &p, 10));
        assert!(c.violations > 0);
        let find = |text: &str| {
            c.findings
                .iter()
                .find(|f| f.message.contains(text))
                .unwrap_or_else(|| panic!("no '{text}' in {:#?}", c.findings))
        };
        let e_side = find("E side touches Arc AB");
        let f_side = find("F side touches Line DA");
        for f in [e_side, f_side] {
            assert_eq!(f.severity, Severity::Error);
            assert!(f.message.contains("checked angles"), "{}", f.message);
        }
        // On the circle E's tangent passes B at 75.7°; the polygon's contact leaves B once E is
        // in line with the chord B → P (82.7°). F reaches D when in line with A → D (97.6°).
        let deg = |f: &Finding| f.location.angle.expect("angle").to_degrees();
        assert!((deg(e_side) - 82.7).abs() < 0.5, "{}", deg(e_side));
        assert!((deg(f_side) - 97.5).abs() < 0.5, "{}", deg(f_side));
        assert_eq!(f_side.location.vertex, Some(poly.start_of(Section::ArcCd)));
    }

    /// Issue 23's tie, on a hand-made pulley: at the last angle of the check the E-side cable
    /// leaves B along Arc AB's first edge, whose far vertex lies `out` mm beyond that cable line
    /// (away from the pulley). Gives the profile, the polygon, the vertex and the last angle.
    fn grazed_at_last_angle(out: f64) -> (Profile, Contour<Section>, usize, f64) {
        let (p, paper) = paper_n90();
        // The check's own last angle and E there, body frame, computed as the sweep does.
        let last = sweep(&paper, &p, 10).samples.last().expect("angles").angle;
        let e = rotation_ccw(last) * p.design.e;
        let b = Point2::new(0.0, 30.0);
        let along = (b - e).normalize();
        let beyond = Vec2::new(along.y, -along.x);
        let grazed = b + along * 3.0 + beyond * out;
        let poly = hand_made(vec![grazed, Point2::new(-27.0, 0.0)])
            .contour
            .flatten(0.005);
        let vertex = poly
            .points
            .iter()
            .position(|&v| v == grazed)
            .expect("the grazed vertex");
        assert!(poly.vertex_in(vertex, Section::ArcAb) && !poly.vertex_in(vertex, Section::ArcBc));
        (p, poly, vertex, last)
    }

    /// 1e−14 mm is rounding: the cable touches B and the Arc AB vertex with the same line, so
    /// no contact is told, whichever of the two the tangent walk settles on (the one lay takes
    /// the nearer within `eps::TOUCH`, B; a walk that compared with exact 0 took the vertex).
    #[test]
    fn a_tie_at_the_last_angle_is_not_a_contact() {
        let (p, poly, vertex, last) = grazed_at_last_angle(1e-14);
        let s = sweep(&poly, &p, 10);
        let end = s.samples.last().expect("angles");
        assert_eq!(end.angle, last);
        assert!(matches!(end.lay, Lay::Wrapped { .. }), "{:?}", end.lay);
        let mut grazing = s.clone();
        if let Some(end) = grazing.samples.last_mut() {
            // The exact-zero walk's choice: the contact check alone must not call it a contact.
            if let Lay::Wrapped { f, .. } = end.lay {
                end.lay = Lay::Wrapped { f, e: vertex };
            }
        }
        assert_eq!(check(&poly, &grazing).violations, 0);
        let c = check(&poly, &s);
        assert_eq!(c.violations, 0, "{:#?}", c.findings);
        assert!(c.findings.is_empty(), "{:#?}", c.findings);
    }

    /// 1e−3 mm is a real contact: the same vertex is reported, at the last angle.
    #[test]
    fn a_penetration_at_the_last_angle_is_a_contact() {
        let (p, poly, vertex, last) = grazed_at_last_angle(1e-3);
        let c = check(&poly, &sweep(&poly, &p, 10));
        assert_eq!(c.findings.len(), 1, "{:#?}", c.findings);
        let f = &c.findings[0];
        assert!(
            f.message
                .contains("E side touches Arc AB instead of Arc BC"),
            "{}",
            f.message
        );
        assert_eq!(f.location.vertex, Some(vertex));
        let first = f.location.angle.expect("angle");
        assert!(first <= last && c.violations >= 1);
    }
}
