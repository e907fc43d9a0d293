//! Helpers for the part, STL and DXF tests: the paper's part, STL round trips through stl_io,
//! parry3d's half-edge topology and an independent volume of the stacked layers.

use parry3d_f64::mass_properties::MassProperties;
use parry3d_f64::math::Vector;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use pulleygen::geom::{Point2, Vec2};
use pulleygen::model::{Design, PartParams, SolverOptions};
use pulleygen::part::{self, Arc, Part};
use pulleygen::profile::{self, outline};

/// The part of the paper's optimum with N steps.
pub fn paper_part(steps: usize, params: &PartParams) -> Part {
    let p = profile::solve(
        &Design::paper_optimum(),
        &SolverOptions {
            steps,
            ..SolverOptions::default()
        },
    );
    part::build(&outline::close(&p), params, p.design.span).expect("part")
}

/// The part of a spec file.
pub fn spec_part(spec: &pulleygen::spec::Spec) -> Part {
    let p = profile::solve(&spec.design, &spec.solver);
    part::build(&outline::close(&p), &spec.part, spec.design.span).expect("part")
}

/// Shoelace area of a closed polygon.
pub fn shoelace(points: &[Point2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            0.5 * (a.x * b.y - a.y * b.x)
        })
        .sum()
}

/// Mixed area V(K, L) = ½ Σ over the edges e of L of h_K(u_e)·|e| (h_K the support function
/// of K, u_e the outward unit normal of e) of two convex counter-clockwise polygons: the area of
/// (1 − t)·K + t·L is (1 − t)²·A(K) + 2t(1 − t)·V + t²·A(L).
pub fn mixed_area(k: &[Point2], l: &[Point2]) -> f64 {
    let m = l.len();
    (0..m)
        .map(|i| {
            let e = l[(i + 1) % m] - l[i];
            let normal = Vec2::new(e.y, -e.x); // |normal| = |e|
            let support = k
                .iter()
                .map(|p| p.coords.dot(&normal))
                .fold(f64::MIN, f64::max);
            0.5 * support
        })
        .sum()
}

/// Volume of the stack from its layer areas (shoelace on the flattened contours) times their
/// thickness, plus the two groove flanks of height a (`pulleygen::solid::Stack`) — each the hull of the
/// flange and groove-bottom contours, whose sections have the area of the mixed-area
/// quadratic, so a·(A_flange + V + A_core)/3 minus the bore —, minus the set-screw hole
/// integrated across its cross-section.
pub fn independent_volume(part: &Part) -> f64 {
    let tol = part.params.chord_tolerance;
    let bore = part.bore.contour().flatten(tol).points;
    let bore_area = shoelace(&bore);
    let layers: f64 = part
        .layers()
        .iter()
        .map(|l| {
            (shoelace(&part.contour(l.kind).flatten(tol).points) - bore_area) * (l.top - l.bottom)
        })
        .sum();
    let a = pulleygen::solid::Stack::of(part).expect("stack").flank;
    let (flange, core) = (
        part.flange.flatten(tol).points,
        part.core.flatten(tol).points,
    );
    let hull = (shoelace(&flange) + mixed_area(&flange, &core) + shoelace(&core)) / 3.0;
    let layers = layers + 2.0 * a * (hull - bore_area);
    let Some(screw) = part.set_screw else {
        return layers;
    };
    // The hole: the M-gon inscribed in the screw circle (M the chord count at the tolerance,
    // rounded up to a multiple of 4, at least 8), along d; at offset w its height is that of
    // the M-gon and its length runs from the bore's wall to the hub's.
    let rho = 0.5 * screw.diameter;
    let full = Arc::new(
        Point2::origin(),
        Point2::new(rho, 0.0),
        Point2::new(rho, 0.0),
        true,
    );
    let m = full.chord_count(tol).max(8).div_ceil(4) * 4;
    let chain: Vec<(f64, f64)> = (0..=m / 2)
        .rev()
        .map(|k| {
            let phi = k as f64 * std::f64::consts::TAU / m as f64;
            (rho * phi.cos(), rho * phi.sin())
        })
        .collect();
    let half_height = |w: f64| {
        let k = chain
            .partition_point(|c| c.0 <= w)
            .clamp(1, chain.len() - 1);
        let (a, b) = (chain[k - 1], chain[k]);
        a.1 + (b.1 - a.1) * (w - a.0) / (b.0 - a.0)
    };
    let d = Vec2::new(screw.angle.cos(), screw.angle.sin());
    let t = Vec2::new(-d.y, d.x);
    let hub = part.hub_contour.flatten(tol).points;
    // Edges of a polygon on the hole's side that reach into the window |w| ≤ ρ, in (s, w);
    // the wall along d at offset w is the farthest crossing.
    let window_edges = |poly: &[Point2]| -> Vec<[(f64, f64); 2]> {
        let n = poly.len();
        let sw = |p: Point2| (p.coords.dot(&d), p.coords.dot(&t));
        (0..n)
            .map(|i| [sw(poly[i]), sw(poly[(i + 1) % n])])
            .filter(|[a, b]| {
                (a.0 > 0.0 || b.0 > 0.0) && a.1.min(b.1) <= rho && a.1.max(b.1) >= -rho
            })
            .collect()
    };
    let (hub_edges, bore_edges) = (window_edges(&hub), window_edges(&bore));
    let reach = |edges: &[[(f64, f64); 2]], w: f64| {
        edges
            .iter()
            .filter(|[(_, wa), (_, wb)]| (wa - w) * (wb - w) <= 0.0 && wa != wb)
            .map(|[(sa, wa), (sb, wb)]| sa + (sb - sa) * ((w - wa) / (wb - wa)))
            .fold(0.0, f64::max)
    };
    let samples = 40_000;
    let dw = 2.0 * rho / samples as f64;
    let hole: f64 = (0..samples)
        .map(|k| {
            let w = -rho + (k as f64 + 0.5) * dw;
            2.0 * half_height(w) * (reach(&hub_edges, w) - reach(&bore_edges, w)) * dw
        })
        .sum();
    layers - hole
}

