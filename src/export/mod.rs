//! Serialisers of finished results: each takes validated data and a writer, no geometry here.
//!
//! Layout: one module per output of `build` (`dxf` the plates (`arcs`: their contours as
//! written, the profile's chords as fitted arcs or as chords), `stl` the solid, `svg` the
//! drawing, `report` report.json, `threemf` the solid for slicers, `step` the solid for CAD, `cut_svg` the plates as a
//! laser cut SVG), `search` for the outputs of `optimize`, and `outputs`, the
//! list of what each command writes; `write`, the one place outputs reach the disk: a whole
//! set staged beside its folder and swapped in (`write::write_set`), never outside `-o`, or one
//! file through a temporary file and a rename (`write::write_file`).
//! Numbers are formatted by `geom::format` (fixed decimals, −0 as 0).

pub mod arcs;
pub mod csv;
pub mod cut_svg;
pub mod dxf;
pub mod outputs;
pub mod step;
pub mod stl;
pub mod threemf;
pub mod write;

pub use outputs::{Format, Rendered};

pub use write::write_atomic;
