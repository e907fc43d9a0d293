//! Biarc fitting: the chords of a sampled curve replaced by tangent-continuous circular arcs.
//!
//! Takes a `Contour<Trace>` (each segment exact, or a chord of a sampled curve) and a tolerance
//! (mm); gives the contour with every run of sampled segments replaced by arcs (`ArcFit`), the
//! exact segments copied unchanged, and the largest deviation measured.
//!
//! Method (recursive biarc fitting with tangents estimated from the points):
//! 1. A run of consecutive `Trace::Sampled` segments is read as the polyline p_0 … p_n through
//!    its vertices (a sampled arc contributes its chord points within a tenth of the
//!    tolerance). A contour that is sampled all round is one closed run from vertex 0 back to it.
//! 2. The tangent at p_i is that of the circle through p_{i−1}, p_i, p_{i+1}:
//!    t_i ∝ (d₊/d₋)(p_i − p_{i−1}) + (d₋/d₊)(p_{i+1} − p_i) with d₋, d₊ the two chord lengths
//!    (exact for points on a circle, second order on a smooth curve). At an open run's ends the
//!    tangent is that circle's at the end point: t_0 is t_1 reflected about the chord p_0p_1.
//! 3. `fit(i, j)` joins p_i and p_j by the biarc with end tangents t_i, t_j and equal tangent
//!    lengths d (the equal-tangent-length biarc): with v = p_j − p_i and t = t_i + t_j,
//!    d = (−v·t + √((v·t)² + 2(1 − t_i·t_j)|v|²)) / (2(1 − t_i·t_j)), or |v|² / (4 v·t_j) when
//!    the tangents are parallel; the joint is the midpoint of p_i + d·t_i and p_j − d·t_j. Each arc
//!    is written as a bulge: tan(φ/2) with φ the angle from its start tangent to its chord.
//! 4. The biarc is accepted when its deviation (below) is at most the tolerance and neither arc
//!    turns by more than a half turn; otherwise the span is split at its middle point and both
//!    halves are fitted. Both halves use t_k at the split point, so neighbouring arcs share their
//!    tangent (G1) everywhere except where a single chord cannot be fitted: that chord is kept as
//!    a line (counted in `ArcFit::lines`).
//!
//! Deviation of a span, measured both ways: the largest distance from every input point p_i …
//! p_j and every chord midpoint to the nearer of the two arcs, and from points along each arc
//! (at least `ARC_SAMPLES`, and chords of a quarter of the tolerance) to the polyline p_i … p_j.
//! `ArcFit::deviation` is the largest over all accepted spans: the fitted arcs lie within it of
//! the polyline they replace (not of the curve the polyline was sampled from, which the caller's
//! chord tolerance bounds).

use super::angle::{angle_of, signed_angle, wrap_tau};
use super::arc::{Arc, chord_count};
use super::contour::{Contour, Segment};
use super::eps;
use super::line;
use super::point::{Point2, Vec2};
use std::f64::consts::{FRAC_PI_2, TAU};

/// What a contour segment is to the fit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trace {
    /// Exact geometry (a true line or arc): copied unchanged.
    Exact,
    /// A chord (or join) of a sampled curve: replaced by fitted arcs.
    Sampled,
}

/// Points at least along each fitted arc where its distance to the polyline is measured.
pub const ARC_SAMPLES: usize = 16;

/// The contour with its sampled runs as arcs, and what the fit measured.
#[derive(Clone, Debug, PartialEq)]
pub struct ArcFit {
    /// The fitted contour: exact segments as given, sampled runs as arcs.
    pub contour: Contour,
    /// Largest deviation of the fitted arcs from the polyline they replace (mm).
    pub deviation: f64,
    /// Arcs written for the sampled runs.
    pub arcs: usize,
    /// Sampled chords kept as lines because no biarc over them met the tolerance.
    pub lines: usize,
}

/// One fitted piece of a run: it starts at `start` and has bulge `bulge`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Piece {
    start: Point2,
    bulge: f64,
}

