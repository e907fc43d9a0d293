//! Writes a `Spec` back as a complete pulley spec file (format version 1).
//!
//! Takes a validated `Spec`; gives YAML that `spec::parse` turns into the same `Spec`: every
//! key is written, numbers in Rust's shortest round-trip form, the joint range in degrees
//! rounded to 1e−9 when that gives back the same radians. Used for the search's `best.yaml`
//! and `refined.yaml`.
//!
//! Written by hand rather than through a `Serialize` mirror and serde-saphyr's serializer,
//! because that serializer does not give these bytes (measured with serde-saphyr 3.0 on the
//! search's best.yaml): it writes every whole number as a float (`range_deg: 90.0`,
//! `f: [-45.0, 2.0]` where the file has `90` and `[-45, 2]`); it drops a `Commented` comment on a
//! flow mapping (`e: {y: -20}             # x = arc_bc.l_oc` loses its comment) and puts a scalar's
//! comment one space after it, with no option for the column; without `yaml_12` it quotes the
//! key `y` (`{"y": -20.0}`). The round-trip tests below load the text back and compare the
//! `Spec`: a value written wrong, or left out where the test's value differs from the default,
//! fails them.

use super::Spec;
use crate::geom::format::norm_zero;
use crate::model::{Curves, FirstConvexityPoint, Orientation, Unsolvable};
use std::fmt::Write as _;

/// `part.plates.bolts` as written, `None` for the default (left out, as in files without it).
fn bolts_line(bolts: Option<crate::model::Bolts>) -> Option<String> {
    match bolts {
        None => Some("none".to_string()),
        Some(b) if b == crate::model::Bolts::DEFAULT => None,
        Some(b) => Some(format!(
            "{{count: {}, diameter: {}{}}}",
            b.count,
            num(b.diameter),
            b.circle
                .map_or(String::new(), |r| format!(", circle: {}", num(r)))
        )),
    }
}

