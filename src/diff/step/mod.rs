//! STEP (the solid `export::step` writes): faces by surface type, the solid's bounding box, its
//! volume and the largest distance between the two files' edges.
//!
//! Takes two STEP files of pulleygen's (each read back into a `solid::brep::Shell` by `read`,
//! over the Part 21 syntax of `part21`); gives a `Diff`:
//! - the numbers of plane, cylinder and B-spline faces: a count that differs is a difference;
//! - the solid's bounding box, the box of its sampled edges (`sample`: faces are bounded by
//!   their edges), compared corner by corner;
//! - the solid's volume, from its mesh (`solid::tessellate`, the STL's mesher), compared within
//!   the tolerance × the surface area;
//! - the Hausdorff distance of the two edge networks: every sampled edge point of one file from
//!   the nearest segment of the other's sampled edges, and back (parry3d-f64 polyline queries),
//!   as `Diff::largest`.
//!
//! The box, the volume and the distance are differences beyond the tolerance. Identical files give 0;
//! where two files' edges are parametrised alike (the same design rebuilt), sampling adds
//! nothing, and otherwise at most the chords' sagitta (`sample::ARC_SAGITTA`, and a B-spline's
//! between its `sample::SPAN_SAMPLES` points).
//!
//! Read by hand rather than through a Part 21 crate: the ones that build with our toolchain
//! bring whole generated schemas (step-io 0.3: ~215k lines) to read the dozen entities the
//! writer uses.

mod part21;
mod read;
#[cfg(test)]
mod round_trip;
mod sample;

use super::{Diff, DiffError, beyond, read};
use crate::solid::brep::{Shell, Surface};
use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::Polyline;
use rayon::prelude::*;
use sample::EdgeSamples;
use std::path::Path;

/// Compares the solids of the STEP files `pa` and `pb` within `tol` (mm).
pub fn compare(pa: &Path, pb: &Path, tol: f64) -> Result<Diff, DiffError> {
    Ok(compare_shells(&parse(pa)?, &parse(pb)?, tol))
}

/// The solid of the STEP file at `path`.
fn parse(path: &Path) -> Result<Shell, DiffError> {
    let bad = |e: String| DiffError::Parse(path.to_path_buf(), "STEP", e);
    let bytes = read(path)?;
    let text = std::str::from_utf8(&bytes).map_err(|e| bad(format!("not text: {e}")))?;
    read::shell(text).map_err(bad)
}

/// Face counts by surface type, bounding boxes and the edge networks' distance of two shells.
fn compare_shells(a: &Shell, b: &Shell, tol: f64) -> Diff {
    let mut diff = Diff::default();
    face_counts(a, b, &mut diff);
    let (sa, sb) = (EdgeSamples::of(a), EdgeSamples::of(b));
    bounding_boxes(&sa, &sb, tol, &mut diff);
    volumes(a, b, tol, &mut diff);
    edge_distance(&sa, &sb, tol, &mut diff);
    diff
}

/// Chord tolerance (mm) of the meshes the volumes are measured on (`solid::tessellate`, a
/// quarter of the default 5 µm, as the STL's): their volumes lie within 0.01 % of the solids'.
const VOLUME_CHORDS: f64 = 1.25e-3;

/// The solids' volumes, from their meshes: a difference beyond `tol` × the surface area (what a
/// uniform shift of the surface by `tol` changes it by) is one.
fn volumes(a: &Shell, b: &Shell, tol: f64, diff: &mut Diff) {
    let mesh = |s: &Shell| crate::solid::tessellate::mesh(s, VOLUME_CHORDS);
    let (ma, mb) = match (mesh(a), mesh(b)) {
        (Ok(ma), Ok(mb)) => (ma, mb),
        (Err(e), _) | (_, Err(e)) => {
            diff.note(format!("a solid cannot be meshed for its volume: {e}"));
            return;
        }
    };
    let (va, vb) = (ma.volume(), mb.volume());
    if beyond((va - vb).abs(), tol * ma.area().max(1.0)) {
        diff.note(format!("volume {va:.3} vs {vb:.3} mm³"));
    }
}

/// The surface types faces are counted by, in words.
const FACE_KINDS: [&str; 3] = ["plane", "cylinder", "B-spline"];

/// The numbers of faces on planes, cylinders and B-spline surfaces.
fn faces_by_kind(shell: &Shell) -> [usize; 3] {
    let mut counts = [0; 3];
    for face in &shell.faces {
        counts[match face.surface {
            Surface::Plane { .. } => 0,
            Surface::Cylinder { .. } => 1,
            Surface::Ruled { .. } => 2,
        }] += 1;
    }
    counts
}

fn face_counts(a: &Shell, b: &Shell, diff: &mut Diff) {
    let (ca, cb) = (faces_by_kind(a), faces_by_kind(b));
    for k in 0..FACE_KINDS.len() {
        if ca[k] != cb[k] {
            diff.note(format!("{} vs {} {} faces", ca[k], cb[k], FACE_KINDS[k]));
        }
    }
}

