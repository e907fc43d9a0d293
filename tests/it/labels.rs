//! Labels on the sheets and engravings on the plates, over every pulley config (pairs included)
//! and designs unlike the paper's (other ranges with rounded corners).
//!
//! The drawing (`<name>.svg`) and the shop drawing (`<name>-shop.svg`) are parsed with
//! roxmltree; every text's box is estimated from its font size and string: the width is the sum
//! of the characters' advances in DejaVu Sans, the sheets' first font (its advance widths over
//! its 2048 units per em, rounded to 0.01 em; characters not listed count 0.70 em; bold 10 %
//! wider; the monospace class 0.60 em each), the height 0.76 em above the baseline and 0.24 em
//! below. No two boxes may overlap by more than `SLACK`, and no box may cover a point marker (a
//! circle of class `point` or `pin`). The DXF's engraved texts (centred on their point, at most
//! 0.8 em a character, the writer's stated bound for CAD fonts) must lie inside the outside
//! contour of the plate they sit on, and so must the cut SVG's.

use crate::common::*;
use dxf::entities::EntityType;
use pulleygen::geom::{Contour, Point2, contains};
use std::path::{Path, PathBuf};

/// Overlap below which two boxes count as touching (mm): the sheets' coordinates have three
/// decimals.
const SLACK: f64 = 0.05;

/// DejaVu Sans advances (em) of the characters the sheets use.
fn advance(c: char) -> f64 {
    let table: &[(&str, f64)] = &[
        (" .,·", 0.32),
        (":;|/!", 0.34),
        ("il'", 0.28),
        ("jI", 0.30),
        ("f", 0.35),
        ("t", 0.39),
        ("r()[]-", 0.41),
        ("sz", 0.53),
        ("ckLJ", 0.57),
        ("vxyFT°_", 0.60),
        ("aeoθ", 0.62),
        ("bdghnpqu0123456789μβ", 0.64),
        ("ESPYZ", 0.64),
        ("AKXRBV", 0.69),
        ("C", 0.70),
        ("DNUH", 0.76),
        ("GOQ", 0.79),
        ("w", 0.82),
        ("=+×−±≤⌀", 0.84),
        ("M", 0.86),
        ("%m", 0.97),
        ("W—…", 1.0),
        ("–", 0.50),
    ];
    table
        .iter()
        .find(|(chars, _)| chars.contains(c))
        .map_or(0.70, |&(_, em)| em)
}

/// A point marker: centre and radius (sheet mm).
type MarkerCircle = ((f64, f64), f64);
/// An engraved text: centre, height and string.
type EngravedText = (Point2, f64, String);
/// A cut file read back: its cut contours as polygons and its engraved texts.
type CutSheet = (Vec<Vec<Point2>>, Vec<EngravedText>);

/// A text's box: corners on the sheet.
#[derive(Debug)]
struct Label {
    text: String,
    corners: [(f64, f64); 4],
}

/// Font size and weight of every single-class rule in the sheet's style block.
fn class_styles(doc: &roxmltree::Document) -> Vec<(String, Option<f64>, bool)> {
    let css: String = doc
        .descendants()
        .filter(|n| n.has_tag_name("style"))
        .filter_map(|n| n.text())
        .collect();
    css.split('}')
        .filter_map(|rule| {
            let (selector, body) = rule.split_once('{')?;
            let selector = selector.trim().strip_prefix('.')?;
            if selector.contains([' ', ',', '.']) {
                return None;
            }
            let size = body.split(';').find_map(|d| {
                let v = d.trim().strip_prefix("font-size:")?;
                v.trim().trim_end_matches("px").parse::<f64>().ok()
            });
            Some((
                selector.to_string(),
                size,
                body.contains("font-weight: bold"),
            ))
        })
        .collect()
}

