//! The radial set-screw hole through the hub wall, as part of the mesh.
//!
//! The hole is a prism whose cross-section is the M-gon inscribed in the screw's circle (M a
//! multiple of 4, chord tolerance), with its axis along the unit vector d at height z0. In the
//! hole's frame a point is (s, w, z): s along d, w along t = d rotated by +90°. The generator
//! lines of the prism run along d at the M-gon's vertices (w_k, z0 ± dz_k); its faces are planar
//! strips between neighbouring generators, on which z is linear in w.
//!
//! Where the hole crosses the hub wall and the bore, each of the two rings is refined with a
//! vertex at every generator offset w_k, so that within the window |w| ≤ ρ every ring edge lies
//! in one strip. The walls' vertical edges at those vertices are cut between z0 − dz(w) and
//! z0 + dz(w); a face strip is the plane region between the bore's chain and the hub's chain,
//! mapped affinely into space. This needs both rings to cross the window once, as a graph over
//! w (each line along d meets the hub's and the bore's wall once on the hole's side); that is
//! checked, and a hole that breaks it is refused rather than meshed wrongly.

use super::mesh::{Column, Gap, Mesh};
use super::triangulate::strip;
use crate::geom::eps;
use crate::geom::{Point2, Vec2};
use crate::part::{PartError, SetScrew};

/// One generator offset of the hole and the half-height of the hole there.
#[derive(Clone, Copy, Debug)]
struct Level {
    w: f64,
    dz: f64,
}

/// Where a ring crosses the window: ring indices in increasing w, their (s, w), the chain
/// position of every level, and the vertex ids below and above the hole.
#[derive(Clone, Debug, Default)]
struct Crossing {
    ring: Vec<usize>,
    s: Vec<f64>,
    w: Vec<f64>,
    at_level: Vec<usize>,
    low: Vec<u32>,
    up: Vec<u32>,
}

/// The set-screw hole's window in the hub (outer) and bore (inner) walls.
#[derive(Clone, Debug)]
pub(super) struct Window {
    z0: f64,
    levels: Vec<Level>,
    hub: Crossing,
    bore: Crossing,
}

impl Window {
    /// Refines the `hub` and `bore` rings for the hole and checks that it can be meshed.
    pub fn new(
        screw: &SetScrew,
        tolerance: f64,
        hub: &mut Vec<Point2>,
        bore: &mut Vec<Point2>,
    ) -> Result<Self, PartError> {
        let rho = 0.5 * screw.diameter;
        let circle = crate::geom::Arc::new(
            Point2::origin(),
            Point2::new(rho, 0.0),
            Point2::new(rho, 0.0),
            true,
        );
        let m = circle.chord_count(tolerance).max(8).div_ceil(4) * 4;
        // Upper half of the M-gon, k = M/2 … 0: w from −ρ to ρ.
        let levels: Vec<Level> = (0..=m / 2)
            .rev()
            .map(|k| {
                let phi = k as f64 * std::f64::consts::TAU / m as f64;
                let end = k == 0 || k == m / 2;
                Level {
                    w: if end {
                        rho * phi.cos().signum()
                    } else {
                        rho * phi.cos()
                    },
                    dz: if end { 0.0 } else { rho * phi.sin() },
                }
            })
            .collect();
        let (d, t) = (
            Vec2::new(screw.angle.cos(), screw.angle.sin()),
            Vec2::new(-screw.angle.sin(), screw.angle.cos()),
        );
        let fail = |reason: String| PartError::SetScrew {
            diameter: screw.diameter,
            reason,
        };
        let hub_chain = refine(hub, d, t, &levels).map_err(|r| fail(format!("hub wall: {r}")))?;
        let bore_chain = refine(bore, d, t, &levels).map_err(|r| fail(format!("bore: {r}")))?;
        Ok(Window {
            z0: screw.z,
            levels,
            hub: hub_chain,
            bore: bore_chain,
        })
    }

