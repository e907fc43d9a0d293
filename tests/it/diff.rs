//! The comparers of `pulleygen::diff`, each on small fixtures whose differences are known by
//! construction (a vertex moved by a given distance, a triangle or contour dropped, a layer, a
//! shape or a number changed) and on the golden files: equal inputs pass, a perturbation within
//! the tolerance passes, one beyond it fails and is named. A comparer that always said "same"
//! fails every `differs_*` test here.

use crate::common::*;
use pulleygen::diff::{self, Diff};
use std::path::{Path, PathBuf};

/// Writes `bytes` as `name` in `dir`.
fn put(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).expect("write fixture");
    path
}

fn compare(a: &Path, b: &Path, tol: f64) -> Diff {
    diff::compare(a, b, tol).unwrap_or_else(|e| panic!("compare: {e}"))
}

/// Asserts that `d` fails and that one of its differences contains `needle`.
fn assert_names(d: &Diff, needle: &str) {
    assert!(!d.within_tolerance(), "expected a difference, got {d:?}");
    assert!(
        d.differences.iter().any(|m| m.contains(needle)),
        "no difference mentions {needle:?}: {:#?}",
        d.differences
    );
}

// --- STL -------------------------------------------------------------------------------------

/// The 12 triangles of the cube [0, 10]³, outward normals, with `corner` (10, 10, 10) replaced.
fn cube_triangles(corner: [f32; 3]) -> Vec<[[f32; 3]; 3]> {
    let v = |i: usize| -> [f32; 3] {
        if i == 7 {
            corner
        } else {
            [
                10.0 * (i & 1) as f32,
                10.0 * ((i >> 1) & 1) as f32,
                10.0 * ((i >> 2) & 1) as f32,
            ]
        }
    };
    // Faces as counter-clockwise quads seen from outside (vertex i has x = bit 0, y = bit 1,
    // z = bit 2).
    let quads = [
        [0, 2, 3, 1], // z = 0
        [4, 5, 7, 6], // z = 10
        [0, 1, 5, 4], // y = 0
        [2, 6, 7, 3], // y = 10
        [0, 4, 6, 2], // x = 0
        [1, 3, 7, 5], // x = 10
    ];
    quads
        .iter()
        .flat_map(|q| [[v(q[0]), v(q[1]), v(q[2])], [v(q[0]), v(q[2]), v(q[3])]])
        .collect()
}

fn ascii_stl(triangles: &[[[f32; 3]; 3]]) -> String {
    let mut s = String::from("solid cube\n");
    for t in triangles {
        s += "facet normal 0 0 0\nouter loop\n";
        for p in t {
            s += &format!("vertex {} {} {}\n", p[0], p[1], p[2]);
        }
        s += "endloop\nendfacet\n";
    }
    s + "endsolid cube\n"
}

const CORNER: [f32; 3] = [10.0, 10.0, 10.0];

#[test]
fn stl_equal_meshes_pass() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = put(dir.path(), "a.stl", ascii_stl(&cube_triangles(CORNER)));
    let b = put(dir.path(), "b.stl", ascii_stl(&cube_triangles(CORNER)));
    let d = compare(&a, &b, 1e-6);
    assert!(d.within_tolerance(), "{d:?}");
    assert_eq!(d.largest, 0.0);
}

/// Corner (10, 10, 10) moved out along z by h: it lies h from the original cube, and every
/// original vertex is still a vertex of the moved mesh, so the largest distance is h.
#[test]
fn stl_differs_when_a_vertex_moves_beyond_the_tolerance() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = put(dir.path(), "a.stl", ascii_stl(&cube_triangles(CORNER)));
    let b = put(
        dir.path(),
        "b.stl",
        ascii_stl(&cube_triangles([10.0, 10.0, 10.1])),
    );
    let d = compare(&a, &b, 1e-3);
    assert_names(&d, "largest vertex distance 0.1");
    assert_near!(d.largest, 0.1, 1e-5);
    // The same move within a larger tolerance is accepted.
    let d = compare(&a, &b, 0.2);
    assert!(d.within_tolerance(), "{d:?}");
}

