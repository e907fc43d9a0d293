//! The STEP file `build` writes, read back by a small Part 21 reader written here: every
//! reference resolves, the product and solid structure is there, every face loop is closed,
//! every edge lies on the surfaces of its faces (on a plane or a cylinder its points within 1e-7
//! mm, a line's or a polyline's chords within the 0.005 mm chord tolerance; on a ruled B-spline
//! face it is one of the face's two rows or its rulings), every edge is used by exactly two
//! faces in opposite directions, the Euler characteristic is the STL's, the bore, the hub's arcs
//! and the set-screw hole are cylinders of the spec's radii, and the volume from the faces
//! (planes, cylinders and ruled B-splines, by the divergence theorem; tests/it/step_bspline.rs
//! integrates the B-splines) equals the STL mesh's (read from the STL written beside it) to
//! 0.01 %. The bytes are the same on a second build,
//! with the fixed time stamp. OpenCascade reads the same files in scripts/check_step.py.

use crate::common::*;
use crate::step_bspline::{Spline, V3, cross, dot, knot_vector, lists, ruled_volume};
use std::collections::HashMap;
use std::path::Path;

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

fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

fn scale(a: V3, k: f64) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// The reals of `s` after its last `#n` reference (a radius, a length).
fn last_real(s: &str) -> f64 {
    let tail = &s[s.rfind(',').expect(",") + 1..];
    tail.trim_end_matches(')').trim().parse().expect("real")
}

/// A face's surface as the file states it.
enum Surf {
    Plane {
        origin: V3,
        normal: V3,
    },
    Cylinder {
        origin: V3,
        axis: V3,
        x: V3,
        radius: f64,
    },
    /// A B-spline surface of degree 3 × 1 between two rows.
    Ruled {
        a: Spline,
        b: Spline,
    },
}

impl Surf {
    /// Distance of `p` from the surface (mm).
    fn off(&self, p: V3) -> f64 {
        match *self {
            Surf::Plane { origin, normal } => dot(sub(p, origin), normal).abs(),
            Surf::Cylinder {
                origin,
                axis,
                radius,
                ..
            } => {
                let v = sub(p, origin);
                (norm(sub(v, scale(axis, dot(v, axis)))) - radius).abs()
            }
            Surf::Ruled { .. } => unreachable!("a ruled face's edges are checked by `on_ruled`"),
        }
    }
}

/// The curve of a B_SPLINE_CURVE_WITH_KNOTS or its rows' of a B_SPLINE_SURFACE_WITH_KNOTS.
fn spline_of(e: &HashMap<usize, Entity>, id: usize) -> Spline {
    let args = &e[&id].args;
    let degree: usize = args
        .split(',')
        .nth(1)
        .expect("degree")
        .trim()
        .parse()
        .expect("degree");
    let l = lists(args);
    let points = refs(&l[0]).iter().map(|&q| triple(&e[&q].args)).collect();
    Spline {
        degree,
        knots: knot_vector(&l[1], &l[2]),
        points,
    }
}

/// The two rows of a B_SPLINE_SURFACE_WITH_KNOTS of degree 3 × 1.
fn ruled_of(e: &HashMap<usize, Entity>, id: usize) -> Surf {
    let args = &e[&id].args;
    assert!(args.starts_with("('',3,1,"), "#{id}: degree 3 × 1 expected");
    let l = lists(args);
    let ids = refs(&l[0]);
    let knots = knot_vector(&l[1], &l[3]);
    let row = |k: usize| Spline {
        degree: 3,
        knots: knots.clone(),
        points: ids
            .iter()
            .skip(k)
            .step_by(2)
            .map(|&q| triple(&e[&q].args))
            .collect(),
    };
    assert_eq!(
        knot_vector(&l[2], &l[4]),
        [0.0, 0.0, 1.0, 1.0],
        "#{id}: v knots"
    );
    Surf::Ruled {
        a: row(0),
        b: row(1),
    }
}

/// Whether `edge` bounds the ruled surface: a B-spline edge is one of its rows (the same
/// control points, within 1e-9 mm), a line one of its rulings at u's ends.
fn on_ruled(e: &HashMap<usize, Entity>, edge: usize, (a, b): (&Spline, &Spline)) -> bool {
    let r = refs(&e[&edge].args);
    let near = |p: V3, q: V3| norm(sub(p, q)) < 1e-9;
    let c = &e[&r[2]];
    match c.kind.as_str() {
        "B_SPLINE_CURVE_WITH_KNOTS" => {
            let s = spline_of(e, r[2]);
            [a, b].iter().any(|row| {
                row.points.len() == s.points.len()
                    && row.points.iter().zip(&s.points).all(|(p, q)| near(*p, *q))
            })
        }
        "LINE" => {
            let vertex = |v: usize| triple(&e[&refs(&e[&v].args)[0]].args);
            let ends = [vertex(r[0]), vertex(r[1])];
            let (n, m) = (a.points.len() - 1, b.points.len() - 1);
            [(a.points[0], b.points[0]), (a.points[n], b.points[m])]
                .iter()
                .any(|&(p, q)| {
                    (near(ends[0], p) && near(ends[1], q)) || (near(ends[0], q) && near(ends[1], p))
                })
        }
        _ => false,
    }
}