    /// Half-height of the hole at offset `w` (linear between generators).
    fn dz(&self, w: f64) -> f64 {
        let k = self.levels.partition_point(|l| l.w <= w);
        if k == 0 || k >= self.levels.len() {
            return 0.0;
        }
        let (a, b) = (self.levels[k - 1], self.levels[k]);
        a.dz + (b.dz - a.dz) * (w - a.w) / (b.w - a.w)
    }

    /// Adds the vertices where the hole cuts the walls and records them in the columns.
    pub fn cut_walls(
        &mut self,
        mesh: &mut Mesh,
        hub: &[Point2],
        hub_columns: &mut [Column],
        bore: &[Point2],
        bore_columns: &mut [Column],
    ) {
        let mut hub_chain = std::mem::take(&mut self.hub);
        let mut bore_chain = std::mem::take(&mut self.bore);
        self.cut(mesh, hub, hub_columns, &mut hub_chain);
        self.cut(mesh, bore, bore_columns, &mut bore_chain);
        self.hub = hub_chain;
        self.bore = bore_chain;
    }

    fn cut(&self, mesh: &mut Mesh, ring: &[Point2], columns: &mut [Column], chain: &mut Crossing) {
        for (k, &r) in chain.ring.iter().enumerate() {
            let dz = self.dz(chain.w[k]);
            let (low, up) = if dz == 0.0 {
                let v = mesh.vertex(ring[r], self.z0);
                columns[r].gap = Gap::Pinch(v);
                (v, v)
            } else {
                let low = mesh.vertex(ring[r], self.z0 - dz);
                let up = mesh.vertex(ring[r], self.z0 + dz);
                columns[r].gap = Gap::Open { low, up };
                (low, up)
            };
            chain.low.push(low);
            chain.up.push(up);
        }
    }

    /// The hole's faces: for every strip between neighbouring generators, the region between
    /// the bore's chain and the hub's chain, above (upper half) and below (lower half) the axis.
    pub fn faces(&self, mesh: &mut Mesh) -> Result<(), PartError> {
        for q in 0..self.levels.len() - 1 {
            let bore: Vec<usize> = (self.bore.at_level[q]..=self.bore.at_level[q + 1]).collect();
            let hub: Vec<usize> = (self.hub.at_level[q]..=self.hub.at_level[q + 1]).collect();
            let chart = |chain: &Crossing, ks: &[usize]| -> Vec<Point2> {
                ks.iter()
                    .map(|&k| Point2::new(chain.w[k], chain.s[k]))
                    .collect()
            };
            let tris = strip(&chart(&self.bore, &bore), &chart(&self.hub, &hub)).ok_or(
                PartError::Triangulation {
                    what: "set-screw hole",
                },
            )?;
            // Strip indices: 0..bore.len() on the bore's chain, then the hub's.
            let id = |k: usize, upper: bool| {
                let (chain, pos) = if k < bore.len() {
                    (&self.bore, bore[k])
                } else {
                    (&self.hub, hub[k - bore.len()])
                };
                if upper { chain.up[pos] } else { chain.low[pos] }
            };
            for t in tris {
                // Counter-clockwise in (w, s) is an outward (into the hole) normal above the
                // axis: (t + z'ẑ) × d = −ẑ + z'·t.
                mesh.triangle(t.map(|k| id(k, true)), false);
                mesh.triangle(t.map(|k| id(k, false)), true);
            }
        }
        Ok(())
    }
}