/// Fits every run of `Trace::Sampled` segments of `contour` with biarcs within `tolerance` (mm).
pub fn fit_arcs(contour: &Contour<Trace>, tolerance: f64) -> ArcFit {
    let mut fit = ArcFit {
        contour: Contour::with_capacity(contour.len()),
        deviation: 0.0,
        arcs: 0,
        lines: 0,
    };
    let n = contour.len();
    let Some(first) = contour.run_start(&Trace::Sampled) else {
        fit.contour = contour.untagged();
        return fit;
    };
    let all_sampled = contour.tags.iter().all(|t| *t == Trace::Sampled);
    // Walk once round the contour from the start of a run.
    let mut k = 0;
    while k < n {
        let i = (first + k) % n;
        if contour.tags[i] == Trace::Exact {
            fit.contour.push(contour.points[i], contour.bulges[i], ());
            k += 1;
            continue;
        }
        let len = (k..n)
            .take_while(|&m| contour.tags[(first + m) % n] == Trace::Sampled)
            .count();
        let run: Vec<Segment> = (k..k + len)
            .map(|m| contour.segment((first + m) % n))
            .collect();
        let points = run_points(&run, tolerance);
        let pieces = fit_points(&points, all_sampled, tolerance, &mut fit);
        for p in pieces {
            fit.contour.push(p.start, p.bulge, ());
        }
        k += len;
    }
    fit
}

/// The polyline of a run: every vertex, sampled arcs as chords, the run's end point last.
fn run_points(run: &[Segment], tolerance: f64) -> Vec<Point2> {
    let mut points = Vec::with_capacity(run.len() + 1);
    for s in run {
        match s {
            Segment::Line { start, .. } => points.push(*start),
            Segment::Arc(a) => {
                let m = a.chord_count(0.1 * tolerance);
                points.extend((0..m).map(|q| a.point_at(q as f64 / m as f64)));
            }
        }
    }
    if let Some(last) = run.last() {
        points.push(last.end());
    }
    points
}

/// Fits the polyline `points` (closed when `closed`: then its last point is its first) and
/// records the deviation, arcs and lines in `fit`.
fn fit_points(points: &[Point2], closed: bool, tolerance: f64, fit: &mut ArcFit) -> Vec<Piece> {
    let n = points.len() - 1;
    if n < 2 {
        fit.lines += n;
        return points[..n]
            .iter()
            .map(|&start| Piece { start, bulge: 0.0 })
            .collect();
    }
    let tangents = tangents(points, closed);
    let mut pieces = Vec::new();
    let span = RunFit {
        points,
        tangents: &tangents,
        tolerance,
    };
    span.fit(0, n, &mut pieces, fit);
    pieces
}

/// The unit tangents at every point of `points` (step 2 of the method).
fn tangents(points: &[Point2], closed: bool) -> Vec<Vec2> {
    let n = points.len() - 1;
    let circle_tangent = |a: Point2, b: Point2, c: Point2| {
        let (u, w) = (b - a, c - b);
        let (du, dw) = (u.norm(), w.norm());
        (u * (dw / du) + w * (du / dw)).normalize()
    };
    let mut t: Vec<Vec2> = (0..=n)
        .map(|i| match i {
            _ if i > 0 && i < n => circle_tangent(points[i - 1], points[i], points[i + 1]),
            _ if closed => circle_tangent(points[n - 1], points[0], points[1]),
            _ => Vec2::zeros(),
        })
        .collect();
    if !closed {
        let reflect = |t: Vec2, chord: Vec2| {
            let u = chord.normalize();
            u * (2.0 * t.dot(&u)) - t
        };
        t[0] = reflect(t[1], points[1] - points[0]);
        t[n] = reflect(t[n - 1], points[n] - points[n - 1]);
    }
    t
}

/// The polyline and tangents a run is fitted over.
struct RunFit<'a> {
    points: &'a [Point2],
    tangents: &'a [Vec2],
    tolerance: f64,
}

impl RunFit<'_> {
    /// Step 3 and 4 of the method: a biarc from p_i to p_j, or the two halves.
    fn fit(&self, i: usize, j: usize, out: &mut Vec<Piece>, fit: &mut ArcFit) {
        if let Some(pair) = biarc(
            self.points[i],
            self.tangents[i],
            self.points[j],
            self.tangents[j],
        ) {
            if let Some(d) = self.deviation(i, j, &pair) {
                fit.deviation = fit.deviation.max(d);
                fit.arcs += pair.iter().filter(|p| p.bulge != 0.0).count();
                out.extend(pair);
                return;
            }
        }
        if j == i + 1 {
            fit.lines += 1;
            out.push(Piece {
                start: self.points[i],
                bulge: 0.0,
            });
            return;
        }
        let k = (i + j) / 2;
        self.fit(i, k, out, fit);
        self.fit(k, j, out, fit);
    }

    /// The deviation of `pair` from the polyline p_i … p_j, or `None` when it exceeds the
    /// tolerance (the points are checked first: it is the cheaper test and fails first).
    fn deviation(&self, i: usize, j: usize, pair: &[Piece; 2]) -> Option<f64> {
        let ends = [pair[0].start, pair[1].start, self.points[j]];
        let segments = [
            piece_segment(ends[0], ends[1], pair[0].bulge),
            piece_segment(ends[1], ends[2], pair[1].bulge),
        ];
        let to_pair = |p: Point2| {
            segments
                .iter()
                .map(|s| segment_distance(p, s))
                .fold(f64::INFINITY, f64::min)
        };
        let mut worst: f64 = 0.0;
        for k in i..j {
            let (a, b) = (self.points[k], self.points[k + 1]);
            worst = worst.max(to_pair(a)).max(to_pair(a + (b - a) * 0.5));
            if worst > self.tolerance {
                return None;
            }
        }
        worst = worst.max(to_pair(self.points[j]));
        let polyline = &self.points[i..=j];
        for s in &segments {
            for p in segment_samples(s, self.tolerance) {
                worst = worst.max(line::polyline_distance(p, polyline));
                if worst > self.tolerance {
                    return None;
                }
            }
        }
        Some(worst)
    }
}