/// Writes the mesh as STL and reads it back with stl_io (which merges equal vertices).
pub fn stl_round_trip(mesh: &pulleygen::solid::Mesh) -> (Vec<u8>, stl_io::IndexedMesh) {
    let mut bytes = Vec::new();
    pulleygen::export::stl::write(mesh, &mut bytes).expect("write");
    let read = stl_io::read_stl(&mut std::io::Cursor::new(&bytes)).expect("read");
    (bytes, read)
}

/// What parry3d says about a mesh: open half-edges, volume.
pub struct Topology {
    pub open_half_edges: usize,
    pub half_edges: usize,
    pub volume: f64,
}

/// Builds the parry3d mesh (`TriMesh::new`, then the topology flags, so that nothing is hidden)
/// and counts half-edges without a twin.
pub fn parry_topology(vertices: &[[f64; 3]], indices: &[[u32; 3]]) -> Result<Topology, String> {
    let verts: Vec<Vector> = vertices
        .iter()
        .map(|v| Vector::new(v[0], v[1], v[2]))
        .collect();
    let volume = MassProperties::from_trimesh(1.0, &verts, indices).mass();
    let mut mesh = TriMesh::new(verts, indices.to_vec()).map_err(|e| format!("{e:?}"))?;
    mesh.set_flags(
        TriMeshFlags::MERGE_DUPLICATE_VERTICES
            | TriMeshFlags::HALF_EDGE_TOPOLOGY
            | TriMeshFlags::ORIENTED,
    )
    .map_err(|e| format!("{e:?}"))?;
    let topo = mesh.topology().ok_or("no topology")?;
    Ok(Topology {
        open_half_edges: topo
            .half_edges
            .iter()
            .filter(|h| h.twin == u32::MAX)
            .count(),
        half_edges: topo.half_edges.len(),
        volume,
    })
}

/// Signed volume of an stl_io mesh (> 0 for outward normals).
pub fn signed_volume(m: &stl_io::IndexedMesh) -> f64 {
    m.faces
        .iter()
        .map(|f| {
            let [a, b, c] = f.vertices.map(|i| m.vertices[i].0.map(f64::from));
            let cross = [
                b[1] * c[2] - b[2] * c[1],
                b[2] * c[0] - b[0] * c[2],
                b[0] * c[1] - b[1] * c[0],
            ];
            (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
        })
        .sum()
}

/// Vertices and indices of an stl_io mesh in f64.
pub fn stl_arrays(m: &stl_io::IndexedMesh) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    (
        m.vertices.iter().map(|v| v.0.map(f64::from)).collect(),
        m.faces
            .iter()
            .map(|f| f.vertices.map(|i| i as u32))
            .collect(),
    )
}
