//! The reader on the writer's own files: the paper part's and a pair part's solids, written by
//! `export::step::write` and read back, are their shells to the file's number format (points,
//! knots and radii with 9 decimals: within 5e-10 mm; directions with 12: within 5e-13); and
//! files broken in the ways a reader meets (truncated, a dangling reference, an unknown surface,
//! a parameter of the wrong type, no solid) fail with the record named.

use super::read::shell;
use crate::model::{Design, PartParams};
use crate::part::Part;
use crate::solid::brep::{Curve, Shell, ShellEdge, ShellFace, SplineRow, Surface};
use crate::solid::mesh::Point3;
use nalgebra::Vector3;
use std::collections::HashMap;

/// Half a unit in the 9th decimal, and the parse's own rounding.
const POINT_ROUNDING: f64 = 5e-10 + 1e-13;

/// Half a unit in the 12th decimal, and the parse's own rounding.
const DIRECTION_ROUNDING: f64 = 5e-13 + 1e-15;

/// `shell` renumbered as the writer meets it: face by face, each loop's edges (a vertex at
/// the first edge it bounds, an edge's row with it), then the face's surface rows.
struct FileOrder<'a> {
    from: &'a Shell,
    out: Shell,
    vertices: HashMap<u32, u32>,
    edges: HashMap<usize, usize>,
    rows: HashMap<usize, usize>,
}

impl FileOrder<'_> {
    fn of(from: &Shell) -> Shell {
        let mut o = FileOrder {
            from,
            out: Shell::default(),
            vertices: HashMap::new(),
            edges: HashMap::new(),
            rows: HashMap::new(),
        };
        for face in &from.faces {
            let loops = face
                .loops
                .iter()
                .map(|l| l.iter().map(|&(e, f)| (o.edge(e), f)).collect())
                .collect();
            let surface = match &face.surface {
                Surface::Ruled { rows } => Surface::Ruled {
                    rows: [o.row(rows[0]), o.row(rows[1])],
                },
                other => other.clone(),
            };
            o.out.faces.push(ShellFace {
                surface,
                sense: face.sense,
                loops,
            });
        }
        o.out
    }

    fn vertex(&mut self, v: u32) -> u32 {
        if let Some(&n) = self.vertices.get(&v) {
            return n;
        }
        let n = self.out.vertex(self.from.vertices[v as usize]);
        self.vertices.insert(v, n);
        n
    }

    fn row(&mut self, r: usize) -> usize {
        if let Some(&n) = self.rows.get(&r) {
            return n;
        }
        let n = self.out.row(self.from.rows[r].clone());
        self.rows.insert(r, n);
        n
    }

    fn edge(&mut self, e: usize) -> usize {
        if let Some(&n) = self.edges.get(&e) {
            return n;
        }
        let edge = &self.from.edges[e];
        let (start, end) = (self.vertex(edge.start), self.vertex(edge.end));
        let curve = match &edge.curve {
            Curve::Spline(r) => Curve::Spline(self.row(*r)),
            other => other.clone(),
        };
        self.out.edges.push(ShellEdge { start, end, curve });
        let n = self.out.edges.len() - 1;
        self.edges.insert(e, n);
        n
    }
}

/// The STEP text of `part`'s solid.
fn written(part: &Part) -> (Shell, String) {
    let brep = crate::solid::brep::build(part).expect("brep");
    let mut bytes = Vec::new();
    crate::export::step::write(&brep, "round trip", &mut bytes).expect("write");
    (brep.shell, String::from_utf8(bytes).expect("ascii"))
}

fn assert_point(a: Point3, b: Point3, what: &str) {
    let d = (a - b).abs().max();
    assert!(d <= POINT_ROUNDING, "{what}: {a} vs {b}, {d:e} apart");
}

fn assert_direction(a: Vector3<f64>, b: Vector3<f64>, what: &str) {
    let d = (a - b).abs().max();
    assert!(d <= DIRECTION_ROUNDING, "{what}: {a} vs {b}, {d:e} apart");
}

