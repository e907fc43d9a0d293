//! The units hint: lengths in a spec are millimetres, and a design whose lengths look like
//! metres (a pulley radius under 0.1 mm, an |OC| under 0.5 mm, or every length of the design
//! under 0.5 mm) is refused at the key with the length it probably meant, instead of being
//! solved into a part a thousand times too small whose every check then fails.
//!
//! Takes the raw spec and the design built from it; pushes at most one located problem per
//! key (one in all when every length is small).

use super::checker::Checker;
use super::raw::{Num, RawSpec};
use crate::model::Design;

/// A pulley radius below this (mm) is taken for metres.
const SMALLEST_RADIUS: f64 = 0.1;
/// An |OC| below this (mm), or every length of the design below it, is taken for metres.
const SMALLEST_LENGTH: f64 = 0.5;

/// Pushes the hint for every length of `d` that looks like metres, located at its key.
pub(super) fn check(raw: &RawSpec, d: &Design, c: &mut Checker) {
    let lengths = [d.r1, d.l_oc, d.f.coords.norm(), d.e.coords.norm()];
    let finite = lengths.iter().all(|v| v.is_finite() && *v > 0.0);
    if finite && lengths.iter().all(|&v| v < SMALLEST_LENGTH) {
        let r1 = &raw.joint.pulley_radius;
        c.report(
            "joint.pulley_radius",
            &r1.referenced,
            r1.value,
            &format!(
                "lengths in millimetres; every length of this design (r1, l_oc, the pins) is \
                 under {SMALLEST_LENGTH} mm, which looks like metres ({} mm?)",
                in_millimetres(r1.value)
            ),
        );
        return;
    }
    hint(
        "joint.pulley_radius",
        &raw.joint.pulley_radius,
        SMALLEST_RADIUS,
        c,
    );
    if let Some(upper) = &raw.joint.upper_pulley_radius {
        hint("joint.upper_pulley_radius", upper, SMALLEST_RADIUS, c);
    }
    hint("arc_bc.l_oc", &raw.arc_bc.l_oc, SMALLEST_LENGTH, c);
}

/// "lengths in millimetres; 0.01 looks like metres (10 mm?)" for a positive `v` below `below`.
fn hint(path: &str, v: &Num, below: f64, c: &mut Checker) {
    if v.value > 0.0 && v.value < below {
        c.report(
            path,
            &v.referenced,
            v.value,
            &format!(
                "lengths in millimetres; {} looks like metres ({} mm?)",
                v.value,
                in_millimetres(v.value)
            ),
        );
    }
}

/// `metres` × 1000, printed as short as it is (0.013 → "13", not "13.000000000000002").
fn in_millimetres(metres: f64) -> String {
    let mm = (metres * 1e3 * 1e6).round() / 1e6;
    format!("{mm}")
}

#[cfg(test)]
mod tests {
    use super::in_millimetres;

    #[test]
    fn metres_print_as_millimetres_as_written() {
        assert_eq!(in_millimetres(0.01), "10");
        assert_eq!(in_millimetres(0.013), "13");
        assert_eq!(in_millimetres(0.0365), "36.5");
    }
}
