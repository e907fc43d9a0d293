//! Envelope synthesis (`solver.method: envelope`): Arc AB built so that the F-side cable
//! cancels the joint pulley's lengthening, up to a limit that can be computed.
//!
//! Takes a `Design` and `SolverOptions`; gives a `Profile` (`solve`), the same without the
//! diagnostics (`solve_outline`, what a search validates), its outline alone (`solve_shape`, for
//! a search's screening rotation check) or its `RunSummary` (`evaluate`). Arc BC (discretised
//! into N segments exactly as for the paper's method) and the pins are the paper's
//! (docs/method.md#arc-bc); only Arc AB differs.
//!
//! **The law** (`law`). A convex pulley turning clockwise by θ changes the length of the cable
//! route F → pulley → E at dL/dθ = p_F − p_E, where p_F and p_E are the distances from O of the
//! free cable lines on the F and E sides; with the joint pulley's r1 per radian the length error
//! grows at r1 + p_F − p_E. Exact compensation is p_F = p_E − r1. The F line cannot come closer to
//! O than p_low, the tangent from F to Arc BC (below it the cable would cut B or Arc BC), so the
//! design line is p = max(p_E − r1, p_low). Both tangents are taken to Arc BC *as exported* (the
//! N-segment polyline), so that the law describes the part that is cut; the continuous arc
//! (`support`) gives ψ_B, the tangent at B, and the curvature diagnostic. Where p_low wins the law
//! is *forced* and the error grows at p_low − p_E + r1; its integral over the range is E1. Where
//! the design line's body normal is below ψ_B the law is *blocked*: the F cable then lies on B or
//! Arc BC whatever Arc AB is (and the validator reports it); where p_E − r1 > |F| it is
//! *unreachable*. E1 cannot be avoided by any convex Arc AB while the error still rises from zero:
//! for a forced interval that starts at θ = 0, as on the paper's optimum, E1 ≤ e_peak.
//!
//! **The profile** (`chain`). The design lines of the joint angles θ_j = j·Θ/N (j = 0 … N), turned
//! into the body frame, bound Arc AB as the boundary of their half-plane intersection, so Arc AB
//! is convex and meets Arc BC convexly at B by construction. Lines whose body normal does not
//! increase, is below ψ_B (they would lie on Arc BC) or reaches ψ_B + π are left out; the tangent
//! of Arc BC at B and, when the E-side cable turns past ψ_B, a line through B at its largest
//! normal (so that the E cable leaves from B, never from Arc AB) are added. Where the law asks for
//! a curve of negative radius of curvature the intersection cuts lines away and leaves a corner;
//! the F cable then bears on the corner and the error departs from the law (the rotation check
//! shows by how much). `arc_ab` holds the polygon's vertices after B (B itself is not repeated),
//! in order from B towards A, so its length is not N. **A** is the point where the last design
//! line (θ = kΘ, the pulley's turn) meets the ray from O at polar angle σ + kΘ (σ the Arc BC
//! span; π/2 + Θ, on −x for Θ = 90°, where the paper's A is), or the last vertex when that lies beyond the ray already; the F cable at θ = Θ runs
//! along the last line into A. The closure (`outline::close`, `profile::closure`) joins A back to
//! C: the paper's (Line DA to D = (0, −l_OC), Arc CD about O) when that is convex and clear of
//! every cable line of the range, else that outline cut by the cable lines' half-planes and made
//! convex; `Diagnostics::closure_convex` says whether one of the two could be had.
//!
//! **The error figures.** `steps[n].e_n` and `e_t` and the summary's `errors` are the *design
//! law's* figures: the integral of r1 + p − p_E over each step (zero where free). They do not see
//! the lines the intersection cuts away, nor the polygon's O(Δθ²) departure between lines, so they
//! are only the construction's prediction: the figure to report is the independent rotation check
//! of the as-exported outline, which the analysis reports beside `summary.errors`
//! (`check::Reported`), and which a search must rank by. `Step::y` is the y value at x = 0 of the F
//! cable's line, `b_l` that of the lowest admissible line (p_low); `b_u` and `l_opcp` have no
//! meaning here and are NaN (null in JSON); `bound` is None; `q_index` is the Arc BC index of the
//! E contact. `Profile::envelope` holds the diagnostics (forced, blocked and unreachable
//! intervals, E1, where the E cable leaves from C or B, corners, curvature, closure).

