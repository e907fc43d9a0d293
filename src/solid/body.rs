//! The 3D solid of a part as one watertight triangle mesh.
//!
//! Takes a `Part`; gives one closed, consistently oriented (outward normals) `Mesh` in mm,
//! placed as `part.params.print` asks (`print::Stack`). Every layer of the stack is its 2D
//! outside contour extruded (flattened to the chord tolerance); neighbouring layers are joined
//! by annular caps where they meet at one z, and by a groove flank (the hull zip of the two
//! contours) where a gap lies between them; the bore is one tube from z = 0 to the top; the
//! bottom and top caps are rings between the outermost contour and the bore. A set-screw hole, when asked for, is a polygonal prism (inscribed, chord tolerance)
//! along a radial axis through the hub wall: the hub's and the bore's walls get a window cut in
//! them and the prism's faces join the two (`screw`). Vertices are shared by index, so the
//! mesh is watertight by construction; the tests check it with parry3d's half-edge topology.

use super::mesh::{Column, Gap, Mesh, ring_points};
use super::print::Stack;
use super::screw::Window;
use super::triangulate;
use crate::geom::{Point2, signed_area};
use crate::part::{Part, PartError};

fn columns(bottom: &[u32], top: &[u32]) -> Vec<Column> {
    bottom
        .iter()
        .zip(top)
        .map(|(&bottom, &top)| Column {
            bottom,
            top,
            gap: Gap::None,
        })
        .collect()
}

/// The watertight solid of `part`.
pub fn solid(part: &Part) -> Result<Mesh, PartError> {
    let tol = part.params.chord_tolerance;
    let stack = Stack::of(part)?;
    let layers = stack.layers;
    let height = layers.last().map_or(0.0, |l| l.top);
    let mut hub = ring_points(&part.hub_contour, tol);
    let mut bore = ring_points(&part.bore.contour(), tol);
    let mut window = part
        .set_screw
        .map(|s| Window::new(&s, tol, &mut hub, &mut bore))
        .transpose()?;
    let mut mesh = Mesh::default();

    // Bore tube and hub wall, with the set-screw window cut into both.
    let bore_bottom = mesh.ring(&bore, 0.0);
    let bore_top = mesh.ring(&bore, height);
    let mut bore_columns = columns(&bore_bottom, &bore_top);
    let hub_bottom = mesh.ring(&hub, 0.0);
    let hub_top = mesh.ring(&hub, layers[0].top);
    let mut hub_columns = columns(&hub_bottom, &hub_top);
    if let Some(w) = &mut window {
        w.cut_walls(&mut mesh, &hub, &mut hub_columns, &bore, &mut bore_columns);
    }
    wall(&mut mesh, &hub_columns, false);
    wall(&mut mesh, &bore_columns, true);
    cap(
        &mut mesh,
        (&hub, &hub_bottom),
        (&bore, &bore_bottom),
        true,
        "bottom",
    )?;

    // The layers above the hub, each joined to the one below by an annular step, or by a
    // flank where the stack leaves a gap between them.
    let mut below = (hub, hub_top, layers[0].top, layers[0].kind);
    for layer in &layers[1..] {
        let points = ring_points(part.contour(layer.kind), tol);
        let bottom = mesh.ring(&points, layer.bottom);
        let top = mesh.ring(&points, layer.top);
        wall(&mut mesh, &columns(&bottom, &top), false);
        let lower = (&below.0[..], &below.1[..]);
        let upper = (&points[..], &bottom[..]);
        let (zip, what): (Zip, _) = if layer.bottom == below.2 {
            (triangulate::annulus, "step between layers")
        } else {
            (triangulate::hull_zip, "groove flank")
        };
        let up = signed_area(&points) > signed_area(&below.0);
        match part.foot(below.3, layer.kind) {
            Some(foot) if layer.bottom != below.2 => {
                // A groove beside the separator: the flank runs to the groove's own flange, an
                // annular step from there to the separator's edge.
                let foot = ring_points(foot, tol);
                let at = if up { layer.bottom } else { below.2 };
                let ids = mesh.ring(&foot, at);
                let foot = (&foot[..], &ids[..]);
                let step = (triangulate::annulus as Zip, "step to the separator");
                if up {
                    join(&mut mesh, foot, lower, true, (zip, what))?;
                    join(&mut mesh, upper, foot, true, step)?;
                } else {
                    join(&mut mesh, foot, upper, false, (zip, what))?;
                    join(&mut mesh, lower, foot, false, step)?;
                }
            }
            _ if up => join(&mut mesh, upper, lower, true, (zip, what))?,
            _ => join(&mut mesh, lower, upper, false, (zip, what))?,
        }
        below = (points, top, layer.top, layer.kind);
    }
    cap(
        &mut mesh,
        (&below.0, &below.1),
        (&bore, &bore_top),
        false,
        "top",
    )?;
    if let Some(w) = &window {
        w.faces(&mut mesh)?;
    }
    for v in &mut mesh.vertices {
        *v = stack.placement.apply(*v);
    }
    Ok(mesh)
}

/// A triangulation of the region between two nested rings.
type Zip = fn(&[Point2], &[Point2]) -> Option<Vec<[usize; 3]>>;

/// The annulus between `outer` and `inner` (points and their vertex ids), facing −z when
/// `down`.
fn cap(
    mesh: &mut Mesh,
    outer: (&[Point2], &[u32]),
    inner: (&[Point2], &[u32]),
    down: bool,
    what: &'static str,
) -> Result<(), PartError> {
    join(mesh, outer, inner, down, (triangulate::annulus, what))
}

