//! A shell's edges as polylines of points on them, and the box of those points.
//!
//! Takes a `Shell`; gives `EdgeSamples`: every edge's points from its start to its end in one
//! list, with the segments between neighbours. A line gives its two ends; a circle's arc its
//! points at chords within `ARC_SAGITTA` and its extreme points along each axis (so the box of
//! an arc is exact); a polyline its points; a cubic row the curve at `SPAN_SAMPLES` parameters
//! per knot span (`geom::bspline::weights`, Cox–de Boor). Faces are bounded by their edges, so
//! the box of the points is the solid's (exact for lines and arcs, the B-splines' to their
//! sampling).

use crate::geom::bspline::weights;
use crate::geom::{chord_count, wrap_tau};
use crate::solid::brep::{Curve, Shell, ShellEdge, SplineRow};
use crate::solid::mesh::Point3;
use nalgebra::Vector3;
use std::f64::consts::{PI, TAU};

/// Points per knot span of a cubic row.
pub const SPAN_SAMPLES: usize = 32;

/// Largest distance (mm) of a circle's chord from its arc.
pub const ARC_SAGITTA: f64 = 1e-5;

/// The sampled edges of a shell.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EdgeSamples {
    /// Points on the edges (mm).
    pub points: Vec<Point3>,
    /// Pairs of neighbouring points of one edge (indices into `points`).
    pub segments: Vec<[u32; 2]>,
}

impl EdgeSamples {
    /// The samples of every edge of `shell`.
    pub fn of(shell: &Shell) -> EdgeSamples {
        let mut out = EdgeSamples::default();
        for edge in &shell.edges {
            let points = edge_points(shell, edge);
            let base = out.points.len() as u32;
            out.segments
                .extend((1..points.len() as u32).map(|k| [base + k - 1, base + k]));
            out.points.extend(points);
        }
        out
    }

    /// The smallest and largest coordinates of the points, None without points.
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        let first = self.points.first()?;
        let (mut lo, mut hi) = ([first.x, first.y, first.z], [first.x, first.y, first.z]);
        for p in &self.points {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        Some((lo, hi))
    }
}

/// The points of `edge` from its start to its end.
fn edge_points(shell: &Shell, edge: &ShellEdge) -> Vec<Point3> {
    let (a, b) = (
        shell.vertices[edge.start as usize],
        shell.vertices[edge.end as usize],
    );
    match &edge.curve {
        Curve::Line => vec![a, b],
        Curve::Polyline(points) => points.clone(),
        Curve::Spline(r) => row_points(&shell.rows[*r]),
        Curve::Circle {
            centre,
            axis,
            radius,
        } => arc_points(*centre, *axis, *radius, (a, b), edge.start == edge.end),
    }
}

/// The arc about `centre` (plane normal `axis`) counter-clockwise from `ends.0` to `ends.1`
/// (a whole turn when `whole`), at the chord parameters and the extremes along x, y and z.
fn arc_points(
    centre: Point3,
    axis: Vector3<f64>,
    radius: f64,
    ends: (Point3, Point3),
    whole: bool,
) -> Vec<Point3> {
    let axis = axis.normalize();
    let out_of_plane = |p: Point3| {
        let d = p - centre;
        d - axis * axis.dot(&d)
    };
    let u = out_of_plane(ends.0);
    let degenerate = !(u.norm() > 0.0 && radius > 0.0 && axis.iter().all(|c| c.is_finite()));
    if degenerate {
        return vec![ends.0, ends.1];
    }
    let u = u.normalize();
    let w = axis.cross(&u);
    let e = out_of_plane(ends.1);
    let sweep = if whole {
        TAU
    } else {
        wrap_tau(e.dot(&w).atan2(e.dot(&u)))
    };
    let n = chord_count(sweep, radius, ARC_SAGITTA);
    let mut angles: Vec<f64> = (0..=n).map(|k| sweep * k as f64 / n as f64).collect();
    // Where the derivative of u_i cos θ + w_i sin θ vanishes: the extremes along axis i.
    for i in 0..3 {
        let top = w[i].atan2(u[i]);
        angles.extend(
            [top, top + PI]
                .map(wrap_tau)
                .into_iter()
                .filter(|&t| t > 0.0 && t < sweep),
        );
    }
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    angles
        .iter()
        .map(|&t| centre + (u * t.cos() + w * t.sin()) * radius)
        .collect()
}