/// The spec as YAML; `comment` lines (without `#`) go at the top.
pub fn to_yaml(spec: &Spec, comment: &str) -> String {
    let mut s = String::new();
    for line in comment.lines() {
        let _ = writeln!(s, "# {line}");
    }
    let d = &spec.design;
    let p = &spec.part;
    let _ = writeln!(s, "pulleygen: {}", super::FORMAT_VERSION);
    let _ = writeln!(s, "name: \"{}\"", escape(&spec.name));
    s.push_str("joint:\n");
    let _ = writeln!(
        s,
        "  range_deg: {}",
        num(crate::geom::format::degrees(d.range))
    );
    let _ = writeln!(s, "  pulley_radius: {}", num(d.r1));
    let _ = writeln!(
        s,
        "  upper_pulley_radius: {}",
        num(spec.upper_pulley_radius)
    );
    if d.home != 0.0 {
        let _ = writeln!(
            s,
            "  home_deg: {}",
            num(crate::geom::format::degrees(d.home))
        );
    }
    if d.ratio != 1.0 {
        let teeth = (d.ratio * p.hub_teeth as f64).round();
        let _ = writeln!(
            s,
            "  belt: {{joint_teeth: {teeth}}}   # k = joint teeth / hub teeth"
        );
    }
    s.push_str("pins:\n");
    let _ = writeln!(s, "  f: {}", pin_text(d.f, d.guides.f.as_ref(), true));
    if spec.e_x_given || d.guides.e.is_some() {
        let _ = writeln!(
            s,
            "  e: {}",
            pin_text(d.e, d.guides.e.as_ref(), spec.e_x_given)
        );
    } else {
        let _ = writeln!(
            s,
            "  e: {{y: {}}}             # x = arc_bc.l_oc",
            num(d.e.y)
        );
    }
    s.push_str("arc_bc:\n");
    let _ = writeln!(s, "  l_oc: {}", num(d.l_oc));
    let _ = writeln!(s, "  dc: {}", num(d.dc));
    if d.span != std::f64::consts::FRAC_PI_2 {
        let _ = writeln!(
            s,
            "  span_deg: {}",
            num(crate::geom::format::degrees(d.span))
        );
    }
    s.push_str("solver:\n");
    let _ = writeln!(s, "  method: {}", spec.solver.method.name());
    let _ = writeln!(s, "  steps: {}", spec.solver.steps);
    let fcp = match spec.solver.first_convexity_point {
        FirstConvexityPoint::Arc2 => "arc2",
        FirstConvexityPoint::Arc1 => "arc1",
        FirstConvexityPoint::None => "none",
    };
    let _ = writeln!(s, "  first_convexity_point: {fcp}");
    let unsolvable = match spec.solver.unsolvable {
        Unsolvable::Clamp => "clamp",
        Unsolvable::Fail => "fail",
    };
    let _ = writeln!(s, "  unsolvable: {unsolvable}");
    if spec.solver.margin != 0.0 {
        let _ = writeln!(s, "  margin_deg: {}", num(spec.solver.margin.to_degrees()));
    }
    s.push_str("part:\n");
    let _ = writeln!(
        s,
        "  cable: {{diameter: {}, min_bend_radius: {}, friction: {}}}",
        num(p.cable_diameter),
        num(p.cable_min_bend_radius),
        num(p.cable_friction)
    );
    let _ = writeln!(s, "  clearance: {}", num(p.clearance));
    let _ = writeln!(s, "  groove: {{width: {}}}", num(p.groove_width));
    let _ = writeln!(
        s,
        "  flange: {{height: {}, thickness: {}}}",
        num(p.flange_height),
        num(p.flange_thickness)
    );
    let _ = writeln!(
        s,
        "  bore: {{diameter: {}, fit_clearance: {}, d_flat: {}}}",
        num(p.bore_diameter),
        num(p.bore_fit_clearance),
        optional(p.bore_d_flat)
    );
    let _ = match p.hub_plain {
        None => writeln!(
            s,
            "  hub: {{teeth: {}, width: {}, tooth_allowance: {}, set_screw: {}}}",
            p.hub_teeth,
            num(p.hub_width),
            num(p.hub_tooth_allowance),
            optional(p.set_screw_diameter)
        ),
        Some(d) => writeln!(
            s,
            "  hub: {{kind: plain, outside_diameter: {}, width: {}, set_screw: {}}}",
            num(d),
            num(p.hub_width),
            optional(p.set_screw_diameter)
        ),
    };
    let _ = writeln!(
        s,
        "  export: {{chord_tolerance: {}, kerf: {}, curves: {}}}",
        num(p.chord_tolerance),
        num(p.kerf),
        match p.curves {
            Curves::Arcs => "arcs",
            Curves::Polylines => "polylines",
        }
    );
    let _ = writeln!(s, "  round_corners: {}", p.round_corners);
    let _ = writeln!(
        s,
        "  print: {{orientation: {}, groove_flank_deg: {}}}",
        match p.print.orientation {
            Orientation::Print => "print",
            Orientation::Design => "design",
        },
        num(p.print.groove_flank.to_degrees())
    );
    if let Some(plates) = bolts_line(p.bolts) {
        let _ = writeln!(s, "  plates: {{bolts: {plates}}}");
    }
    let t = &spec.tolerances;
    let _ = writeln!(
        s,
        "tolerances: {{pins: {}, outline: {}, pulley_radius: {}, phase_deg: {}, belt_slack: {}, \
         cable_diameter: {}, samples: {}, seed: {}}}",
        num(t.pins),
        num(t.outline),
        num(t.pulley_radius),
        num(t.phase.to_degrees()),
        num(t.belt_slack),
        num(t.cable_diameter),
        t.samples,
        t.seed
    );
    if let Some(partner) = &spec.partner {
        s.push_str("partner:\n  pins:\n");
        let _ = writeln!(
            s,
            "    f: {}",
            pin_text(partner.f, partner.guides.f.as_ref(), true)
        );
        let _ = writeln!(
            s,
            "    e: {}",
            pin_text(partner.e, partner.guides.e.as_ref(), true)
        );
    }
    s
}

/// A pin: `[x, y]` for a point; for a round guide `{at: [x, y], …}` (or `{y: …, …}` when x is
/// arc_bc.l_oc, `at_given` false).
fn pin_text(
    at: crate::geom::Point2,
    guide: Option<&crate::model::guide::Guide>,
    at_given: bool,
) -> String {
    let Some(g) = guide else {
        return format!("[{}, {}]", num(at.x), num(at.y));
    };
    let position = if at_given {
        format!("at: [{}, {}]", num(at.x), num(at.y))
    } else {
        format!("y: {}", num(at.y))
    };
    format!(
        "{{{position}, diameter: {}, wrap: {}, travel_deg: {}}}",
        num(g.diameter),
        g.sense.word(),
        num(g.travel.to_degrees())
    )
}