fn assert_length(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= POINT_ROUNDING, "{what}: {a} vs {b}");
}

fn assert_rows(a: &SplineRow, b: &SplineRow, what: &str) {
    assert_eq!(a.points.len(), b.points.len(), "{what}: points");
    assert_eq!(a.knots.len(), b.knots.len(), "{what}: knots");
    for (k, (x, y)) in a.knots.iter().zip(&b.knots).enumerate() {
        assert_eq!(x.1, y.1, "{what}: multiplicity {k}");
        assert_length(x.0, y.0, &format!("{what}: knot {k}"));
    }
    for (k, (p, q)) in a.points.iter().zip(&b.points).enumerate() {
        assert_point(*p, *q, &format!("{what}: control point {k}"));
    }
}

fn assert_curves(a: &Curve, b: &Curve, what: &str) {
    match (a, b) {
        (Curve::Line, Curve::Line) => {}
        (Curve::Spline(r), Curve::Spline(s)) => assert_eq!(r, s, "{what}: row"),
        (Curve::Polyline(p), Curve::Polyline(q)) => {
            assert_eq!(p.len(), q.len(), "{what}: polyline points");
            for (x, y) in p.iter().zip(q) {
                assert_point(*x, *y, what);
            }
        }
        (
            Curve::Circle {
                centre: c,
                axis: n,
                radius: r,
            },
            Curve::Circle {
                centre: d,
                axis: m,
                radius: s,
            },
        ) => {
            assert_point(*c, *d, what);
            assert_direction(*n, *m, what);
            assert_length(*r, *s, what);
        }
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

fn assert_surfaces(a: &Surface, b: &Surface, what: &str) {
    match (a, b) {
        (Surface::Ruled { rows: r }, Surface::Ruled { rows: s }) => assert_eq!(r, s, "{what}"),
        (
            Surface::Plane {
                origin: o,
                normal: n,
                reference: x,
            },
            Surface::Plane {
                origin: p,
                normal: m,
                reference: y,
            },
        ) => {
            assert_point(*o, *p, what);
            assert_direction(*n, *m, what);
            assert_direction(*x, *y, what);
        }
        (
            Surface::Cylinder {
                origin: o,
                axis: n,
                reference: x,
                radius: r,
            },
            Surface::Cylinder {
                origin: p,
                axis: m,
                reference: y,
                radius: s,
            },
        ) => {
            assert_point(*o, *p, what);
            assert_direction(*n, *m, what);
            assert_direction(*x, *y, what);
            assert_length(*r, *s, what);
        }
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

/// `read` is `original` in the writer's order, to the file's rounding.
fn assert_same_shell(original: &Shell, read: &Shell) {
    let expected = FileOrder::of(original);
    assert_eq!(read.vertices.len(), original.vertices.len(), "vertices");
    assert_eq!(read.edges.len(), original.edges.len(), "edges");
    assert_eq!(read.faces.len(), original.faces.len(), "faces");
    assert_eq!(read.rows.len(), original.rows.len(), "rows");
    for (k, (p, q)) in expected.vertices.iter().zip(&read.vertices).enumerate() {
        assert_point(*p, *q, &format!("vertex {k}"));
    }
    for (k, (a, b)) in expected.rows.iter().zip(&read.rows).enumerate() {
        assert_rows(a, b, &format!("row {k}"));
    }
    for (k, (a, b)) in expected.edges.iter().zip(&read.edges).enumerate() {
        assert_eq!((a.start, a.end), (b.start, b.end), "edge {k}: vertices");
        assert_curves(&a.curve, &b.curve, &format!("edge {k}"));
    }
    for (k, (a, b)) in expected.faces.iter().zip(&read.faces).enumerate() {
        assert_eq!(a.sense, b.sense, "face {k}: sense");
        assert_eq!(a.loops, b.loops, "face {k}: loops");
        assert_surfaces(&a.surface, &b.surface, &format!("face {k}"));
    }
}

fn paper() -> Part {
    crate::part::tests::paper_part(450, &PartParams::default())
}

#[test]
fn the_paper_part_reads_back_as_written() {
    let (original, text) = written(&paper());
    let read = shell(&text).expect("read");
    assert_same_shell(&original, &read);
    let kinds = |s: &Shell| -> Vec<&'static str> {
        s.faces
            .iter()
            .map(|f| match f.surface {
                Surface::Plane { .. } => "plane",
                Surface::Cylinder { .. } => "cylinder",
                Surface::Ruled { .. } => "ruled",
            })
            .collect()
    };
    assert_eq!(kinds(&read), kinds(&original));
    assert!(kinds(&read).contains(&"ruled") && kinds(&read).contains(&"cylinder"));
}

/// The paper part with its own groove, mirrored into the partner's frame, as a pair's second
/// groove: more layers (separator, partner groove bottom and flange), flanks on both sides.
#[test]
fn a_pair_part_reads_back_as_written() {
    use crate::analysis::pair_transform::contour_to_partner;
    let one = paper();
    let turn = Design::paper_optimum().turn();
    let to = |c| contour_to_partner(c, turn);
    let pair = crate::part::pair::with_partner(
        one.clone(),
        to(&one.pitch),
        to(&one.core),
        to(&one.flange),
    )
    .expect("pair");
    let (original, text) = written(&pair);
    let (single, _) = written(&one);
    assert!(
        original.faces.len() > single.faces.len(),
        "the partner's faces"
    );
    assert_same_shell(&original, &shell(&text).expect("read"));
}

/// The number (`#n`) of the first `NAME(` record in `text`.
fn first(text: &str, name: &str) -> String {
    let at = text.find(&format!("={name}(")).expect(name);
    text[..at].rsplit('\n').next().expect("line").to_string()
}

#[test]
fn broken_files_name_the_record() {
    let (_, text) = written(&paper());
    let (vertex, plane, circle) = (
        first(&text, "VERTEX_POINT"),
        first(&text, "PLANE"),
        first(&text, "CIRCLE"),
    );
    let without_vertex: String = text
        .lines()
        .filter(|l| !l.starts_with(&format!("{vertex}=")))
        .map(|l| format!("{l}\n"))
        .collect();
    let cases = [
        (
            text[..text.len() / 2].to_string(),
            vec!["(truncated?)".to_string()],
        ),
        (
            without_vertex,
            vec![
                format!("{vertex} (referred to by #"),
                "EDGE_CURVE) is not in the DATA section".to_string(),
            ],
        ),
        (
            text.replacen("=PLANE(", "=TOROIDAL_SURFACE(", 1),
            vec![
                format!("{plane} (referred to by #"),
                "ADVANCED_FACE): expected PLANE or CYLINDRICAL_SURFACE or \
             B_SPLINE_SURFACE_WITH_KNOTS, found TOROIDAL_SURFACE"
                    .to_string(),
            ],
        ),
        (
            text.replacen("=CIRCLE('',#", "=CIRCLE('','r',#", 1),
            vec![format!(
                "{circle} CIRCLE: parameter 2 (the position): expected a reference #n, found 'r'"
            )],
        ),
        (
            text.replace("MANIFOLD_SOLID_BREP(", "BREP_WITH_VOIDS("),
            vec!["expected one MANIFOLD_SOLID_BREP, found 0".to_string()],
        ),
    ];
    // Cut anywhere, the file says it may be truncated.
    for k in 1..40 {
        let e = shell(&text[..text.len() * k / 40]).expect_err("truncated");
        assert!(e.ends_with("(truncated?)"), "cut at {k}/40: {e}");
    }
    for (broken, needles) in cases {
        let e = shell(&broken).expect_err(&needles[0]);
        for needle in needles {
            assert!(e.contains(&needle), "{needle:?} not in {e:?}");
        }
    }
}
