//! Writers of the staged search's results (`search::SearchResult`): the stage and Pareto
//! tables (`csv`), the summary (`json`) and the scatter plots (`plot`). Each takes the search's
//! data and gives bytes or text; `export::files` says which file each becomes.

pub mod csv;
pub(crate) mod json;
pub(crate) mod plot;

use crate::search::Evaluated;

/// A set's error figures as one line of text ("e_peak +0.113497 mm, e_max_eq21 …", then
/// "e_peak_p95 …" when its stage computed it), for the comments of the spec files and the
/// command's summary.
pub fn figures(e: &Evaluated) -> String {
    let mut s = format!(
        "e_peak {:+.6} mm, e_max_eq21 {:+.6} mm",
        e.errors.e_peak, e.errors.e_max_eq21
    );
    if let Some(p) = e.e_peak_p95 {
        s += &format!(", e_peak_p95 {p:.6} mm (as built, design tolerances)");
    }
    s
}
