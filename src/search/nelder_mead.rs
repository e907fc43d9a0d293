//! A small Nelder–Mead simplex minimiser over a box, for the refinement past the grid.
//!
//! Takes an objective (which may return +∞ for infeasible points), a start, a box and
//! tolerances; gives the best point found. Trial points are projected onto the box, so every
//! evaluated point lies inside it. Coefficients are the standard ones (reflection 1, expansion
//! 2, contraction ½, shrink ½; Lagarias et al. 1998). Deterministic: vertex ties are ordered by
//! their position in the simplex.
//!
//! Written here rather than taken from argmin: argmin's Nelder–Mead has no box constraints
//! (they would be a penalty wrapped around the cost anyway), and its executor, observer and
//! math-backend layers are far more than a 5-parameter, ≤1000-evaluation local polish needs.

/// Stopping rules.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Most objective evaluations.
    pub max_evaluations: usize,
    /// Stop once the simplex is this small (largest coordinate distance from the best vertex)
    /// and its values differ by at most `f_tolerance`.
    pub x_tolerance: f64,
    pub f_tolerance: f64,
    /// Edge length of the first simplex along each coordinate.
    pub initial_step: Vec<f64>,
}

/// The best point found.
#[derive(Clone, Debug, PartialEq)]
pub struct Minimum {
    pub x: Vec<f64>,
    pub f: f64,
    pub evaluations: usize,
}

const REFLECT: f64 = 1.0;
const EXPAND: f64 = 2.0;
const CONTRACT: f64 = 0.5;
const SHRINK: f64 = 0.5;

/// Minimises `f` over the box `lower ≤ x ≤ upper` from `x0`.
pub fn minimize(
    mut f: impl FnMut(&[f64]) -> f64,
    x0: &[f64],
    lower: &[f64],
    upper: &[f64],
    options: &Options,
) -> Minimum {
    let n = x0.len();
    let project = |x: &mut Vec<f64>| {
        for i in 0..n {
            x[i] = x[i].clamp(lower[i], upper[i]);
        }
    };
    let mut evaluations = 0;
    let mut eval = |x: &[f64], evaluations: &mut usize| {
        *evaluations += 1;
        let v = f(x);
        if v.is_nan() { f64::INFINITY } else { v }
    };
    // First simplex: x0 and one step along each axis (backwards where forwards leaves the box).
    let mut start = x0.to_vec();
    project(&mut start);
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
    let f0 = eval(&start, &mut evaluations);
    simplex.push((start.clone(), f0));
    for i in 0..n {
        let mut x = start.clone();
        let h = options.initial_step.get(i).copied().unwrap_or(0.0);
        x[i] = if x[i] + h <= upper[i] {
            x[i] + h
        } else {
            x[i] - h
        };
        project(&mut x);
        let fx = eval(&x, &mut evaluations);
        simplex.push((x, fx));
    }
    loop {
        // Stable sort: equal values keep their order, so the run is deterministic.
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        if evaluations >= options.max_evaluations || converged(&simplex, options) {
            break;
        }
        let centroid = centroid(&simplex[..n]);
        let worst = simplex[n].clone();
        let along = |t: f64| -> Vec<f64> {
            let mut x: Vec<f64> = (0..n)
                .map(|i| centroid[i] + t * (worst.0[i] - centroid[i]))
                .collect();
            project(&mut x);
            x
        };
        let xr = along(-REFLECT);
        let fr = eval(&xr, &mut evaluations);
        if fr < simplex[0].1 {
            let xe = along(-REFLECT * EXPAND);
            let fe = eval(&xe, &mut evaluations);
            simplex[n] = if fe < fr { (xe, fe) } else { (xr, fr) };
            continue;
        }
        if fr < simplex[n - 1].1 {
            simplex[n] = (xr, fr);
            continue;
        }
        // Contraction: outside when the reflection beat the worst, inside otherwise.
        let (xc, fc, accept) = if fr < worst.1 {
            let xc = along(-REFLECT * CONTRACT);
            let fc = eval(&xc, &mut evaluations);
            (xc, fc, fc <= fr)
        } else {
            let xc = along(CONTRACT);
            let fc = eval(&xc, &mut evaluations);
            (xc, fc, fc < worst.1)
        };
        if accept {
            simplex[n] = (xc, fc);
            continue;
        }
        let best = simplex[0].0.clone();
        for vertex in simplex.iter_mut().skip(1) {
            let mut x: Vec<f64> = (0..n)
                .map(|i| best[i] + SHRINK * (vertex.0[i] - best[i]))
                .collect();
            project(&mut x);
            let fx = eval(&x, &mut evaluations);
            *vertex = (x, fx);
        }
    }
    let (x, f) = simplex.swap_remove(0);
    Minimum { x, f, evaluations }
}

