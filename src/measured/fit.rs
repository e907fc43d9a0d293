//! What explains the difference: the least-squares fit of physical deviations to a log.
//!
//! Takes a `Rig` (the exact cable-length model), a `Log` and the deviations to fit; gives each
//! estimate with its standard error, the residual left, and whether the data can tell the
//! deviations apart. Levenberg–Marquardt on the model's own sensitivities (central finite differences
//! of `Rig::predict`, steps `FitParam::step`); each step solved by the SVD of the Jacobian with
//! unit-norm columns, which also gives the rank and the condition number (scale-free: mm and
//! degrees are not compared). A combination of deviations with a singular value below
//! `eps::FIT_RANK` of the largest leaves the fit unchanged: the deviations in it are not
//! identifiable (null in the output, with the combination), the others keep their estimates
//! (they are orthogonal to it). Standard errors: σ̂² (JᵀJ)⁺ with σ̂² = RSS / (n − rank).
//! Known degeneracies are checked by name (`known_degeneracies`).

use super::{Direction, FitParam, Log, PARAMS, Params, Rig, Sample};
use crate::geom::eps;
use nalgebra::{DMatrix, DVector};

/// Above this condition number a fit is reported as not trustworthy.
pub const CONDITION_LIMIT: f64 = 1e3;

/// Iterations at most.
const MAX_ITERATIONS: usize = 60;

/// The largest move of a deviation in one iteration, in its difference steps (0.5 mm, 0.5°).
const MAX_STEPS: f64 = 50.0;

/// The default deviations to fit: the belt's phase and backlash, the encoder's zero and a rate
/// (cable stretch, or r1, or what a pin offset mostly looks like). Well conditioned: condition
/// number 8.2 on a simulated run of configs/optimal.yaml both ways; adding a pin or the outline
/// offset takes it to 150–1000 (their effects are nearly a phase plus a rate).
pub const DEFAULT: [FitParam; 4] = [
    FitParam::Phase,
    FitParam::Backlash,
    FitParam::LengthOffset,
    FitParam::Linear,
];

/// One estimate (in the deviation's unit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The fitted value.
    pub value: f64,
    /// Its standard error.
    pub std_error: f64,
}

/// A fit of deviations to a log.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The deviations asked for, in `FitParam::ALL` order.
    pub asked: Vec<FitParam>,
    /// Per deviation (`FitParam::ALL` order): the estimate, or `None` (not fitted, or not
    /// identifiable; `notes` says which).
    pub estimates: [Option<Estimate>; PARAMS],
    /// The fitted deviations (zero where not fitted; minimum-norm values where not
    /// identifiable, which only the model uses).
    pub params: Params,
    /// The model with the fitted deviations at every sample (mm).
    pub model: Vec<f64>,
    /// Observation minus fitted model at every sample (mm).
    pub residuals: Vec<f64>,
    /// √(RSS / n) (mm).
    pub residual_rms_mm: f64,
    /// σ̂ = √(RSS / (n − rank)) (mm), the scale of the standard errors.
    pub sigma_mm: f64,
    /// The rank of the Jacobian over the deviations that move the model.
    pub rank: usize,
    /// Largest over smallest singular value of the column-normalised Jacobian (`None` when a
    /// singular value is zero).
    pub condition_number: Option<f64>,
    /// Degeneracies found in these data, in words.
    pub degeneracies: Vec<String>,
    /// Why a deviation is null, and warnings (correlations, conditioning, convergence).
    pub notes: Vec<String>,
    /// Full rank, condition number ≤ `CONDITION_LIMIT`, converged, residual degrees of freedom.
    pub trustworthy: bool,
    /// Iterations taken.
    pub iterations: usize,
}

