//! The printed STL of every config, read from the file `build` writes with its own reader: on
//! the bed, centred, and with no down-facing face steeper than 45° above the first layer
//! outside the set-screw hole, whose bridge is bounded; report.json says the same.

use crate::common::{pulley_configs, run_in, stderr};
use crate::part_support::*;
use pulleygen::part::Part;

/// Triangles of a binary STL, each as three vertices (f32 widened to f64).
fn read_stl(bytes: &[u8]) -> Vec<[[f64; 3]; 3]> {
    let count = u32::from_le_bytes(bytes[80..84].try_into().expect("count")) as usize;
    assert_eq!(bytes.len(), 84 + 50 * count, "binary STL size");
    (0..count)
        .map(|k| {
            let rec = &bytes[84 + 50 * k..84 + 50 * (k + 1)];
            let f = |i: usize| {
                f64::from(f32::from_le_bytes(
                    rec[4 * i..4 * i + 4].try_into().expect("f32"),
                ))
            };
            [0, 1, 2].map(|v| [f(3 + 3 * v), f(4 + 3 * v), f(5 + 3 * v)])
        })
        .collect()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Area and unit normal (from the winding) of a triangle.
fn area_normal(t: &[[f64; 3]; 3]) -> (f64, [f64; 3]) {
    let n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (0.5 * len, n.map(|v| v / len))
}

/// The set-screw hole in the printed placement: a point on its axis, the axis, its radius,
/// from the part's parameters and the STL's own extent: the part turned over about x, so
/// (x, y, z) → (x − cx, cy − y, H − z), (cx, cy) the centre of the flange contour's extent.
struct Hole {
    point: [f64; 3],
    axis: [f64; 3],
    radius: f64,
}

fn hole_of(part: &Part, height: f64) -> Option<Hole> {
    let s = part.set_screw?;
    let flange = part.flange.flatten(part.params.chord_tolerance).points;
    let (xs, ys): (Vec<f64>, Vec<f64>) = flange.iter().map(|p| (p.x, p.y)).unzip();
    let mid = |v: &[f64]| {
        0.5 * (v.iter().cloned().fold(f64::MAX, f64::min)
            + v.iter().cloned().fold(f64::MIN, f64::max))
    };
    let (cx, cy) = (mid(&xs), mid(&ys));
    Some(Hole {
        point: [-cx, cy, height - s.z],
        axis: [s.angle.cos(), -s.angle.sin(), 0.0],
        radius: 0.5 * s.diameter,
    })
}

fn in_hole(h: &Hole, c: [f64; 3]) -> bool {
    let v = sub(c, h.point);
    let s = v[0] * h.axis[0] + v[1] * h.axis[1] + v[2] * h.axis[2];
    let off = [
        v[0] - s * h.axis[0],
        v[1] - s * h.axis[1],
        v[2] - s * h.axis[2],
    ];
    s >= 0.0 && (off[0] * off[0] + off[1] * off[1] + off[2] * off[2]).sqrt() <= h.radius + 0.05
}

#[test]
fn every_config_prints_without_supports() {
    let paths = pulley_configs();
    assert!(paths.len() >= 5);
    let dir = tempfile::tempdir().expect("tmp");
    let steep = -std::f64::consts::FRAC_PI_4.cos();
    for path in paths {
        let what = path.display().to_string();
        let spec = pulleygen::spec::load(&path).expect("spec");
        if spec.partner.is_some() {
            // A pair part's separator overhangs its second groove's flange (README, pairs).
            continue;
        }
        let part = spec_part(&spec);
        let o = run_in(
            dir.path(),
            &["build", &what, "-o", "out", "--format", "stl,json"],
        );
        assert!(o.status.success(), "{what}: {}", stderr(&o));
        let folder = dir.path().join("out").join(&spec.name);
        let stl = std::fs::read(folder.join(format!("{}.stl", spec.name))).expect("stl");
        let tris = read_stl(&stl);
        // Placement: on the bed, centred, the flange's extent.
        let all = tris.iter().flatten();
        let lo = all
            .clone()
            .fold([f64::MAX; 3], |m, p| [0, 1, 2].map(|i| m[i].min(p[i])));
        let hi = all.fold([f64::MIN; 3], |m, p| [0, 1, 2].map(|i| m[i].max(p[i])));
        assert_eq!(lo[2], 0.0, "{what}: not on the bed");
        assert!(
            (lo[0] + hi[0]).abs() < part.params.chord_tolerance
                && (lo[1] + hi[1]).abs() < part.params.chord_tolerance,
            "{what}: not centred (within the chord tolerance)"
        );
        let p = &part.params;
        let flank = 0.5 * (hi[2] - p.hub_width - 2.0 * p.flange_thickness - p.groove_width);
        let depth = p.flange_height + p.cable_radius();
        assert!(
            flank >= depth * (1.0 - 1e-6),
            "{what}: flank {flank} lower than its depth {depth}"
        );
        // The bed face: the flange minus the bore, facing straight down at z = 0.
        let tol = p.chord_tolerance;
        let bed: f64 = tris
            .iter()
            .filter(|t| t.iter().all(|v| v[2] == 0.0))
            .map(|t| area_normal(t).0)
            .sum();
        let want = shoelace(&part.flange.flatten(tol).points)
            - shoelace(&part.bore.contour().flatten(tol).points);
        assert!(
            (bed - want).abs() < 1e-3 * want,
            "{what}: bed face {bed} vs {want}"
        );
        // Steep down-facing area above the first layer, in and outside the hole.
        let hole = hole_of(&part, hi[2]);
        let (mut bridge, mut rest, mut flattest_flank) = (0.0, 0.0, 0.0_f64);
        for t in &tris {
            let (area, n) = area_normal(t);
            let c = [0, 1, 2].map(|i| (t[0][i] + t[1][i] + t[2][i]) / 3.0);
            let in_hole = hole.as_ref().is_some_and(|h| in_hole(h, c));
            if !in_hole && n[2] < -0.01 && c[2] > 0.2 {
                flattest_flank = flattest_flank.min(n[2]);
            }
            if n[2] < steep && c[2] > 0.2 {
                if in_hole {
                    bridge += area
                } else {
                    rest += area
                }
            }
        }
        assert_eq!(rest, 0.0, "{what}: {rest} mm² would need supports");
        // The flank is as steep as the angle allows, not steeper: its flattest facet is at 45°.
        assert!(
            (flattest_flank - steep).abs() < 1e-3,
            "{what}: flattest flank n_z {flattest_flank}"
        );
        // The bridge: at most the top half of the hole's wall, π·ρ·L, with L at most the hub's
        // farthest radius less the bore's nearest reach along the hole, √(r_near² − ρ²).
        if let Some(h) = &hole {
            let hub = part.hub_contour.flatten(tol).points;
            let reach = hub.iter().map(|p| p.coords.norm()).fold(0.0, f64::max);
            let bore = part.bore.contour().flatten(tol).points;
            let near = bore
                .iter()
                .map(|p| p.coords.norm())
                .fold(f64::MAX, f64::min);
            let length = reach - (near * near - h.radius * h.radius).max(0.0).sqrt();
            let bound = std::f64::consts::PI * h.radius * length;
            assert!(
                bridge > 0.0 && bridge < bound,
                "{what}: bridge {bridge} vs {bound}"
            );
        } else {
            assert_eq!(bridge, 0.0);
        }
        // report.json carries the same figures.
        let report: serde_json::Value =
            serde_json::from_slice(&std::fs::read(folder.join("report.json")).expect("report"))
                .expect("json");
        let d = &report["part"]["print"]["down_facing"];
        assert_eq!(d["rest"].as_f64(), Some(0.0), "{what}: {d}");
        let reported = d["set_screw_bridge"].as_f64().expect("bridge");
        assert!(
            (reported - bridge).abs() < 1e-3 * bridge.max(1.0),
            "{what}: {reported} vs {bridge}"
        );
        assert_eq!(report["part"]["print"]["orientation"], "print");
    }
}