fn bounding_boxes(a: &EdgeSamples, b: &EdgeSamples, tol: f64, diff: &mut Diff) {
    let (Some((la, ha)), Some((lb, hb))) = (a.bounds(), b.bounds()) else {
        diff.note("a solid has no edges".into());
        return;
    };
    let d = (0..3)
        .map(|i| (la[i] - lb[i]).abs().max((ha[i] - hb[i]).abs()))
        .fold(0.0, f64::max);
    if beyond(d, tol) {
        diff.note(format!(
            "bounding boxes differ by {d:.6} mm: {}..{} vs {}..{}",
            corner(la),
            corner(ha),
            corner(lb),
            corner(hb)
        ));
    }
}

/// "(x, y, z)" to the µm.
fn corner(c: [f64; 3]) -> String {
    format!("({:.3}, {:.3}, {:.3})", c[0], c[1], c[2])
}

fn edge_distance(a: &EdgeSamples, b: &EdgeSamples, tol: f64, diff: &mut Diff) {
    let (Some(pa), Some(pb)) = (polyline(a), polyline(b)) else {
        return;
    };
    let d = one_sided(a, &pb).max(one_sided(b, &pa));
    diff.distance(d);
    if beyond(d, tol) {
        diff.note(format!("largest edge distance {d:.6} mm"));
    }
}

/// The segments of `s` as one parry polyline, None without segments.
fn polyline(s: &EdgeSamples) -> Option<Polyline> {
    if s.segments.is_empty() {
        return None;
    }
    let points = s
        .points
        .iter()
        .map(|p| Vector::new(p.x, p.y, p.z))
        .collect();
    Some(Polyline::new(points, Some(s.segments.clone())))
}

/// Largest distance of a point of `from` from `to` (the maximum does not depend on the order
/// the threads take the points in).
fn one_sided(from: &EdgeSamples, to: &Polyline) -> f64 {
    from.points
        .par_iter()
        .map(|p| to.distance_to_local_point(Vector::new(p.x, p.y, p.z), false))
        .reduce(|| 0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::model::PartParams;
    use crate::solid::brep::Curve;
    use nalgebra::Vector3;

    fn paper_shell() -> Shell {
        let part = crate::part::tests::paper_part(450, &PartParams::default());
        crate::solid::brep::build(&part).expect("brep").shell
    }

    /// `shell` moved by `d`: every point it holds.
    fn translated(shell: &Shell, d: Vector3<f64>) -> Shell {
        let mut s = shell.clone();
        s.vertices.iter_mut().for_each(|p| *p += d);
        for row in &mut s.rows {
            row.points.iter_mut().for_each(|p| *p += d);
        }
        for edge in &mut s.edges {
            match &mut edge.curve {
                Curve::Circle { centre, .. } => *centre += d,
                Curve::Polyline(points) => points.iter_mut().for_each(|p| *p += d),
                Curve::Line | Curve::Spline(_) => {}
            }
        }
        for face in &mut s.faces {
            match &mut face.surface {
                Surface::Plane { origin, .. } | Surface::Cylinder { origin, .. } => *origin += d,
                Surface::Ruled { .. } => {}
            }
        }
        s
    }

    #[test]
    fn a_shell_equals_itself() {
        let s = paper_shell();
        let d = compare_shells(&s, &s, 0.0);
        assert!(d.within_tolerance(), "{d:?}");
        assert_eq!(d.largest, 0.0);
    }

    /// Moved up by 0.01 mm: the top edges lie 0.01 above everything of the original, and every
    /// point of either is within 0.01 of the other's copy of it.
    #[test]
    fn a_moved_shell_differs_by_the_move() {
        let s = paper_shell();
        let moved = translated(&s, Vector3::new(0.0, 0.0, 0.01));
        let d = compare_shells(&s, &moved, 1e-3);
        assert_near!(d.largest, 0.01, 1e-9);
        assert!(
            d.differences
                .iter()
                .any(|m| m.starts_with("bounding boxes differ by 0.010000 mm")),
            "{d:?}"
        );
        assert!(
            d.differences
                .iter()
                .any(|m| m == "largest edge distance 0.010000 mm"),
            "{d:?}"
        );
        assert!(compare_shells(&s, &moved, 0.02).within_tolerance());
    }

    #[test]
    fn a_dropped_face_is_counted() {
        let s = paper_shell();
        let mut fewer = s.clone();
        let last = fewer.faces.pop().expect("faces");
        assert!(matches!(last.surface, Surface::Plane { .. }), "the top cap");
        let planes = faces_by_kind(&s)[0];
        let d = compare_shells(&s, &fewer, 1e-6);
        assert_eq!(
            d.differences,
            vec![format!("{planes} vs {} plane faces", planes - 1)],
            "the face's edges stay in the shell, so only the count differs"
        );
    }
}
