//! The physical parameters of one pulley design and the solver's switches.
//!
//! This is what the spec loader gives and what the solvers and the search take. Lengths in mm,
//! angles in radians, `dc` in mm per degree (the paper's unit, docs/method.md#arc-bc).

use crate::geom::Point2;
use crate::model::guide::Guides;
use serde::{Deserialize, Serialize};

/// The geometry the solver needs: joint, pins and the predefined Arc BC.
///
/// `range` and `r1` are the joint's; the pulley turns `turn()` = k·Θ over the range and must
/// take up `rate()` = r1/k of cable per radian of its own turn (docs/method.md#range-levers).
/// The solvers, checks and error curves work in the pulley's angle θ; labels for people use
/// `joint_angle`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    /// Joint range Θ (radians).
    pub range: f64,
    /// r1: radius of the joint pulley (Pulley 2).
    pub r1: f64,
    /// Belt ratio k = pulley turn / joint turn = joint timing-pulley teeth / hub teeth (1 in
    /// the paper).
    pub ratio: f64,
    /// The robot's joint angle at θ = 0 (radians; 0 in the paper). Labels only.
    pub home: f64,
    /// Span of Arc BC: B is at polar angle `span` (radians; π/2 in the paper).
    pub span: f64,
    /// Guide pin F on the incoming side (Fx < 0).
    pub f: Point2,
    /// Guide pin E on the outgoing side (Ey < 0).
    pub e: Point2,
    /// |OC|: radius of Arc BC at C.
    pub l_oc: f64,
    /// Radius change of Arc BC in mm per degree of β.
    pub dc: f64,
    /// Round guides at F and E (`Guides::POINTS`: both pins are points, as in the paper).
    pub guides: Guides,
}

impl Design {
    /// Arc BC radius at polar angle `beta` (radians): r(β) = l_OC + dc·β_deg.
    pub fn arc_radius(&self, beta: f64) -> f64 {
        self.l_oc + self.dc * beta.to_degrees()
    }

    /// Radius at B, r(span).
    pub fn radius_b(&self) -> f64 {
        self.arc_radius(self.span)
    }

    /// B = R(span), exactly (0, r(90°)) for the paper's span.
    pub fn point_b(&self) -> Point2 {
        let r = self.radius_b();
        if self.span == std::f64::consts::FRAC_PI_2 {
            Point2::new(0.0, r)
        } else {
            let (s, c) = self.span.sin_cos();
            Point2::new(r * c, r * s)
        }
    }

    /// The pulley's turn over the joint range, k·Θ (radians).
    pub fn turn(&self) -> f64 {
        self.ratio * self.range
    }

    /// Cable the pulley must take up per radian of its own turn, r1/k (mm).
    pub fn rate(&self) -> f64 {
        self.r1 / self.ratio
    }

    /// The robot's joint angle (radians) at pulley angle `theta`: home + θ/k.
    pub fn joint_angle(&self, theta: f64) -> f64 {
        let joint = theta / self.ratio;
        if self.home == 0.0 {
            joint
        } else {
            self.home + joint
        }
    }

    /// Whether the joint is the paper's: 1:1 belt, home 0, Arc BC over 90°.
    pub fn is_paper_joint(&self) -> bool {
        self.ratio == 1.0 && self.home == 0.0 && self.span == std::f64::consts::FRAC_PI_2
    }

    /// Largest radius of Arc BC (the pins must stay outside it).
    pub fn arc_max_radius(&self) -> f64 {
        self.l_oc.max(self.radius_b())
    }

    /// Pin F or pin E.
    pub fn pin(&self, pin: Pin) -> Point2 {
        match pin {
            Pin::F => self.f,
            Pin::E => self.e,
        }
    }

