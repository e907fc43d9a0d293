//! Helpers for the part, STL and DXF tests: the paper's part, STL round trips through stl_io,
//! parry3d's half-edge topology and an independent volume of the stacked layers.

use parry3d_f64::mass_properties::MassProperties;
use parry3d_f64::math::Vector;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use pulleygen::geom::{Point2, Vec2};
use pulleygen::model::{Design, PartParams, SolverOptions};
use pulleygen::part::{self, LayerKind, Part};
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

/// The largest s along `d` where the line s·d + w·t crosses `poly`.
fn reach(poly: &[Point2], (d, t): (Vec2, Vec2), w: f64) -> f64 {
    let n = poly.len();
    (0..n)
        .filter_map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let (wa, wb) = (a.coords.dot(&t) - w, b.coords.dot(&t) - w);
            ((wa < 0.0) != (wb < 0.0)).then(|| (a + (b - a) * (wa / (wa - wb))).coords.dot(&d))
        })
        .fold(f64::MIN, f64::max)
}

/// Contour flattening of the independent volume (mm): fine enough that its polygons stand for
/// the exact contours well under 0.01 % of the volume.
const FINE: f64 = 1e-5;

/// Volume of the solid from its layer stack alone: each layer's contour area (shoelace, the
/// contours flattened at `FINE`) less the bore's, times its thickness; each V-flank of height a
/// (`pulleygen::solid::brep::build(part).stack`) between a flange F and a groove bottom C (points
/// of equal outward normal joined) is the Minkowski mix (1 − t)F + tC, of area
/// (1 − t)²A_F + 2t(1 − t)M + t²A_C with M the mixed area, so its volume is a(A_F + M + A_C)/3
/// less the bore; less the set-screw hole, ∫ 2√(ρ² − w²)·(s_hub(w) − s_bore(w)) dw across it
/// (s the reach of the hub's and the bore's contours along its axis at offset w), by the
/// midpoint rule. A part with one groove.
pub fn independent_volume(part: &Part) -> f64 {
    let stack = pulleygen::solid::brep::build(part).expect("brep").stack;
    let flat = |kind| part.contour(kind).flatten(FINE).points;
    let bore = part.bore.contour().flatten(FINE).points;
    let bore_area = shoelace(&bore);
    let layers: f64 = stack
        .layers
        .iter()
        .map(|l| (shoelace(&flat(l.kind)) - bore_area) * (l.top - l.bottom))
        .sum();
    let (f, c) = (flat(LayerKind::Flange), flat(LayerKind::Core));
    let a = stack.flank;
    let flank = a * (shoelace(&f) + mixed_area(&f, &c) + shoelace(&c)) / 3.0 - bore_area * a;
    let Some(s) = part.set_screw else {
        return layers + 2.0 * flank;
    };
    let d = Vec2::new(s.angle.cos(), s.angle.sin());
    let axes = (d, Vec2::new(-d.y, d.x));
    let rho = 0.5 * s.diameter;
    let hub = part.hub_contour.flatten(FINE).points;
    let n = 20_000;
    let step = 2.0 * rho / n as f64;
    let hole: f64 = (0..n)
        .map(|k| {
            let w = -rho + (k as f64 + 0.5) * step;
            2.0 * (rho * rho - w * w).sqrt() * (reach(&hub, axes, w) - reach(&bore, axes, w)) * step
        })
        .sum();
    layers + 2.0 * flank - hole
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
