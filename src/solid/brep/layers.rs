//! The profile layers of the B-rep: each layer's wall, the flank or the step between
//! neighbouring layers, from the hub's top up to the top cap.
//!
//! Takes the part, its `Stack` layers and the hub's top edges; gives the faces above the hub
//! in the `Shell` and the top layer's top edges (for the top cap). A `RingLevel` is a ring at one
//! height: a vertex where each piece starts, a row and an edge per piece.

use super::ring::{Across, GrooveRings, Ring};
use super::shell::{Curve, Shell, SplineRow, Surface, Use, reversed};
use super::wall::Frame;
use crate::geom::bspline::BSpline;
use crate::geom::{Contour, Point2, Trace};
use crate::part::{Layer, LayerKind, Part};

/// The rings of the part's profile layers.
pub struct Rings {
    /// The first groove (flange and bottom).
    groove: GrooveRings,
    /// A pair's partner groove.
    partner: Option<GrooveRings>,
    /// A pair's separator.
    separator: Option<Ring>,
}

impl Rings {
    /// The rings of `part`.
    pub fn of(part: &Part) -> Result<Rings, String> {
        let p = &part.params;
        let dims = (p.cable_radius(), p.flange_height, p.chord_tolerance);
        let groove = GrooveRings::of(&part.pitch, (&part.core, &part.flange), dims)?;
        let (partner, separator) = match &part.partner {
            Some(q) => (
                Some(GrooveRings::of(&q.pitch, (&q.core, &q.flange), dims)?),
                Some(Ring::of(&q.separator, p.chord_tolerance)),
            ),
            None => (None, None),
        };
        Ok(Rings {
            groove,
            partner,
            separator,
        })
    }

    fn groove(&self, kind: LayerKind) -> &GrooveRings {
        match kind {
            LayerKind::PartnerCore | LayerKind::PartnerFlange => self
                .partner
                .as_ref()
                .expect("invariant: only a pair part has the partner's layers"),
            _ => &self.groove,
        }
    }

    /// The ring of a layer.
    fn ring(&self, kind: LayerKind) -> &Ring {
        match kind {
            LayerKind::Separator => self
                .separator
                .as_ref()
                .expect("invariant: only a pair part has a separator"),
            LayerKind::Core | LayerKind::PartnerCore => &self.groove(kind).core,
            _ => &self.groove(kind).flange,
        }
    }

    /// Longest horizontal run (mm) of a groove flank: the largest distance between the flange and
    /// the groove bottom along a ruling (the flange piece and the piece or corner it faces, at
    /// one parameter), sampled `RUN_SAMPLES` times per knot span. A facet of the flank's mesh
    /// runs no further than its rulings, so this over the flank's height is its slope.
    pub fn flank_run(&self) -> f64 {
        std::iter::once(&self.groove)
            .chain(self.partner.as_ref())
            .map(GrooveRings::run)
            .fold(0.0, f64::max)
    }

    /// Largest distance of a ring from the part's contour it stands for.
    pub fn deviation(&self, part: &Part) -> f64 {
        let mut kinds = vec![LayerKind::Flange, LayerKind::Core];
        if part.partner.is_some() {
            kinds.extend([
                LayerKind::Separator,
                LayerKind::PartnerCore,
                LayerKind::PartnerFlange,
            ]);
        }
        kinds
            .into_iter()
            .map(|k| self.ring(k).deviation(part.contour(k)))
            .fold(0.0, f64::max)
    }
}

/// A ring at one height.
struct RingLevel {
    /// Vertex where piece i starts.
    vertices: Vec<u32>,
    /// Row of piece i.
    rows: Vec<usize>,
    /// Edge along piece i, forward.
    edges: Vec<Use>,
    /// Area of the contour (mm²), to tell the larger of two at a step.
    area: f64,
    /// Height (body frame).
    z: f64,
}

/// The plane of a cap or step at height `z`, its normal +z when `up` (body frame).
pub fn cap(frame: Frame, z: f64, up: bool) -> Surface {
    Surface::Plane {
        origin: frame.point(Point2::origin(), z),
        normal: frame.dir(0.0, 0.0, if up { 1.0 } else { -1.0 }),
        reference: frame.dir(1.0, 0.0, 0.0),
    }
}

