//! The STEP file `build` writes, read back by a small Part 21 reader written here: every
//! reference resolves, the product and solid structure is there, every face loop is closed and
//! lies on its plane, every edge is used by exactly two faces in opposite directions, the
//! Euler characteristic is the STL's, and the volume from the faces equals the STL mesh's
//! (read from the STL written beside it) to 0.1 %. The bytes are the same on a second build,
//! with the fixed time stamp. OpenCascade reads the same files in scripts/check_step.py.

mod common;
use common::*;
use std::collections::HashMap;
use std::path::Path;

type V3 = [f64; 3];

/// One entity: its type name (empty for a complex entity) and its parameter text.
struct Entity {
    kind: String,
    args: String,
}

/// The DATA section's entities by number.
fn parse(text: &str) -> HashMap<usize, Entity> {
    let start = text.find("\nDATA;").expect("DATA section") + 6;
    let end = text.rfind("ENDSEC;").expect("ENDSEC");
    let mut out = HashMap::new();
    for statement in text[start..end].split(';') {
        let s = statement.trim();
        if s.is_empty() {
            continue;
        }
        let (id, body) = s.split_once('=').expect("#n=…");
        let id: usize = id.trim_start_matches('#').parse().expect("entity number");
        let open = body.find('(').expect("parameters");
        let entity = Entity {
            kind: body[..open].trim().to_string(),
            args: body[open..].to_string(),
        };
        assert!(out.insert(id, entity).is_none(), "#{id} defined twice");
    }
    out
}

