//! The boundary of an intersection of half-planes whose normals increase: how the envelope
//! method turns its design lines into the polygon Arc AB.
//!
//! Takes body-frame lines {x : n(ψ)·x = p} (the pulley on the side n·x ≤ p) sorted by strictly
//! increasing normal angle, spanning less than π; gives the lines that bound the intersection and
//! the vertices between consecutive ones. The region is unbounded, so the first and the last line
//! always bound it. A line is dropped when its corner with the line before it is cut off by the
//! next one or lies within `tolerance` (mm) inside it, which also merges lines through one point
//! (the forced lines through B) into a single vertex.

use crate::geom::halfplane::{self, HalfPlane};
use crate::geom::{Point2, Vec2};

/// A body-frame line n(normal)·x = p.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignLine {
    /// Outward normal angle (radians).
    pub normal: f64,
    /// Distance from O (mm).
    pub p: f64,
    /// What the line stands for.
    pub source: Source,
}

/// Where a line of Arc AB comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The tangent of Arc BC at B.
    TangentAtB,
    /// The line through B with the largest body-frame normal of the E-side cable.
    ELimitAtB,
    /// The design line of joint angle θ_j = j·Θ/N.
    Design(usize),
    /// A design line of the margin outside the range (`SolverOptions::margin`): index k < 0
    /// before θ = 0, k > N after Θ, each side in K equal steps of margin / K (K = ⌈margin / Δθ⌉),
    /// so that consecutive indices are neighbouring lines.
    Margin(i64),
}

impl Source {
    /// The line's place in the sequence of design and margin lines, if it is one.
    pub fn sequence(self) -> Option<i64> {
        match self {
            Source::Design(j) => Some(j as i64),
            Source::Margin(k) => Some(k),
            Source::TangentAtB | Source::ELimitAtB => None,
        }
    }
}

impl DesignLine {
    /// Unit direction along the line, counter-clockwise about the region.
    pub fn direction(&self) -> Vec2 {
        let (s, c) = self.normal.sin_cos();
        Vec2::new(-s, c)
    }

    /// The half-plane n·x ≤ p the line bounds.
    pub fn plane(&self) -> HalfPlane {
        HalfPlane::at_angle(self.normal, self.p)
    }
}

/// The bounding lines and the vertices between them (`vertices[i]` joins `lines[i]` and
/// `lines[i + 1]`).
#[derive(Clone, Debug, PartialEq)]
pub struct LineChain {
    pub lines: Vec<DesignLine>,
    pub vertices: Vec<Point2>,
}

/// The boundary of ⋂ {n·x ≤ p} over `lines` (sorted by strictly increasing normal), by the
/// kernel's half-plane intersection (`geom::halfplane::chain`).
pub fn bound(lines: &[DesignLine], tolerance: f64) -> LineChain {
    let planes: Vec<HalfPlane> = lines.iter().map(DesignLine::plane).collect();
    let chain = halfplane::chain(&planes, tolerance);
    LineChain {
        lines: chain.planes.iter().map(|&k| lines[k]).collect(),
        vertices: chain.vertices,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use std::f64::consts::PI;

    fn line(normal: f64, p: f64, j: usize) -> DesignLine {
        DesignLine {
            normal,
            p,
            source: Source::Design(j),
        }
    }

    /// A line that passes outside the corner of its neighbours is dropped; lines through one
    /// point collapse to one vertex.
    #[test]
    fn redundant_lines_are_dropped() {
        let b = Point2::new(0.0, 10.0);
        let through_b = |a: f64, j| line(a, a.sin() * b.y, j);
        let lines = [
            through_b(PI / 2.0, 0),
            through_b(PI / 2.0 + 0.1, 1),
            through_b(PI / 2.0 + 0.2, 2),
            line(PI / 2.0 + 0.3, 50.0, 3),
            through_b(PI / 2.0 + 0.4, 4),
        ];
        let chain = bound(&lines, 1e-9);
        let kept: Vec<Source> = chain.lines.iter().map(|l| l.source).collect();
        assert_eq!(kept, [Source::Design(0), Source::Design(4)]);
        assert_near!(chain.vertices[0].x, 0.0, 1e-12);
        assert_near!(chain.vertices[0].y, 10.0, 1e-12);
    }
}
