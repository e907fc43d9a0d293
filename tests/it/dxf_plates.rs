//! The DXF plates: R2000, millimetres, closed contours on CUT, engravings on ENGRAVE, true
//! arcs as bulges, chords within the tolerance, kerf compensation, layout and determinism.

use crate::common::assert_near;
use crate::part_support::*;
use dxf::Drawing;
use dxf::entities::EntityType;
use dxf::enums::{AcadVersion, Units};
use pulleygen::geom::{Contour, Point2, Segment, Trace};
use pulleygen::model::PartParams;
use pulleygen::part::{self, Arc, Cut, Engrave, Plates};

fn sheet(params: &PartParams) -> (pulleygen::part::Part, Plates, Vec<u8>) {
    let part = paper_part(450, params);
    let plates = part::plates(&part, "optimal").expect("plates");
    let mut bytes = Vec::new();
    pulleygen::export::dxf::write(&plates, &mut bytes).expect("dxf");
    (part, plates, bytes)
}

fn load(bytes: &[u8]) -> Drawing {
    Drawing::load(&mut std::io::Cursor::new(bytes)).expect("readable DXF")
}

/// The closed LWPOLYLINEs of a drawing as contours, with their layer.
fn polylines(d: &Drawing) -> Vec<(String, Contour)> {
    d.entities()
        .filter_map(|e| match &e.specific {
            EntityType::LwPolyline(p) => {
                assert!(p.is_closed(), "open LWPOLYLINE");
                let mut c = Contour::default();
                for v in &p.vertices {
                    c.push(Point2::new(v.x, v.y), v.bulge, ());
                }
                Some((e.common.layer.clone(), c))
            }
            _ => None,
        })
        .collect()
}

#[test]
fn r2000_millimetres_layers_and_closed_contours() {
    let (_, plates, bytes) = sheet(&PartParams::default());
    let d = load(&bytes);
    assert_eq!(d.header.version, AcadVersion::R2000);
    assert_eq!(d.header.default_drawing_units, Units::Millimeters);
    let text = String::from_utf8(bytes.clone()).expect("ascii");
    assert!(
        text.contains("$INSUNITS\r\n 70\r\n     4\r\n"),
        "no $INSUNITS = 4"
    );
    // One line ending throughout (the crate writes CRLF).
    assert_eq!(text.matches('\n').count(), text.matches("\r\n").count());
    let layers: Vec<String> = d.layers().map(|l| l.name.clone()).collect();
    assert!(layers.contains(&"CUT".to_string()) && layers.contains(&"ENGRAVE".to_string()));
    let mut counts = std::collections::BTreeMap::new();
    for e in d.entities() {
        let kind = match &e.specific {
            EntityType::LwPolyline(_) => "LWPOLYLINE",
            EntityType::Circle(_) => "CIRCLE",
            EntityType::Line(_) => "LINE",
            EntityType::Text(_) => "TEXT",
            other => panic!("unexpected entity {other:?}"),
        };
        *counts.entry((kind, e.common.layer.clone())).or_insert(0) += 1;
    }
    // Four plates, each an outside contour and a D-flat bore.
    assert_eq!(counts[&("LWPOLYLINE", "CUT".to_string())], 8);
    assert!(counts.keys().all(|(k, layer)| match *k {
        "LWPOLYLINE" | "CIRCLE" => layer == "CUT",
        _ => layer == "ENGRAVE",
    }));
    // Every contour as written is the plate's with its chords fitted, vertex for vertex, with
    // no zero-length segment.
    let written = polylines(&d);
    let expected: Vec<Contour> = plates
        .plates
        .iter()
        .flat_map(|p| p.cut.iter())
        .filter_map(|c| match c {
            Cut::Contour(c) => Some(pulleygen::export::arcs::written(c, plates.arc_fit)),
            Cut::Circle { .. } => None,
        })
        .collect();
    assert_eq!(written.len(), expected.len());
    for ((_, got), want) in written.iter().zip(expected) {
        assert_eq!(got.len(), want.len());
        for (a, b) in got.points.iter().zip(&want.points) {
            assert!((a - b).norm() < 1e-9);
        }
        for (a, b) in got.bulges.iter().zip(&want.bulges) {
            assert!((a - b).abs() < 1e-12);
        }
        for s in got.segments() {
            assert!(s.chord() > 1e-6, "zero-length segment");
        }
        assert!(got.area() > 0.0, "contours run counter-clockwise");
    }
}

