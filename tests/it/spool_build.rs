//! `pulleygen build` of every spool spec (configs/laws/): the same files as a decoupling build,
//! a watertight STL, the anchor's cable-end hole in every plate of the DXF, in the STL and in
//! the STEP, and a plain hub that is a circle of the spec's diameter. The figures are measured
//! on the files and compared with the spec's own values (read by the library's loader), not
//! with pasted numbers.

use crate::common::*;
use crate::part_support::{parry_topology, stl_arrays};
use dxf::entities::EntityType;
use serde_json::Value;
use std::path::Path;

/// Builds `spec` into a temporary folder; gives the folder (kept alive) and report.json.
fn build(spec: &Path) -> (tempfile::TempDir, Value) {
    let dir = tempfile::tempdir().expect("tmp");
    let o = run_in(
        dir.path(),
        &["build", spec.to_str().expect("utf8"), "-o", "out"],
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}: {}",
        spec.display(),
        stderr(&o)
    );
    let name = spec.file_stem().unwrap().to_string_lossy().into_owned();
    let err = stderr(&o);
    assert!(err.contains("STL placed for printing"), "{err}");
    assert!(
        err.contains(&format!("wrote out/{name}/{name}.step")),
        "{err}"
    );
    let report =
        std::fs::read(dir.path().join("out").join(&name).join("report.json")).expect("report.json");
    (dir, serde_json::from_slice(&report).expect("JSON"))
}

fn xy(v: &Value) -> [f64; 2] {
    [v[0].as_f64().expect("x"), v[1].as_f64().expect("y")]
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The spool configs.
fn spool_configs() -> Vec<std::path::PathBuf> {
    let specs = corpus("configs/laws", "yaml");
    assert!(specs.len() >= 3, "only {}", specs.len());
    specs
}

#[test]
fn every_spool_config_builds_its_part_files() {
    for spec in spool_configs() {
        let (dir, r) = build(&spec);
        let name = r["name"].as_str().expect("name").to_string();
        let folder = dir.path().join("out").join(&name);
        for file in [
            format!("{name}.dxf"),
            format!("{name}.stl"),
            format!("{name}.svg"),
            format!("{name}.step"),
            format!("{name}.3mf"),
            format!("{name}-cut.svg"),
            format!("{name}-shop.svg"),
            "report.json".to_string(),
        ] {
            let path = folder.join(&file);
            let len = std::fs::metadata(&path).map_or(0, |m| m.len());
            assert!(len > 0, "{name}: {file} missing or empty");
        }
        assert_eq!(r["passed"], Value::Bool(true), "{name}: {}", r["problems"]);
        // The law section stays, the part section comes beside it.
        assert!(r["law"]["curve"].as_array().is_some_and(|c| !c.is_empty()));
        assert!(f(&r["part"]["overall_radius"]) > 0.0, "{name}");
        let svg = std::fs::read_to_string(folder.join(format!("{name}.svg"))).unwrap();
        for id in ["spool-view", "torque-plot", "torque-error-plot", "figures"] {
            assert!(svg.contains(&format!("id=\"{id}\"")), "{name}: no {id}");
        }
        check_solid(&folder, &name, &r);
        check_plates(&folder, &name, &r);
        check_hub(&spec, &folder, &name, &r);
    }
}

/// The STL is watertight; the anchor hole's wall is in it, through the stack's profile layers;
/// the STEP has the hole's cylinder.
fn check_solid(folder: &Path, name: &str, r: &Value) {
    let bytes = std::fs::read(folder.join(format!("{name}.stl"))).unwrap();
    let mesh = stl_io::read_stl(&mut std::io::Cursor::new(&bytes)).expect("STL reads");
    let (verts, tris) = stl_arrays(&mesh);
    let topo = parry_topology(&verts, &tris).expect("topology");
    assert_eq!(topo.open_half_edges, 0, "{name}: the STL is open");
    assert!(topo.volume > 0.0, "{name}: volume {}", topo.volume);
    let hole = &r["part"]["anchor_hole"];
    let (c, radius) = (xy(&hole["at"]), 0.5 * f(&hole["diameter"]));
    let print = &r["part"]["print"];
    assert_eq!(print["orientation"], "print");
    let axis = xy(&print["axis_at"]);
    // Placed for printing: turned over about x, the axis at axis_at.
    let at = [c[0] + axis[0], axis[1] - c[1]];
    let on_wall: Vec<&[f64; 3]> = (verts.iter())
        .filter(|v| ((v[0] - at[0]).hypot(v[1] - at[1]) - radius).abs() < 1e-3)
        .collect();
    assert!(
        on_wall.len() >= 32,
        "{name}: {} vertices on the hole's wall",
        on_wall.len()
    );
    let (lo, hi) = on_wall
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v[2]), hi.max(v[2]))
        });
    let height = f(&print["height"]);
    let hub_free = if hole["through_hub"].as_bool().unwrap() {
        height
    } else {
        height - hub_width(name)
    };
    // From the bed (the wide flange's outer face) up through every layer that holds it.
    assert!(lo.abs() < 1e-6, "{name}: the hole starts at z = {lo}");
    assert!(
        (hi - hub_free).abs() < 1e-6,
        "{name}: the hole ends at {hi}, not {hub_free}"
    );
    let step = std::fs::read_to_string(folder.join(format!("{name}.step"))).unwrap();
    let want = format!(",{}", step_number(radius));
    assert!(
        step.lines()
            .any(|l| l.contains("CYLINDRICAL_SURFACE(") && l.ends_with(&format!("{want});"))),
        "{name}: no cylinder of radius {radius} in the STEP"
    );
}

