//! Closed 2D contours as point lists, and the distances the DXF and SVG diffs need.

/// A closed contour: vertices in order, the last joined to the first.
#[derive(Clone, Debug, PartialEq)]
pub struct Contour {
    /// What the contour is, e.g. `CUT lwpolyline`; only contours of one label are matched.
    pub label: String,
    pub points: Vec<[f64; 2]>,
}

impl Contour {
    pub fn centroid(&self) -> [f64; 2] {
        let n = self.points.len().max(1) as f64;
        let (sx, sy) = self
            .points
            .iter()
            .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
        [sx / n, sy / n]
    }
}

/// Points along a bulge arc from `a` to `b` (DXF convention: bulge = tan(sweep/4), > 0 is
/// counter-clockwise), excluding `b`, at most 1° apart.
pub fn bulge_points(a: [f64; 2], b: [f64; 2], bulge: f64) -> Vec<[f64; 2]> {
    if bulge.abs() < 1e-12 {
        return vec![a];
    }
    let sweep = 4.0 * bulge.atan();
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let chord = (dx * dx + dy * dy).sqrt();
    if chord == 0.0 {
        return vec![a];
    }
    let radius = chord / (2.0 * (sweep / 2.0).sin());
    // Centre: from the chord midpoint along the left normal by radius·cos(sweep/2).
    let h = radius * (sweep / 2.0).cos();
    let (mx, my) = (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    let (nx, ny) = (-dy / chord, dx / chord);
    let c = [mx + nx * h, my + ny * h];
    let start = (a[1] - c[1]).atan2(a[0] - c[0]);
    let count = (sweep.abs().to_degrees().ceil() as usize).max(1);
    let r = radius.abs();
    (0..count)
        .map(|i| {
            let t = start + sweep * i as f64 / count as f64;
            [c[0] + r * t.cos(), c[1] + r * t.sin()]
        })
        .collect()
}

/// Distance from `p` to the segment `a`–`b`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let (vx, vy) = (p[0] - a[0], p[1] - a[1]);
    let len2 = ux * ux + uy * uy;
    let t = if len2 > 0.0 {
        ((vx * ux + vy * uy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (vx - t * ux, vy - t * uy);
    (dx * dx + dy * dy).sqrt()
}

/// Distance from `p` to the closed contour `c`.
fn contour_distance(p: [f64; 2], c: &[[f64; 2]]) -> f64 {
    let n = c.len();
    (0..n)
        .map(|i| segment_distance(p, c[i], c[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Symmetric largest vertex-to-contour distance (a Hausdorff distance over vertices).
pub fn max_distance(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    if a.is_empty() || b.is_empty() {
        return if a.len() == b.len() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    let one = |x: &[[f64; 2]], y: &[[f64; 2]]| {
        x.iter()
            .map(|&p| contour_distance(p, y))
            .fold(0.0, f64::max)
    };
    one(a, b).max(one(b, a))
}

/// Matches contours of `a` to those of `b` with the same label by nearest centroid, compares
/// each pair and notes unmatched ones.
pub fn compare_sets(a: &[Contour], b: &[Contour], tol: f64, diff: &mut super::Diff) {
    let mut used = vec![false; b.len()];
    for ca in a {
        let ka = ca.centroid();
        let best = b
            .iter()
            .enumerate()
            .filter(|(j, cb)| !used[*j] && cb.label == ca.label)
            .map(|(j, cb)| {
                let kb = cb.centroid();
                (j, (ka[0] - kb[0]).hypot(ka[1] - kb[1]))
            })
            .min_by(|x, y| x.1.total_cmp(&y.1));
        let Some((j, _)) = best else {
            diff.note(format!(
                "{} near ({:.3}, {:.3}): only in the first file",
                ca.label, ka[0], ka[1]
            ));
            continue;
        };
        used[j] = true;
        let d = max_distance(&ca.points, &b[j].points);
        diff.distance(d);
        if super::beyond(d, tol) {
            diff.note(format!(
                "{} near ({:.3}, {:.3}): contours differ by {d:.6} mm",
                ca.label, ka[0], ka[1]
            ));
        }
    }
    for (j, cb) in b.iter().enumerate().filter(|(j, _)| !used[*j]) {
        let k = cb.centroid();
        let _ = j;
        diff.note(format!(
            "{} near ({:.3}, {:.3}): only in the second file",
            cb.label, k[0], k[1]
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_circle_bulge() {
        // bulge 1 = 180° counter-clockwise from (1,0) to (-1,0) about O: passes (0, 1).
        let pts = bulge_points([1.0, 0.0], [-1.0, 0.0], 1.0);
        assert_eq!(pts.len(), 180);
        assert!(pts.iter().all(|p| (p[0].hypot(p[1]) - 1.0).abs() < 1e-12));
        assert!((pts[90][1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn distance_of_shifted_squares() {
        let a = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let b = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.2], [0.0, 1.2]];
        assert!((max_distance(&a, &b) - 0.2).abs() < 1e-12);
        assert_eq!(max_distance(&a, &a), 0.0);
    }
}
