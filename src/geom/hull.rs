//! The convex hull of the exported polygon, with what the cable needs from it: tangent points
//! seen from a pin and the length of the hull chain between two of its vertices.
//!
//! A taut cable wrapped over a body touches only its convex hull, so the rotation check works on
//! the hull (for a convex outline the two are the same polygon, up to collinear vertices). The
//! hull stays in the body frame; the pins are rotated instead, one rotation per angle.
//!
//! Takes the polygon's vertices; gives `Hull` (its points, which input vertex each is, prefix
//! sums of the chain length) with `chain`, `walk` and the tangent searches. Used by the
//! rotation check only.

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
    /// Andrew's monotone chain over `vertices`; the hull then starts at the vertex of smallest
    /// source index, so that for a simple polygon the source indices increase along the hull.
    pub(crate) fn new(vertices: &[Point2]) -> Hull {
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

    pub(crate) fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    fn next(&self, k: usize) -> usize {
        (k + 1) % self.len()
    }

    fn prev(&self, k: usize) -> usize {
        (k + self.len() - 1) % self.len()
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

    /// The tangent point of a cable that comes from `x` and wraps the hull clockwise: the vertex
    /// t with every hull vertex on the right of the ray x → t (the nearest one to `x` among
    /// collinear candidates). Walks from `start`; each step is O(1) and, as the pulley turns,
    /// the point moves by a few vertices, so a sweep costs O(angles + vertices). `None` when `x`
    /// is inside the hull (no tangent exists).
    pub(crate) fn tangent_from(&self, x: Point2, start: usize) -> Option<usize> {
        self.walk_to_tangent(x, start, 1.0)
    }

    /// The tangent point of a cable that leaves the hull, after wrapping it clockwise, towards
    /// `x`: the vertex t with every hull vertex on the left of the ray x → t.
    pub(crate) fn tangent_to(&self, x: Point2, start: usize) -> Option<usize> {
        self.walk_to_tangent(x, start, -1.0)
    }

    /// Moves to a neighbour while it lies on the `side` (+1 left, −1 right) of the ray x → t.
    /// On a convex polygon seen from outside, a vertex with both neighbours on the other side is
    /// the global tangent; from inside the walk goes round and round, hence the cap.
    fn walk_to_tangent(&self, x: Point2, start: usize, side: f64) -> Option<usize> {
        if self.is_empty() {
            return None;
        }
        let better = |t: usize, n: usize| {
            let c = side * cross(self.points[t] - x, self.points[n] - x);
            c > 0.0 || (c == 0.0 && dist(x, self.points[n]) < dist(x, self.points[t]))
        };
        let mut t = start % self.len();
        for _ in 0..=2 * self.len() {
            if better(t, self.next(t)) {
                t = self.next(t);
            } else if better(t, self.prev(t)) {
                t = self.prev(t);
            } else {
                return Some(t);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    fn square() -> Vec<Point2> {
        // CCW, with a collinear midpoint and an interior point.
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
    fn tangents_from_outside_any_start() {
        let hull = Hull::new(&square());
        // From the left, wrapping clockwise over the top: the top-left corner.
        let x = Point2::new(-3.0, 1.5);
        for start in 0..hull.len() {
            assert_eq!(hull.tangent_from(x, start), Some(3), "start {start}");
        }
        // Leaving towards a point below, left of the right side, after wrapping clockwise: the
        // bottom right corner. Right of the side it leaves at the top right corner.
        assert_eq!(hull.tangent_to(Point2::new(2.5, -3.0), 0), Some(2));
        let y = Point2::new(1.5, -3.0);
        for start in 0..hull.len() {
            assert_eq!(hull.tangent_to(y, start), Some(1), "start {start}");
        }
        assert_eq!(hull.tangent_from(Point2::new(1.0, 1.0), 0), None);
    }

    #[test]
    fn collinear_tangent_takes_the_nearest_vertex() {
        // x on the extension of the top edge: both top corners are tangent; the cable touches
        // the nearer one first.
        let hull = Hull::new(&square());
        let x = Point2::new(-3.0, 2.0);
        for start in 0..hull.len() {
            assert_eq!(hull.tangent_from(x, start), Some(3), "start {start}");
        }
    }
}
