//! Statistics of the tolerance analysis: percentiles of a sample and the rate trim.
//!
//! Takes plain numbers (error curves sampled at known angles, or peak errors); gives figures.
//! No geometry here.

use crate::geom::eps;

/// Added to the rate trim's half bracket (mm/rad) so that a curve the least-squares slope fits
/// exactly still gives a bracket to search. A method parameter, not a comparison tolerance
/// (those are `geom::eps`'s).
const BRACKET_FLOOR: f64 = 1e-12;

/// The `q`-quantile (0 ≤ q ≤ 1) of `values` by the nearest-rank rule: the smallest value with at
/// least q·n values at or below it. `NaN` for an empty sample.
pub fn percentile(values: &[f64], q: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    let rank = (q * v.len() as f64).ceil().max(1.0) as usize;
    let k = rank.min(v.len()) - 1;
    // The k-th smallest without sorting the rest (the drawing's band asks for two per angle).
    *v.select_nth_unstable_by(k, f64::total_cmp).1
}

/// The distribution-free 95 % confidence interval of the `q`-quantile from a sample of
/// `values`: the order statistics x₍l₎ and x₍u₎ whose ranks bracket n·q by 1.96 standard
/// deviations of the binomial count of values below the true quantile (the normal approximation
/// of the order-statistic interval; n·q·(1 − q) ≥ 10 for it to hold, 211 samples for the p95).
/// Ranks are clamped to the sample, so a small sample gives a wide (conservative) interval.
/// `[NaN, NaN]` for an empty sample.
pub fn quantile_interval(values: &[f64], q: f64) -> [f64; 2] {
    if values.is_empty() {
        return [f64::NAN; 2];
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len() as f64;
    let half = 1.96 * (n * q * (1.0 - q)).sqrt();
    // 1-based ranks: l = ⌊nq − half⌋, u = ⌈nq + half⌉ + 1.
    let rank = |r: f64| (r.max(1.0).min(n) as usize) - 1;
    [
        sorted[rank((n * q - half).floor())],
        sorted[rank((n * q + half).ceil() + 1.0)],
    ]
}

/// Largest |value| (0 for an empty curve).
pub fn peak_abs(curve: &[f64]) -> f64 {
    curve.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// The rate trim of an error curve: the slope a (mm per radian of joint) that minimises
/// max over θ of |Δ(θ) − a·θ|, and that minimum (mm). The cost is convex in a, so a golden-section
/// search on a bracket around the least-squares slope finds it to 1e-12 mm/rad.
pub fn rate_trim(angles: &[f64], curve: &[f64]) -> (f64, f64) {
    let cost = |a: f64| {
        angles
            .iter()
            .zip(curve)
            .fold(0.0f64, |m, (t, d)| m.max((d - a * t).abs()))
    };
    let (sxy, sxx) = angles
        .iter()
        .zip(curve)
        .fold((0.0, 0.0), |(sxy, sxx), (t, d)| (sxy + t * d, sxx + t * t));
    if sxx == 0.0 {
        return (0.0, cost(0.0));
    }
    let a0 = sxy / sxx;
    // Any slope farther than this from a0 costs more than a0 itself.
    let theta_max = angles.iter().fold(0.0f64, |m, t| m.max(t.abs()));
    let width = 2.0 * cost(a0) / theta_max.max(f64::MIN_POSITIVE) + BRACKET_FLOOR;
    let (mut lo, mut hi) = (a0 - width, a0 + width);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (cost(x1), cost(x2));
    for _ in 0..200 {
        if f1 <= f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - g * (hi - lo);
            f1 = cost(x1);
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + g * (hi - lo);
            f2 = cost(x2);
        }
        if hi - lo < eps::TRIM_BRACKET {
            break;
        }
    }
    let a = 0.5 * (lo + hi);
    (a, cost(a))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn nearest_rank_percentiles() {
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(percentile(&v, 0.5), 50.0);
        assert_eq!(percentile(&v, 0.95), 95.0);
        assert_eq!(percentile(&v, 1.0), 100.0);
        assert_eq!(percentile(&v, 0.0), 1.0);
        assert_eq!(percentile(&[3.0, 1.0, 2.0], 0.5), 2.0);
        assert!(percentile(&[], 0.5).is_nan());
    }

    #[test]
    fn a_pure_rate_is_trimmed_away() {
        let angles: Vec<f64> = (0..=90).map(|i| f64::from(i).to_radians()).collect();
        let curve: Vec<f64> = angles.iter().map(|t| 0.05 * t).collect();
        let (a, left) = rate_trim(&angles, &curve);
        assert_near!(a, 0.05, 1e-9);
        assert_near!(left, 0.0, 1e-9);
    }

    /// Δ = θ² on [0, 1]: the best line through the origin is a = 2(√2 − 1)... by equioscillation
    /// a·θ − θ² peaks at θ = a/2 with a²/4 and |1 − a| at θ = 1; equal when a = 2√2 − 2.
    #[test]
    fn chebyshev_line_through_the_origin() {
        let angles: Vec<f64> = (0..=10_000).map(|i| f64::from(i) / 10_000.0).collect();
        let curve: Vec<f64> = angles.iter().map(|t| t * t).collect();
        let (a, left) = rate_trim(&angles, &curve);
        let expect = 2.0 * 2f64.sqrt() - 2.0;
        assert_near!(a, expect, 1e-6);
        assert_near!(left, 1.0 - expect, 1e-6);
    }

    /// The interval covers the true p95 of a uniform sample (0.95) in about 95 % of 2 000
    /// seeded samples of 1 000 (binomial: 95 % ± 1 % at two standard deviations), and it is the
    /// order statistics of ranks 936 and 965 (⌊950 − 13.51⌋, ⌈950 + 13.51⌉ + 1).
    #[test]
    fn the_p95_interval_covers_the_true_p95_about_95_percent_of_the_time() {
        use rand::{Rng, SeedableRng};
        let v: Vec<f64> = (1..=1000).map(f64::from).collect();
        assert_eq!(quantile_interval(&v, 0.95), [936.0, 965.0]);
        let covered = (0..2000u64)
            .filter(|&seed| {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
                let sample: Vec<f64> = (0..1000).map(|_| rng.random::<f64>()).collect();
                let [lo, hi] = quantile_interval(&sample, 0.95);
                lo <= 0.95 && 0.95 < hi
            })
            .count();
        let coverage = covered as f64 / 2000.0;
        assert!((0.93..=0.97).contains(&coverage), "coverage {coverage}");
        assert!(quantile_interval(&[], 0.95)[0].is_nan());
        assert_eq!(quantile_interval(&[2.0, 1.0], 0.95), [1.0, 2.0]);
    }
}
