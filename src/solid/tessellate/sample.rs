//! Where the tessellation samples each edge of the shell.
//!
//! Takes a `Shell` and the chord tolerance; gives every edge as the chain of mesh vertices along
//! it (the shell's vertices at its ends, new vertices between), each made once, so that the two
//! faces an edge bounds share its vertices. A line is its two ends; a circle is split into equal
//! chords within the tolerance; a polyline keeps its points; a B-spline row is sampled at
//! parameters found by halving each knot span until every chord lies within the tolerance of the
//! curve, then dropping the points a longer chord can replace (a short span adds no vertex).
//! Rows that a ruled face joins (the wall's bottom and top, a flank's two contours) are sampled
//! at the same parameters, so that the face is a strip of quads between them.

use crate::geom::bspline::weights;
use crate::solid::brep::{Curve, Shell, SplineRow, Surface};
use crate::solid::mesh::Point3;
use nalgebra::Vector3;

/// Most chords a circle is split into.
const MAX_SPLITS: usize = 4096;

/// Most halvings of a knot span (2^12 chords).
const MAX_DEPTH: usize = 12;

/// Fractions of a chord's parameter range at which a curve is compared with the chord.
const PROBES: [f64; 7] = [0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875];
/// The knot vector of a row written out (each distinct knot as often as its multiplicity).
fn knot_vector(row: &SplineRow) -> Vec<f64> {
    row.knots
        .iter()
        .flat_map(|&(k, m)| std::iter::repeat_n(k, m))
        .collect()
}

/// A row ready for evaluation.
struct RowCurve<'a> {
    knots: Vec<f64>,
    points: &'a [Point3],
}

impl RowCurve<'_> {
    fn of(row: &SplineRow) -> RowCurve<'_> {
        RowCurve {
            knots: knot_vector(row),
            points: &row.points,
        }
    }

    fn at(&self, u: f64) -> Point3 {
        let (first, w) = weights(&self.knots, self.points.len(), u);
        let mut p = Vector3::zeros();
        for (k, w) in w.iter().enumerate() {
            p += self.points[first + k].coords * *w;
        }
        Point3::from(p)
    }
}

/// Distance of `p` from the segment `a`–`b`.
fn from_chord(p: Point3, a: Point3, b: Point3) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// Largest distance of `curve` from the chord between parameters `a` and `b`, at the `PROBES`
/// and at the parameters `between` (samples the chord would replace).
fn chord_error(curve: &RowCurve, (a, b): (f64, f64), between: &[f64]) -> f64 {
    let (pa, pb) = (curve.at(a), curve.at(b));
    PROBES
        .iter()
        .map(|s| a + s * (b - a))
        .chain(between.iter().copied())
        .map(|u| from_chord(curve.at(u), pa, pb))
        .fold(0.0, f64::max)
}

/// Whether every curve lies within `tolerance` of its chord from `a` to `b`.
fn fits(curves: &[RowCurve], range: (f64, f64), between: &[f64], tolerance: f64) -> bool {
    curves
        .iter()
        .all(|c| chord_error(c, range, between) <= tolerance)
}

/// The parameters in (a, b] at which `curves` are split so that each chord lies within
/// `tolerance` (halving; at most `MAX_DEPTH` times).
fn bisect(
    curves: &[RowCurve],
    (a, b): (f64, f64),
    tolerance: f64,
    depth: usize,
    out: &mut Vec<f64>,
) {
    if depth < MAX_DEPTH && !fits(curves, (a, b), &[], tolerance) {
        let m = 0.5 * (a + b);
        bisect(curves, (a, m), tolerance, depth + 1, out);
        bisect(curves, (m, b), tolerance, depth + 1, out);
    } else {
        out.push(b);
    }
}

/// `params` without the points a longer chord can replace within `tolerance`: a short knot
/// span (the tail of a round join, a fit's closely spaced data) adds no vertex of its own.
fn merged(curves: &[RowCurve], params: &[f64], tolerance: f64) -> Vec<f64> {
    let mut kept = vec![params[0]];
    let mut skipped: Vec<f64> = Vec::new();
    for k in 1..params.len() - 1 {
        let from = *kept
            .last()
            .expect("invariant: starts with the first parameter");
        skipped.push(params[k]);
        if fits(curves, (from, params[k + 1]), &skipped, tolerance) {
            continue;
        }
        skipped.clear();
        kept.push(params[k]);
    }
    kept.push(params[params.len() - 1]);
    kept
}

