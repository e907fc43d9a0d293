//! The serde mirror of the spec file (format version 1): every value keeps its YAML location.
//!
//! Nothing here is checked beyond its type; `spec::from_raw` turns a `RawSpec` into a `Spec`.

use crate::model::{FirstConvexityPoint, Method, Unsolvable};
use serde::Deserialize;
use serde_saphyr::Spanned;

/// A scalar with its location.
pub type Num = Spanned<f64>;

/// A key that is present, even with the value `null`: `Some`. (Plain `Option` would read
/// `null` as absent and so give the default back where the user asked for "none".)
fn present<'de, D, T>(d: D) -> Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(d).map(Some)
}

/// A YAML boolean, or the scalar written in its place (which the loader refuses, quoting
/// it). A plain `bool` would fail inside the parser, whose message names neither the value nor
/// what is allowed.
#[derive(Clone, Debug, PartialEq)]
pub enum RawBool {
    Bool(bool),
    /// The value as written: strings quoted, numbers as they read.
    Other(String),
}

impl<'de> Deserialize<'de> for RawBool {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(RawBoolVisitor)
    }
}

struct RawBoolVisitor;

impl serde::de::Visitor<'_> for RawBoolVisitor {
    type Value = RawBool;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("true or false")
    }

    fn visit_bool<E>(self, v: bool) -> Result<RawBool, E> {
        Ok(RawBool::Bool(v))
    }

    fn visit_i64<E>(self, v: i64) -> Result<RawBool, E> {
        Ok(RawBool::Other(v.to_string()))
    }

    fn visit_u64<E>(self, v: u64) -> Result<RawBool, E> {
        Ok(RawBool::Other(v.to_string()))
    }

    fn visit_f64<E>(self, v: f64) -> Result<RawBool, E> {
        Ok(RawBool::Other(v.to_string()))
    }

    fn visit_str<E>(self, v: &str) -> Result<RawBool, E> {
        Ok(RawBool::Other(format!("{v:?}")))
    }
}

