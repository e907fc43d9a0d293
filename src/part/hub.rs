//! The hub below the first flange: a GT2 timing hub (belt-driven), or a plain cylinder for a
//! pulley that sits on its joint's shaft (`part.hub: {kind: plain, outside_diameter}`).
//!
//! Takes the part parameters; gives the hub's kind and its closed counter-clockwise contour (the
//! GT2 hub's arcs, or one circle about O).

use super::{Gt2, PartError, SET_SCREW_ANGLE};
use crate::geom::{Contour, Point2};
use crate::model::PartParams;

/// The hub of a part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hub {
    /// A GT2 timing hub.
    Gt2(Gt2),
    /// A plain cylinder about O.
    Plain {
        /// Its diameter (mm).
        diameter: f64,
    },
}

impl Hub {
    /// The hub `params` ask for.
    pub fn of(params: &PartParams) -> Hub {
        match params.hub_plain {
            Some(diameter) => Hub::Plain { diameter },
            None => Hub::Gt2(Gt2 {
                teeth: params.hub_teeth,
                allowance: params.hub_tooth_allowance,
                land_angle: SET_SCREW_ANGLE,
            }),
        }
    }

    /// Outside diameter (mm).
    pub fn outside_diameter(&self) -> f64 {
        match self {
            Hub::Gt2(g) => g.outside_diameter(),
            Hub::Plain { diameter } => *diameter,
        }
    }

    /// The diameter of the hub contour's nearest point to O (mm): a GT2 hub's root, a plain
    /// hub's diameter.
    pub fn root_diameter(&self) -> f64 {
        match self {
            Hub::Gt2(g) => g.root_diameter(),
            Hub::Plain { diameter } => *diameter,
        }
    }

    /// The closed counter-clockwise outside contour.
    pub fn contour(&self) -> Result<Contour, PartError> {
        match self {
            Hub::Gt2(g) => g.contour(),
            Hub::Plain { diameter } => Ok(Contour::circle(Point2::origin(), 0.5 * diameter)),
        }
    }

    /// The name of its outside radius, as a part error says it.
    pub fn radius_word(&self) -> &'static str {
        match self {
            Hub::Gt2(_) => "the hub's outside radius",
            Hub::Plain { .. } => "the plain hub's radius",
        }
    }

    /// The name of its root radius (the room a bore has), as a part error says it.
    pub fn root_word(&self) -> &'static str {
        match self {
            Hub::Gt2(_) => "the hub's root radius",
            Hub::Plain { .. } => "the plain hub's radius",
        }
    }

    /// What the drawings call it.
    pub fn describe(&self, mm: impl Fn(f64) -> String) -> String {
        match self {
            Hub::Gt2(g) => format!(
                "GT2 hub {} T, ⌀{} OD, ⌀{} root",
                g.teeth,
                mm(g.outside_diameter()),
                mm(g.root_diameter())
            ),
            Hub::Plain { diameter } => format!("plain hub ⌀{}", mm(*diameter)),
        }
    }
}