/// Inserts a vertex into `ring` at every level offset it crosses on the hole's side (s > 0),
/// and returns the chain of the ring through the window. Errors say why the ring cannot be
/// meshed with the hole.
fn refine(ring: &mut Vec<Point2>, d: Vec2, t: Vec2, levels: &[Level]) -> Result<Crossing, String> {
    let sw = |p: Point2| (p.coords.dot(&d), p.coords.dot(&t));
    let level_near = |w: f64| {
        levels
            .iter()
            .position(|l| (l.w - w).abs() < eps::STL_SAME_POINT)
    };
    let n = ring.len();
    let mut points: Vec<Point2> = Vec::with_capacity(n + 2 * levels.len());
    let mut tags: Vec<Option<usize>> = Vec::with_capacity(n + 2 * levels.len());
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        let ((sp, wp), (_, wq)) = (sw(p), sw(q));
        match level_near(wp).filter(|_| sp > 0.0) {
            Some(k) => {
                points.push(Point2::origin() + d * sp + t * levels[k].w);
                tags.push(Some(k));
            }
            None => {
                points.push(p);
                tags.push(None);
            }
        }
        // Levels strictly between the two ends (and not snapped to either), in edge order.
        let mut crossings: Vec<(f64, usize)> = levels
            .iter()
            .enumerate()
            .filter(|(_, l)| {
                (l.w - wp) * (l.w - wq) < 0.0
                    && (l.w - wp).abs() >= eps::STL_SAME_POINT
                    && (l.w - wq).abs() >= eps::STL_SAME_POINT
            })
            .map(|(k, l)| ((l.w - wp) / (wq - wp), k))
            .collect();
        crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (lambda, k) in crossings {
            let x = p + (q - p) * lambda;
            if sw(x).0 > 0.0 {
                points.push(Point2::origin() + d * sw(x).0 + t * levels[k].w);
                tags.push(Some(k));
            }
        }
    }
    let last = levels.len() - 1;
    let unique = |k: usize| {
        let found: Vec<usize> = (0..points.len()).filter(|&i| tags[i] == Some(k)).collect();
        match found.as_slice() {
            [one] => Ok(*one),
            [] => Err("it does not reach the hole's side".to_string()),
            _ => Err("its wall crosses the hole's edge more than once".to_string()),
        }
    };
    let (start, end) = (unique(0)?, unique(last)?);
    let len = points.len();
    let mut chain = Crossing::default();
    let mut i = start;
    loop {
        let (s, w) = sw(points[i]);
        let w = tags[i].map_or(w, |k| levels[k].w);
        if let Some(prev) = chain.w.last() {
            if w <= *prev || w.is_nan() {
                return Err("its wall turns back within the hole's width".to_string());
            }
        }
        if let Some(k) = tags[i] {
            if k != chain.at_level.len() {
                return Err("its wall crosses a generator of the hole twice".to_string());
            }
            chain.at_level.push(chain.ring.len());
        }
        chain.ring.push(i);
        chain.s.push(s);
        chain.w.push(w);
        if i == end {
            break;
        }
        i = (i + 1) % len;
    }
    // The rest of the ring must stay out of the window on the hole's side.
    let limit = levels[last].w * (1.0 - eps::RELATIVE_TIE);
    let mut i = end;
    while i != start {
        let j = (i + 1) % len;
        if enters_window(sw(points[i]), sw(points[j]), limit) {
            return Err("another part of its wall lies in the hole's way".to_string());
        }
        i = j;
    }
    *ring = points;
    Ok(chain)
}

/// Whether the segment between two (s, w) points has a point with |w| < limit and s > 0.
fn enters_window((s0, w0): (f64, f64), (s1, w1): (f64, f64), limit: f64) -> bool {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let dw = w1 - w0;
    if dw.abs() < eps::DIVISOR {
        if w0.abs() >= limit {
            return false;
        }
    } else {
        let (ta, tb) = ((-limit - w0) / dw, (limit - w0) / dw);
        lo = lo.max(ta.min(tb));
        hi = hi.min(ta.max(tb));
        if lo >= hi {
            return false;
        }
    }
    let s_at = |t: f64| s0 + (s1 - s0) * t;
    s_at(lo) > 0.0 || s_at(hi) > 0.0
}