/// Shortest form that reads back as the same f64 (−0 as 0).
fn num(v: f64) -> String {
    format!("{}", norm_zero(v))
}

/// A size that may be absent, written 0 for none. The loader reads 0 and `null` alike as none
/// (`RawBore::d_flat`, `RawHub::set_screw`); only leaving the key out gives the default.
fn optional(v: Option<f64>) -> String {
    v.map_or_else(|| "0".to_string(), num)
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point2;
    use crate::model::{Design, PartParams, SolverOptions};
    use std::path::Path;

    fn round_trip(spec: &Spec) {
        let text = to_yaml(spec, "a comment\nover two lines");
        let back = crate::spec::parse(&text, Path::new("emitted.yaml"))
            .unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(&back, spec, "\n{text}");
    }

    #[test]
    fn the_paper_optimum_round_trips() {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/configs/optimal.yaml"))
                .expect("configs/optimal.yaml");
        let spec = crate::spec::parse(&text, Path::new("optimal.yaml")).expect("valid");
        round_trip(&spec);
    }

    #[test]
    fn every_value_round_trips() {
        let spec = Spec {
            name: "odd.name-1".into(),
            design: Design {
                range: 120f64.to_radians(),
                r1: 12.345678901234567,
                ratio: 30.0 / 24.0,
                home: (-37.5f64).to_radians(),
                span: std::f64::consts::FRAC_PI_2,
                f: Point2::new(-51.123456789, 0.1 + 0.2),
                e: Point2::new(33.3, -17.25),
                l_oc: 33.0 + 1.0 / 3.0,
                dc: -0.0812345,
                guides: crate::model::guide::Guides::POINTS,
            },
            e_x_given: true,
            solver: SolverOptions {
                steps: 123,
                first_convexity_point: FirstConvexityPoint::Arc1,
                unsolvable: Unsolvable::Fail,
                ..SolverOptions::default()
            },
            upper_pulley_radius: 17.5,
            part: PartParams {
                cable_diameter: 0.8,
                bore_d_flat: None,
                set_screw_diameter: None,
                hub_teeth: 24,
                kerf: 0.15,
                curves: Curves::Polylines,
                round_corners: true,
                cable_friction: 0.2,
                print: crate::model::PrintParams {
                    orientation: Orientation::Design,
                    groove_flank: 30f64.to_radians(),
                },
                ..PartParams::default()
            },
            // The default slack on this 24-tooth hub: the angle is the slack over its pitch
            // radius.
            tolerances: crate::model::Tolerances {
                backlash: crate::model::DEFAULT_BELT_SLACK / crate::model::gt2::pitch_radius(24),
                ..Default::default()
            },
            partner: None,
        };
        round_trip(&spec);
        round_trip(&Spec {
            e_x_given: false,
            design: Design {
                e: Point2::new(33.0 + 1.0 / 3.0, -17.25),
                ..spec.design
            },
            solver: SolverOptions {
                first_convexity_point: FirstConvexityPoint::None,
                ..spec.solver
            },
            ..spec.clone()
        });
        round_trip(&Spec {
            design: Design {
                span: 115f64.to_radians(),
                ..spec.design
            },
            solver: SolverOptions {
                method: crate::model::Method::Envelope,
                margin: 1f64.to_radians(),
                ..SolverOptions::default()
            },
            ..spec.clone()
        });
        for bolts in [
            None,
            Some(crate::model::Bolts {
                count: 4,
                diameter: 2.5,
                circle: Some(10.5),
                required: true,
            }),
        ] {
            round_trip(&Spec {
                part: PartParams { bolts, ..spec.part },
                ..spec.clone()
            });
        }
        round_trip(&Spec {
            partner: Some(crate::model::Partner {
                f: Point2::new(40.5, 3.25),
                e: Point2::new(-30.0, -22.0),
                guides: crate::model::guide::Guides::POINTS,
            }),
            ..spec.clone()
        });
    }

    #[test]
    fn range_degrees_print_cleanly() {
        assert_eq!(crate::geom::format::degrees(120f64.to_radians()), 120.0);
        assert_eq!(
            crate::geom::format::degrees(std::f64::consts::FRAC_PI_2),
            90.0
        );
    }
}
