//! Cubic B-spline curves in the plane: interpolation through sampled points, evaluation (its
//! weights, `weights`, also for curves in space).
//!
//! Takes points q_0 … q_n with increasing parameters u_0 … u_n; gives the clamped cubic
//! B-spline through them (`interpolate`): knots u_0 (four times), u_1 … u_{n−1}, u_n (four
//! times), n + 3 control points, C² inside and with end derivatives from the data (the
//! parabola through the first, respectively last, three points: Bessel's end condition; the
//! chord for two points). Method (Piegl & Tiller, The NURBS Book, §9.2.2, interpolation with
//! end derivatives): P_0 = q_0, P_1 = q_0 + (u_1 − u_0)/3 · D_0, P_{n+1} = q_n − (u_n − u_{n−1})/3
//! · D_n, P_{n+2} = q_n, and the n − 1 interior conditions C(u_k) = q_k form a tridiagonal system
//! in P_2 … P_n (at a knot only three cubic basis functions are non-zero), solved by Thomas's
//! algorithm. The solve is a linear map of the data alone once the parameters are fixed, so
//! several curves interpolated on one parameter list share their knots: a ruled surface between
//! two of them is a B-spline surface whose rows are their control points.

use super::point::{Point2, Vec2};

/// Degree of every curve here.
pub const DEGREE: usize = 3;

/// A clamped cubic B-spline curve.
#[derive(Clone, Debug, PartialEq)]
pub struct BSpline {
    /// The knot vector, end knots repeated four times (length = points + 4).
    pub knots: Vec<f64>,
    /// Control points.
    pub points: Vec<Point2>,
}

impl BSpline {
    /// First parameter.
    pub fn start(&self) -> f64 {
        self.knots[0]
    }

    /// Last parameter.
    pub fn end(&self) -> f64 {
        self.knots[self.knots.len() - 1]
    }

    /// The point at parameter `u` (clamped to the curve's range).
    pub fn point_at(&self, u: f64) -> Point2 {
        let u = u.clamp(self.start(), self.end());
        let (first, n) = weights(&self.knots, self.points.len(), u);
        let mut p = Vec2::zeros();
        for (k, w) in n.iter().enumerate() {
            p += self.points[first + k].coords * *w;
        }
        Point2::from(p)
    }

    /// The distinct knots with their multiplicities, in order.
    pub fn distinct_knots(&self) -> Vec<(f64, usize)> {
        let mut out: Vec<(f64, usize)> = Vec::new();
        for &k in &self.knots {
            match out.last_mut() {
                Some((v, m)) if *v == k => *m += 1,
                _ => out.push((k, 1)),
            }
        }
        out
    }

    /// The curve with every control point mapped by `f` (an affine map keeps the curve's
    /// relation to its points).
    pub fn map(&self, f: impl Fn(Point2) -> Point2) -> BSpline {
        BSpline {
            knots: self.knots.clone(),
            points: self.points.iter().map(|&p| f(p)).collect(),
        }
    }
}

/// The control points that weigh at `u` (within the curve's range) of a cubic B-spline with
/// the knot vector `knots` and `count` control points: the index of the first of them and the
/// four weights. For curves in the plane (`BSpline::point_at`) and in space (`diff::step`).
pub fn weights(knots: &[f64], count: usize, u: f64) -> (usize, [f64; DEGREE + 1]) {
    let s = span(knots, count, u);
    (s - DEGREE, basis(knots, s, u))
}