mod angles;
mod chain;
mod law;
mod support;

#[cfg(test)]
mod tests;

pub use chain::Source;
pub use support::Touch;

use super::{ArcBc, ErrorFigures, ErrorTracker, Failure, FailureReason, Profile, RunSummary, Step};
use crate::geom::eps;
use crate::geom::{Point2, Vec2, dist};
use crate::model::{Design, SolverOptions};
use chain::DesignLine;
use law::{Law, LawPoint, bisect, gauss3};

/// Sub-steps per solver step at which the law is sampled: forced intervals shorter than
/// Δθ/SUBSTEPS that fall between two samples are not seen.
const SUBSTEPS: usize = 4;

/// Normals of Arc AB's lines stay below ψ_B + HALF_TURN (radians), just short of π, so that
/// their half-plane intersection is unbounded and its boundary a chain.
const HALF_TURN: f64 = std::f64::consts::PI - eps::HALF_TURN_MARGIN;

/// A range of joint angles [start, end] (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointInterval {
    pub start: f64,
    pub end: f64,
}

/// A corner of the profile: a vertex where the outline turns by more than its neighbouring
/// design lines do (B at the end of a forced interval, or where lines were cut away).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kink {
    /// Body frame (mm).
    pub position: Point2,
    /// Turn of the outline at the corner: the normal after less the normal before (radians).
    pub turn: f64,
    /// Body-frame normals of the lines before and after the corner (radians).
    pub normals: (f64, f64),
    /// The lines that meet there.
    pub between: (Source, Source),
}

/// The smallest radius of curvature of the design law's envelope and where it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinCurvature {
    /// ρ = p + d²p/dφ_b² (mm); negative where the law asks for a non-convex curve, which the
    /// half-plane intersection then cuts away (leaving a corner).
    pub radius: f64,
    /// Joint angle (radians).
    pub theta: f64,
    /// Envelope point p·n(φ_b) + (dp/dφ_b)·n′(φ_b), body frame (mm).
    pub position: Point2,
}

/// What the envelope method found besides the profile. Angles in radians, lengths in mm.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostics {
    /// E1 = ∫ max(0, p_low − p_E + r1) dθ over [0, Θ].
    pub e1: f64,
    /// Joint angles where p_low > p_E − r1 (the F cable has to bear on B).
    pub forced: Vec<JointInterval>,
    /// Joint angles where p_E − r1 > |F| (no line through F is that far from O).
    pub unreachable: Vec<JointInterval>,
    /// Joint angles where the design line's body normal is below ψ_B, so that the F cable lies
    /// on B or Arc BC whatever Arc AB is (the validator then reports F-side contact on Arc BC).
    pub blocked: Vec<JointInterval>,
    /// Joint angles where the E cable leaves from corner C.
    pub e_on_corner_c: Vec<JointInterval>,
    /// Joint angles where the E cable leaves from corner B (then the E side turns past the
    /// last segment of Arc BC, and a line through B keeps Arc AB out of its way).
    pub e_on_corner_b: Vec<JointInterval>,
    /// Largest body-frame normal of the E-side cable over the range, and ψ_B for comparison.
    pub e_max_normal: f64,
    pub psi_b: f64,
    /// Corners of Arc AB (B included), in order from B to A.
    pub corners: Vec<Kink>,
    /// Smallest radius of curvature over the step angles inside the range where the law is
    /// neither forced nor unreachable; `None` when there is no such angle.
    pub min_curvature: Option<MinCurvature>,
    /// Design lines that bound Arc AB, of the N + 1.
    pub lines_used: usize,
    /// Whether the closure `outline::close` gives keeps the outline convex and every cable line
    /// of the range clear of it: the default closure (Line DA to D = (0, −l_OC), then Arc CD) when
    /// that is, else the default cut by the cable lines' half-planes (`profile::closure`). False
    /// when neither can be had: A or C lies outside a cable line, or the turn at A or C is concave
    /// whatever the closure (with dc > 0 Arc BC leaves C turning right from Arc CD); the default
    /// closure is then kept and the validator reports it.
    pub closure_convex: bool,
}

