//! The YAML spec (format version 1): file → validated `Spec` (degrees → radians, once).
//!
//! Takes the text of a spec file; gives a `Spec` whose every value is in range, or a
//! `SpecError` naming the file, the key path, the line and column, the value and what is
//! allowed. Loading is strict: unknown, duplicate and missing keys, wrong types and non-finite
//! numbers are refused.

pub mod emit;
mod error;
pub mod raw;

pub use error::{Location, Problem, SpecError};

use crate::design::{Design, FrameProblem, GuidePin, PartParams, SolverOptions};
use crate::geom::Point2;
use raw::{Num, RawBool, RawPart, RawPinE, RawSpec};
use serde::de::DeserializeOwned;
use serde_saphyr::Spanned;
use std::path::Path;

/// The format version this build reads.
pub const FORMAT_VERSION: i64 = 1;
/// Largest N the solver accepts.
pub const MAX_STEPS: i64 = 100_000;

/// A validated pulley spec.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// Names the output folder: `[A-Za-z0-9._-]`, not starting with '.'.
    pub name: String,
    pub design: Design,
    /// Whether pin E's x was given (false: Ex = l_OC).
    pub e_x_given: bool,
    pub solver: SolverOptions,
    /// Radius of the upper joint's pulley, for the predicted coupling angle (mm).
    pub upper_pulley_radius: f64,
    pub part: PartParams,
}

/// Reads and validates the spec at `path`.
pub fn load(path: &Path) -> Result<Spec, SpecError> {
    let text = read_text(path)?;
    parse(&text, path)
}

