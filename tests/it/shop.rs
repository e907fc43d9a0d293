//! The shop drawing states the built part's sizes: checked against figures worked out here from
//! the spec (the paper's optimum with the default part: flange 3 mm beyond the 36 mm Arc CD, the
//! default stack 7 + 2 + 1.5 + 2 mm, a 5 mm bore with 0.1 mm fit, a 20-tooth GT2 hub) and
//! against report.json's overall radius; a pair's sheet has all six layers.

use crate::common::*;

/// The texts of an SVG, trimmed.
fn texts(path: &std::path::Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).expect("svg");
    let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            let s: String = n
                .descendants()
                .filter(|d| d.is_text())
                .filter_map(|d| d.text())
                .collect();
            s.trim().to_string()
        })
        .collect()
}

fn build(config: &str, dir: &std::path::Path) -> std::path::PathBuf {
    let spec = root().join("configs").join(format!("{config}.yaml"));
    let args = [
        "build",
        spec.to_str().expect("utf8"),
        "-o",
        ".",
        "--format",
        "shop,json",
    ];
    let o = run_in(dir, &args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    dir.join(config)
}

#[test]
fn the_optimum_s_sizes() {
    let dir = tempfile::tempdir().expect("tmp");
    let folder = build("optimal", dir.path());
    let t = texts(&folder.join("optimal-shop.svg"));
    let has = |s: &str| t.iter().any(|x| x.contains(s));
    // Arc CD (R 36) is the farthest part of the outline; the flange adds 3 mm.
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(folder.join("report.json")).expect("report"))
            .expect("json");
    let radius = report["part"]["overall_radius"]
        .as_f64()
        .expect("overall_radius");
    assert_near!(radius, 36.0 + 3.0, 1e-3);
    assert!(has(&format!("R {radius:.3} overall")), "{t:?}");
    // The stack, bottom to top: hub 7, flange 2, core 1.5 (the groove width), flange 2.
    for (label, z) in [
        ("hub 7.000", 0.0),
        ("flange 1 2.000", 7.0),
        ("core 1.500 = groove width", 9.0),
        ("flange 2 2.000", 10.5),
    ] {
        assert!(has(label), "no {label:?}");
        assert!(t.contains(&format!("z {z:.3}")), "no face at z {z}");
    }
    assert!(t.contains(&"z 12.500".to_string()));
    // Bore: 5 mm shaft + 0.1 mm fit; the D-flat 0.5 mm deep leaves 5.1 − 0.5 = 4.6 mm across.
    assert!(has("bore ⌀5.100 (shaft 5.000 + fit 0.100)"));
    assert!(has("D-flat 0.500 deep: 4.600 across the flat"));
    // GT2, 20 teeth of 2 mm pitch: pitch diameter 40/π = 12.732 mm, outside 0.254 mm in from
    // the pitch line on each side: 12.224 mm.
    assert!(has("GT2 hub 20 T, ⌀12.224 OD"), "{t:?}");
    // Groove depth at C: the flange's 3 mm and the cable's radius 0.5 mm (at C the flange's
    // corner stands a little farther out).
    let depth = t
        .iter()
        .find_map(|s| s.strip_prefix("groove depth "))
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse::<f64>().ok())
        .expect("groove depth");
    assert!((3.5..3.52).contains(&depth), "{depth}");
}

#[test]
fn a_pair_has_six_layers() {
    let dir = tempfile::tempdir().expect("tmp");
    let folder = build("pair", dir.path());
    let t = texts(&folder.join("pair-shop.svg"));
    for label in [
        "hub",
        "flange 1",
        "core 1",
        "separator",
        "core 2",
        "flange 2",
    ] {
        assert!(
            t.iter().any(|x| x.starts_with(&format!("{label} "))),
            "no {label}: {t:?}"
        );
    }
}