/// What the topology and geometry checks found.
struct Solid {
    volume: f64,
    euler: i64,
    faces: usize,
    /// Radius and axis of every cylindrical face.
    cylinders: Vec<(f64, V3)>,
    /// B-spline faces.
    splines: usize,
}

/// Points along an edge's curve from its start to its end, and whether its chords are the curve
/// (a line or a polyline) rather than an inscribed approximation (a circle).
fn edge_points(
    e: &HashMap<usize, Entity>,
    edge: usize,
    point: &dyn Fn(usize) -> V3,
) -> (Vec<V3>, bool) {
    let r = refs(&e[&edge].args);
    let (a, b, curve) = (point(r[0]), point(r[1]), r[2]);
    let c = &e[&curve];
    match c.kind.as_str() {
        "LINE" => (vec![a, b], true),
        "CIRCLE" => {
            let at = refs(&e[&refs(&c.args)[0]].args);
            let (centre, n) = (triple(&e[&at[0]].args), triple(&e[&at[1]].args));
            let radius = last_real(&c.args);
            for p in [a, b] {
                let v = sub(p, centre);
                assert!(
                    (norm(v) - radius).abs() < 1e-6,
                    "circle #{curve}: an end is off it"
                );
                assert!(
                    dot(v, n).abs() < 1e-6,
                    "circle #{curve}: an end is off its plane"
                );
            }
            let x = scale(sub(a, centre), 1.0 / radius);
            let y = cross(n, x);
            let v = sub(b, centre);
            let mut sweep = dot(v, y).atan2(dot(v, x));
            if sweep <= 1e-12 {
                sweep += std::f64::consts::TAU;
            }
            let k = (sweep / std::f64::consts::TAU * 256.0).ceil().max(2.0) as usize;
            let pts = (0..=k)
                .map(|i| {
                    let t = sweep * i as f64 / k as f64;
                    add(
                        centre,
                        scale(add(scale(x, t.cos()), scale(y, t.sin())), radius),
                    )
                })
                .collect();
            (pts, false)
        }
        "B_SPLINE_CURVE_WITH_KNOTS" => {
            let s = spline_of(e, curve);
            let ends = [s.points[0], s.points[s.points.len() - 1]];
            assert!(
                norm(sub(ends[0], a)) < 1e-9 && norm(sub(ends[1], b)) < 1e-9,
                "#{curve}: ends"
            );
            match s.degree {
                1 => (s.points, true),
                3 => (s.samples(64), false),
                d => panic!("#{curve}: degree {d}"),
            }
        }
        other => panic!("edge #{edge}: unexpected curve {other}"),
    }
}

