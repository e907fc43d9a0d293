//! The exact walls of the hub and the bore, and the set-screw hole between them.
//!
//! Takes a closed counter-clockwise `Contour` of lines and true arcs (the GT2 hub's, the bore's),
//! the z range it is extruded over and, when there is one, the set-screw `Hole`; gives the
//! wall's faces in a `Shell`: a PLANE per line, a CYLINDRICAL_SURFACE per arc, bounded by
//! straight vertical edges and by the contour's own lines and CIRCLE arcs at both ends.
//!
//! The hole is the cylinder of radius ρ about the radial axis along d at height z0; in its frame
//! a point is (s, w, z) with s along d and w along t = d turned by +90°. The contour is split
//! where it crosses w = ±ρ on the hole's side (s > 0): a piece between the two crossings lies in
//! the hole's way and its wall is two faces, below and above the hole, cut along the exact
//! intersection z = z0 ∓ √(ρ² − w²). That curve is a CIRCLE where the piece is a line normal to
//! d (the D-flat the screw bears on); elsewhere it is the polyline through points of the curve
//! itself, spaced so that its chords stay within `CURVE_TOLERANCE` of the hole's circle. The
//! pieces of a wall in the window must follow one another with w increasing, a part where they
//! do not is refused.

use super::shell::{Curve, Shell, Surface, Use, reversed};
use crate::geom::eps;
use crate::geom::{Contour, Point2, Segment, Vec2};
use crate::part::SetScrew;
use crate::solid::mesh::Point3;
use crate::solid::print::Placement;
use nalgebra::Vector3;

/// Largest distance (mm) of a window polyline's chord from the hole's circle, as a fraction of
/// the part's chord tolerance.
const CURVE_TOLERANCE_SHARE: f64 = 0.1;

/// Samples per segment when looking for the crossings of w = ±ρ.
const CROSSING_SAMPLES: usize = 256;

/// The set-screw hole in its own frame.
#[derive(Clone, Copy, Debug)]
pub struct Hole {
    /// Unit direction of the axis (out of the bore).
    pub d: Vec2,
    /// d turned by +90°.
    pub t: Vec2,
    /// Height of the axis (mm, body frame).
    pub z0: f64,
    /// Radius (mm).
    pub rho: f64,
}

impl Hole {
    /// The hole of `screw`.
    pub fn of(screw: &SetScrew) -> Hole {
        let d = Vec2::new(screw.angle.cos(), screw.angle.sin());
        Hole {
            d,
            t: Vec2::new(-d.y, d.x),
            z0: screw.z,
            rho: 0.5 * screw.diameter,
        }
    }

    fn s(&self, p: Point2) -> f64 {
        p.coords.dot(&self.d)
    }

    fn w(&self, p: Point2) -> f64 {
        p.coords.dot(&self.t)
    }

    /// Half the hole's height at offset `w` (0 outside |w| < ρ).
    fn dz(&self, w: f64) -> f64 {
        (self.rho * self.rho - w * w).max(0.0).sqrt()
    }
}

/// Body frame to the file's placement.
#[derive(Clone, Copy, Debug)]
pub struct Frame(pub Placement);

impl Frame {
    /// A body-frame point (x, y in the plane, z).
    pub fn point(&self, p: Point2, z: f64) -> Point3 {
        self.0.apply(Point3::new(p.x, p.y, z))
    }

    /// A body-frame direction.
    pub fn dir(&self, x: f64, y: f64, z: f64) -> Vector3<f64> {
        self.0.apply_direction(Vector3::new(x, y, z))
    }
}

/// One piece of a split contour and whether it lies in the hole's way.
#[derive(Clone, Copy, Debug)]
struct WallPiece {
    segment: Segment,
    in_window: bool,
}

/// The edges a wall shares with its neighbours, each forward along the contour.
#[derive(Clone, Debug, Default)]
pub struct Wall {
    /// The contour at the lower end, one edge per piece.
    pub bottom: Vec<Use>,
    /// The contour at the upper end, one edge per piece.
    pub top: Vec<Use>,
    /// The hole's lower edge on the wall, w increasing (empty without a hole).
    pub lower: Vec<Use>,
    /// The hole's upper edge on the wall, w increasing.
    pub upper: Vec<Use>,
    /// The vertices where the window starts (w = −ρ) and ends (w = +ρ), at z0.
    pub pinches: Option<(u32, u32)>,
}

