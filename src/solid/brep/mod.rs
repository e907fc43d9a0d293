//! The boundary representation of the part's solid, built from its layer stack.
//!
//! Takes a `Part` (its contours, the print `Stack` of `solid::print`: layer heights, flanks,
//! placement); gives a `Brep`: a closed `Shell` in the placement (mm) and the largest deviation
//! of its fitted curves from the part's contours. Every layer is an extruded region of its
//! contour; every flank a ruled face between two contours; the pair is just more layers.
//! - The hub and the bore are exact (`wall`): a PLANE per line, a CYLINDRICAL_SURFACE per arc,
//!   the set-screw hole a cylinder cut along its exact intersections with both.
//! - Every other layer's contour (flange, groove bottom, a pair's separator, partner groove
//!   bottom and flange) is a chain of cubic B-spline pieces (`ring`): its wall a ruled B-spline
//!   face per piece between the piece at the layer's bottom and at its top; a flank a ruled
//!   B-spline face per flange piece between it and the groove-bottom piece with the same knots,
//!   or the groove bottom's corner it faces (a face whose one row is that point).
//! - Where two layers meet at one height, or where a flank of a pair's groove ends on its own
//!   flange beside the separator, the step between the two contours is a PLANE with the larger
//!   contour as its outer loop; the bottom and the top caps are planes round the bore.
//!
//! Edges are shared by the two faces they bound (each curve made once, at one height), so the
//! shell is closed by construction. Layout: `ring` fits the contours, `shell` holds the
//! boundary, `wall` the hub and the bore, `layers` the profile layers' walls, flanks and steps.

mod layers;
mod ring;
pub mod shell;
mod wall;

pub use ring::{
    ARC_FIT, Across, CORNER_TURN, FIT_GOAL, GrooveRings, LENGTH_RATIO, Ring, SPAN_SAMPLES,
    piece_deviation,
};
pub use shell::{Curve, Shell, ShellEdge, ShellFace, SplineRow, Surface, Use};

use super::print::Stack;
use crate::part::{Part, PartError};
use shell::reversed;
use wall::{Frame, Hole, Wall, WallSpec, hole_faces};

/// The solid's boundary and how far its fitted curves lie from the part's contours.
#[derive(Clone, Debug, PartialEq)]
pub struct Brep {
    /// The closed shell, in the print placement (mm).
    pub shell: Shell,
    /// Largest distance (mm) of a fitted B-spline piece from the contour it stands for
    /// (`Ring::deviation`).
    pub deviation: f64,
    /// The axial stack and placement the shell was built on.
    pub stack: Stack,
}

/// The boundary of `part`'s solid.
pub fn build(part: &Part) -> Result<Brep, PartError> {
    let solid = |reason: String| PartError::Solid { reason };
    let rings = layers::Rings::of(part).map_err(solid)?;
    let stack = Stack::of(part, rings.flank_run())?;
    let frame = Frame(stack.placement);
    let height = stack.layers.last().map_or(0.0, |l| l.top);
    let hub_top = stack.layers[0].top;
    let tolerance = part.params.chord_tolerance;
    let hole = part.set_screw.as_ref().map(Hole::of);
    let screw = |reason: String| match &part.set_screw {
        Some(s) => PartError::SetScrew {
            diameter: s.diameter,
            reason,
        },
        None => PartError::Solid { reason },
    };
    let mut shell = Shell::default();
    let hub_contour = part.hub_contour.untagged();
    let bore_contour = part.bore.contour();
    let hub = Wall::build(
        &mut shell,
        &WallSpec {
            contour: &hub_contour,
            z: (0.0, hub_top),
            outward: true,
            hole,
            tolerance,
        },
        frame,
    )
    .map_err(|r| screw(format!("hub wall: {r}")))?;
    let bore = Wall::build(
        &mut shell,
        &WallSpec {
            contour: &bore_contour,
            z: (0.0, height),
            outward: false,
            hole,
            tolerance,
        },
        frame,
    )
    .map_err(|r| screw(format!("bore: {r}")))?;
    if let Some(h) = &hole {
        hole_faces(&mut shell, h, &bore, &hub, frame).map_err(screw)?;
    }
    let anchor = anchor_wall(&mut shell, part, (hub_top, height), frame)?;
    let mut bottom_loops = vec![reversed(&hub.bottom), bore.bottom.clone()];
    let mut over_hub = Vec::new();
    if let Some((wall, through_hub)) = &anchor {
        if *through_hub {
            bottom_loops.push(wall.bottom.clone());
        } else {
            over_hub.push(wall.bottom.clone());
        }
    }
    shell.add_face(layers::cap(frame, 0.0, false), true, bottom_loops);
    let deviation = rings.deviation(part);
    let top = layers::Builder {
        shell: &mut shell,
        frame,
        part,
        rings: &rings,
        over_hub,
    }
    .stack(&stack.layers, &hub.top)
    .map_err(solid)?;
    let mut top_loops = vec![top, reversed(&bore.top)];
    top_loops.extend(anchor.map(|(wall, _)| reversed(&wall.top)));
    shell.add_face(layers::cap(frame, height, true), true, top_loops);
    Ok(Brep {
        shell,
        deviation,
        stack,
    })
}