    /// Every frame rule of the method (docs/method.md#frames-and-symbols) the design breaks, in
    /// this order: not finite, |OC| ≤ 0, the radius law, r1 ≤ 0, the pins' sides, pins inside
    /// the pulley. With a non-finite l_OC or dc, or a radius law that is not positive, nothing
    /// after it is checked (those rules need the radii of Arc BC).
    pub fn frame_problems(&self) -> Vec<FrameProblem> {
        let mut out = Vec::new();
        let values = [self.f.x, self.f.y, self.e.x, self.e.y, self.r1];
        if !(self.l_oc.is_finite() && self.dc.is_finite()) {
            out.push(FrameProblem::NotFinite);
            return out;
        }
        if values.iter().any(|v| !v.is_finite()) {
            out.push(FrameProblem::NotFinite);
        }
        if self.l_oc <= 0.0 {
            out.push(FrameProblem::ArcStartNotPositive);
        }
        let radius_b = self.radius_b();
        if radius_b <= 0.0 {
            out.push(FrameProblem::RadiusLawNotPositive { radius_b });
            return out;
        }
        if self.r1 <= 0.0 {
            out.push(FrameProblem::PulleyRadiusNotPositive);
        }
        if self.f.x >= 0.0 {
            out.push(FrameProblem::WrongSide(Pin::F));
        }
        if self.e.y >= 0.0 {
            out.push(FrameProblem::WrongSide(Pin::E));
        }
        let r_max = self.arc_max_radius();
        for pin in [Pin::F, Pin::E] {
            let distance = self.pin(pin).coords.norm();
            if distance <= r_max {
                out.push(FrameProblem::PinInside {
                    pin,
                    distance,
                    r_max,
                });
            }
        }
        out
    }
}

/// One of the two pins of the cable route (with or without a round guide).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Pin {
    /// The incoming pin, left of O, before Arc AB.
    F,
    /// The outgoing pin, below O, after Arc BC.
    E,
}

impl Pin {
    /// "F" or "E".
    pub fn name(self) -> &'static str {
        match self {
            Pin::F => "F",
            Pin::E => "E",
        }
    }
}

/// A frame rule of the method that a design breaks (`Design::frame_problems`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FrameProblem {
    /// A parameter is NaN or infinite.
    NotFinite,
    /// |OC| ≤ 0.
    ArcStartNotPositive,
    /// r(span) = l_OC + span_deg·dc ≤ 0: the radius law turns non-positive over Arc BC.
    RadiusLawNotPositive {
        /// r(span) (mm).
        radius_b: f64,
    },
    /// r1 ≤ 0.
    PulleyRadiusNotPositive,
    /// Fx ≥ 0 (pin F must be left of O) or Ey ≥ 0 (pin E must be below O).
    WrongSide(Pin),
    /// A pin no farther from O than the largest Arc BC radius `r_max`.
    PinInside {
        /// Which pin.
        pin: Pin,
        /// Its distance from O (mm).
        distance: f64,
        /// The largest Arc BC radius (mm).
        r_max: f64,
    },
}

/// Which profile synthesis to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The step-by-step method of the reference paper (docs/method.md#one-step).
    Paper,
    /// Envelope synthesis: Arc AB bounded by the cable lines that cancel r1
    /// (docs/method.md#envelope-method).
    Envelope,
}

impl Method {
    /// The name used in spec files.
    pub fn name(self) -> &'static str {
        match self {
            Method::Paper => "paper",
            Method::Envelope => "envelope",
        }
    }
}

/// The point that stands before B for the convexity bound of step 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FirstConvexityPoint {
    /// Arc BC point two discretisation steps before B (reproduces the paper).
    Arc2,
    /// The geometric neighbour of B on Arc BC.
    Arc1,
    /// No convexity bound at step 1.
    None,
}

/// What to do when equation 12 has no root.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Unsolvable {
    /// Use the lower bound b_l (reproduces the paper).
    Clamp,
    /// Mark the set unsatisfied with reason `unsolvable`.
    Fail,
}

/// Solver switches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOptions {
    /// Which solver synthesises Arc AB.
    pub method: Method,
    /// N: number of steps over the joint range and of segments of Arc BC.
    pub steps: usize,
    /// The point before B for the first step's convexity bound.
    pub first_convexity_point: FirstConvexityPoint,
    /// What a step does when equation 12 has no root.
    pub unsolvable: Unsolvable,
    /// Envelope method: Arc AB is synthesised over the joint range widened by this much at both
    /// ends (radians; 0 = the range alone), so that a belt phase error or backlash up to it
    /// keeps the F contact on the synthesised arc. The error figures stay those of the range.
    pub margin: f64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            method: Method::Paper,
            steps: 450,
            first_convexity_point: FirstConvexityPoint::Arc2,
            unsolvable: Unsolvable::Clamp,
            margin: 0.0,
        }
    }
}

impl Design {
    /// The paper's optimum (Fx −45, Fy 2, Ex 36, Ey −20, l_OC 36, dc −0.09, r1 13, Θ 90°).
    pub fn paper_optimum() -> Self {
        Design {
            range: std::f64::consts::FRAC_PI_2,
            r1: 13.0,
            ratio: 1.0,
            home: 0.0,
            span: std::f64::consts::FRAC_PI_2,
            f: Point2::new(-45.0, 2.0),
            e: Point2::new(36.0, -20.0),
            l_oc: 36.0,
            dc: -0.09,
            guides: crate::model::guide::Guides::POINTS,
        }
    }
}