/// The `#n` references in `s`, in order.
fn refs(s: &str) -> Vec<usize> {
    let mut out = Vec::new();
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'#' {
            let j = (i + 1..b.len())
                .find(|&j| !b[j].is_ascii_digit())
                .unwrap_or(b.len());
            out.push(s[i + 1..j].parse().expect("reference"));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// The numbers inside the innermost parentheses of `s` (a point's or a direction's).
fn triple(s: &str) -> V3 {
    let inner = &s[s.rfind('(').expect("(") + 1..s.find(')').expect(")")];
    let v: Vec<f64> = inner
        .split(',')
        .map(|x| x.trim().parse().expect("real"))
        .collect();
    [v[0], v[1], v[2]]
}

/// Whether the last parameter is `.T.`.
fn flag(s: &str) -> bool {
    let t = s.rfind(".T.");
    let f = s.rfind(".F.");
    match (t, f) {
        (Some(t), Some(f)) => t > f,
        (Some(_), None) => true,
        (None, Some(_)) => false,
        (None, None) => panic!("no logical in {s}"),
    }
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// What the topology checks found.
struct Solid {
    volume: f64,
    euler: i64,
    faces: usize,
}

/// Checks the B-rep of a STEP file and gives its volume and Euler characteristic.
fn check_brep(text: &str) -> Solid {
    let e = parse(text);
    for (id, entity) in &e {
        for r in refs(&entity.args) {
            assert!(e.contains_key(&r), "#{id} refers to missing #{r}");
        }
    }
    let of_kind = |k: &str| -> Vec<usize> {
        let mut ids: Vec<usize> = e
            .iter()
            .filter(|(_, x)| x.kind == k)
            .map(|(&i, _)| i)
            .collect();
        ids.sort_unstable();
        ids
    };
    let solids = of_kind("MANIFOLD_SOLID_BREP");
    assert_eq!(solids.len(), 1, "one solid");
    for k in [
        "PRODUCT",
        "PRODUCT_DEFINITION",
        "SHAPE_DEFINITION_REPRESENTATION",
        "ADVANCED_BREP_SHAPE_REPRESENTATION",
    ] {
        assert_eq!(of_kind(k).len(), 1, "one {k}");
    }
    let shell = refs(&e[&solids[0]].args)[0];
    assert_eq!(e[&shell].kind, "CLOSED_SHELL");
    let faces = refs(&e[&shell].args);
    assert_eq!(
        faces.len(),
        of_kind("ADVANCED_FACE").len(),
        "every face in the shell"
    );
    let point = |vertex: usize| {
        assert_eq!(e[&vertex].kind, "VERTEX_POINT");
        let p = refs(&e[&vertex].args)[0];
        assert_eq!(e[&p].kind, "CARTESIAN_POINT");
        triple(&e[&p].args)
    };
    // Directed uses of each edge: (edge, forward).
    let mut uses: HashMap<usize, Vec<bool>> = HashMap::new();
    let mut vertices: HashMap<usize, ()> = HashMap::new();
    let (mut volume, mut loops) = (0.0, 0i64);
    for &f in &faces {
        let face = &e[&f];
        assert_eq!(face.kind, "ADVANCED_FACE");
        let r = refs(&face.args);
        let (bounds, surface) = (&r[..r.len() - 1], r[r.len() - 1]);
        assert_eq!(e[&surface].kind, "PLANE");
        let axis = refs(&e[&surface].args)[0];
        let a = refs(&e[&axis].args);
        let (origin, normal) = (triple(&e[&a[0]].args), triple(&e[&a[1]].args));
        let face_sense = flag(&face.args);
        for &b in bounds {
            assert!(e[&b].kind == "FACE_OUTER_BOUND" || e[&b].kind == "FACE_BOUND");
            let bound_sense = flag(&e[&b].args);
            let lp = refs(&e[&b].args)[0];
            assert_eq!(e[&lp].kind, "EDGE_LOOP");
            loops += 1;
            // The loop's vertices in the direction it runs with the face's outward side.
            let mut ring: Vec<usize> = Vec::new();
            let mut ends: Vec<(usize, usize)> = Vec::new();
            for oe in refs(&e[&lp].args) {
                assert_eq!(e[&oe].kind, "ORIENTED_EDGE");
                let edge = refs(&e[&oe].args)[0];
                assert_eq!(e[&edge].kind, "EDGE_CURVE");
                let er = refs(&e[&edge].args);
                let forward = flag(&e[&oe].args);
                let (s, t) = if forward {
                    (er[0], er[1])
                } else {
                    (er[1], er[0])
                };
                ends.push((s, t));
                uses.entry(edge)
                    .or_default()
                    .push(forward == (bound_sense == face_sense));
                vertices.insert(s, ());
            }
            for k in 0..ends.len() {
                assert_eq!(
                    ends[k].1,
                    ends[(k + 1) % ends.len()].0,
                    "loop #{lp} is open"
                );
            }
            ring.extend(ends.iter().map(|x| x.0));
            if bound_sense != face_sense {
                ring.reverse();
            }
            let pts: Vec<V3> = ring.iter().map(|&v| point(v)).collect();
            for p in &pts {
                let off = dot(sub(*p, origin), normal);
                assert!(
                    off.abs() < 1e-7,
                    "face #{f}: a vertex lies {off:e} mm off its plane"
                );
            }
            for k in 1..pts.len() - 1 {
                volume += dot(pts[0], cross(pts[k], pts[k + 1])) / 6.0;
            }
        }
    }
    for (edge, u) in &uses {
        assert_eq!(u.len(), 2, "edge #{edge} used by {} faces", u.len());
        assert_ne!(u[0], u[1], "edge #{edge} runs the same way in both faces");
    }
    let (v, ed, f) = (vertices.len() as i64, uses.len() as i64, faces.len() as i64);
    Solid {
        volume,
        // V − E + F − (L − F): each face with holes counts as a face with L − 1 ring handles.
        euler: v - ed + 2 * f - loops,
        faces: faces.len(),
    }
}

/// Volume and Euler characteristic of a binary STL (vertices merged by their f32 bits).
fn stl_figures(bytes: &[u8]) -> (f64, i64) {
    let count = u32::from_le_bytes(bytes[80..84].try_into().expect("count")) as usize;
    let mut ids: HashMap<[u32; 3], usize> = HashMap::new();
    let mut edges: HashMap<(usize, usize), ()> = HashMap::new();
    let mut volume = 0.0;
    for t in 0..count {
        let at = 84 + 50 * t + 12;
        let mut corner = [[0.0; 3]; 3];
        let mut id = [0; 3];
        for (k, c) in corner.iter_mut().enumerate() {
            let mut bits = [0u32; 3];
            for (a, b) in bits.iter_mut().enumerate() {
                let o = at + 12 * k + 4 * a;
                *b = u32::from_le_bytes(bytes[o..o + 4].try_into().expect("f32"));
                c[a] = f32::from_bits(*b) as f64;
            }
            let next = ids.len();
            id[k] = *ids.entry(bits).or_insert(next);
        }
        for k in 0..3 {
            let (a, b) = (id[k], id[(k + 1) % 3]);
            edges.insert((a.min(b), a.max(b)), ());
        }
        volume += dot(corner[0], cross(corner[1], corner[2])) / 6.0;
    }
    let euler = ids.len() as i64 - edges.len() as i64 + count as i64;
    (volume, euler)
}

/// Builds `spec` (a path) in `dir` and gives the STEP text and the STL bytes.
fn build(dir: &Path, spec: &Path, name: &str, formats: &str) -> (String, Vec<u8>) {
    let o = run_in(
        dir,
        &[
            "build",
            spec.to_str().expect("utf8"),
            "-o",
            ".",
            "--format",
            formats,
        ],
    );
    assert!(o.status.code().is_some_and(|c| c <= 1), "{}", stderr(&o));
    let step = std::fs::read_to_string(dir.join(name).join(format!("{name}.step"))).expect("step");
    let stl = std::fs::read(dir.join(name).join(format!("{name}.stl"))).unwrap_or_default();
    (step, stl)
}

fn check_config(spec: &Path, name: &str, euler: i64) {
    let tmp = tempfile::tempdir().expect("tmp");
    let (step, stl) = build(tmp.path(), spec, name, "stl,step");
    let solid = check_brep(&step);
    let (stl_volume, stl_euler) = stl_figures(&stl);
    assert!(stl_volume > 0.0);
    assert_near!(solid.volume, stl_volume, 1e-3 * stl_volume);
    assert_eq!(stl_euler, euler, "STL Euler characteristic");
    assert_eq!(solid.euler, euler, "STEP Euler characteristic");
    // Coplanar triangles were merged: fewer than half as many faces as triangles.
    let triangles = (stl.len() - 84) / 50;
    assert!(
        solid.faces * 2 < triangles,
        "{} faces, {triangles} triangles",
        solid.faces
    );
}

#[test]
fn step_of_a_part_with_set_screw_and_d_bore_is_a_closed_solid_with_the_stl_volume() {
    // Genus 2 (bore and set-screw hole): χ = −2.
    check_config(&root().join("configs/optimal-n90.yaml"), "optimal-n90", -2);
}

#[test]
fn step_of_a_plain_part_as_designed_is_a_closed_solid_with_the_stl_volume() {
    let tmp = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(root().join("configs/optimal-n90.yaml")).expect("config");
    let spec = tmp.path().join("plain.yaml");
    let plain = text.replace("name: optimal-n90", "name: plain")
        + "part:\n  bore: {diameter: 5, d_flat: null}\n  hub: {teeth: 20, width: 7, set_screw: null}\n  \
           print: {orientation: design, groove_flank_deg: 90}\n";
    std::fs::write(&spec, plain).expect("spec");
    // Genus 1 (the bore): χ = 0.
    check_config(&spec, "plain", 0);
}

#[test]
fn step_bytes_repeat_and_carry_the_fixed_time_stamp() {
    let spec = root().join("configs/optimal-n90.yaml");
    let (a, b) = (
        tempfile::tempdir().expect("tmp"),
        tempfile::tempdir().expect("tmp"),
    );
    let (first, _) = build(a.path(), &spec, "optimal-n90", "step");
    let (second, _) = build(b.path(), &spec, "optimal-n90", "step");
    assert_eq!(first, second);
    assert!(first.starts_with("ISO-10303-21;\n"));
    assert!(first.contains("FILE_NAME('optimal-n90.step','1970-01-01T00:00:00',"));
    assert!(first.contains("FILE_SCHEMA(('AUTOMOTIVE_DESIGN"));
    // --format step writes the STEP alone.
    let written = files_under(&a.path().join("optimal-n90"));
    let names: Vec<_> = written.iter().map(|p| p.display().to_string()).collect();
    assert_eq!(names, ["optimal-n90.step"]);
}
