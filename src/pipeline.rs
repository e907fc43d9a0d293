//! The whole pipeline for one spec: solve → close the outline → validate → render the outputs.
//!
//! Takes a validated `Spec`; gives an `Analysis` (profile, outline as exported, validation) and,
//! from it, the bytes of every requested output file. Nothing is written here: the caller
//! writes the files (atomically) once all of them rendered, so a failure leaves nothing half-made.

use crate::compare::{self, Comparison};
use crate::export;
use crate::part::{self, Mesh, Part, Plates};
use crate::profile::outline::{self, Outline};
use crate::profile::{self, Profile};
use crate::spec::Spec;
use crate::validate::{self, Check, CornerFigures, Finding, Limits, Severity, Validation};

pub use crate::export::outputs::{Format, Rendered};

/// A solved and checked spec.
#[derive(Clone, Debug)]
pub struct Analysis {
    pub spec: Spec,
    pub profile: Profile,
    pub outline: Outline,
    /// Validation findings, including the part's when it could not be made.
    pub validation: Validation,
    /// The manufacturable part (`None` when unsatisfied or when it could not be made).
    pub made: Option<Made>,
    /// Both methods on the same pins, each on its own sharp outline.
    pub methods: Comparison,
}

/// The part and what the exporters serialise: the 3D solid and the sheet plates.
#[derive(Clone, Debug)]
pub struct Made {
    pub part: Part,
    pub mesh: Mesh,
    pub plates: Plates,
}

impl Analysis {
    /// True when the profile is satisfied and validation found no error.
    pub fn passed(&self) -> bool {
        self.profile.satisfied() && self.validation.passed()
    }
}

/// Solves, closes and validates `spec`; with `part.round_corners` the outline is rounded to the
/// cable's bend radius and validated again. When the exported outline is not the method's own
/// step record (the envelope method, whose design law is only the construction, or a rounded
/// outline) the error figures are replaced by those of the independent rotation check.
pub fn analyse(spec: Spec) -> Analysis {
    let mut profile = profile::solve(&spec.design, &spec.solver);
    let limits = Limits::from_part(&spec.part);
    let sharp = outline::close(&profile);
    let mut validation = validate::run(&profile, &sharp, &limits);
    let sharp_poly = sharp.polyline(limits.chord_tolerance);
    let methods = compare::compare_with(
        &profile,
        &sharp_poly,
        &validation.rotation,
        limits.chord_tolerance,
    );
    let outline = if spec.part.round_corners && profile.satisfied() {
        round_outline(&profile, sharp, &limits, &mut validation)
    } else {
        sharp
    };
    if !profile.record_describes(&outline) && profile.satisfied() {
        profile.summary.errors = validation.rotation.error_figures();
    }
    let made = if profile.satisfied() {
        make_part(&outline, &spec, &mut validation)
    } else {
        None
    };
    Analysis {
        spec,
        profile,
        outline,
        validation,
        made,
        methods,
    }
}

/// The outline rounded to the cable's bend radius, validated in place of the sharp one; the
/// corner figures stay those of the sharp outline (what the rounding changed). When the outline
/// cannot be rounded that is an error finding and the sharp outline stays.
fn round_outline(
    profile: &Profile,
    sharp: Outline,
    limits: &Limits,
    validation: &mut Validation,
) -> Outline {
    // The corner check rounded the sharp outline already.
    let corners = &mut validation.figures.corners;
    let Some(poly) = corners.rounded.take() else {
        let why = corners.not_rounded.clone().unwrap_or_default();
        validation.findings.insert(
            0,
            Finding {
                check: Check::Corners,
                severity: Severity::Error,
                message: format!("part.round_corners: the outline cannot be rounded: {why}"),
                location: Default::default(),
            },
        );
        return sharp;
    };
    let rounded = Outline::from_polyline(&poly, Some(corners.radius));
    let sharp_corners = validation.figures.corners.clone();
    let sharp_peak = validation.rotation.peak.error;
    *validation = validate::run(profile, &rounded, limits);
    validation.figures.corners = CornerFigures {
        applied: true,
        ..sharp_corners
    };
    validation.findings.push(Finding {
        check: Check::Corners,
        severity: Severity::Info,
        message: format!(
            "the outline is exported rounded to the bend radius {:.3} mm (part.round_corners): \
             true e_peak {:+.6} mm, against {:+.6} mm for the method's sharp outline",
            limits.min_bend_radius, validation.rotation.peak.error, sharp_peak
        ),
        location: Default::default(),
    });
    validation
        .findings
        .sort_by(|a, b| b.severity.cmp(&a.severity).then(a.check.cmp(&b.check)));
    rounded
}

