//! One axis of a chart: a data range, where a value falls across it (0 at the low end, 1 at the
//! high end), and its ticks with their labels.
//!
//! Takes data values; gives fractions and labelled ticks. Safe for any input: non-finite values
//! are left out of a range and have no place on it, an empty range (one value, or none) is
//! widened, ranges as wide as ±1e308 are measured by halves so that nothing overflows, and the
//! ticks come from a bounded loop, at most `MAX_TICKS` of them.
//!
//! Layout: the step rule (`Ladder`, `TickRule`, `nice_step`), the ticks of a step
//! (`linear_ticks`) and of a log axis (`log_ticks`), the labels' number format, then `PlotAxis`
//! and its constructors (`exact`, `bare`, `padded`, `nice`, `log`).

use crate::geom::eps;
use crate::geom::format::{fixed, norm_zero};

/// At most this many ticks on an axis, whatever its range.
pub(crate) const MAX_TICKS: usize = 12;

/// A range narrower than this (or than `eps::EMPTY_RANGE` of its largest magnitude) is empty:
/// one value. The floor of f64's range (the relative test fails at 0), not a rounding level.
const MIN_SPAN: f64 = 1e-300;

/// The mantissas a tick step may have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Ladder {
    /// 1, 1.5, 2, 2.5, 3, 5 × 10^k: angle axes (1.5 gives 15° over 90°).
    Fine,
    /// 1, 2, 5 × 10^k.
    Decade,
}

impl Ladder {
    fn mantissas(self) -> &'static [f64] {
        match self {
            Ladder::Fine => &[1.0, 1.5, 2.0, 2.5, 3.0, 5.0],
            Ladder::Decade => &[1.0, 2.0, 5.0],
        }
    }
}

/// How an axis is ticked: steps from `ladder` that cut its range into at most about `count`
/// intervals (`count` is taken within 2 … `MAX_TICKS` − 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TickRule {
    pub(crate) count: f64,
    pub(crate) ladder: Ladder,
}

impl TickRule {
    /// About `count` intervals at 1, 1.5, 2, 2.5, 3, 5 × 10^k.
    pub(crate) const fn fine(count: f64) -> TickRule {
        TickRule {
            count,
            ladder: Ladder::Fine,
        }
    }

    /// About `count` intervals at 1, 2, 5 × 10^k.
    pub(crate) const fn decade(count: f64) -> TickRule {
        TickRule {
            count,
            ladder: Ladder::Decade,
        }
    }
}

/// The tick step of `lo … hi`: the smallest m × 10^k, m from the rule's ladder (else 10), that
/// is at least (hi − lo) / count. `None` when there is none: an empty, reversed or non-finite
/// range, or a step beyond the largest `f64`.
///
/// The span is taken as hi / count − lo / count, which is finite for any finite ends.
pub(crate) fn nice_step(lo: f64, hi: f64, rule: TickRule) -> Option<f64> {
    let count = rule.count.clamp(2.0, (MAX_TICKS - 1) as f64);
    let raw = hi / count - lo / count;
    if !(raw.is_finite() && raw >= f64::MIN_POSITIVE) {
        return None;
    }
    let mag = 10f64.powi(raw.log10().floor() as i32);
    let mantissa = raw / mag;
    let nice = (rule.ladder.mantissas().iter().copied())
        .find(|&m| m >= mantissa - eps::WHOLE_COUNT)
        .unwrap_or(10.0);
    let step = nice * mag;
    (step.is_finite() && step > 0.0).then_some(step)
}

