//! DXF of the plates for laser cutting (R2000, millimetres).
//!
//! Takes `part::Plates` and a writer. Layers: CUT (red) holds every closed contour — one closed
//! LWPOLYLINE per contour, true arcs as bulges, the profile's chords as fitted arcs (bulges)
//! or as chords (`export::arcs`) — and round holes as CIRCLEs; ENGRAVE (blue)
//! holds the centre crosses, index marks and names as LINEs and TEXT. The version is set to
//! R2000 explicitly: the `dxf` crate defaults to R12, which has no LWPOLYLINE and no
//! `$INSUNITS`. Creation dates and GUIDs are fixed so that equal plates give equal files.
//! The crate writes the TABLE heads without handles, which R2000 readers repair (ezdxf's audit
//! lists one fix per table); `add_table_handles` gives each head a fresh handle instead. The
//! file opens with a comment (group 999) stating how the profile's curves are written and the
//! fit's measured deviation (`arcs::note`).

use super::arcs;
use crate::geom::Contour;
use crate::geom::format::norm_zero;
use crate::part::{Cut, Engrave, Plates};
use dxf::entities::{Circle, Entity, EntityType, Line, LwPolyline, Text};
use dxf::enums::{
    AcadVersion, DrawingUnits, HorizontalTextJustification, Units, VerticalTextJustification,
};
use dxf::tables::Layer;
use dxf::{Color, Drawing, LwPolylineVertex, Point};
use std::io::Write;
use thiserror::Error;

/// Layer of the cut contours.
pub const CUT: &str = "CUT";
/// Layer of the engravings.
pub const ENGRAVE: &str = "ENGRAVE";

/// Why the DXF could not be written.
#[derive(Debug, Error)]
pub enum DxfError {
    /// The DXF writer's own error.
    #[error("writing the DXF failed: {0}")]
    Dxf(String),
}

impl From<dxf::DxfError> for DxfError {
    fn from(e: dxf::DxfError) -> Self {
        DxfError::Dxf(e.to_string())
    }
}

/// A header with fixed dates (J2000.0) and zero GUIDs, read to replace the crate's defaults
/// (the current time and random GUIDs).
const FIXED_HEADER: &str = "  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1015\n\
  9\n$TDCREATE\n 40\n2451545.0\n  9\n$TDUCREATE\n 40\n2451545.0\n\
  9\n$TDUPDATE\n 40\n2451545.0\n  9\n$TDUUPDATE\n 40\n2451545.0\n\
  9\n$FINGERPRINTGUID\n  2\n{00000000-0000-0000-0000-000000000000}\n\
  9\n$VERSIONGUID\n  2\n{00000000-0000-0000-0000-000000000000}\n\
  0\nENDSEC\n  0\nEOF\n";

/// Writes `plates` as DXF to `w`.
pub fn write(plates: &Plates, mut w: impl Write) -> Result<(), DxfError> {
    let mut drawing = Drawing::new();
    let fixed = Drawing::load(&mut FIXED_HEADER.as_bytes())?;
    let h = &mut drawing.header;
    h.version = AcadVersion::R2000;
    h.default_drawing_units = Units::Millimeters;
    h.drawing_units = DrawingUnits::Metric;
    h.creation_date = fixed.header.creation_date;
    h.creation_date_universal = fixed.header.creation_date_universal;
    h.update_date = fixed.header.update_date;
    h.update_date_universal = fixed.header.update_date_universal;
    h.fingerprint_guid = fixed.header.fingerprint_guid;
    h.version_guid = fixed.header.version_guid;
    for (name, color) in [(CUT, 1), (ENGRAVE, 5)] {
        drawing.add_layer(Layer {
            name: name.to_string(),
            color: Color::from_index(color),
            ..Default::default()
        });
    }
    for plate in &plates.plates {
        for cut in &plate.cut {
            drawing.add_entity(on_layer(CUT, cut_entity(cut, plates.arc_fit)));
        }
        for e in &plate.engrave {
            drawing.add_entity(on_layer(ENGRAVE, engrave_entity(e)));
        }
    }
    let mut bytes = Vec::new();
    drawing.save(&mut bytes)?;
    let text = String::from_utf8(bytes).map_err(|e| DxfError::Dxf(e.to_string()))?;
    let text = add_table_handles(&text)?;
    let eol = if text.contains("\r\n") { "\r\n" } else { "\n" };
    let text = format!("999{eol}{}{eol}{text}", arcs::note(plates));
    w.write_all(text.as_bytes())
        .and_then(|()| w.flush())
        .map_err(|e| DxfError::Dxf(e.to_string()))
}

