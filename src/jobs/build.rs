//! The files of one design: report.json always, and the part files (DXF, STL, SVG drawing, STEP,
//! 3MF, cut SVG, shop drawing) when asked, each rendered in memory from an `Analysis` (a pair adds its panel
//! and its report section), in the order of `Format::ALL`.

use crate::analysis::{Analysis, BuiltPart};
use crate::check::Validation;
use crate::export::{self, Format, Rendered};
use crate::tolerance::Budget;

/// Why one output could not be rendered.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// Writing the named output failed.
    #[error("cannot render {0}")]
    Io(&'static str, #[source] std::io::Error),
    /// The DXF writer failed.
    #[error("cannot render the DXF: {0}")]
    Dxf(#[from] export::dxf::DxfError),
    /// The named output needs a part and there is none.
    #[error("cannot render {0}: the design has no part (unsatisfied or invalid)")]
    NoPart(&'static str),
}

/// What a design's files are rendered from: the first (or only) groove's analysis, the
/// findings and the part. For a single groove they are the analysis's own; for a pair, the
/// pair's validation and its two-groove part (`Job::exported`).
#[derive(Clone, Copy, Debug)]
pub struct Exported<'a> {
    /// The groove's analysis: spec, profile, outline, error figures, methods, budget.
    pub analysis: &'a Analysis,
    /// The findings the files report.
    pub validation: &'a Validation,
    /// The part the part files are made of.
    pub built: Option<&'a BuiltPart>,
}

impl<'a> Exported<'a> {
    /// A single groove: the analysis's own findings and part.
    pub fn of(analysis: &'a Analysis) -> Exported<'a> {
        Exported {
            analysis,
            validation: &analysis.validation,
            built: analysis.built.as_ref(),
        }
    }
}

/// Renders the report (always) and, when `part_files` is set, the part files among `formats`,
/// in the order of `Format::ALL`.
pub fn render(
    analysis: &Analysis,
    formats: &[Format],
    part_files: bool,
) -> Result<Vec<Rendered>, RenderError> {
    render_with(Exported::of(analysis), formats, part_files, None)
}

/// What an antagonistic pair adds to its first groove's outputs: the drawing's pair panel and
/// the report's `partner` section.
#[derive(Clone, Copy, Debug)]
pub struct PairOutputs<'a> {
    /// Both grooves for the drawing.
    pub drawing: &'a crate::render::drawing::PairPanel<'a>,
    /// The report's `partner` value.
    pub report: &'a serde_json::Value,
}

/// `render`, with a pair's additions when `pair` is given.
pub fn render_with(
    exported: Exported,
    formats: &[Format],
    part_files: bool,
    pair: Option<PairOutputs>,
) -> Result<Vec<Rendered>, RenderError> {
    let part = PartFiles {
        name: &exported.analysis.spec.name,
        built: exported.built,
        status: status_word(
            exported.validation.passed(),
            exported.validation.count(crate::check::Severity::Error),
        ),
    };
    render_set(&part, formats, part_files, &PulleyFiles { exported, pair })
}

/// What the part files are made of, whichever kind of design gave the part.
#[derive(Clone, Debug)]
pub struct PartFiles<'a> {
    /// The design's name (the files' names, the STEP's product).
    pub name: &'a str,
    /// The part, when one was made.
    pub built: Option<&'a BuiltPart>,
    /// The verdict the shop drawing's title block writes.
    pub status: String,
}

/// The files a kind of design renders itself: report.json and the drawing.
pub trait DesignFiles {
    /// report.json.
    fn report(&self) -> std::io::Result<Vec<u8>>;
    /// The SVG drawing.
    fn drawing(&self) -> std::io::Result<Vec<u8>>;
}

/// A decoupling pulley's (or pair's) report and drawing.
struct PulleyFiles<'a> {
    exported: Exported<'a>,
    pair: Option<PairOutputs<'a>>,
}

impl DesignFiles for PulleyFiles<'_> {
    fn report(&self) -> std::io::Result<Vec<u8>> {
        let budget = self.exported.analysis.budget();
        report(self.exported, budget, self.pair.map(|p| p.report))
    }

    fn drawing(&self) -> std::io::Result<Vec<u8>> {
        let budget = self.exported.analysis.budget();
        render_svg(self.exported, budget, self.pair.map(|p| p.drawing))
    }
}