/// Runs the method and keeps the step record, Arc AB and the diagnostics.
pub fn solve(design: &Design, options: &SolverOptions) -> Profile {
    let (mut profile, built) = build(design, options, StepRecording::Steps);
    if let Some(built) = built {
        let diagnostics = built.diagnostics(&profile);
        profile.envelope = Some(diagnostics);
    }
    profile
}

/// The profile without the diagnostics (`envelope` is `None`): the step record and Arc AB,
/// all that validation reads (`check::run` never looks at the diagnostics), so a search
/// that validates each set does not pay for the intervals' bisections and the curvature's
/// continuous tangents. Every other field is the same as `solve`'s.
pub fn solve_outline(design: &Design, options: &SolverOptions) -> Profile {
    build(design, options, StepRecording::Steps).0
}

/// Arc BC and Arc AB only, for a rotation check of the outline: the design law is sampled and
/// its lines bound Arc AB exactly as in `solve`, but it is not integrated, so `steps` is empty,
/// `summary.errors` is zero and `summary.steps_done` is 0; `summary.failure` is `solve`'s.
/// `arc_bc` and `arc_ab` are `solve`'s, bit for bit (the integration never feeds the outline).
pub fn solve_shape(design: &Design, options: &SolverOptions) -> Profile {
    build(design, options, StepRecording::None).0
}

/// Whether `build` integrates the law into the step record.
#[derive(Clone, Copy, PartialEq, Eq)]
enum StepRecording {
    Steps,
    None,
}

/// What `build` keeps for the diagnostics.
struct Built {
    law: Law,
    samples: Samples,
    bounded: chain::LineChain,
    e_max_normal: f64,
    n: usize,
}

impl Built {
    fn diagnostics(&self, profile: &Profile) -> Diagnostics {
        let (law, samples, bounded) = (&self.law, &self.samples, &self.bounded);
        Diagnostics {
            e1: samples.e1,
            forced: intervals(samples, law, |p| p.forced_by),
            unreachable: intervals(samples, law, |p| p.unreachable_by),
            blocked: intervals(samples, law, |p| p.blocked_by),
            e_on_corner_c: intervals(samples, law, |p| on(p.e.touch, Touch::CornerC)),
            e_on_corner_b: intervals(samples, law, |p| on(p.e.touch, Touch::CornerB)),
            e_max_normal: self.e_max_normal,
            psi_b: law.arc.psi_b(),
            corners: corners(bounded),
            min_curvature: min_curvature(law, samples, self.n),
            lines_used: bounded
                .lines
                .iter()
                .filter(|l| matches!(l.source, Source::Design(_)))
                .count(),
            closure_convex: super::closure::outcome(profile) != super::closure::ClosureKind::Failed,
        }
    }
}

/// The profile (diagnostics left `None`) and, when the law could be sampled, what the
/// diagnostics are computed from.
fn build(
    design: &Design,
    options: &SolverOptions,
    record: StepRecording,
) -> (Profile, Option<Built>) {
    let n = options.steps.max(1);
    let arc_bc = ArcBc::new(design, n);
    let law = Law::new(design, &arc_bc);
    let sampled = sample(design, &law, n, record).map(|mut samples| {
        let (summary, steps) = match record {
            StepRecording::Steps => integrate_steps(&law, n, &mut samples),
            StepRecording::None => (
                RunSummary {
                    failure: None,
                    errors: ErrorFigures::default(),
                    steps_done: 0,
                },
                Vec::new(),
            ),
        };
        (summary, steps, samples)
    });
    let (summary, steps, samples) = match sampled {
        Ok(run) => run,
        Err(failed) => {
            let profile = Profile {
                design: *design,
                options: *options,
                arc_bc,
                arc_ab: Vec::new(),
                steps: Vec::new(),
                summary: failed,
                envelope: None,
            };
            return (profile, None);
        }
    };
    let profile_lines = lines(&law, &samples, n, design.turn(), options.margin);
    let bounded = chain::bound(&profile_lines.lines, eps::SAME_POINT);
    let a_polar = design.span + (design.turn() + options.margin);
    let arc_ab = arc_ab(&bounded, law.arc.b(), a_polar);
    let profile = Profile {
        design: *design,
        options: *options,
        arc_bc,
        arc_ab,
        steps,
        summary,
        envelope: None,
    };
    let built = Built {
        law,
        samples,
        bounded,
        e_max_normal: profile_lines.e_max_normal,
        n,
    };
    (profile, Some(built))
}