/// Inserts a handle (group 5) after every `0 TABLE / 2 name` head, numbered from `$HANDSEED`
/// on, and moves `$HANDSEED` past them.
fn add_table_handles(text: &str) -> Result<String, DxfError> {
    let eol = if text.contains("\r\n") { "\r\n" } else { "\n" };
    let lines: Vec<&str> = text.split(eol).collect();
    let missing = || DxfError::Dxf("no $HANDSEED in the header".to_string());
    let seed_at = lines
        .iter()
        .position(|l| l.trim() == "$HANDSEED")
        .ok_or_else(missing)?;
    let seed_line = seed_at + 2;
    let seed = lines
        .get(seed_line)
        .and_then(|h| u64::from_str_radix(h.trim(), 16).ok())
        .ok_or_else(missing)?;
    let mut next = seed;
    let mut out: Vec<String> = Vec::with_capacity(lines.len() + 32);
    let mut k = 0;
    while k < lines.len() {
        let is_head = k % 2 == 0
            && lines[k].trim() == "0"
            && lines.get(k + 1).is_some_and(|l| l.trim() == "TABLE")
            && lines.get(k + 2).is_some_and(|l| l.trim() == "2");
        if is_head && k + 3 < lines.len() {
            out.extend(lines[k..k + 4].iter().map(|l| l.to_string()));
            out.push("  5".to_string());
            out.push(format!("{next:X}"));
            next += 1;
            k += 4;
        } else {
            out.push(lines[k].to_string());
            k += 1;
        }
    }
    // The header comes before the tables: its line index is unchanged.
    out[seed_line] = format!("{next:X}");
    Ok(out.join(eol))
}

fn on_layer(layer: &str, specific: EntityType) -> Entity {
    let mut e = Entity::new(specific);
    e.common.layer = layer.to_string();
    e
}

fn point(x: f64, y: f64) -> Point {
    Point::new(norm_zero(x), norm_zero(y), 0.0)
}

fn cut_entity(cut: &Cut, arc_fit: Option<f64>) -> EntityType {
    match cut {
        Cut::Contour(c) => EntityType::LwPolyline(polyline(&arcs::written(c, arc_fit))),
        Cut::Circle { center, radius } => {
            EntityType::Circle(Circle::new(point(center.x, center.y), *radius))
        }
    }
}

fn polyline(c: &Contour) -> LwPolyline {
    let mut poly = LwPolyline {
        vertices: c
            .points
            .iter()
            .zip(&c.bulges)
            .map(|(p, &bulge)| LwPolylineVertex {
                x: norm_zero(p.x),
                y: norm_zero(p.y),
                bulge: norm_zero(bulge),
                ..Default::default()
            })
            .collect(),
        ..Default::default()
    };
    poly.set_is_closed(true);
    poly
}

fn engrave_entity(e: &Engrave) -> EntityType {
    match e {
        Engrave::Line { start, end } => {
            EntityType::Line(Line::new(point(start.x, start.y), point(end.x, end.y)))
        }
        Engrave::Text { at, height, text } => EntityType::Text(Text {
            location: point(at.x, at.y),
            second_alignment_point: point(at.x, at.y),
            text_height: *height,
            value: text.clone(),
            horizontal_text_justification: HorizontalTextJustification::Center,
            vertical_text_justification: VerticalTextJustification::Middle,
            ..Default::default()
        }),
    }
}
