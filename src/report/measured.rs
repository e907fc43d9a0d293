//! measured.json: every figure of a `Comparison`.
//!
//! Takes a `Comparison`; gives the JSON text. Keys fixed by the conventions (`measured` module
//! docs): `stats` (`max_abs_mm`, `mean_abs_mm`, `rms_mm`, `final_mm`, `hysteresis_mm`) of the
//! measurement, `fit` with one `{value, std_error}` (or `null`) per deviation and
//! `residual_rms_mm`, `fit_notes` with the reason for every `null`; beside them the prediction's
//! figures at the same rows, the coupling angles, the identifiability and the runs.

use crate::geom::format::norm_zero;
use crate::measured::compare::{Comparison, UpperCoupling};
use crate::measured::stats::Stats;
use crate::measured::{FitParam, PARAMS};
use serde::Serialize;

#[derive(Serialize)]
struct EstimateEntry {
    value: f64,
    std_error: f64,
}

type Slot = Option<EstimateEntry>;

#[derive(Serialize)]
struct FitJson {
    pin_f_dx: Slot,
    pin_f_dy: Slot,
    pin_e_dx: Slot,
    pin_e_dy: Slot,
    outline_offset: Slot,
    pulley_radius_delta: Slot,
    phase_deg: Slot,
    backlash_deg: Slot,
    length_offset: Slot,
    linear_mm_per_deg: Slot,
    residual_rms_mm: f64,
}

#[derive(Serialize)]
struct Identifiability {
    fitted: Vec<&'static str>,
    default_set: bool,
    rows: usize,
    rank: usize,
    condition_number: Option<f64>,
    sigma_mm: f64,
    iterations: usize,
    trustworthy: bool,
    degeneracies: Vec<String>,
}

#[derive(Serialize)]
struct RunJson {
    file: String,
    rows: usize,
    forward_rows: usize,
    back_rows: usize,
}

#[derive(Serialize)]
struct Measured<'a> {
    stats: Stats,
    predicted: Stats,
    difference: Stats,
    coupling: UpperCoupling,
    fit: FitJson,
    fit_notes: &'a [String],
    identifiability: Identifiability,
    runs: Vec<RunJson>,
}

fn stats(s: &Stats) -> Stats {
    Stats {
        max_abs_mm: norm_zero(s.max_abs_mm),
        mean_abs_mm: norm_zero(s.mean_abs_mm),
        rms_mm: norm_zero(s.rms_mm),
        final_mm: norm_zero(s.final_mm),
        hysteresis_mm: s.hysteresis_mm.map(norm_zero),
    }
}

fn fit_json(c: &Comparison) -> FitJson {
    let slot = |p: FitParam| -> Slot {
        c.fit.estimates[p as usize].map(|e| EstimateEntry {
            value: norm_zero(e.value),
            std_error: norm_zero(e.std_error),
        })
    };
    let [a, b, d, e, f, g, h, i, j, k]: [FitParam; PARAMS] = FitParam::ALL;
    FitJson {
        pin_f_dx: slot(a),
        pin_f_dy: slot(b),
        pin_e_dx: slot(d),
        pin_e_dy: slot(e),
        outline_offset: slot(f),
        pulley_radius_delta: slot(g),
        phase_deg: slot(h),
        backlash_deg: slot(i),
        length_offset: slot(j),
        linear_mm_per_deg: slot(k),
        residual_rms_mm: norm_zero(c.fit.residual_rms_mm),
    }
}

/// The notes of `measured.json`: the fit's, and "not fitted" for each deviation not asked.
pub fn notes(c: &Comparison) -> Vec<String> {
    let mut out: Vec<String> = FitParam::ALL
        .iter()
        .filter(|p| !c.fit.asked.contains(p))
        .map(|p| format!("{}: null: not fitted (not in --fit)", p.key()))
        .collect();
    out.extend(c.fit.notes.iter().cloned());
    out
}

/// The text of measured.json.
pub fn to_string(c: &Comparison) -> String {
    use crate::measured::Direction;
    let notes = notes(c);
    let runs = c
        .log
        .runs
        .iter()
        .map(|r| {
            let back = r
                .samples
                .iter()
                .filter(|s| s.direction == Direction::Back)
                .count();
            RunJson {
                file: r.file.display().to_string(),
                rows: r.samples.len(),
                forward_rows: r.samples.len() - back,
                back_rows: back,
            }
        })
        .collect();
    let doc = Measured {
        stats: stats(&c.measured),
        predicted: stats(&c.predicted_stats),
        difference: stats(&c.difference),
        coupling: c.coupling,
        fit: fit_json(c),
        fit_notes: &notes,
        identifiability: Identifiability {
            fitted: c.fit.asked.iter().map(|p| p.key()).collect(),
            default_set: c.default_fit,
            rows: c.observed.len(),
            rank: c.fit.rank,
            condition_number: c.fit.condition_number,
            sigma_mm: norm_zero(c.fit.sigma_mm),
            iterations: c.fit.iterations,
            trustworthy: c.fit.trustworthy,
            degeneracies: c.fit.degeneracies.clone(),
        },
        runs,
    };
    let mut s = serde_json::to_string_pretty(&doc).expect("invariant: plain data serialises");
    s.push('\n');
    s
}