/// Runs the design law only (no polygon): the summary with the law's error figures.
pub fn evaluate(design: &Design, options: &SolverOptions) -> RunSummary {
    let n = options.steps.max(1);
    let law = Law::new(design, &ArcBc::new(design, n));
    match sample(design, &law, n, StepRecording::Steps) {
        Ok(mut samples) => integrate_steps(&law, n, &mut samples).0,
        Err(failed) => failed,
    }
}

/// The law sampled at SUBSTEPS points per step, θ_i = i·Δθ/SUBSTEPS (step angles exactly n·Δθ).
struct Samples {
    points: Vec<LawPoint>,
    /// E1 (mm).
    e1: f64,
}

impl Samples {
    fn at_step(&self, n: usize) -> &LawPoint {
        &self.points[n * SUBSTEPS]
    }
}

fn sample_angle(i: usize, dtheta: f64) -> f64 {
    if i % SUBSTEPS == 0 {
        (i / SUBSTEPS) as f64 * dtheta
    } else {
        i as f64 * dtheta / SUBSTEPS as f64
    }
}

/// Samples the law at SUBSTEPS points per step (E1 left at 0 for `integrate_steps`). Without
/// a step record only the step points and the largest E body normal are read (`lines`), so the
/// other points are `Law::e_only_at`'s, settled by `Law::settle_e_normals`.
fn sample(
    design: &Design,
    law: &Law,
    n: usize,
    record: StepRecording,
) -> Result<Samples, RunSummary> {
    let dtheta = design.turn() / n as f64;
    let mut points = Vec::with_capacity(n * SUBSTEPS + 1);
    let mut deferred = Vec::new();
    for i in 0..=n * SUBSTEPS {
        let theta = sample_angle(i, dtheta);
        let point = if record == StepRecording::None && i % SUBSTEPS != 0 {
            law.e_only_at(theta).map(|(p, normal)| {
                deferred.push((points.len(), normal));
                p
            })
        } else {
            law.at(theta)
        };
        match point {
            Ok(p) => points.push(p),
            // Only a pin inside the hull of Arc BC and O gets here, which the spec rules out.
            Err(_) => {
                return Err(RunSummary {
                    failure: Some(Failure {
                        step: i.div_ceil(SUBSTEPS).max(1),
                        reason: FailureReason::Bounds,
                    }),
                    errors: ErrorFigures::default(),
                    steps_done: 0,
                });
            }
        }
    }
    law.settle_e_normals(&mut points, &deferred);
    Ok(Samples { points, e1: 0.0 })
}

/// Integrates the sampled law step by step, books the step record and E1.
fn integrate_steps(law: &Law, n: usize, samples: &mut Samples) -> (RunSummary, Vec<Step>) {
    let points = &samples.points;
    let mut errors = ErrorTracker::default();
    let mut steps = Vec::with_capacity(n);
    let mut e1 = 0.0;
    for step in 1..=n {
        let mut e_n = 0.0;
        for i in (step - 1) * SUBSTEPS..step * SUBSTEPS {
            let (rate, forced) = integrate(law, &points[i], &points[i + 1]);
            e_n += rate;
            e1 += forced;
        }
        errors.add(e_n);
        let at = &points[step * SUBSTEPS];
        steps.push(Step {
            n: step,
            y: LawPoint::y_intercept(at.p, at.phi),
            e_n,
            e_t: errors.e_t,
            bound: None,
            b_l: law.low_y_intercept(at),
            b_u: f64::NAN,
            l_opcp: f64::NAN,
            q_index: law.e_index(at, n),
        });
    }
    samples.e1 = e1;
    let summary = RunSummary {
        failure: None,
        errors: errors.figures(),
        steps_done: n,
    };
    (summary, steps)
}