/// The multiples of `step` in `lo … hi` (to 1e−9 of a step), at most `MAX_TICKS` of them
/// (every second, third … when there would be more), strictly increasing: multiples that round
/// to the same `f64` (a step below the values' resolution) are kept once.
pub(crate) fn linear_ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step - eps::WHOLE_COUNT).ceil();
    let last = (hi / step + eps::WHOLE_COUNT).floor();
    if !(first.is_finite() && last.is_finite() && first <= last) {
        return Vec::new();
    }
    let stride = ((last - first + 1.0) / MAX_TICKS as f64).ceil().max(1.0);
    let mut out: Vec<f64> = Vec::with_capacity(MAX_TICKS);
    for k in 0..MAX_TICKS {
        let i = first + stride * k as f64;
        if i > last {
            break;
        }
        let v = norm_zero(i * step);
        if v.is_finite() && out.last().is_none_or(|&p| v > p) {
            out.push(v);
        }
    }
    out
}

/// Ticks of a log axis over 10^lo … 10^hi, as (log10 of the value, label): 1, 2 and 5 × 10^k
/// when that gives at most `MAX_TICKS`, else 10^k for every d-th k (d = 1, 2, 5, 10, …, the
/// smallest that gives at most `MAX_TICKS`). `lo` and `hi` are taken within −330 … 310 (every
/// positive `f64` is in there).
pub(crate) fn log_ticks(lo: f64, hi: f64) -> Vec<(f64, String)> {
    let (lo, hi) = (lo.clamp(-330.0, 310.0), hi.clamp(-330.0, 310.0));
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return Vec::new();
    }
    let (k0, k1) = (lo.floor() as i32, hi.ceil() as i32);
    let pick = |multiples: &[f64], every: i32| -> Vec<(f64, String)> {
        let mut out = Vec::new();
        for k in (k0..=k1).filter(|k| k.rem_euclid(every) == 0) {
            for &m in multiples {
                let t = m.log10() + f64::from(k);
                if (lo - eps::WHOLE_COUNT..=hi + eps::WHOLE_COUNT).contains(&t) {
                    out.push((t, log_label(m, k)));
                }
            }
        }
        out
    };
    let all = pick(&[1.0, 2.0, 5.0], 1);
    if all.len() <= MAX_TICKS {
        return all;
    }
    // k1 − k0 ≤ 640 decades, so d = 100 already leaves at most 7.
    for every in [1, 2, 5, 10, 20, 50, 100] {
        let decades = pick(&[1.0], every);
        if decades.len() <= MAX_TICKS {
            return decades;
        }
    }
    Vec::new()
}

/// m × 10^k as a label: fixed decimals from 10^−6 to 10^8, else "5e-7", "1e12".
fn log_label(m: f64, k: i32) -> String {
    if (-6..=8).contains(&k) {
        fixed(m * 10f64.powi(k), (-k).max(0) as usize)
    } else {
        format!("{m}e{k}")
    }
}

/// How the labels of a linear axis print its ticks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LabelFormat {
    /// This many decimals: every multiple of the step exactly.
    Fixed(usize),
    /// Scientific, this many mantissa decimals: for steps below 1e−6 or ticks of 1e9 and more.
    Exp(usize),
}

impl LabelFormat {
    /// Fixed decimals when at most 6 print the step exactly and no tick reaches 1e9; else
    /// scientific with the digits that tell one step from the next.
    fn of(step: f64, ticks: &[f64]) -> LabelFormat {
        let largest = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let exact = (0..=6).find(|&d| {
            let scaled = step * 10f64.powi(d);
            scaled.round() >= 1.0 && (scaled - scaled.round()).abs() < eps::PRINTED_DIGITS * scaled
        });
        match exact {
            Some(d) if largest < 1e9 => LabelFormat::Fixed(d as usize),
            _ => LabelFormat::Exp((magnitude(largest) - magnitude(step)).clamp(0, 15) as usize),
        }
    }

    fn label(self, v: f64) -> String {
        match self {
            LabelFormat::Fixed(d) => fixed(v, d),
            LabelFormat::Exp(_) if v == 0.0 => "0".to_string(),
            LabelFormat::Exp(d) => format!("{v:.d$e}"),
        }
    }
}

