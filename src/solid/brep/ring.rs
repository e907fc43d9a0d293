//! The profile layers' contours as chains of cubic B-splines, and what faces what across a
//! groove flank.
//!
//! Takes a layer's `Contour<Trace>` (the separator) or a groove's pitch contour with its groove
//! bottom and flange (the pitch offset by −r and +h); gives `Ring`s: closed chains of clamped
//! cubic `BSpline` pieces (`geom::bspline::interpolate`), counter-clockwise, each piece ending
//! where the next starts, and for a groove the `Across` list that pairs every flange piece with
//! the groove-bottom piece or corner it faces.
//!
//! A contour is cut into runs at every vertex where it stops being one smooth curve: between
//! two arcs whose radii differ by more than `LENGTH_RATIO`, wherever the turn exceeds
//! `CORNER_TURN`, and at a straight bridge (a chord more than `LENGTH_RATIO` times its
//! neighbour and the contour's median chord). A run's samples are
//! its vertices, and points along its arcs close enough (`arc_step`) that the interpolation adds
//! at most `ARC_FIT` there. A groove's pieces come from its pitch's runs: at every sample p with
//! outward offset direction m (the normal; at a vertex between chords the mitre vector
//! (n₋ + n₊)/(1 + n₋·n₊), as the offset engine's mitre), the flange point is p + h·m and the
//! groove-bottom point p − r·m, on the same parameter (the pitch's arc length), so each flange
//! piece and its groove-bottom piece share their knots and the flank between them is the ruled
//! surface joining points of equal outward normal (the side of their convex hull). Where the flange turns the pitch's corner by a round join, the groove bottom has a
//! sharp corner c: both neighbouring runs are trimmed to the pitch points nearest c (where their
//! inward offset reaches it), and the flange from there round the join (its tail, the join arc,
//! its head) faces c alone (`Across::Apex`).

use crate::geom::bspline::{BSpline, chord_parameters, interpolate};
use crate::geom::{Contour, Point2, Segment, Trace, Vec2, eps, signed_angle};
use std::f64::consts::FRAC_PI_2;

/// Largest error (mm) cubic interpolation may add along an arc (by its bound 5/384 · R · θ⁴).
pub const ARC_FIT: f64 = 1e-7;

/// Turn (radians, 1°) between two sampled chords above which the curve is cut there: a corner,
/// not a sample of one smooth curve (the solver's steps turn by a fraction of that).
pub const CORNER_TURN: f64 = 0.017_453_292_519_943_295;

/// Ratio of neighbouring chord lengths, and of the longer to the median chord, above which a
/// sampled curve is cut between them (a long straight bridge, such as a convex hull's, beside
/// short chords).
pub const LENGTH_RATIO: f64 = 4.0;

/// Closest spacing (mm of the parameter) of two samples of a piece, and the shortest tail or
/// head of a round join's fan: far above the file's 1e-9 mm so that knots stay distinct as
/// written, far below the solver's steps.
const MIN_SPACING: f64 = 1e-6;

/// Pieces a ring is cut into at least (a closed curve of one or two pieces would need seams).
const MIN_PIECES: usize = 3;

/// A closed contour as consecutive cubic pieces, counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Ring {
    /// The pieces; piece i ends where piece i + 1 (mod len) starts.
    pub pieces: Vec<BSpline>,
}

/// What a flange piece faces across a flank.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Across {
    /// The groove-bottom piece with the same knots.
    Piece(usize),
    /// The groove bottom's corner where piece i starts.
    Apex(usize),
}

/// A groove's flange and bottom and what faces what.
#[derive(Clone, Debug, PartialEq)]
pub struct GrooveRings {
    /// The flange (the pitch offset by +h).
    pub flange: Ring,
    /// The groove bottom (the pitch offset by −r).
    pub core: Ring,
    /// Per flange piece, what it faces.
    pub across: Vec<Across>,
}