/// Why no fit could be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The log has no rows.
    #[error("the log has no rows")]
    Empty,
    /// A row has neither a length nor an upper-joint reading.
    #[error("line {0} of the log has no reading")]
    NoReading(usize),
    /// The rig (nominal, or deviated on the way) has no cable path at some row.
    #[error("the rig with deviations {0} has no cable path at some logged angle")]
    NoPath(String),
    /// More deviations than rows.
    #[error("{rows} rows cannot fit {params} deviations")]
    TooFew {
        /// Rows of the log.
        rows: usize,
        /// Deviations asked.
        params: usize,
    },
}

/// The log's samples, the reference row and the observations.
struct Data<'a> {
    samples: Vec<Sample>,
    reference: Sample,
    y: DVector<f64>,
    rig: &'a Rig,
}

impl Data<'_> {
    fn predict(&self, p: &Params) -> Result<DVector<f64>, FitError> {
        self.rig
            .predict(&self.samples, &self.reference, p)
            .map(DVector::from_vec)
            .ok_or_else(|| FitError::NoPath(describe(p)))
    }

    /// ∂model/∂p for each of `active` (central differences).
    fn jacobian(&self, p: &Params, active: &[FitParam]) -> Result<DMatrix<f64>, FitError> {
        let mut j = DMatrix::zeros(self.samples.len(), active.len());
        for (c, &q) in active.iter().enumerate() {
            let h = q.step();
            let (mut up, mut down) = (*p, *p);
            up.set(q, p.get(q) + h);
            down.set(q, p.get(q) - h);
            let d = (self.predict(&up)? - self.predict(&down)?) / (2.0 * h);
            j.set_column(c, &d);
        }
        Ok(j)
    }
}

fn describe(p: &Params) -> String {
    let parts: Vec<String> = FitParam::ALL
        .iter()
        .filter(|q| p.get(**q) != 0.0)
        .map(|q| format!("{}={:.4}", q.name(), p.get(*q)))
        .collect();
    if parts.is_empty() {
        "none".into()
    } else {
        parts.join(",")
    }
}

/// The SVD of a column-normalised Jacobian.
struct Solved {
    scale: Vec<f64>,
    /// Singular values, descending, with their right singular vectors (columns of `v`).
    sigma: Vec<f64>,
    v: DMatrix<f64>,
    u: DMatrix<f64>,
    rank: usize,
}

fn decompose(j: &DMatrix<f64>) -> Solved {
    let scale: Vec<f64> = j.column_iter().map(|c| c.norm()).collect();
    let mut js = j.clone();
    for (c, s) in scale.iter().enumerate() {
        js.column_mut(c).unscale_mut(*s);
    }
    let svd = js.svd(true, true);
    let (u, vt) = (
        svd.u.expect("invariant: svd asked for u"),
        svd.v_t.expect("invariant: svd asked for v"),
    );
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|a, b| svd.singular_values[*b].total_cmp(&svd.singular_values[*a]));
    let sigma: Vec<f64> = order.iter().map(|&k| svd.singular_values[k]).collect();
    let v = DMatrix::from_fn(vt.ncols(), order.len(), |r, c| vt[(order[c], r)]);
    let u = DMatrix::from_fn(u.nrows(), order.len(), |r, c| u[(r, order[c])]);
    let top = sigma.first().copied().unwrap_or(0.0);
    let rank = sigma.iter().filter(|s| **s > eps::FIT_RANK * top).count();
    Solved {
        scale,
        sigma,
        v,
        u,
        rank,
    }
}

impl Solved {
    /// The damped least-squares step for residual `r` (in the deviations' units): the
    /// minimum-norm one when `damping` is 0.
    fn step(&self, r: &DVector<f64>, damping: f64) -> Vec<f64> {
        let mut x = DVector::zeros(self.scale.len());
        for k in 0..self.rank {
            let s = self.sigma[k];
            let coef = self.u.column(k).dot(r) * s / (s * s + damping);
            x += self.v.column(k) * coef;
        }
        x.iter().zip(&self.scale).map(|(x, s)| x / s).collect()
    }

