//! The STL solid: watertight and oriented (parry3d half-edges, stl_io), with the volume of the
//! stacked layers and groove flanks, for the paper's optimum and for variants of the part
//! parameters, printed (turned over, V-flanks) and as designed (flat flanges).

use crate::common::assert_near;
use crate::part_support::*;
use pulleygen::model::{Orientation, PartParams, PrintParams};
use pulleygen::part::Part;

/// `params` as designed: body frame, flat flanges (the stack of `Part::layers`).
fn flat(params: PartParams) -> PartParams {
    PartParams {
        print: PrintParams {
            orientation: Orientation::Design,
            groove_flank: std::f64::consts::FRAC_PI_2,
        },
        ..params
    }
}

/// Checks one part's solid end to end and returns (vertices, triangles).
fn check_solid(part: &Part, euler: i64) -> (usize, usize) {
    let mesh = pulleygen::solid::solid(part).expect("solid").mesh;
    // f64 mesh against the independent layer computation: the mesh is inscribed in the solid
    // (chords of a quarter of the chord tolerance), within 0.01 % of its volume.
    let expected = independent_volume(part);
    let volume = mesh.volume();
    assert_near!(volume, expected, 1e-4 * expected);
    // Through the file: stl_io merges equal vertices; none may collapse in f32.
    let (_, read) = stl_round_trip(&mesh);
    read.validate().expect("stl_io: closed mesh");
    assert_eq!(read.faces.len(), mesh.triangles.len());
    assert_eq!(
        read.vertices.len(),
        mesh.vertices.len(),
        "vertices merged in f32"
    );
    let (verts, tris) = stl_arrays(&read);
    let topo = parry_topology(&verts, &tris).expect("parry topology");
    assert_eq!(topo.open_half_edges, 0, "open half-edges");
    assert_eq!(topo.half_edges, 3 * tris.len());
    let signed = signed_volume(&read);
    assert!(signed > 0.0, "normals point inward");
    assert_near!(topo.volume, volume, 1e-6 * expected);
    assert_near!(signed, topo.volume, 1e-6 * expected);
    let (v, f) = (verts.len() as i64, tris.len() as i64);
    assert_eq!(v - 3 * f / 2 + f, euler, "Euler characteristic");
    (verts.len(), tris.len())
}

#[test]
fn paper_optimum_solid_is_watertight_with_the_layer_volume() {
    let part = paper_part(450, &flat(PartParams::default()));
    assert_eq!(
        pulleygen::solid::brep::build(&part)
            .expect("brep")
            .stack
            .flank,
        0.0
    );
    // Genus 2 (bore and set-screw hole): χ = −2.
    let (v, f) = check_solid(&part, -2);
    assert!(v > 1000 && f > 2000, "{v} vertices, {f} triangles");
    let mesh = pulleygen::solid::solid(&part).expect("solid").mesh;
    let (lo, hi) = mesh.bounds().expect("bounds");
    assert_eq!(lo.z, 0.0);
    assert_near!(hi.z, 12.5, 1e-12);
    let flange = part.flange.flatten(part.params.chord_tolerance).points;
    let max_x = flange.iter().map(|p| p.x).fold(f64::MIN, f64::max);
    let min_y = flange.iter().map(|p| p.y).fold(f64::MAX, f64::min);
    // The mesh's vertices lie on the boundary's curves, within their fit of the contours.
    let tol = part.params.chord_tolerance;
    assert_near!(hi.x, max_x, tol);
    assert_near!(lo.y, min_y, tol);
}

#[test]
fn printed_solid_stands_on_its_flange_centred_with_flanks() {
    let part = paper_part(450, &PartParams::default());
    let (v, f) = check_solid(&part, -2);
    assert!(v > 1000 && f > 2000, "{v} vertices, {f} triangles");
    let mesh = pulleygen::solid::solid(&part).expect("solid").mesh;
    let (lo, hi) = mesh.bounds().expect("bounds");
    // The flank rises at least the groove's radial depth (45°): cable radius + flange height.
    let a = pulleygen::solid::brep::build(&part)
        .expect("brep")
        .stack
        .flank;
    assert!(a >= 3.5, "flank {a}");
    assert_eq!(lo.z, 0.0);
    assert_near!(hi.z, 12.5 + 2.0 * a, 1e-12);
    // Turned over about x and centred: the flange's extent, mirrored in y, about x = y = 0.
    let flange = part.flange.flatten(part.params.chord_tolerance).points;
    let extent = |f: fn(&pulleygen::geom::Point2) -> f64| {
        let v: Vec<f64> = flange.iter().map(f).collect();
        let (a, b) = (
            v.iter().cloned().fold(f64::MAX, f64::min),
            v.iter().cloned().fold(f64::MIN, f64::max),
        );
        b - a
    };
    assert_near!(hi.x, 0.5 * extent(|p| p.x), part.params.chord_tolerance);
    assert_near!(lo.x, -0.5 * extent(|p| p.x), part.params.chord_tolerance);
    assert_near!(hi.y, 0.5 * extent(|p| p.y), part.params.chord_tolerance);
    assert_near!(lo.y, -0.5 * extent(|p| p.y), part.params.chord_tolerance);
    // The hub points up: the vertices at the top all lie within the hub's radius of the axis.
    let solid = pulleygen::solid::solid(&part).expect("solid");
    let axis = pulleygen::solid::print::summary(&part, &solid.brep.stack, &solid.mesh).axis_at;
    let hub_r = 0.5 * part.hub.outside_diameter();
    for p in mesh.vertices.iter().filter(|p| p.z == hi.z) {
        assert!(((p.x - axis[0]).hypot(p.y - axis[1])) <= hub_r + 1e-9);
    }
}

