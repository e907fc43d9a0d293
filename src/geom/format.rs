//! Numbers as text, the same way in every output: fixed decimals with −0 printed as 0.
//!
//! Takes `f64`s; gives `String`s (or appends to one, for the large CSV tables). Layout:
//! `norm_zero` (the value), then the text forms built on one rule, `write_fixed` ("a figure
//! that rounds to zero prints without a sign"): `fixed`, `fixed_text`, `signed`, `short`, and
//! `with_interval` (an estimate to the digits its confidence interval supports). (The
//! ticks of a plot axis and their labels are `render::chart`'s.)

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

/// An estimate with its 95 % confidence interval, in `unit`, to the decimals the interval
/// supports: the first decimal its half-width reaches (at most 6): "0.186 mm (95 % CI
/// 0.182–0.190)". The interval's own ends are rounded the same way.
pub fn with_interval(v: f64, interval: [f64; 2], unit: &str) -> String {
    let [v, lo, hi] = interval_figures(v, interval);
    format!("{v} {unit} (95 % CI {lo}–{hi})")
}

/// The estimate and its interval's ends, `fixed` to the decimals the interval supports.
pub fn interval_figures(v: f64, interval: [f64; 2]) -> [String; 3] {
    let decimals = interval_decimals(interval);
    [v, interval[0], interval[1]].map(|x| fixed(x, decimals))
}

/// The decimals a 95 % confidence interval supports: the first one its half-width reaches
/// (6 for an empty or degenerate interval, at most 6).
fn interval_decimals(interval: [f64; 2]) -> usize {
    let half = (interval[1] - interval[0]) / 2.0;
    if half.is_finite() && half > 0.0 {
        (-half.log10()).ceil().clamp(0.0, 6.0) as usize
    } else {
        6
    }
}

/// Degrees of `radians`, rounded to 1e−9 if that converts back to the same radians: 120°
/// given in a file reads back as 120, not 119.99999999999999.
pub fn degrees(radians: f64) -> f64 {
    let deg = radians.to_degrees();
    let rounded = (deg * 1e9).round() / 1e9;
    if rounded.to_radians() == radians {
        norm_zero(rounded)
    } else {
        norm_zero(deg)
    }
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
    fn an_estimate_has_the_digits_of_its_interval() {
        // Half-width 0.004 reaches the third decimal; 0.00004 the fifth; none prints 6.
        assert_eq!(
            with_interval(0.186364, [0.18213, 0.19011], "mm"),
            "0.186 mm (95 % CI 0.182–0.190)"
        );
        assert_eq!(
            with_interval(0.0025123, [0.00247, 0.00255], "mm"),
            "0.00251 mm (95 % CI 0.00247–0.00255)"
        );
        assert_eq!(
            with_interval(0.5, [0.5, 0.5], "mm"),
            "0.500000 mm (95 % CI 0.500000–0.500000)"
        );
        assert_eq!(
            with_interval(12.3, [2.0, 30.0], "mm"),
            "12 mm (95 % CI 2–30)"
        );
    }
}