#[test]
fn true_arcs_are_bulges_and_chords_stay_within_tolerance() {
    let params = PartParams::default();
    let (part, plates, _) = sheet(&params);
    // The hub is arcs only; the flange has Arc CD's offset and the round joins at B, C and D
    // (A turns by 6.5°, where the mitre stays within the tolerance); the core has Arc CD's
    // offset.
    let outside = |k: usize| match &plates.plates[k].cut[0] {
        Cut::Contour(c) => c.clone(),
        Cut::Circle { .. } => panic!("outside is a contour"),
    };
    let arcs = |c: &Contour<Trace>| c.bulges.iter().filter(|&&b| b != 0.0).count();
    assert_eq!(arcs(&outside(0)), outside(0).len());
    assert_eq!(arcs(&outside(1)), 4, "flange arcs");
    assert!(arcs(&outside(2)) >= 1);
    // Distance from the pitch outline of points all along the cut contours (vertices, chord
    // midpoints and arc midpoints): the offset distance within the chord tolerance.
    let pitch = part.pitch.flatten(1e-4).points;
    let tol = params.chord_tolerance;
    for (k, want) in [(1, params.flange_height), (2, params.cable_radius())] {
        let c = outside(k).translated(-plates.plates[k].center.coords);
        let mut worst: f64 = 0.0;
        for s in c.segments() {
            let mids = match s {
                Segment::Line { start, end } => vec![start, start + (end - start) * 0.5],
                Segment::Arc(a) => vec![a.start, a.point_at(0.5)],
            };
            for q in mids {
                worst = worst.max((distance_to(q, &pitch) - want).abs());
            }
        }
        assert!(worst <= tol, "plate {k}: {worst:.6} mm off the offset");
    }
}