/// One face's share of the volume, (1/3)∫ p·n dA, from its loops (closed polylines run
/// counter-clockwise about the outward normal, holes clockwise). On a plane p·n is constant; on
/// a cylinder (r, axis A, x X, y Y = A × X, o·X = a, o·Y = b) p·n_r = r + a cos θ + b sin θ over
/// dA = r dθ dh, which Green's theorem turns into (r/3)∮ (rθ + a sin θ − b cos θ) dh, whatever
/// way the face's normal points.
fn volume_share(surface: &Surf, sense: bool, loops: &[Vec<V3>]) -> f64 {
    match *surface {
        Surf::Plane { origin, normal } => {
            let n = if sense { normal } else { scale(normal, -1.0) };
            let areas: Vec<f64> = loops
                .iter()
                .map(|pts| {
                    let mut a = [0.0; 3];
                    for k in 1..pts.len() - 1 {
                        a = add(a, cross(sub(pts[k], pts[0]), sub(pts[k + 1], pts[0])));
                    }
                    0.5 * dot(a, n)
                })
                .collect();
            // The outer loop runs counter-clockwise about the outward normal.
            assert!(
                areas[0] > 0.0,
                "a plane's outer loop runs against its normal"
            );
            let area: f64 = areas.iter().sum();
            dot(origin, n) * area / 3.0
        }
        Surf::Cylinder {
            origin,
            axis,
            x,
            radius,
        } => {
            let y = cross(axis, x);
            let (a, b) = (dot(origin, x), dot(origin, y));
            let f = |t: f64| radius * t + a * t.sin() - b * t.cos();
            let mut sum = 0.0;
            for (k, pts) in loops.iter().enumerate() {
                let mut chart_area = 0.0;
                let chart: Vec<(f64, f64)> = pts
                    .iter()
                    .map(|&p| {
                        let v = sub(p, origin);
                        (dot(v, y).atan2(dot(v, x)), dot(v, axis))
                    })
                    .collect();
                let mut theta = chart[0].0;
                let mut prev = chart[0];
                for k in 1..=chart.len() {
                    let next = chart[k % chart.len()];
                    let step = (next.0 - prev.0 + std::f64::consts::PI)
                        .rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                    sum += 0.5 * (f(theta) + f(theta + step)) * (next.1 - prev.1);
                    chart_area += (theta + 0.5 * step) * (next.1 - prev.1);
                    theta += step;
                    prev = next;
                }
                // In the (θ, h) chart, whose normal points away from the axis, the outer loop
                // runs counter-clockwise when the face's outward side is that normal's.
                if k == 0 {
                    assert_eq!(
                        chart_area > 0.0,
                        sense,
                        "a cylinder's loop and sense disagree"
                    );
                }
            }
            radius * sum / 3.0
        }
        Surf::Ruled { ref a, ref b } => {
            let v = ruled_volume(a, b);
            if sense { v } else { -v }
        }
    }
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
    // Directed uses of each edge (edge, forward with the face's outward side) and its faces.
    let mut uses: HashMap<usize, Vec<bool>> = HashMap::new();
    let mut vertices: HashMap<usize, ()> = HashMap::new();
    let (mut volume, mut loops) = (0.0, 0i64);
    let mut cylinders = Vec::new();
    let mut splines = 0;
    for &f in &faces {
        let face = &e[&f];
        assert_eq!(face.kind, "ADVANCED_FACE");
        let r = refs(&face.args);
        let (bounds, surface) = (&r[..r.len() - 1], r[r.len() - 1]);
        let axes = || {
            let at = refs(&e[&refs(&e[&surface].args)[0]].args);
            (triple(&e[&at[0]].args), triple(&e[&at[1]].args), at)
        };
        let surf = match e[&surface].kind.as_str() {
            "PLANE" => {
                let (origin, normal, _) = axes();
                Surf::Plane { origin, normal }
            }
            "B_SPLINE_SURFACE_WITH_KNOTS" => {
                splines += 1;
                ruled_of(&e, surface)
            }
            "CYLINDRICAL_SURFACE" => {
                let (origin, normal, at) = axes();
                let radius = last_real(&e[&surface].args);
                cylinders.push((radius, normal));
                Surf::Cylinder {
                    origin,
                    axis: normal,
                    x: triple(&e[&at[2]].args),
                    radius,
                }
            }
            other => panic!("face #{f}: unexpected surface {other}"),
        };
        let mut rings: Vec<Vec<V3>> = Vec::new();
        for &b in bounds {
            assert!(e[&b].kind == "FACE_OUTER_BOUND" || e[&b].kind == "FACE_BOUND");
            let bound_sense = flag(&e[&b].args);
            let lp = refs(&e[&b].args)[0];
            assert_eq!(e[&lp].kind, "EDGE_LOOP");
            loops += 1;
            let mut ends: Vec<(usize, usize)> = Vec::new();
            let mut ring: Vec<V3> = Vec::new();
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
                uses.entry(edge).or_default().push(forward == bound_sense);
                vertices.insert(s, ());
                let (mut pts, chords) = edge_points(&e, edge, &point);
                if let Surf::Ruled { a, b } = &surf {
                    assert!(
                        on_ruled(&e, edge, (a, b)),
                        "face #{f}: edge #{edge} is not its row or ruling"
                    );
                } else {
                    for p in &pts {
                        let off = surf.off(*p);
                        assert!(off < 1e-7, "face #{f}: edge #{edge} lies {off:e} mm off it");
                    }
                }
                if chords && !matches!(surf, Surf::Ruled { .. }) {
                    // Between its points a straight chord stays within the chord tolerance.
                    for w in pts.windows(2) {
                        let off = surf.off(scale(add(w[0], w[1]), 0.5));
                        assert!(off < 5e-3, "face #{f}: edge #{edge} strays {off:e} mm");
                    }
                }
                if !forward {
                    pts.reverse();
                }
                ring.extend_from_slice(&pts[..pts.len() - 1]);
            }
            for k in 0..ends.len() {
                assert_eq!(
                    ends[k].1,
                    ends[(k + 1) % ends.len()].0,
                    "loop #{lp} is open"
                );
            }
            if !bound_sense {
                ring.reverse();
            }
            rings.push(ring);
        }
        volume += volume_share(&surf, flag(&face.args), &rings);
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
        cylinders,
        splines,
    }
}

/// The volume of the solid in a STEP text, from its faces (`check_brep`, every check made).
pub fn check_brep_volume(text: &str) -> f64 {
    check_brep(text).volume
}