/// The boxes of every text and the point markers (centre, radius) of an SVG.
fn labels_and_markers(path: &Path) -> (Vec<Label>, Vec<MarkerCircle>) {
    let text = std::fs::read_to_string(path).expect("svg");
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let styles = class_styles(&doc);
    let num = |n: &roxmltree::Node, a: &str| n.attribute(a).and_then(|v| v.parse::<f64>().ok());
    let mut labels = Vec::new();
    let mut markers = Vec::new();
    for n in doc.descendants() {
        let classes: Vec<&str> = n.attribute("class").unwrap_or("").split(' ').collect();
        if n.has_tag_name("circle") && classes.iter().any(|c| *c == "point" || *c == "pin") {
            let (x, y, r) = (num(&n, "cx"), num(&n, "cy"), num(&n, "r"));
            markers.push(((x.expect("cx"), y.expect("cy")), r.expect("r")));
        }
        if !n.has_tag_name("text") {
            continue;
        }
        let content: String = n
            .descendants()
            .filter(|d| d.is_text())
            .filter_map(|d| d.text())
            .collect();
        let content = content.trim().to_string();
        if content.is_empty() {
            continue;
        }
        let (mut size, mut bold) = (2.5, false);
        for (class, s, b) in &styles {
            if classes.contains(&class.as_str()) {
                size = s.unwrap_or(size);
                bold |= *b;
            }
        }
        size = num(&n, "font-size").unwrap_or(size);
        let em: f64 = if classes.contains(&"mono") {
            0.60 * content.chars().count() as f64
        } else {
            content.chars().map(advance).sum::<f64>() * if bold { 1.1 } else { 1.0 }
        };
        let w = em * size;
        let (x, y) = (num(&n, "x").expect("x"), num(&n, "y").expect("y"));
        let x0 = match n.attribute("text-anchor") {
            Some("middle") => x - 0.5 * w,
            Some("end") => x - w,
            _ => x,
        };
        let (top, bottom) = (y - 0.76 * size, y + 0.24 * size);
        let mut corners = [(x0, top), (x0 + w, top), (x0 + w, bottom), (x0, bottom)];
        if let Some(t) = n.attribute("transform") {
            let inner = t.strip_prefix("rotate(").and_then(|t| t.strip_suffix(')'));
            let v: Vec<f64> = inner
                .expect("only rotate(a cx cy) transforms")
                .split(' ')
                .map(|s| s.parse().expect("number"))
                .collect();
            let (s, c) = v[0].to_radians().sin_cos();
            corners = corners.map(|(px, py)| {
                let (dx, dy) = (px - v[1], py - v[2]);
                (v[1] + c * dx - s * dy, v[2] + s * dx + c * dy)
            });
        }
        labels.push(Label {
            text: content,
            corners,
        });
    }
    (labels, markers)
}