fn centroid(vertices: &[(Vec<f64>, f64)]) -> Vec<f64> {
    let n = vertices[0].0.len();
    let k = vertices.len() as f64;
    (0..n)
        .map(|i| vertices.iter().map(|v| v.0[i]).sum::<f64>() / k)
        .collect()
}

fn converged(simplex: &[(Vec<f64>, f64)], options: &Options) -> bool {
    let (best, f_best) = (&simplex[0].0, simplex[0].1);
    let spread_f = simplex
        .iter()
        .map(|v| (v.1 - f_best).abs())
        .fold(0.0, f64::max);
    let spread_x = simplex
        .iter()
        .flat_map(|v| v.0.iter().zip(best).map(|(a, b)| (a - b).abs()))
        .fold(0.0, f64::max);
    spread_x <= options.x_tolerance && spread_f <= options.f_tolerance
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    fn options(n: usize, step: f64, max: usize) -> Options {
        Options {
            max_evaluations: max,
            x_tolerance: 1e-10,
            f_tolerance: 1e-14,
            initial_step: vec![step; n],
        }
    }

    #[test]
    fn rosenbrock() {
        let f = |x: &[f64]| (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2);
        let m = minimize(
            f,
            &[-1.2, 1.0],
            &[-5.0; 2],
            &[5.0; 2],
            &options(2, 0.5, 5000),
        );
        assert_near!(m.x[0], 1.0, 1e-6);
        assert_near!(m.x[1], 1.0, 1e-6);
        assert!(m.f < 1e-12, "f = {}", m.f);
    }

    #[test]
    fn stays_in_the_box_and_finds_the_active_bound() {
        let target = [0.3, -2.0, 4.0, 0.0, 1.5];
        let mut outside = 0;
        let f = |x: &[f64]| {
            if x.iter().any(|v| !(-1.0..=1.0).contains(v)) {
                outside += 1;
            }
            x.iter().zip(target).map(|(a, b)| (a - b).powi(2)).sum()
        };
        let m = minimize(
            f,
            &[0.0; 5],
            &[-1.0; 5],
            &[1.0; 5],
            &options(5, 0.25, 20_000),
        );
        assert_eq!(outside, 0);
        for (x, t) in m.x.iter().zip(target) {
            assert_near!(*x, t.clamp(-1.0, 1.0), 1e-6);
        }
    }

    #[test]
    fn infeasible_points_are_avoided() {
        // Minimum of the paraboloid lies in the infeasible half x0 + x1 > 1; the answer is on
        // the edge of the feasible region.
        let f = |x: &[f64]| {
            if x[0] + x[1] > 1.0 {
                f64::INFINITY
            } else {
                (x[0] - 1.0).powi(2) + (x[1] - 1.0).powi(2)
            }
        };
        let m = minimize(
            f,
            &[0.0, 0.0],
            &[-3.0; 2],
            &[3.0; 2],
            &options(2, 0.2, 5000),
        );
        assert!(m.x[0] + m.x[1] <= 1.0);
        assert_near!(m.f, 0.5, 1e-5);
    }

    #[test]
    fn budget_is_respected_and_runs_repeat() {
        let f = |x: &[f64]| x[0].abs() + (x[1] - 0.1).abs();
        let a = minimize(f, &[1.0, 1.0], &[-2.0; 2], &[2.0; 2], &options(2, 0.3, 40));
        let b = minimize(f, &[1.0, 1.0], &[-2.0; 2], &[2.0; 2], &options(2, 0.3, 40));
        assert_eq!(a, b);
        // The last iteration may overrun: reflection, contraction and a shrink of n vertices.
        assert!(a.evaluations <= 40 + 1 + 2, "{} evaluations", a.evaluations);
    }
}