/// A cubic row's curve at `SPAN_SAMPLES` parameters per knot span and at its end.
fn row_points(row: &SplineRow) -> Vec<Point3> {
    let knots: Vec<f64> = row
        .knots
        .iter()
        .flat_map(|&(k, m)| std::iter::repeat_n(k, m))
        .collect();
    let mut params: Vec<f64> = row
        .knots
        .windows(2)
        .flat_map(|w| {
            let (a, b) = (w[0].0, w[1].0);
            (0..SPAN_SAMPLES).map(move |j| a + (b - a) * j as f64 / SPAN_SAMPLES as f64)
        })
        .collect();
    params.extend(row.knots.last().map(|k| k.0));
    params
        .iter()
        .map(|&u| {
            let (first, n) = weights(&knots, row.points.len(), u);
            let mut p = Vector3::zeros();
            for (k, wk) in n.iter().enumerate() {
                p += row.points[first + k].coords * *wk;
            }
            Point3::from(p)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// A quarter circle of radius 2 about (1, 0, 0) in the plane z = 0 from +x to +y: its box
    /// is [1, 3] × [0, 2], reached by the ends; the whole circle's is [−1, 3] × [−2, 2].
    #[test]
    fn arcs_reach_their_extremes() {
        let c = Point3::new(1.0, 0.0, 0.0);
        let ends = (Point3::new(3.0, 0.0, 0.0), Point3::new(1.0, 2.0, 0.0));
        let quarter = arc_points(c, Vector3::z(), 2.0, ends, false);
        let s = EdgeSamples {
            points: quarter.clone(),
            segments: vec![],
        };
        let (lo, hi) = s.bounds().expect("points");
        assert_near!(lo[0], 1.0, 1e-12);
        assert_near!(hi[0], 3.0, 1e-12);
        assert_near!(hi[1], 2.0, 1e-12);
        for p in &quarter {
            assert_near!((p - c).norm(), 2.0, 1e-12);
        }
        // The chords' sagitta: 2·(1 − cos(φ/2)) within ARC_SAGITTA.
        let turn = (quarter[1] - c).angle(&(quarter[0] - c));
        assert!(2.0 * (1.0 - (turn / 2.0).cos()) <= ARC_SAGITTA, "{turn}");
        let whole = arc_points(c, Vector3::z(), 2.0, (ends.0, ends.0), true);
        let s = EdgeSamples {
            points: whole,
            segments: vec![],
        };
        let (lo, hi) = s.bounds().expect("points");
        assert_near!(lo[0], -1.0, 1e-12);
        assert_near!(lo[1], -2.0, 1e-12);
        assert_near!(hi[1], 2.0, 1e-12);
    }

    /// The clamped cubic with control points (0,0,0), (1,1,0), (2,1,0), (3,0,0) on one span is
    /// the Bézier curve: at u = 1/2 it is (1.5, 0.75, 0), the samples start and end at the ends.
    #[test]
    fn rows_are_evaluated_as_their_curve() {
        let row = SplineRow {
            knots: vec![(0.0, 4), (2.0, 4)],
            points: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 1.0, 0.0),
                Point3::new(2.0, 1.0, 0.0),
                Point3::new(3.0, 0.0, 0.0),
            ],
        };
        let p = row_points(&row);
        assert_eq!(p.len(), SPAN_SAMPLES + 1);
        assert_eq!(p[0], row.points[0]);
        assert_eq!(p[SPAN_SAMPLES], row.points[3]);
        let mid = p[SPAN_SAMPLES / 2];
        assert_near!(mid.x, 1.5, 1e-12);
        assert_near!(mid.y, 0.75, 1e-12);
    }
}
