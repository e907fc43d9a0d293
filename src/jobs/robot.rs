//! The files of a robot (`pulleygen robot`): every passing designed (or its search's best set)
//! as an antagonistic pair with its part files, the parts of each joint stacked on its shaft
//! (one STL per shaft, one body per part), robot.json (the coupling matrices and angles) and
//! robot.svg. Everything is rendered in memory (`RobotRun::files`); the caller writes it as one
//! set.

use crate::analysis::pair::{self, PairAnalysis};
use crate::export::{self, Format, Rendered};
use crate::jobs::RenderError;
use crate::model::Partner;
use crate::part::PartError;
use crate::robot::{self, CouplingAngles, Passing, PassingSource, Robot, coupling, layout};
use crate::search::SearchError;
use crate::spec::Spec;

/// One passing of the robot: its pair and the files of its folder `<joint>-<cable>/`.
#[derive(Debug)]
pub struct PassingRun {
    /// The folder's and the part's name, `<joint>-<cable>`.
    pub name: String,
    /// The pair (`None` when the passing's search kept no set).
    pub analysis: Option<PairAnalysis>,
    /// Whether the pair passed and its part was made (its part files are among `files`).
    pub passed: bool,
    /// report.json and, when `passed`, the part files.
    pub files: Vec<Rendered>,
}

/// What a robot gives.
#[derive(Debug)]
pub struct RobotRun {
    /// Every passing, in the robot file's order.
    pub passings: Vec<PassingRun>,
    /// Parts that collide on a shaft.
    pub collisions: Vec<layout::Collision>,
    /// Parts of one shaft with different bores: (shaft, part, bore, first part, its bore).
    pub bore_mismatches: Vec<(String, String, f64, String, f64)>,
    /// `shafts/<joint>.stl`, one per shaft.
    pub shafts: Vec<Rendered>,
    /// robot.json.
    pub json: Vec<u8>,
    /// robot.svg.
    pub svg: String,
    /// The upper-joint coupling angles before and after compensation.
    pub angles: Vec<CouplingAngles>,
}

impl RobotRun {
    /// Every file of the robot's folder, as paths inside it, in writing order: each passing's
    /// `<joint>-<cable>/…`, `shafts/<joint>.stl`, robot.json, robot.svg.
    pub fn files(&self) -> Vec<(String, &[u8])> {
        let mut out = Vec::new();
        for p in &self.passings {
            for f in &p.files {
                out.push((format!("{}/{}", p.name, f.file_name), f.bytes.as_slice()));
            }
        }
        for f in &self.shafts {
            out.push((format!("shafts/{}", f.file_name), f.bytes.as_slice()));
        }
        out.push(("robot.json".to_string(), self.json.as_slice()));
        out.push(("robot.svg".to_string(), self.svg.as_bytes()));
        out
    }

    /// Every passing designed and passed, no collision, one bore per shaft.
    pub fn passed(&self) -> bool {
        self.passings.iter().all(|p| p.passed)
            && self.collisions.is_empty()
            && self.bore_mismatches.is_empty()
    }
}

/// Whether `path` (inside the robot's folder) is a file or folder `robot` writes: robot.json,
/// robot.svg, `shafts/` and the STLs in it, and in a passing's folder `<p>/` the files a build
/// of the design `<p>` writes (`Format::owns`).
pub fn owns(path: &str) -> bool {
    match path.split_once('/') {
        None => matches!(path, "robot.json" | "robot.svg"),
        Some(("shafts", rest)) => {
            rest.is_empty() || (!rest.contains('/') && rest.ends_with(".stl"))
        }
        Some((passing, rest)) => Format::owns(passing, rest),
    }
}