    /// σ̂² (JᵀJ)⁺ in the deviations' units.
    fn covariance(&self, sigma2: f64) -> DMatrix<f64> {
        let n = self.scale.len();
        let mut c = DMatrix::zeros(n, n);
        for k in 0..self.rank {
            let v = self.v.column(k);
            c += v * v.transpose() / (self.sigma[k] * self.sigma[k]);
        }
        DMatrix::from_fn(n, n, |a, b| {
            sigma2 * c[(a, b)] / (self.scale[a] * self.scale[b])
        })
    }

    /// The null combinations: each as (deviation index in `active`, coefficient in units),
    /// largest coefficient ±1.
    fn null_space(&self) -> Vec<Vec<(usize, f64)>> {
        (self.rank..self.sigma.len())
            .map(|k| {
                let c: Vec<f64> = (0..self.scale.len())
                    .map(|i| self.v[(i, k)] / self.scale[i])
                    .collect();
                let involved: Vec<usize> = (0..c.len())
                    .filter(|&i| self.v[(i, k)].abs() > 0.05)
                    .collect();
                let big = involved.iter().fold(0.0f64, |m, &i| m.max(c[i].abs()));
                involved.into_iter().map(|i| (i, c[i] / big)).collect()
            })
            .collect()
    }
}

/// Fits `asked` (any order; duplicates ignored) to `log` on `rig`.
pub fn fit(rig: &Rig, log: &Log, asked: &[FitParam]) -> Result<Fit, FitError> {
    let samples: Vec<Sample> = log.samples().copied().collect();
    let reference = *log.reference().ok_or(FitError::Empty)?;
    let y: Result<Vec<f64>, FitError> = samples
        .iter()
        .map(|s| rig.observed(s).ok_or(FitError::NoReading(s.line)))
        .collect();
    let data = Data {
        y: DVector::from_vec(y?),
        samples,
        reference,
        rig,
    };
    let mut asked: Vec<FitParam> = asked.to_vec();
    asked.sort();
    asked.dedup();
    if asked.len() >= data.samples.len() {
        return Err(FitError::TooFew {
            rows: data.samples.len(),
            params: asked.len(),
        });
    }
    let mut notes = Vec::new();
    let active = moving(&data, &asked, &mut notes)?;
    let (mut p, mut iterations, mut converged) = (Params::default(), 0, true);
    if !active.is_empty() {
        (p, iterations, converged) = levenberg_marquardt(&data, &active)?;
    }
    if !converged {
        notes.push(format!(
            "the fit did not settle in {MAX_ITERATIONS} iterations: the model is far from \
             linear over these deviations"
        ));
    }
    finish(&data, asked, active, p, iterations, converged, notes)
}

/// Levenberg–Marquardt from the nominal rig: each step the damped least-squares step of the
/// SVD, σ/(σ² + λ) per singular direction, capped to `MAX_STEPS` difference steps per
/// deviation; a step that does not lower the sum of squares (or reaches a rig without a cable
/// path) is retried with 10× the damping. Gives the deviations, the iterations and whether it
/// settled (a relative change of the sum of squares below 1e-12, or no lower point nearby).
fn levenberg_marquardt(
    data: &Data,
    active: &[FitParam],
) -> Result<(Params, usize, bool), FitError> {
    let mut p = Params::default();
    let mut rss = (&data.y - data.predict(&p)?).norm_squared();
    let mut lambda = 1e-4;
    for iteration in 1..=MAX_ITERATIONS {
        let r = &data.y - data.predict(&p)?;
        let solved = decompose(&data.jacobian(&p, active)?);
        let top = solved.sigma.first().copied().unwrap_or(1.0).powi(2);
        let mut accepted = None;
        for _ in 0..16 {
            let mut step = solved.step(&r, lambda * top);
            let reach = active
                .iter()
                .zip(&step)
                .fold(1.0f64, |m, (q, d)| m.max(d.abs() / (MAX_STEPS * q.step())));
            step.iter_mut().for_each(|d| *d /= reach);
            let mut trial = p;
            for (q, d) in active.iter().zip(&step) {
                trial.set(*q, p.get(*q) + d);
            }
            match data.predict(&trial) {
                Ok(m) if (&data.y - &m).norm_squared() <= rss => {
                    accepted = Some((trial, (&data.y - &m).norm_squared()));
                    lambda = (lambda / 10.0).max(1e-12);
                    break;
                }
                _ => lambda *= 10.0,
            }
        }
        let Some((trial, next)) = accepted else {
            return Ok((p, iteration, true));
        };
        p = trial;
        let settled = rss - next <= eps::FIT_SETTLED * rss.max(f64::MIN_POSITIVE);
        rss = next;
        if settled {
            return Ok((p, iteration, true));
        }
    }
    Ok((p, MAX_ITERATIONS, false))
}

