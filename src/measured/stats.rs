//! The paper's figures of a run (Fig. 17): largest and mean |error|, RMS, the error at the end
//! of the range and the hysteresis between directions.
//!
//! Takes a `Log` and one value per sample (measured, predicted or residual, in mm, in the
//! log's sample order); gives `Stats`. No geometry here.

use super::{Direction, Log};
use serde::Serialize;

/// The figures of one set of values over a log (mm).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stats {
    /// Largest |value|.
    pub max_abs_mm: f64,
    /// Mean |value|.
    pub mean_abs_mm: f64,
    /// Root mean square.
    pub rms_mm: f64,
    /// The value at the end of the range: the forward row nearest Θ (the first run's first).
    pub final_mm: f64,
    /// Largest gap between a return stretch and a forward stretch at the same joint angle (the
    /// forward value interpolated linearly); `None` without rows in both directions.
    pub hysteresis_mm: Option<f64>,
}

/// The stretches of one direction: indices into the log's samples, run by run.
pub fn segments(log: &Log) -> Vec<(Direction, Vec<usize>)> {
    let mut out: Vec<(Direction, Vec<usize>)> = Vec::new();
    let mut k = 0;
    for run in &log.runs {
        let mut current: Option<(Direction, Vec<usize>)> = None;
        for s in &run.samples {
            match &mut current {
                Some((d, idx)) if *d == s.direction => idx.push(k),
                _ => {
                    out.extend(current.take());
                    current = Some((s.direction, vec![k]));
                }
            }
            k += 1;
        }
        out.extend(current);
    }
    out
}

/// The figures of `values` (one per sample of `log`).
pub fn of(log: &Log, values: &[f64]) -> Stats {
    let n = values.len().max(1) as f64;
    let joints: Vec<f64> = log.samples().map(|s| s.joint).collect();
    let forward: Vec<bool> = log
        .samples()
        .map(|s| s.direction == Direction::Forward)
        .collect();
    // The largest joint angle among forward rows (any row when there are none); the first such.
    let pick = |only_forward: bool| {
        (0..values.len())
            .filter(|&i| !only_forward || forward[i])
            .fold(None, |best: Option<usize>, i| match best {
                Some(b) if joints[b] >= joints[i] => Some(b),
                _ => Some(i),
            })
    };
    let end = pick(true).or(pick(false));
    Stats {
        max_abs_mm: values.iter().fold(0.0, |m, v| m.max(v.abs())),
        mean_abs_mm: values.iter().map(|v| v.abs()).sum::<f64>() / n,
        rms_mm: (values.iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
        final_mm: end.map_or(0.0, |i| values[i]),
        hysteresis_mm: hysteresis(log, &joints, values),
    }
}

fn hysteresis(log: &Log, joints: &[f64], values: &[f64]) -> Option<f64> {
    let segs = segments(log);
    let mut gap: Option<f64> = None;
    for (_, back) in segs.iter().filter(|s| s.0 == Direction::Back) {
        for (_, fwd) in segs.iter().filter(|s| s.0 == Direction::Forward) {
            for &b in back {
                if let Some(f) = interpolate(fwd, joints, values, joints[b]) {
                    let g = (values[b] - f).abs();
                    gap = Some(gap.map_or(g, |m| m.max(g)));
                }
            }
        }
    }
    gap
}

/// The forward stretch's value at `joint`, when it covers `joint`: linear between the first two
/// neighbouring rows that bracket it. A stretch's angles increase strictly (`log::parse` refuses
/// a step against its row's direction), so the bracket is found by bisection: a million-row log
/// takes milliseconds, where a scan per return row took hours.
fn interpolate(idx: &[usize], joints: &[f64], values: &[f64], joint: f64) -> Option<f64> {
    let above = idx.partition_point(|&i| joints[i] < joint);
    let (a, b) = match above {
        0 if idx.len() > 1 && joints[idx[0]] == joint => (idx[0], idx[1]),
        0 => return None,
        k if k == idx.len() => return None,
        k => (idx[k - 1], idx[k]),
    };
    let t = (joint - joints[a]) / (joints[b] - joints[a]);
    Some(values[a] + t * (values[b] - values[a]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measured::{Run, Sample};

    fn sample(deg: f64, direction: Direction) -> Sample {
        Sample {
            joint: deg.to_radians(),
            direction,
            turn: 0.0,
            length: None,
            upper: None,
            line: 0,
        }
    }

    /// Forward values 0, 1, 2 at 0°, 10°, 20° and return values 3 at 15° and 1 at 5°: the forward
    /// branch is 1.5 and 0.5 there, so the gap is 1.5 at 15°.
    #[test]
    fn figures_by_hand() {
        let f = Direction::Forward;
        let b = Direction::Back;
        let log = Log {
            runs: vec![Run {
                file: "t".into(),
                samples: vec![
                    sample(0.0, f),
                    sample(10.0, f),
                    sample(20.0, f),
                    sample(15.0, b),
                    sample(5.0, b),
                ],
            }],
        };
        let values = [0.0, 1.0, 2.0, 3.0, -1.0];
        let s = of(&log, &values);
        assert_eq!(s.max_abs_mm, 3.0);
        assert_eq!(s.mean_abs_mm, 7.0 / 5.0);
        assert_eq!(s.rms_mm, (15.0f64 / 5.0).sqrt());
        assert_eq!(s.final_mm, 2.0);
        assert_eq!(s.hysteresis_mm, Some(1.5));
        assert_eq!(segments(&log).len(), 2);
    }
    /// The bisection finds the bracket a scan over every pair of neighbours finds, at the rows,
    /// between them, at both ends and outside.
    #[test]
    fn interpolation_brackets_like_a_scan() {
        let joints: Vec<f64> = (0..50).map(|i| (i as f64).powf(1.3)).collect();
        let values: Vec<f64> = joints.iter().map(|j| (j * 0.7).sin()).collect();
        let idx: Vec<usize> = (0..joints.len()).collect();
        let scan = |joint: f64| {
            idx.windows(2).find_map(|w| {
                let (a, b) = (w[0], w[1]);
                (joints[a] <= joint && joint <= joints[b]).then(|| {
                    values[a]
                        + (joint - joints[a]) / (joints[b] - joints[a]) * (values[b] - values[a])
                })
            })
        };
        let probes = joints.iter().copied().chain([-1.0, 0.5, 7.77, 100.0, 1e9]);
        for joint in probes {
            assert_eq!(
                interpolate(&idx, &joints, &values, joint),
                scan(joint),
                "at {joint}"
            );
        }
        assert_eq!(interpolate(&idx[..1], &joints, &values, 0.0), None);
    }
}
