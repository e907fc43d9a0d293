//! The closure of an outline that is not the paper's: the part from A back to C that no cable
//! may touch (docs/method.md#closing-the-outline).
//!
//! Takes a solved `Profile`; gives a `Closure`: the vertices from A to C, each edge straight or
//! an arc of the circle about O of radius l_OC. Arc BC and Arc AB are never changed.
//!
//! **The cable lines.** The free F and E cable lines at the solver's N + 1 step angles, laid in
//! the body frame on the hull of Arc BC and Arc AB by the cable model's own rule (`cable::lay`,
//! round guides included). Each holds the pulley in a half-plane (`geom::HalfPlane`).
//!
//! **The rule.** The default closure (Line DA from A to D = (0, −l_OC), then Arc CD about O
//! from D to C) is kept, exactly, when it turns the outline left at A, D and C and lies inside
//! every cable line. Otherwise the closure is the boundary, from A to C, of the default closed
//! outline cut by every cable half-plane and made convex: each cut leaves a straight edge along
//! the cable line, a concave vertex next to an arc is replaced by the tangent to the circle
//! (a concave vertex between straight edges is dropped), and what survives of Arc CD stays a
//! true arc. A cut edge that starts at A (or ends at C) lies on a cable line through A (C); the
//! vertex after A (before C) is moved along the closure until it is `GAP` inside every cable
//! line through A (C), so that at the end of the range the cable touches A, not the closure. Cuts only remove material and the
//! tangents only add it where the outline was concave, so the closure lies inside the default
//! outline's hull. `None` when A or C lies outside a cable line or the turn at A or C cannot be
//! made convex by the closure (Arc AB or Arc BC would have to change); `outline::close` then keeps
//! the default and the validator reports it.

use super::Profile;
use crate::cable::lay::{FixedPin, Laid, lay_all};
use crate::geom::HalfPlane;
use crate::geom::eps;
use crate::geom::hull::Hull;
use crate::geom::{Point2, Vec2, angle_of, cross, dist};
use std::f64::consts::TAU;

/// How far inside a cable line the closure is moved where a cut edge would lie on the line
/// that touches A or C (mm).
pub const GAP: f64 = 0.01;

/// A free cable line in the body frame as the half-plane that holds the pulley: the line
/// through `at` with direction angle `psi`, the pulley on its right (the normal on the left of
/// the cable's travel).
fn cable_line(at: Point2, psi: f64) -> HalfPlane {
    HalfPlane::through(at, Vec2::new(-psi.sin(), psi.cos()))
}

/// The F and E cable lines at the solver's step angles, laid on the hull of Arc BC and Arc AB.
/// Angles where the cable does not wrap give no line.
pub fn cable_lines(profile: &Profile) -> Vec<HalfPlane> {
    let mut contact = profile.arc_bc.points.clone();
    contact.extend_from_slice(&profile.arc_ab);
    let hull = Hull::new(&contact);
    let design = &profile.design;
    let (f, e) = FixedPin::pair(design);
    let n = profile.options.steps.max(1);
    let dtheta = design.turn() / n as f64;
    let mut lines = Vec::with_capacity(2 * (n + 1));
    for (_, lay) in lay_all(&hull, &f, &e, (0..=n).map(|j| j as f64 * dtheta)) {
        if let Laid::Wrapped(w) = lay {
            lines.push(cable_line(hull.points[w.f], w.psi_f()));
            lines.push(cable_line(hull.points[w.e], w.psi_e()));
        }
    }
    lines
}

/// One vertex of the closure and the edge that leaves it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    /// Body frame (mm).
    pub at: Point2,
    /// Whether the edge to the next vertex is a counter-clockwise arc about O of radius l_OC
    /// (both ends on the circle); otherwise it is straight.
    pub arc: bool,
}

/// The closure from A (first node) to C (last node).
#[derive(Clone, Debug, PartialEq)]
pub struct Closure {
    pub nodes: Vec<Node>,
    /// Radius of the closing circle about O (l_OC).
    pub radius: f64,
}

/// What the closure of `profile` is (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub enum ClosureKind {
    /// The default closure is convex and clear of every cable line.
    Default,
    /// The default closure cut by the cable lines and made convex.
    Cut(Closure),
    /// Neither: A or C is outside a cable line, or a turn at A or C stays concave.
    Failed,
}

/// The closure of `profile` for a method other than the paper's.
pub fn outcome(profile: &Profile) -> ClosureKind {
    let Some(default) = default_closure(profile) else {
        return ClosureKind::Failed;
    };
    let lines = cable_lines(profile);
    let ends = end_directions(profile);
    if default.is_convex(ends) && lines.iter().all(|l| default.inside(l)) {
        return ClosureKind::Default;
    }
    match cut_closure(default, &lines, ends) {
        Some(closure) => ClosureKind::Cut(closure),
        None => ClosureKind::Failed,
    }
}

