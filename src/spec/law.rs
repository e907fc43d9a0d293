//! A spool spec (a file with a top-level `law:`): `RawSpoolSpec` → `SpoolSpec`, every bad value
//! reported with its key and location.
//!
//! Takes the file's text; gives the spool pulley's law (`model::law::SpoolLaw`: range, torque
//! target, spring, guide S, core radius, steps) with degrees turned into radians, or every
//! problem at once. docs/laws.md lists the keys.

use super::checker::{Allowed, Checker, Rule};
use super::error::SpecError;
use super::pin;
use super::raw::{Num, RawPart, RawPin};
use super::yaml::parse_yaml;
use crate::geom::Pchip;
use crate::model::PartParams;
use crate::model::law::{GuideS, SpoolLaw, Spring, Target};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::path::Path;

/// Most turn a spool takes: one layer of wraps, with room to spare before the cable meets its
/// own wraps.
pub const MAX_SPOOL_RANGE_DEG: f64 = 300.0;

/// The anchor hole's diameter when `law.anchor.hole_diameter` is not given, in cable
/// diameters: room for a crimped stop on the cable's end.
pub const ANCHOR_HOLE_PER_CABLE: f64 = 2.5;

/// Steps when `law.steps` is not given.
const DEFAULT_STEPS: i64 = 360;

/// A validated spool spec.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoolSpec {
    /// Names the output folder.
    pub name: String,
    /// The law.
    pub law: SpoolLaw,
    /// The cable's diameter (mm): a round S's wrap radius is (diameter + cable) / 2.
    pub cable_diameter: f64,
    /// Largest torque error the check passes, % of the target's peak.
    pub max_torque_error_percent: f64,
    /// The part (`part:`, the pulley spec's keys; its cable is `law.cable_diameter`).
    pub part: PartParams,
    /// Diameter of the cable-end hole at the anchor (`law.anchor.hole_diameter`, mm).
    pub anchor_hole_diameter: f64,
}

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpoolSpec {
    pulleygen: Spanned<i64>,
    name: Spanned<String>,
    law: RawLaw,
    #[serde(default)]
    part: Option<RawPart>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLaw {
    topology: Spanned<String>,
    range_deg: Num,
    target: Spanned<RawTarget>,
    spring: RawSpring,
    guide: Spanned<RawPin>,
    core_radius: Num,
    #[serde(default)]
    steps: Option<Spanned<i64>>,
    #[serde(default)]
    cable_diameter: Option<Num>,
    #[serde(default)]
    max_torque_error_percent: Option<Num>,
    #[serde(default)]
    anchor: Option<RawAnchor>,
}

/// `law.anchor`: the cable-end hole.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAnchor {
    #[serde(default)]
    hole_diameter: Option<Num>,
}

