//! Arc BC: the predefined part of the profile, from C on +x counterclockwise over its span to B
//! (the first quadrant in the paper; body frame).
//!
//! Takes a `Design` and N; gives the N+1 points R_0 = C … R_N = B and the chord lengths
//! cumulated from C (equation 9 of the paper, docs/method.md#arc-bc).

use crate::geom::Point2;
use crate::model::Design;

/// The discretised Arc BC, C first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ArcBc {
    /// R_0 (C) … R_N (B), body frame.
    pub points: Vec<Point2>,
    /// S_m: chord length from C to R_m along the discretised arc (S_0 = 0).
    pub cumulative: Vec<f64>,
}

/// The angles β_m = m·span/N of an N-segment Arc BC: what every design with that N and span
/// shares.
#[derive(Clone, Debug, PartialEq)]
pub struct ArcAngles {
    /// (sin β_m, cos β_m), m = 0 … N.
    sin_cos: Vec<(f64, f64)>,
    /// β_m in degrees.
    degrees: Vec<f64>,
    /// cos(span/N), for the chords (eq. 9; cos(π/(2N)) in the paper).
    cos_step: f64,
}

impl ArcAngles {
    pub fn new(n: usize, span: f64) -> Self {
        let step = span / n as f64;
        let beta = |m: usize| m as f64 * step;
        ArcAngles {
            sin_cos: (0..=n).map(|m| beta(m).sin_cos()).collect(),
            degrees: (0..=n).map(|m| beta(m).to_degrees()).collect(),
            cos_step: step.cos(),
        }
    }

    /// N, the number of segments.
    pub fn segments(&self) -> usize {
        self.degrees.len() - 1
    }
}

impl ArcBc {
    /// Discretises Arc BC into `n` segments.
    pub fn new(design: &Design, n: usize) -> Self {
        let mut arc = ArcBc {
            points: Vec::new(),
            cumulative: Vec::new(),
        };
        arc.fill(design, &ArcAngles::new(n, design.span));
        arc
    }

    /// Discretises Arc BC of `design` at `angles` into this arc's buffers (no allocation once
    /// they are large enough); gives exactly the points of `ArcBc::new`.
    pub fn fill(&mut self, design: &Design, angles: &ArcAngles) {
        let n = angles.segments();
        // r(β) = l_OC + dc·β_deg (Design::arc_radius) with β_deg from the table.
        let radius = |m: usize| design.l_oc + design.dc * angles.degrees[m];
        self.points.clear();
        self.points.extend((0..=n).map(|m| {
            let (s, c) = angles.sin_cos[m];
            Point2::new(radius(m) * c, radius(m) * s)
        }));
        self.points[n] = design.point_b();
        self.cumulative.clear();
        self.cumulative.push(0.0);
        let mut total = 0.0;
        for m in 1..=n {
            let (a, b) = (radius(m - 1), radius(m));
            // Law of cosines (eq. 9); max(0) guards the rounding of a zero-length chord.
            let chord = (a * a + b * b - 2.0 * a * b * angles.cos_step)
                .max(0.0)
                .sqrt();
            total += chord;
            self.cumulative.push(total);
        }
    }

    /// Index of B (= N).
    pub fn last(&self) -> usize {
        self.points.len() - 1
    }

    /// C, the end on +x.
    pub fn c(&self) -> Point2 {
        self.points[0]
    }

    /// B, the end at polar angle span (on +y in the paper).
    pub fn b(&self) -> Point2 {
        self.points[self.last()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use std::f64::consts::FRAC_PI_2;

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

    /// `fill` reuses the buffers and gives bit for bit the arc of the direct formula.
    #[test]
    fn fill_matches_the_direct_formula() {
        let mut arc = ArcBc::new(&Design::paper_optimum(), 450);
        for (l_oc, dc, n) in [(36.0, -0.09, 90), (20.0, -0.2, 90), (40.0, 0.05, 450)] {
            let design = Design {
                l_oc,
                dc,
                ..Design::paper_optimum()
            };
            arc.fill(&design, &ArcAngles::new(n, FRAC_PI_2));
            let step = FRAC_PI_2 / n as f64;
            assert_eq!(arc.last(), n);
            for m in 0..n {
                let (s, c) = (m as f64 * step).sin_cos();
                let r = design.arc_radius(m as f64 * step);
                assert_eq!(arc.points[m], Point2::new(r * c, r * s));
            }
            assert_eq!(arc.b(), Point2::new(0.0, design.radius_b()));
        }
    }

    #[test]
    fn ends_of_the_paper_arc() {
        let arc = ArcBc::new(&Design::paper_optimum(), 90);
        assert_near!(arc.c().x, 36.0, 1e-12);
        assert_near!(arc.b().x, 0.0, 0.0);
        assert_near!(arc.b().y, 27.9, 1e-12);
    }
}
