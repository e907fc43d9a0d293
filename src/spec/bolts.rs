//! `part.plates:` — the bolt holes that fasten the laser-cut plates into one stack.
//!
//! Takes the raw section and the `Checker`; gives `Option<Bolts>`. `bolts: none` leaves the
//! holes out; `bolts: {count, diameter, circle}` asks for them (count 1..=12, default 3;
//! diameter in (0, 20] mm, default 3.2, the M3 clearance hole; circle: the bolt circle's radius
//! in mm, chosen automatically when absent). Whether they fit the plates is the part's to say
//! (`part::plates`), with the same field named.

use super::checker::{Allowed, Checker, Rule};
use super::raw::{RawBolts, RawPlates};
use crate::model::Bolts;

/// Largest number of holes on the circle.
const MAX_COUNT: i64 = 12;

/// The bolt holes asked for by `part.plates`; the default pattern when `bolts` is absent.
pub(super) fn bolts(raw: &RawPlates, c: &mut Checker) -> Option<Bolts> {
    let Some(v) = &raw.bolts else {
        return Some(Bolts::DEFAULT);
    };
    let pattern = match &v.value {
        RawBolts::Word(w) if w == "\"none\"" => return None,
        RawBolts::Word(w) => {
            c.report(
                "part.plates.bolts",
                &v.referenced,
                w,
                "none or {count, diameter, circle}",
            );
            return None;
        }
        RawBolts::Pattern(p) => p,
    };
    let mut b = Bolts {
        required: true,
        ..Bolts::DEFAULT
    };
    if let Some(n) = &pattern.count {
        let count = c.integer_in("part.plates.bolts.count", n, 1..=MAX_COUNT, "a hole count");
        b.count = count as u32;
    }
    let mm = |noun, allowed| Rule {
        noun,
        allowed,
        unit: "mm",
    };
    if let Some(d) = &pattern.diameter {
        let rule = mm("a diameter", Allowed::PositiveUpTo(20.0));
        b.diameter = c.num("part.plates.bolts.diameter", d, rule);
    }
    if let Some(r) = &pattern.circle {
        let rule = mm("a bolt circle radius", Allowed::PositiveUpTo(500.0));
        b.circle = Some(c.num("part.plates.bolts.circle", r, rule));
    }
    Some(b)
}