/// The representative of `i` in a union-find forest (with path halving).
fn root(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// Per row, the parameters it is sampled at (both ends included): the rows a ruled face joins
/// share one list, each knot span split as finely as the most curved of them needs.
pub fn row_parameters(shell: &Shell, tolerance: f64) -> Result<Vec<Vec<f64>>, String> {
    let n = shell.rows.len();
    let mut parent: Vec<usize> = (0..n).collect();
    for face in &shell.faces {
        if let Surface::Ruled { rows: [a, b] } = face.surface {
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            parent[ra.max(rb)] = ra.min(rb);
        }
    }
    let groups: Vec<usize> = (0..n).map(|i| root(&mut parent, i)).collect();
    let mut per_group: Vec<Option<Vec<f64>>> = vec![None; n];
    for (g, _) in groups.iter().enumerate().filter(|&(i, &g)| i == g) {
        let members: Vec<usize> = (0..n).filter(|&i| groups[i] == g).collect();
        per_group[g] = Some(group_parameters(shell, &members, tolerance)?);
    }
    Ok(groups
        .iter()
        .map(|&g| {
            per_group[g]
                .clone()
                .expect("invariant: every group's root has a list")
        })
        .collect())
}

/// The parameter list shared by the rows `members` (all with the same knots).
fn group_parameters(shell: &Shell, members: &[usize], tolerance: f64) -> Result<Vec<f64>, String> {
    let knots = &shell.rows[members[0]].knots;
    if let Some(&odd) = members.iter().find(|&&i| shell.rows[i].knots != *knots) {
        return Err(format!(
            "rows {} and {odd} bound one ruled face but have different knots",
            members[0]
        ));
    }
    let curves: Vec<RowCurve> = members
        .iter()
        .map(|&i| RowCurve::of(&shell.rows[i]))
        .collect();
    let mut params = vec![knots[0].0];
    for w in knots.windows(2) {
        bisect(&curves, (w[0].0, w[1].0), tolerance, 0, &mut params);
    }
    Ok(merged(&curves, &params, tolerance))
}

/// Equal chords of a circle's arc within `tolerance`.
fn circle_splits(radius: f64, angle: f64, tolerance: f64) -> usize {
    if tolerance >= radius {
        return 3;
    }
    let step = 2.0 * (1.0 - tolerance / radius).acos();
    ((angle / step).ceil() as usize).clamp(1, MAX_SPLITS)
}

/// The counter-clockwise angle about `axis` from `a` to `b` (both measured from `centre`), in
/// (0, 2π]; a whole turn when the two are one vertex.
fn sweep(centre: Point3, axis: Vector3<f64>, a: Point3, b: Point3, same: bool) -> f64 {
    if same {
        return std::f64::consts::TAU;
    }
    let (u, v) = (a - centre, b - centre);
    let angle = axis.dot(&u.cross(&v)).atan2(u.dot(&v));
    if angle <= 0.0 {
        angle + std::f64::consts::TAU
    } else {
        angle
    }
}

/// The points strictly between an edge's ends.
fn interior(shell: &Shell, edge: usize, params: &[Vec<f64>], tolerance: f64) -> Vec<Point3> {
    let e = &shell.edges[edge];
    let (a, b) = (
        shell.vertices[e.start as usize],
        shell.vertices[e.end as usize],
    );
    match &e.curve {
        Curve::Line => Vec::new(),
        Curve::Polyline(points) => points[1..points.len() - 1].to_vec(),
        Curve::Circle {
            centre,
            axis,
            radius,
        } => {
            let angle = sweep(*centre, *axis, a, b, e.start == e.end);
            let n = circle_splits(*radius, angle, tolerance);
            // In the circle's plane: u from the centre to the start, v = axis × u (a plane
            // normal to z keeps its z exactly).
            let u = a - centre;
            let v = axis.normalize().cross(&u);
            (1..n)
                .map(|k| {
                    let t = angle * k as f64 / n as f64;
                    centre + u * t.cos() + v * t.sin()
                })
                .collect()
        }
        Curve::Spline(row) => {
            let curve = RowCurve::of(&shell.rows[*row]);
            let u = &params[*row];
            u[1..u.len() - 1].iter().map(|&t| curve.at(t)).collect()
        }
    }
}

/// Every edge as its chain of mesh vertex ids, start to end; new vertices are appended to
/// `vertices` (which starts as the shell's own).
pub fn edge_chains(
    shell: &Shell,
    tolerance: f64,
    vertices: &mut Vec<Point3>,
) -> Result<Vec<Vec<u32>>, String> {
    let params = row_parameters(shell, tolerance)?;
    Ok((0..shell.edges.len())
        .map(|i| {
            let e = &shell.edges[i];
            let mut chain = vec![e.start];
            for p in interior(shell, i, &params, tolerance) {
                vertices.push(p);
                chain.push((vertices.len() - 1) as u32);
            }
            chain.push(e.end);
            chain
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_circle_is_split_within_the_tolerance() {
        // Sagitta of a chord of angle φ on radius r: r (1 − cos(φ/2)).
        let (r, tol) = (10.0, 0.005);
        let n = circle_splits(r, std::f64::consts::FRAC_PI_2, tol);
        let phi = std::f64::consts::FRAC_PI_2 / n as f64;
        assert!(r * (1.0 - (phi / 2.0).cos()) <= tol);
        let coarser = std::f64::consts::FRAC_PI_2 / (n - 1) as f64;
        assert!(r * (1.0 - (coarser / 2.0).cos()) > tol, "not the fewest");
    }

    #[test]
    fn a_sweep_is_counter_clockwise_about_the_axis() {
        let (c, z) = (Point3::origin(), Vector3::z());
        let (x, y) = (Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0));
        let quarter = std::f64::consts::FRAC_PI_2;
        assert!((sweep(c, z, x, y, false) - quarter).abs() < 1e-15);
        assert!((sweep(c, z, y, x, false) - 3.0 * quarter).abs() < 1e-15);
        assert!((sweep(c, -z, x, y, false) - 3.0 * quarter).abs() < 1e-15);
    }

    #[test]
    fn a_parabola_is_split_until_its_chords_are_within_the_tolerance() {
        // The cubic B-spline with control points on y = x² … a curve whose chord error over a
        // parameter step h is known: the row below is y = t² exactly (a parabola written as a
        // cubic with knots 0,0,0,0,1,1,1,1 and Bézier points (t, t²)): error h²/4 at the middle.
        let row = SplineRow {
            knots: vec![(0.0, 4), (1.0, 4)],
            points: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0 / 3.0, 0.0, 0.0),
                Point3::new(2.0 / 3.0, 1.0 / 3.0, 0.0),
                Point3::new(1.0, 1.0, 0.0),
            ],
        };
        let curve = RowCurve::of(&row);
        for t in [0.0, 0.3, 0.7, 1.0] {
            let p = curve.at(t);
            assert!((p.x - t).abs() < 1e-14 && (p.y - t * t).abs() < 1e-14);
        }
        let tol = 1e-3;
        let mut params = vec![0.0];
        bisect(
            std::slice::from_ref(&curve),
            (0.0, 1.0),
            tol,
            0,
            &mut params,
        );
        let params = merged(std::slice::from_ref(&curve), &params, tol);
        for w in params.windows(2) {
            assert!(chord_error(&curve, (w[0], w[1]), &[]) <= tol);
        }
        // The vertical sagitta of a chord of y = x² over a step h is h²/4 and the distance from
        // the chord is at most that, so 16 equal parts (h = 2·√tol) are always enough.
        let enough = (1.0 / (2.0 * tol.sqrt())).ceil() as usize;
        assert!(
            params.len() - 1 <= enough,
            "{} parts where {enough} are enough",
            params.len() - 1
        );
    }
}
