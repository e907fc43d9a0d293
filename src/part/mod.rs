//! The manufacturable part: closed outline + `PartParams` → 2D contours, the 3D solid and the
//! plates to cut from sheet stock.
//!
//! Takes the closed outline of a profile (`profile::outline`, the cable's centre line) and the
//! part parameters; gives a `Part`: the groove bottom (the outline offset inward by the cable
//! radius, so the cable's centre line runs on the computed profile), the flange contour (the
//! outline offset outward by the flange height), the GT2 hub contour, the bore and the optional
//! set-screw hole. `solid` turns it into a watertight triangle `Mesh`, `plates` into the sheets
//! for laser cutting. No I/O here; the exporters in `export` serialise the results.
//!
//! Axial stack (z, mm, from 0): hub (hub width) | flange (flange thickness) | core (groove
//! width) | flange (flange thickness); the plates are this stack. The solid adds a V-flank
//! between the core and each flange and is placed for printing (`print`). The bore runs through everything; the set-screw hole is
//! radial through the hub wall at mid-height. The set screw, the D-flat it bears on and the
//! middle of one hub land all face −y (towards D), away from the cable's working arcs.
//!
//! Curves that are true arcs (Arc CD and its offsets, round joins, the hub and the bore) stay
//! arcs here; the solver's points (Arc BC, Arc AB) stay the polyline they are. Every contour's
//! segments are tagged `geom::Trace`: the chords of Arc BC and Arc AB (and what the offsets make
//! of them) `Sampled`, true lines and arcs `Exact`, so that an exporter can replace the chords
//! by fitted arcs and keep the rest. Chord tolerance (`PartParams::chord_tolerance`) applies
//! wherever an arc becomes chords.

pub mod anchor;
pub(crate) mod bolts;
pub(crate) mod bore;
pub(crate) mod gt2;
pub(crate) mod hub;
pub mod pair;
pub(crate) mod plates;

pub use crate::geom::Arc;
pub use anchor::AnchorHole;
pub use bolts::{BoltPattern, MIN_WALL as MIN_BOLT_WALL, NUT_DIAMETER_RATIO};
pub use bore::Bore;
pub use gt2::Gt2;
pub use hub::Hub;
pub use plates::{Cut, Engrave, Plate, Plates, plates, ray_radius};

use crate::geom::{self, Contour, Point2, Trace};
use crate::model::PartParams;
use crate::profile::outline::{Outline, Section};
use thiserror::Error;

/// Polar angle at which the set screw, the bore's D-flat and a hub land are centred (−y).
pub const SET_SCREW_ANGLE: f64 = -std::f64::consts::FRAC_PI_2;

/// Why a part could not be made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PartError {
    /// An outline could not be offset.
    #[error(transparent)]
    Offset(#[from] geom::OffsetError),
    /// The hub grooves leave no land.
    #[error(
        "the GT2 hub's {teeth} grooves (tooth allowance {allowance:.3} mm) leave no land between them"
    )]
    HubGroovesOverlap {
        /// Hub teeth.
        teeth: u32,
        /// Groove allowance (mm).
        allowance: f64,
    },
    /// A feature does not fit inside another.
    #[error("{what} ({size:.3} mm) does not fit inside {inside} ({room:.3} mm)")]
    DoesNotFit {
        /// The feature, e.g. "the bore".
        what: &'static str,
        /// Its size (mm).
        size: f64,
        /// What it must fit inside.
        inside: &'static str,
        /// The room there (mm).
        room: f64,
    },
    /// The set-screw hole cannot be meshed.
    #[error(
        "the set-screw hole (diameter {diameter:.3} mm) cannot be meshed: {reason}; choose a smaller screw or more hub teeth"
    )]
    SetScrew {
        /// Hole diameter (mm).
        diameter: f64,
        /// Why.
        reason: String,
    },
    /// The bolt holes asked for do not fit the plates.
    #[error("{field}: {reason}")]
    Bolts {
        /// The spec field at fault.
        field: &'static str,
        /// What does not fit, and the room there is.
        reason: String,
    },
    /// The anchor hole does not fit.
    #[error("{key} {diameter:.3} mm: the anchor hole {reason}")]
    Anchor {
        /// The spec key of its diameter.
        key: &'static str,
        /// Its diameter (mm).
        diameter: f64,
        /// Where it does not fit, and what to change.
        reason: String,
    },
    /// The solid's boundary, or its mesh, cannot be built.
    #[error("the solid cannot be built: {reason}")]
    Solid {
        /// Which step failed, and why.
        reason: String,
    },
}