/// Angular step (radians) along an arc of `radius` for interpolation within `ARC_FIT`.
fn arc_step(radius: f64) -> f64 {
    (ARC_FIT * 384.0 / (5.0 * radius))
        .powf(0.25)
        .min(FRAC_PI_2 / 4.0)
}

/// Outward normal (right of travel) of a direction of travel.
fn right(t: Vec2) -> Vec2 {
    Vec2::new(t.y, -t.x)
}

/// The mitre vector between normals `a` and `b`: its offset by d is the mitre point.
fn mitre(a: Vec2, b: Vec2) -> Vec2 {
    (a + b) / (1.0 + a.dot(&b))
}

/// One point of a run: its arc-length parameter, position and offset direction.
#[derive(Clone, Copy, Debug)]
struct RunSample {
    u: f64,
    p: Point2,
    m: Vec2,
}

/// A smooth stretch of a contour between two cuts.
struct SmoothRun {
    segments: Vec<Segment>,
    /// Every natural sample (vertices and arc points), the ends with the segments' own normals.
    samples: Vec<RunSample>,
}

impl SmoothRun {
    fn new(segments: Vec<Segment>) -> SmoothRun {
        let mut samples = Vec::new();
        let mut u = 0.0;
        for (k, s) in segments.iter().enumerate() {
            let n_in = right(s.start_tangent());
            let m = match k {
                0 => n_in,
                _ => mitre(right(segments[k - 1].end_tangent()), n_in),
            };
            samples.push(RunSample { u, p: s.start(), m });
            if let Segment::Arc(a) = s {
                let pieces = (a.sweep.abs() / arc_step(a.radius)).ceil().max(1.0) as usize;
                for j in 1..pieces {
                    let t = j as f64 / pieces as f64;
                    let p = a.point_at(t);
                    samples.push(RunSample {
                        u: u + t * a.length(),
                        p,
                        m: right(a.tangent_at(p)),
                    });
                }
            }
            u += length(s);
        }
        let last = segments[segments.len() - 1];
        samples.push(RunSample {
            u,
            p: last.end(),
            m: right(last.end_tangent()),
        });
        SmoothRun { segments, samples }
    }

    fn length(&self) -> f64 {
        self.samples[self.samples.len() - 1].u
    }

    /// The arc-length parameter of the run's point nearest to `q`, and that point's normal.
    fn nearest(&self, q: Point2) -> (f64, Vec2) {
        let mut best = (f64::INFINITY, 0.0, Vec2::zeros());
        let mut u = 0.0;
        for s in &self.segments {
            let p = s.closest(q);
            let d = (p - q).norm();
            if d < best.0 {
                let along = match s {
                    Segment::Line { start, .. } => (p - start).norm(),
                    Segment::Arc(a) => {
                        a.radius * signed_angle(a.start - a.center, p - a.center).abs()
                    }
                };
                let normal = match s {
                    Segment::Line { .. } => right(s.start_tangent()),
                    Segment::Arc(a) => right(a.tangent_at(p)),
                };
                best = (d, u + along, normal);
            }
            u += length(s);
        }
        (best.1, best.2)
    }

    /// The point at parameter `u`.
    fn at(&self, u: f64) -> Point2 {
        let mut from = 0.0;
        let last = self.segments.len() - 1;
        for (k, s) in self.segments.iter().enumerate() {
            let l = length(s);
            if u <= from + l || k == last {
                let t = ((u - from) / l).clamp(0.0, 1.0);
                return match s {
                    Segment::Line { start, end } => start + (end - start) * t,
                    Segment::Arc(a) => a.point_at(t),
                };
            }
            from += l;
        }
        self.samples[0].p
    }

    /// The normal at parameter `u` (inside a segment: its own).
    fn normal_at(&self, u: f64) -> Vec2 {
        let mut from = 0.0;
        let last = self.segments.len() - 1;
        for (k, s) in self.segments.iter().enumerate() {
            let l = length(s);
            if u <= from + l || k == last {
                return match s {
                    Segment::Line { .. } => right(s.start_tangent()),
                    Segment::Arc(a) => right(a.tangent_at(self.at(u))),
                };
            }
            from += l;
        }
        right(self.segments[0].start_tangent())
    }

