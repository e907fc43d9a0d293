//! The monotone piecewise-cubic Hermite interpolant (PCHIP) of a table, and its exact integral.
//!
//! Takes knots x₀ < x₁ < … < xₙ₋₁ and values yᵢ; gives the C¹ curve through them that keeps the
//! data's shape: it is monotone where the data are, and has an extremum only at a knot where
//! the data turn (Fritsch & Carlson 1980, with the slopes of Fritsch & Butland 1984: the
//! weighted harmonic mean of the neighbouring secants inside, a one-sided three-point estimate
//! held to the data's shape at the two ends; the rule of MATLAB's and SciPy's `pchip`). A
//! torque table interpolated this way never overshoots between its rows, which a natural
//! spline does. Outside the knots the end cubics are extended. No I/O; plain numbers.
//!
//! Hand-written: no well-kept crate offers the monotone cubic together with its integral.

/// A PCHIP interpolant.
#[derive(Clone, Debug, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    /// The slope at each knot.
    m: Vec<f64>,
}

/// Why a table cannot be interpolated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PchipError {
    /// Fewer than two rows.
    TooShort,
    /// Row `i`'s x is not greater than the row before.
    NotIncreasing(usize),
    /// Row `i` holds a value that is not finite.
    NotFinite(usize),
}

impl Pchip {
    /// The interpolant of the rows (x[i], y[i]).
    pub fn new(x: &[f64], y: &[f64]) -> Result<Pchip, PchipError> {
        let n = x.len().min(y.len());
        if n < 2 {
            return Err(PchipError::TooShort);
        }
        if let Some(i) = (0..n).find(|&i| !x[i].is_finite() || !y[i].is_finite()) {
            return Err(PchipError::NotFinite(i));
        }
        if let Some(i) = (1..n).find(|&i| x[i] <= x[i - 1]) {
            return Err(PchipError::NotIncreasing(i));
        }
        let (x, y) = (x[..n].to_vec(), y[..n].to_vec());
        let m = slopes(&x, &y);
        Ok(Pchip { x, y, m })
    }

    /// The table it interpolates: knots and values.
    pub fn rows(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.x.iter().copied().zip(self.y.iter().copied())
    }

    /// The first and last knot.
    pub fn domain(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// The interpolant at `t`.
    pub fn value(&self, t: f64) -> f64 {
        let i = self.interval(t);
        let h = self.x[i + 1] - self.x[i];
        let s = (t - self.x[i]) / h;
        // The cubic Hermite basis on [0, 1].
        let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
        let h10 = s * (1.0 - s) * (1.0 - s);
        let h01 = s * s * (3.0 - 2.0 * s);
        let h11 = s * s * (s - 1.0);
        h00 * self.y[i] + h10 * h * self.m[i] + h01 * self.y[i + 1] + h11 * h * self.m[i + 1]
    }

    /// ∫ₐᵇ of the interpolant, exact (each cubic integrated in closed form).
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        self.antiderivative(b) - self.antiderivative(a)
    }

    /// ∫ from the first knot to `t`.
    fn antiderivative(&self, t: f64) -> f64 {
        let i = self.interval(t);
        let whole: f64 = (0..i).map(|k| self.piece_integral(k, 1.0)).sum();
        let h = self.x[i + 1] - self.x[i];
        whole + self.piece_integral(i, (t - self.x[i]) / h)
    }

    /// ∫ of piece `i` from its left knot over the fraction `s` of it (s may lie outside [0, 1]
    /// for the extended end pieces): h·∫₀ˢ of the Hermite basis.
    fn piece_integral(&self, i: usize, s: f64) -> f64 {
        let h = self.x[i + 1] - self.x[i];
        let (s2, s3, s4) = (s * s, s * s * s, s * s * s * s);
        let i00 = s - s3 + s4 / 2.0;
        let i10 = s2 / 2.0 - 2.0 * s3 / 3.0 + s4 / 4.0;
        let i01 = s3 - s4 / 2.0;
        let i11 = s4 / 4.0 - s3 / 3.0;
        h * (i00 * self.y[i] + i10 * h * self.m[i] + i01 * self.y[i + 1] + i11 * h * self.m[i + 1])
    }

    /// The piece that holds `t` (the end pieces hold what lies outside).
    fn interval(&self, t: f64) -> usize {
        let last = self.x.len() - 2;
        self.x[1..=last].partition_point(|&k| k <= t).min(last)
    }
}

/// The knot slopes: Fritsch–Butland inside, the shape-held three-point estimate at the ends.
fn slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = (0..n - 1).map(|i| x[i + 1] - x[i]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    if n == 2 {
        return vec![d[0]; 2];
    }
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        if d[i - 1] * d[i] > 0.0 {
            let (w1, w2) = (2.0 * h[i] + h[i - 1], h[i] + 2.0 * h[i - 1]);
            m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
        }
    }
    m[0] = end_slope(h[0], h[1], d[0], d[1]);
    m[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
    m
}

/// The end slope from the end secant `d0` (over `h0`) and the next one `d1` (over `h1`).
fn end_slope(h0: f64, h1: f64, d0: f64, d1: f64) -> f64 {
    let m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if m * d0 <= 0.0 {
        0.0
    } else if d0 * d1 < 0.0 && m.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn passes_through_the_rows_and_keeps_their_shape() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.5, 6.0];
        let y = [0.0, 0.1, 0.1, 2.0, 2.1, 5.0];
        let p = Pchip::new(&x, &y).unwrap();
        for (a, b) in x.iter().zip(&y) {
            assert_near!(p.value(*a), *b, 1e-12);
        }
        // Monotone data: the curve never decreases, and stays flat on the flat row pair.
        let mut last = f64::NEG_INFINITY;
        for k in 0..=600 {
            let v = p.value(k as f64 * 0.01);
            assert!(v >= last - 1e-12, "decreases at {}", k as f64 * 0.01);
            last = v;
        }
        assert_near!(p.value(1.5), 0.1, 1e-12);
    }

    /// A cubic's own samples: PCHIP is not exact for it, but its integral must be the exact
    /// integral of the interpolant, which Simpson's rule on each piece (exact for cubics) gives.
    #[test]
    fn the_integral_is_the_interpolants() {
        let x = [-1.0, 0.2, 0.9, 2.0, 2.4];
        let y = [3.0, 1.0, 2.5, 2.0, 4.0];
        let p = Pchip::new(&x, &y).unwrap();
        let simpson = |a: f64, b: f64| {
            (b - a) / 6.0 * (p.value(a) + 4.0 * p.value((a + b) / 2.0) + p.value(b))
        };
        let mut want = simpson(-0.5, 0.2);
        for w in x.windows(2).skip(1) {
            want += simpson(w[0], w[1]);
        }
        want += simpson(2.4, 3.0);
        assert_near!(p.integral(-0.5, 3.0), want, 1e-12);
    }

    #[test]
    fn refuses_bad_tables() {
        assert_eq!(Pchip::new(&[0.0], &[1.0]), Err(PchipError::TooShort));
        assert_eq!(
            Pchip::new(&[0.0, 1.0, 1.0], &[1.0, 2.0, 3.0]),
            Err(PchipError::NotIncreasing(2))
        );
        assert_eq!(
            Pchip::new(&[0.0, 1.0], &[1.0, f64::NAN]),
            Err(PchipError::NotFinite(1))
        );
    }
}