/// What a wall is made from.
pub struct WallSpec<'a> {
    /// The contour, counter-clockwise.
    pub contour: &'a Contour,
    /// Lower and upper height (body frame).
    pub z: (f64, f64),
    /// True when the material is inside the contour (the hub); false for a hole (the bore).
    pub outward: bool,
    /// The set-screw hole through the wall, if any.
    pub hole: Option<Hole>,
    /// The part's chord tolerance (mm).
    pub tolerance: f64,
}

/// The point at fraction `u` of a segment.
fn at(segment: &Segment, u: f64) -> Point2 {
    match segment {
        Segment::Line { start, end } => {
            if u >= 1.0 {
                *end
            } else {
                start + (end - start) * u
            }
        }
        Segment::Arc(a) => a.point_at(u),
    }
}

/// The part of a segment between fractions `u0` and `u1`, its ends `p0`, `p1`.
fn part_of(segment: &Segment, (u0, p0): (f64, Point2), (u1, p1): (f64, Point2)) -> Segment {
    match segment {
        Segment::Line { .. } => Segment::Line { start: p0, end: p1 },
        Segment::Arc(a) => {
            let mut arc = *a;
            arc.start = p0;
            arc.end = p1;
            arc.start_angle = a.start_angle + u0 * a.sweep;
            arc.sweep = (u1 - u0) * a.sweep;
            Segment::Arc(arc)
        }
    }
}

