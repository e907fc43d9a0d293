//! Measured against predicted: one log on one rig, every figure the outputs show.
//!
//! Takes a `Rig`, a `Log` and the deviations to fit; gives a `Comparison`: the observations,
//! the nominal prediction at the same rows and on a fine grid, the statistics of each, the
//! coupling angles and the fit.

use super::fit::{self, Fit, FitError};
use super::stats::{self, Stats};
use super::{Direction, FitParam, Log, Params, Rig, Sample};

/// The joint step of the predicted curve on the drawing (radians).
const CURVE_STEP: f64 = 0.25 * std::f64::consts::PI / 180.0;

/// Upper-joint coupling angles (degrees).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct UpperCoupling {
    /// Largest |upper_joint| logged, when the log has the column.
    pub measured_deg: Option<f64>,
    /// Largest |length| / r_upper, when the log has lengths.
    pub from_length_deg: Option<f64>,
    /// Largest |predicted error| / r_upper at the logged angles.
    pub predicted_deg: f64,
    /// r1·Θ / r_upper: the coupling with a circular pulley (no compensation).
    pub uncompensated_deg: f64,
}

/// A log compared with its rig's prediction.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The log.
    pub log: Log,
    /// The observation of every row (mm; `Rig::observed`).
    pub observed: Vec<f64>,
    /// The nominal prediction at every row (mm).
    pub predicted: Vec<f64>,
    /// The nominal prediction over the whole range (joint radians, mm), from the log's reference.
    pub curve: Vec<(f64, f64)>,
    /// Figures of the observations.
    pub measured: Stats,
    /// Figures of the prediction at the same rows.
    pub predicted_stats: Stats,
    /// Figures of observation − prediction.
    pub difference: Stats,
    /// The coupling angles.
    pub coupling: UpperCoupling,
    /// The fit.
    pub fit: Fit,
    /// True when the fitted set was the default.
    pub default_fit: bool,
    /// Rows with a length reading, rows with an upper-joint reading.
    pub readings: (usize, usize),
    /// The upper joint's pulley radius (mm).
    pub upper_radius: f64,
}

/// Compares `log` with `rig` over a joint range of `range` radians and fits `asked` (the
/// default set, `fit::DEFAULT`, when `None`).
pub fn compare(
    rig: &Rig,
    log: Log,
    range: f64,
    asked: Option<&[FitParam]>,
) -> Result<Comparison, FitError> {
    let samples: Vec<Sample> = log.samples().copied().collect();
    let reference = *log.reference().ok_or(FitError::Empty)?;
    let nominal = Params::default();
    let no_path = || FitError::NoPath("none".into());
    let predicted = rig
        .predict(&samples, &reference, &nominal)
        .ok_or_else(no_path)?;
    let observed: Vec<f64> = samples
        .iter()
        .map(|s| rig.observed(s).ok_or(FitError::NoReading(s.line)))
        .collect::<Result<_, _>>()?;
    let curve = predicted_curve(rig, range, &reference).ok_or_else(no_path)?;
    let fit = fit::fit(rig, &log, asked.unwrap_or(&fit::DEFAULT))?;
    let difference: Vec<f64> = observed
        .iter()
        .zip(&predicted)
        .map(|(o, p)| o - p)
        .collect();
    let to_deg = |mm: f64| (mm / rig.upper_radius).to_degrees();
    let peak = |v: &mut dyn Iterator<Item = f64>| {
        v.fold(None, |m: Option<f64>, x| {
            Some(m.map_or(x.abs(), |m| m.max(x.abs())))
        })
    };
    let coupling = UpperCoupling {
        measured_deg: peak(&mut samples.iter().filter_map(|s| s.upper.map(f64::to_degrees))),
        from_length_deg: peak(&mut samples.iter().filter_map(|s| s.length.map(to_deg))),
        predicted_deg: peak(&mut predicted.iter().map(|p| to_deg(*p))).unwrap_or(0.0),
        uncompensated_deg: to_deg(rig.r1 * range),
    };
    Ok(Comparison {
        measured: stats::of(&log, &observed),
        predicted_stats: stats::of(&log, &predicted),
        difference: stats::of(&log, &difference),
        readings: (
            samples.iter().filter(|s| s.length.is_some()).count(),
            samples.iter().filter(|s| s.upper.is_some()).count(),
        ),
        default_fit: asked.is_none(),
        upper_radius: rig.upper_radius,
        log,
        observed,
        predicted,
        curve,
        coupling,
        fit,
    })
}

/// The nominal prediction every `CURVE_STEP` over [0, range], from `reference`.
fn predicted_curve(rig: &Rig, range: f64, reference: &Sample) -> Option<Vec<(f64, f64)>> {
    let count = (range / CURVE_STEP).ceil().max(1.0) as usize;
    let grid: Vec<Sample> = (0..=count)
        .map(|i| Sample {
            joint: range * i as f64 / count as f64,
            direction: Direction::Forward,
            ..*reference
        })
        .collect();
    let values = rig.predict(&grid, reference, &Params::default())?;
    Some(grid.iter().map(|s| s.joint).zip(values).collect())
}