/// The one renderer of a design's files: report.json (always) and, when `part_files` is set,
/// the drawing of `design` and the part files of `part` among `formats`, in the order of
/// `Format::ALL`.
pub fn render_set(
    part: &PartFiles,
    formats: &[Format],
    part_files: bool,
    design: &dyn DesignFiles,
) -> Result<Vec<Rendered>, RenderError> {
    let mut out = Vec::new();
    for format in Format::ALL.into_iter().filter(|f| formats.contains(f)) {
        if format != Format::Json && !part_files {
            continue;
        }
        let io = |e| RenderError::Io(format.name(), e);
        let bytes = match format {
            Format::Json => design.report().map_err(io)?,
            Format::Svg => design.drawing().map_err(io)?,
            Format::Dxf => render_dxf(part)?,
            Format::Stl => render_stl(part)?,
            Format::Step => render_step(part)?,
            Format::ThreeMf => render_3mf(part)?,
            Format::CutSvg => render_cut_svg(part)?,
            Format::Shop => render_shop(part)?,
        };
        out.push(Rendered {
            file_name: format.file_name(part.name),
            bytes,
        });
    }
    Ok(out)
}

/// report.json of an analysis (what `check --json` prints and `build` writes).
pub fn render_report(a: &Analysis) -> std::io::Result<Vec<u8>> {
    report(Exported::of(a), a.budget(), None)
}

/// report.json of `exported` with the given tolerance budget and, for a pair, its `partner`
/// section.
pub fn report(
    exported: Exported,
    budget: Option<&Budget>,
    partner: Option<&serde_json::Value>,
) -> std::io::Result<Vec<u8>> {
    let a = exported.analysis;
    let mut bytes = Vec::new();
    let sections = crate::report::ReportSections {
        outline: Some(&a.polygon.points),
        validation: Some(exported.validation),
        methods: a.methods.as_ref(),
        wraps: a.validation.rotation.wraps.as_ref(),
        tolerance: budget,
        print: exported.built.map(|b| (&b.print, b.extent)),
        e_peak_built: a.validation.figures.corners.built_peak(),
        partner,
    };
    crate::report::write(
        &a.spec,
        &a.profile,
        &a.reported.errors,
        sections,
        &mut bytes,
    )?;
    bytes.push(b'\n');
    Ok(bytes)
}

fn built<'a>(g: &PartFiles<'a>, what: &'static str) -> Result<&'a BuiltPart, RenderError> {
    g.built.ok_or(RenderError::NoPart(what))
}

fn render_dxf(g: &PartFiles) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    export::dxf::write(&built(g, "dxf")?.plates, &mut bytes)?;
    Ok(bytes)
}

fn render_stl(g: &PartFiles) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    export::stl::write(&built(g, "stl")?.solid.mesh, &mut bytes)
        .map_err(|e| RenderError::Io("stl", e))?;
    Ok(bytes)
}

fn render_step(g: &PartFiles) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    let b = built(g, "step")?;
    export::step::write(&b.solid.brep, g.name, &mut bytes)
        .map_err(|e| RenderError::Io("step", e))?;
    Ok(bytes)
}

fn render_3mf(g: &PartFiles) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    export::threemf::write(&built(g, "3mf")?.solid.mesh, g.name, &mut bytes)
        .map_err(|e| RenderError::Io("3mf", e))?;
    Ok(bytes)
}

fn render_cut_svg(g: &PartFiles) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    export::cut_svg::write(&built(g, "cut-svg")?.plates, &mut bytes)
        .map_err(|e| RenderError::Io("cut-svg", e))?;
    Ok(bytes)
}

fn render_shop(g: &PartFiles) -> Result<Vec<u8>, RenderError> {
    let b = built(g, "shop")?;
    let input = crate::render::drawing::shop::ShopInput {
        name: g.name,
        part: &b.part,
        plates: &b.plates,
        print: &b.print,
        extent: b.extent,
        status: &g.status,
    };
    let mut bytes = Vec::new();
    crate::render::drawing::shop::write(&input, &mut bytes)
        .map_err(|e| RenderError::Io("shop", e))?;
    Ok(bytes)
}

/// The verdict as the title blocks write it: passed, or the number of errors.
pub fn status_word(passed: bool, errors: usize) -> String {
    if passed {
        "PASSED".to_string()
    } else {
        format!("FAILED: {errors} error(s)")
    }
}

fn render_svg(
    exported: Exported,
    budget: Option<&Budget>,
    pair: Option<&crate::render::drawing::PairPanel>,
) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let a = exported.analysis;
    let poly = &a.polygon;
    let design = &a.profile.design;
    let angles = crate::render::drawing::routing_angles(design);
    let cables = crate::cable::cable_paths(&poly.points, design, &angles);
    let input = crate::render::drawing::DrawingInput {
        name: &a.spec.name,
        profile: &a.profile,
        errors: &a.reported.errors,
        outline: &a.outline,
        validation: exported.validation,
        cables: &cables,
        upper_pulley_radius: a.spec.upper_pulley_radius,
        methods: a.methods.as_ref(),
        friction: a.spec.part.cable_friction,
        tolerance: budget,
        pair,
    };
    crate::render::drawing::write(&input, &mut bytes)?;
    Ok(bytes)
}