    /// The samples from `u0` (offset direction `m0`) to `u1` (`m1`), those strictly between
    /// from the run's own; a stretch with none inside gets `SHORT_SAMPLES` evenly spaced (a
    /// short stretch of an arc is not its chord).
    fn between(&self, (u0, m0): (f64, Vec2), (u1, m1): (f64, Vec2)) -> Vec<RunSample> {
        let margin = MIN_SPACING;
        let mut out = vec![RunSample {
            u: u0,
            p: self.at(u0),
            m: m0,
        }];
        out.extend(
            self.samples
                .iter()
                .filter(|s| s.u > u0 + margin && s.u < u1 - margin)
                .copied(),
        );
        if out.len() == 1 {
            out.extend((1..=SHORT_SAMPLES).map(|k| {
                let u = u0 + (u1 - u0) * k as f64 / (SHORT_SAMPLES + 1) as f64;
                RunSample {
                    u,
                    p: self.at(u),
                    m: self.normal_at(u),
                }
            }));
        }
        out.push(RunSample {
            u: u1,
            p: self.at(u1),
            m: m1,
        });
        out
    }
}

/// Samples added inside a stretch of a run that has none of its own.
const SHORT_SAMPLES: usize = 3;

fn length(s: &Segment) -> f64 {
    match s {
        Segment::Line { .. } => s.chord(),
        Segment::Arc(a) => a.length(),
    }
}

/// Whether the contour is cut at vertex i (between segments i − 1 and i): besides the rules
/// above, where the smooth curve through it would bow away from the longer chord by more than
/// `tolerance` (its radius from the turn, (a + b) / (2·turn); the bow ℓ²/(8R)): such a chord is
/// a straight stretch of the contour, not a sample of a curve. A length ratio cuts only where
/// the longer chord is also a bridge (`LENGTH_RATIO` times the contour's median chord,
/// `typical`): a curve sampled unevenly, such as a kerf offset's alternating chords and round
/// joins, stays one piece.
fn cut_at(c: &Contour<Trace>, i: usize, tolerance: f64, typical: f64) -> bool {
    let (a, b) = (c.segment(c.prev(i)), c.segment(i));
    if let (Segment::Arc(p), Segment::Arc(q)) = (a, b) {
        // Between two arcs tangent to one another, where the curvature jumps.
        if p.radius.max(q.radius) > LENGTH_RATIO * p.radius.min(q.radius) {
            return true;
        }
    }
    let turn = signed_angle(a.end_tangent(), b.start_tangent()).abs();
    let (short, long) = (a.chord().min(b.chord()), a.chord().max(b.chord()));
    let bow = long * long * turn / (4.0 * (short + long));
    let bridge = long / short > LENGTH_RATIO && long > LENGTH_RATIO * typical;
    turn > CORNER_TURN || bridge || bow > tolerance
}