#[test]
fn stl_passes_a_move_within_the_tolerance() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = put(dir.path(), "a.stl", ascii_stl(&cube_triangles(CORNER)));
    let b = put(
        dir.path(),
        "b.stl",
        ascii_stl(&cube_triangles([10.0, 10.0, 10.0005])),
    );
    let d = compare(&a, &b, 1e-3);
    assert!(d.within_tolerance(), "{d:?}");
    assert_near!(d.largest, 5e-4, 1e-6);
}

#[test]
fn stl_differs_when_a_triangle_is_dropped() {
    let dir = tempfile::tempdir().expect("tmp");
    let full = cube_triangles(CORNER);
    let a = put(dir.path(), "a.stl", ascii_stl(&full));
    let b = put(dir.path(), "b.stl", ascii_stl(&full[..11]));
    assert_names(&compare(&a, &b, 1e-3), "12 vs 11 triangles");
}

/// The golden part against itself, and against a copy with one vertex moved 0.05 mm in z.
#[test]
fn stl_golden_part_equal_and_perturbed() {
    let golden = root().join("tests/golden/optimal/optimal.stl");
    let d = compare(&golden, &golden, 1e-9);
    assert!(d.within_tolerance(), "{d:?}");
    let mut mesh =
        stl_io::read_stl(&mut std::fs::File::open(&golden).expect("golden")).expect("stl");
    let top = (0..mesh.vertices.len())
        .max_by(|&i, &j| mesh.vertices[i][2].total_cmp(&mesh.vertices[j][2]))
        .expect("vertices");
    mesh.vertices[top].0[2] += 0.05;
    let triangles: Vec<stl_io::Triangle> = mesh
        .faces
        .iter()
        .map(|f| stl_io::Triangle {
            normal: f.normal,
            vertices: f.vertices.map(|i| mesh.vertices[i]),
        })
        .collect();
    let dir = tempfile::tempdir().expect("tmp");
    let moved = dir.path().join("moved.stl");
    let mut file = std::fs::File::create(&moved).expect("create");
    stl_io::write_stl(&mut file, triangles.iter()).expect("write");
    drop(file);
    let d = compare(&golden, &moved, 1e-3);
    assert_names(&d, "largest vertex distance");
    assert!(d.largest > 0.04 && d.largest <= 0.05 + 1e-5, "{d:?}");
    assert!(compare(&golden, &moved, 0.1).within_tolerance());
}

// --- DXF -------------------------------------------------------------------------------------

/// A closed polyline of `points` (with per-vertex bulges) on `layer`.
fn lwpolyline(layer: &str, points: &[[f64; 3]]) -> dxf::entities::Entity {
    let mut poly = dxf::entities::LwPolyline {
        vertices: points
            .iter()
            .map(|p| dxf::LwPolylineVertex {
                x: p[0],
                y: p[1],
                bulge: p[2],
                ..Default::default()
            })
            .collect(),
        ..Default::default()
    };
    poly.set_is_closed(true);
    let mut e = dxf::entities::Entity::new(dxf::entities::EntityType::LwPolyline(poly));
    e.common.layer = layer.to_string();
    e
}

/// The fixture drawing: a 10 mm square on CUT (corner (10, 10) at `corner`, bulges `bulge`),
/// a circle of radius 3 about (20, 0) on CUT, and a text on ENGRAVE.
struct Sheet {
    corner: [f64; 2],
    bulge: f64,
    square_layer: &'static str,
    circle: bool,
    text: &'static str,
}

const SHEET: Sheet = Sheet {
    corner: [10.0, 10.0],
    bulge: 0.0,
    square_layer: "CUT",
    circle: true,
    text: "R1",
};

fn dxf_file(dir: &Path, name: &str, s: &Sheet) -> PathBuf {
    use dxf::entities::{Circle, Entity, EntityType, Text};
    let mut drawing = dxf::Drawing::new();
    drawing.header.version = dxf::enums::AcadVersion::R2000;
    drawing.header.default_drawing_units = dxf::enums::Units::Millimeters;
    let [x, y] = s.corner;
    let b = s.bulge;
    drawing.add_entity(lwpolyline(
        s.square_layer,
        &[[0.0, 0.0, b], [10.0, 0.0, b], [x, y, b], [0.0, 10.0, b]],
    ));
    if s.circle {
        let mut c = Entity::new(EntityType::Circle(Circle::new(
            dxf::Point::new(20.0, 0.0, 0.0),
            3.0,
        )));
        c.common.layer = "CUT".into();
        drawing.add_entity(c);
    }
    let mut t = Entity::new(EntityType::Text(Text {
        value: s.text.into(),
        ..Default::default()
    }));
    t.common.layer = "ENGRAVE".into();
    drawing.add_entity(t);
    let path = dir.join(name);
    drawing.save_file(&path).expect("save dxf");
    path
}

