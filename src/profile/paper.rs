//! The reference paper's step-by-step synthesis, exactly as docs/method.md states it.
//!
//! Takes a `Design` and `SolverOptions`; gives a `Profile` (`solve`) or just its `RunSummary`
//! (`evaluate`, no allocation per step, for the search). Each step n rotates the pulley
//! clockwise by Δθ, finds the E-side contact on Arc BC, bounds and solves the new F-side contact
//! P_n on the +y axis (equation 12) and books the length error (equations 20–21).

use super::arc_bc::ArcAngles;
use super::{ArcBc, Bound, ErrorTracker, Failure, FailureReason, Profile, RunSummary, Step, eq};
use crate::geom::eps;
use crate::geom::{
    Point2, Rotation, Vec2, cross, dist, rotation_ccw, rotation_cw, signed_angle, y_intercept,
};
use crate::model::{Design, FirstConvexityPoint, SolverOptions, Unsolvable};
use std::cell::RefCell;

/// Runs the method and keeps every step and the body-frame Arc AB.
pub fn solve(design: &Design, options: &SolverOptions) -> Profile {
    let tables = StepTables::new(options.steps, design);
    let mut arc_bc = ArcBc::default();
    arc_bc.fill(design, &tables.angles);
    let mut record = Record::default();
    let summary = run(design, options, &arc_bc, &tables, &mut record);
    Profile {
        design: *design,
        options: *options,
        arc_bc,
        arc_ab: record.arc_ab,
        steps: record.steps,
        summary,
        envelope: None,
    }
}

/// Runs the method and keeps only the summary.
///
/// A search evaluates thousands of designs with one N and Θ, so the step tables and the Arc BC
/// buffer of the last call are kept per thread and reused (no allocation after the first call).
pub fn evaluate(design: &Design, options: &SolverOptions) -> RunSummary {
    WORKSPACE.with(|cell| {
        let mut slot = cell.borrow_mut();
        if !slot
            .as_ref()
            .is_some_and(|w| w.tables.fits(options.steps, design))
        {
            *slot = None;
        }
        let w = slot.get_or_insert_with(|| Workspace {
            tables: StepTables::new(options.steps, design),
            arc: ArcBc::default(),
        });
        w.arc.fill(design, &w.tables.angles);
        run(design, options, &w.arc, &w.tables, &mut ())
    })
}

/// What every run with the same N, pulley turn and Arc BC span shares.
struct StepTables {
    steps: usize,
    turn_bits: u64,
    span_bits: u64,
    /// Rotation clockwise by n·Δθ, n = 1 … N (index n − 1), and its inverse.
    cw: Vec<Rotation>,
    ccw: Vec<Rotation>,
    cos_dtheta: f64,
    sin_dtheta: f64,
    angles: ArcAngles,
}

impl StepTables {
    fn new(steps: usize, design: &Design) -> Self {
        let dtheta = design.turn() / steps as f64;
        let angle = |n: usize| n as f64 * dtheta;
        StepTables {
            steps,
            turn_bits: design.turn().to_bits(),
            span_bits: design.span.to_bits(),
            cw: (1..=steps).map(|n| rotation_cw(angle(n))).collect(),
            ccw: (1..=steps).map(|n| rotation_ccw(angle(n))).collect(),
            cos_dtheta: dtheta.cos(),
            sin_dtheta: dtheta.sin(),
            angles: ArcAngles::new(steps, design.span),
        }
    }

    fn fits(&self, steps: usize, design: &Design) -> bool {
        self.steps == steps
            && self.turn_bits == design.turn().to_bits()
            && self.span_bits == design.span.to_bits()
    }
}

struct Workspace {
    tables: StepTables,
    arc: ArcBc,
}

thread_local! {
    static WORKSPACE: RefCell<Option<Workspace>> = const { RefCell::new(None) };
}

/// Receives each finished step and its new body-frame profile point.
trait Sink {
    fn push(&mut self, step: Step, body_point: Point2);
}