/// The wall of a spool's anchor hole (a cylinder, exact): from the bottom cap when it runs
/// through the hub, else from the step over the hub (`z`: the hub's top and the stack's), to the
/// top cap; and whether it runs through the hub.
fn anchor_wall(
    shell: &mut Shell,
    part: &Part,
    (hub_top, height): (f64, f64),
    frame: Frame,
) -> Result<Option<(Wall, bool)>, PartError> {
    let Some(h) = &part.anchor_hole else {
        return Ok(None);
    };
    let contour = crate::geom::Contour::circle(h.center, h.radius());
    let bottom = if h.through_hub { 0.0 } else { hub_top };
    let wall = Wall::build(
        shell,
        &WallSpec {
            contour: &contour,
            z: (bottom, height),
            outward: false,
            hole: None,
            tolerance: part.params.chord_tolerance,
        },
        frame,
    )
    .map_err(|reason| PartError::Solid {
        reason: format!("anchor hole: {reason}"),
    })?;
    Ok(Some((wall, h.through_hub)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::PartParams;
    use std::collections::HashMap;

    /// Every edge bounds two loops, once each way; every loop is closed.
    fn assert_closed(shell: &Shell) {
        let mut uses: HashMap<usize, Vec<bool>> = HashMap::new();
        for face in &shell.faces {
            for ring in &face.loops {
                for k in 0..ring.len() {
                    let ((e, f), (g, h)) = (ring[k], ring[(k + 1) % ring.len()]);
                    let end = if f {
                        shell.edges[e].end
                    } else {
                        shell.edges[e].start
                    };
                    let next = if h {
                        shell.edges[g].start
                    } else {
                        shell.edges[g].end
                    };
                    assert_eq!(end, next, "a loop is open at edge {e}");
                    uses.entry(e).or_default().push(f);
                }
            }
        }
        for (e, u) in &uses {
            assert_eq!(u.len(), 2, "edge {e} bounds {} loops", u.len());
            assert_ne!(u[0], u[1], "edge {e} runs one way in both");
        }
        assert_eq!(uses.len(), shell.edges.len(), "an edge bounds no face");
    }

    #[test]
    fn the_paper_part_is_closed_and_its_curves_within_the_goal() {
        let part = crate::part::tests::paper_part(450, &PartParams::default());
        let brep = build(&part).expect("brep");
        assert_closed(&brep.shell);
        // Within the fit's goal of the contours, with the measure's own sampling margin.
        assert!(brep.deviation <= 2.0 * FIT_GOAL, "{}", brep.deviation);
        let ruled = brep
            .shell
            .faces
            .iter()
            .filter(|f| matches!(f.surface, Surface::Ruled { .. }))
            .count();
        assert!(
            ruled > 0 && brep.shell.faces.len() < 300,
            "{} faces",
            brep.shell.faces.len()
        );
    }
}
