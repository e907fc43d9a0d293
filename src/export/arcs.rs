//! The cut contours as the DXF and the cut SVG write them, and the note that says how.
//!
//! Takes `part::Plates`; gives each contour with its `Sampled` chords replaced by the arcs of
//! `geom::fit_arcs` within `Plates::arc_fit` (or left as chords when that is `None`), its exact
//! lines and arcs as they are, and one line stating the fit's tolerance and the largest
//! deviation it measured, for the files' header comments.

use crate::geom::format::fixed;
use crate::geom::{Contour, Trace, fit_arcs};
use crate::part::{Cut, Plates};

/// The contour `c` as written: `Sampled` chords as fitted arcs within `arc_fit` (mm), or as
/// chords when `None`.
pub fn written(c: &Contour<Trace>, arc_fit: Option<f64>) -> Contour {
    match arc_fit {
        Some(tolerance) => fit_arcs(c, tolerance).contour,
        None => c.untagged(),
    }
}

/// One line on how the profile's sampled curves are written: the chords replaced, the arcs
/// written, the tolerance and the largest deviation measured over every plate.
pub fn note(plates: &Plates) -> String {
    let contours = plates
        .plates
        .iter()
        .flat_map(|p| &p.cut)
        .filter_map(|c| match c {
            Cut::Contour(c) => Some(c),
            Cut::Circle { .. } => None,
        });
    let Some(tolerance) = plates.arc_fit else {
        return "profile curves as chords (part.export.curves: polylines)".to_string();
    };
    let (mut chords, mut arcs, mut lines, mut deviation) = (0, 0, 0, 0.0f64);
    for c in contours {
        let fit = fit_arcs(c, tolerance);
        chords += c.tags.iter().filter(|t| **t == Trace::Sampled).count();
        arcs += fit.arcs;
        lines += fit.lines;
        deviation = deviation.max(fit.deviation);
    }
    format!(
        "profile curves as arcs: {chords} chords replaced by {arcs} tangent-continuous arcs \
         ({lines} kept as lines); largest deviation from the chords {} mm, tolerance {} mm",
        fixed(deviation, 6),
        fixed(tolerance, 6)
    )
}