impl Sink for () {
    fn push(&mut self, _: Step, _: Point2) {}
}

#[derive(Default)]
struct Record {
    steps: Vec<Step>,
    arc_ab: Vec<Point2>,
}

impl Sink for Record {
    fn push(&mut self, step: Step, body_point: Point2) {
        self.steps.push(step);
        self.arc_ab.push(body_point);
    }
}

/// The E-side contact: index j on Arc BC and |Q E| of its point Q in the fixed frame.
#[derive(Clone, Copy)]
struct EContact {
    j: usize,
    to_e: f64,
}

impl EContact {
    fn new(j: usize, q: Point2, e: Point2) -> Self {
        EContact {
            j,
            to_e: dist(q, e),
        }
    }
}

/// Right-hand tangent point seen from E on Arc BC rotated by `rot` (step 1 of
/// docs/method.md#one-step).
/// Starts at `from` and walks towards B while the signed angle against E→O strictly falls;
/// the index moves monotonically, so this finds the global minimum of the full scan.
fn e_contact(arc: &ArcBc, e: Point2, rot: &Rotation, from: usize) -> EContact {
    let to_o = Point2::origin() - e;
    let seen = |j: usize| rot * arc.points[j] - e;
    let mut j = from;
    let mut best = seen(j);
    while j < arc.last() {
        let next = seen(j + 1);
        if !smaller_angle(to_o, next, best) {
            break;
        }
        j += 1;
        best = next;
    }
    EContact::new(j, rot * arc.points[j], e)
}

/// signed_angle(to_o, a) < signed_angle(to_o, b), without atan2 where it is not needed.
///
/// When both directions lie within 90° of `to_o` (always so when E is outside the circle of
/// Arc BC's largest radius) the angles differ by less than π and their order is the sign of
/// b × a; otherwise the angles are compared.
fn smaller_angle(to_o: Vec2, a: Vec2, b: Vec2) -> bool {
    if to_o.dot(&a) > 0.0 && to_o.dot(&b) > 0.0 {
        cross(b, a) < 0.0
    } else {
        signed_angle(to_o, a) < signed_angle(to_o, b)
    }
}

/// The last two body-frame profile points (F side); `before` is absent with `none`.
#[derive(Clone, Copy)]
struct FTail {
    before: Option<Point2>,
    last: Point2,
}

fn initial_tail(arc: &ArcBc, choice: FirstConvexityPoint) -> FTail {
    let n = arc.last();
    let before = match choice {
        FirstConvexityPoint::Arc2 => Some(arc.points[n.saturating_sub(2)]),
        FirstConvexityPoint::Arc1 => Some(arc.points[n - 1]),
        FirstConvexityPoint::None => None,
    };
    FTail {
        before,
        last: arc.b(),
    }
}

/// The bounds of step 4 (eq. 15–19).
struct Bounds {
    b_l: f64,
    b_u: f64,
    l_opcp: f64,
}

impl Bounds {
    fn upper(&self) -> f64 {
        self.b_u.min(self.l_opcp)
    }

    /// b_l ≤ min(b_u, l_OPcp); a NaN bound is never admissible.
    fn admissible(&self) -> bool {
        matches!(
            self.b_l.partial_cmp(&self.upper()),
            Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
        )
    }
}

fn bounds(f: Point2, p1: Point2, p2: Option<Point2>, y_prev: f64, t: &StepTables) -> Bounds {
    let b_u = p2
        .and_then(|p2| y_intercept(p1, p2))
        .unwrap_or(f64::INFINITY);
    let b_l = y_intercept(f, p1).unwrap_or(f64::INFINITY);
    Bounds {
        b_l,
        b_u,
        l_opcp: eq::l_opcp(f, y_prev, t.cos_dtheta, t.sin_dtheta),
    }
}

