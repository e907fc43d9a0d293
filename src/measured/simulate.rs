//! Bench logs no one typed in: a deviated rig run through the exact cable-length model, with
//! seeded Gaussian noise.
//!
//! Takes a `Rig`, the deviations (`parse_perturb`: `pin_f=+0.2,-0.1;phase=0.3;backlash=0.4`),
//! the noise σ, a seed, the joint step and the joint range; gives the text of a log (the same
//! CSV `log` reads): a forward run 0 → Θ and, by default, the way back Θ → 0, columns
//! `joint_deg,direction,length_mm,upper_joint_deg`. The length reading carries noise σ on every
//! row (the encoder's zero is set before the first row, so that row reads 0 up to its noise;
//! `length_offset` absorbs it); the upper joint sees the cable's change without the encoder's
//! offset, Δ / r_upper, with noise σ / r_upper. The same seed gives the same bytes
//! (ChaCha8, Box–Muller).

use super::{Direction, FitParam, PARAMS, Params, Rig, Sample};
use crate::geom::eps;
use crate::geom::format::fixed;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    /// The rig's deviations from the spec.
    pub truth: Params,
    /// The reading's noise σ (mm).
    pub noise_mm: f64,
    /// The RNG seed.
    pub seed: u64,
    /// The joint step between rows (degrees).
    pub step_deg: f64,
    /// Also the way back.
    pub both_ways: bool,
}

/// Why a simulation could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimulateError {
    /// The `--perturb` text is malformed.
    #[error("--perturb at character {column}: `{item}`: expected {expected}")]
    Perturb {
        /// Where the item starts (from 1).
        column: usize,
        /// The item.
        item: String,
        /// What was expected.
        expected: String,
    },
    /// The deviated rig has no cable path.
    #[error(
        "the deviated rig has no cable path (or no finite length) at some angle (a pin moved \
         into the pulley?)"
    )]
    NoPath,
    /// A bad step or noise.
    #[error("{0}")]
    Setting(String),
}

/// The deviations of a `--perturb` text: `name=value` items separated by `;`, `pin_f` and
/// `pin_e` with two values `dx,dy`; names as `FitParam::parse_name` takes them.
pub fn parse_perturb(text: &str) -> Result<Params, SimulateError> {
    let mut p = Params::default();
    let mut start = 0;
    for item in text.split(';') {
        let column = start + (item.len() - item.trim_start().len()) + 1;
        start += item.len() + 1;
        let item = item.trim();
        if item.is_empty() {
            continue;
        }
        let bad = |expected: String| SimulateError::Perturb {
            column,
            item: item.to_string(),
            expected,
        };
        let (name, values) = item
            .split_once('=')
            .ok_or_else(|| bad("name=value".into()))?;
        let params = FitParam::parse_name(name.trim())
            .ok_or_else(|| bad(format!("a deviation name: {}", FitParam::names())))?;
        let values: Result<Vec<f64>, _> = values.split(',').map(|v| v.trim().parse()).collect();
        let limit = params[0].perturb_limit();
        let values = values
            .ok()
            .filter(|v| v.len() == params.len() && v.iter().all(|x: &f64| x.abs() <= limit))
            .ok_or_else(|| {
                bad(format!(
                    "{} number{} within ±{limit} {} after `{}=`",
                    params.len(),
                    if params.len() > 1 { "s (dx,dy)" } else { "" },
                    params[0].unit(),
                    name.trim()
                ))
            })?;
        for (q, v) in params.iter().zip(values) {
            p.set(*q, v);
        }
    }
    Ok(p)
}

/// The most rows a simulated run has each way.
pub const MAX_ROWS: f64 = 1e6;

/// The largest noise σ (mm).
pub const MAX_NOISE_MM: f64 = 100.0;

/// A standard normal deviate (Box–Muller on two uniform draws in (0, 1]).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The rows of the simulated runs (radians), forward then back.
fn rows(range: f64, step_deg: f64, both_ways: bool) -> Vec<Sample> {
    let count = (range.to_degrees() / step_deg - eps::WHOLE_COUNT)
        .ceil()
        .max(1.0) as usize;
    let at = |i: usize| range * i as f64 / count as f64;
    let sample = |joint, direction, turn| Sample {
        joint,
        direction,
        turn,
        length: None,
        upper: None,
        line: 0,
    };
    let mut out: Vec<Sample> = (0..=count)
        .map(|i| sample(at(i), Direction::Forward, 0.0))
        .collect();
    if both_ways {
        out.extend(
            (0..=count)
                .rev()
                .map(|i| sample(at(i), Direction::Back, range)),
        );
    }
    out
}