/// ∫ over [a.θ, b.θ] of the error rate and of its forced part (both mm). The integrands are
/// smooth except where a kink function (`LawPoint::kinks`) changes sign; those roots split the
/// interval and each piece gets a Gauss rule. Where the law is free at both ends the rate is
/// zero throughout (a kink strictly between two samples is not seen).
fn integrate(law: &Law, a: &LawPoint, b: &LawPoint) -> (f64, f64) {
    if a.free() && b.free() {
        return (0.0, 0.0);
    }
    let at = |t: f64| law.at(t).ok();
    let mut cuts = vec![a.theta, b.theta];
    for k in 0..3 {
        if (a.kinks()[k] > 0.0) != (b.kinks()[k] > 0.0) {
            cuts.push(bisect(a.theta, b.theta, |t| {
                at(t).map_or(f64::NAN, |p| p.kinks()[k])
            }));
        }
    }
    cuts.sort_by(f64::total_cmp);
    let (mut rate, mut forced) = (0.0, 0.0);
    for w in cuts.windows(2) {
        let (sum, forced_sum) = gauss3(w[0], w[1], |t| {
            at(t).map_or((0.0, 0.0), |p| (p.rate, p.forced_by.max(0.0)))
        });
        rate += sum;
        forced += forced_sum;
    }
    (rate, forced)
}