/// The biarc from `p1` (tangent `t1`) to `p2` (tangent `t2`) with equal tangent lengths, as its
/// two pieces; `None` when the construction degenerates or an arc would turn more than π.
fn biarc(p1: Point2, t1: Vec2, p2: Point2, t2: Vec2) -> Option<[Piece; 2]> {
    let v = p2 - p1;
    let vv = v.dot(&v);
    if vv <= eps::ZERO_LENGTH * eps::ZERO_LENGTH {
        return None;
    }
    let vt = v.dot(&(t1 + t2));
    let denom = 2.0 * (1.0 - t1.dot(&t2));
    let d = if denom.abs() <= eps::PARALLEL {
        let vt2 = v.dot(&t2);
        if vt2.abs() <= eps::PARALLEL {
            return None;
        }
        vv / (4.0 * vt2)
    } else {
        (-vt + (vt * vt + denom * vv).sqrt()) / denom
    };
    let positive = d.is_finite() && d > 0.0;
    if !positive {
        return None;
    }
    let joint = Point2::from(((p1 + t1 * d).coords + (p2 - t2 * d).coords) * 0.5);
    // Half the sweep of each arc: start tangent → chord, and chord → end tangent.
    let half1 = signed_angle(t1, joint - p1);
    let half2 = signed_angle(p2 - joint, t2);
    let within = half1.abs() < FRAC_PI_2 && half2.abs() < FRAC_PI_2;
    if !within || (joint - p1).norm() <= eps::ZERO_LENGTH || (p2 - joint).norm() <= eps::ZERO_LENGTH
    {
        return None;
    }
    Some([
        Piece {
            start: p1,
            bulge: bulge_of(half1),
        },
        Piece {
            start: joint,
            bulge: bulge_of(half2),
        },
    ])
}

/// The bulge tan(sweep / 4) of an arc whose half sweep is `half`; a straight piece (a turn that
/// f64 cannot tell from none) gets bulge 0.
fn bulge_of(half: f64) -> f64 {
    if half.abs() <= eps::STRAIGHT_TURN {
        0.0
    } else {
        (0.5 * half).tan()
    }
}

fn piece_segment(start: Point2, end: Point2, bulge: f64) -> Segment {
    if bulge == 0.0 {
        Segment::Line { start, end }
    } else {
        Segment::Arc(Arc::from_bulge(start, end, bulge))
    }
}

/// Points along `s`: its ends and at least `ARC_SAMPLES` chords, sagitta ≤ tolerance / 4.
fn segment_samples(s: &Segment, tolerance: f64) -> Vec<Point2> {
    match s {
        Segment::Line { start, end } => vec![*start, *end],
        Segment::Arc(a) => {
            let n = chord_count(a.sweep, a.radius, 0.25 * tolerance).max(ARC_SAMPLES);
            (0..=n).map(|k| a.point_at(k as f64 / n as f64)).collect()
        }
    }
}

/// Distance from `p` to the segment `s` (a line or an arc).
pub(crate) fn segment_distance(p: Point2, s: &Segment) -> f64 {
    match s {
        Segment::Line { start, end } => line::segment_distance(p, *start, *end),
        Segment::Arc(a) => {
            // Within the arc's angular span: the radial distance; outside it: the nearer end.
            let from_start = wrap_tau((angle_of(p - a.center) - a.start_angle) * a.sweep.signum());
            if from_start <= a.sweep.abs() || (TAU - from_start) <= eps::ANGLE_TIE {
                ((p - a.center).norm() - a.radius).abs()
            } else {
                (p - a.start).norm().min((p - a.end).norm())
            }
        }
    }
}

#[cfg(test)]
mod tests;