/// Exactly one of the three.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTarget {
    #[serde(default)]
    gravity: Option<RawGravity>,
    #[serde(default)]
    constant: Option<RawConstant>,
    /// Rows `[angle_deg, torque_nmm]`.
    #[serde(default)]
    table: Option<Spanned<Vec<[f64; 2]>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGravity {
    mass_kg: Num,
    arm_mm: Num,
    at_deg: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConstant {
    torque_nmm: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpring {
    stiffness_n_per_mm: Num,
    preload_n: Num,
}

const fn rule(noun: &'static str, allowed: Allowed, unit: &'static str) -> Rule {
    Rule {
        noun,
        allowed,
        unit,
    }
}

/// Validates the text of a spool spec named `file`.
pub fn parse_spool(text: &str, file: &Path) -> Result<SpoolSpec, SpecError> {
    let raw: RawSpoolSpec = parse_yaml(text, file)?;
    let mut c = Checker::default();
    let spec = build(&raw, &mut c);
    c.finish(spec, file)
}

fn build(raw: &RawSpoolSpec, c: &mut Checker) -> SpoolSpec {
    c.header(&raw.pulleygen, &raw.name);
    let law = &raw.law;
    topology(&law.topology, c);
    let range_deg = c.num(
        "law.range_deg",
        &law.range_deg,
        rule(
            "a turn",
            Allowed::PositiveUpTo(MAX_SPOOL_RANGE_DEG),
            "degrees (one layer of wraps)",
        ),
    );
    let cable_diameter = law.cable_diameter.as_ref().map_or(1.0, |v| {
        c.num(
            "law.cable_diameter",
            v,
            rule("a diameter", Allowed::PositiveUpTo(20.0), "mm"),
        )
    });
    let guide = pin::pin(&law.guide, "law.guide", None, c);
    let steps = law
        .steps
        .as_ref()
        .map_or(DEFAULT_STEPS as usize, |s| c.steps("law.steps", s));
    SpoolSpec {
        name: raw.name.value.clone(),
        law: SpoolLaw {
            range: range_deg.to_radians(),
            target: target(&law.target, range_deg, c),
            spring: spring(&law.spring, c),
            guide: GuideS {
                at: guide.at,
                guide: guide.guide(cable_diameter),
            },
            core_radius: c.num(
                "law.core_radius",
                &law.core_radius,
                rule("a radius", Allowed::PositiveUpTo(1000.0), "mm"),
            ),
            steps,
        },
        cable_diameter,
        part: part(raw.part.as_ref(), cable_diameter, c),
        anchor_hole_diameter: (law.anchor.as_ref())
            .and_then(|a| a.hole_diameter.as_ref())
            .map_or(ANCHOR_HOLE_PER_CABLE * cable_diameter, |v| {
                c.num(
                    "law.anchor.hole_diameter",
                    v,
                    rule("a diameter", Allowed::PositiveUpTo(50.0), "mm"),
                )
            }),
        max_torque_error_percent: law.max_torque_error_percent.as_ref().map_or(1.0, |v| {
            c.num(
                "law.max_torque_error_percent",
                v,
                rule(
                    "a share",
                    Allowed::PositiveUpTo(100.0),
                    "% of the target's peak",
                ),
            )
        }),
    }
}

/// `part:` over the law's cable: the cable's diameter is given once, as `law.cable_diameter`;
/// the outline is the synthesis's, so it is not rounded.
fn part(raw: Option<&RawPart>, cable_diameter: f64, c: &mut Checker) -> PartParams {
    let base = PartParams {
        cable_diameter,
        ..PartParams::default()
    };
    let empty = RawPart::default();
    let raw = raw.unwrap_or(&empty);
    if let Some(d) = raw.cable.as_ref().and_then(|k| k.diameter.as_ref()) {
        c.report(
            "part.cable.diameter",
            &d.referenced,
            d.value,
            "nothing in a spool spec: the cable's diameter is law.cable_diameter",
        );
    }
    if let Some(v) = &raw.round_corners {
        c.report(
            "part.round_corners",
            &v.referenced,
            "a rounding",
            "nothing in a spool spec: its outline is the law's synthesis, exported as made",
        );
    }
    let p = super::part::part_params_on(base, raw, &["part.cable.diameter"], c);
    PartParams {
        cable_diameter,
        round_corners: false,
        ..p
    }
}

fn topology(t: &Spanned<String>, c: &mut Checker) {
    match t.value.as_str() {
        "spool" => {}
        "through" => c.report(
            "law.topology",
            &t.referenced,
            "\"through\"",
            "spool: a prescribed length law for the F → pulley → E cable (through) is not available in this build; decoupling is its one law (a pulley spec without law:)",
        ),
        other => c.report(
            "law.topology",
            &t.referenced,
            format!("{other:?}"),
            "spool (the cable anchored on the pulley, led over guide S to a spring)",
        ),
    }
}

fn spring(raw: &RawSpring, c: &mut Checker) -> Spring {
    Spring {
        stiffness: c.num(
            "law.spring.stiffness_n_per_mm",
            &raw.stiffness_n_per_mm,
            rule("a stiffness", Allowed::PositiveUpTo(10_000.0), "N/mm"),
        ),
        preload: c.num(
            "law.spring.preload_n",
            &raw.preload_n,
            rule("a preload", Allowed::Between(0.0, 100_000.0), "N"),
        ),
    }
}

fn target(raw: &Spanned<RawTarget>, range_deg: f64, c: &mut Checker) -> Target {
    let t = &raw.value;
    let given = [t.gravity.is_some(), t.constant.is_some(), t.table.is_some()];
    if given.iter().filter(|g| **g).count() != 1 {
        let value = match given.iter().filter(|g| **g).count() {
            0 => "nothing".to_string(),
            _ => "more than one of gravity, constant, table".to_string(),
        };
        c.report(
            "law.target",
            &raw.referenced,
            value,
            "exactly one of gravity: {mass_kg, arm_mm, at_deg}, constant: {torque_nmm} or table: [[angle_deg, torque_nmm], …]",
        );
        return Target::Constant { torque_nmm: 1.0 };
    }
    if let Some(g) = &t.gravity {
        return Target::Gravity {
            mass_kg: c.num(
                "law.target.gravity.mass_kg",
                &g.mass_kg,
                rule("a mass", Allowed::PositiveUpTo(1000.0), "kg"),
            ),
            arm_mm: c.num(
                "law.target.gravity.arm_mm",
                &g.arm_mm,
                rule("a distance", Allowed::PositiveUpTo(10_000.0), "mm"),
            ),
            at: c
                .num(
                    "law.target.gravity.at_deg",
                    &g.at_deg,
                    rule("an angle", Allowed::Between(-360.0, 360.0), "degrees"),
                )
                .to_radians(),
        };
    }
    if let Some(k) = &t.constant {
        return Target::Constant {
            torque_nmm: c.num(
                "law.target.constant.torque_nmm",
                &k.torque_nmm,
                rule("a torque", Allowed::PositiveUpTo(1e7), "N·mm"),
            ),
        };
    }
    let rows = t
        .table
        .as_ref()
        .expect("invariant: one of the three is given");
    table(rows, range_deg, c)
}

/// `table:` rows [angle_deg, torque_nmm], angles increasing and covering [0, range_deg].
fn table(rows: &Spanned<Vec<[f64; 2]>>, range_deg: f64, c: &mut Checker) -> Target {
    let at = &rows.referenced;
    let angles: Vec<f64> = rows.value.iter().map(|r| r[0]).collect();
    let torques: Vec<f64> = rows.value.iter().map(|r| r[1]).collect();
    if let Some(i) = torques.iter().position(|t| !(t.is_finite() && *t > 0.0)) {
        c.report(
            &format!("law.target.table[{i}]"),
            at,
            format!("[{}, {}]", angles[i], torques[i]),
            "a torque above 0 N·mm (a cable can only pull)",
        );
    }
    let (first, last) = (angles.first().copied(), angles.last().copied());
    if rows.value.len() >= 2
        && let (Some(first), Some(last)) = (first, last)
        && (first > 0.0 || last < range_deg)
    {
        c.report(
            "law.target.table",
            at,
            format!("rows from {first}° to {last}°"),
            &format!("rows that cover the range, from 0° or before to {range_deg}° or after"),
        );
    }
    match Pchip::new(
        &angles.iter().map(|a| a.to_radians()).collect::<Vec<_>>(),
        &torques,
    ) {
        Ok(p) => Target::Table(p),
        Err(e) => {
            let (path, value, expected) = match e {
                crate::geom::PchipError::TooShort => (
                    "law.target.table".to_string(),
                    format!("{} rows", rows.value.len()),
                    "at least two rows [angle_deg, torque_nmm]",
                ),
                crate::geom::PchipError::NotIncreasing(i) => (
                    format!("law.target.table[{i}]"),
                    format!("angle {}° after {}°", angles[i], angles[i - 1]),
                    "angles that increase from row to row",
                ),
                crate::geom::PchipError::NotFinite(i) => (
                    format!("law.target.table[{i}]"),
                    format!("[{}, {}]", angles[i], torques[i]),
                    "finite numbers",
                ),
            };
            c.report(&path, at, value, expected);
            Target::Constant { torque_nmm: 1.0 }
        }
    }
}