#[test]
fn dxf_equal_drawings_pass() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let b = dxf_file(dir.path(), "b.dxf", &SHEET);
    let d = compare(&a, &b, 1e-9);
    assert!(d.within_tolerance(), "{d:?}");
    assert_eq!(d.largest, 0.0);
}

/// Corner (10, 10) moved to (10, 10.2): the moved vertex is 0.2 from the original square and
/// the original corner lies on the moved edge, so the contours differ by 0.2.
#[test]
fn dxf_differs_when_a_vertex_moves_beyond_the_tolerance() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let moved = Sheet {
        corner: [10.0, 10.2],
        ..SHEET
    };
    let b = dxf_file(dir.path(), "b.dxf", &moved);
    let d = compare(&a, &b, 1e-3);
    assert_names(
        &d,
        "CUT closed lwpolyline near (5.000, 5.000): contours differ by 0.2000",
    );
    assert_near!(d.largest, 0.2, 1e-9);
    assert!(compare(&a, &b, 0.25).within_tolerance());
}

#[test]
fn dxf_passes_a_move_within_the_tolerance() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let moved = Sheet {
        corner: [10.0, 10.0004],
        ..SHEET
    };
    let d = compare(&a, &dxf_file(dir.path(), "b.dxf", &moved), 1e-3);
    assert!(d.within_tolerance(), "{d:?}");
    assert_near!(d.largest, 4e-4, 1e-9);
}

/// Bulges make the edges arcs: the square with bulge 0.1 on every edge bows out by
/// (chord/2)·bulge = 0.5 mm at each edge's middle (sagitta = chord/2 · tan(sweep/4)).
#[test]
fn dxf_differs_when_edges_become_arcs() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let bowed = Sheet {
        bulge: -0.1,
        ..SHEET
    };
    let d = compare(&a, &dxf_file(dir.path(), "b.dxf", &bowed), 1e-3);
    assert_names(&d, "contours differ");
    // The sampled arc has a vertex within 1° of the middle: its distance is the sagitta less
    // at most r·(1 − cos 1°) ≈ 1e-3 mm.
    assert_near!(d.largest, 0.5, 2e-3);
}

#[test]
fn dxf_differs_when_a_contour_is_dropped() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let without = Sheet {
        circle: false,
        ..SHEET
    };
    let d = compare(&a, &dxf_file(dir.path(), "b.dxf", &without), 1e-3);
    assert_names(&d, "2 vs 1 contours");
    assert_names(
        &d,
        "CUT circle near (20.000, 0.000): only in the first file",
    );
}

#[test]
fn dxf_differs_when_a_contour_changes_layer() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let engraved = Sheet {
        square_layer: "ENGRAVE",
        ..SHEET
    };
    let d = compare(&a, &dxf_file(dir.path(), "b.dxf", &engraved), 1e-3);
    assert_names(
        &d,
        "CUT closed lwpolyline near (5.000, 5.000): only in the first file",
    );
    assert_names(
        &d,
        "ENGRAVE closed lwpolyline near (5.000, 5.000): only in the second",
    );
}

#[test]
fn dxf_differs_when_a_text_changes() {
    let dir = tempfile::tempdir().expect("tmp");
    let a = dxf_file(dir.path(), "a.dxf", &SHEET);
    let renamed = Sheet {
        text: "R2",
        ..SHEET
    };
    let d = compare(&a, &dxf_file(dir.path(), "b.dxf", &renamed), 1e-3);
    assert_names(&d, "texts differ");
    assert_eq!(d.largest, 0.0, "the geometry is the same");
}