/// Declares the serde mirror of a file that holds a pulley spec's keys (`pulleygen`, `name`,
/// `joint`, `pins`, `arc_bc`, `solver`, `part`, `tolerances`) and the fields given after them.
///
/// A macro, not a struct flattened into another: serde's `flatten` buffers the values, which
/// loses their YAML locations, and cannot refuse unknown keys.
macro_rules! spec_file {
    ($(#[$doc:meta])* pub struct $name:ident { $($(#[$fm:meta])* pub $field:ident: $ty:ty,)* }) => {
        $(#[$doc])*
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            pub pulleygen: serde_saphyr::Spanned<i64>,
            pub name: serde_saphyr::Spanned<String>,
            pub joint: $crate::spec::raw::RawJoint,
            pub pins: $crate::spec::raw::RawPins,
            pub arc_bc: $crate::spec::raw::RawArcBc,
            pub solver: $crate::spec::raw::RawSolver,
            #[serde(default)]
            pub part: Option<$crate::spec::raw::RawPart>,
            #[serde(default)]
            pub tolerances: Option<$crate::spec::raw::RawTolerances>,
            $($(#[$fm])* pub $field: $ty,)*
        }
    };
}
pub(crate) use spec_file;

spec_file! {
    /// A pulley spec file.
    pub struct RawSpec {
        #[serde(default)]
        pub partner: Option<Spanned<RawPartner>>,
    }
}

/// `partner:` — the second cable of an antagonistic pair; `{}` takes the mirror image of the
/// first cable's pins about the y axis.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPartner {
    #[serde(default)]
    pub pins: Option<RawPins>,
}

/// `tolerances:` — every key optional, defaults in `Tolerances::default()`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTolerances {
    #[serde(default)]
    pub pins: Option<Num>,
    #[serde(default)]
    pub outline: Option<Num>,
    #[serde(default)]
    pub pulley_radius: Option<Num>,
    #[serde(default)]
    pub phase_deg: Option<Num>,
    #[serde(default)]
    pub backlash_deg: Option<Num>,
    #[serde(default)]
    pub belt_slack: Option<Num>,
    #[serde(default)]
    pub cable_diameter: Option<Num>,
    #[serde(default)]
    pub samples: Option<Spanned<i64>>,
    #[serde(default)]
    pub seed: Option<Spanned<i64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawJoint {
    pub range_deg: Num,
    pub pulley_radius: Num,
    #[serde(default)]
    pub upper_pulley_radius: Option<Num>,
    #[serde(default)]
    pub home_deg: Option<Num>,
    #[serde(default)]
    pub belt: Option<Spanned<RawBelt>>,
}

/// `joint.belt`: the timing pulley on the joint that drives the hub.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBelt {
    pub joint_teeth: Spanned<i64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPins {
    pub f: Spanned<RawPin>,
    pub e: Spanned<RawPin>,
}

/// A pin: `[x, y]` (a point the cable passes through), or a mapping: `{y: …}` for pin E below
/// C (x = arc_bc.l_oc), or a round guide `{at: [x, y] | y: …, diameter, wrap, travel_deg}`.
/// Inside an untagged enum values lose their own locations; the loader reports problems at the
/// pin's.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum RawPin {
    Xy([f64; 2]),
    Map(RawPinMap),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPinMap {
    #[serde(default)]
    pub at: Option<[f64; 2]>,
    #[serde(default)]
    pub y: Option<f64>,
    /// Post or roller diameter (mm).
    #[serde(default)]
    pub diameter: Option<f64>,
    /// `cw` or `ccw`.
    #[serde(default)]
    pub wrap: Option<String>,
    /// Direction of the cable's far-side run (degrees, fixed frame).
    #[serde(default)]
    pub travel_deg: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawArcBc {
    pub l_oc: Num,
    pub dc: Num,
    #[serde(default)]
    pub span_deg: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSolver {
    pub method: Spanned<Method>,
    pub steps: Spanned<i64>,
    #[serde(default)]
    pub first_convexity_point: Option<Spanned<FirstConvexityPoint>>,
    #[serde(default)]
    pub unsolvable: Option<Spanned<Unsolvable>>,
    #[serde(default)]
    pub margin_deg: Option<Num>,
}

/// `part:` — every key optional, defaults in `PartParams::default()`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPart {
    #[serde(default)]
    pub cable: Option<RawCable>,
    #[serde(default)]
    pub clearance: Option<Num>,
    #[serde(default)]
    /// Replaced by the pins' own `diameter`; kept only to say so.
    pub pin_diameter: Option<Num>,
    #[serde(default)]
    pub groove: Option<RawGroove>,
    #[serde(default)]
    pub flange: Option<RawFlange>,
    #[serde(default)]
    pub bore: Option<RawBore>,
    #[serde(default)]
    pub hub: Option<RawHub>,
    #[serde(default)]
    pub export: Option<RawExport>,
    #[serde(default)]
    pub round_corners: Option<Spanned<RawBool>>,
    #[serde(default)]
    pub print: Option<RawPrint>,
    #[serde(default)]
    pub plates: Option<RawPlates>,
}

/// `part.print`: the STL's placement and groove flanks.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPrint {
    #[serde(default)]
    pub orientation: Option<Spanned<crate::model::Orientation>>,
    #[serde(default)]
    pub groove_flank_deg: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCable {
    #[serde(default)]
    pub diameter: Option<Num>,
    #[serde(default)]
    pub min_bend_radius: Option<Num>,
    /// Coefficient of friction μ of the cable on the guides and the pulley (capstan figures).
    #[serde(default)]
    pub friction: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGroove {
    #[serde(default)]
    pub width: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFlange {
    #[serde(default)]
    pub height: Option<Num>,
    #[serde(default)]
    pub thickness: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBore {
    #[serde(default)]
    pub diameter: Option<Num>,
    #[serde(default)]
    pub fit_clearance: Option<Num>,
    /// Depth of the D-flat; `null` or 0 = round bore. Absent = the default.
    #[serde(default, deserialize_with = "present")]
    pub d_flat: Option<Spanned<Option<f64>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHub {
    /// `gt2` (the default) or `plain`.
    #[serde(default)]
    pub kind: Option<Spanned<String>>,
    /// A plain hub's diameter (mm).
    #[serde(default)]
    pub outside_diameter: Option<Num>,
    #[serde(default)]
    pub teeth: Option<Spanned<i64>>,
    #[serde(default)]
    pub width: Option<Num>,
    #[serde(default)]
    pub tooth_allowance: Option<Num>,
    /// Set-screw hole diameter (3 = M3); `null` or 0 = none. Absent = the default.
    #[serde(default, deserialize_with = "present")]
    pub set_screw: Option<Spanned<Option<f64>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExport {
    #[serde(default)]
    pub chord_tolerance: Option<Num>,
    #[serde(default)]
    pub kerf: Option<Num>,
    #[serde(default)]
    pub curves: Option<Spanned<crate::model::Curves>>,
}

/// `part.plates:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPlates {
    #[serde(default)]
    pub bolts: Option<Spanned<RawBolts>>,
}

/// `part.plates.bolts:` as written: a word (`none`) or a pattern.
#[derive(Debug)]
pub enum RawBolts {
    /// A plain value, as written (strings quoted, numbers as they read).
    Word(String),
    /// `{count, diameter, circle}`.
    Pattern(RawBoltPattern),
}

/// `part.plates.bolts: {count, diameter, circle}`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBoltPattern {
    #[serde(default)]
    pub count: Option<Spanned<i64>>,
    #[serde(default)]
    pub diameter: Option<Num>,
    #[serde(default)]
    pub circle: Option<Num>,
}

impl<'de> Deserialize<'de> for RawBolts {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(RawBoltsVisitor)
    }
}

struct RawBoltsVisitor;

impl<'de> serde::de::Visitor<'de> for RawBoltsVisitor {
    type Value = RawBolts;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("none or {count, diameter, circle}")
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<RawBolts, A::Error> {
        RawBoltPattern::deserialize(serde::de::value::MapAccessDeserializer::new(map))
            .map(RawBolts::Pattern)
    }

    fn visit_str<E>(self, v: &str) -> Result<RawBolts, E> {
        Ok(RawBolts::Word(format!("{v:?}")))
    }

    fn visit_bool<E>(self, v: bool) -> Result<RawBolts, E> {
        Ok(RawBolts::Word(v.to_string()))
    }

    fn visit_i64<E>(self, v: i64) -> Result<RawBolts, E> {
        Ok(RawBolts::Word(v.to_string()))
    }

    fn visit_u64<E>(self, v: u64) -> Result<RawBolts, E> {
        Ok(RawBolts::Word(v.to_string()))
    }

    fn visit_f64<E>(self, v: f64) -> Result<RawBolts, E> {
        Ok(RawBolts::Word(v.to_string()))
    }

    fn visit_unit<E>(self) -> Result<RawBolts, E> {
        Ok(RawBolts::Word("null".to_string()))
    }
}