/// The log text of `sim` on `rig` over a joint range of `range` radians; `title` goes into the
/// first comment line.
pub fn simulate(
    rig: &Rig,
    range: f64,
    sim: &Simulation,
    title: &str,
) -> Result<String, SimulateError> {
    if !(sim.step_deg > 0.0 && sim.step_deg.is_finite()) {
        return Err(SimulateError::Setting(format!(
            "--step-deg {}: expected a positive number of degrees",
            sim.step_deg
        )));
    }
    let rows_each_way = range.to_degrees() / sim.step_deg;
    if rows_each_way > MAX_ROWS {
        return Err(SimulateError::Setting(format!(
            "--step-deg {}: {} rows over the joint range of {}°: expected a step of at least {}° \
             (at most {MAX_ROWS} rows each way)",
            sim.step_deg,
            rows_each_way.ceil(),
            crate::geom::format::short(range.to_degrees(), 6),
            crate::geom::format::short(range.to_degrees() / MAX_ROWS, 9)
        )));
    }
    if !(sim.noise_mm >= 0.0 && sim.noise_mm <= MAX_NOISE_MM) {
        return Err(SimulateError::Setting(format!(
            "--noise {}: expected a σ in [0, {MAX_NOISE_MM}] mm",
            sim.noise_mm
        )));
    }
    let samples = rows(range, sim.step_deg, sim.both_ways);
    let reference = samples[0];
    let length = rig
        .predict(&samples, &reference, &sim.truth)
        .filter(|l| l.iter().all(|v| v.is_finite()))
        .ok_or(SimulateError::NoPath)?;
    let offset = sim.truth.get(FitParam::LengthOffset);
    let mut rng = ChaCha8Rng::seed_from_u64(sim.seed);
    let mut text = format!("# {title}\n# {}\n", settings(sim));
    text += "joint_deg,direction,length_mm,upper_joint_deg\n";
    for (s, l) in samples.iter().zip(&length) {
        let reading = l + sim.noise_mm * normal(&mut rng);
        let upper = ((l - offset) + sim.noise_mm * normal(&mut rng)) / rig.upper_radius;
        let direction = match s.direction {
            Direction::Forward => "+1",
            Direction::Back => "-1",
        };
        text += &format!(
            "{},{direction},{},{}\n",
            fixed(s.joint.to_degrees(), 6),
            fixed(reading, 6),
            fixed(upper.to_degrees(), 6)
        );
    }
    Ok(text)
}

/// The simulation's settings as one comment line.
fn settings(sim: &Simulation) -> String {
    let truth: Vec<String> = (0..PARAMS)
        .map(|i| FitParam::ALL[i])
        .filter(|q| sim.truth.get(*q) != 0.0)
        .map(|q| format!("{}={}", q.key(), sim.truth.get(q)))
        .collect();
    format!(
        "deviations: {}; noise σ = {} mm; seed {}; step {}°; {}",
        if truth.is_empty() {
            "none".to_string()
        } else {
            truth.join(", ")
        },
        sim.noise_mm,
        sim.seed,
        sim.step_deg,
        if sim.both_ways {
            "forward and back"
        } else {
            "forward only"
        }
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perturb_text() {
        let p = parse_perturb("pin_f=+0.2,-0.1; phase=0.3;backlash=0.4").expect("parses");
        assert_eq!(p.get(FitParam::PinFDx), 0.2);
        assert_eq!(p.get(FitParam::PinFDy), -0.1);
        assert_eq!(p.get(FitParam::Phase), 0.3);
        assert_eq!(p.get(FitParam::Backlash), 0.4);
        let e = parse_perturb("phase=0.3;pin_e=1").unwrap_err();
        assert!(
            matches!(&e, SimulateError::Perturb { column: 11, .. }),
            "{e}"
        );
        assert!(parse_perturb("kerf=0.1").is_err());
        assert!(parse_perturb("phase=nan").is_err());
        let e = parse_perturb("pin_f=1e308,0").unwrap_err();
        assert_eq!(
            e.to_string(),
            "--perturb at character 1: `pin_f=1e308,0`: expected 2 numbers (dx,dy) within ±100 mm \
             after `pin_f=`"
        );
        assert!(parse_perturb("phase=180").is_ok());
        assert!(parse_perturb("phase=180.5").is_err());
    }

    /// Box–Muller draws have mean 0 and variance 1 (10 000 draws: within 4 standard errors).
    #[test]
    fn normal_draws() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let x: Vec<f64> = (0..10_000).map(|_| normal(&mut rng)).collect();
        let mean = x.iter().sum::<f64>() / 1e4;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 1e4;
        assert!(mean.abs() < 4.0 * 0.01, "{mean}");
        assert!((var - 1.0).abs() < 4.0 * 2f64.sqrt() * 0.01, "{var}");
    }

    #[test]
    fn rows_end_on_the_range() {
        let r = rows(90f64.to_radians(), 1.0, true);
        assert_eq!(r.len(), 182);
        assert_eq!(r[90].joint, 90f64.to_radians());
        assert_eq!(r[91].direction, Direction::Back);
    }
}