/// The asked deviations that move the model on these rows (a note for each that does not).
fn moving(
    data: &Data,
    asked: &[FitParam],
    notes: &mut Vec<String>,
) -> Result<Vec<FitParam>, FitError> {
    let j = data.jacobian(&Params::default(), asked)?;
    let top = j.column_iter().map(|c| c.norm()).fold(0.0, f64::max);
    let mut active = Vec::new();
    for (c, q) in asked.iter().enumerate() {
        if j.column(c).norm() > eps::FIT_RANK * top {
            active.push(*q);
            continue;
        }
        let why = if *q == FitParam::Backlash
            && !data.samples.iter().any(|s| s.direction == Direction::Back)
        {
            "no return rows (direction −1): backlash needs runs back and forth".to_string()
        } else {
            "it does not change the model on these rows".to_string()
        };
        notes.push(format!("{}: null: {why}", q.key()));
    }
    Ok(active)
}

fn finish(
    data: &Data,
    asked: Vec<FitParam>,
    active: Vec<FitParam>,
    p: Params,
    iterations: usize,
    converged: bool,
    mut notes: Vec<String>,
) -> Result<Fit, FitError> {
    let n = data.samples.len();
    let j = data.jacobian(&p, &active)?;
    let solved = decompose(&j);
    let null = solved.null_space();
    let mut degeneracies = known_degeneracies(data, &active, &p)?;
    let mut unidentified = vec![false; active.len()];
    for combo in &null {
        let words: Vec<String> = combo
            .iter()
            .map(|(i, c)| format!("{:+.4}·{}", c, active[*i].key()))
            .collect();
        let names: Vec<&str> = combo.iter().map(|(i, _)| active[*i].key()).collect();
        for (i, _) in combo {
            unidentified[*i] = true;
            notes.push(format!(
                "{}: null: not separable from {} on these data (the combination {} leaves \
                 the fit unchanged)",
                active[*i].key(),
                names
                    .iter()
                    .filter(|k| **k != active[*i].key())
                    .copied()
                    .collect::<Vec<_>>()
                    .join(", "),
                words.join(" ")
            ));
        }
        degeneracies.push(format!("found: {} ≈ 0", words.join(" ")));
    }
    degeneracies.dedup();
    // The unidentified deviations keep their minimum-norm values in the model: along a null
    // combination the model does not change, so the residual is the fit's.
    let model = data.predict(&p)?;
    let r = &data.y - &model;
    let rss = r.norm_squared();
    let dof = n.saturating_sub(solved.rank);
    let sigma2 = if dof > 0 { rss / dof as f64 } else { f64::NAN };
    let cov = solved.covariance(sigma2);
    let mut estimates = [None; PARAMS];
    for (c, q) in active.iter().enumerate() {
        if !unidentified[c] {
            estimates[*q as usize] = Some(Estimate {
                value: p.get(*q),
                std_error: cov[(c, c)].max(0.0).sqrt(),
            });
        }
    }
    let smallest = solved.sigma.last().copied().unwrap_or(0.0);
    let condition_number = (smallest > 0.0 && !active.is_empty())
        .then(|| solved.sigma[0] / smallest)
        .filter(|c| c.is_finite());
    notes.extend(correlations(&active, &unidentified, &cov));
    let well = condition_number.is_some_and(|c| c <= CONDITION_LIMIT);
    if let Some(c) = condition_number.filter(|c| *c > CONDITION_LIMIT) {
        notes.push(format!(
            "condition number {c:.3e} > {CONDITION_LIMIT:e}: some combination of the fitted \
             deviations is barely seen in these data; the estimates are not trustworthy"
        ));
    }
    if dof < 3 {
        notes.push(format!(
            "{dof} residual degrees of freedom: too few rows for a noise estimate"
        ));
    }
    Ok(Fit {
        trustworthy: well && solved.rank == active.len() && converged && dof >= 3,
        asked,
        estimates,
        params: p,
        residual_rms_mm: (rss / n as f64).sqrt(),
        sigma_mm: sigma2.sqrt(),
        residuals: r.iter().copied().collect(),
        model: model.iter().copied().collect(),
        rank: solved.rank,
        condition_number,
        degeneracies,
        notes,
        iterations,
    })
}

