//! Closed polygons given as their vertices (the last joins the first): area, orientation,
//! clearance about O, whether a point lies inside, and bounds.

use super::point::{Point2, cross};

/// Signed area of a closed polygon (shoelace; > 0 counter-clockwise).
pub fn signed_area(points: &[Point2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| 0.5 * cross(points[i].coords, points[(i + 1) % n].coords))
        .sum()
}

/// Whether a closed polygon runs counter-clockwise (positive signed area).
pub fn is_ccw(points: &[Point2]) -> bool {
    signed_area(points) > 0.0
}

/// Distance from O to the nearest edge of a closed polygon; negative when O lies outside it,
/// so that "fits within r of O" is `clearance(poly) > r`.
pub fn clearance(points: &[Point2]) -> f64 {
    let n = points.len();
    let mut inside = false;
    let mut nearest = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        if (a.y > 0.0) != (b.y > 0.0) && 0.0 < a.x + (0.0 - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
        let ab = b - a;
        let len2 = ab.norm_squared();
        let t = if len2 > 0.0 {
            (-(a.coords.dot(&ab)) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        nearest = nearest.min((a + ab * t).coords.norm());
    }
    if inside { nearest } else { -nearest }
}

/// Whether `p` lies inside a closed polygon (even-odd rule: a ray towards +x crosses its
/// edges an odd number of times).
pub fn contains(points: &[Point2], p: Point2) -> bool {
    let n = points.len();
    (0..n)
        .filter(|&i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)
        })
        .count()
        % 2
        == 1
}

/// Axis-aligned bounds (min, max) of a set of points; `None` when empty.
pub fn bounds(points: &[Point2]) -> Option<(Point2, Point2)> {
    let first = *points.first()?;
    Some(points.iter().fold((first, first), |(lo, hi), p| {
        (
            Point2::new(lo.x.min(p.x), lo.y.min(p.y)),
            Point2::new(hi.x.max(p.x), hi.y.max(p.y)),
        )
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;

    fn square(side: f64, ccw: bool) -> Vec<Point2> {
        let h = 0.5 * side;
        let mut v = vec![
            Point2::new(h, -h),
            Point2::new(h, h),
            Point2::new(-h, h),
            Point2::new(-h, -h),
        ];
        if !ccw {
            v.reverse();
        }
        v
    }

    #[test]
    fn contains_by_crossings() {
        let sq = square(2.0, true);
        assert!(contains(&sq, Point2::new(0.2, -0.9)));
        assert!(!contains(&sq, Point2::new(1.2, 0.0)));
        // An L: the notch's corner region is outside.
        let l = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ]
        .map(|(x, y)| Point2::new(x, y));
        assert!(contains(&l, Point2::new(0.5, 1.5)));
        assert!(!contains(&l, Point2::new(1.5, 1.5)));
    }

    #[test]
    fn area_orientation_clearance() {
        assert_near!(signed_area(&square(4.0, true)), 16.0, 1e-15);
        assert_near!(signed_area(&square(4.0, false)), -16.0, 1e-15);
        assert!(is_ccw(&square(4.0, true)) && !is_ccw(&square(4.0, false)));
        assert_near!(clearance(&square(4.0, true)), 2.0, 1e-15);
        let moved: Vec<Point2> = square(2.0, true)
            .iter()
            .map(|p| p + crate::geom::Vec2::new(5.0, 0.0))
            .collect();
        assert_near!(clearance(&moved), -4.0, 1e-15);
        let (lo, hi) = bounds(&moved).expect("not empty");
        assert_eq!((lo, hi), (Point2::new(4.0, -1.0), Point2::new(6.0, 1.0)));
        assert!(bounds(&[]).is_none());
    }
}
