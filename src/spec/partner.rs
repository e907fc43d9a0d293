//! `partner:` of a pulley spec → the `Partner` of an antagonistic pair.
//!
//! Takes the raw spec, the first cable's design and the cable diameter; gives the partner's
//! pins (absent `pins:`: the first cable's mirrored about the y axis) and pushes a located
//! problem for a pin on the wrong side (Fx > 0 and Ey < 0 for the partner, whose cable turns
//! counter-clockwise over the top) or inside the pulley. The rules are the method's frame rules
//! applied to the partner's standard design (`model::partner::standard_design`).

use super::checker::Checker;
use super::raw::RawSpec;
use crate::model::Partner;
use crate::model::guide::Guides;
use crate::model::partner as transform;
use crate::model::{Design, FrameProblem, Pin};

/// The partner of `raw`, if it has `partner:`.
pub(super) fn partner(
    raw: &RawSpec,
    first: &Design,
    cable_diameter: f64,
    c: &mut Checker,
) -> Option<Partner> {
    let section = raw.partner.as_ref()?;
    let Some(pins) = &section.value.pins else {
        return Some(Partner::mirror_of(first));
    };
    let f = super::pin::pin(&pins.f, "partner.pins.f", None, c);
    let e = super::pin::pin(&pins.e, "partner.pins.e", Some(-first.l_oc), c);
    let partner = Partner {
        f: f.at,
        e: e.at,
        guides: Guides {
            f: f.guide(cable_diameter),
            e: e.guide(cable_diameter),
        },
    };
    let standard = transform::standard_design(first, &partner);
    for problem in standard.frame_problems() {
        let (key, loc, point) = match problem {
            FrameProblem::WrongSide(Pin::F) | FrameProblem::PinInside { pin: Pin::F, .. } => {
                ("partner.pins.f", &pins.f.referenced, partner.f)
            }
            FrameProblem::WrongSide(Pin::E) | FrameProblem::PinInside { pin: Pin::E, .. } => {
                ("partner.pins.e", &pins.e.referenced, partner.e)
            }
            _ => continue,
        };
        let value = format!("[{}, {}]", point.x, point.y);
        let expected = match (problem, key) {
            (
                FrameProblem::PinInside {
                    distance, r_max, ..
                },
                _,
            ) => format!(
                "a pin outside the pulley: distance from O > {r_max:.4} mm (largest Arc BC \
                 radius), not {distance:.4} mm"
            ),
            (_, "partner.pins.f") => "Fx > 0 (the partner's pin F is on its incoming side, right \
                                      of O: its cable turns counter-clockwise over the top)"
                .to_string(),
            _ => "Ey < 0 (the partner's pin E is on its outgoing side, below O)".to_string(),
        };
        c.report(key, loc, value, &expected);
    }
    Some(partner)
}