/// Builds the part; a part that cannot be made is an error finding, so that "no errors" keeps
/// promising that every exporter succeeds.
fn make_part(outline: &Outline, spec: &Spec, validation: &mut Validation) -> Option<Made> {
    let made = part::build(outline, &spec.part).and_then(|part| {
        let mesh = part::solid(&part)?;
        let plates = part::plates(&part, &spec.name)?;
        Ok(Made { part, mesh, plates })
    });
    match made {
        Ok(p) => Some(p),
        Err(e) => {
            validation.findings.insert(
                0,
                Finding {
                    check: Check::Part,
                    severity: Severity::Error,
                    message: format!("the part cannot be made: {e}"),
                    location: Default::default(),
                },
            );
            None
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("cannot render {0}: {1}")]
    Io(&'static str, #[source] std::io::Error),
    #[error("cannot render the DXF: {0}")]
    Dxf(#[from] export::dxf::DxfError),
    #[error("cannot render {0}: the design has no part (unsatisfied or invalid)")]
    NoPart(&'static str),
}

/// Renders the report (always) and, when `part_files` is set, the part files among `formats`,
/// in the order of `Format::ALL`.
pub fn render(
    analysis: &Analysis,
    formats: &[Format],
    part_files: bool,
) -> Result<Vec<Rendered>, RenderError> {
    let mut out = Vec::new();
    for format in Format::ALL.into_iter().filter(|f| formats.contains(f)) {
        if format != Format::Json && !part_files {
            continue;
        }
        let io = |e| RenderError::Io(format.name(), e);
        let bytes = match format {
            Format::Json => render_report(analysis).map_err(io)?,
            Format::Svg => render_svg(analysis).map_err(io)?,
            Format::Dxf => render_dxf(analysis)?,
            Format::Stl => render_stl(analysis)?,
        };
        out.push(Rendered {
            file_name: format.file_name(&analysis.spec.name),
            bytes,
        });
    }
    Ok(out)
}

/// report.json of an analysis (what `check --json` prints and `build` writes).
pub fn render_report(a: &Analysis) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let outline = a.outline.polyline(a.spec.part.chord_tolerance).vertices;
    let extras = export::report::Extras {
        outline: Some(&outline),
        validation: Some(&a.validation),
        methods: Some(&a.methods),
    };
    export::report::write(&a.spec, &a.profile, extras, &mut bytes)?;
    bytes.push(b'\n');
    Ok(bytes)
}

fn made<'a>(a: &'a Analysis, what: &'static str) -> Result<&'a Made, RenderError> {
    a.made.as_ref().ok_or(RenderError::NoPart(what))
}

fn render_dxf(a: &Analysis) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    export::dxf::write(&made(a, "dxf")?.plates, &mut bytes)?;
    Ok(bytes)
}

fn render_stl(a: &Analysis) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    export::stl::write(&made(a, "stl")?.mesh, &mut bytes).map_err(|e| RenderError::Io("stl", e))?;
    Ok(bytes)
}

fn render_svg(a: &Analysis) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let poly = a.outline.polyline(a.validation.limits.chord_tolerance);
    let design = &a.profile.design;
    let cables = export::svg::routing_angles(design.range).map(|angle| export::svg::CableAt {
        angle,
        path: validate::cable_path(&poly, design, angle),
    });
    let input = export::svg::DrawingInput {
        name: &a.spec.name,
        profile: &a.profile,
        outline: &a.outline,
        validation: &a.validation,
        cables: &cables,
        upper_pulley_radius: a.spec.upper_pulley_radius,
        methods: Some(&a.methods),
    };
    export::svg::write(&input, &mut bytes)?;
    Ok(bytes)
}