/// The CARTESIAN_POINTs a reference list `(#a,#b,…)` names in a STEP text.
pub fn points_of(text: &str, list: &str) -> Vec<V3> {
    let e = parse(text);
    refs(list).iter().map(|&q| triple(&e[&q].args)).collect()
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

/// What a config's part is made of, from its spec: the bore radius ((diameter + fit
/// clearance) / 2), the set-screw hole's radius, the GT2 hub's teeth.
struct Exact {
    bore: f64,
    screw: Option<f64>,
    teeth: usize,
}

fn check_config(spec: &Path, name: &str, euler: i64, exact: Exact) {
    let tmp = tempfile::tempdir().expect("tmp");
    let (step, stl) = build(tmp.path(), spec, name, "stl,step");
    let solid = check_brep(&step);
    let (stl_volume, stl_euler) = stl_figures(&stl);
    assert!(stl_volume > 0.0);
    assert_near!(solid.volume, stl_volume, 1e-4 * stl_volume);
    assert!(solid.splines > 0, "the profile walls are B-spline faces");
    assert_eq!(stl_euler, euler, "STL Euler characteristic");
    assert_eq!(solid.euler, euler, "STEP Euler characteristic");
    // Coplanar triangles were merged: fewer than half as many faces as triangles.
    let triangles = (stl.len() - 84) / 50;
    assert!(
        solid.faces * 2 < triangles,
        "{} faces, {triangles} triangles",
        solid.faces
    );
    // The bore is a cylinder about the vertical axis; the hub, whose GT2 contour is arcs only
    // (six per tooth: two fillets, two flanks, the bottom, the land), one cylinder per arc at
    // least; the set-screw hole a cylinder about a horizontal axis.
    let vertical = |a: V3| (a[2].abs() - 1.0).abs() < 1e-12;
    let of = |r: f64, up: bool| {
        solid
            .cylinders
            .iter()
            .filter(|(radius, axis)| (radius - r).abs() < 1e-9 && vertical(*axis) == up)
            .count()
    };
    assert!(
        of(exact.bore, true) >= 1,
        "no bore cylinder of radius {}",
        exact.bore
    );
    let hub = solid.cylinders.iter().filter(|c| vertical(c.1)).count();
    assert!(hub >= 6 * exact.teeth, "{hub} vertical cylinders");
    match exact.screw {
        Some(r) => assert_eq!(of(r, false), 2, "the set-screw hole: two half cylinders"),
        None => assert!(solid.cylinders.iter().all(|c| vertical(c.1))),
    }
}

#[test]
fn step_of_a_part_with_set_screw_and_d_bore_is_a_closed_solid_with_the_stl_volume() {
    // Genus 2 (bore and set-screw hole): χ = −2. The defaults: a 5 mm shaft with 0.1 mm fit
    // clearance, an M3 set screw (3 mm hole), 20 teeth.
    let exact = Exact {
        bore: 2.55,
        screw: Some(1.5),
        teeth: 20,
    };
    check_config(
        &root().join("configs/optimal-n90.yaml"),
        "optimal-n90",
        -2,
        exact,
    );
}

#[test]
fn step_of_a_plain_part_as_designed_is_a_closed_solid_with_the_stl_volume() {
    let tmp = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(root().join("configs/optimal-n90.yaml")).expect("config");
    let spec = tmp.path().join("plain.yaml");
    let plain = text.replace("name: optimal-n90", "name: plain")
        + "part:\n  bore: {diameter: 5, fit_clearance: 0, d_flat: null}\n  hub: {teeth: 20, width: 7, set_screw: null}\n  \
           print: {orientation: design, groove_flank_deg: 90}\n";
    std::fs::write(&spec, plain).expect("spec");
    // Genus 1 (the bore): χ = 0.
    let exact = Exact {
        bore: 2.5,
        screw: None,
        teeth: 20,
    };
    check_config(&spec, "plain", 0, exact);
}

#[test]
fn step_of_a_round_bore_with_set_screw_on_a_30_tooth_hub_is_a_closed_solid() {
    // The hole meets the round bore along a curve (a B-spline, not the D-flat's circle).
    let tmp = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(root().join("configs/optimal-n90.yaml")).expect("config");
    let spec = tmp.path().join("round.yaml");
    let round = text.replace("name: optimal-n90", "name: round")
        + "part:\n  bore: {diameter: 6, fit_clearance: 0.1, d_flat: null}\n  hub: {teeth: 30, width: 8, set_screw: 4}\n";
    std::fs::write(&spec, round).expect("spec");
    let exact = Exact {
        bore: 3.05,
        screw: Some(2.0),
        teeth: 30,
    };
    check_config(&spec, "round", -2, exact);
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