/// Reads a spec-like file as UTF-8 text, naming the file on failure.
pub fn read_text(path: &Path) -> Result<String, SpecError> {
    let bytes = std::fs::read(path).map_err(|source| SpecError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| SpecError::Syntax {
        file: path.to_path_buf(),
        path: String::new(),
        location: None,
        message: format!(
            "not UTF-8 text (invalid byte at offset {}): expected a YAML spec",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// Validates spec text; `file` only names it in errors.
pub fn parse(text: &str, file: &Path) -> Result<Spec, SpecError> {
    let raw: RawSpec = parse_yaml(text, file)?;
    from_raw(&raw, file)
}

/// Deserialises YAML strictly into `T`, with the key path and location of any error.
pub fn parse_yaml<T: DeserializeOwned>(text: &str, file: &Path) -> Result<T, SpecError> {
    let blank = text
        .lines()
        .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'));
    if blank {
        return Err(SpecError::Syntax {
            file: file.to_path_buf(),
            path: String::new(),
            location: None,
            message: "the file is empty: expected a YAML mapping (see configs/optimal.yaml)".into(),
        });
    }
    let mut path = String::new();
    // YAML 1.2 booleans only: `yes`, `no`, `on` and `off` are strings, not true and false.
    let options = serde_saphyr::options! { strict_booleans: true };
    let result = serde_saphyr::with_deserializer_from_str_with_options(text, options, |de| {
        serde_path_to_error::deserialize::<_, T>(de).map_err(|e| {
            path = clean_path(&e.path().to_string());
            e.into_inner()
        })
    });
    result.map_err(|e| SpecError::Syntax {
        file: file.to_path_buf(),
        path,
        location: e.location().as_ref().and_then(Location::of),
        message: clean_message(&e.to_string()),
    })
}

/// Drops the `.value` segments that `Spanned` adds and the `?` of unnamed positions.
fn clean_path(path: &str) -> String {
    let mut out = String::new();
    // `Spanned` shows up as a `value` segment, or as `value[3]` on a spanned list.
    for seg in path.split('.') {
        let index = seg.strip_prefix("value").filter(|r| r.starts_with('['));
        match index {
            Some(idx) => out.push_str(idx),
            None if seg == "value" || seg == "?" || seg.is_empty() => {}
            None => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(seg);
            }
        }
    }
    out
}

/// The first line of a serde-saphyr message without its own location prefix.
fn clean_message(message: &str) -> String {
    let first = message.lines().next().unwrap_or("").trim();
    let first = first.strip_prefix("error: ").unwrap_or(first);
    let first = match first.strip_prefix("line ") {
        Some(rest) => rest.split_once(": ").map_or(rest, |(_, m)| m),
        None => first,
    };
    let first = first
        .split(", set DuplicateKeyPolicy")
        .next()
        .unwrap_or(first);
    if first.contains("did not match any variant of untagged enum RawPinE") {
        return "expected [x, y] or {y: value} (x = arc_bc.l_oc)".into();
    }
    first.to_string()
}

/// Collects every problem of a raw spec, then builds the `Spec`.
pub fn from_raw(raw: &RawSpec, file: &Path) -> Result<Spec, SpecError> {
    let mut c = Checker::default();
    let spec = build(raw, &mut c);
    if c.problems.is_empty() {
        Ok(spec)
    } else {
        Err(SpecError::Invalid {
            file: file.to_path_buf(),
            problems: c.problems,
        })
    }
}

fn build(raw: &RawSpec, c: &mut Checker) -> Spec {
    if raw.pulleygen.value != FORMAT_VERSION {
        c.report(
            "pulleygen",
            &raw.pulleygen.referenced,
            raw.pulleygen.value,
            "1 (the only format version this build reads)",
        );
    }
    check_name(&raw.name, c);
    let range_deg = c.num(
        "joint.range_deg",
        &raw.joint.range_deg,
        |v| v > 0.0 && v <= 180.0,
        "a joint range in (0, 180] degrees",
    );
    let r1 = c.num(
        "joint.pulley_radius",
        &raw.joint.pulley_radius,
        |v| v > 0.0 && v <= 1000.0,
        "a radius in (0, 1000] mm",
    );
    let upper = match &raw.joint.upper_pulley_radius {
        Some(v) => c.num(
            "joint.upper_pulley_radius",
            v,
            |v| v > 0.0 && v <= 1000.0,
            "a radius in (0, 1000] mm",
        ),
        None => 15.0,
    };
    let l_oc = c.num(
        "arc_bc.l_oc",
        &raw.arc_bc.l_oc,
        |v| v > 0.0 && v <= 1000.0,
        "a length in (0, 1000] mm",
    );
    let dc = c.num(
        "arc_bc.dc",
        &raw.arc_bc.dc,
        |v| v.abs() <= 100.0,
        "a radius change in [-100, 100] mm per degree",
    );
    let design = Design {
        range: range_deg.to_radians(),
        r1,
        f: c.point("pins.f", &raw.pins.f.value, &raw.pins.f.referenced),
        e: pin_e(raw, l_oc, c),
        l_oc,
        dc,
    };
    check_geometry(raw, &design, c);
    Spec {
        name: raw.name.value.clone(),
        design,
        e_x_given: matches!(raw.pins.e.value, RawPinE::Xy(_)),
        solver: solver_options(raw, c),
        upper_pulley_radius: upper,
        part: part_params(raw.part.as_ref(), c),
    }
}

fn check_name(name: &Spanned<String>, c: &mut Checker) {
    let v = &name.value;
    let ok = !v.is_empty()
        && v.len() <= 100
        && !v.starts_with('.')
        && v.chars()
            .all(|ch| ch.is_ascii_alphanumeric() || matches!(ch, '.' | '_' | '-'));
    if !ok {
        c.report(
            "name",
            &name.referenced,
            format!("{v:?}"),
            "1 to 100 of [A-Za-z0-9._-], not starting with '.' (it names the output folder)",
        );
    }
}

fn pin_e(raw: &RawSpec, l_oc: f64, c: &mut Checker) -> Point2 {
    let loc = &raw.pins.e.referenced;
    match &raw.pins.e.value {
        RawPinE::Xy(xy) => c.point("pins.e", xy, loc),
        RawPinE::BelowC(b) => c.point("pins.e", &[l_oc, b.y], loc),
    }
}

/// Frame and clearance rules of the method (ALGORITHM.md "Frames and symbols"), located at the
/// key they come from. Non-finite values and |OC|, r1 out of range are reported with the
/// ranges of their own keys.
fn check_geometry(raw: &RawSpec, d: &Design, c: &mut Checker) {
    let pin_key = |pin: GuidePin| match pin {
        GuidePin::F => ("pins.f", &raw.pins.f.referenced),
        GuidePin::E => ("pins.e", &raw.pins.e.referenced),
    };
    for problem in d.frame_problems() {
        match problem {
            FrameProblem::NotFinite
            | FrameProblem::ArcStartNotPositive
            | FrameProblem::PulleyRadiusNotPositive => {}
            FrameProblem::RadiusLawNotPositive { radius_b } => c.report(
                "arc_bc.dc",
                &raw.arc_bc.dc.referenced,
                d.dc,
                &format!(
                    "a radius law that stays positive over Arc BC: r(90°) = l_oc + 90·dc = {radius_b:.4} mm, so dc > {:.6}",
                    -d.l_oc / 90.0
                ),
            ),
            FrameProblem::WrongSide(pin) => {
                let (path, loc) = pin_key(pin);
                let expected = match pin {
                    GuidePin::F => "Fx < 0 (pin F is on the incoming side, left of O)",
                    GuidePin::E => "Ey < 0 (pin E is on the outgoing side, below O)",
                };
                c.report(path, loc, fmt_point(d.pin(pin)), expected);
            }
            FrameProblem::PinInside {
                pin,
                distance,
                r_max,
            } => {
                let (path, loc) = pin_key(pin);
                c.report(
                    path,
                    loc,
                    format!("{} (distance from O {distance:.4} mm)", fmt_point(d.pin(pin))),
                    &format!("a pin outside the pulley: distance from O > {r_max:.4} mm (largest Arc BC radius)"),
                );
            }
        }
    }
}

fn solver_options(raw: &RawSpec, c: &mut Checker) -> SolverOptions {
    let s = &raw.solver;
    let defaults = SolverOptions::default();
    SolverOptions {
        method: s.method.value,
        steps: c.steps("solver.steps", &s.steps),
        first_convexity_point: s
            .first_convexity_point
            .as_ref()
            .map_or(defaults.first_convexity_point, |v| v.value),
        unsolvable: s
            .unsolvable
            .as_ref()
            .map_or(defaults.unsolvable, |v| v.value),
    }
}

/// `part:` with defaults for whatever is not given.
fn part_params(raw: Option<&RawPart>, c: &mut Checker) -> PartParams {
    let d = PartParams::default();
    let Some(raw) = raw else { return d };
    let mut num =
        |path: &str, v: Option<&Num>, default: f64, ok: fn(f64) -> bool, expected: &str| {
            v.map_or(default, |v| c.num(path, v, ok, expected))
        };
    let cable = raw.cable.as_ref();
    let groove = raw.groove.as_ref();
    let flange = raw.flange.as_ref();
    let bore = raw.bore.as_ref();
    let hub = raw.hub.as_ref();
    let export = raw.export.as_ref();
    let mut p = PartParams {
        cable_diameter: num(
            "part.cable.diameter",
            cable.and_then(|x| x.diameter.as_ref()),
            d.cable_diameter,
            |v| v > 0.0 && v <= 20.0,
            "a diameter in (0, 20] mm",
        ),
        cable_min_bend_radius: num(
            "part.cable.min_bend_radius",
            cable.and_then(|x| x.min_bend_radius.as_ref()),
            d.cable_min_bend_radius,
            |v| (0.0..=1000.0).contains(&v),
            "a radius in [0, 1000] mm",
        ),
        clearance: num(
            "part.clearance",
            raw.clearance.as_ref(),
            d.clearance,
            |v| (0.0..=10.0).contains(&v),
            "a clearance in [0, 10] mm",
        ),
        pin_diameter: num(
            "part.pin_diameter",
            raw.pin_diameter.as_ref(),
            d.pin_diameter,
            |v| v >= 0.0,
            "a diameter ≥ 0 mm (0 = pins as points)",
        ),
        groove_width: num(
            "part.groove.width",
            groove.and_then(|x| x.width.as_ref()),
            d.groove_width,
            |v| v > 0.0 && v <= 50.0,
            "a width in (0, 50] mm",
        ),
        flange_height: num(
            "part.flange.height",
            flange.and_then(|x| x.height.as_ref()),
            d.flange_height,
            |v| v > 0.0 && v <= 50.0,
            "a height in (0, 50] mm",
        ),
        flange_thickness: num(
            "part.flange.thickness",
            flange.and_then(|x| x.thickness.as_ref()),
            d.flange_thickness,
            |v| v > 0.0 && v <= 50.0,
            "a thickness in (0, 50] mm",
        ),
        bore_diameter: num(
            "part.bore.diameter",
            bore.and_then(|x| x.diameter.as_ref()),
            d.bore_diameter,
            |v| v > 0.0 && v <= 500.0,
            "a diameter in (0, 500] mm",
        ),
        bore_fit_clearance: num(
            "part.bore.fit_clearance",
            bore.and_then(|x| x.fit_clearance.as_ref()),
            d.bore_fit_clearance,
            |v| (0.0..=2.0).contains(&v),
            "a clearance in [0, 2] mm",
        ),
        hub_width: num(
            "part.hub.width",
            hub.and_then(|x| x.width.as_ref()),
            d.hub_width,
            |v| v > 0.0 && v <= 100.0,
            "a width in (0, 100] mm",
        ),
        hub_tooth_allowance: num(
            "part.hub.tooth_allowance",
            hub.and_then(|x| x.tooth_allowance.as_ref()),
            d.hub_tooth_allowance,
            |v| (0.0..=0.5).contains(&v),
            "an allowance in [0, 0.5] mm",
        ),
        chord_tolerance: num(
            "part.export.chord_tolerance",
            export.and_then(|x| x.chord_tolerance.as_ref()),
            d.chord_tolerance,
            |v| (1e-5..=0.1).contains(&v),
            "a tolerance in [0.00001, 0.1] mm",
        ),
        kerf: num(
            "part.export.kerf",
            export.and_then(|x| x.kerf.as_ref()),
            d.kerf,
            |v| (0.0..=1.0).contains(&v),
            "a kerf in [0, 1] mm",
        ),
        round_corners: raw
            .round_corners
            .as_ref()
            .map_or(d.round_corners, |v| c.flag("part.round_corners", v)),
        ..d
    };
    p.bore_d_flat = optional_num(
        c,
        "part.bore.d_flat",
        bore.and_then(|x| x.d_flat.as_ref()),
        d.bore_d_flat,
    );
    p.set_screw_diameter = optional_num(
        c,
        "part.hub.set_screw",
        hub.and_then(|x| x.set_screw.as_ref()),
        d.set_screw_diameter,
    );
    if let Some(t) = hub.and_then(|x| x.teeth.as_ref()) {
        if !(10..=200).contains(&t.value) {
            c.report(
                "part.hub.teeth",
                &t.referenced,
                t.value,
                "a GT2 tooth count in 10..=200",
            );
        }
        p.hub_teeth = t.value.clamp(10, 200) as u32;
    }
    check_part_consistency(raw, &p, c);
    p
}

/// `null` or 0 means "none"; otherwise a positive finite number.
fn optional_num(
    c: &mut Checker,
    path: &str,
    v: Option<&Spanned<Option<f64>>>,
    default: Option<f64>,
) -> Option<f64> {
    let Some(v) = v else { return default };
    match v.value {
        None => None,
        Some(0.0) => None,
        Some(x) => {
            if !(x.is_finite() && x > 0.0 && x <= 100.0) {
                c.report(
                    path,
                    &v.referenced,
                    x,
                    "a positive size in (0, 100] mm, 0 or null for none",
                );
            }
            Some(x)
        }
    }
}

/// GT2 root diameter for `teeth`: pitch diameter − 2·0.254 (pitch line offset) − 2·0.75 (tooth).
pub fn gt2_root_diameter(teeth: u32) -> f64 {
    teeth as f64 * 2.0 / std::f64::consts::PI - 0.508 - 1.5
}

/// Smallest wall left between the bore and the hub's tooth root (mm).
pub const MIN_HUB_WALL: f64 = 1.0;

fn check_part_consistency(raw: &RawPart, p: &PartParams, c: &mut Checker) {
    let loc_of = |v: Option<&Num>| v.map(|v| v.referenced);
    let groove_loc = loc_of(raw.groove.as_ref().and_then(|g| g.width.as_ref()));
    if p.groove_width < p.cable_diameter + p.clearance {
        c.report_at(
            "part.groove.width",
            groove_loc.as_ref(),
            p.groove_width,
            &format!(
                "at least cable diameter + clearance = {:.3} mm",
                p.cable_diameter + p.clearance
            ),
        );
    }
    let root = gt2_root_diameter(p.hub_teeth);
    let bore = p.bore_diameter + p.bore_fit_clearance;
    let teeth_given_ok = raw
        .hub
        .as_ref()
        .and_then(|h| h.teeth.as_ref())
        .is_none_or(|t| (10..=200).contains(&t.value));
    if teeth_given_ok && bore + 2.0 * MIN_HUB_WALL > root {
        let bore_loc = loc_of(raw.bore.as_ref().and_then(|b| b.diameter.as_ref()));
        c.report_at(
            "part.bore.diameter",
            bore_loc.as_ref(),
            p.bore_diameter,
            &format!(
                "a bore (with fit clearance) at most the GT2 hub's root diameter {root:.3} mm minus 2 x {MIN_HUB_WALL} mm wall, i.e. ≤ {:.3} mm (or more hub teeth)",
                root - 2.0 * MIN_HUB_WALL - p.bore_fit_clearance
            ),
        );
    }
    if let Some(flat) = p.bore_d_flat {
        if flat >= 0.5 * p.bore_diameter {
            let loc = raw
                .bore
                .as_ref()
                .and_then(|b| b.d_flat.as_ref())
                .map(|v| v.referenced);
            c.report_at(
                "part.bore.d_flat",
                loc.as_ref(),
                flat,
                "a flat depth below the bore radius",
            );
        }
    }
    if let Some(screw) = p.set_screw_diameter {
        if screw >= p.hub_width {
            let loc = raw
                .hub
                .as_ref()
                .and_then(|h| h.set_screw.as_ref())
                .map(|v| v.referenced);
            c.report_at(
                "part.hub.set_screw",
                loc.as_ref(),
                screw,
                &format!("a hole narrower than the hub width {:.3} mm", p.hub_width),
            );
        }
    }
}

fn fmt_point(p: Point2) -> String {
    format!("[{}, {}]", p.x, p.y)
}

/// Gathers problems; every check goes on so that all are reported at once. Shared with the
/// search spec loader.
#[derive(Default)]
pub(crate) struct Checker {
    pub(crate) problems: Vec<Problem>,
}

impl Checker {
    /// A finite number, whatever else it must be.
    pub(crate) fn finite(&mut self, path: &str, loc: Option<&serde_saphyr::Location>, v: f64) {
        if !v.is_finite() {
            self.report_at(path, loc, v, "a finite number");
        }
    }

    /// Solver steps N in 2..=MAX_STEPS (clamped into range so that checking can go on).
    pub(crate) fn steps(&mut self, path: &str, v: &Spanned<i64>) -> usize {
        self.integer_in(path, v, 2..=MAX_STEPS, "an integer N")
    }

    /// An integer in `range`, "`what` in lo..=hi" when it is not (clamped into range so that
    /// checking can go on).
    pub(crate) fn integer_in(
        &mut self,
        path: &str,
        v: &Spanned<i64>,
        range: std::ops::RangeInclusive<i64>,
        what: &str,
    ) -> usize {
        let (lo, hi) = (*range.start(), *range.end());
        if !range.contains(&v.value) {
            let expected = format!("{what} in {lo}..={hi}");
            self.report_at(path, Some(&v.referenced), v.value, &expected);
        }
        v.value.clamp(lo, hi) as usize
    }

    fn report(
        &mut self,
        path: &str,
        loc: &serde_saphyr::Location,
        value: impl ToString,
        expected: &str,
    ) {
        self.report_at(path, Some(loc), value, expected);
    }

    pub(crate) fn report_at(
        &mut self,
        path: &str,
        loc: Option<&serde_saphyr::Location>,
        value: impl ToString,
        expected: &str,
    ) {
        self.problems.push(Problem {
            path: path.to_string(),
            location: loc.and_then(Location::of),
            value: value.to_string(),
            expected: expected.to_string(),
        });
    }

    /// A finite number satisfying `ok`; reports and passes the value through otherwise.
    fn num(&mut self, path: &str, v: &Num, ok: impl Fn(f64) -> bool, expected: &str) -> f64 {
        if !v.value.is_finite() || !ok(v.value) {
            self.report(path, &v.referenced, v.value, expected);
        }
        v.value
    }

    /// `true` or `false`; anything else is reported (and read as false so checking goes on).
    pub(crate) fn flag(&mut self, path: &str, v: &Spanned<RawBool>) -> bool {
        match &v.value {
            RawBool::Bool(b) => *b,
            RawBool::Other(text) => {
                self.report(path, &v.referenced, text, "true or false");
                false
            }
        }
    }

    fn point(&mut self, path: &str, xy: &[f64; 2], loc: &serde_saphyr::Location) -> Point2 {
        if xy.iter().any(|v| !v.is_finite() || v.abs() > 10_000.0) {
            self.report(
                path,
                loc,
                format!("[{}, {}]", xy[0], xy[1]),
                "finite coordinates within ±10000 mm",
            );
        }
        Point2::new(xy[0], xy[1])
    }
}

#[cfg(test)]
mod path_tests {
    #[test]
    fn spanned_segments_are_dropped() {
        assert_eq!(super::clean_path("arc_bc.dc.value"), "arc_bc.dc");
        assert_eq!(
            super::clean_path("search.stages.value[0].colour"),
            "search.stages[0].colour"
        );
        assert_eq!(super::clean_path("arc_bc.?"), "arc_bc");
    }
}
