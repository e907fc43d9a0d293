//! The STL solid: watertight and oriented (parry3d half-edges, stl_io), with the volume of the
//! stacked layers, for the paper's optimum and for variants of the part parameters.

mod common;
mod part_support;
use common::assert_near;
use part_support::*;
use pulleygen::design::PartParams;
use pulleygen::part::{self, Part};

/// Checks one part's solid end to end and returns (vertices, triangles).
fn check_solid(part: &Part, euler: i64) -> (usize, usize) {
    let mesh = part::solid(part).expect("solid");
    // f64 mesh against the independent layer computation.
    let expected = independent_volume(part);
    let volume = mesh.volume();
    assert_near!(volume, expected, 2e-3);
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
    assert_near!(topo.volume, expected, 1e-5 * expected);
    assert_near!(signed, topo.volume, 1e-6 * expected);
    let (v, f) = (verts.len() as i64, tris.len() as i64);
    assert_eq!(v - 3 * f / 2 + f, euler, "Euler characteristic");
    (verts.len(), tris.len())
}

#[test]
fn paper_optimum_solid_is_watertight_with_the_layer_volume() {
    let part = paper_part(450, &PartParams::default());
    // Genus 2 (bore and set-screw hole): χ = −2.
    let (v, f) = check_solid(&part, -2);
    assert!(v > 1000 && f > 2000, "{v} vertices, {f} triangles");
    let mesh = part::solid(&part).expect("solid");
    let (lo, hi) = mesh.bounds().expect("bounds");
    assert_eq!((lo.z, hi.z), (0.0, 12.5));
    let flange = part.flange.flatten(part.params.chord_tolerance);
    let max_x = flange.iter().map(|p| p.x).fold(f64::MIN, f64::max);
    let min_y = flange.iter().map(|p| p.y).fold(f64::MAX, f64::min);
    assert_eq!((hi.x, lo.y), (max_x, min_y));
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
    let err = part::solid(&part).expect_err("refused");
    assert!(err.to_string().contains("set-screw hole"), "{err}");
}

#[test]
fn stl_file_is_binary_deterministic_with_unit_normals() {
    let part = paper_part(90, &PartParams::default());
    let mesh = part::solid(&part).expect("solid");
    let (bytes, _) = stl_round_trip(&mesh);
    let (again, _) = stl_round_trip(&part::solid(&part).expect("solid"));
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