/// How far two convex quads overlap along the axis that separates them best (≤ 0: apart).
fn overlap(p: &[(f64, f64); 4], q: &[(f64, f64); 4]) -> f64 {
    let mut least = f64::INFINITY;
    for poly in [p, q] {
        for i in 0..4 {
            let (a, b) = (poly[i], poly[(i + 1) % 4]);
            let (nx, ny) = (b.1 - a.1, a.0 - b.0);
            let n = nx.hypot(ny);
            if n < 1e-12 {
                continue;
            }
            let span = |poly: &[(f64, f64); 4]| {
                let v = poly.map(|(x, y)| (nx * x + ny * y) / n);
                (
                    v.iter().copied().fold(f64::INFINITY, f64::min),
                    v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            };
            let ((a0, a1), (b0, b1)) = (span(p), span(q));
            least = least.min(a1.min(b1) - a0.max(b0));
        }
    }
    least
}

/// Whether the quad covers the circle's centre or comes within its radius of it.
fn covers(q: &[(f64, f64); 4], c: (f64, f64), r: f64) -> bool {
    let inside = (0..4).all(|i| {
        let (a, b) = (q[i], q[(i + 1) % 4]);
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0) >= 0.0
    });
    let near = (0..4).any(|i| {
        let (a, b) = (q[i], q[(i + 1) % 4]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let t = (((c.0 - a.0) * dx + (c.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
        (c.0 - a.0 - t * dx).hypot(c.1 - a.1 - t * dy) < r - SLACK
    });
    inside || near
}

/// Every overlap of an SVG: two texts, or a text on a marker.
fn overlaps(path: &Path) -> Vec<String> {
    let (labels, markers) = labels_and_markers(path);
    let mut found = Vec::new();
    for (i, a) in labels.iter().enumerate() {
        for b in &labels[i + 1..] {
            if overlap(&a.corners, &b.corners) > SLACK {
                found.push(format!("{:?} on {:?}", a.text, b.text));
            }
        }
        for &(c, r) in &markers {
            if covers(&a.corners, c, r) {
                found.push(format!("{:?} on the marker at {c:?}", a.text));
            }
        }
    }
    found
}

/// The specs to build: every pulley config, the robot's passings that are pulley specs (not
/// searches), and range-120 and range-180 with their corners rounded.
fn designs(dir: &Path) -> Vec<PathBuf> {
    let mut paths = pulley_configs();
    let mut arm: Vec<PathBuf> = std::fs::read_dir(root().join("configs/arm3"))
        .expect("configs/arm3")
        .flatten()
        .map(|e| e.path())
        .filter(|p| std::fs::read_to_string(p).is_ok_and(|t| !t.contains("\nsearch:")))
        .collect();
    arm.sort();
    paths.extend(arm);
    for name in ["range-120", "range-180"] {
        let text =
            std::fs::read_to_string(root().join(format!("configs/{name}.yaml"))).expect("config");
        assert!(text.contains("round_corners: false"), "{name}");
        let text = text
            .replace("round_corners: false", "round_corners: true")
            .replacen(
                &format!("name: {name}"),
                &format!("name: {name}-rounded"),
                1,
            );
        let path = dir.join(format!("{name}-rounded.yaml"));
        std::fs::write(&path, text).expect("spec");
        paths.push(path);
    }
    paths
}

/// Builds every design into its own folder under `out` (drawing, shop drawing, DXF, cut SVG,
/// report); gives each design's output folder.
fn built(out: &Path) -> Vec<PathBuf> {
    let specs = designs(out);
    std::thread::scope(|scope| {
        let handles: Vec<_> = (specs.iter().enumerate())
            .map(|(k, spec)| {
                scope.spawn(move || {
                    let dir = out.join(format!("build-{k}"));
                    std::fs::create_dir(&dir).expect("folder");
                    let spec_arg = spec.to_str().expect("utf8");
                    let formats = "svg,shop,dxf,cut-svg,json";
                    let o = run_in(&dir, &["build", spec_arg, "-o", ".", "--format", formats]);
                    let code = o.status.code();
                    assert!(matches!(code, Some(0 | 1)), "{spec_arg}: {}", stderr(&o));
                    let stem = spec.file_stem().expect("stem").to_string_lossy();
                    dir.join(stem.as_ref())
                })
            })
            .collect();
        (handles.into_iter())
            .map(|h| h.join().expect("build thread"))
            .collect()
    })
}

/// The files of `folder` whose names end with `suffix`.
fn files_ending(folder: &Path, suffix: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(folder)
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    files.retain(|f| f.to_string_lossy().ends_with(suffix));
    files.sort();
    files
}

/// Every design's drawing and shop drawing: no text on another, none on a point marker.
#[test]
fn no_label_covers_another_or_a_marker() {
    let out = tempfile::tempdir().expect("tmp");
    let folders = built(out.path());
    let mut problems = Vec::new();
    let mut sheets = 0;
    for folder in &folders {
        let stem = folder
            .file_name()
            .expect("name")
            .to_string_lossy()
            .to_string();
        for file in [format!("{stem}.svg"), format!("{stem}-shop.svg")] {
            let path = folder.join(&file);
            if !path.exists() {
                continue;
            }
            sheets += 1;
            problems.extend(overlaps(&path).into_iter().map(|p| format!("{file}: {p}")));
        }
    }
    // Every config that passes writes both sheets; the failed ones none.
    assert!(sheets >= 2 * 12, "only {sheets} sheets written");
    assert!(
        problems.is_empty(),
        "{} overlaps:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// The test's own estimate finds the overlaps it is meant to find.
#[test]
fn the_overlap_estimate_rejects_overlaps() {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg"><style>.h2 { font-size: 3.5px; font-weight: bold; }</style>
<text class="h2" x="10" y="10">Arc AB</text><text x="15" y="10.5">|OA| = 12.000</text>
<text x="40" y="10" text-anchor="end">D</text><text x="60" y="10">C</text>
<text x="80" y="10" transform="rotate(90 80 10)">r_B = 27.900</text><circle class="point" cx="79" cy="15" r="0.5"/>
</svg>"#;
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("t.svg");
    std::fs::write(&path, svg).expect("write");
    let found = overlaps(&path);
    // "Arc AB" (bold 3.5 mm, about 14 mm) runs into "|OA|" at x = 15; the turned label covers
    // the marker 5 mm below its anchor; D and C are apart.
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(found[0].contains("Arc AB") && found[0].contains("|OA|"));
    assert!(found[1].contains("r_B") && found[1].contains("marker"));
}

/// The closed LWPOLYLINEs on CUT (flattened) and the TEXTs on ENGRAVE of a DXF.
fn dxf_plates(path: &Path) -> CutSheet {
    let d = dxf::Drawing::load_file(path).expect("readable DXF");
    let mut cuts = Vec::new();
    let mut texts = Vec::new();
    for e in d.entities() {
        match &e.specific {
            EntityType::LwPolyline(p) if e.common.layer == "CUT" => {
                let mut c = Contour::default();
                for v in &p.vertices {
                    c.push(Point2::new(v.x, v.y), v.bulge, ());
                }
                cuts.push(c.flatten(0.001).points);
            }
            EntityType::Text(t) if e.common.layer == "ENGRAVE" => {
                let at = t.second_alignment_point.clone();
                texts.push((Point2::new(at.x, at.y), t.text_height, t.value.clone()));
            }
            _ => {}
        }
    }
    (cuts, texts)
}

/// Whether the text box centred on `at` lies inside one of the `outlines`: all four corners in
/// the largest outline that holds its centre (the plate's outside, not a hole).
fn inside_a_plate(outlines: &[Vec<Point2>], at: Point2, height: f64, text: &str) -> bool {
    let w = 0.8 * height * text.chars().count() as f64;
    let (hw, hh) = (0.5 * w, 0.5 * height);
    let area = |p: &[Point2]| pulleygen::geom::signed_area(p).abs();
    let plate = (outlines.iter())
        .filter(|o| contains(o, at))
        .max_by(|a, b| area(a).total_cmp(&area(b)));
    plate.is_some_and(|o| {
        [(-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh)]
            .iter()
            .all(|&(dx, dy)| contains(o, Point2::new(at.x + dx, at.y + dy)))
    })
}

/// The cut SVG's red paths as polygons (arcs flattened) and its texts (centre, size, text).
fn cut_svg_plates(path: &Path) -> CutSheet {
    let text = std::fs::read_to_string(path).expect("svg");
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let num = |n: &roxmltree::Node, a: &str| n.attribute(a).and_then(|v| v.parse::<f64>().ok());
    let mut cuts = Vec::new();
    let mut texts = Vec::new();
    for n in doc.descendants() {
        if n.has_tag_name("path") && n.attribute("stroke") == Some("#FF0000") {
            cuts.push(path_polygon(n.attribute("d").expect("d")));
        }
        if n.has_tag_name("text") {
            let content: String = n
                .descendants()
                .filter(|d| d.is_text())
                .filter_map(|d| d.text())
                .collect();
            let at = Point2::new(num(&n, "x").expect("x"), num(&n, "y").expect("y"));
            let size = num(&n, "font-size").expect("font-size");
            texts.push((at, size, content.trim().to_string()));
        }
    }
    (cuts, texts)
}

/// An `M … L … A … Z` path as a polygon, its arcs flattened: an arc of radius r over the chord
/// c turns 2·asin(c / 2r) (the rest of the circle with the large-arc flag); y points down, so
/// sweep flag 1 (clockwise on the page) is a positive bulge in these coordinates.
fn path_polygon(d: &str) -> Vec<Point2> {
    let spaced: String = d
        .chars()
        .flat_map(|c| match c {
            'M' | 'L' | 'A' | 'Z' => vec![' ', c, ' '],
            _ => vec![c],
        })
        .collect();
    let tokens: Vec<&str> = spaced.split_whitespace().collect();
    let mut c = Contour::default();
    let mut k = 0;
    let f = |i: usize| tokens[i].parse::<f64>().expect("number");
    let mut current: Option<Point2> = None;
    while k < tokens.len() {
        match tokens[k] {
            "M" | "L" => {
                let p = Point2::new(f(k + 1), f(k + 2));
                c.push(p, 0.0, ());
                current = Some(p);
                k += 3;
            }
            "A" => {
                let (r, large, sweep) = (f(k + 1), f(k + 4), f(k + 5));
                let p = Point2::new(f(k + 6), f(k + 7));
                let from = current.expect("an arc after a point");
                let chord = (p - from).norm();
                let mut turn = 2.0 * (0.5 * chord / r).min(1.0).asin();
                if large == 1.0 {
                    turn = 2.0 * std::f64::consts::PI - turn;
                }
                let bulge = (0.25 * turn).tan() * if sweep == 1.0 { 1.0 } else { -1.0 };
                c.bulges.pop();
                c.bulges.push(bulge);
                c.push(p, 0.0, ());
                current = Some(p);
                k += 8;
            }
            _ => k += 1,
        }
    }
    // The last point repeats the first: the segment into it is the closing one.
    if c.points.len() > 1 && (c.points[0] - c.points[c.points.len() - 1]).norm() < 1e-6 {
        c.points.pop();
        c.bulges.pop();
        c.tags.pop();
    }
    c.flatten(0.001).points
}

/// Every engraved text of the DXF and of the cut SVG lies inside the plate it is on.
#[test]
fn engravings_lie_inside_their_plates() {
    let out = tempfile::tempdir().expect("tmp");
    let folders = built(out.path());
    let mut problems = Vec::new();
    let mut names = 0;
    for folder in &folders {
        for file in files_ending(folder, ".dxf") {
            let (cuts, texts) = dxf_plates(&file);
            for (at, h, t) in texts {
                names += usize::from(t.chars().count() > 1);
                if !inside_a_plate(&cuts, at, h, &t) {
                    problems.push(format!("{}: {t:?} at {at:?}", file.display()));
                }
            }
        }
        for file in files_ending(folder, "-cut.svg") {
            let (cuts, texts) = cut_svg_plates(&file);
            for (at, h, t) in texts {
                if !inside_a_plate(&cuts, at, h, &t) {
                    problems.push(format!("{}: {t:?} at {at:?}", file.display()));
                }
            }
        }
    }
    assert!(names >= 3 * 12, "only {names} plate names engraved");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