/// The golden plates against themselves, and against a copy (re-saved by the dxf crate) with
/// one vertex of the first CUT polyline moved 0.01 mm.
#[test]
fn dxf_golden_plates_equal_and_perturbed() {
    use dxf::entities::EntityType;
    let golden = root().join("tests/golden/optimal/optimal.dxf");
    let d = compare(&golden, &golden, 1e-12);
    assert!(d.within_tolerance(), "{d:?}");
    let mut drawing = dxf::Drawing::load_file(&golden).expect("golden dxf");
    let dir = tempfile::tempdir().expect("tmp");
    let resaved = dir.path().join("resaved.dxf");
    drawing.save_file(&resaved).expect("save");
    assert!(compare(&golden, &resaved, 1e-9).within_tolerance());
    let poly = drawing
        .entities_mut()
        .find_map(|e| match &mut e.specific {
            EntityType::LwPolyline(p) if e.common.layer == "CUT" => Some(p),
            _ => None,
        })
        .expect("a CUT polyline");
    poly.vertices[0].x += 0.01;
    let moved = dir.path().join("moved.dxf");
    drawing.save_file(&moved).expect("save");
    let d = compare(&golden, &moved, 1e-6);
    assert_names(&d, "contours differ");
    assert!(d.largest > 1e-3 && d.largest <= 0.01 + 1e-9, "{d:?}");
    assert!(compare(&golden, &moved, 0.02).within_tolerance());
}

// --- SVG -------------------------------------------------------------------------------------

fn svg_doc(body: &str) -> String {
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n{body}\n</svg>\n")
}

const SHAPES: &str = r#"<path d="M 0 0 L 10 0 L 10 10 Z"/>
<circle cx="5" cy="5" r="2"/>
<polyline points="0,20 5,25 10,20"/>
<text x="1" y="1">e = 0.1135 mm</text>"#;

fn svg_pair(b_body: &str, tol: f64) -> Diff {
    let dir = tempfile::tempdir().expect("tmp");
    let a = put(dir.path(), "a.svg", svg_doc(SHAPES));
    let b = put(dir.path(), "b.svg", svg_doc(b_body));
    compare(&a, &b, tol)
}

#[test]
fn svg_equal_documents_pass() {
    let d = svg_pair(SHAPES, 1e-9);
    assert!(d.within_tolerance(), "{d:?}");
    assert_eq!(d.largest, 0.0);
}

#[test]
fn svg_differs_when_a_path_vertex_moves() {
    let d = svg_pair(&SHAPES.replace("L 10 10 Z", "L 10 10.5 Z"), 1e-3);
    assert_names(&d, "shape 0 (path): points differ by up to 0.5");
    assert_near!(d.largest, 0.5, 1e-6);
    let d = svg_pair(&SHAPES.replace("L 10 10 Z", "L 10 10.0005 Z"), 1e-3);
    assert!(d.within_tolerance(), "{d:?}");
}

#[test]
fn svg_differs_when_a_circle_or_polyline_changes() {
    assert_names(
        &svg_pair(&SHAPES.replace("r=\"2\"", "r=\"2.5\""), 1e-3),
        "shape 1 (circle)",
    );
    assert_names(
        &svg_pair(&SHAPES.replace("5,25", "5,26"), 1e-3),
        "shape 2 (polyline): points differ by up to 1",
    );
}

#[test]
fn svg_differs_when_a_shape_changes_kind_or_is_dropped() {
    let d = svg_pair(
        &SHAPES
            .replace("<polyline", "<polygon")
            .replace("<circle cx=\"5\" cy=\"5\" r=\"2\"/>\n", ""),
        1e-3,
    );
    assert_names(&d, "3 vs 2 shapes");
    assert_names(&d, "shape 1: circle with 2 points vs polygon with 3");
}

#[test]
fn svg_texts_compare_words_and_numbers() {
    assert!(svg_pair(&SHAPES.replace("0.1135", "0.1136"), 1e-3).within_tolerance());
    assert_names(
        &svg_pair(&SHAPES.replace("0.1135", "0.2135"), 1e-3),
        "texts differ",
    );
    assert_names(
        &svg_pair(&SHAPES.replace("e =", "E ="), 1e-3),
        "texts differ",
    );
}

/// The golden drawing against itself, and with one shape added.
#[test]
fn svg_golden_drawing_equal_and_perturbed() {
    let golden = root().join("tests/golden/optimal/optimal.svg");
    assert!(compare(&golden, &golden, 0.0).within_tolerance());
    let text = std::fs::read_to_string(&golden).expect("golden svg");
    let dir = tempfile::tempdir().expect("tmp");
    let extra = put(
        dir.path(),
        "extra.svg",
        text.replacen("</svg>", "<circle cx=\"1\" cy=\"1\" r=\"1\"/>\n</svg>", 1),
    );
    assert_names(&compare(&golden, &extra, 1e-3), "shapes");
}