/// The upper root of equation 12, or ∞ when it certainly lies above `upper`.
///
/// The left side of equation 12 grows with y above b_l ≤ `upper`, so a root above `upper` shows
/// in its value at `upper`: below T there. With a margin of `eps::SAME_LENGTH` the root then
/// lies above `upper` by far more than the rounding of `eq::ellipse_axis_root`, so the step
/// clamps to `upper` exactly as it would with the root, and the Newton polish is saved (about
/// half of all steps end on the upper bound).
fn upper_root(f: Point2, p: Point2, target: f64, upper: f64) -> Option<f64> {
    if target >= dist(f, p) && eq::cable_via_axis(f, p, upper) < target - eps::SAME_LENGTH {
        return Some(f64::INFINITY);
    }
    eq::ellipse_axis_root(f, p, target)
}

/// The step loop (docs/method.md#one-step).
///
/// `tables` must have been made for `options.steps` and `design`, and `arc` at its angles.
fn run(
    design: &Design,
    options: &SolverOptions,
    arc: &ArcBc,
    tables: &StepTables,
    sink: &mut impl Sink,
) -> RunSummary {
    let n_steps = options.steps;
    let dtheta = design.turn() / n_steps as f64;
    let dl_i1 = design.rate() * dtheta;
    let (f, e) = (design.f, design.e);
    let mut contact = EContact::new(0, arc.c(), e);
    let mut tail = initial_tail(arc, options.first_convexity_point);
    let mut y_prev = arc.b().y;
    // |F P_{n−1}|, carried from the step before.
    let mut f_to_prev = dist(f, Point2::new(0.0, y_prev));
    let mut errors = ErrorTracker::default();
    for n in 1..=n_steps {
        let rot = tables.cw[n - 1];
        // E side, eq. 10–11.
        let next = e_contact(arc, e, &rot, contact.j);
        let dl_d = arc.cumulative[next.j] - arc.cumulative[contact.j];
        let dl_i3 = next.to_e - contact.to_e;
        contact = next;
        // F side, bounds (eq. 15–19).
        let p1 = rot * tail.last;
        let p2 = tail.before.map(|p| rot * p);
        let b = bounds(f, p1, p2, y_prev, tables);
        let fail = |reason| RunSummary {
            failure: Some(Failure { step: n, reason }),
            errors: errors.figures(),
            steps_done: n - 1,
        };
        if !b.admissible() {
            return fail(FailureReason::Bounds);
        }
        // Equation 12, upper root; clamp or fail when there is none.
        let target = f_to_prev - dl_i1 - dl_i3 + dl_d;
        let (y, bound) = match (upper_root(f, p1, target, b.upper()), options.unsolvable) {
            (Some(y), _) if y > b.upper() => (b.upper(), Some(Bound::Upper)),
            (Some(y), _) if y < b.b_l => (b.b_l, Some(Bound::Lower)),
            (Some(y), _) => (y, None),
            (None, Unsolvable::Clamp) => (b.b_l, Some(Bound::Lower)),
            (None, Unsolvable::Fail) => return fail(FailureReason::Unsolvable),
        };
        // Eq. 7 and 20–21.
        let p_n = Point2::new(0.0, y);
        let f_to_n = dist(f, p_n);
        let dl_i2 = f_to_n + dist(p_n, p1) - f_to_prev;
        let e_n = dl_i1 + dl_i2 + dl_i3 - dl_d;
        errors.add(e_n);
        // Eq. 14: back to the body frame.
        let body = tables.ccw[n - 1] * p_n;
        sink.push(
            Step {
                n,
                y,
                e_n,
                e_t: errors.e_t,
                bound,
                b_l: b.b_l,
                b_u: b.b_u,
                l_opcp: b.l_opcp,
                q_index: contact.j,
            },
            body,
        );
        tail = FTail {
            before: Some(tail.last),
            last: body,
        };
        y_prev = y;
        f_to_prev = f_to_n;
    }
    RunSummary {
        failure: None,
        errors: errors.figures(),
        steps_done: n_steps,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    fn options(steps: usize) -> SolverOptions {
        SolverOptions {
            steps,
            ..SolverOptions::default()
        }
    }

    /// The reference table (docs/method.md#reference-figures).
    #[test]
    fn paper_optimum_reference_table() {
        for (n, e_peak, y1, yn) in [
            (90, 0.136879149, 27.618545429, 14.894764556),
            (450, 0.113497387, 27.843898558, 14.895395845),
        ] {
            let p = solve(&Design::paper_optimum(), &options(n));
            assert!(p.satisfied(), "N = {n}: {:?}", p.summary.failure);
            assert_near!(p.summary.errors.e_peak, e_peak, 1e-6);
            assert_near!(p.steps[0].y, y1, 1e-6);
            assert_near!(p.steps[n - 1].y, yn, 1e-6);
            assert_eq!(p.arc_ab.len(), n);
        }
    }

    /// The per-thread workspace follows changes of N and Θ.
    #[test]
    fn evaluate_reuses_its_workspace_correctly() {
        let d = Design::paper_optimum();
        let wide = Design {
            range: 120f64.to_radians(),
            ..d
        };
        let fresh = |d: &Design, n: usize| {
            let arc = ArcBc::new(d, n);
            run(d, &options(n), &arc, &StepTables::new(n, d), &mut ())
        };
        for (design, n) in [(d, 90), (d, 450), (wide, 90), (d, 90), (wide, 90)] {
            assert_eq!(evaluate(&design, &options(n)), fresh(&design, n));
        }
    }

    #[test]
    fn steep_radius_law_fails_by_bounds_at_step_1() {
        let design = Design {
            dc: -0.2,
            ..Design::paper_optimum()
        };
        let s = evaluate(&design, &options(90));
        assert_eq!(
            s.failure,
            Some(Failure {
                step: 1,
                reason: FailureReason::Bounds
            })
        );
    }

    /// A circular Arc BC is solved to the end, and the search's `evaluate` gives the figures of
    /// `solve`; their value is checked against the closed form of the running error in
    /// tests/it/method_identity.rs (circle_arc_bc_error_from_the_closed_form).
    #[test]
    fn circle_arc_bc() {
        let design = Design {
            dc: 0.0,
            ..Design::paper_optimum()
        };
        let s = evaluate(&design, &options(90));
        assert!(s.satisfied());
        assert_eq!(s, solve(&design, &options(90)).summary);
    }

    #[test]
    fn evaluate_agrees_with_solve() {
        let p = solve(&Design::paper_optimum(), &options(90));
        let s = evaluate(&Design::paper_optimum(), &options(90));
        assert_eq!(p.summary, s);
        assert_near!(p.steps.last().expect("steps").e_t, s.errors.e_final, 0.0);
    }

    /// The incremental tangent search finds the same index as a full scan of the arc.
    #[test]
    fn incremental_e_contact_matches_full_scan() {
        for (ex, ey, l_oc, dc) in [
            (36.0, -20.0, 36.0, -0.09),
            (40.0, -10.0, 40.0, -0.15),
            (20.0, -40.0, 20.0, 0.0),
            (30.0, -30.0, 34.0, -0.05),
        ] {
            let design = Design {
                e: Point2::new(ex, ey),
                l_oc,
                dc,
                ..Design::paper_optimum()
            };
            let p = solve(&design, &options(90));
            let to_o = Point2::origin() - design.e;
            for step in &p.steps {
                let rot = rotation_cw(step.n as f64 * p.step_angle());
                let angles: Vec<f64> = p
                    .arc_bc
                    .points
                    .iter()
                    .map(|&r| signed_angle(to_o, rot * r - design.e))
                    .collect();
                let min = angles.iter().cloned().fold(f64::INFINITY, f64::min);
                let full = angles.iter().position(|&a| a == min).expect("non-empty");
                assert_eq!(step.q_index, full, "step {} of {design:?}", step.n);
            }
        }
    }
}