/// Where `f` of the law is positive, from the samples, each end refined by bisection.
fn intervals(samples: &Samples, law: &Law, f: impl Fn(&LawPoint) -> f64) -> Vec<JointInterval> {
    let pts = &samples.points;
    let edge = |i: usize| {
        bisect(pts[i].theta, pts[i + 1].theta, |t| {
            law.at(t).map_or(f64::NAN, |p| f(&p))
        })
    };
    let mut out = Vec::new();
    let mut start = None;
    for i in 0..pts.len() {
        let inside = f(&pts[i]) > 0.0;
        match (inside, start) {
            (true, None) => start = Some(if i == 0 { pts[0].theta } else { edge(i - 1) }),
            (false, Some(s)) => {
                out.push(JointInterval {
                    start: s,
                    end: edge(i - 1),
                });
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(last)) = (start, pts.last()) {
        out.push(JointInterval {
            start: s,
            end: last.theta,
        });
    }
    out
}

/// +1 where the contact is `corner`, −1 elsewhere (a sign for `intervals`).
fn on(touch: Touch, corner: Touch) -> f64 {
    if touch == corner { 1.0 } else { -1.0 }
}

/// The lines that bound Arc AB, sorted by increasing body normal.
struct ProfileLines {
    lines: Vec<DesignLine>,
    e_max_normal: f64,
}

fn lines(law: &Law, samples: &Samples, n: usize, range: f64, margin: f64) -> ProfileLines {
    let b = law.arc.b();
    // The line of body normal angle `normal` through B: n·x = n·B.
    let through_b = |normal: f64, source| DesignLine {
        normal,
        p: Vec2::new(normal.cos(), normal.sin()).dot(&b.coords),
        source,
    };
    let psi_b = law.arc.psi_b();
    let e_max_normal = samples
        .points
        .iter()
        .map(LawPoint::e_body_normal)
        .fold(f64::NEG_INFINITY, f64::max);
    let mut lines = vec![through_b(psi_b, Source::TangentAtB)];
    let mut last = psi_b;
    let mut push = |at: &LawPoint, source| {
        let normal = at.body_normal();
        // Past ψ_B + π the half-planes would close the region (the F cable would wrap more than
        // half the pulley, only for joint ranges well past 90°): such lines are left out.
        if normal > last && normal < psi_b + HALF_TURN {
            lines.push(DesignLine {
                normal,
                p: at.p,
                source,
            });
            last = normal;
        }
    };
    let margin_lines = margin_points(law, n, range, margin);
    for (k, at) in margin_lines.iter().filter(|(k, _)| *k < 0) {
        push(at, Source::Margin(*k));
    }
    for j in 0..=n {
        push(samples.at_step(j), Source::Design(j));
    }
    for (k, at) in margin_lines.iter().filter(|(k, _)| *k > 0) {
        push(at, Source::Margin(*k));
    }
    if e_max_normal > psi_b && e_max_normal < psi_b + HALF_TURN {
        let limit = through_b(e_max_normal, Source::ELimitAtB);
        let at = lines.partition_point(|l| l.normal < limit.normal);
        match lines.get(at) {
            Some(l) if l.normal == limit.normal => {
                if limit.p < l.p {
                    lines[at] = limit;
                }
            }
            _ => lines.insert(at, limit),
        }
    }
    ProfileLines {
        lines,
        e_max_normal,
    }
}

/// The law at the margin's angles (`Source::Margin`), in order; angles where the law has no
/// tangent (a pin inside the turned pulley) are left out.
fn margin_points(law: &Law, n: usize, range: f64, margin: f64) -> Vec<(i64, LawPoint)> {
    if margin <= 0.0 {
        return Vec::new();
    }
    let count = (margin / (range / n as f64)).ceil().max(1.0) as i64;
    let step = margin / count as f64;
    let before = (1..=count).rev().map(|i| (-i, -(i as f64) * step));
    let after = (1..=count).map(|i| (n as i64 + i, range + i as f64 * step));
    before
        .chain(after)
        .filter_map(|(k, theta)| law.at(theta).ok().map(|at| (k, at)))
        .collect()
}

/// The vertices after B, ending at A on the ray at polar angle `a_polar` (see the module docs).
fn arc_ab(chain: &chain::LineChain, b: Point2, a_polar: f64) -> Vec<Point2> {
    let mut out: Vec<Point2> = Vec::with_capacity(chain.vertices.len() + 1);
    for &v in &chain.vertices {
        let previous = out.last().copied().unwrap_or(b);
        if dist(previous, v) > eps::SAME_POINT {
            out.push(v);
        }
    }
    if let Some(last_line) = chain.lines.last() {
        let end = out.last().copied().unwrap_or(b);
        let (s, c) = a_polar.sin_cos();
        let (ns, nc) = last_line.normal.sin_cos();
        let towards = nc * c + ns * s;
        if towards > 0.0 {
            let a = Point2::new(c, s) * (last_line.p / towards);
            if (a - end).dot(&last_line.direction()) > eps::SAME_POINT {
                out.push(a);
            }
        }
    }
    out
}

/// Vertices that join lines other than two consecutive design lines.
fn corners(chain: &chain::LineChain) -> Vec<Kink> {
    chain
        .lines
        .windows(2)
        .zip(&chain.vertices)
        .filter(|(w, _)| !matches!((w[0].source.sequence(), w[1].source.sequence()), (Some(i), Some(j)) if j == i + 1))
        .map(|(w, &position)| Kink {
            position,
            turn: w[1].normal - w[0].normal,
            normals: (w[0].normal, w[1].normal),
            between: (w[0].source, w[1].source),
        })
        .collect()
}

/// Finite-difference step of the curvature (radians). A method parameter, not a comparison
/// tolerance (those are `geom::eps`'s).
const CURVATURE_STEP: f64 = 1e-3;

/// ρ = p + d²p/dφ_b² of the law's envelope at the inner step angles where the law is free.
fn min_curvature(law: &Law, samples: &Samples, n: usize) -> Option<MinCurvature> {
    let mut best: Option<MinCurvature> = None;
    for j in 1..n {
        let theta = samples.at_step(j).theta;
        let h = CURVATURE_STEP;
        let (Ok(lo), Ok(mid), Ok(hi)) = (
            law.at_continuous(theta - h),
            law.at_continuous(theta),
            law.at_continuous(theta + h),
        ) else {
            continue;
        };
        if !(lo.free() && mid.free() && hi.free()) {
            continue;
        }
        let (p, phi) = (mid.p, mid.body_normal());
        let dp = (hi.p - lo.p) / (2.0 * h);
        let ddp = (hi.p - 2.0 * p + lo.p) / (h * h);
        let dphi = (hi.body_normal() - lo.body_normal()) / (2.0 * h);
        let ddphi = (hi.body_normal() - 2.0 * phi + lo.body_normal()) / (h * h);
        let slope = dp / dphi;
        let radius = p + (ddp * dphi - dp * ddphi) / dphi.powi(3);
        let (s, c) = phi.sin_cos();
        let position = Point2::new(p * c - slope * s, p * s + slope * c);
        if best.is_none_or(|b| radius < b.radius) {
            best = Some(MinCurvature {
                radius,
                theta,
                position,
            });
        }
    }
    best
}