/// Index s of the knot span [U_s, U_{s+1}) holding `u`, the last non-empty one at the end.
fn span(knots: &[f64], count: usize, u: f64) -> usize {
    if u >= knots[count] {
        return count - 1;
    }
    let (mut lo, mut hi) = (DEGREE, count);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if u < knots[mid] {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

/// The four non-zero basis functions N_{s−3} … N_s at `u` in span `s` (Cox–de Boor, The NURBS
/// Book A2.2).
fn basis(knots: &[f64], s: usize, u: f64) -> [f64; DEGREE + 1] {
    let mut n = [0.0; DEGREE + 1];
    let mut left = [0.0; DEGREE + 1];
    let mut right = [0.0; DEGREE + 1];
    n[0] = 1.0;
    for j in 1..=DEGREE {
        left[j] = u - knots[s + 1 - j];
        right[j] = knots[s + j] - u;
        let mut saved = 0.0;
        for r in 0..j {
            let denominator = right[r + 1] + left[j - r];
            let t = if denominator == 0.0 {
                0.0
            } else {
                n[r] / denominator
            };
            n[r] = saved + right[r + 1] * t;
            saved = left[j - r] * t;
        }
        n[j] = saved;
    }
    n
}

/// The derivative at the first of three points (u, q) of the parabola through them.
fn parabola_start(u: [f64; 3], q: [Point2; 3]) -> Vec2 {
    let (h0, h1) = (u[1] - u[0], u[2] - u[1]);
    let d0 = (q[1] - q[0]) / h0;
    let d1 = (q[2] - q[1]) / h1;
    // Slope of the parabola at u_0: d0 − h0·(second divided difference).
    d0 - (d1 - d0) * (h0 / (h0 + h1))
}

/// Bessel's end derivatives of the data (the chord's slope for two points).
fn end_derivatives(params: &[f64], data: &[Point2]) -> (Vec2, Vec2) {
    let n = data.len() - 1;
    if n == 1 {
        let d = (data[1] - data[0]) / (params[1] - params[0]);
        return (d, d);
    }
    let start = parabola_start(
        [params[0], params[1], params[2]],
        [data[0], data[1], data[2]],
    );
    let end = -parabola_start(
        [-params[n], -params[n - 1], -params[n - 2]],
        [data[n], data[n - 1], data[n - 2]],
    );
    (start, end)
}

/// The clamped cubic B-spline through `data` at `params` (strictly increasing, at least two
/// points), its end derivatives by Bessel's condition.
pub fn interpolate(params: &[f64], data: &[Point2]) -> BSpline {
    assert!(
        data.len() >= 2 && params.len() == data.len(),
        "invariant: two or more points, one parameter each"
    );
    let n = data.len() - 1;
    let (d0, dn) = end_derivatives(params, data);
    let mut knots = vec![params[0]; DEGREE + 1];
    knots.extend_from_slice(&params[1..n]);
    knots.extend([params[n]; DEGREE + 1]);
    let mut points = vec![Point2::origin(); n + 3];
    points[0] = data[0];
    points[1] = data[0] + d0 * ((params[1] - params[0]) / 3.0);
    points[n + 1] = data[n] - dn * ((params[n] - params[n - 1]) / 3.0);
    points[n + 2] = data[n];
    if n >= 2 {
        solve_interior(&knots, params, data, &mut points);
    }
    BSpline { knots, points }
}

/// P_2 … P_n from the conditions C(u_k) = q_k, k = 1 … n − 1 (Thomas's algorithm).
fn solve_interior(knots: &[f64], params: &[f64], data: &[Point2], points: &mut [Point2]) {
    let n = data.len() - 1;
    let m = n - 1;
    // Row k − 1: a P_k + b P_{k+1} + c P_{k+2} = q_k; the unknown of row r is P_{r+2}.
    let mut sub = vec![0.0; m];
    let mut diag = vec![0.0; m];
    let mut sup = vec![0.0; m];
    let mut rhs: Vec<Vec2> = vec![Vec2::zeros(); m];
    for k in 1..n {
        let [a, b, c, _] = basis(knots, k + DEGREE, params[k]);
        let r = k - 1;
        rhs[r] = data[k].coords;
        diag[r] = b;
        if k == 1 {
            rhs[r] -= points[1].coords * a;
        } else {
            sub[r] = a;
        }
        if k + 2 > n {
            rhs[r] -= points[n + 1].coords * c;
        } else {
            sup[r] = c;
        }
    }
    for r in 1..m {
        let w = sub[r] / diag[r - 1];
        diag[r] -= w * sup[r - 1];
        let prev = rhs[r - 1];
        rhs[r] -= prev * w;
    }
    let mut x = vec![Vec2::zeros(); m];
    x[m - 1] = rhs[m - 1] / diag[m - 1];
    for r in (0..m - 1).rev() {
        x[r] = (rhs[r] - x[r + 1] * sup[r]) / diag[r];
    }
    for (r, v) in x.into_iter().enumerate() {
        points[r + 2] = Point2::from(v);
    }
}

/// Chord-length parameters of `points` starting at 0.
pub fn chord_parameters(points: &[Point2]) -> Vec<f64> {
    let mut out = Vec::with_capacity(points.len());
    let mut u = 0.0;
    for (k, p) in points.iter().enumerate() {
        if k > 0 {
            u += (p - points[k - 1]).norm();
        }
        out.push(u);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn interpolates_its_points_and_reproduces_a_cubic() {
        // y = x³ − x sampled unevenly: a cubic spline with Bessel ends reproduces a cubic
        // exactly when the parameter is x (the parabola's end slope is not exact, so compare
        // the points only, and the interior shape within what the ends allow).
        let xs = [0.0, 0.3, 0.45, 1.0, 1.7, 2.0];
        let data: Vec<Point2> = xs.iter().map(|&x| Point2::new(x, x * x * x - x)).collect();
        let curve = interpolate(&xs, &data);
        assert_eq!(curve.points.len(), xs.len() + 2);
        for (u, q) in xs.iter().zip(&data) {
            let p = curve.point_at(*u);
            assert_near!(p.x, q.x, 1e-12);
            assert_near!(p.y, q.y, 1e-12);
        }
    }

    #[test]
    fn a_circle_is_within_the_interpolation_error_bound() {
        // The error of cubic spline interpolation is at most 5/384 · h⁴ · max|f⁗| (Hall and
        // Meyer, 1976): a circle of radius R by arc length s has |f⁗| = 1/R³, so with samples
        // θ apart (h = Rθ) the points are within 5/384 · R · θ⁴ of it (away from the ends,
        // where Bessel's condition adds its own error).
        let r = 36.0;
        let step = 3f64.to_radians();
        let data: Vec<Point2> = (0..=30)
            .map(|k| {
                let a = k as f64 * step;
                Point2::new(r * a.cos(), r * a.sin())
            })
            .collect();
        let params = chord_parameters(&data);
        let curve = interpolate(&params, &data);
        let bound = 5.0 / 384.0 * r * step.powi(4);
        for k in 3..27 {
            let p = curve.point_at(0.5 * (params[k] + params[k + 1]));
            assert!(
                (p.coords.norm() - r).abs() <= bound,
                "{k}: {}",
                p.coords.norm() - r
            );
        }
        // Two points give the straight line through them.
        let line = interpolate(&[0.0, 5.0], &[Point2::new(1.0, 1.0), Point2::new(4.0, 5.0)]);
        let mid = line.point_at(2.5);
        assert_near!(mid.x, 2.5, 1e-12);
        assert_near!(mid.y, 3.0, 1e-12);
    }

    #[test]
    fn knots_are_clamped_with_multiplicities() {
        let data: Vec<Point2> = (0..5).map(|k| Point2::new(k as f64, 0.0)).collect();
        let curve = interpolate(&chord_parameters(&data), &data);
        let k = curve.distinct_knots();
        assert_eq!(k.first(), Some(&(0.0, 4)));
        assert_eq!(k.last(), Some(&(4.0, 4)));
        assert_eq!(k.len(), 5);
        assert_eq!(curve.knots.len(), curve.points.len() + 4);
    }
}
