//! The spool pulley's outline from its law: the envelope of the free lines the law prescribes,
//! closed round a core disc.
//!
//! Takes a `SpoolLaw`; gives a `Spool` (the closed convex polygon, counter-clockwise, and the
//! anchor's vertex) or the first step whose constraint fails (`SpoolError`).
//!
//! At θⱼ = j·Θ/N the law gives the free line's moment arm pⱼ. Turned into the body frame, S is
//! at Sⱼ (S turned counter-clockwise by θⱼ); the free line runs from S onto the pulley with the
//! pulley on its right, so its left normal ν satisfies ν·x = pⱼ on the line and ν·x ≤ pⱼ on
//! the pulley, and it is tangent to S: ν·Sⱼ − s·ρ = pⱼ. Of the two normals at distance
//! q = pⱼ + s·ρ from Sⱼ, the one with Sⱼ counter-clockwise of it (the cable travels from S
//! towards the pulley): φⱼ = arg Sⱼ − acos(q/|S|). The wound part of the outline is the chain of
//! these lines: its vertices are where consecutive lines meet, with the smooth envelope's
//! tangent points x = p·ν + (dp/dφ)·ν⊥ at θ = 0 (the anchor) and θ = Θ as its ends. The chain is
//! convex when the normals turn forwards and every line keeps an edge of positive length (the
//! discrete form of h + h'' > 0); the outline is its convex hull with the core disc of
//! `core_radius`, which lies inside every line when the radius is below every pⱼ.

use super::SpoolError;
use crate::geom::eps;
use crate::geom::halfplane::HalfPlane;
use crate::geom::hull::monotone_chain;
use crate::geom::{Point2, Vec2, angle_of, chord_count, perp, rotation_ccw, wrap_pi};
use crate::model::law::SpoolLaw;
use std::f64::consts::TAU;

/// Smallest share of a full turn the wound part leaves free, so that the cable never meets
/// its own wraps (300° of range leaves more).
const TURN_MARGIN: f64 = 0.02 * TAU;

/// How far past a free line (in units of `eps::TOUCH` per mm of moment arm) a vertex may lie
/// and still count as on it: the chain's own vertices sit on two lines each, to rounding.
const SUPPORT_SLACK: f64 = 1e3;

/// Step for the law's derivative at the chain's two ends (radians).
const DERIVATIVE_STEP: f64 = 1e-5;

/// A spool pulley's outline.
#[derive(Clone, Debug, PartialEq)]
pub struct Spool {
    /// The closed convex outline, counter-clockwise (the cable's centre line; mm, body frame).
    pub polygon: Vec<Point2>,
    /// The vertex where the cable is anchored: the tangent point at θ = 0.
    pub anchor: usize,
    /// The wound part's vertices, from the anchor counter-clockwise to the tangent point at Θ.
    pub wound: Vec<Point2>,
    /// The law's free lines, one per step.
    pub lines: Vec<FreeLine>,
}

impl Spool {
    /// The wound part's length from the anchor to its end (mm).
    pub fn wound_length(&self) -> f64 {
        self.wound.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }
}

/// One step's free line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeLine {
    /// θⱼ (rad).
    pub theta: f64,
    /// The line's left normal angle φⱼ, body frame (rad).
    pub normal: f64,
    /// Its moment arm pⱼ (mm).
    pub moment_arm: f64,
}

/// The outline of `law`, or the first step whose constraint fails.
pub fn synthesise(law: &SpoolLaw, chord_tolerance: f64) -> Result<Spool, SpoolError> {
    let n = law.steps.max(1);
    let mut lines = (0..=n)
        .map(|j| line_at(law, law.range * j as f64 / n as f64))
        .collect::<Result<Vec<_>, _>>()?;
    unwrap_normals(&mut lines);
    check_turns(&lines)?;
    let wound = chain(law, &lines)?;
    let p_min = lines.iter().fold(f64::INFINITY, |m, l| m.min(l.moment_arm));
    if law.core_radius >= p_min {
        let at = lines
            .iter()
            .find(|l| l.moment_arm == p_min)
            .map_or(0.0, |l| l.theta);
        return Err(SpoolError::CoreTooLarge {
            theta: at,
            moment_arm: p_min,
            core_radius: law.core_radius,
        });
    }
    let (polygon, anchor) = close(&wound, law.core_radius, chord_tolerance)?;
    supports(&polygon, &lines)?;
    Ok(Spool {
        polygon,
        anchor,
        wound,
        lines,
    })
}

/// The free line the law prescribes at θ.
fn line_at(law: &SpoolLaw, theta: f64) -> Result<FreeLine, SpoolError> {
    let point = law.at(theta).ok_or(SpoolError::Energy { theta })?;
    if point.torque <= 0.0 {
        return Err(SpoolError::NoTorque {
            theta,
            torque: point.torque,
        });
    }
    let normal = normal_for(law, theta, point.moment_arm)?;
    Ok(FreeLine {
        theta,
        normal,
        moment_arm: point.moment_arm,
    })
}