/// The surface `zip` makes between `outer` and `inner` (points and their vertex ids, at one
/// height or two), its normals turned down when `down`; `what` names it if that fails.
fn join(
    mesh: &mut Mesh,
    outer: (&[Point2], &[u32]),
    inner: (&[Point2], &[u32]),
    down: bool,
    (zip, what): (Zip, &'static str),
) -> Result<(), PartError> {
    let tris = zip(outer.0, inner.0).ok_or(PartError::Triangulation { what })?;
    let n = outer.0.len();
    let id = |k: usize| if k < n { outer.1[k] } else { inner.1[k - n] };
    for t in tris {
        mesh.triangle(t.map(id), down);
    }
    Ok(())
}

/// The vertical wall through `cols` (a counter-clockwise ring); normals point to the right of
/// the ring's direction (outward), or to the left when `inward` (a bore).
fn wall(mesh: &mut Mesh, cols: &[Column], inward: bool) {
    let n = cols.len();
    for i in 0..n {
        let (a, b) = (cols[i], cols[(i + 1) % n]);
        match (a.gap, b.gap) {
            (Gap::None, _) | (_, Gap::None) => {
                // One quad, possibly with points on one of its vertical sides: a fan from the
                // bottom corner of the whole side.
                let mut ring = Vec::with_capacity(6);
                if a.gap == Gap::None {
                    ring.extend([a.bottom, b.bottom]);
                    ring.extend(interior(b.gap));
                    ring.extend([b.top, a.top]);
                } else {
                    ring.extend([b.bottom, b.top, a.top]);
                    ring.extend(interior(a.gap).into_iter().rev());
                    ring.push(a.bottom);
                }
                for k in 1..ring.len() - 1 {
                    mesh.triangle([ring[0], ring[k], ring[k + 1]], inward);
                }
            }
            _ => {
                // Both sides cut by the hole: a quad below it and one above.
                let (al, au) = low_up(a.gap);
                let (bl, bu) = low_up(b.gap);
                mesh.triangle([a.bottom, b.bottom, bl], inward);
                mesh.triangle([a.bottom, bl, al], inward);
                mesh.triangle([au, bu, b.top], inward);
                mesh.triangle([au, b.top, a.top], inward);
            }
        }
    }
}

/// The vertices inside a vertical edge, bottom to top.
fn interior(gap: Gap) -> Vec<u32> {
    match gap {
        Gap::None => vec![],
        Gap::Pinch(v) => vec![v],
        Gap::Open { low, up } => vec![low, up],
    }
}

fn low_up(gap: Gap) -> (u32, u32) {
    match gap {
        Gap::None => (u32::MAX, u32::MAX),
        Gap::Pinch(v) => (v, v),
        Gap::Open { low, up } => (low, up),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::tests::assert_near;
    use crate::model::PartParams;
    use std::collections::HashMap;

    /// Satisfied designs other than the paper's optimum make solids with a volume.
    #[test]
    fn other_satisfied_designs_make_solids() {
        use crate::model::{Design, SolverOptions};
        use crate::profile::{self, outline};
        for dc in [-0.15, -0.12] {
            let design = Design {
                dc,
                ..Design::paper_optimum()
            };
            let p = profile::solve(&design, &SolverOptions::default());
            let part =
                crate::part::build(&outline::close(&p), &PartParams::default(), p.design.span)
                    .expect("part");
            assert!(solid(&part).expect("solid").volume() > 0.0);
        }
    }

    /// Every directed edge appears once and its reverse once.
    fn assert_closed_and_oriented(mesh: &Mesh) {
        let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
        for t in &mesh.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        for (&(a, b), &count) in &edges {
            assert_eq!(count, 1, "edge {a}-{b} used {count} times");
            assert_eq!(edges.get(&(b, a)), Some(&1), "edge {a}-{b} has no twin");
        }
    }

    #[test]
    fn plain_solid_is_closed_with_the_layer_volume() {
        let params = PartParams {
            set_screw_diameter: None,
            print: crate::model::PrintParams {
                orientation: crate::model::Orientation::Design,
                groove_flank: std::f64::consts::FRAC_PI_2,
            },
            ..PartParams::default()
        };
        let part = crate::part::tests::paper_part(90, &params);
        let mesh = solid(&part).expect("mesh");
        assert_closed_and_oriented(&mesh);
        let tol = params.chord_tolerance;
        let bore = signed_area(&part.bore.contour().flatten(tol).points);
        let expected: f64 = part
            .layers()
            .iter()
            .map(|l| {
                (signed_area(&part.contour(l.kind).flatten(tol).points) - bore) * (l.top - l.bottom)
            })
            .sum();
        assert_near!(mesh.volume(), expected, 1e-9 * expected);
    }

    #[test]
    fn solid_with_set_screw_is_closed() {
        let part = crate::part::tests::paper_part(90, &PartParams::default());
        let mesh = solid(&part).expect("mesh");
        assert_closed_and_oriented(&mesh);
        // The printed stack: two flanks of the same height between the flanges and the core.
        let l = Stack::of(&part).expect("stack").layers;
        assert_near!(l[2].bottom - l[1].top, l[3].bottom - l[2].top, 1e-12);
        assert!(l[2].bottom - l[1].top > 0.0);
        // Euler characteristic of a solid with two through holes (bore, screw): V − E + F = −2.
        let v = mesh.vertices.len() as i64;
        let f = mesh.triangles.len() as i64;
        assert_eq!(v - 3 * f / 2 + f, -2);
    }
}