/// The hub's width (axial), from the spec as the library loads it.
fn hub_width(name: &str) -> f64 {
    let path = root().join(format!("configs/laws/{name}.yaml"));
    pulleygen::spec::load_spool(&path)
        .expect("spec")
        .part
        .hub_width
}

/// A length as the STEP writer prints it (`8.`, `1.25`).
fn step_number(v: f64) -> String {
    let s = format!("{v}");
    if s.contains('.') { s } else { format!("{s}.") }
}

/// Every profile plate of the DXF (and the hub's, when the hole runs through it) has a
/// circle of the hole's diameter where the hole is: the plates are laid out along x, so its
/// centre keeps the hole's y and its x less the plate's own axis.
fn check_plates(folder: &Path, name: &str, r: &Value) {
    let path = folder.join(format!("{name}.dxf"));
    let d = dxf::Drawing::load_file(path.to_str().unwrap()).expect("DXF reads");
    let hole = &r["part"]["anchor_hole"];
    let (c, radius) = (xy(&hole["at"]), 0.5 * f(&hole["diameter"]));
    let circles: Vec<(f64, f64, f64)> = d
        .entities()
        .filter_map(|e| match &e.specific {
            EntityType::Circle(k) => Some((k.center.x, k.center.y, k.radius)),
            _ => None,
        })
        .collect();
    let holes: Vec<&(f64, f64, f64)> = (circles.iter())
        .filter(|k| (k.2 - radius).abs() < 1e-9 && (k.1 - c[1]).abs() < 1e-6)
        .collect();
    let through_hub = hole["through_hub"].as_bool().unwrap();
    let want = 3 + usize::from(through_hub);
    assert_eq!(holes.len(), want, "{name}: {holes:?}");
    // The plates' axes are where each hole sits less the hole's x: one per plate, distinct.
    let mut axes: Vec<f64> = holes.iter().map(|k| k.0 - c[0]).collect();
    axes.sort_by(f64::total_cmp);
    assert!(
        axes.windows(2).all(|w| w[1] - w[0] > 2.0 * radius),
        "{name}: {axes:?}"
    );
}

/// A plain hub is a circle of the spec's diameter: the STL's vertices in the hub's layer (the
/// top of the printed stack) farther out than the bore and the set screw lie on it, all round.
fn check_hub(spec: &Path, folder: &Path, name: &str, r: &Value) {
    let s = pulleygen::spec::load_spool(spec).expect("spec");
    let Some(diameter) = s.part.hub_plain else {
        assert_eq!(r["part"]["hub"]["kind"], "gt2", "{name}");
        return;
    };
    assert_eq!(r["part"]["hub"]["kind"], "plain", "{name}");
    let bytes = std::fs::read(folder.join(format!("{name}.stl"))).unwrap();
    let mesh = stl_io::read_stl(&mut std::io::Cursor::new(&bytes)).expect("STL reads");
    let (verts, _) = stl_arrays(&mesh);
    let print = &r["part"]["print"];
    let axis = xy(&print["axis_at"]);
    let top = f(&print["height"]);
    let in_hub: Vec<(f64, f64)> = (verts.iter())
        .filter(|v| v[2] > top - s.part.hub_width + 1e-6)
        .map(|v| {
            let (x, y) = (v[0] - axis[0], axis[1] - v[1]);
            (x.hypot(y), y.atan2(x))
        })
        .collect();
    let outer: Vec<&(f64, f64)> = in_hub
        .iter()
        .filter(|p| p.0 > 0.75 * 0.5 * diameter)
        .collect();
    assert!(
        outer.len() >= 32,
        "{name}: {} hub wall vertices",
        outer.len()
    );
    for p in &outer {
        assert!(
            (p.0 - 0.5 * diameter).abs() < 1e-3,
            "{name}: hub vertex at radius {}",
            p.0
        );
    }
    // All round: no gap of more than 30° between the wall's vertices.
    let mut angles: Vec<f64> = outer.iter().map(|p| p.1).collect();
    angles.sort_by(f64::total_cmp);
    let gaps = angles.windows(2).map(|w| w[1] - w[0]);
    let wrap = angles[0] + std::f64::consts::TAU - angles[angles.len() - 1];
    let widest = gaps.fold(wrap, f64::max);
    assert!(widest < 30f64.to_radians(), "{name}: a gap of {widest} rad");
}

/// A hole too large for the groove bottom at the anchor is refused with its key; no part files.
#[test]
fn an_anchor_hole_that_does_not_fit_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(root().join("configs/laws/constant-torque.yaml")).unwrap();
    std::fs::write(
        dir.path().join("s.yaml"),
        text.replace("  steps: 540", "  steps: 540\n  anchor: {hole_diameter: 6}"),
    )
    .unwrap();
    let o = run_in(dir.path(), &["build", "s.yaml", "-o", "out"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("law.anchor.hole_diameter 6.000 mm: the anchor hole"),
        "{err}"
    );
    assert!(err.contains("no part files written"), "{err}");
    let folder = dir.path().join("out/constant-torque");
    assert!(folder.join("report.json").exists());
    assert!(!folder.join("constant-torque.stl").exists());
}