/// φ = arg Sθ − acos((p + s·ρ)/|S|).
fn normal_for(law: &SpoolLaw, theta: f64, p: f64) -> Result<f64, SpoolError> {
    let s = rotation_ccw(theta) * law.guide.at;
    let (sign, rho) = law
        .guide
        .guide
        .map_or((0.0, 0.0), |g| (g.sense.sign(), g.wrap_radius));
    let q = p + sign * rho;
    let distance = s.coords.norm();
    if q.abs() >= distance {
        return Err(SpoolError::GuideTooClose {
            theta,
            moment_arm: p,
            distance,
        });
    }
    Ok(angle_of(s.coords) - (q / distance).acos())
}

/// Each normal within half a turn of the one before, so that their differences are the turns.
fn unwrap_normals(lines: &mut [FreeLine]) {
    for j in 1..lines.len() {
        let before = lines[j - 1].normal;
        lines[j].normal = before + wrap_pi(lines[j].normal - before);
    }
}

/// The normals must turn forwards, by less than a turn in all.
fn check_turns(lines: &[FreeLine]) -> Result<(), SpoolError> {
    for w in lines.windows(2) {
        let turn = w[1].normal - w[0].normal;
        if turn <= 0.0 {
            return Err(SpoolError::TurnsBack {
                theta: w[1].theta,
                turn,
            });
        }
    }
    let total = lines[lines.len() - 1].normal - lines[0].normal;
    if total > TAU - TURN_MARGIN {
        return Err(SpoolError::MoreThanATurn { turn: total });
    }
    Ok(())
}

/// The wound chain: the tangent point at θ = 0, the meets of consecutive lines, the tangent
/// point at Θ; every line's edge of positive length.
fn chain(law: &SpoolLaw, lines: &[FreeLine]) -> Result<Vec<Point2>, SpoolError> {
    let plane = |l: &FreeLine| HalfPlane::at_angle(l.normal, l.moment_arm);
    let mut points = vec![tangent_point(law, &lines[0], 1.0)?];
    for w in lines.windows(2) {
        let meet = plane(&w[0])
            .meet(&plane(&w[1]))
            .ok_or(SpoolError::Concave {
                theta: w[1].theta,
                edge: 0.0,
            })?;
        points.push(meet);
    }
    points.push(tangent_point(law, &lines[lines.len() - 1], -1.0)?);
    for (j, l) in lines.iter().enumerate() {
        let along = perp(Vec2::new(l.normal.cos(), l.normal.sin()));
        let edge = (points[j + 1] - points[j]).dot(&along);
        if edge < 0.0 {
            return Err(SpoolError::Concave {
                theta: l.theta,
                edge,
            });
        }
    }
    Ok(points)
}

/// The smooth envelope's tangent point on `line`: p·ν + (dp/dφ)·ν⊥, the derivative by a
/// one-sided difference into the range (`inward` +1 at θ = 0, −1 at Θ).
fn tangent_point(law: &SpoolLaw, line: &FreeLine, inward: f64) -> Result<Point2, SpoolError> {
    let h = inward * DERIVATIVE_STEP;
    let at = |k: f64| line_at(law, line.theta + k * h);
    let (l1, l2) = (at(1.0)?, at(2.0)?);
    // Second-order one-sided differences of p and φ against θ.
    let d = |f0: f64, f1: f64, f2: f64| (-3.0 * f0 + 4.0 * f1 - f2) / (2.0 * h);
    let dp = d(line.moment_arm, l1.moment_arm, l2.moment_arm);
    let dphi = d(line.normal, l1.normal, l2.normal);
    let nu = Vec2::new(line.normal.cos(), line.normal.sin());
    Ok(Point2::origin() + nu * line.moment_arm + perp(nu) * (dp / dphi))
}

/// Every free line must support the closed outline (ν·x ≤ p at every vertex): a chain that
/// turns by more than a half turn can reach back across a later line (a spiral's wide start
/// across its narrow end), and the cable would then bear on that part instead.
fn supports(polygon: &[Point2], lines: &[FreeLine]) -> Result<(), SpoolError> {
    for l in lines {
        let nu = Vec2::new(l.normal.cos(), l.normal.sin());
        let (by, at) = polygon
            .iter()
            .map(|v| (nu.dot(&v.coords) - l.moment_arm, *v))
            .fold((f64::NEG_INFINITY, Point2::origin()), |m, x| {
                if x.0 > m.0 { x } else { m }
            });
        if by > eps::TOUCH * l.moment_arm.max(1.0) * SUPPORT_SLACK {
            return Err(SpoolError::Crossed {
                theta: l.theta,
                by,
                at: [at.x, at.y],
            });
        }
    }
    Ok(())
}

/// The convex hull of the wound chain and the core disc, and the anchor's index in it.
fn close(wound: &[Point2], core: f64, tolerance: f64) -> Result<(Vec<Point2>, usize), SpoolError> {
    let mut points = wound.to_vec();
    if core > 0.0 {
        let k = chord_count(TAU, core, tolerance).max(16);
        points.extend((0..k).map(|i| {
            let a = TAU * i as f64 / k as f64;
            Point2::new(core * a.cos(), core * a.sin())
        }));
    }
    let hull: Vec<Point2> = monotone_chain(&points)
        .into_iter()
        .map(|i| points[i])
        .collect();
    let anchor = hull
        .iter()
        .position(|p| *p == wound[0])
        .ok_or(SpoolError::AnchorLost)?;
    Ok((hull, anchor))
}
