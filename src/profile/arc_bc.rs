//! Arc BC: the predefined part of the profile in the first quadrant (body frame).
//!
//! Takes a `Design` and N; gives the N+1 points R_0 = C … R_N = B and the chord lengths
//! cumulated from C (equation 9 of the paper, ALGORITHM.md "Arc BC").

use crate::design::Design;
use crate::geom::Point2;
use std::f64::consts::FRAC_PI_2;

/// The discretised Arc BC, C first.
#[derive(Clone, Debug, PartialEq)]
pub struct ArcBc {
    /// R_0 (C) … R_N (B), body frame.
    pub points: Vec<Point2>,
    /// S_m: chord length from C to R_m along the discretised arc (S_0 = 0).
    pub cumulative: Vec<f64>,
}

impl ArcBc {
    /// Discretises Arc BC into `n` segments.
    pub fn new(design: &Design, n: usize) -> Self {
        let step = FRAC_PI_2 / n as f64;
        let radius = |m: usize| design.arc_radius(m as f64 * step);
        let mut points: Vec<Point2> = (0..=n)
            .map(|m| {
                let (s, c) = (m as f64 * step).sin_cos();
                Point2::new(radius(m) * c, radius(m) * s)
            })
            .collect();
        points[n] = Point2::new(0.0, design.radius_b());
        let cos_step = step.cos();
        let mut cumulative = Vec::with_capacity(n + 1);
        cumulative.push(0.0);
        for m in 1..=n {
            let (a, b) = (radius(m - 1), radius(m));
            // Law of cosines (eq. 9); max(0) guards the rounding of a zero-length chord.
            let chord = (a * a + b * b - 2.0 * a * b * cos_step).max(0.0).sqrt();
            cumulative.push(cumulative[m - 1] + chord);
        }
        ArcBc { points, cumulative }
    }

    /// Index of B (= N).
    pub fn last(&self) -> usize {
        self.points.len() - 1
    }

    /// C, the end on +x.
    pub fn c(&self) -> Point2 {
        self.points[0]
    }

    /// B, the end on +y.
    pub fn b(&self) -> Point2 {
        self.points[self.last()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    #[test]
    fn circle_chords_sum_to_the_polygon_perimeter() {
        let design = Design {
            dc: 0.0,
            ..Design::paper_optimum()
        };
        let arc = ArcBc::new(&design, 90);
        let chord = 2.0 * 36.0 * (FRAC_PI_2 / 180.0).sin();
        assert_near!(arc.cumulative[90], 90.0 * chord, 1e-9);
        assert_near!(arc.b().y, 36.0, 0.0);
    }

    #[test]
    fn ends_of_the_paper_arc() {
        let arc = ArcBc::new(&Design::paper_optimum(), 90);
        assert_near!(arc.c().x, 36.0, 1e-12);
        assert_near!(arc.b().x, 0.0, 0.0);
        assert_near!(arc.b().y, 27.9, 1e-12);
    }
}