/// The contour's median chord (mm).
fn median_chord(c: &Contour<Trace>) -> f64 {
    let mut chords: Vec<f64> = c.segments().map(|s| s.chord()).collect();
    let mid = chords.len() / 2;
    *chords.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// The vertices the contour is cut at, at least `MIN_PIECES` of them.
fn cuts(c: &Contour<Trace>, tolerance: f64) -> Vec<usize> {
    let typical = median_chord(c);
    let mut at: Vec<usize> = (0..c.len())
        .filter(|&i| cut_at(c, i, tolerance, typical))
        .collect();
    if at.len() < MIN_PIECES {
        let n = c.len();
        at.extend((0..MIN_PIECES).map(|k| k * n / MIN_PIECES));
        at.sort_unstable();
        at.dedup();
    }
    at
}

/// The runs between consecutive cuts.
fn runs(c: &Contour<Trace>, tolerance: f64) -> Vec<SmoothRun> {
    let at = cuts(c, tolerance);
    let n = c.len();
    (0..at.len())
        .map(|k| {
            let (from, to) = (at[k], at[(k + 1) % at.len()]);
            let count = (to + n - from - 1) % n + 1;
            SmoothRun::new((0..count).map(|j| c.segment((from + j) % n)).collect())
        })
        .collect()
}

/// The cubic through points with parameters.
fn fit(samples: &[(f64, Point2)]) -> BSpline {
    let params: Vec<f64> = samples.iter().map(|s| s.0).collect();
    let points: Vec<Point2> = samples.iter().map(|s| s.1).collect();
    interpolate(&params, &points)
}

impl Ring {
    /// The ring of a contour that no flank meets (its own samples, thinned by `thinned`; cut
    /// where a chord is straighter than `tolerance` allows a curve to be).
    pub fn of(contour: &Contour<Trace>, tolerance: f64) -> Ring {
        let segments: Vec<Segment> = contour.segments().collect();
        let pieces = runs(contour, tolerance)
            .iter()
            .map(|run| {
                let points: Vec<Point2> = run.samples.iter().map(|s| s.p).collect();
                let params = chord_parameters(&points);
                let all: Vec<(f64, Point2)> = params.into_iter().zip(points).collect();
                thinned(all.len(), |pick| {
                    let piece = fit(&pick(&all));
                    let d = piece_deviation(&piece, &segments);
                    (vec![piece], d)
                })
                .remove(0)
            })
            .collect();
        Ring { pieces }
    }

    /// Largest distance (mm) of the pieces from `contour` (`piece_deviation`).
    pub fn deviation(&self, contour: &Contour<Trace>) -> f64 {
        let segments: Vec<Segment> = contour.segments().collect();
        self.pieces
            .iter()
            .map(|p| piece_deviation(p, &segments))
            .fold(0.0, f64::max)
    }
}

/// Largest distance (mm) the interpolation through a thinned set of samples may lie from the
/// contour: half the 1 µm goal, so the fit stays within it between the measure's samples.
pub const FIT_GOAL: f64 = 5e-4;

/// Strides tried when thinning a run's samples, coarsest first (every sample last).
const STRIDES: [usize; 6] = [32, 16, 8, 4, 2, 1];

/// The fit of the coarsest stride whose deviation is within `FIT_GOAL` (the finest when none
/// is): `fit_with` gets a picker that keeps every stride-th of `count` samples and both ends.
fn thinned<T>(
    count: usize,
    fit_with: impl Fn(&dyn Fn(&[T]) -> Vec<T>) -> (Vec<BSpline>, f64),
) -> Vec<BSpline>
where
    T: Copy,
{
    for (k, &stride) in STRIDES.iter().enumerate() {
        if stride > 1 && count <= 2 * stride {
            continue;
        }
        let pick = move |all: &[T]| -> Vec<T> {
            let mut out: Vec<T> = all.iter().step_by(stride).copied().collect();
            if (all.len() - 1) % stride != 0 {
                out.push(all[all.len() - 1]);
            }
            out
        };
        let (pieces, deviation) = fit_with(&pick);
        if deviation <= FIT_GOAL || k == STRIDES.len() - 1 {
            return pieces;
        }
    }
    unreachable!("invariant: the last stride is always taken")
}

/// Largest distance (mm) of `piece` from the contour's `segments`: each knot span sampled at
/// `SPAN_SAMPLES` points, each point's distance to the nearest segment.
pub fn piece_deviation(piece: &BSpline, segments: &[Segment]) -> f64 {
    let mut worst: f64 = 0.0;
    let mut near = nearest_segment(segments, piece.point_at(piece.start()), None).0;
    for w in piece.knots.windows(2).filter(|w| w[1] > w[0]) {
        for j in 0..SPAN_SAMPLES {
            let p = piece.point_at(w[0] + (w[1] - w[0]) * j as f64 / SPAN_SAMPLES as f64);
            let (k, d) = nearest_segment(segments, p, Some(near));
            near = k;
            worst = worst.max(d);
        }
    }
    worst
}

/// Points per knot span where `Ring::deviation` measures.
pub const SPAN_SAMPLES: usize = 8;

/// Segments either side of the last nearest one searched first; the whole contour when none
/// there is within `WINDOW_TRUST` of the point.
const WINDOW: usize = 24;

/// Distance (mm) within which the windowed search's answer is taken without a full search.
const WINDOW_TRUST: f64 = 1e-3;

/// The nearest segment to `p` and its distance, searching round `hint` first.
fn nearest_segment(segments: &[Segment], p: Point2, hint: Option<usize>) -> (usize, f64) {
    let n = segments.len();
    let best = |range: &mut dyn Iterator<Item = usize>| {
        range
            .map(|k| (k, segments[k].distance(p)))
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
    };
    let Some(hint) = hint else {
        return best(&mut (0..n));
    };
    let local = best(&mut (0..2 * WINDOW + 1).map(|j| (hint + n * WINDOW + j - WINDOW) % n));
    if local.1 <= WINDOW_TRUST {
        local
    } else {
        best(&mut (0..n))
    }
}

/// How a groove's pitch turns at a cut.
#[derive(Clone, Copy, Debug)]
enum PitchTurn {
    /// Both offsets meet at p ± d·m (tangent or mitred): no trim, no fan.
    Point(Vec2),
    /// The flange turns by a round join; the groove bottom's corner is `c`.
    Round(Point2),
}

impl GrooveRings {
    /// The groove whose cable's centre runs on `pitch`, its bottom `core` (pitch offset by
    /// −`r`) and its flange `flange` (+`h`, joins within `tolerance`).
    pub fn of(
        pitch: &Contour<Trace>,
        (core, flange): (&Contour<Trace>, &Contour<Trace>),
        (r, h, tolerance): (f64, f64, f64),
    ) -> Result<GrooveRings, String> {
        let core_segments: Vec<Segment> = core.segments().collect();
        let flange_segments: Vec<Segment> = flange.segments().collect();
        let runs = runs(pitch, tolerance);
        let k = runs.len();
        let corners: Vec<PitchTurn> = (0..k)
            .map(|j| corner((&runs[(j + k - 1) % k], &runs[j]), core, (r, h, tolerance)))
            .collect::<Result<_, _>>()?;
        // Trimmed ends of each run: (parameter, offset direction).
        let ends: Vec<((f64, Vec2), (f64, Vec2))> = (0..k)
            .map(|j| {
                let run = &runs[j];
                let start = match corners[j] {
                    PitchTurn::Point(m) => (0.0, m),
                    PitchTurn::Round(c) => run.nearest(c),
                };
                let end = match corners[(j + 1) % k] {
                    PitchTurn::Point(m) => (run.length(), m),
                    PitchTurn::Round(c) => run.nearest(c),
                };
                (start, end)
            })
            .collect();
        let mut groove = GrooveRings {
            flange: Ring { pieces: Vec::new() },
            core: Ring { pieces: Vec::new() },
            across: Vec::new(),
        };
        for j in 0..k {
            let (start, end) = ends[j];
            if end.0 - start.0 <= MIN_SPACING {
                return Err("a groove's bottom loses a whole piece of its profile".into());
            }
            let samples = runs[j].between(start, end);
            let last = samples.len() - 1;
            let core_at = |i: usize, s: &RunSample| match (i, corners[j], corners[(j + 1) % k]) {
                (0, PitchTurn::Round(c), _) => c,
                (i, _, PitchTurn::Round(c)) if i == last => c,
                _ => s.p - s.m * r,
            };
            let pairs: Vec<(f64, Point2, Point2)> = samples
                .iter()
                .enumerate()
                .map(|(i, s)| (s.u, s.p + s.m * h, core_at(i, s)))
                .collect();
            let fits = thinned(pairs.len(), |pick| {
                let picked = pick(&pairs);
                let f = fit(&picked.iter().map(|q| (q.0, q.1)).collect::<Vec<_>>());
                let c = fit(&picked.iter().map(|q| (q.0, q.2)).collect::<Vec<_>>());
                let d =
                    piece_deviation(&f, &flange_segments).max(piece_deviation(&c, &core_segments));
                (vec![f, c], d)
            });
            groove.flange.pieces.push(fits[0].clone());
            groove.core.pieces.push(fits[1].clone());
            groove.across.push(Across::Piece(j));
            let next = (j + 1) % k;
            if let PitchTurn::Round(_) = corners[next] {
                groove.fan(&runs[j], &runs[next], (end, ends[next].0), h, next);
            }
        }
        Ok(groove)
    }

    /// The flange round the round join at the start of run `b` (after run `a`, trimmed to end
    /// at `a_end` and to start at `b_start`): its tail along `a`, the join, its head along `b`,
    /// each facing the groove bottom's corner where core piece `apex` starts.
    fn fan(
        &mut self,
        a: &SmoothRun,
        b: &SmoothRun,
        (a_end, b_start): ((f64, Vec2), (f64, Vec2)),
        h: f64,
        apex: usize,
    ) {
        let a_last = a.samples[a.samples.len() - 1];
        let b_first = b.samples[0];
        let mut add = |samples: Vec<RunSample>| {
            let points: Vec<(f64, Point2)> = samples.iter().map(|s| (s.u, s.p + s.m * h)).collect();
            self.flange.pieces.push(fit(&points));
            self.across.push(Across::Apex(apex));
        };
        if a.length() - a_end.0 > MIN_SPACING {
            add(a.between(a_end, (a.length(), a_last.m)));
        }
        let (from, to) = (a_last.m, b_first.m);
        let sweep = signed_angle(from, to);
        let count = (sweep.abs() / arc_step(h)).ceil().max(2.0) as usize;
        let base = from.y.atan2(from.x);
        add((0..=count)
            .map(|i| {
                let t = i as f64 / count as f64;
                let angle = base + sweep * t;
                RunSample {
                    u: h * sweep.abs() * t,
                    p: b_first.p,
                    m: Vec2::new(angle.cos(), angle.sin()),
                }
            })
            .collect());
        if b_start.0 > MIN_SPACING {
            add(b.between((0.0, b_first.m), b_start));
        }
    }
}

/// How the pitch turns from run `a` into run `b`: a point join or a round one, by the offset
/// engine's rule (a mitre between two lines within `tolerance` of the round join).
fn corner(
    (a, b): (&SmoothRun, &SmoothRun),
    core: &Contour<Trace>,
    (r, h, tolerance): (f64, f64, f64),
) -> Result<PitchTurn, String> {
    let (sa, sb) = (a.segments[a.segments.len() - 1], b.segments[0]);
    let turn = signed_angle(sa.end_tangent(), sb.start_tangent());
    let (na, nb) = (right(sa.end_tangent()), right(sb.start_tangent()));
    if turn.abs() < eps::TANGENT_JOIN {
        return Ok(PitchTurn::Point(na));
    }
    if turn < 0.0 {
        return Err("a groove's profile turns clockwise at a corner (not convex)".into());
    }
    let lines = matches!((sa, sb), (Segment::Line { .. }, Segment::Line { .. }));
    if lines && turn < FRAC_PI_2 && h * (1.0 / (0.5 * turn).cos() - 1.0) <= tolerance {
        return Ok(PitchTurn::Point(mitre(na, nb)));
    }
    // The groove bottom's corner: its vertex nearest to the inward mitre point.
    let guess = sb.start() - mitre(na, nb) * r;
    let c = core
        .points
        .iter()
        .copied()
        .min_by(|p, q| (p - guess).norm().total_cmp(&(q - guess).norm()))
        .ok_or("a groove bottom without vertices")?;
    Ok(PitchTurn::Round(c))
}
