//! The SVG pictures: the drawing of one design (`drawing`), the search's scatter plots
//! (`search`), measured.svg (`measured`) and robot.svg (`robot`).
//!
//! Takes finished results (an analysis's figures, a search's tables, a measured comparison, a
//! robot's coupling) and gives SVG text; no geometry is made here. Every plot is drawn with
//! `chart` (axes, ticks, grid, series, legend).

pub(crate) mod chart;
pub mod drawing;
pub(crate) mod label;
pub mod measured;
pub mod robot;
pub(crate) mod search;
