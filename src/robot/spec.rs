//! The robot spec (format version 1): file → validated `Robot`, with every passing's pulley or
//! search spec loaded.
//!
//! Takes the robot file; gives a `Robot` whose joints run base → tip, whose cables each drive
//! one joint above the base as a pair, and whose passings (one per joint a cable passes, i.e.
//! every joint below the one it drives) each hold a pulley spec or a search spec read relative
//! to the robot file, with the joint's pulley radius and range. Every problem is a located
//! `SpecError` (file, key path, line and column, value, what is allowed), all of them at once;
//! a passing's own spec reports its own file.

use crate::geom::eps;
use crate::search::spec::SearchSpec;
use crate::spec::{self, Checker, SpecError, SpecLocation, parse_yaml, read_text};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobot {
    pulleygen: Spanned<i64>,
    robot: Spanned<String>,
    joints: Vec<RawRobotJoint>,
    cables: Vec<RawRobotCable>,
    passings: Vec<RawPassing>,
    #[serde(default)]
    shaft_clearance: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobotJoint {
    name: Spanned<String>,
    pulley_radius: Spanned<f64>,
    range_deg: Spanned<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobotCable {
    drives: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPassing {
    joint: Spanned<String>,
    cable: Spanned<String>,
    spec: Spanned<String>,
    #[serde(default)]
    z: Option<Spanned<f64>>,
}

/// A joint, base first.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Its name (unique).
    pub name: String,
    /// r: the cable-centreline radius of its pulley, which every cable passing it wraps (mm).
    pub pulley_radius: f64,
    /// Its range Θ (radians).
    pub range: f64,
}

/// Where a passing's design comes from.
#[derive(Clone, Debug)]
pub enum PassingSource {
    /// A pulley spec (a `partner:` is added when it has none: its pins mirrored).
    Design(Box<spec::Spec>),
    /// A search spec: its best set is built.
    Search(Box<SearchSpec>),
}

/// One pulley design: a cable pair passing a joint below the one it drives.
#[derive(Clone, Debug)]
pub struct Passing {
    /// The joint passed (index into `Robot::joints`).
    pub joint: usize,
    /// The cable (index into `Robot::cables`).
    pub cable: usize,
    /// The spec file as the robot file names it, and resolved.
    pub spec_file: (String, PathBuf),
    /// Its design or search.
    pub source: PassingSource,
    /// The part's axial position on the shaft (mm, its hub face), when the robot file gives it.
    pub z: Option<f64>,
    /// Where the passing is in the robot file.
    pub location: Option<SpecLocation>,
}

/// A validated robot.
#[derive(Clone, Debug)]
pub struct Robot {
    /// The robot file.
    pub file: PathBuf,
    /// Its name (names the output folder).
    pub name: String,
    /// Base → tip.
    pub joints: Vec<Joint>,
    /// The joint each cable pair drives (indices into `joints`, never 0); a cable is named
    /// after it.
    pub cables: Vec<usize>,
    /// Every (joint passed, cable) design, in the file's order.
    pub passings: Vec<Passing>,
    /// Axial gap between neighbouring parts on a shaft (mm).
    pub shaft_clearance: f64,
}

impl Robot {
    /// The name of cable `k`: the joint it drives.
    pub fn cable_name(&self, k: usize) -> &str {
        &self.joints[self.cables[k]].name
    }

    /// The folder name of a passing: `<joint>-<cable>`.
    pub fn passing_name(&self, p: &Passing) -> String {
        format!("{}-{}", self.joints[p.joint].name, self.cable_name(p.cable))
    }
}

/// Default `shaft_clearance` (mm).
pub const SHAFT_CLEARANCE: f64 = 1.0;

/// Reads and validates the robot at `path` and every passing's spec.
pub fn load(path: &Path) -> Result<Robot, SpecError> {
    parse(&read_text(path)?, path)
}

/// Validates the robot text `text` of the file `path` (the passings' specs are read relative
/// to its folder).
pub fn parse(text: &str, path: &Path) -> Result<Robot, SpecError> {
    crate::spec::kind::expect(text, crate::spec::kind::FileKind::Robot, path)?;
    let raw: RawRobot = parse_yaml(text, path)?;
    let mut c = Checker::default();
    let robot = check(&raw, path, &mut c)?;
    if c.problems.is_empty() {
        Ok(robot)
    } else {
        Err(SpecError::Invalid {
            file: path.to_path_buf(),
            problems: c.problems,
        })
    }
}

fn check(raw: &RawRobot, path: &Path, c: &mut Checker) -> Result<Robot, SpecError> {
    if raw.pulleygen.value != spec::FORMAT_VERSION {
        let expected = "1 (the only format version this build reads)";
        c.report(
            "pulleygen",
            &raw.pulleygen.referenced,
            raw.pulleygen.value,
            expected,
        );
    }
    let name = &raw.robot;
    c.path_name("robot", name, "it names the output folder");
    let joints = joints(raw, c);
    let cables = cables(raw, &joints, c);
    let passings = passings(raw, path, &joints, &cables, c)?;
    missing_passings(raw, &joints, &cables, &passings, c);
    let shaft_clearance = match &raw.shaft_clearance {
        Some(v) if !(v.value.is_finite() && (0.0..=100.0).contains(&v.value)) => {
            c.report(
                "shaft_clearance",
                &v.referenced,
                v.value,
                "a gap in [0, 100] mm",
            );
            SHAFT_CLEARANCE
        }
        Some(v) => v.value,
        None => SHAFT_CLEARANCE,
    };
    Ok(Robot {
        file: path.to_path_buf(),
        name: name.value.clone(),
        joints,
        cables,
        passings,
        shaft_clearance,
    })
}

fn joints(raw: &RawRobot, c: &mut Checker) -> Vec<Joint> {
    let mut out: Vec<Joint> = Vec::new();
    for (i, j) in raw.joints.iter().enumerate() {
        let at = format!("joints[{i}]");
        let what_for = "it names the passing folders <joint>-<cable>/ and shafts/<joint>.stl";
        c.path_name(&format!("{at}.name"), &j.name, what_for);
        if out.iter().any(|o| o.name == j.name.value) {
            let expected = "a name no other joint has";
            c.report(
                &format!("{at}.name"),
                &j.name.referenced,
                &j.name.value,
                expected,
            );
        }
        let r = j.pulley_radius.value;
        if !(r.is_finite() && r > 0.0 && r <= 1000.0) {
            let expected = "a radius in (0, 1000] mm";
            c.report(
                &format!("{at}.pulley_radius"),
                &j.pulley_radius.referenced,
                r,
                expected,
            );
        }
        let range = j.range_deg.value;
        if !(range.is_finite() && range > 0.0 && range <= 180.0) {
            let expected = "a joint range in (0, 180] degrees";
            c.report(
                &format!("{at}.range_deg"),
                &j.range_deg.referenced,
                range,
                expected,
            );
        }
        out.push(Joint {
            name: j.name.value.clone(),
            pulley_radius: r,
            range: range.to_radians(),
        });
    }
    if out.len() < 2 {
        c.report_at(
            "joints",
            None,
            out.len(),
            "at least two joints (base → tip)",
        );
    }
    out
}

fn joint_index(joints: &[Joint], name: &str) -> Option<usize> {
    joints.iter().position(|j| j.name == name)
}

fn names(joints: &[Joint]) -> String {
    joints
        .iter()
        .map(|j| j.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

fn cables(raw: &RawRobot, joints: &[Joint], c: &mut Checker) -> Vec<usize> {
    let mut out = Vec::new();
    for (i, cable) in raw.cables.iter().enumerate() {
        let path = format!("cables[{i}].drives");
        let (v, loc) = (&cable.drives.value, &cable.drives.referenced);
        match joint_index(joints, v) {
            None => c.report(
                &path,
                loc,
                v,
                &format!("one of the joints: {}", names(joints)),
            ),
            Some(0) => c.report(
                &path,
                loc,
                v,
                "a joint above the base: the base joint's cable passes no joint, so it needs \
                 no compensation",
            ),
            Some(j) if out.contains(&j) => c.report(
                &path,
                loc,
                v,
                "a joint no other cable drives (one pair per joint)",
            ),
            Some(j) => out.push(j),
        }
    }
    out
}

fn passings(
    raw: &RawRobot,
    path: &Path,
    joints: &[Joint],
    cables: &[usize],
    c: &mut Checker,
) -> Result<Vec<Passing>, SpecError> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut out: Vec<Passing> = Vec::new();
    for (i, p) in raw.passings.iter().enumerate() {
        let at = format!("passings[{i}]");
        let joint = joint_index(joints, &p.joint.value);
        if joint.is_none() {
            let expected = format!("one of the joints: {}", names(joints));
            c.report(
                &format!("{at}.joint"),
                &p.joint.referenced,
                &p.joint.value,
                &expected,
            );
        }
        let cable = cables.iter().position(|&j| joints[j].name == p.cable.value);
        if cable.is_none() {
            let known: Vec<&str> = cables.iter().map(|&j| joints[j].name.as_str()).collect();
            let expected = format!(
                "one of the cables (named by the joint each drives): {}",
                known.join(", ")
            );
            c.report(
                &format!("{at}.cable"),
                &p.cable.referenced,
                &p.cable.value,
                &expected,
            );
        }
        let (Some(joint), Some(cable)) = (joint, cable) else {
            continue;
        };
        if joint >= cables[cable] {
            let expected = format!(
                "a joint below {} (the cable {} passes {})",
                joints[cables[cable]].name,
                p.cable.value,
                names(&joints[..cables[cable]])
            );
            c.report(
                &format!("{at}.joint"),
                &p.joint.referenced,
                &p.joint.value,
                &expected,
            );
            continue;
        }
        if out.iter().any(|o| o.joint == joint && o.cable == cable) {
            let expected = "one passing per joint and cable";
            c.report(
                &format!("{at}.joint"),
                &p.joint.referenced,
                &p.joint.value,
                expected,
            );
            continue;
        }
        let part = format!("{}-{}", p.joint.value, p.cable.value);
        if part.len() > spec::MAX_NAME_LEN {
            let expected = format!(
                "a part name <joint>-<cable> of at most {} characters (it names the passing's \
                 folder and files): shorten the joint names",
                spec::MAX_NAME_LEN
            );
            c.report(&at, &p.joint.referenced, format!("{part:?}"), &expected);
        }
        let file = dir.join(&p.spec.value);
        let source = load_source(&file)?;
        check_joint(&source, &joints[joint], &at, &p.spec, c);
        check_upper(&source, &joints[cables[cable]], &at, &p.spec, c);
        if let Some(z) = &p.z {
            if !(z.value.is_finite() && (0.0..=10_000.0).contains(&z.value)) {
                c.report(
                    &format!("{at}.z"),
                    &z.referenced,
                    z.value,
                    "a shaft position in [0, 10000] mm",
                );
            }
        }
        out.push(Passing {
            joint,
            cable,
            spec_file: (p.spec.value.clone(), file),
            source,
            z: p.z.as_ref().map(|z| z.value),
            location: SpecLocation::of(&p.joint.referenced),
        });
    }
    Ok(out)
}

/// A pulley spec, or a search spec when the file has a top-level `search:`.
fn load_source(file: &Path) -> Result<PassingSource, SpecError> {
    let text = read_text(file)?;
    if text.lines().any(|l| l.starts_with("search:")) {
        Ok(PassingSource::Search(Box::new(crate::search::spec::parse(
            &text, file,
        )?)))
    } else {
        Ok(PassingSource::Design(Box::new(spec::parse(&text, file)?)))
    }
}

/// The passing's spec must be made for its joint: r1 the joint's pulley radius, Θ its range.
fn check_joint(
    source: &PassingSource,
    joint: &Joint,
    at: &str,
    spec: &Spanned<String>,
    c: &mut Checker,
) {
    let design = match source {
        PassingSource::Design(s) => &s.design,
        PassingSource::Search(s) => &s.base.design,
    };
    let same = |a: f64, b: f64| (a - b).abs() <= eps::RELATIVE_TIE * b.abs().max(1.0);
    if !same(design.r1, joint.pulley_radius) || !same(design.range, joint.range) {
        let value = format!(
            "{} (joint.pulley_radius {}, joint.range_deg {})",
            spec.value,
            design.r1,
            design.range.to_degrees()
        );
        let expected = format!(
            "a spec for the joint {}: joint.pulley_radius {} and joint.range_deg {}",
            joint.name,
            joint.pulley_radius,
            joint.range.to_degrees()
        );
        c.report(&format!("{at}.spec"), &spec.referenced, value, &expected);
    }
}

/// The passing's spec must predict the coupling on the joint its cable drives: its
/// `joint.upper_pulley_radius` is that joint's pulley radius (the coupling angle is e_peak over
/// it, so another radius misstates every figure of the part).
fn check_upper(
    source: &PassingSource,
    driven: &Joint,
    at: &str,
    spec: &Spanned<String>,
    c: &mut Checker,
) {
    let upper = match source {
        PassingSource::Design(s) => s.upper_pulley_radius,
        PassingSource::Search(s) => s.base.upper_pulley_radius,
    };
    if (upper - driven.pulley_radius).abs() > eps::RELATIVE_TIE * driven.pulley_radius.max(1.0) {
        let value = format!("{} (joint.upper_pulley_radius {upper})", spec.value);
        let expected = format!(
            "a spec whose joint.upper_pulley_radius is {}, the pulley radius of the joint {} its \
             cable drives",
            driven.pulley_radius, driven.name
        );
        c.report(&format!("{at}.spec"), &spec.referenced, value, &expected);
    }
}

/// Every joint below the one a cable drives needs a passing.
fn missing_passings(
    raw: &RawRobot,
    joints: &[Joint],
    cables: &[usize],
    passings: &[Passing],
    c: &mut Checker,
) {
    for (k, &driven) in cables.iter().enumerate() {
        for j in 0..driven {
            if passings.iter().any(|p| p.joint == j && p.cable == k) {
                continue;
            }
            let i = raw
                .cables
                .iter()
                .position(|r| r.drives.value == joints[driven].name)
                .unwrap_or(k);
            let expected = format!(
                "a passing for every joint it passes: add {{joint: {}, cable: {}, spec: …}} \
                 to passings",
                joints[j].name, joints[driven].name
            );
            c.report(
                &format!("cables[{i}]"),
                &raw.cables[i].drives.referenced,
                format!(
                    "{} passes {} with no passing",
                    joints[driven].name, joints[j].name
                ),
                &expected,
            );
        }
    }
}