/// Why a robot could not be run.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// A passing's search failed.
    #[error("the search {spec} of {name}")]
    Search {
        /// The search spec file.
        spec: String,
        /// The passing.
        name: String,
        /// Why (boxed: the search's errors carry their reasons as text).
        #[source]
        source: Box<SearchError>,
    },
    /// A passing's files could not be rendered.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// A shaft's solid could not be made.
    #[error(transparent)]
    Part(#[from] PartError),
    /// A file could not be serialised.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

/// Designs every passing of `robot`, stacks its shafts and renders every file.
pub fn run(robot: &Robot) -> Result<RobotRun, RobotError> {
    let mut passings = Vec::new();
    for p in &robot.passings {
        passings.push(passing(robot, p)?);
    }
    let designed: Vec<Option<&PairAnalysis>> =
        passings.iter().map(|p| p.analysis.as_ref()).collect();
    let heights: Vec<Option<f64>> = designed.iter().map(|a| a.and_then(height)).collect();
    let (shafts, collisions) = layout::shafts(robot, &heights);
    let bores: Vec<Option<f64>> = designed
        .iter()
        .map(|a| a.map(|a| a.first.spec.part.bore_diameter))
        .collect();
    let bore_mismatches = layout::bore_mismatches(&shafts, &bores);
    let shaft_files = shaft_stls(&shafts, &designed)?;
    let residuals: Vec<_> = designed
        .iter()
        .map(|a| a.map(|a| (a.first.validation.rotation.peak.error, a.partner.peak.error)))
        .collect();
    let c = coupling::coupling(robot, &residuals);
    let angles = coupling::angles(robot, &c);
    let json = crate::report::robot::to_bytes(robot, &designed, &shafts, &c, &angles)?;
    let svg = crate::render::robot::render(&robot.name, &c, &angles, &shafts);
    Ok(RobotRun {
        passings,
        collisions,
        bore_mismatches,
        shafts: shaft_files,
        json,
        svg,
        angles,
    })
}

/// One passing designed as a pair, with its files.
fn passing(robot: &Robot, p: &Passing) -> Result<PassingRun, RobotError> {
    let name = robot.passing_name(p);
    let Some(spec) = design_spec(p, &name)? else {
        return Ok(PassingRun {
            name,
            analysis: None,
            passed: false,
            files: Vec::new(),
        });
    };
    let partner = spec
        .partner
        .unwrap_or_else(|| Partner::mirror_of(&spec.design));
    let analysis = pair::analyse(spec, partner);
    let passed = analysis.passed() && analysis.built.is_some();
    let files = crate::jobs::pair::render(&analysis, &Format::ALL, passed)?;
    Ok(PassingRun {
        name,
        analysis: Some(analysis),
        passed,
        files,
    })
}

/// The passing's pulley spec, named after it: the spec itself, or a search's best set
/// (`None` when the search kept no set).
fn design_spec(p: &Passing, name: &str) -> Result<Option<Spec>, RobotError> {
    let mut spec = match &p.source {
        PassingSource::Design(s) => (**s).clone(),
        PassingSource::Search(s) => {
            let result = crate::search::run(s, &()).map_err(|source| RobotError::Search {
                spec: p.spec_file.0.clone(),
                name: name.to_string(),
                source: Box::new(source),
            })?;
            let Some(best) = result.best else {
                return Ok(None);
            };
            let steps = result
                .stages
                .last()
                .map_or(s.base.solver.steps, |st| st.steps);
            crate::search::spec_of(s, &best.set, steps, "")
        }
    };
    spec.name = name.to_string();
    Ok(Some(spec))
}

/// The height of a pair's part on its shaft.
fn height(a: &PairAnalysis) -> Option<f64> {
    a.built.as_ref().map(|b| b.print.height)
}

/// Each shaft's parts in the body frame, stacked at their heights, as one STL per shaft.
fn shaft_stls(
    shafts: &[robot::Shaft],
    designed: &[Option<&PairAnalysis>],
) -> Result<Vec<Rendered>, RobotError> {
    let mut files = Vec::new();
    for s in shafts {
        let mut solids = Vec::new();
        for p in &s.parts {
            let Some(b) = designed[p.passing].and_then(|a| a.built.as_ref()) else {
                continue;
            };
            solids.push((layout::body_frame_solid(&b.part)?, p.bottom));
        }
        let mut bytes = Vec::new();
        export::stl::write(&layout::assembly(&solids), &mut bytes)?;
        files.push(Rendered::new(format!("{}.stl", s.joint), bytes));
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_robots_own_files() {
        for own in [
            "robot.json",
            "robot.svg",
            "shafts/",
            "shafts/elbow.stl",
            "a-b/report.json",
            "a-b/a-b.stl",
        ] {
            assert!(super::owns(own), "{own}");
        }
        for other in [
            "notes.md",
            "shafts/x.txt",
            "shafts/a/b.stl",
            "a-b/c-d.stl",
            "a-b/notes.md",
            "a-b/",
        ] {
            assert!(!super::owns(other), "{other}");
        }
    }
}