/// The decimal exponent of `v` (0 for 0 or a non-finite value).
fn magnitude(v: f64) -> i32 {
    if v.is_finite() && v > 0.0 {
        v.log10().floor() as i32
    } else {
        0
    }
}

/// The finite extent of `values`, `None` when there is no finite value.
fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    (values.into_iter())
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((v.min(lo), v.max(hi))),
        })
}

/// Half of hi − lo, finite for any finite ends.
fn half_span(lo: f64, hi: f64) -> f64 {
    hi / 2.0 - lo / 2.0
}

/// `lo … hi` unless it is empty (narrower than `MIN_SPAN` or `eps::EMPTY_RANGE` of its magnitude): then
/// the value ± max(5 % of it, 0.5). No finite value gives −0.5 … 0.5.
fn widened(range: Option<(f64, f64)>) -> (f64, f64) {
    let (lo, hi) = range.unwrap_or((0.0, 0.0));
    let half = half_span(lo, hi);
    if half >= MIN_SPAN / 2.0 && half >= 0.5 * eps::EMPTY_RANGE * lo.abs().max(hi.abs()) {
        return (lo, hi);
    }
    let mid = lo / 2.0 + hi / 2.0;
    let pad = (0.05 * mid.abs()).max(0.5);
    (clamped(mid - pad), clamped(mid + pad))
}

fn clamped(v: f64) -> f64 {
    v.clamp(-f64::MAX, f64::MAX)
}

/// An axis: the range across the frame (log10 of the values on a log axis) and its ticks.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PlotAxis {
    lo: f64,
    hi: f64,
    /// On a log axis, the smallest value drawn (smaller ones are drawn there).
    log_floor: Option<f64>,
    /// (position in axis units, label with an ASCII minus).
    ticks: Vec<(f64, String)>,
    /// How a linear axis' labels print (`None` on a log axis and an axis without ticks).
    format: Option<LabelFormat>,
}

impl PlotAxis {
    /// Over `lo … hi` exactly (widened when empty), ticked by `rule`.
    pub(crate) fn exact(lo: f64, hi: f64, rule: TickRule) -> PlotAxis {
        let range = (lo.is_finite() && hi.is_finite() && lo <= hi).then_some((lo, hi));
        PlotAxis::linear(widened(range), rule)
    }

    /// Over `lo … hi` exactly (widened when empty), with no ticks: a dimension drawn to scale.
    pub(crate) fn bare(lo: f64, hi: f64) -> PlotAxis {
        let range = (lo.is_finite() && hi.is_finite() && lo <= hi).then_some((lo, hi));
        let (lo, hi) = widened(range);
        PlotAxis {
            lo,
            hi,
            log_floor: None,
            ticks: Vec::new(),
            format: None,
        }
    }

    /// Over the finite `values` with `margin` × their span added each side.
    pub(crate) fn padded(
        values: impl IntoIterator<Item = f64>,
        margin: f64,
        rule: TickRule,
    ) -> Self {
        PlotAxis::linear(padded(extent(values), margin), rule)
    }

    /// Over the finite `values`, widened outwards to whole steps of `rule` (at least one).
    pub(crate) fn nice(values: impl IntoIterator<Item = f64>, rule: TickRule) -> PlotAxis {
        let (lo, hi) = widened(extent(values));
        let Some(step) = nice_step(lo, hi, rule) else {
            return PlotAxis::linear((lo, hi), rule);
        };
        let nice_lo = clamped((lo / step).floor() * step);
        let nice_hi = clamped((hi / step).ceil() * step);
        let nice_hi = if nice_hi > nice_lo {
            nice_hi
        } else {
            clamped(nice_lo + step)
        };
        PlotAxis::stepped(nice_lo, nice_hi, step)
    }