/// The fraction in (lo, hi) where `f` changes sign (by bisection; f(lo) and f(hi) differ in sign).
fn root(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let below = f(lo) < 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) < 0.0) == below {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The contour split where it crosses w = ±ρ on the hole's side.
fn pieces(contour: &Contour, hole: Option<Hole>) -> Vec<WallPiece> {
    let mut out = Vec::new();
    for segment in contour.segments() {
        let Some(h) = hole else {
            out.push(WallPiece {
                segment,
                in_window: false,
            });
            continue;
        };
        let mut cuts: Vec<f64> = Vec::new();
        for level in [-h.rho, h.rho] {
            let f = |u: f64| h.w(at(&segment, u)) - level;
            for k in 0..CROSSING_SAMPLES {
                let (a, b) = (
                    k as f64 / CROSSING_SAMPLES as f64,
                    (k + 1) as f64 / CROSSING_SAMPLES as f64,
                );
                if (f(a) < 0.0) != (f(b) < 0.0) {
                    let u = root(f, a, b);
                    if h.s(at(&segment, u)) > 0.0 && u > eps::PARAM_TIE && u < 1.0 - eps::PARAM_TIE
                    {
                        cuts.push(u);
                    }
                }
            }
        }
        cuts.sort_by(f64::total_cmp);
        let mut from = (0.0, segment.start());
        for u in cuts.into_iter().chain([1.0]) {
            let to = (
                u,
                if u >= 1.0 {
                    segment.end()
                } else {
                    at(&segment, u)
                },
            );
            let piece = part_of(&segment, from, to);
            let mid = at(&piece, 0.5);
            out.push(WallPiece {
                segment: piece,
                in_window: h.s(mid) > 0.0 && h.w(mid).abs() < h.rho,
            });
            from = to;
        }
    }
    out
}

/// The vertices of a wall at one junction of its pieces, bottom to top: the bottom and top and,
/// where the hole cuts the junction, where it does (one vertex where the hole touches it).
#[derive(Clone, Copy, Debug)]
enum Junction {
    Whole {
        bottom: u32,
        top: u32,
    },
    Pinch {
        bottom: u32,
        at: u32,
        top: u32,
    },
    Open {
        bottom: u32,
        low: u32,
        up: u32,
        top: u32,
    },
}

impl Junction {
    /// The vertical edges of the junction below the hole and above it (the whole edge twice
    /// when the hole does not reach it; then only `below` is used).
    fn verticals(self, shell: &mut Shell) -> (Use, Use) {
        match self {
            Junction::Whole { bottom, top } => {
                let e = shell.line(bottom, top);
                (e, e)
            }
            Junction::Pinch { bottom, at, top } => (shell.line(bottom, at), shell.line(at, top)),
            Junction::Open {
                bottom,
                low,
                up,
                top,
            } => (shell.line(bottom, low), shell.line(up, top)),
        }
    }

    fn low(self) -> u32 {
        match self {
            Junction::Whole { bottom, .. } => bottom,
            Junction::Pinch { at, .. } => at,
            Junction::Open { low, .. } => low,
        }
    }

    fn up(self) -> u32 {
        match self {
            Junction::Whole { top, .. } => top,
            Junction::Pinch { at, .. } => at,
            Junction::Open { up, .. } => up,
        }
    }
}

/// The curve of a contour piece at height `z`, from its start to its end.
fn contour_curve(segment: &Segment, z: f64, frame: Frame) -> Curve {
    match segment {
        Segment::Line { .. } => Curve::Line,
        Segment::Arc(a) => Curve::Circle {
            centre: frame.point(a.center, z),
            axis: frame.dir(0.0, 0.0, a.sweep.signum()),
            radius: a.radius,
        },
    }
}

/// The surface of the wall along a piece, and whether its normal points out of the solid.
fn wall_surface(segment: &Segment, z: f64, outward: bool, frame: Frame) -> (Surface, bool) {
    match segment {
        Segment::Line { start, end } => {
            let along = (end - start).normalize();
            let right = Vec2::new(along.y, -along.x);
            let n = if outward { right } else { -right };
            (
                Surface::Plane {
                    origin: frame.point(*start, z),
                    normal: frame.dir(n.x, n.y, 0.0),
                    reference: frame.dir(along.x, along.y, 0.0),
                },
                true,
            )
        }
        Segment::Arc(a) => (
            Surface::Cylinder {
                origin: frame.point(a.center, z),
                axis: frame.dir(0.0, 0.0, 1.0),
                reference: frame.dir(1.0, 0.0, 0.0),
                radius: a.radius,
            },
            a.ccw() == outward,
        ),
    }
}

/// The hole's edge on a piece in the window, below (`sign` −1) or above (+1) the axis, from
/// vertex `from` to vertex `to` (w increasing).
fn window_curve(
    shell: &Shell,
    piece: &Segment,
    h: &Hole,
    sign: f64,
    (from, to): (u32, u32),
    frame: Frame,
    tolerance: f64,
) -> Curve {
    if let Segment::Line { start, end } = piece {
        let along = (end - start).normalize();
        if along.dot(&h.t) > 1.0 - eps::SAME_DIRECTION {
            let u = -h.w(*start) / (h.w(*end) - h.w(*start));
            let c = start + (end - start) * u;
            // Below the axis the arc turns from −t through −z to +t: counter-clockwise about d.
            return Curve::Circle {
                centre: frame.point(c, h.z0),
                axis: frame.dir(-sign * h.d.x, -sign * h.d.y, 0.0),
                radius: h.rho,
            };
        }
    }
    let psi = |w: f64| (-w / h.rho).clamp(-1.0, 1.0).acos();
    let (w0, w1) = (h.w(piece.start()), h.w(piece.end()));
    let (a, b) = (psi(w0), psi(w1));
    let share = CURVE_TOLERANCE_SHARE * tolerance;
    // Points close enough along the hole's circle (by its angle ψ) and along the wall's arc.
    let step = 2.0 * (1.0 - share / h.rho).acos();
    let n = ((b - a).abs() / step).ceil().max(2.0) as usize;
    let mut samples: Vec<(f64, f64)> = (1..n)
        .map(|k| {
            let w = -h.rho * (a + (b - a) * k as f64 / n as f64).cos();
            (w, root(|u| h.w(at(piece, u)) - w, 0.0, 1.0))
        })
        .collect();
    if let Segment::Arc(arc) = piece {
        let m = arc.chord_count(share);
        samples.extend((1..m).map(|k| {
            let u = k as f64 / m as f64;
            (h.w(at(piece, u)), u)
        }));
    }
    samples.sort_by(|x, y| x.1.total_cmp(&y.1));
    samples.dedup_by(|x, y| (x.1 - y.1).abs() < eps::PARAM_TIE);
    let mut points = vec![shell.vertices[from as usize]];
    for (w, u) in samples {
        points.push(frame.point(at(piece, u), h.z0 + sign * h.dz(w)));
    }
    points.push(shell.vertices[to as usize]);
    Curve::Polyline(points)
}

impl Wall {
    /// The wall of `spec` added to `shell`.
    pub fn build(shell: &mut Shell, spec: &WallSpec, frame: Frame) -> Result<Wall, String> {
        let pieces = pieces(spec.contour, spec.hole);
        let n = pieces.len();
        let (z_lo, z_hi) = spec.z;
        let junctions: Vec<Junction> = (0..n)
            .map(|j| {
                let p = pieces[j].segment.start();
                let (before, after) = (pieces[(j + n - 1) % n].in_window, pieces[j].in_window);
                let bottom = shell.vertex(frame.point(p, z_lo));
                let top = shell.vertex(frame.point(p, z_hi));
                match (spec.hole, before, after) {
                    (Some(h), true, true) => {
                        let dz = h.dz(h.w(p));
                        let low = shell.vertex(frame.point(p, h.z0 - dz));
                        let up = shell.vertex(frame.point(p, h.z0 + dz));
                        Junction::Open {
                            bottom,
                            low,
                            up,
                            top,
                        }
                    }
                    (Some(h), true, false) | (Some(h), false, true) => {
                        let at = shell.vertex(frame.point(p, h.z0));
                        Junction::Pinch { bottom, at, top }
                    }
                    _ => Junction::Whole { bottom, top },
                }
            })
            .collect();
        let mut wall = Wall::default();
        let mut window: Vec<(usize, Use, Use)> = Vec::new();
        for (j, piece) in pieces.iter().enumerate() {
            let (a, b) = (junctions[j], junctions[(j + 1) % n]);
            let s = &piece.segment;
            let bottom = edge_between(
                shell,
                junction_ends(a, b, false),
                contour_curve(s, z_lo, frame),
            );
            let top = edge_between(
                shell,
                junction_ends(a, b, true),
                contour_curve(s, z_hi, frame),
            );
            wall.bottom.push(bottom);
            wall.top.push(top);
            let (surface, sense) = wall_surface(s, z_lo, spec.outward, frame);
            let (a_below, a_above) = a.verticals(shell);
            let (b_below, b_above) = b.verticals(shell);
            let mut loops: Vec<Vec<Use>> = Vec::new();
            if let (true, Some(h)) = (piece.in_window, spec.hole) {
                let curve = |shell: &Shell, sign, ends| {
                    window_curve(shell, s, &h, sign, ends, frame, spec.tolerance)
                };
                let lower_curve = curve(shell, -1.0, (a.low(), b.low()));
                let lower = shell.edge(a.low(), b.low(), lower_curve);
                let upper_curve = curve(shell, 1.0, (a.up(), b.up()));
                let upper = shell.edge(a.up(), b.up(), upper_curve);
                loops.push(vec![bottom, b_below, flip(lower), flip(a_below)]);
                loops.push(vec![upper, b_above, flip(top), flip(a_above)]);
                window.push((j, lower, upper));
            } else {
                let mut ring = vec![bottom];
                ring.extend(side(b, b_below, b_above, false));
                ring.push(flip(top));
                ring.extend(side(a, a_below, a_above, true));
                loops.push(ring);
            }
            for ring in loops {
                let ring = if spec.outward { ring } else { reversed(&ring) };
                shell.add_face(surface.clone(), sense, vec![ring]);
            }
        }
        if let Some(hole) = spec.hole {
            wall.window(hole, &pieces, &junctions, window)?;
        }
        Ok(wall)
    }

    /// Orders the window's edges from w = −ρ to +ρ and records its pinch vertices.
    fn window(
        &mut self,
        hole: Hole,
        pieces: &[WallPiece],
        junctions: &[Junction],
        window: Vec<(usize, Use, Use)>,
    ) -> Result<(), String> {
        let n = pieces.len();
        let starts: Vec<usize> = (0..n)
            .filter(|&j| pieces[j].in_window && !pieces[(j + n - 1) % n].in_window)
            .collect();
        let [first] = starts[..] else {
            return Err(format!(
                "the set-screw hole crosses a wall {} times (once expected)",
                starts.len()
            ));
        };
        let count = window.len();
        let rank = |j: usize| (j + n - first) % n;
        let mut ordered = window;
        ordered.sort_by_key(|&(j, _, _)| rank(j));
        if ordered
            .iter()
            .enumerate()
            .any(|(k, &(j, _, _))| rank(j) != k)
        {
            return Err("the set-screw hole's window on a wall is not one run".into());
        }
        // Each line along d meets the wall once in the window: w rises piece by piece.
        let rising = ordered.iter().all(|&(j, _, _)| {
            let s = &pieces[j].segment;
            (0..=CROSSING_SAMPLES).all(|k| {
                let (a, b) = (
                    k as f64 / CROSSING_SAMPLES as f64,
                    (k + 1) as f64 / CROSSING_SAMPLES as f64,
                );
                k == CROSSING_SAMPLES || hole.w(at(s, b)) > hole.w(at(s, a))
            })
        });
        if !rising {
            return Err("the wall turns back within the set-screw hole's width".into());
        }
        self.lower = ordered.iter().map(|x| x.1).collect();
        self.upper = ordered.iter().map(|x| x.2).collect();
        self.pinches = Some((junctions[first].low(), junctions[(first + count) % n].low()));
        Ok(())
    }
}

/// The vertices a piece's contour edge runs between, at the bottom or the top.
fn junction_ends(a: Junction, b: Junction, top: bool) -> (u32, u32) {
    let end = |j: Junction| match (j, top) {
        (Junction::Whole { bottom, top: t }, up)
        | (Junction::Pinch { bottom, top: t, .. }, up)
        | (Junction::Open { bottom, top: t, .. }, up) => {
            if up {
                t
            } else {
                bottom
            }
        }
    };
    (end(a), end(b))
}

/// A contour edge: straight edges shared through `Shell::line`, arcs made new.
fn edge_between(shell: &mut Shell, (a, b): (u32, u32), curve: Curve) -> Use {
    match curve {
        Curve::Line => shell.line(a, b),
        other => shell.edge(a, b, other),
    }
}

/// The vertical side of a whole face at junction `j`: up (bottom to top), or down when `down`.
fn side(j: Junction, below: Use, above: Use, down: bool) -> Vec<Use> {
    let up = match j {
        Junction::Whole { .. } => vec![below],
        _ => vec![below, above],
    };
    if down { reversed(&up) } else { up }
}

fn flip((e, f): Use) -> Use {
    (e, !f)
}

/// The two faces of the hole's cylinder between the bore's wall and the hub's, above and below
/// its axis.
pub fn hole_faces(
    shell: &mut Shell,
    h: &Hole,
    bore: &Wall,
    hub: &Wall,
    frame: Frame,
) -> Result<(), String> {
    let (Some((bm, bp)), Some((hm, hp))) = (bore.pinches, hub.pinches) else {
        return Err("the set-screw hole does not cut both the bore and the hub wall".into());
    };
    let plus = shell.line(bp, hp);
    let minus = shell.line(bm, hm);
    let surface = Surface::Cylinder {
        origin: frame.point(Point2::origin(), h.z0),
        axis: frame.dir(h.d.x, h.d.y, 0.0),
        reference: frame.dir(0.0, 0.0, 1.0),
        radius: h.rho,
    };
    // Counter-clockwise in (w, s) is counter-clockwise about −z: the upper face's outward side.
    let mut upper = bore.upper.clone();
    upper.push(plus);
    upper.extend(reversed(&hub.upper));
    upper.push(flip(minus));
    let mut lower = vec![minus];
    lower.extend(hub.lower.iter().copied());
    lower.push(flip(plus));
    lower.extend(reversed(&bore.lower));
    shell.add_face(surface.clone(), false, vec![upper]);
    shell.add_face(surface, false, vec![lower]);
    Ok(())
}