/// A radial set-screw hole through the hub wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetScrew {
    /// Hole diameter (mm).
    pub diameter: f64,
    /// Polar angle of the hole's axis (radians).
    pub angle: f64,
    /// Height of the axis (mm, in the hub).
    pub z: f64,
}

/// The layers of the axial stack, bottom to top.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayerKind {
    /// The GT2 hub.
    Hub,
    /// A flange plate, either side of the core.
    Flange,
    /// The core plate the cable lies on.
    Core,
    /// The flange between the two grooves of a pair part.
    Separator,
    /// The core plate of a pair part's second groove (the partner cable's).
    PartnerCore,
    /// The outer flange beyond a pair part's second groove.
    PartnerFlange,
}

impl LayerKind {
    /// True for a layer the cable lies on.
    pub fn is_core(self) -> bool {
        matches!(self, LayerKind::Core | LayerKind::PartnerCore)
    }
}

/// One layer of the stack: its kind and its z range (mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layer {
    /// What the layer is.
    pub kind: LayerKind,
    /// Lower face height (mm).
    pub bottom: f64,
    /// Upper face height (mm).
    pub top: f64,
}

/// The part, body frame (x, y as the profile; z along the axis), mm.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// The part parameters of the spec.
    pub params: PartParams,
    /// The outline the cable's centre line runs on (as closed by `profile::outline`).
    pub pitch: Contour<Trace>,
    /// Groove bottom: `pitch` offset inward by the cable radius.
    pub core: Contour<Trace>,
    /// Flange outline: `pitch` offset outward by the flange height.
    pub flange: Contour<Trace>,
    /// The hub: GT2 or plain.
    pub hub: Hub,
    /// The hub's outside contour.
    pub hub_contour: Contour<Trace>,
    /// The bore, with its flat if any.
    pub bore: Bore,
    /// The set-screw hole, when the spec asks for one.
    pub set_screw: Option<SetScrew>,
    /// The index marks the profile plates carry to line them up when stacking: a letter and
    /// its polar angle (radians). A decoupling pulley's are C (+x) and B (the design's Arc BC
    /// span); a spool's keep clear of its anchor hole (`anchor::SPOOL_MARKS`).
    pub index_marks: [(&'static str, f64); 2],
    /// The cable-end hole of a spool pulley (`anchor`), axial through every layer that holds
    /// it.
    pub anchor_hole: Option<AnchorHole>,
    /// The second groove of a pair part (`pair::with_partner`), above the first.
    pub partner: Option<pair::PartnerGroove>,
}

/// The outline as the part's contour, normalised: the solver's points as straight segments
/// tagged `Sampled` (the chords of Arc BC and Arc AB), every other segment (Line DA, Arc CD,
/// the rounded corners' arcs) `Exact`.
pub fn pitch_contour(outline: &Outline) -> Contour<Trace> {
    let c = &outline.contour;
    let tags = c
        .tags
        .iter()
        .zip(&c.bulges)
        .map(|(section, &bulge)| match section {
            Section::ArcBc | Section::ArcAb if bulge == 0.0 => Trace::Sampled,
            _ => Trace::Exact,
        })
        .collect();
    Contour {
        points: c.points.clone(),
        bulges: c.bulges.clone(),
        tags,
    }
    .normalised()
}

/// Builds the part of `outline` with `params`; `b_angle` is the polar angle of B (the Arc BC
/// span), where the plates' "B" mark is engraved.
pub fn build(outline: &Outline, params: &PartParams, b_angle: f64) -> Result<Part, PartError> {
    on_pitch(pitch_contour(outline), params, [("C", 0.0), ("B", b_angle)])
}

/// Builds the part whose cable's centre line runs on `pitch` (closed, counter-clockwise), its
/// plates marked with `index_marks`: the groove bottom, flanges, hub, bore and set screw.
pub fn on_pitch(
    pitch: Contour<Trace>,
    params: &PartParams,
    index_marks: [(&'static str, f64); 2],
) -> Result<Part, PartError> {
    let tol = params.chord_tolerance;
    let core = geom::offset(&pitch, -params.cable_radius(), tol)?;
    let flange = geom::offset(&pitch, params.flange_height, tol)?;
    let hub = Hub::of(params);
    let hub_contour = hub.contour()?.tagged(Trace::Exact);
    let bore = Bore {
        radius: 0.5 * (params.bore_diameter + params.bore_fit_clearance),
        flat_depth: params.bore_d_flat,
        flat_angle: SET_SCREW_ANGLE,
    };
    let nearest = |c: &Contour<Trace>| geom::clearance(&c.flatten(tol).points);
    let fits = |what, size: f64, inside, room: f64| {
        if size < room {
            Ok(())
        } else {
            Err(PartError::DoesNotFit {
                what,
                size,
                inside,
                room,
            })
        }
    };
    let hub_radius = 0.5 * hub.outside_diameter();
    fits(
        "the bore radius",
        bore.radius,
        hub.root_word(),
        0.5 * hub.root_diameter(),
    )?;
    fits(
        hub.radius_word(),
        hub_radius,
        "the flange's nearest radius",
        nearest(&flange),
    )?;
    fits(
        "the bore radius",
        bore.radius,
        "the groove bottom's nearest radius",
        nearest(&core),
    )?;
    let set_screw = params.set_screw_diameter.map(|diameter| SetScrew {
        diameter,
        angle: SET_SCREW_ANGLE,
        z: 0.5 * params.hub_width,
    });
    if let Some(s) = set_screw {
        fits(
            "the set-screw diameter",
            s.diameter,
            "the hub width",
            params.hub_width,
        )?;
    }
    Ok(Part {
        params: *params,
        pitch,
        core,
        flange,
        hub,
        hub_contour,
        bore,
        set_screw,
        index_marks,
        anchor_hole: None,
        partner: None,
    })
}

/// The part's size in its own frame (about the pulley axis O).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Extent {
    /// The largest distance of the part from the axis O (mm): the radius of the smallest disc
    /// about O it turns in.
    pub overall_radius: f64,
    /// Its bounding box in the body frame: `[x_min, y_min, x_max, y_max]` (mm).
    pub bounds: [f64; 4],
}

/// Chord tolerance of the flattening the extent is measured on (mm): an arc's flattened
/// vertices lie on it, so the radius is low by at most this. A sampling resolution, not a
/// comparison tolerance (those are `geom::eps`'s).
const EXTENT_TOLERANCE: f64 = 1e-4;

impl Part {
    /// The part's overall radius and bounding box, over every layer's outer contour (flanges,
    /// hub, a pair's separator and partner flange).
    pub fn extent(&self) -> Extent {
        let mut contours = vec![&self.flange, &self.hub_contour];
        if let Some(p) = &self.partner {
            contours.extend([&p.flange, &p.separator]);
        }
        let points: Vec<Point2> = contours
            .iter()
            .flat_map(|c| c.flatten(EXTENT_TOLERANCE).points)
            .collect();
        let fold = |f: fn(f64, f64) -> f64, start: f64, v: fn(&Point2) -> f64| {
            points.iter().map(v).fold(start, f)
        };
        Extent {
            overall_radius: fold(f64::max, 0.0, |p| p.coords.norm()),
            bounds: [
                fold(f64::min, f64::INFINITY, |p| p.x),
                fold(f64::min, f64::INFINITY, |p| p.y),
                fold(f64::max, f64::NEG_INFINITY, |p| p.x),
                fold(f64::max, f64::NEG_INFINITY, |p| p.y),
            ],
        }
    }

    /// The kinds of the stack's layers, bottom to top: hub, flange, core, flange; a pair part:
    /// hub, flange, core, separator, partner core, partner flange.
    pub fn kinds(&self) -> Vec<LayerKind> {
        use LayerKind::*;
        match self.partner {
            None => vec![Hub, Flange, Core, Flange],
            Some(_) => vec![Hub, Flange, Core, Separator, PartnerCore, PartnerFlange],
        }
    }

    /// The axial thickness of a layer of `kind`.
    pub fn thickness(&self, kind: LayerKind) -> f64 {
        let p = &self.params;
        match kind {
            LayerKind::Hub => p.hub_width,
            LayerKind::Core | LayerKind::PartnerCore => p.groove_width,
            _ => p.flange_thickness,
        }
    }

    /// The stack, bottom to top, layers touching (flat flanges).
    pub fn layers(&self) -> Vec<Layer> {
        self.stacked(|_, _| 0.0)
    }

    /// The stack, bottom to top, with `gap(below, kind)` of height left open under each layer
    /// but the first (the printed part's groove flanks).
    pub fn stacked(&self, gap: impl Fn(LayerKind, LayerKind) -> f64) -> Vec<Layer> {
        let mut z = 0.0;
        let mut below = None;
        self.kinds()
            .into_iter()
            .map(|kind| {
                if let Some(under) = below.replace(kind) {
                    z += gap(under, kind);
                }
                let bottom = z;
                z += self.thickness(kind);
                Layer {
                    kind,
                    bottom,
                    top: z,
                }
            })
            .collect()
    }

    /// Total height of the stack.
    pub fn height(&self) -> f64 {
        self.layers().last().map_or(0.0, |l| l.top)
    }

    /// Where a groove flank between layers `a` and `b` ends when one of them is the separator
    /// of a pair part: the groove's own flange (the rest of the separator's face is a flat
    /// step). `None` for every other pair of layers.
    pub fn foot(&self, a: LayerKind, b: LayerKind) -> Option<&Contour<Trace>> {
        let p = self.partner.as_ref()?;
        match (a, b) {
            (LayerKind::Core, LayerKind::Separator) => Some(&self.flange),
            (LayerKind::Separator, LayerKind::PartnerCore) => Some(&p.flange),
            _ => None,
        }
    }

    /// The outside contour of a layer.
    pub fn contour(&self, kind: LayerKind) -> &Contour<Trace> {
        match kind {
            LayerKind::Hub => &self.hub_contour,
            LayerKind::Flange => &self.flange,
            LayerKind::Core => &self.core,
            LayerKind::Separator | LayerKind::PartnerCore | LayerKind::PartnerFlange => {
                let p = self
                    .partner
                    .as_ref()
                    .expect("invariant: only a pair part has the partner's layers");
                match kind {
                    LayerKind::Separator => &p.separator,
                    LayerKind::PartnerCore => &p.core,
                    _ => &p.flange,
                }
            }
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::geom::{Segment, signed_area};
    use crate::model::{Design, SolverOptions};
    use crate::profile::{self, outline};

    pub(crate) fn paper_part(steps: usize, params: &PartParams) -> Part {
        let p = profile::solve(
            &Design::paper_optimum(),
            &SolverOptions {
                steps,
                ..SolverOptions::default()
            },
        );
        build(&outline::close(&p), params, p.design.span).expect("part")
    }

    #[test]
    fn pitch_contour_is_the_exported_polygon() {
        let p = profile::solve(&Design::paper_optimum(), &SolverOptions::default());
        let outline = outline::close(&p);
        let poly = outline.contour.flatten(0.005);
        assert_eq!(pitch_contour(&outline).flatten(0.005).points, poly.points);
    }

    #[test]
    fn offsets_are_at_the_right_distance() {
        let params = PartParams::default();
        let part = paper_part(450, &params);
        let pitch = part.pitch.flatten(1e-4).points;
        let dist_to = |q: Point2, poly: &[Point2]| {
            (0..poly.len())
                .map(|i| segment_distance(q, poly[i], poly[(i + 1) % poly.len()]))
                .fold(f64::INFINITY, f64::min)
        };
        for (contour, want) in [(&part.core, 0.5), (&part.flange, 3.0)] {
            let pts = contour.flatten(1e-4).points;
            for q in pts.iter().step_by(7) {
                // The flange's mitres lie up to the tolerance outside the exact offset.
                assert_near!(dist_to(*q, &pitch), want, 0.005 + 1e-4);
            }
        }
        // Areas (nothing vanishes at these distances): an offset by ±d changes the area by
        // ±P·d + d²·(Σ tan(turn/2) at corners + Σ sweep/2 on arcs) inward (exact between lines,
        // to O(d³/R) where a line meets Arc CD), + π d² outward.
        let segs: Vec<Segment> = part.pitch.segments().collect();
        let perimeter: f64 = segs
            .iter()
            .map(|s| match s {
                Segment::Line { .. } => s.chord(),
                Segment::Arc(a) => a.radius * a.sweep.abs(),
            })
            .sum();
        let corners: f64 = (0..segs.len())
            .map(|i| {
                let turn = crate::geom::signed_angle(
                    segs[i].end_tangent(),
                    segs[(i + 1) % segs.len()].start_tangent(),
                );
                let arc = match segs[i] {
                    Segment::Arc(a) => 0.5 * a.sweep,
                    Segment::Line { .. } => 0.0,
                };
                (0.5 * turn).tan() + arc
            })
            .sum();
        let a = part.pitch.area();
        assert_near!(part.core.area(), a - perimeter * 0.5 + 0.25 * corners, 1e-3);
        assert_near!(
            part.flange.area(),
            a + perimeter * 3.0 + std::f64::consts::PI * 9.0,
            1e-3
        );
        // Chords of Arc CD (sagitta 1e-4) lose about ⅔·sagitta·length.
        assert_near!(signed_area(&pitch), a, 0.005);
    }

    fn segment_distance(q: Point2, a: Point2, b: Point2) -> f64 {
        let ab = b - a;
        let t = ((q - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
        (q - (a + ab * t)).norm()
    }

    #[test]
    fn stack_heights() {
        let part = paper_part(90, &PartParams::default());
        let l = part.layers();
        assert_eq!(
            l.iter().map(|l| l.kind).collect::<Vec<_>>(),
            vec![
                LayerKind::Hub,
                LayerKind::Flange,
                LayerKind::Core,
                LayerKind::Flange
            ]
        );
        assert_near!(part.height(), 7.0 + 2.0 + 1.5 + 2.0, 1e-12);
    }

    #[test]
    fn unsatisfied_profile_is_refused_with_a_reason() {
        // A set that fails at step 1 closes with A = B: Line DA runs along the y axis through
        // O, so neither the bore nor the hub fits inside the plates.
        let design = Design {
            dc: -0.2,
            ..Design::paper_optimum()
        };
        let p = profile::solve(&design, &SolverOptions::default());
        assert!(!p.satisfied());
        let err =
            build(&outline::close(&p), &PartParams::default(), p.design.span).expect_err("refused");
        assert!(matches!(err, PartError::DoesNotFit { .. }), "{err}");
        // Other satisfied designs make parts.
        for dc in [-0.15, -0.12] {
            let design = Design {
                dc,
                ..Design::paper_optimum()
            };
            let p = profile::solve(&design, &SolverOptions::default());
            build(&outline::close(&p), &PartParams::default(), p.design.span).expect("part");
        }
    }
}
