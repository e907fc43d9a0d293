//! Closed 2D contours as point lists, and the distances the DXF and SVG diffs need.

use crate::geom::{chord_count, eps};

/// Largest sagitta of the chords a bulge arc is read as (mm): far below any tolerance a diff
/// is run with, so that an arc-form contour and its chord form compare by their geometry.
pub const BULGE_SAGITTA: f64 = 1e-5;

/// A closed contour: vertices in order, the last joined to the first.
#[derive(Clone, Debug, PartialEq)]
pub struct PointContour {
    /// What the contour is, e.g. `CUT lwpolyline`; only contours of one label are matched.
    pub label: String,
    pub points: Vec<[f64; 2]>,
}

impl PointContour {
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
/// counter-clockwise), excluding `b`, at most 1° apart and with sagitta at most `BULGE_SAGITTA`
/// (an arc of a large radius and a small sweep is not its chord).
pub fn bulge_points(a: [f64; 2], b: [f64; 2], bulge: f64) -> Vec<[f64; 2]> {
    if bulge.abs() < eps::ANGLE_TIE {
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
    let r = radius.abs();
    let count = (sweep.abs().to_degrees().ceil() as usize)
        .max(chord_count(sweep, r, BULGE_SAGITTA))
        .max(1);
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

/// Pairs contours of `a` with those of `b` of the same label, closest centroids first (so that
/// the order of the files does not decide the pairing), compares each pair and notes unmatched
/// ones.
pub fn compare_sets(a: &[PointContour], b: &[PointContour], tol: f64, diff: &mut super::Diff) {
    let (ka, kb): (Vec<_>, Vec<_>) = (
        a.iter().map(PointContour::centroid).collect(),
        b.iter().map(PointContour::centroid).collect(),
    );
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, ca) in a.iter().enumerate() {
        for (j, _) in b.iter().enumerate().filter(|(_, cb)| cb.label == ca.label) {
            pairs.push(((ka[i][0] - kb[j][0]).hypot(ka[i][1] - kb[j][1]), i, j));
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let (mut partner, mut used) = (vec![None; a.len()], vec![false; b.len()]);
    for (_, i, j) in pairs {
        if partner[i].is_none() && !used[j] {
            partner[i] = Some(j);
            used[j] = true;
        }
    }
    for (i, ca) in a.iter().enumerate() {
        let k = ka[i];
        let Some(j) = partner[i] else {
            diff.note(format!(
                "{} near ({:.3}, {:.3}): only in the first file",
                ca.label, k[0], k[1]
            ));
            continue;
        };
        let d = max_distance(&ca.points, &b[j].points);
        diff.distance(d);
        if super::beyond(d, tol) {
            diff.note(format!(
                "{} near ({:.3}, {:.3}): contours differ by {d:.6} mm",
                ca.label, k[0], k[1]
            ));
        }
    }
    for (j, cb) in b.iter().enumerate().filter(|(j, _)| !used[*j]) {
        let k = kb[j];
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
        assert_eq!(
            pts.len(),
            chord_count(std::f64::consts::PI, 1.0, BULGE_SAGITTA)
        );
        assert!(pts.len() >= 180);
        assert!(pts.iter().all(|p| (p[0].hypot(p[1]) - 1.0).abs() < 1e-12));
        assert!((pts[pts.len() / 2][1] - 1.0).abs() < 1e-12);
    }

    /// An arc of radius 1 m over half a degree (sagitta 9.5 µm) is read as its points, not as
    /// its chord: every point lies on the circle and the middle one is the sagitta off the chord.
    #[test]
    fn flat_bulges_are_not_their_chords() {
        let (r, sweep) = (1000.0f64, 0.5f64.to_radians());
        let (a, b) = ([r, 0.0], [r * sweep.cos(), r * sweep.sin()]);
        let pts = bulge_points(a, b, (sweep / 4.0).tan());
        assert!(pts.len() > 1);
        assert!(pts.iter().all(|p| (p[0].hypot(p[1]) - r).abs() < 1e-9));
        let chord = max_distance(&[a, b], &[a, b]);
        assert_eq!(chord, 0.0);
        let mut with_end = pts.clone();
        with_end.push(b);
        let sagitta = r * (1.0 - (sweep / 2.0).cos());
        let off_chord = with_end
            .iter()
            .map(|&p| segment_distance(p, a, b))
            .fold(0.0, f64::max);
        assert!(
            (off_chord - sagitta).abs() < BULGE_SAGITTA,
            "{off_chord} vs {sagitta}"
        );
    }

    #[test]
    fn distance_of_shifted_squares() {
        let a = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let b = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.2], [0.0, 1.2]];
        assert!((max_distance(&a, &b) - 0.2).abs() < 1e-12);
        assert_eq!(max_distance(&a, &a), 0.0);
    }

    #[test]
    fn clockwise_bulge_passes_below() {
        // bulge −1 = 180° clockwise from (1,0) to (-1,0) about O: passes (0, −1).
        let pts = bulge_points([1.0, 0.0], [-1.0, 0.0], -1.0);
        let mid = pts[pts.len() / 2];
        assert!((mid[1] + 1.0).abs() < 1e-12, "{mid:?}");
    }

    /// Every vertex of the square lies on the spiked square, but the spike's tip is 1 from the
    /// square: a one-sided distance would miss it in one order.
    #[test]
    fn distance_is_symmetric() {
        let square = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        let spiked = [
            [0.0, 0.0],
            [5.0, -1.0],
            [10.0, 0.0],
            [10.0, 10.0],
            [0.0, 10.0],
        ];
        assert!((max_distance(&square, &spiked) - 1.0).abs() < 1e-12);
        assert!((max_distance(&spiked, &square) - 1.0).abs() < 1e-12);
        assert_eq!(max_distance(&square, &[]), f64::INFINITY);
    }

    fn contour(label: &str, dx: f64) -> PointContour {
        PointContour {
            label: label.into(),
            points: vec![[dx, 0.0], [dx + 1.0, 0.0], [dx + 1.0, 1.0], [dx, 1.0]],
        }
    }

    /// Contours are matched by label and nearest centroid whatever their order (the CUT at 5
    /// keeps its partner even though the CUT at 0 comes first); a contour with no partner is
    /// named on its side.
    #[test]
    fn sets_match_by_label_and_centroid() {
        let a = [contour("CUT", 0.0), contour("CUT", 5.0)];
        let b = [contour("CUT", 5.0), contour("CUT", 0.0)];
        let mut d = crate::diff::Diff::default();
        compare_sets(&a, &b, 1e-9, &mut d);
        assert!(d.within_tolerance(), "{d:?}");
        let b = [contour("CUT", 5.0), contour("ENGRAVE", 0.0)];
        let mut d = crate::diff::Diff::default();
        compare_sets(&a, &b, 1e-9, &mut d);
        assert_eq!(
            d.differences,
            vec![
                "CUT near (0.500, 0.500): only in the first file",
                "ENGRAVE near (0.500, 0.500): only in the second file",
            ]
        );
        let b = [contour("CUT", 0.0), contour("CUT", 5.3)];
        let mut d = crate::diff::Diff::default();
        compare_sets(&a, &b, 0.1, &mut d);
        assert_eq!(
            d.differences,
            vec!["CUT near (5.500, 0.500): contours differ by 0.300000 mm"]
        );
    }
}