/// Manufacturing parameters of the part (the spec's `part:` section), mm.
/// Its `Default` is the one source of the part defaults: the spec's and `check::Limits`'.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PartParams {
    /// Cable diameter.
    pub cable_diameter: f64,
    /// Smallest radius the cable may be bent around.
    pub cable_min_bend_radius: f64,
    /// Clearance: pins beyond the cable radius; groove width beyond the cable diameter.
    pub clearance: f64,
    /// Coefficient of friction μ of the cable on guides and pulley, for the capstan tension
    /// ratio e^(μ·wrap) (0.15: steel or Dyneema cable on aluminium or POM).
    pub cable_friction: f64,
    /// Groove width (axial), ≥ cable diameter + clearance.
    pub groove_width: f64,
    /// Flange height beyond the profile (radial).
    pub flange_height: f64,
    /// Flange thickness (axial).
    pub flange_thickness: f64,
    /// Shaft diameter the bore is made for.
    pub bore_diameter: f64,
    /// Added to the bore diameter for the fit.
    pub bore_fit_clearance: f64,
    /// Depth of a D-flat on the bore, measured from the bore circle; `None` = round bore.
    pub bore_d_flat: Option<f64>,
    /// GT2 (2 mm pitch) timing hub: number of teeth.
    pub hub_teeth: u32,
    /// Outside diameter of a plain hub (`part.hub: {kind: plain, outside_diameter}`): a
    /// cylinder without teeth, for a pulley on its joint's shaft; `None`: the GT2 hub of
    /// `hub_teeth`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hub_plain: Option<f64>,
    /// Hub width (axial).
    pub hub_width: f64,
    /// Added to the belt tooth width when cutting the hub's grooves.
    pub hub_tooth_allowance: f64,
    /// Radial set-screw hole through the hub (diameter, e.g. 3 for M3); `None` = no hole.
    pub set_screw_diameter: Option<f64>,
    /// Largest distance of an exported polyline from the true curve.
    pub chord_tolerance: f64,
    /// Laser kerf (width of the cut); contours are offset by half of it. 0 = none.
    pub kerf: f64,
    /// How the DXF and the cut SVG write the profile's sampled curves (`part.export.curves`).
    pub curves: Curves,
    /// Export the outline rounded to the cable's minimum bend radius (the path a real cable
    /// follows) instead of the solver's sharp-cornered one.
    pub round_corners: bool,
    /// How the STL solid is placed and its groove shaped for 3D printing (`part.print`).
    pub print: PrintParams,
    /// Bolt holes through the stacked plates (`part.plates.bolts`); `None` = no holes.
    pub bolts: Option<Bolts>,
}

/// How the DXF and the cut SVG write the profile's sampled curves (Arc BC, Arc AB and their
/// offsets); true lines and arcs are written exactly either way.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Curves {
    /// Tangent-continuous arcs fitted within the chord tolerance of the chords (`geom::fit_arcs`).
    Arcs,
    /// The chords themselves.
    Polylines,
}

/// Placement of the STL solid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Orientation {
    /// Turned over for printing: the wide flange's outer face on the bed (z = 0), the hub up,
    /// the bounding box centred on x = y = 0.
    Print,
    /// The body frame: hub at z = 0, the axis through O.
    Design,
}

/// `part.print`: the STL's placement and its groove flanks.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PrintParams {
    /// Placement of the solid.
    pub orientation: Orientation,
    /// Angle of the groove's flanks from the axis (radians); π/2 = flat flanges, no flank.
    pub groove_flank: f64,
}

impl Default for PrintParams {
    fn default() -> Self {
        PrintParams {
            orientation: Orientation::Print,
            groove_flank: std::f64::consts::FRAC_PI_4,
        }
    }
}

/// The bolt holes that fasten the laser-cut plates into one stack (`part::plates` places them).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bolts {
    /// Number of holes, evenly spaced on the circle.
    pub count: u32,
    /// Hole diameter (mm; 3.2 is the ISO 273 medium clearance hole for M3).
    pub diameter: f64,
    /// Radius of the bolt circle about O (mm); `None` = chosen automatically.
    pub circle: Option<f64>,
    /// True when the spec asked for the holes: no room for them is then an error; the default
    /// pattern is left out instead.
    pub required: bool,
}