    /// A log axis over the finite `values` (those below `floor` at `floor`), with `margin` × its
    /// span in decades added each side.
    pub(crate) fn log(values: impl IntoIterator<Item = f64>, floor: f64, margin: f64) -> Self {
        let floor = if floor.is_finite() && floor > 0.0 {
            floor
        } else {
            f64::MIN_POSITIVE
        };
        let decades = (values.into_iter()).filter_map(|v| log_of(v, floor));
        let (lo, hi) = padded(extent(decades), margin);
        PlotAxis {
            lo,
            hi,
            log_floor: Some(floor),
            ticks: log_ticks(lo, hi),
            format: None,
        }
    }

    fn linear((lo, hi): (f64, f64), rule: TickRule) -> PlotAxis {
        match nice_step(lo, hi, rule) {
            Some(step) => PlotAxis::stepped(lo, hi, step),
            None => PlotAxis {
                lo,
                hi,
                log_floor: None,
                ticks: Vec::new(),
                format: None,
            },
        }
    }

    fn stepped(lo: f64, hi: f64, step: f64) -> PlotAxis {
        let at = linear_ticks(lo, hi, step);
        let format = LabelFormat::of(step, &at);
        PlotAxis {
            lo,
            hi,
            log_floor: None,
            ticks: at.into_iter().map(|v| (v, format.label(v))).collect(),
            format: Some(format),
        }
    }

    /// The same axis with `offset` added to its labels (a joint's home angle on an axis of its
    /// travel), in the same format; a log axis keeps its labels.
    pub(crate) fn labelled_from(mut self, offset: f64) -> PlotAxis {
        if let Some(format) = self.format.filter(|_| offset != 0.0) {
            for (v, label) in &mut self.ticks {
                *label = format.label(norm_zero(*v + offset));
            }
        }
        self
    }

    /// Where `v` falls: 0 at the low end, 1 at the high end; `None` for a value with no place
    /// (NaN, ±∞).
    pub(crate) fn fraction(&self, v: f64) -> Option<f64> {
        let t = match self.log_floor {
            Some(floor) => log_of(v, floor)?,
            None if v.is_finite() => v,
            None => return None,
        };
        Some(half_span(self.lo, t) / half_span(self.lo, self.hi))
    }

    /// The ticks: (fraction, label with an ASCII minus), low end first.
    pub(crate) fn ticks(&self) -> impl Iterator<Item = (f64, &str)> {
        let span = half_span(self.lo, self.hi);
        (self.ticks.iter()).map(move |(t, label)| (half_span(self.lo, *t) / span, label.as_str()))
    }

    /// Whether `v` lies on the axis, ends included.
    pub(crate) fn contains(&self, v: f64) -> bool {
        self.fraction(v).is_some_and(|f| (0.0..=1.0).contains(&f))
    }

    /// The drawn range, low end first (log10 of the values on a log axis).
    pub(crate) fn range(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }
}

/// log10 of `v`, of `floor` for anything below it (zero and negatives too); `None` for NaN
/// and ±∞.
fn log_of(v: f64, floor: f64) -> Option<f64> {
    v.is_finite().then(|| v.max(floor).log10())
}

