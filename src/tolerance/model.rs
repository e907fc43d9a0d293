//! The exact cable-length model of one built design (`tolerance::Model`): the exported polygon,
//! the pins with their guides and the joint pulley, each movable by a `Deviation`.
//!
//! Takes an `Analysis` (the outline as exported and the design); gives lengths through the
//! rotation check's one lay (`cable::lay`): the deviated outline (its exact parallel outline:
//! grown, the lay's own `Grown` hull of vertex discs; shrunk, the intersection of the edges'
//! half-planes moved in), the moved pin centres and the guides' wrap radii grown by half the
//! cable's change.

use super::{Deviation, Model};
use crate::cable::lay::{self, FixedPin, Grown, Laid};
use crate::geom::Point2;
use crate::geom::hull::Hull;
use crate::model::Design;
use crate::model::Pin;
use rayon::prelude::*;

/// Angles per parallel task when a call has more (a bench log's rows); calls with fewer (the
/// Monte Carlo's, the sweep's) run on the calling thread, as they always did.
const PARALLEL_CHUNK: usize = 1 << 16;

/// One design as built.
pub struct RigModel {
    vertices: Vec<Point2>,
    hull: Hull,
    design: Design,
    angles: Vec<f64>,
}

impl RigModel {
    /// The model of `vertices` (the exported polygon, counter-clockwise) with `design`'s pins
    /// and joint, evaluated at `angles_per_step` angles per solver step over the pulley's turn
    /// of `steps` steps.
    pub fn new(vertices: &[Point2], design: &Design, steps: usize, angles_per_step: usize) -> Self {
        let count = steps.max(1) * angles_per_step.max(1);
        let angles = (0..=count)
            .map(|i| design.turn() * i as f64 / count as f64)
            .collect();
        RigModel {
            vertices: vertices.to_vec(),
            hull: Hull::new(vertices),
            design: *design,
            angles,
        }
    }

    fn pin(&self, which: Pin, moved: crate::geom::Vec2, cable: f64) -> FixedPin {
        let mut pin = FixedPin::of(&self.design, which);
        pin.centre += moved;
        if let Some(g) = pin.guide.as_mut() {
            g.wrap_radius += cable / 2.0;
        }
        pin
    }
}

impl Model for RigModel {
    fn angles(&self) -> &[f64] {
        &self.angles
    }

    fn pulley_radius(&self) -> f64 {
        self.design.r1
    }

    fn belt_ratio(&self) -> f64 {
        self.design.ratio
    }

    fn lengths(&self, d: &Deviation, pulley_angles: &[f64]) -> Option<Vec<f64>> {
        let grow = d.outline + d.cable_diameter / 2.0;
        let shrunk;
        let (hull, grown) = if grow >= 0.0 {
            (&self.hull, Grown(grow))
        } else {
            let inner = crate::geom::erode_convex(&self.vertices, -grow)?;
            shrunk = Hull::new(&inner);
            (&shrunk, Grown::default())
        };
        let f = self.pin(Pin::F, d.pin_f, d.cable_diameter);
        let e = self.pin(Pin::E, d.pin_e, d.cable_diameter);
        let chunk = |angles: &[f64]| -> Vec<Option<f64>> {
            lay::lay_all_grown(hull, grown, &f, &e, angles.iter().copied())
                .into_iter()
                .map(|(_, lay)| match lay {
                    Laid::Wrapped(w) => Some(w.length),
                    _ => None,
                })
                .collect()
        };
        // A long log's angles in fixed chunks on the thread pool: the same chunks (and so the
        // same bits) for any thread count.
        let lengths: Vec<Option<f64>> = if pulley_angles.len() > PARALLEL_CHUNK {
            (pulley_angles.par_chunks(PARALLEL_CHUNK))
                .flat_map_iter(chunk)
                .collect()
        } else {
            chunk(pulley_angles)
        };
        lengths.into_iter().collect()
    }
}