#[test]
fn flank_angle_sets_the_flank_height() {
    // 30° from the axis: the flank rises at least depth / tan 30°.
    let params = PartParams {
        print: PrintParams {
            groove_flank: 30f64.to_radians(),
            ..PrintParams::default()
        },
        ..PartParams::default()
    };
    let part = paper_part(90, &params);
    check_solid(&part, -2);
    let a = pulleygen::solid::brep::build(&part)
        .expect("brep")
        .stack
        .flank;
    assert!(a >= 3.5 / 30f64.to_radians().tan(), "flank {a}");
    // Designed placement with flanks: the hub at z = 0 and the axis at O.
    let designed = PartParams {
        print: PrintParams {
            orientation: Orientation::Design,
            ..PrintParams::default()
        },
        ..PartParams::default()
    };
    let part = paper_part(90, &designed);
    check_solid(&part, -2);
    let solid = pulleygen::solid::solid(&part).expect("solid");
    let summary = pulleygen::solid::print::summary(&part, &solid.brep.stack, &solid.mesh);
    assert_eq!(summary.axis_at, [0.0, 0.0]);
    // Upside down, the flank under the top flange faces down at 45°: it is not counted, but the
    // flange/hub step (z = hub width) faces down flat and is.
    assert!(
        summary.down_facing.rest > 100.0,
        "{:?}",
        summary.down_facing
    );
}

#[test]
fn variants_of_bore_screw_and_hub() {
    let d = PartParams::default();
    let cases = [
        (
            PartParams {
                set_screw_diameter: None,
                ..d
            },
            0,
        ),
        (
            PartParams {
                bore_d_flat: None,
                ..d
            },
            -2,
        ),
        (
            PartParams {
                bore_d_flat: None,
                set_screw_diameter: None,
                bore_diameter: 8.0,
                hub_teeth: 36,
                ..d
            },
            0,
        ),
        (
            PartParams {
                hub_teeth: 30,
                set_screw_diameter: Some(4.0),
                bore_diameter: 6.0,
                chord_tolerance: 0.001,
                ..d
            },
            -2,
        ),
        (
            PartParams {
                hub_tooth_allowance: 0.0,
                hub_width: 10.0,
                set_screw_diameter: Some(2.5),
                ..d
            },
            -2,
        ),
    ];
    for (params, euler) in cases {
        check_solid(&paper_part(90, &params), euler);
        check_solid(&paper_part(90, &flat(params)), euler);
    }
}

#[test]
fn unmeshable_set_screw_is_refused_not_broken() {
    // A screw as wide as the bore cannot pass through its wall on one side only.
    let params = PartParams {
        set_screw_diameter: Some(5.5),
        bore_d_flat: None,
        hub_width: 8.0,
        ..PartParams::default()
    };
    let part = paper_part(90, &params);
    let err = pulleygen::solid::solid(&part).expect_err("refused");
    assert!(err.to_string().contains("set-screw hole"), "{err}");
}

#[test]
fn stl_file_is_binary_deterministic_with_unit_normals() {
    let part = paper_part(90, &PartParams::default());
    let mesh = pulleygen::solid::solid(&part).expect("solid").mesh;
    let (bytes, _) = stl_round_trip(&mesh);
    let (again, _) = stl_round_trip(&pulleygen::solid::solid(&part).expect("solid").mesh);
    assert_eq!(bytes, again, "same part, same bytes");
    assert!(!bytes.starts_with(b"solid"), "would read as ASCII STL");
    let count = u32::from_le_bytes(bytes[80..84].try_into().expect("4 bytes")) as usize;
    assert_eq!(count, mesh.triangles.len());
    assert_eq!(bytes.len(), 84 + 50 * count);
    for k in 0..count {
        let rec = &bytes[84 + 50 * k..84 + 50 * (k + 1)];
        let f = |i: usize| f32::from_le_bytes(rec[4 * i..4 * i + 4].try_into().expect("f32"));
        let n = [f(0), f(1), f(2)];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        assert!(
            (len - 1.0).abs() < 1e-5,
            "triangle {k}: normal length {len}"
        ); // f32
        let (a, b, c) = ([f(3), f(4), f(5)], [f(6), f(7), f(8)], [f(9), f(10), f(11)]);
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let cross = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        let dot = cross[0] * n[0] + cross[1] * n[1] + cross[2] * n[2];
        assert!(dot > 0.0, "triangle {k}: normal disagrees with the winding");
    }
}
