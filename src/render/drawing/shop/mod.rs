//! `<name>-shop.svg`: the shop drawing of one built part, a second A3 sheet beside the check
//! sheet (`drawing`), with the sizes a machinist or a printer needs to make and inspect it.
//!
//! Takes a `ShopInput`: the built part (its layers' contours, hub, bore, set screw), its plates
//! (the bolt pattern), its print summary and its extent (overall radius and bounds, as
//! report.json and `check` state them); gives an SVG in millimetres on the drawing's template.
//! The sheet shows:
//! - the plan view (along the axis, from the top of the stack) at a standard scale: the flange
//!   outline, the groove bottom and the hub hidden under it, the bore with its D-flat, the bolt
//!   holes on their circle, the set screw's axis; the flange's outside size across x and y and
//!   the overall radius to the part's farthest point; callouts for the bore, the hub, the bolts
//!   and the set screw;
//! - section A–A, the half of the part on +x cut through the axis (the plane y = 0), at its own
//!   scale: each layer's face from the bore to its outside edge there, each layer's thickness,
//!   the height z of every face, the groove's width and depth, the bore and the hub;
//! - the notes: the layers as a table (thickness, z, outside size), the features, and how to
//!   make the part by laser cutting and by printing.
//!
//! Every figure is read from the built part (`part::Part`, `Plates`, `PrintSummary`,
//! `Extent`), never recomputed from the spec. Labels are placed by `render::label` so that none
//! covers another or a point marker. Deterministic like the drawing. Layout: this file puts the
//! panels on the page; `plan` (the plan view), `section` (section A–A), `notes` (the notes),
//! `marks` (contours as paths, callouts).

mod marks;
mod notes;
mod plan;
mod section;

use super::sheet;
use super::view::scale_label;
use crate::part::{Extent, Part, Plates};
use crate::render::label::{Placer, Quad};
use crate::solid::print::PrintSummary;
use ::svg::node::element::Group;
use std::io::{self, Write};

/// What the shop drawing shows: one built part.
#[derive(Clone, Copy, Debug)]
pub struct ShopInput<'a> {
    /// Design name for the title block and the notes.
    pub name: &'a str,
    /// The part: layers' contours, hub, bore, set screw.
    pub part: &'a Part,
    /// Its plates: the bolt pattern and the kerf they are cut with.
    pub plates: &'a Plates,
    /// The solid as printed: placement, flanks, groove bottom width.
    pub print: &'a PrintSummary,
    /// The part's overall radius and bounds (`Part::extent`).
    pub extent: Extent,
    /// The validation verdict for the title block ("PASSED", "FAILED: …").
    pub status: &'a str,
}

/// Writes the shop drawing as SVG.
pub fn write(input: &ShopInput, mut w: impl Write) -> io::Result<()> {
    w.write_all(render(input).as_bytes())
}

/// The shop drawing as an SVG document.
pub fn render(input: &ShopInput) -> String {
    // Inside the frame, clear of the title block (templates/sheet.svg).
    let mut placer = Placer::within(11.0, 11.0, 409.0, 286.0);
    placer.block(Quad::rect(290.0, 257.0, 410.0, 287.0));
    let plan = plan::view(input, &mut placer);
    let section = section::view(input, &mut placer);
    let groups: Vec<Group> = vec![plan.group, section.group, notes::panel(input, &mut placer)];
    let content: Vec<String> = groups.iter().map(|g| g.to_string()).collect();
    let scale = format!(
        "plan {}, section A–A {}",
        scale_label(plan.scale),
        scale_label(section.scale)
    );
    sheet::page_of(
        input.name,
        "shop drawing: the sizes to make and inspect the part",
        &scale,
        input.status,
        &content.join("\n"),
    )
}

/// A panel and the scale it is drawn at.
pub(super) struct Scaled {
    group: Group,
    scale: f64,
}
