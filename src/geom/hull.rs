//! The convex hull of the exported polygon, with what the cable needs from it: its vertices in
//! order and the length of the hull chain between two of them.
//!
//! A taut cable wrapped over a body touches only its convex hull, so the rotation check works on
//! the hull (for a convex outline the two are the same polygon, up to collinear vertices). The
//! hull stays in the body frame; the pins are rotated instead, one rotation per angle.
//!
//! Takes the polygon's vertices; gives `Hull` (its points, which input vertex each is, prefix
//! sums of the chain length) with `chain` and `walk`. The cable's tangent walks over it are
//! `cable::lay`'s.

use crate::geom::{Point2, cross, dist};

/// Convex hull, counter-clockwise, collinear points dropped.
#[derive(Clone, Debug)]
pub(crate) struct Hull {
    /// Hull vertices, body frame.
    pub(crate) points: Vec<Point2>,
    /// For each hull vertex, its index in the polygon it was built from.
    pub(crate) source: Vec<usize>,
    /// `cumulative[k]`: length of the hull boundary from vertex 0 to vertex k (CCW).
    cumulative: Vec<f64>,
    perimeter: f64,
}

impl Hull {
    /// The hull of `vertices` (by `monotone_chain`), started at the vertex of smallest source
    /// index, so that for a simple polygon the source indices increase along the hull.
    pub(crate) fn new(vertices: &[Point2]) -> Hull {
        let mut hull = monotone_chain(vertices);
        if let Some(first) = (0..hull.len()).min_by_key(|&k| hull[k]) {
            hull.rotate_left(first);
        }
        let points: Vec<Point2> = hull.iter().map(|&i| vertices[i]).collect();
        let mut cumulative = Vec::with_capacity(points.len());
        let mut run = 0.0;
        for k in 0..points.len() {
            cumulative.push(run);
            run += dist(points[k], points[(k + 1) % points.len()]);
        }
        Hull {
            points,
            source: hull,
            cumulative,
            perimeter: run,
        }
    }

    pub(crate) fn len(&self) -> usize {
        self.points.len()
    }

    fn next(&self, k: usize) -> usize {
        (k + 1) % self.len()
    }

    /// Boundary length counter-clockwise from hull vertex `from` to hull vertex `to`.
    pub(crate) fn chain(&self, from: usize, to: usize) -> f64 {
        let d = self.cumulative[to] - self.cumulative[from];
        if d < 0.0 { d + self.perimeter } else { d }
    }

    /// Hull vertex indices counter-clockwise from `from` to `to`, both included.
    pub(crate) fn walk(&self, from: usize, to: usize) -> Vec<usize> {
        let mut k = from;
        let mut out = vec![k];
        while k != to && out.len() <= self.len() {
            k = self.next(k);
            out.push(k);
        }
        out
    }
}

/// Andrew's monotone chain: the indices into `vertices` of their convex hull, counter-clockwise
/// from the lowest of the leftmost vertices, collinear and repeated points dropped.
pub(crate) fn monotone_chain(vertices: &[Point2]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..vertices.len()).collect();
    order.sort_by(|&i, &j| {
        let (p, q) = (vertices[i], vertices[j]);
        p.x.total_cmp(&q.x)
            .then(p.y.total_cmp(&q.y))
            .then(i.cmp(&j))
    });
    let turns_left = |a: usize, b: usize, c: usize| {
        cross(vertices[b] - vertices[a], vertices[c] - vertices[a]) > 0.0
    };
    let mut hull: Vec<usize> = Vec::with_capacity(vertices.len() + 1);
    for pass in [order.clone(), order.into_iter().rev().collect()] {
        let floor = hull.len();
        for i in pass {
            while hull.len() >= floor + 2
                && !turns_left(hull[hull.len() - 2], hull[hull.len() - 1], i)
            {
                hull.pop();
            }
            hull.push(i);
        }
        // The last point of each pass is the first of the other.
        hull.pop();
    }
    hull
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    /// A square (0, 0)–(2, 2), counter-clockwise, with a collinear midpoint and an interior
    /// point (also `cable::lay`'s tests' pulley).
    pub(crate) fn square() -> Vec<Point2> {
        vec![
            Point2::new(0.0, 0.0),
            Point2::new(1.0, 0.0),
            Point2::new(2.0, 0.0),
            Point2::new(2.0, 2.0),
            Point2::new(1.0, 1.0),
            Point2::new(0.0, 2.0),
        ]
    }

    #[test]
    fn hull_of_a_square() {
        let hull = Hull::new(&square());
        assert_eq!(hull.source, [0, 2, 3, 5]);
        assert_near!(hull.chain(0, 3), 6.0, 1e-15);
        assert_near!(hull.chain(3, 1), 4.0, 1e-15);
        assert_near!(hull.chain(2, 2), 0.0, 0.0);
        assert_eq!(hull.walk(3, 1), [3, 0, 1]);
    }

    #[test]
    fn hull_of_two_squares() {
        let pts = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 2.0),
            (0.0, 2.0),
            (1.0, 1.0),
            (3.0, 1.0),
            (2.0, 0.0),
        ]
        .map(|(x, y)| Point2::new(x, y));
        // From the lowest leftmost point; the interior point and the repeat dropped.
        let h: Vec<Point2> = monotone_chain(&pts).into_iter().map(|i| pts[i]).collect();
        let want = [(0.0, 0.0), (2.0, 0.0), (3.0, 1.0), (2.0, 2.0), (0.0, 2.0)];
        assert_eq!(h, want.map(|(x, y)| Point2::new(x, y)));
        assert_near!(crate::geom::signed_area(&h), 5.0, 1e-12);
    }
}
