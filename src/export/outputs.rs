//! What each command writes, in one place. Every file is rendered in memory first (a
//! `Rendered`: name and bytes) and written atomically by the command once all of them are made.
//!
//! `build SPEC` writes into `DIR/<name>/` (`Format`): `report.json` always (`export::report`),
//! and when the part could be made and passed validation `<name>.dxf` (`export::dxf`, the
//! plates), `<name>.stl` (`export::stl`, the solid), `<name>.svg` (`export::svg`, the
//! drawing), `<name>.step` (`export::step`, the solid for CAD), `<name>.3mf` (`export::threemf`, the same solid for slicers) and `<name>-cut.svg`
//! (`export::cut_svg`, the DXF's plates as a laser cut SVG); `pipeline::render` turns an
//! analysis into these.
//!
//! `optimize SEARCH` writes into `DIR/<name>/` (`search_files`): per stage `stage-N.csv`,
//! `stage-N-l_oc.svg` and `stage-N-dc.svg`; `summary.json`; `best.yaml` when a set survived
//! the last stage; `refined.yaml` with a refinement; `pareto.csv`, `pareto-radius.svg` and
//! `pareto-ey.svg` with a Pareto front (`export::search`).

use super::search::json::SearchSummary;
use super::search::plot::{self, Size};
use super::search::{csv, figures, json};
use crate::search::{self, Param, SearchResult, SearchSpec};
use crate::spec::emit;
use std::io;

/// One rendered output: file name (inside `DIR/<name>/`) and bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// The file's name inside the command's output folder.
    pub file_name: String,
    /// The whole file.
    pub bytes: Vec<u8>,
}

impl Rendered {
    fn new(file_name: impl Into<String>, bytes: impl Into<Vec<u8>>) -> Self {
        Rendered {
            file_name: file_name.into(),
            bytes: bytes.into(),
        }
    }
}

/// The output kinds `build` can write.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Format {
    /// `<name>.dxf`: the sheet plates.
    Dxf,
    /// `<name>.stl`: the solid.
    Stl,
    /// `<name>.svg`: the drawing.
    Svg,
    /// `report.json`: the report (written whatever the validation found).
    Json,
    /// `<name>.step`: the solid as a STEP AP214 B-rep (planar faces).
    Step,
    /// `<name>.3mf`: the solid as a 3MF package (mm, the object named after the design).
    ThreeMf,
    /// `<name>-cut.svg`: the plates as a 1:1 laser cut SVG.
    CutSvg,
}

impl Format {
    /// Every format, in the order `build` renders them.
    pub const ALL: [Format; 7] = [
        Format::Dxf,
        Format::Stl,
        Format::Svg,
        Format::Json,
        Format::Step,
        Format::ThreeMf,
        Format::CutSvg,
    ];

    /// The format's name on the command line and in messages.
    pub fn name(self) -> &'static str {
        match self {
            Format::Dxf => "dxf",
            Format::Stl => "stl",
            Format::Svg => "svg",
            Format::Json => "json",
            Format::Step => "step",
            Format::ThreeMf => "3mf",
            Format::CutSvg => "cut-svg",
        }
    }

    /// The file name this format gets for a design called `name`.
    pub fn file_name(self, name: &str) -> String {
        match self {
            Format::Json => "report.json".into(),
            Format::CutSvg => format!("{name}-cut.svg"),
            other => format!("{name}.{}", other.name()),
        }
    }
}

/// Every file of a search, in the order listed above.
pub fn search_files(spec: &SearchSpec, r: &SearchResult) -> io::Result<Vec<Rendered>> {
    let mut files = Vec::new();
    for (i, (stage, stage_spec)) in r.stages.iter().zip(&spec.stages).enumerate() {
        let n = i + 1;
        files.push(Rendered::new(
            format!("stage-{n}.csv"),
            csv::stage_bytes(stage),
        ));
        for p in [Param::LOc, Param::Dc] {
            let svg = plot::stage_error_against(stage, n, stage_spec.rank, p);
            files.push(Rendered::new(format!("stage-{n}-{}.svg", p.name()), svg));
        }
    }
    let mut summary = Vec::new();
    json::write(&SearchSummary::of(spec, r), &mut summary)?;
    files.push(Rendered::new("summary.json", summary));
    let last_steps = r.stages.last().map_or(spec.base.solver.steps, |s| s.steps);
    if let Some(best) = &r.best {
        let best_spec = search::spec_of(spec, &best.set, last_steps, "-best");
        let comment = format!(
            "Best set of the staged search {} (last stage, N = {}): {}",
            spec.base.name,
            last_steps,
            figures(best)
        );
        files.push(Rendered::new(
            "best.yaml",
            emit::to_yaml(&best_spec, &comment),
        ));
    }
    if let Some(refined) = &r.refinement {
        let s = search::spec_of(spec, &refined.best.set, refined.steps, "-refined");
        let comment = format!(
            "Nelder–Mead refinement of the staged search {} (N = {}): {}\n|{}| {:.6} mm below the grid optimum",
            spec.base.name,
            refined.steps,
            figures(&refined.best),
            refined.metric.name(),
            refined.improvement()
        );
        files.push(Rendered::new("refined.yaml", emit::to_yaml(&s, &comment)));
    }
    if let Some(front) = &r.pareto {
        let mut table = Vec::new();
        csv::write_pareto(front, &mut table)?;
        files.push(Rendered::new("pareto.csv", table));
        files.push(Rendered::new(
            "pareto-radius.svg",
            plot::pareto_against(front, Size::BoundingRadius),
        ));
        files.push(Rendered::new(
            "pareto-ey.svg",
            plot::pareto_against(front, Size::AbsEy),
        ));
    }
    Ok(files)
}