impl Bolts {
    /// The default pattern: 3 × M3 clearance holes (3.2 mm) where they fit.
    pub const DEFAULT: Bolts = Bolts {
        count: 3,
        diameter: 3.2,
        circle: None,
        required: false,
    };
}

impl Default for PartParams {
    fn default() -> Self {
        PartParams {
            cable_diameter: 1.0,
            cable_min_bend_radius: 2.0,
            clearance: 0.3,
            cable_friction: 0.15,
            groove_width: 1.5,
            flange_height: 3.0,
            flange_thickness: 2.0,
            bore_diameter: 5.0,
            bore_fit_clearance: 0.1,
            bore_d_flat: Some(0.5),
            hub_teeth: 20,
            hub_plain: None,
            hub_width: 7.0,
            hub_tooth_allowance: 0.2,
            set_screw_diameter: Some(3.0),
            chord_tolerance: 0.005,
            kerf: 0.0,
            curves: Curves::Arcs,
            round_corners: false,
            print: PrintParams::default(),
            bolts: Some(Bolts::DEFAULT),
        }
    }
}

impl PartParams {
    /// Half the cable diameter (mm).
    pub fn cable_radius(&self) -> f64 {
        0.5 * self.cable_diameter
    }
}

/// Tolerances of the built rig (mm and radians inside; the spec gives degrees).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tolerances {
    /// Each pin coordinate, ± mm.
    pub pins: f64,
    /// Outline offset (kerf, print), ± mm.
    pub outline: f64,
    /// Joint pulley cable-centreline radius r1, ± mm.
    pub pulley_radius: f64,
    /// Phase between pulley and joint (belt), ± radians.
    pub phase: f64,
    /// Backlash of the drive: the pulley's lag after a reversal (radians), the belt's slack
    /// over the hub's pitch radius (PHYSICS.md "Tolerance model").
    pub backlash: f64,
    /// The belt's slack at the hub's pitch line (mm) that `backlash` comes from.
    pub belt_slack: f64,
    /// Cable diameter, ± mm.
    pub cable_diameter: f64,
    /// Monte Carlo samples.
    pub samples: usize,
    /// Seed of the sampler.
    pub seed: u64,
}

/// The default belt slack at the hub's pitch line (mm): a lag of 0.5° on a 20-tooth GT2 hub
/// (pitch radius 20·2/(2π) mm), the figure the paper-optimum reference budget uses.
pub const DEFAULT_BELT_SLACK: f64 = 20.0 / 360.0;

impl Default for Tolerances {
    /// ISO 9013 range 1 gives ±0.1 mm for thin laser-cut parts (pins placed in the same sheet or
    /// by a drilled jig, and the outline's kerf); r1 known to ±0.05 mm, the cable to ±0.05 mm;
    /// a GT2 belt drive's phase error about 0.5° and its slack `DEFAULT_BELT_SLACK` (0.5° on the
    /// default 20-tooth hub).
    fn default() -> Self {
        Tolerances {
            pins: 0.1,
            outline: 0.1,
            pulley_radius: 0.05,
            phase: 0.5f64.to_radians(),
            backlash: DEFAULT_BELT_SLACK / super::gt2::pitch_radius(20),
            belt_slack: DEFAULT_BELT_SLACK,
            cable_diameter: 0.05,
            samples: 1000,
            seed: 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_problems_are_all_listed_in_order() {
        let ok = Design::paper_optimum();
        assert_eq!(ok.frame_problems(), vec![]);
        let both = Design {
            f: Point2::new(5.0, 40.0),
            e: Point2::new(20.0, -10.0),
            ..ok
        };
        let problems = both.frame_problems();
        assert_eq!(problems[0], FrameProblem::WrongSide(Pin::F));
        assert!(
            matches!(
                problems[1..],
                [FrameProblem::PinInside {
                    pin: Pin::E,
                    r_max: 36.0,
                    ..
                }]
            ),
            "{problems:?}"
        );
        // A radius law that turns negative stops the pin rules: they need Arc BC's radii.
        let shrunk = Design {
            dc: -0.5,
            f: Point2::new(5.0, 2.0),
            ..ok
        };
        assert!(matches!(
            shrunk.frame_problems()[..],
            [FrameProblem::RadiusLawNotPositive { radius_b }] if radius_b == 36.0 - 45.0
        ));
        let nan = Design { dc: f64::NAN, ..ok };
        assert_eq!(nan.frame_problems(), vec![FrameProblem::NotFinite]);
    }
}