// --- report.json -----------------------------------------------------------------------------

/// The golden report with `edit` applied, written to a temporary file.
fn edited_report(dir: &Path, edit: impl FnOnce(&mut serde_json::Value)) -> PathBuf {
    let golden = root().join("tests/golden/optimal/report.json");
    let mut v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(golden).expect("golden report")).expect("json");
    edit(&mut v);
    put(dir, "edited.json", serde_json::to_vec(&v).expect("json"))
}

fn report_diff(edit: impl FnOnce(&mut serde_json::Value), tol: f64) -> Diff {
    let dir = tempfile::tempdir().expect("tmp");
    let edited = edited_report(dir.path(), edit);
    compare(
        &root().join("tests/golden/optimal/report.json"),
        &edited,
        tol,
    )
}

fn bump(v: &mut serde_json::Value, by: f64) {
    *v = (v.as_f64().expect("a number") + by).into();
}

/// The golden report against itself, and against its own re-serialisation (serde_json's default
/// number parser is not correctly rounded: a re-read number may move in its last bit, ~1e-31
/// for the near-zero coordinates, hence a tiny tolerance).
#[test]
fn report_equal_passes() {
    let golden = root().join("tests/golden/optimal/report.json");
    let d = compare(&golden, &golden, 0.0);
    assert!(d.within_tolerance(), "{d:?}");
    assert_eq!(d.largest, 0.0);
    let d = report_diff(|_| {}, 1e-15);
    assert!(d.within_tolerance(), "{d:?}");
}

#[test]
fn report_differs_when_a_number_changes() {
    let d = report_diff(|v| bump(&mut v["e_peak"], 1e-6), 1e-9);
    assert_names(&d, "e_peak: 0.113497");
    assert_near!(d.largest, 1e-6, 1e-12);
    let d = report_diff(|v| bump(&mut v["steps"][10]["y"], 1e-3), 1e-9);
    assert_names(&d, "steps[10].y");
    let d = report_diff(|v| bump(&mut v["e_peak"], 1e-12), 1e-9);
    assert!(d.within_tolerance(), "{d:?}");
}

#[test]
fn report_differs_when_keys_elements_or_words_change() {
    let d = report_diff(
        |v| {
            v.as_object_mut().expect("object").remove("e_peak");
        },
        1e-9,
    );
    assert_names(&d, "e_peak: only in the first file");
    let d = report_diff(
        |v| {
            v["steps"].as_array_mut().expect("steps").pop();
        },
        1e-9,
    );
    assert_names(&d, "steps: 450 vs 449 elements");
    let d = report_diff(|v| v["status"] = "unsatisfied".into(), 1e-9);
    assert_names(&d, "status: \"satisfied\" vs \"unsatisfied\"");
}

/// Many differences are listed up to a cap and counted beyond it.
#[test]
fn report_lists_at_most_twenty_differences() {
    let d = report_diff(
        |v| {
            for s in v["steps"].as_array_mut().expect("steps") {
                bump(&mut s["y"], 1.0);
            }
        },
        1e-9,
    );
    assert_eq!(d.differences.len(), 21, "{:#?}", d.differences);
    assert_names(&d, "… and 430 more");
}

// --- kinds and errors ------------------------------------------------------------------------

#[test]
fn mismatched_unknown_unreadable_and_invalid_files_are_errors() {
    let dir = tempfile::tempdir().expect("tmp");
    let json = put(dir.path(), "a.json", "{}");
    let stl = put(dir.path(), "a.stl", ascii_stl(&cube_triangles(CORNER)));
    let txt = put(dir.path(), "a.txt", "x");
    let err = |a: &Path, b: &Path| diff::compare(a, b, 1e-6).expect_err("an error").to_string();
    assert!(err(&json, &stl).contains("not files of one known kind"));
    assert!(err(&txt, &txt).contains("not files of one known kind"));
    let missing = dir.path().join("missing.json");
    assert!(err(&json, &missing).contains("missing.json: cannot read"));
    let bad = put(dir.path(), "bad.json", "{ not json");
    assert!(err(&json, &bad).contains("not a valid JSON file"));
    let bad = put(dir.path(), "bad.dxf", "garbage");
    assert!(err(&bad, &bad).contains("not a valid DXF file"));
}