/// A → D = (0, −l_OC) → C with Arc CD from D; `None` for a degenerate Arc BC.
fn default_closure(profile: &Profile) -> Option<Closure> {
    let l_oc = profile.design.l_oc;
    let a = *profile.arc_ab.last().unwrap_or(&profile.arc_bc.b());
    let c = *profile.arc_bc.points.first()?;
    let node = |at, arc| Node { at, arc };
    Some(Closure {
        nodes: vec![
            node(a, false),
            node(Point2::new(0.0, -l_oc), true),
            node(c, false),
        ],
        radius: l_oc,
    })
}

/// Unit directions of the outline arriving at A (the last edge of Arc AB, or of Arc BC when
/// Arc AB is empty) and leaving C (the first edge of Arc BC).
fn end_directions(profile: &Profile) -> (Vec2, Vec2) {
    let mut cable: Vec<Point2> = profile.arc_bc.points.clone();
    cable.extend_from_slice(&profile.arc_ab);
    let unit = |v: Vec2| v / v.norm();
    let k = cable.len();
    (
        unit(cable[k - 1] - cable[k.saturating_sub(2)]),
        unit(cable[1.min(k - 1)] - cable[0]),
    )
}

/// Cuts `default` by every line, makes it convex and moves the ends off the lines at A and C.
fn cut_closure(default: Closure, lines: &[HalfPlane], ends: (Vec2, Vec2)) -> Option<Closure> {
    let mut closure = default;
    for line in lines {
        if !closure.inside(line) {
            closure = closure.clip(line)?;
        }
    }
    closure.convexify(ends)?;
    closure.clear_end(lines, true);
    closure.clear_end(lines, false);
    closure.merge();
    closure.is_convex(ends).then_some(closure)
}

