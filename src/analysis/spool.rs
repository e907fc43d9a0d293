//! A spool pulley's part, made by the one part pipeline: the law's outline (the cable's centre
//! line, as `law::synthesis` closes it) is the groove's pitch, so `part::on_pitch` offsets it to
//! the groove bottom and the flanges and adds the hub, bore and set screw of `part:`; the
//! cable-end hole goes in at the anchor (`part::anchor`); `BuiltPart::of` makes the solid, the
//! plates and the print summary every exporter reads.
//!
//! Takes a `SpoolSpec` and its `SpoolAnalysis`; gives the `BuiltPart` or the `PartError` of the
//! first step that fails.

use super::BuiltPart;
use crate::geom::{Contour, Trace, angle_of};
use crate::law::SpoolAnalysis;
use crate::part::{self, PartError, anchor};
use crate::spec::SpoolSpec;

/// The part of `spec`, whose law gave `analysis`.
pub fn make_part(spec: &SpoolSpec, analysis: &SpoolAnalysis) -> Result<BuiltPart, PartError> {
    let spool = &analysis.spool;
    // Every vertex is the synthesis's (the chain's meets and the core disc's chords): sampled.
    let pitch = Contour::polygon(spool.polygon.clone())
        .tagged(Trace::Sampled)
        .normalised();
    let at = spool.polygon[spool.anchor];
    let turn = angle_of(at.coords);
    let marks = anchor::SPOOL_MARKS.map(|(letter, a)| (letter, a + turn));
    let mut part = part::on_pitch(pitch, &spec.part, marks)?;
    part.anchor_hole = Some(anchor::place(&part, at, spec.anchor_hole_diameter)?);
    BuiltPart::of(part, &spec.name)
}