fn distance_to(q: Point2, poly: &[Point2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let ab = b - a;
            let t = ((q - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            (q - (a + ab * t)).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn kerf_moves_outside_contours_out_and_holes_in() {
    let round = PartParams {
        bore_d_flat: None,
        ..PartParams::default()
    };
    let kerfed = PartParams { kerf: 0.2, ..round };
    let (_, plain, _) = sheet(&round);
    let (_, cut, bytes) = sheet(&kerfed);
    let d = load(&bytes);
    let circles: Vec<f64> = d
        .entities()
        .filter_map(|e| match &e.specific {
            EntityType::Circle(c) => Some(c.radius),
            _ => None,
        })
        .collect();
    // Four round bores and the default bolt pattern's 3 holes on each pulley plate, all CIRCLEs
    // made smaller by half the kerf.
    let (bores, bolts): (Vec<f64>, Vec<f64>) = circles.iter().partition(|&&r| r > 2.0);
    assert_eq!(bores.len(), 4, "round bores are CIRCLEs");
    for r in bores {
        assert_near!(r, 2.55 - 0.1, 1e-12);
    }
    assert_eq!(bolts.len(), 9, "bolt holes are CIRCLEs");
    for r in bolts {
        assert_near!(r, 1.6 - 0.1, 1e-12);
    }
    for (a, b) in plain.plates.iter().zip(&cut.plates) {
        let (Cut::Contour(a), Cut::Contour(b)) = (&a.cut[0], &b.cut[0]) else {
            panic!("outside contours")
        };
        // Growing a convex-ish contour by 0.1 adds about perimeter × 0.1.
        let perimeter: f64 = a.segments().map(|s| seg_length(&s)).sum();
        let added = b.area() - a.area();
        assert!(
            (added - perimeter * 0.1).abs() < 0.05 * perimeter * 0.1 + 0.04,
            "added {added} for perimeter {perimeter}"
        );
    }
}

fn seg_length(s: &Segment) -> f64 {
    match s {
        Segment::Line { .. } => s.chord(),
        Segment::Arc(Arc { radius, sweep, .. }) => radius * sweep.abs(),
    }
}

#[test]
fn plates_are_apart_and_engravings_clear_the_cuts() {
    let (_, plates, _) = sheet(&PartParams::default());
    let tol = 0.005;
    let mut previous_right = f64::NEG_INFINITY;
    for p in &plates.plates {
        let Cut::Contour(outside) = &p.cut[0] else {
            panic!("outside is a contour")
        };
        let poly = outside.flatten(tol).points;
        let bore = match &p.cut[1] {
            Cut::Contour(c) => c.flatten(tol).points,
            Cut::Circle { .. } => panic!("D-flat bore"),
        };
        let left = poly.iter().map(|q| q.x).fold(f64::INFINITY, f64::min);
        let right = poly.iter().map(|q| q.x).fold(f64::NEG_INFINITY, f64::max);
        assert!(left >= previous_right + 5.0 - 1e-9, "{} overlaps", p.name);
        previous_right = right;
        // The bore lies inside the outside contour.
        assert!(bore.iter().all(|q| inside(*q, &poly)));
        for e in &p.engrave {
            match e {
                Engrave::Line { start, end } => {
                    for q in [*start, *end, start + (end - start) * 0.5] {
                        assert!(inside(q, &poly) && !inside(q, &bore), "{}: tick", p.name);
                        assert!(distance_to(q, &poly) > 0.3 && distance_to(q, &bore) > 0.3);
                    }
                }
                Engrave::Text { at, height, text } => {
                    // Every text lies inside its plate, clear of the bore.
                    let half_width = 0.4 * height * text.chars().count() as f64;
                    let corners =
                        [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(sx, sy)| {
                            Point2::new(at.x + sx * half_width, at.y + sy * 0.5 * height)
                        });
                    assert!(
                        corners
                            .iter()
                            .all(|c| inside(*c, &poly) && !inside(*c, &bore)),
                        "{}: {text}",
                        p.name
                    );
                }
            }
        }
    }
}

/// Even-odd point in polygon.
fn inside(q: Point2, poly: &[Point2]) -> bool {
    let n = poly.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            c = !c;
        }
    }
    c
}

#[test]
fn same_plates_same_bytes() {
    let (_, _, a) = sheet(&PartParams::default());
    let (_, _, b) = sheet(&PartParams::default());
    assert_eq!(a, b);
    let text = String::from_utf8(a).expect("ascii");
    assert!(
        text.contains("$TDCREATE\r\n 40\r\n2451545.0000"),
        "fixed creation date"
    );
}

/// The written contours of a DXF that are not the hub's or a bore's: the profile plates'
/// outsides (flange, core, flange).
fn profile_outsides(d: &Drawing) -> Vec<Contour> {
    let all = polylines(d);
    // Each plate writes its outside then its D-bore; the hub plate comes first.
    all.into_iter()
        .map(|(_, c)| c)
        .enumerate()
        .filter(|(i, _)| i % 2 == 0 && *i > 0)
        .map(|(_, c)| c)
        .collect()
}

fn flat_distance(a: &Contour, b: &Contour) -> f64 {
    let (pa, pb) = (a.flatten(1e-6).points, b.flatten(1e-6).points);
    let one = |x: &[Point2], y: &[Point2]| {
        let n = x.len();
        (0..n)
            .flat_map(|i| [x[i], x[i] + (x[(i + 1) % n] - x[i]) * 0.5])
            .map(|q| distance_to(q, y))
            .fold(0.0, f64::max)
    };
    one(&pa, &pb).max(one(&pb, &pa))
}

/// configs/optimal.yaml's plates: with `curves: arcs` (the default) the profile contours are a
/// few dozen arcs instead of ~900 chords each, within the chord tolerance of the chord form by
/// an independent measure (both flattened to 1e-6 mm), and the file's header comment states a
/// deviation that agrees with it; `curves: polylines` writes the plates' chords as they are.
#[test]
fn profile_contours_are_arcs_within_the_tolerance_of_the_chords() {
    let arcs_params = PartParams::default();
    let chord_params = PartParams {
        curves: pulleygen::model::Curves::Polylines,
        ..PartParams::default()
    };
    let (_, _, arc_bytes) = sheet(&arcs_params);
    let (_, chord_plates, chord_bytes) = sheet(&chord_params);
    let (arcs, chords) = (load(&arc_bytes), load(&chord_bytes));
    let (fitted, exact) = (profile_outsides(&arcs), profile_outsides(&chords));
    assert_eq!(fitted.len(), 3);
    let vertices = |cs: &[Contour]| cs.iter().map(Contour::len).sum::<usize>();
    let (before, after) = (vertices(&exact), vertices(&fitted));
    assert!(before > 2500 && after < 150, "{before} → {after} vertices");
    let tol = arcs_params.chord_tolerance;
    let measured = fitted
        .iter()
        .zip(&exact)
        .map(|(a, b)| flat_distance(a, b))
        .fold(0.0, f64::max);
    assert!(measured <= tol, "{measured} mm from the chords");
    let text = String::from_utf8(arc_bytes).expect("ascii");
    let stated: f64 = text
        .split("largest deviation from the chords ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.parse().ok())
        .expect("the header comment states the deviation");
    assert!(stated <= tol, "stated {stated}");
    assert!(
        (stated - measured).abs() <= 2e-5,
        "stated {stated}, measured {measured}"
    );
    assert!(
        text.starts_with("999\r\nprofile curves as arcs: "),
        "{}",
        &text[..80]
    );
    // The hub and the bores are the same entities either way.
    let (all_arcs, all_chords) = (polylines(&arcs), polylines(&chords));
    for i in [0, 1, 3, 5, 7] {
        assert_eq!(all_arcs[i], all_chords[i], "contour {i}");
    }
    // The chord form is the plates' contours as they are.
    let plate_outside = |k: usize| match &chord_plates.plates[k].cut[0] {
        Cut::Contour(c) => c.untagged(),
        Cut::Circle { .. } => panic!("outside is a contour"),
    };
    for (k, c) in exact.iter().enumerate() {
        assert_eq!(c.len(), plate_outside(k + 1).len());
    }
    let chord_text = String::from_utf8(chord_bytes).expect("ascii");
    assert!(chord_text.starts_with("999\r\nprofile curves as chords"));
}