/// Pairs of estimates correlated beyond ±0.95.
fn correlations(active: &[FitParam], unidentified: &[bool], cov: &DMatrix<f64>) -> Vec<String> {
    let mut out = Vec::new();
    for a in 0..active.len() {
        for b in a + 1..active.len() {
            if unidentified[a] || unidentified[b] {
                continue;
            }
            let r = cov[(a, b)] / (cov[(a, a)] * cov[(b, b)]).sqrt();
            if r.abs() > 0.95 {
                out.push(format!(
                    "{} and {} are correlated (r = {r:+.3}): the data see mostly a combination \
                     of them",
                    active[a].key(),
                    active[b].key()
                ));
            }
        }
    }
    out
}

/// The degeneracies the model has in principle, as combinations in the deviations' units.
/// `p` places the pins (the spec's plus its offsets).
pub fn degeneracy_combinations(rig: &Rig, p: &Params) -> Vec<(&'static str, Vec<(FitParam, f64)>)> {
    let d = p.deviation();
    let (f, e) = (rig.pin_f + d.pin_f, rig.pin_e + d.pin_e);
    // Turning both pins counter-clockwise about O by δ (radians) moves them by δ·(−y, x); the
    // body frame then sees the pins of angle θ + δ: the same as a phase offset of δ.
    let d = 1f64.to_radians();
    vec![
        (
            "turning both pins about O by δ is the same as a phase offset δ",
            vec![
                (FitParam::PinFDx, -f.y * d),
                (FitParam::PinFDy, f.x * d),
                (FitParam::PinEDx, -e.y * d),
                (FitParam::PinEDy, e.x * d),
                (FitParam::Phase, -1.0),
            ],
        ),
        (
            "a joint pulley radius change δ is the same as a linear term δ·π/180 mm per degree",
            vec![
                (FitParam::PulleyRadius, 1.0),
                (FitParam::Linear, -std::f64::consts::PI / 180.0),
            ],
        ),
    ]
}

/// The known degeneracies whose deviations are all fitted, with how exactly these data obey
/// them (|J·c| against Σ|c_j|·|J_j|).
fn known_degeneracies(
    data: &Data,
    active: &[FitParam],
    p: &Params,
) -> Result<Vec<String>, FitError> {
    let mut out = Vec::new();
    for (words, combo) in degeneracy_combinations(data.rig, p) {
        if !combo.iter().all(|(q, _)| active.contains(q)) {
            continue;
        }
        let params: Vec<FitParam> = combo.iter().map(|c| c.0).collect();
        let j = data.jacobian(p, &params)?;
        let mut along = DVector::zeros(data.samples.len());
        let mut size = 0.0;
        for (c, (_, k)) in combo.iter().enumerate() {
            along += j.column(c) * *k;
            size += k.abs() * j.column(c).norm();
        }
        out.push(format!(
            "{words} (on these data to {:.1e} of its terms)",
            along.norm() / size
        ));
    }
    Ok(out)
}
