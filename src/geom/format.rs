//! Numbers as text, the same way in every output: fixed decimals with −0 printed as 0, and the
//! step between the ticks of a plot axis.
//!
//! Takes `f64`s; gives `String`s (or appends to one, for the large CSV tables) and tick steps.
//! Layout: `norm_zero` (the value), then the text forms built on one rule, `write_fixed` ("a
//! figure that rounds to zero prints without a sign"): `fixed`, `fixed_text`, `signed`, `short`;
//! then the axis rule, `tick_step` with its two step ladders and `decimals_for`.

use crate::geom::eps;
use std::fmt::Write as _;

/// −0 becomes 0, so that outputs do not depend on the sign of a rounded zero.
pub fn norm_zero(v: f64) -> f64 {
    if v == 0.0 { 0.0 } else { v }
}

/// Appends `v` with `decimals` decimals to `out`; a figure that rounds to zero ("-0.000")
/// is written without its minus sign.
pub fn write_fixed(out: &mut String, v: f64, decimals: usize) {
    let start = out.len();
    let _ = write!(out, "{v:.decimals$}");
    let written = &out[start..];
    if written.starts_with('-') && written[1..].bytes().all(|b| b == b'0' || b == b'.') {
        out.remove(start);
    }
}

/// `v` with `decimals` decimals and an ASCII minus, −0 printed as 0 (markup, tables).
pub fn fixed(v: f64, decimals: usize) -> String {
    let mut s = String::new();
    write_fixed(&mut s, v, decimals);
    s
}

/// `fixed` with a true minus sign (U+2212), for text read by people on a drawing.
pub fn fixed_text(v: f64, decimals: usize) -> String {
    fixed(v, decimals).replace('-', "\u{2212}")
}

/// A signed figure for people: "+0.1135", "−0.0020", and "0.0000" for a zero.
pub fn signed(v: f64, decimals: usize) -> String {
    let s = fixed_text(v, decimals);
    if s.starts_with('\u{2212}') || s.chars().all(|c| c == '0' || c == '.') {
        s
    } else {
        format!("+{s}")
    }
}

/// Up to `decimals` decimals without trailing zeros: "34.5", "-0.09", "13", and "0" for a zero.
pub fn short(v: f64, decimals: usize) -> String {
    let s = fixed(v, decimals);
    if decimals == 0 {
        return s;
    }
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Tick steps of a drawing's axes: 1, 1.5, 2, 2.5, 3 or 5 × 10^k (1.5 gives 15° over 90°).
pub const FINE_STEPS: &[f64] = &[1.0, 1.5, 2.0, 2.5, 3.0, 5.0];

/// Tick steps of the search's charts: 1, 2 or 5 × 10^k.
pub const DECADE_STEPS: &[f64] = &[1.0, 2.0, 5.0];

/// The smallest step m × 10^k (m from `ladder`, else 10) that cuts `span` into at most about
/// `count` intervals; 1 for an empty, negative or non-finite span.
pub fn tick_step(span: f64, count: f64, ladder: &[f64]) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let raw = span / count;
    let mag = 10f64.powf(raw.log10().floor());
    let mantissa = raw / mag;
    let nice = ladder
        .iter()
        .copied()
        .find(|&m| m >= mantissa - eps::WHOLE_COUNT)
        .unwrap_or(10.0);
    nice * mag
}

/// Decimals that print every multiple of `step` exactly (0.025 → 3), at most 6.
pub fn decimals_for(step: f64) -> usize {
    (0..=6)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < eps::PRINTED_DIGITS
        })
        .unwrap_or(6)
}

/// Serialises radians as degrees with −0 as 0 (the `_deg` fields of the JSON outputs).
pub fn as_degrees<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(norm_zero(v.to_degrees()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zero_is_normalised() {
        assert!(norm_zero(-0.0).is_sign_positive());
        assert_eq!(norm_zero(-1.5), -1.5);
    }

    #[test]
    fn fixed_forms() {
        assert_eq!(fixed(-0.0004, 3), "0.000");
        assert_eq!(fixed(-0.0, 9), "0.000000000");
        assert_eq!(fixed(-0.1134973871, 9), "-0.113497387");
        assert_eq!(fixed(-0.4, 0), "0");
        assert_eq!(fixed_text(-0.0001, 3), "0.000");
        assert_eq!(fixed_text(-1.5, 3), "\u{2212}1.500");
        assert_eq!(signed(0.11349, 4), "+0.1135");
        assert_eq!(signed(-0.0, 4), "0.0000");
        assert_eq!(signed(-0.002, 4), "\u{2212}0.0020");
        let mut s = String::from("x,");
        write_fixed(&mut s, -1e-12, 9);
        assert_eq!(s, "x,0.000000000");
    }

    #[test]
    fn short_drops_trailing_zeros() {
        assert_eq!(short(-0.09, 6), "-0.09");
        assert_eq!(short(34.5, 6), "34.5");
        assert_eq!(short(13.0, 6), "13");
        assert_eq!(short(-1e-9, 6), "0");
        assert_eq!(short(100.0, 6), "100");
    }

    #[test]
    fn tick_steps_on_both_ladders() {
        // 90° in about 6 steps: 15°.
        assert_eq!(tick_step(90.0, 6.0, FINE_STEPS), 15.0);
        assert_eq!(tick_step(6.0 * 0.9, 6.0, DECADE_STEPS), 1.0);
        assert_eq!(tick_step(6.0 * 1.1, 6.0, DECADE_STEPS), 2.0);
        assert_eq!(tick_step(6.0 * 0.03, 6.0, DECADE_STEPS), 0.05);
        assert_eq!(tick_step(6.0 * 3.0, 6.0, DECADE_STEPS), 5.0);
        assert_eq!(tick_step(6.0 * 6.0, 6.0, DECADE_STEPS), 10.0);
        assert_eq!(tick_step(0.0, 6.0, FINE_STEPS), 1.0);
        assert_eq!(tick_step(f64::NAN, 6.0, FINE_STEPS), 1.0);
        assert_eq!(decimals_for(0.025), 3);
        assert_eq!(decimals_for(15.0), 0);
        assert_eq!(decimals_for(0.05), 2);
    }
}
