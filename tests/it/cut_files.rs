//! The laser plates' bolt holes and the laser cut SVG: every hole clears every other cut edge
//! by the minimum wall (measured here from the plates' own contours), and `<name>-cut.svg`
//! is 1:1 in mm with closed paths whose bore measures the spec's diameter less the kerf.

use crate::common::*;
use crate::part_support::*;
use pulleygen::geom::{Contour, Point2, Vec2};
use pulleygen::model::{Bolts, PartParams};
use pulleygen::part::{self, Cut, LayerKind, MIN_BOLT_WALL, Plates};

/// Distance from `p` to the closed polygon `poly`'s edges.
fn to_polygon(p: Point2, poly: &[Point2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| to_segment(p, poly[i], poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

fn to_segment(p: Point2, a: Point2, b: Point2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// The edges a hole must clear on one plate, as polygons (holes as circles handled apart).
fn holes_and_edges(cuts: &[Cut]) -> (Vec<(Point2, f64)>, Vec<Vec<Point2>>) {
    let (mut holes, mut edges) = (Vec::new(), Vec::new());
    for (k, c) in cuts.iter().enumerate() {
        match c {
            // The first two cuts are the outside and the bore; the rest are bolt holes.
            Cut::Circle { center, radius } if k >= 2 => holes.push((*center, *radius)),
            Cut::Circle { center, radius } => {
                edges.push(Contour::circle(*center, *radius).flatten(1e-4).points)
            }
            Cut::Contour(contour) => edges.push(contour.flatten(1e-4).points),
        }
    }
    (holes, edges)
}

/// Checks every hole of `plates` against every cut edge and the other holes: the finished
/// wall (the gap between the cut paths less one kerf, each edge moved by half of it) is at
/// least the minimum; on the hub plate also against the set-screw hole's strip along −y.
fn check_walls(p: &part::Part, plates: &Plates) -> usize {
    let kerf = p.params.kerf;
    let mut holes_seen = 0;
    for plate in &plates.plates {
        let (holes, edges) = holes_and_edges(&plate.cut);
        holes_seen += holes.len();
        for (i, &(c, r)) in holes.iter().enumerate() {
            for e in &edges {
                let wall = to_polygon(c, e) - r - kerf;
                assert!(
                    wall >= MIN_BOLT_WALL - 1e-3,
                    "{}: hole at ({:.3}, {:.3}) leaves {wall:.4} mm to an edge of {} points",
                    plate.name,
                    c.x,
                    c.y,
                    e.len()
                );
            }
            for &(c2, r2) in &holes[i + 1..] {
                let wall = (c2 - c).norm() - r - r2 - kerf;
                assert!(
                    wall >= MIN_BOLT_WALL - 1e-9,
                    "{}: holes {wall:.4} mm apart",
                    plate.name
                );
            }
            if plate.kind == LayerKind::Hub {
                if let Some(s) = p.set_screw {
                    let o = plate.center;
                    let end = o + Vec2::new(0.0, -0.5 * p.hub.outside_diameter());
                    let wall = to_segment(c, o, end) - 0.5 * s.diameter - r - kerf;
                    assert!(wall >= MIN_BOLT_WALL - 1e-9, "set screw wall {wall:.4} mm");
                }
            }
        }
        // Without the hub plate in the pattern, the holes stay clear of the hub's outside.
        if plate.kind != LayerKind::Hub && !plates.bolts.as_ref().is_some_and(|b| b.through_hub) {
            let hub = p
                .hub_contour
                .translated(plate.center.coords)
                .flatten(1e-4)
                .points;
            for &(c, r) in &holes {
                assert!((c - plate.center).norm() > 0.5 * p.hub.outside_diameter());
                assert!(to_polygon(c, &hub) - r - 0.5 * kerf >= MIN_BOLT_WALL - 1e-9);
            }
        }
    }
    holes_seen
}

#[test]
fn bolt_holes_clear_every_cut_by_the_minimum_wall() {
    for (teeth, kerf, through_hub) in [(20, 0.0, false), (20, 0.15, false), (40, 0.2, true)] {
        let params = PartParams {
            hub_teeth: teeth,
            kerf,
            ..PartParams::default()
        };
        let p = paper_part(450, &params);
        let plates = part::plates(&p, "t").expect("plates");
        let pattern = plates.bolts.clone().expect("the default pattern fits");
        assert_eq!(pattern.through_hub, through_hub, "{teeth} teeth");
        let plates_with_holes = if through_hub { 4 } else { 3 };
        assert_eq!(check_walls(&p, &plates), 3 * plates_with_holes);
        // The same positions about O on every plate that carries them.
        for plate in &plates.plates {
            let (holes, _) = holes_and_edges(&plate.cut);
            for (h, c) in holes.iter().zip(&pattern.centers) {
                assert_near!((h.0 - plate.center - c.coords).norm(), 0.0, 1e-12);
                assert_near!(h.1, 0.5 * 3.2 - 0.5 * kerf, 1e-12);
            }
        }
    }
}

#[test]
fn bolts_none_leaves_only_outside_and_bore() {
    let p = paper_part(
        90,
        &PartParams {
            bolts: None,
            ..PartParams::default()
        },
    );
    let plates = part::plates(&p, "t").expect("plates");
    assert!(plates.bolts.is_none());
    assert!(plates.plates.iter().all(|pl| pl.cut.len() == 2));
    let given = PartParams {
        bolts: Some(Bolts {
            count: 4,
            diameter: 2.5,
            circle: Some(10.0),
            required: true,
        }),
        ..PartParams::default()
    };
    let p = paper_part(90, &given);
    let plates = part::plates(&p, "t").expect("plates");
    assert_eq!(plates.bolts.as_ref().map(|b| b.circle), Some(10.0));
    assert_eq!(check_walls(&p, &plates), 4 * 3);
}

/// `(width, height)` in mm and the viewBox of the SVG's root, and every path's d.
fn parse_cut_svg(text: &str) -> ((f64, f64), [f64; 4], Vec<String>) {
    let mut size = (0.0, 0.0);
    let mut view = [0.0; 4];
    let mut paths = Vec::new();
    for event in svg::read(text).expect("parses") {
        if let svg::parser::Event::Tag(name, kind, attrs) = event {
            let get = |k: &str| attrs.get(k).map(|v| v.to_string()).unwrap_or_default();
            if name == "svg" && kind != svg::node::element::tag::Type::End {
                let mm = |k: &str| {
                    let v = get(k);
                    assert!(v.ends_with("mm"), "{k} = {v}");
                    v.trim_end_matches("mm").parse::<f64>().expect("number")
                };
                size = (mm("width"), mm("height"));
                let vb: Vec<f64> = get("viewBox")
                    .split_whitespace()
                    .map(|v| v.parse().expect("number"))
                    .collect();
                view = [vb[0], vb[1], vb[2], vb[3]];
            }
            if name == "path" {
                assert_eq!(get("fill"), "none");
                assert!(["#FF0000", "#0000FF"].contains(&get("stroke").as_str()));
                paths.push(get("d"));
            }
        }
    }
    (size, view, paths)
}

#[test]
fn cut_svg_is_one_to_one_in_mm_with_closed_paths_and_the_bore_measures_right() {
    let tmp = tempfile::tempdir().expect("tmp");
    let config = root().join("configs/laser-kerf.yaml");
    let o = run_in(
        tmp.path(),
        &[
            "build",
            config.to_str().expect("utf8"),
            "-o",
            ".",
            "--format",
            "cut-svg",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text =
        std::fs::read_to_string(tmp.path().join("laser-kerf/laser-kerf-cut.svg")).expect("cut svg");
    let (size, view, paths) = parse_cut_svg(&text);
    assert_eq!(view[..2], [0.0, 0.0]);
    assert_near!(view[2], size.0, 1e-9);
    assert_near!(view[3], size.1, 1e-9);
    // Cut contours are closed single paths: one move, ending in Z.
    let cuts: Vec<&String> = paths.iter().filter(|d| d.ends_with('Z')).collect();
    for d in &cuts {
        assert_eq!(d.matches('M').count(), 1, "{d}");
    }
    // configs/laser-kerf.yaml: a round 5.0 mm bore, no fit clearance, kerf 0.15 mm: the cut
    // path runs 0.075 mm inside the bore, a circle of diameter 5.0 − 0.15 = 4.85 mm, drawn as
    // two half arcs from the rightmost point to the leftmost and back.
    let r = 0.5 * (5.0 - 0.15);
    let bores: Vec<&&String> = cuts
        .iter()
        .filter(|d| d.contains(&format!("A{r:.6} {r:.6} 0 0 0")))
        .collect();
    assert_eq!(bores.len(), 4, "one bore per plate");
    for d in bores {
        let nums: Vec<f64> = d
            .split(|c: char| c.is_whitespace() || c.is_ascii_alphabetic())
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().expect("number"))
            .collect();
        // M x0 y0 A r r 0 0 0 x1 y1 …: the two ends of the first half arc are a diameter apart.
        let (p0, p1) = ((nums[0], nums[1]), (nums[7], nums[8]));
        assert_near!(
            ((p1.0 - p0.0).powi(2) + (p1.1 - p0.1).powi(2)).sqrt(),
            2.0 * r,
            1e-6
        );
    }
}

#[test]
fn bolts_none_in_a_spec_leaves_the_holes_out() {
    let tmp = tempfile::tempdir().expect("tmp");
    let spec = optimal_with("solver:\n", "part:\n  plates: {bolts: none}\nsolver:\n");
    let path = tmp.path().join("none.yaml");
    std::fs::write(&path, spec).expect("spec");
    let o = run_in(
        tmp.path(),
        &[
            "build",
            path.to_str().expect("utf8"),
            "-o",
            ".",
            "--format",
            "dxf",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let dxf = std::fs::read_to_string(tmp.path().join("optimal/optimal.dxf")).expect("dxf");
    // configs/optimal.yaml has a D-flat bore (a polyline): its only CIRCLEs are bolt holes.
    assert!(!dxf.contains("\r\nCIRCLE\r\n"), "no bolt holes");
    let golden = std::fs::read_to_string(root().join("tests/golden/optimal/optimal.dxf"))
        .expect("golden dxf");
    assert_eq!(golden.matches("\r\nCIRCLE\r\n").count(), 9);
}
