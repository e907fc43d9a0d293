//! The design-source spread of a design from its one-at-a-time curves alone: the model a
//! search can afford (13 cable-length curves per design instead of a Monte Carlo's 1 000).
//!
//! Takes the nominal error curve Δ0(θ) and, for each design source i (pin F x, y, pin E x, y,
//! outline, phase), its curves at ±t_i; gives the p95 of |e_peak| over the same seeded samples
//! the Monte Carlo draws, each sample's curve predicted by the diagonal second-order model
//!
//!   Δ(θ; u) = Δ0(θ) + Σ_i [ u_i·g_i(θ) + u_i²·h_i(θ) ],   u_i = deviation_i / t_i ∈ [−1, 1],
//!   g_i = (Δ(+t_i) − Δ(−t_i)) / 2,   h_i = (Δ(+t_i) + Δ(−t_i)) / 2 − Δ0,
//!
//! which is exact at u = −1, 0, +1 for each source alone and leaves out only the cross terms
//! (sources that change each other's effect). `Budget::monte_carlo.design_model_p95` sets it
//! beside the Monte Carlo's own p95, so every budget shows how close the model is.

use super::Deviation;
use super::stats;

/// How many design sources the model has (`coordinates`).
pub const DESIGN_SOURCES: usize = 6;

/// One design source's one-at-a-time curves.
pub struct SourceCurves {
    /// Δ(θ) with the source at +t (mm).
    pub plus: Vec<f64>,
    /// Δ(θ) with the source at −t (mm).
    pub minus: Vec<f64>,
    /// The tolerance t in the deviation's own unit (mm, radians for the phase); 0 leaves the
    /// source out.
    pub tolerance: f64,
}

/// A sample's design deviation as the model's coordinates, in the order of `sources`: pin F
/// x, y, pin E x, y, outline, phase.
pub fn coordinates(d: &Deviation) -> [f64; DESIGN_SOURCES] {
    [
        d.pin_f.x, d.pin_f.y, d.pin_e.x, d.pin_e.y, d.outline, d.phase,
    ]
}

/// The diagonal second-order model of the design sources.
pub struct LinearModel {
    nominal: Vec<f64>,
    /// (g_i, h_i, t_i) per source with t_i > 0.
    terms: Vec<(Vec<f64>, Vec<f64>, usize, f64)>,
}

impl LinearModel {
    /// The model of `nominal` and the design sources' curves, in `coordinates` order.
    pub fn new(nominal: &[f64], sources: &[SourceCurves; DESIGN_SOURCES]) -> Self {
        let terms = sources
            .iter()
            .enumerate()
            .filter(|(_, s)| s.tolerance > 0.0)
            .map(|(i, s)| {
                let g = s.plus.iter().zip(&s.minus).map(|(p, m)| (p - m) / 2.0);
                let h = s
                    .plus
                    .iter()
                    .zip(&s.minus)
                    .zip(nominal)
                    .map(|((p, m), n)| (p + m) / 2.0 - n);
                (g.collect(), h.collect(), i, s.tolerance)
            })
            .collect();
        LinearModel {
            nominal: nominal.to_vec(),
            terms,
        }
    }

    /// |e_peak| the model predicts for the design deviation `d`.
    pub fn peak(&self, d: &Deviation) -> f64 {
        let c = coordinates(d);
        let mut curve = self.nominal.clone();
        for (g, h, i, t) in &self.terms {
            let u = c[*i] / t;
            for ((x, g), h) in curve.iter_mut().zip(g).zip(h) {
                *x += u * g + u * u * h;
            }
        }
        stats::peak_abs(&curve)
    }

    /// p95 of |e_peak| over the samples `deviations`.
    pub fn p95(&self, deviations: impl Iterator<Item = Deviation>) -> f64 {
        let peaks: Vec<f64> = deviations.map(|d| self.peak(&d)).collect();
        stats::percentile(&peaks, 0.95)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Vec2;

    /// Curves of a model whose error is exactly quadratic in each source: the model must
    /// reproduce it at any u.
    #[test]
    fn reproduces_a_separable_quadratic() {
        let angles: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
        let exact = |u: [f64; DESIGN_SOURCES]| -> Vec<f64> {
            angles
                .iter()
                .map(|a| {
                    0.01 * a
                        + u.iter()
                            .enumerate()
                            .map(|(i, x)| x * (i as f64 + 1.0) * a * 1e-3 + x * x * 2e-4 * a)
                            .sum::<f64>()
                })
                .collect()
        };
        let t = [0.1, 0.1, 0.1, 0.1, 0.2, 0.01];
        let sources: [SourceCurves; DESIGN_SOURCES] = std::array::from_fn(|i| {
            let mut plus = [0.0; DESIGN_SOURCES];
            plus[i] = 1.0;
            let mut minus = [0.0; DESIGN_SOURCES];
            minus[i] = -1.0;
            SourceCurves {
                plus: exact(plus),
                minus: exact(minus),
                tolerance: t[i],
            }
        });
        let model = LinearModel::new(&exact([0.0; DESIGN_SOURCES]), &sources);
        let u = [0.3, -0.7, 1.0, -0.2, 0.5, -0.9];
        let d = Deviation {
            pin_f: Vec2::new(u[0] * t[0], u[1] * t[1]),
            pin_e: Vec2::new(u[2] * t[2], u[3] * t[3]),
            outline: u[4] * t[4],
            phase: u[5] * t[5],
            ..Default::default()
        };
        let want = stats::peak_abs(&exact(u));
        assert!(
            (model.peak(&d) - want).abs() < 1e-15,
            "{} vs {want}",
            model.peak(&d)
        );
    }
}
