//! What each command writes, in one place. Every file is rendered in memory first (a
//! `Rendered`: name and bytes) and written atomically by the command once all of them are made.
//!
//! `build SPEC` writes into `DIR/<name>/` (`Format`): `report.json` always (`report`),
//! and when the part could be made and passed validation `<name>.dxf` (`export::dxf`, the
//! plates), `<name>.stl` (`export::stl`, the solid), `<name>.svg` (`render::drawing`, the
//! drawing), `<name>.step` (`export::step`, the solid for CAD), `<name>.3mf` (`export::threemf`, the same solid for slicers) and `<name>-cut.svg`
//! (`export::cut_svg`, the DXF's plates as a laser cut SVG) and `<name>-shop.svg`
//! (`render::drawing::shop`, the shop drawing); `jobs::render` turns an analysis into these.
//! `optimize SEARCH` writes the files of `jobs::optimize`. Each command writes its set through
//! `export::write::write_set`, which swaps the whole folder in and removes the command's own
//! earlier files the new set does not have (`Format::owns` for a build).

/// One rendered output: file name (inside `DIR/<name>/`) and bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// The file's path inside the command's output folder ('/'-separated; each component obeys
    /// `spec::is_path_name`).
    pub file_name: String,
    /// The whole file.
    pub bytes: Vec<u8>,
}

impl Rendered {
    /// A file named `file_name` with `bytes`.
    pub fn new(file_name: impl Into<String>, bytes: impl Into<Vec<u8>>) -> Self {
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
    /// `<name>-shop.svg`: the shop drawing, the part's sizes for making and inspecting it.
    Shop,
}

impl Format {
    /// Every format, in the order `build` renders them.
    pub const ALL: [Format; 8] = [
        Format::Dxf,
        Format::Stl,
        Format::Svg,
        Format::Json,
        Format::Step,
        Format::ThreeMf,
        Format::CutSvg,
        Format::Shop,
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
            Format::Shop => "shop",
        }
    }

    /// Whether `path` (inside a design's folder `DIR/<name>/`) is a file `build` writes there:
    /// the others are the user's, and the output writer keeps them.
    pub fn owns(name: &str, path: &str) -> bool {
        Format::ALL.iter().any(|f| f.file_name(name) == path)
    }

    /// The file name this format gets for a design called `name`.
    pub fn file_name(self, name: &str) -> String {
        match self {
            Format::Json => "report.json".into(),
            Format::CutSvg => format!("{name}-cut.svg"),
            Format::Shop => format!("{name}-shop.svg"),
            other => format!("{name}.{}", other.name()),
        }
    }
}