impl Closure {
    fn last(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Sweep (radians, in [0, 2π)) of the arc from polar angle of `from` to that of `to`.
    fn sweep(from: Point2, to: Point2) -> f64 {
        (angle_of(to.coords) - angle_of(from.coords)).rem_euclid(TAU)
    }

    /// The point of the closing circle at polar angle `phi`.
    fn on_circle(&self, phi: f64) -> Point2 {
        Point2::new(phi.cos(), phi.sin()) * self.radius
    }

    /// The counter-clockwise tangent of the circle at `q`.
    fn arc_tangent(q: Point2) -> Vec2 {
        let t = Vec2::new(-q.y, q.x);
        t / t.norm()
    }

    /// Unit directions of edge `i` at its start and at its end.
    fn edge_directions(&self, i: usize) -> (Vec2, Vec2) {
        let (u, w) = (self.nodes[i].at, self.nodes[i + 1].at);
        if self.nodes[i].arc {
            (Self::arc_tangent(u), Self::arc_tangent(w))
        } else {
            let d = (w - u) / dist(u, w).max(f64::MIN_POSITIVE);
            (d, d)
        }
    }

    /// Sine of the turn at node `i` (> 0 left); A and C take their outline neighbours' edges.
    fn turn(&self, i: usize, ends: (Vec2, Vec2)) -> f64 {
        let arriving = if i == 0 {
            ends.0
        } else {
            self.edge_directions(i - 1).1
        };
        let leaving = if i == self.last() {
            ends.1
        } else {
            self.edge_directions(i).0
        };
        cross(arriving, leaving)
    }

    /// Whether every turn from A to C is a left one (or straight).
    fn is_convex(&self, ends: (Vec2, Vec2)) -> bool {
        (0..=self.last()).all(|i| self.turn(i, ends) >= -eps::ANGLE_TIE)
    }

    /// Where on arc edge `i` (as a sweep from its start) the circle is outside `line`: up to two
    /// open intervals of the sweep, in order. Only where it is more than `eps::TOUCH` outside
    /// counts; the intervals' ends are where the circle crosses the line itself.
    fn arc_outside(&self, i: usize, line: &HalfPlane) -> Vec<(f64, f64)> {
        if line.offset >= self.radius - eps::TOUCH {
            return Vec::new();
        }
        let (u, w) = (self.nodes[i].at, self.nodes[i + 1].at);
        let sweep = Self::sweep(u, w);
        let half = |p: f64| (p / self.radius).max(-1.0).acos();
        let (beyond, exact) = (half(line.offset + eps::TOUCH), half(line.offset));
        let centre = (angle_of(line.normal) - angle_of(u.coords)).rem_euclid(TAU);
        let mut out: Vec<(f64, f64)> = [centre - TAU, centre, centre + TAU]
            .iter()
            .filter(|&&c| (c + beyond).min(sweep) > (c - beyond).max(0.0))
            .map(|&c| ((c - exact).max(0.0), (c + exact).min(sweep)))
            .collect();
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }

    /// Whether the whole closure lies inside `line`.
    fn inside(&self, line: &HalfPlane) -> bool {
        self.nodes.iter().all(|n| line.slack(n.at) >= -eps::TOUCH)
            && (0..self.last()).all(|i| !self.nodes[i].arc || self.arc_outside(i, line).is_empty())
    }

    /// The closure with the parts outside `line` replaced by edges along it. `None` when A or C
    /// is outside.
    fn clip(&self, line: &HalfPlane) -> Option<Closure> {
        let last = self.last();
        if line.slack(self.nodes[0].at) < -eps::TOUCH
            || line.slack(self.nodes[last].at) < -eps::TOUCH
        {
            return None;
        }
        let mut out = vec![self.nodes[0]];
        for i in 0..last {
            let (u, w) = (self.nodes[i], self.nodes[i + 1]);
            // Exits and entries along the edge, in order: (point, entering).
            let mut events: Vec<(Point2, bool)> = Vec::new();
            if u.arc {
                let start = angle_of(u.at.coords);
                for (a, b) in self.arc_outside(i, line) {
                    let sweep = Self::sweep(u.at, w.at);
                    if a > 0.0 {
                        events.push((self.on_circle(start + a), false));
                    }
                    if b < sweep {
                        events.push((self.on_circle(start + b), true));
                    }
                }
            } else {
                let (su, sw) = (line.slack(u.at), line.slack(w.at));
                if (su >= -eps::TOUCH) != (sw >= -eps::TOUCH) {
                    let t = (su / (su - sw)).clamp(0.0, 1.0);
                    events.push((u.at + (w.at - u.at) * t, sw >= -eps::TOUCH));
                }
            }
            for (at, entering) in events {
                out.push(Node {
                    at,
                    arc: entering && u.arc,
                });
            }
            if line.slack(w.at) >= -eps::TOUCH {
                out.push(w);
            }
        }
        let mut closure = Closure {
            nodes: out,
            radius: self.radius,
        };
        closure.merge();
        Some(closure)
    }

    /// Replaces concave vertices between A and C (see the module docs); `None` when A or C
    /// itself stays concave.
    fn convexify(&mut self, ends: (Vec2, Vec2)) -> Option<()> {
        for _ in 0..4 * self.nodes.len() + 4 {
            let Some(i) = (0..=self.last()).find(|&i| self.turn(i, ends) < -eps::ANGLE_TIE) else {
                return Some(());
            };
            if i == 0 || i == self.last() {
                return None;
            }
            self.fix(i);
            self.merge();
        }
        None
    }

    /// Makes the concave vertex `i` (not an end) convex.
    fn fix(&mut self, i: usize) {
        let (before, after) = (self.nodes[i - 1].arc, self.nodes[i].arc);
        match (before, after) {
            // Straight into the arc: the tangent from the previous vertex to the circle.
            (false, true) => {
                let (p, end) = (self.nodes[i - 1].at, self.nodes[i + 1].at);
                match self.tangent(p, 1.0) {
                    Some(t) if Self::sweep(t, end) < Self::sweep(self.nodes[i].at, end) => {
                        self.nodes[i] = Node { at: t, arc: true };
                    }
                    _ => self.drop_node(i),
                }
            }
            // Off the arc into a straight edge: the tangent from the next vertex to the circle.
            (true, false) => {
                let (start, q) = (self.nodes[i - 1].at, self.nodes[i + 1].at);
                match self.tangent(q, -1.0) {
                    Some(t) if Self::sweep(start, t) < Self::sweep(start, self.nodes[i].at) => {
                        self.nodes[i] = Node { at: t, arc: false };
                    }
                    _ => self.drop_node(i),
                }
            }
            _ => self.drop_node(i),
        }
    }

    /// Removes node `i`: the edge from node i − 1 then runs straight to node i + 1, unless both
    /// edges were arcs.
    fn drop_node(&mut self, i: usize) {
        let both_arcs = self.nodes[i - 1].arc && self.nodes[i].arc;
        self.nodes[i - 1].arc = both_arcs;
        self.nodes.remove(i);
    }

    /// The tangent point on the circle of the line from `p`: `side` +1 for the line that goes
    /// on counter-clockwise round the circle after it, −1 for the one that comes off it.
    /// `None` when `p` is not outside the circle.
    fn tangent(&self, p: Point2, side: f64) -> Option<Point2> {
        let r = p.coords.norm();
        if r <= self.radius {
            return None;
        }
        Some(self.on_circle(angle_of(p.coords) + side * (self.radius / r).acos()))
    }

    /// Moves the vertex after A (`at_a`) or before C until it is `GAP` inside every cable line
    /// through A (C): along the next (previous) edge, or dropping the vertex when the edge does
    /// not get that far.
    fn clear_end(&mut self, lines: &[HalfPlane], at_a: bool) {
        for _ in 0..4 * self.nodes.len() + 4 {
            let last = self.last();
            if last < 2 {
                return;
            }
            let (end, k) = if at_a { (0, 1) } else { (last, last - 1) };
            let (e, v) = (self.nodes[end].at, self.nodes[k].at);
            let worst = lines
                .iter()
                .filter(|l| l.slack(e).abs() <= eps::PASSES_THROUGH)
                .min_by(|a, b| a.slack(v).total_cmp(&b.slack(v)));
            let Some(&line) = worst else {
                return;
            };
            if line.slack(v) >= GAP - eps::PASSES_THROUGH {
                return;
            }
            // The edge along which the vertex moves: k → k + 1 from A, k − 1 → k to C.
            let edge = if at_a { k } else { k - 1 };
            match self.gap_point(edge, &line, at_a) {
                Some(at) => {
                    self.nodes[k].at = at;
                    if !at_a {
                        self.nodes[k].arc = false;
                    }
                }
                None => self.drop_node(k),
            }
        }
    }

    /// The point of edge `i` that is `GAP` inside `line`, nearest its start (`from_start`) or
    /// its end; `None` when the edge is nowhere that far inside.
    fn gap_point(&self, i: usize, line: &HalfPlane, from_start: bool) -> Option<Point2> {
        let (u, w) = (self.nodes[i].at, self.nodes[i + 1].at);
        let target = line.offset - GAP;
        if self.nodes[i].arc {
            if target <= -self.radius || target >= self.radius {
                return None;
            }
            let half = (target / self.radius).acos();
            let normal = angle_of(line.normal);
            // Inside the line past the cut point: beyond φ_n + half going on from the start,
            // before φ_n − half coming back from the end.
            let phi = if from_start {
                normal + half
            } else {
                normal - half
            };
            let sweep = Self::sweep(u, w);
            let s = Self::sweep(u, self.on_circle(phi));
            (s > 0.0 && s < sweep).then(|| self.on_circle(phi))
        } else {
            let (su, sw) = (line.slack(u), line.slack(w));
            let (near, far, s_near, s_far) = if from_start {
                (u, w, su, sw)
            } else {
                (w, u, sw, su)
            };
            if s_far <= GAP || s_far <= s_near {
                return None;
            }
            let t = ((GAP - s_near) / (s_far - s_near)).clamp(0.0, 1.0);
            Some(near + (far - near) * t)
        }
    }

    /// Merges vertices closer than `eps::SAME_POINT`, keeping A and C.
    fn merge(&mut self) {
        let mut i = 0;
        while i + 1 < self.nodes.len() {
            if dist(self.nodes[i].at, self.nodes[i + 1].at) > eps::SAME_POINT {
                i += 1;
                continue;
            }
            if i + 1 == self.last() {
                // Keep C: the vertex before it goes, its edge type with it.
                if i == 0 {
                    return;
                }
                self.nodes.remove(i);
            } else {
                let next = self.nodes[i + 1];
                self.nodes[i].arc = next.arc;
                self.nodes.remove(i + 1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    fn solve(config: &str) -> Profile {
        let spec = crate::spec::load(std::path::Path::new(config)).expect("the config loads");
        crate::profile::solve(&spec.design, &spec.solver)
    }

    fn node(x: f64, y: f64, arc: bool) -> Node {
        Node {
            at: Point2::new(x, y),
            arc,
        }
    }

    /// A line cuts the corner of a straight edge and the start of an arc: the edge ends on the
    /// line, a straight edge runs along it and the arc starts again where the circle re-enters.
    #[test]
    fn clip_cuts_a_segment_and_an_arc() {
        let closure = Closure {
            nodes: vec![
                node(-2.0, 0.0, false),
                node(0.0, -1.0, true),
                node(1.0, 0.0, false),
            ],
            radius: 1.0,
        };
        // y ≥ −0.5: normal (0, −1), offset 0.5.
        let line = HalfPlane {
            normal: Vec2::new(0.0, -1.0),
            offset: 0.5,
        };
        let cut = closure.clip(&line).expect("A and C are inside");
        let at: Vec<(f64, f64, bool)> = cut.nodes.iter().map(|n| (n.at.x, n.at.y, n.arc)).collect();
        assert_eq!(at.len(), 4, "{at:?}");
        // The segment (−2, 0) → (0, −1) crosses y = −0.5 half way; the circle re-enters at 330°.
        assert_near!(at[1].0, -1.0, 1e-12);
        assert_near!(at[1].1, -0.5, 1e-12);
        assert!(!at[1].2);
        assert_near!(at[2].0, 0.75f64.sqrt(), 1e-12);
        assert_near!(at[2].1, -0.5, 1e-12);
        assert!(at[2].2);
        assert!(cut.inside(&line));
        // A line that cuts A off cannot be met by a closure.
        let below = HalfPlane {
            normal: Vec2::new(-1.0, 0.0),
            offset: 1.0,
        };
        assert_eq!(closure.clip(&below), None);
    }

    /// A concave vertex where a straight edge meets the arc goes to the tangent point.
    #[test]
    fn concave_joint_goes_to_the_tangent() {
        // From (−2, −2), outside the unit circle, straight to (0, −1), then round to (1, 0).
        let mut closure = Closure {
            nodes: vec![
                node(-2.0, -2.0, false),
                node(0.0, -1.0, true),
                node(1.0, 0.0, false),
            ],
            radius: 1.0,
        };
        let ends = (Vec2::new(0.0, -1.0), Vec2::new(0.0, 1.0));
        assert!(!closure.is_convex(ends));
        closure.convexify(ends).expect("convex");
        let t = closure.nodes[1].at;
        assert_near!(t.coords.norm(), 1.0, 1e-12);
        // The edge from (−2, −2) is tangent at t: perpendicular to the radius.
        assert_near!((t - closure.nodes[0].at).dot(&t.coords), 0.0, 1e-12);
        assert!(closure.is_convex(ends));
    }

    /// The designs whose default closure is convex and clear keep it: the envelope method on
    /// the paper's pins, and pin F at (−40, 0), l_oc 39, dc −0.05, Ey −40 with point pins and
    /// with 3 mm posts (both found by envelope searches with the default closure).
    #[test]
    fn clear_default_closures_are_kept() {
        assert_eq!(
            outcome(&solve("configs/envelope-paper-pins.yaml")),
            ClosureKind::Default
        );
        let spec = crate::spec::load(std::path::Path::new("configs/envelope-optimal.yaml"))
            .expect("the config loads");
        let mut design = spec.design;
        design.f = Point2::new(-40.0, 0.0);
        design.e = Point2::new(39.0, -40.0);
        design.l_oc = 39.0;
        design.dc = -0.05;
        let point = crate::profile::solve(&design, &spec.solver);
        assert_eq!(outcome(&point), ClosureKind::Default);
        let posts = crate::spec::load(std::path::Path::new("configs/posts-optimal.yaml"))
            .expect("the config loads");
        let mut design = posts.design;
        design.f = Point2::new(-45.0, 0.0);
        design.e = Point2::new(40.0, -40.0);
        design.l_oc = 40.0;
        design.dc = -0.05;
        let guided = crate::profile::solve(&design, &posts.solver);
        assert_eq!(outcome(&guided), ClosureKind::Default);
    }

    /// Two concentric arcs: the F cable's lines at the end of the range cut D off; the closure is
    /// A, then the point of Arc CD `GAP` inside every cable line through A, then the arc to C.
    #[test]
    fn concentric_closure_leaves_a_along_the_last_line() {
        let p = solve("configs/concentric.yaml");
        let ClosureKind::Cut(cut) = outcome(&p) else {
            panic!("the default closure is cut");
        };
        assert_eq!(cut.nodes.len(), 3, "{:?}", cut.nodes);
        let (a, d, c) = (cut.nodes[0], cut.nodes[1], cut.nodes[2]);
        assert!(!a.arc && d.arc);
        assert_eq!(a.at, *p.arc_ab.last().expect("A"));
        assert_eq!(c.at, p.arc_bc.c());
        assert_near!(d.at.coords.norm(), p.design.l_oc, 1e-9);
        let lines = cable_lines(&p);
        let nearest = lines
            .iter()
            .filter(|l| l.slack(a.at).abs() < eps::PASSES_THROUGH)
            .map(|l| l.slack(d.at))
            .fold(f64::INFINITY, f64::min);
        assert_near!(nearest, GAP, 1e-9);
        assert!(lines.iter().all(|l| cut.inside(l)));
    }
}