/// What builds the layers' faces.
pub struct Builder<'a> {
    pub shell: &'a mut Shell,
    pub frame: Frame,
    pub part: &'a Part,
    pub rings: &'a Rings,
    /// Loops of holes through the step over the hub (a spool's anchor hole), forward as a
    /// hole's wall gives them.
    pub over_hub: Vec<Vec<Use>>,
}

impl Builder<'_> {
    /// The ring of `kind` at height `z`.
    fn level(&mut self, ring: &Ring, contour: &Contour<Trace>, z: f64) -> RingLevel {
        let vertices: Vec<u32> = ring
            .pieces
            .iter()
            .map(|p| self.shell.vertex(self.frame.point(p.points[0], z)))
            .collect();
        let n = vertices.len();
        let mut rows = Vec::with_capacity(n);
        let mut edges = Vec::with_capacity(n);
        for (i, piece) in ring.pieces.iter().enumerate() {
            let row = self.shell.row(SplineRow {
                knots: piece.distinct_knots(),
                points: piece
                    .points
                    .iter()
                    .map(|&p| self.frame.point(p, z))
                    .collect(),
            });
            rows.push(row);
            edges.push(
                self.shell
                    .edge(vertices[i], vertices[(i + 1) % n], Curve::Spline(row)),
            );
        }
        RingLevel {
            vertices,
            rows,
            edges,
            area: contour.area(),
            z,
        }
    }

    /// The faces from the hub's top (edges `hub_top`, forward) to the top of the last layer;
    /// gives that layer's top edges, forward.
    pub fn stack(&mut self, layers: &[Layer], hub_top: &[Use]) -> Result<Vec<Use>, String> {
        let rings = self.rings;
        let part = self.part;
        let mut below: Option<(LayerKind, RingLevel)> = None;
        for layer in &layers[1..] {
            let ring = rings.ring(layer.kind);
            let contour = part.contour(layer.kind);
            let bottom = self.level(ring, contour, layer.bottom);
            let top = self.level(ring, contour, layer.top);
            self.wall(&bottom, &top);
            match &below {
                None => {
                    // The flange over the hub: a step facing down round the hub's top.
                    let mut loops = vec![reversed(&bottom.edges), hub_top.to_vec()];
                    loops.extend(self.over_hub.iter().cloned());
                    self.shell
                        .add_face(cap(self.frame, layer.bottom, false), true, loops);
                }
                Some((_, lower)) if lower.z == bottom.z => self.step(lower, &bottom),
                Some((kind, lower)) => self.flank((*kind, lower), (layer.kind, &bottom))?,
            }
            below = Some((layer.kind, top));
        }
        let (_, last) = below.ok_or("a stack without layers above the hub")?;
        Ok(last.edges)
    }

    /// The wall of a layer between its two levels.
    fn wall(&mut self, bottom: &RingLevel, top: &RingLevel) {
        let n = bottom.vertices.len();
        let up: Vec<Use> = (0..n)
            .map(|i| self.shell.line(bottom.vertices[i], top.vertices[i]))
            .collect();
        for i in 0..n {
            let j = (i + 1) % n;
            let ring = vec![bottom.edges[i], up[j], flip(top.edges[i]), flip(up[i])];
            self.shell.add_face(
                Surface::Ruled {
                    rows: [bottom.rows[i], top.rows[i]],
                },
                true,
                vec![ring],
            );
        }
    }

    /// The plane between two levels at one height, `lower` the top of the layer below.
    fn step(&mut self, lower: &RingLevel, upper: &RingLevel) {
        let up = lower.area > upper.area;
        let loops = if up {
            vec![lower.edges.clone(), reversed(&upper.edges)]
        } else {
            vec![reversed(&upper.edges), lower.edges.clone()]
        };
        self.shell
            .add_face(cap(self.frame, lower.z, up), true, loops);
    }

    /// The flank between layer `a`'s top level and layer `b`'s bottom level (one of them a
    /// groove bottom); where the other is the separator, the flank ends on the groove's own
    /// flange at the separator's face and a step joins that to the separator.
    fn flank(
        &mut self,
        (a, top_a): (LayerKind, &RingLevel),
        (b, bottom_b): (LayerKind, &RingLevel),
    ) -> Result<(), String> {
        let rings = self.rings;
        let part = self.part;
        let core_below = a.is_core();
        let core = if core_below { a } else { b };
        let groove = rings.groove(core);
        let flange_kind = match core {
            LayerKind::Core => LayerKind::Flange,
            _ => LayerKind::PartnerFlange,
        };
        let other = if core_below { b } else { a };
        let foot = (other == LayerKind::Separator).then(|| {
            let z = if core_below { bottom_b.z } else { top_a.z };
            self.level(&groove.flange, part.contour(flange_kind), z)
        });
        let (core_level, flange_level) = match (&foot, core_below) {
            (Some(f), true) => (top_a, f),
            (Some(f), false) => (bottom_b, f),
            (None, true) => (top_a, bottom_b),
            (None, false) => (bottom_b, top_a),
        };
        self.ruled_flank(groove, core_level, flange_level, core_below);
        if let Some(f) = &foot {
            if core_below {
                self.step(f, bottom_b);
            } else {
                self.step(top_a, f);
            }
        }
        Ok(())
    }

    /// The flank faces between `core` and `flange` (levels of `groove`'s rings); the groove
    /// bottom is the lower one when `core_below`.
    fn ruled_flank(
        &mut self,
        groove: &GrooveRings,
        core: &RingLevel,
        flange: &RingLevel,
        core_below: bool,
    ) {
        let n = flange.vertices.len();
        let m = core.vertices.len();
        // The groove-bottom vertex a flange vertex is ruled to: where its piece's partner
        // starts, or (the piece's end) where it ends.
        let target = |j: usize, end: bool| match groove.across[j] {
            Across::Piece(i) => core.vertices[if end { (i + 1) % m } else { i }],
            Across::Apex(i) => core.vertices[i],
        };
        for j in 0..n {
            let k = (j + 1) % n;
            // Rulings, each from the lower level to the upper.
            let (start, end) = if core_below {
                (
                    self.shell.line(target(j, false), flange.vertices[j]),
                    self.shell.line(target(j, true), flange.vertices[k]),
                )
            } else {
                (
                    self.shell.line(flange.vertices[j], target(j, false)),
                    self.shell.line(flange.vertices[k], target(j, true)),
                )
            };
            let (core_edge, core_row) = match groove.across[j] {
                Across::Piece(i) => (Some(core.edges[i]), core.rows[i]),
                Across::Apex(i) => (None, self.apex_row(flange.rows[j], core.vertices[i])),
            };
            let (lower_edge, upper_edge, rows) = if core_below {
                (core_edge, Some(flange.edges[j]), [core_row, flange.rows[j]])
            } else {
                (Some(flange.edges[j]), core_edge, [flange.rows[j], core_row])
            };
            let mut ring = Vec::with_capacity(4);
            ring.extend(lower_edge);
            ring.push(end);
            ring.extend(upper_edge.map(flip));
            ring.push(flip(start));
            self.shell
                .add_face(Surface::Ruled { rows }, true, vec![ring]);
        }
    }

    /// A row with the knots of `like` whose every point is vertex `apex`.
    fn apex_row(&mut self, like: usize, apex: u32) -> usize {
        let knots = self.shell.rows[like].knots.clone();
        let count = self.shell.rows[like].points.len();
        let p = self.shell.vertices[apex as usize];
        self.shell.row(SplineRow {
            knots,
            points: vec![p; count],
        })
    }
}

fn flip((e, f): Use) -> Use {
    (e, !f)
}

/// Samples per knot span where a flank's run is measured.
const RUN_SAMPLES: usize = 32;

/// The parameters of `piece` at which its run is measured: `RUN_SAMPLES` per knot span.
fn run_parameters(piece: &BSpline) -> Vec<f64> {
    let knots = piece.distinct_knots();
    let mut out = vec![knots[0].0];
    for w in knots.windows(2) {
        let (a, b) = (w[0].0, w[1].0);
        out.extend((1..=RUN_SAMPLES).map(|k| a + (b - a) * k as f64 / RUN_SAMPLES as f64));
    }
    out
}

impl GrooveRings {
    /// The longest ruling of this groove's flank, in the plane (mm).
    fn run(&self) -> f64 {
        self.flange
            .pieces
            .iter()
            .zip(&self.across)
            .map(|(f, across)| {
                run_parameters(f)
                    .into_iter()
                    .map(|u| {
                        let to = match *across {
                            Across::Piece(i) => self.core.pieces[i].point_at(u),
                            Across::Apex(i) => {
                                let c = &self.core.pieces[i];
                                c.point_at(c.start())
                            }
                        };
                        (f.point_at(u) - to).norm()
                    })
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    }
}