/// The widened range with `margin` × its span added each side, within ±`f64::MAX`.
fn padded(range: Option<(f64, f64)>, margin: f64) -> (f64, f64) {
    let (lo, hi) = widened(range);
    let pad = 2.0 * margin.max(0.0) * half_span(lo, hi);
    (clamped(lo - pad), clamped(hi + pad))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    const FINE6: TickRule = TickRule::fine(6.0);
    const DECADE6: TickRule = TickRule::decade(6.0);

    /// Ticks that a frame can show: at most `MAX_TICKS`, strictly increasing, on the axis, with
    /// finite positions and labels no two alike.
    fn assert_drawable(axis: &PlotAxis) {
        let ticks: Vec<(f64, &str)> = axis.ticks().collect();
        assert!(ticks.len() <= MAX_TICKS, "{} ticks", ticks.len());
        for w in ticks.windows(2) {
            assert!(w[0].0 < w[1].0, "not increasing: {ticks:?}");
            assert_ne!(w[0].1, w[1].1, "two ticks labelled alike: {ticks:?}");
        }
        for (f, label) in &ticks {
            assert!((-1e-9..=1.0 + 1e-9).contains(f), "tick {label} at {f}");
            assert!(!label.contains("NaN") && !label.contains("inf"), "{label}");
        }
        let (lo, hi) = axis.range();
        assert!(
            lo.is_finite() && hi.is_finite() && lo < hi,
            "range {lo} … {hi}"
        );
    }

    #[test]
    fn nice_steps_by_hand() {
        // 0 … 0.113 in 6: raw 0.113 / 6 = 0.01883 = 1.883 × 10^−2; the first mantissa ≥ 1.883
        // is 2 on both ladders: 0.02.
        assert_near!(nice_step(0.0, 0.113, FINE6).unwrap(), 0.02, 1e-15);
        assert_near!(nice_step(0.0, 0.113, DECADE6).unwrap(), 0.02, 1e-15);
        // In 5: raw 0.0226 = 2.26 × 10^−2: 2.5 on the fine ladder, 5 on the decade one.
        let fine5 = TickRule::fine(5.0);
        let decade5 = TickRule::decade(5.0);
        assert_near!(nice_step(0.0, 0.113, fine5).unwrap(), 0.025, 1e-15);
        assert_near!(nice_step(0.0, 0.113, decade5).unwrap(), 0.05, 1e-15);
        // 90° in 6: raw 15 = 1.5 × 10: 15° (fine); 2 × 10 = 20 on the decade ladder.
        assert_near!(nice_step(0.0, 90.0, FINE6).unwrap(), 15.0, 1e-12);
        assert_near!(nice_step(0.0, 90.0, DECADE6).unwrap(), 20.0, 1e-12);
        // 120° in 6: raw 20 exactly: 20.
        assert_near!(nice_step(0.0, 120.0, FINE6).unwrap(), 20.0, 1e-12);
        // −0.2 … 0.3 in 6: raw 0.0833 = 8.33 × 10^−2, above every mantissa: 10 × 10^−2 = 0.1.
        assert_near!(nice_step(-0.2, 0.3, FINE6).unwrap(), 0.1, 1e-15);
        // A mantissa of exactly 1: 0 … 60 in 6 is 10.
        assert_near!(nice_step(0.0, 60.0, DECADE6).unwrap(), 10.0, 1e-12);
        // 0 … 36 in 6: raw 6, above 5: the next decade, 10; 0 … 5.4: raw 0.9 → 1.
        assert_near!(nice_step(0.0, 36.0, DECADE6).unwrap(), 10.0, 1e-12);
        assert_near!(nice_step(0.0, 5.4, DECADE6).unwrap(), 1.0, 1e-12);
        // 0 … 6.6: raw 1.1 → 2; 0 … 18: raw 3 → 5 (decade), 3 (fine).
        assert_near!(nice_step(0.0, 6.6, DECADE6).unwrap(), 2.0, 1e-12);
        assert_near!(nice_step(0.0, 18.0, DECADE6).unwrap(), 5.0, 1e-12);
        assert_near!(nice_step(0.0, 18.0, FINE6).unwrap(), 3.0, 1e-12);
        // 0 … 0.18 in 6: raw 0.03 = 3 × 10^−2: 3 on the fine ladder, 5 on the decade one.
        assert_near!(nice_step(0.0, 0.18, FINE6).unwrap(), 0.03, 1e-15);
        assert_near!(nice_step(0.0, 0.18, DECADE6).unwrap(), 0.05, 1e-15);
    }

    #[test]
    fn no_step_for_empty_reversed_or_non_finite_ranges() {
        assert_eq!(nice_step(1.0, 1.0, FINE6), None);
        assert_eq!(nice_step(2.0, 1.0, FINE6), None);
        assert_eq!(nice_step(0.0, f64::NAN, FINE6), None);
        assert_eq!(nice_step(0.0, f64::INFINITY, FINE6), None);
        // The whole f64 line in 2: raw = MAX, whose nice step 2 × 10^308 overflows.
        let two = TickRule::fine(2.0);
        assert_eq!(nice_step(-f64::MAX, f64::MAX, two), None);
        // ±1e308 in 6: raw 1e308 / 6 − (−1e308 / 6) = 3.33 × 10^307 → 5 × 10^307.
        assert_near!(
            nice_step(-1e308, 1e308, DECADE6).unwrap() / 5e307,
            1.0,
            1e-12
        );
    }

    #[test]
    fn ticks_are_bounded_whatever_the_step() {
        // 1e305 multiples of the step: every (1e305 + 1) / 12-th, twelve in all.
        let t = linear_ticks(0.0, 1e300, 1e-5);
        assert_eq!(t.len(), MAX_TICKS, "{t:?}");
        assert!(t.iter().all(|v| (0.0..=1e300).contains(v)), "{t:?}");
        // More multiples than an f64 counts (1e308 / 1e−300): none, at once.
        assert!(linear_ticks(0.0, 1e308, 1e-300).is_empty());
        // A step below the values' resolution: 1e16 + 0.5 is 1e16 in f64.
        let t = linear_ticks(1e16, 1e16 + 2.0, 0.5);
        assert!(t.len() <= 3 && t.windows(2).all(|w| w[0] < w[1]), "{t:?}");
        // A zero or non-finite step gives no ticks (and no division by zero panics).
        assert!(linear_ticks(0.0, 1.0, 0.0).is_empty());
        assert!(linear_ticks(0.0, 1.0, f64::NAN).is_empty());
        assert_eq!(linear_ticks(-0.2, 0.3, 0.1).len(), 6);
    }

    #[test]
    fn an_empty_range_is_widened_around_its_value() {
        let axis = PlotAxis::padded([3.0, 3.0], 0.04, DECADE6);
        let (lo, hi) = axis.range();
        // 3 ± max(5 % of 3, 0.5) = 2.5 … 3.5, then 4 % of 1 each side.
        assert_near!(lo, 2.46, 1e-12);
        assert_near!(hi, 3.54, 1e-12);
        assert_near!(axis.fraction(3.0).unwrap(), 0.5, 1e-12);
        assert_drawable(&axis);
        // No value at all: −0.5 … 0.5.
        let none = PlotAxis::padded(std::iter::empty(), 0.0, DECADE6);
        assert_eq!(none.range(), (-0.5, 0.5));
        assert_drawable(&none);
        assert_drawable(&PlotAxis::exact(7.0, 7.0, FINE6));
        assert_drawable(&PlotAxis::nice([0.0, 0.0], FINE6));
    }

    #[test]
    fn huge_ranges_do_not_overflow() {
        let axis = PlotAxis::padded([-1e308, 1e308], 0.06, DECADE6);
        assert_drawable(&axis);
        assert_near!(axis.fraction(0.0).unwrap(), 0.5, 1e-12);
        assert_near!(axis.fraction(1e308).unwrap(), 1.0 - 0.06 / 1.12, 1e-12);
        // Ticks at −1e308, −5e307, 0, 5e307, 1e308 (step 5e307), in scientific labels.
        let labels: Vec<&str> = axis.ticks().map(|t| t.1).collect();
        assert_eq!(labels, ["-1.0e308", "-5.0e307", "0", "5.0e307", "1.0e308"]);
        // The largest f64 at both ends: the range stays finite.
        let max = PlotAxis::nice([-f64::MAX, f64::MAX], FINE6);
        assert_drawable(&max);
        assert!(max.fraction(f64::MAX).unwrap() <= 1.0);
    }

    #[test]
    fn tiny_ranges_are_ticked_in_scientific_labels() {
        // 0 … 1e−300 in 6: raw 1.67e−301 → step 2e−301, ticks 0, 2e−301, …, 1e−300 (6).
        let axis = PlotAxis::exact(0.0, 1e-300, DECADE6);
        assert_drawable(&axis);
        let labels: Vec<&str> = axis.ticks().map(|t| t.1).collect();
        assert_eq!(labels.len(), 6, "{labels:?}");
        for (k, label) in labels.iter().enumerate() {
            let v: f64 = label.parse().expect("a number");
            assert_near!(v / 1e-300, k as f64 * 0.2, 1e-12);
            assert!(k == 0 || label.contains("e-30"), "{label}");
        }
        // Narrower than 1e−12 of the value: one value, widened to 1 ± 0.5.
        let (lo, hi) = PlotAxis::padded([1.0, 1.0 + 1e-14], 0.0, DECADE6).range();
        assert_near!(lo, 0.5, 1e-12);
        assert_near!(hi, 1.5, 1e-12);
    }

    #[test]
    fn non_finite_values_have_no_place() {
        let axis = PlotAxis::padded(
            [f64::NAN, 1.0, f64::INFINITY, 2.0, f64::NEG_INFINITY],
            0.0,
            DECADE6,
        );
        assert_eq!(axis.range(), (1.0, 2.0));
        assert_eq!(axis.fraction(f64::NAN), None);
        assert_eq!(axis.fraction(f64::INFINITY), None);
        assert_eq!(axis.fraction(f64::NEG_INFINITY), None);
        assert!(axis.contains(1.5) && !axis.contains(2.5));
        let values = [f64::NAN, f64::INFINITY, 0.1, f64::NEG_INFINITY, 10.0];
        let log = PlotAxis::log(values, 1e-6, 0.0);
        assert_near!(log.range().0, -1.0, 1e-12);
        assert_near!(log.range().1, 1.0, 1e-12);
        assert_eq!(log.fraction(f64::NAN), None);
        assert_eq!(log.fraction(f64::NEG_INFINITY), None);
        // Zero and negatives sit at the floor, below the range here.
        assert!(log.fraction(0.0).unwrap() < 0.0);
    }

    #[test]
    fn labels_have_the_step_decimals_and_the_offset() {
        let axis = PlotAxis::exact(0.0, 90.0, FINE6).labelled_from(-45.0);
        let labels: Vec<&str> = axis.ticks().map(|t| t.1).collect();
        assert_eq!(labels, ["-45", "-30", "-15", "0", "15", "30", "45"]);
        let y = PlotAxis::nice([-0.08, 0.1135], TickRule::fine(4.0));
        // Span 0.1935 in 4: raw 0.0484 → 5 × 10^−2; −0.10 … 0.15.
        let labels: Vec<&str> = y.ticks().map(|t| t.1).collect();
        assert_eq!(labels, ["-0.10", "-0.05", "0.00", "0.05", "0.10", "0.15"]);
    }

    #[test]
    fn log_ticks_at_one_two_five_or_decades() {
        let labels: Vec<String> = log_ticks(-1.0, 20f64.log10())
            .into_iter()
            .map(|t| t.1)
            .collect();
        assert_eq!(labels, ["0.1", "0.2", "0.5", "1", "2", "5", "10", "20"]);
        // 1e−6 … 1e300: 307 decades, every 50th: 1e0, 1e50, …, 1e300 (7).
        let wide = log_ticks(-6.0, 300.0);
        assert_eq!(wide.len(), 7, "{wide:?}");
        assert_eq!(wide[1].1, "1e50");
        assert!(log_ticks(f64::NAN, 1.0).is_empty());
        let axis = PlotAxis::log([1e-300, 1e300], 1e-320, 0.04);
        assert_drawable(&axis);
    }
}
