//! The outputs of a pair: its first groove's outputs (`crate::jobs::render_with`) with the pair
//! part, the drawing's pair panel and the report's `partner` section, and the pair's summary
//! lines.

use crate::analysis::pair::PairAnalysis;
use crate::export::{Format, Rendered};
use crate::geom::Point2;
use crate::geom::format::norm_zero;
use crate::jobs::build::Exported;
use crate::jobs::{PairOutputs, RenderError};
use crate::render::drawing::{PairGroove, PairPanel};
use serde_json::{Value, json};

fn xy(p: Point2) -> Value {
    json!([norm_zero(p.x), norm_zero(p.y)])
}

/// The report's `partner` section.
pub fn report_section(pair: &PairAnalysis) -> Value {
    let p = &pair.partner;
    let std_design = &p.standard.profile.design;
    let curve: Vec<Value> = p
        .curve
        .iter()
        .map(|c| json!({"angle_deg": norm_zero(c.angle.to_degrees()), "error": norm_zero(c.error)}))
        .collect();
    json!({
        "status": if pair.passed() { "passed" } else { "failed" },
        "pins": {"f": xy(p.partner.f), "e": xy(p.partner.e)},
        "standard_pins": {"f": xy(std_design.f), "e": xy(std_design.e)},
        "transform": "the partner at its clockwise turn θ is the standard design at Θ − θ mirrored \
                      about the y axis: outline M(R_cw(Θ)·P), error e_std(Θ − θ) − e_std(Θ)",
        "e_peak": norm_zero(p.peak.error),
        "e_peak_at_deg": norm_zero(p.peak.angle.to_degrees()),
        "standard_e_peak": norm_zero(p.standard.validation.rotation.peak.error),
        "outline": p.outline.iter().map(|&q| xy(q)).collect::<Vec<_>>(),
        "curve": curve,
        "validation": p.standard.validation,
        "pins_to_other_cable": pair.clearance,
    })
}

/// Every requested output of `pair`, as `crate::jobs::render` gives them for one groove.
pub fn render(
    pair: &PairAnalysis,
    formats: &[Format],
    part_files: bool,
) -> Result<Vec<Rendered>, RenderError> {
    let first = &pair.first;
    let outline = &first.polygon.points;
    let d = &first.profile.design;
    let rot = &first.validation.rotation;
    let panel = PairPanel {
        first: PairGroove {
            outline,
            pins: [d.f, d.e],
            curve: &rot.curve,
            e_peak: rot.peak.error,
        },
        partner: PairGroove {
            outline: &pair.partner.outline,
            pins: [pair.partner.partner.f, pair.partner.partner.e],
            curve: &pair.partner.curve,
            e_peak: pair.partner.peak.error,
        },
    };
    let report = report_section(pair);
    let extras = PairOutputs {
        drawing: &panel,
        report: &report,
    };
    crate::jobs::render_with(exported(pair), formats, part_files, Some(extras))
}

/// What a pair's files are rendered from: the first groove's analysis, the pair's validation
/// and the two-groove part.
pub fn exported(pair: &PairAnalysis) -> Exported<'_> {
    Exported {
        analysis: &pair.first,
        validation: &pair.validation,
        built: pair.built.as_ref(),
    }
}

/// report.json of a pair.
pub fn report(pair: &PairAnalysis) -> Result<Vec<u8>, RenderError> {
    let mut files = render(pair, &[Format::Json], false)?;
    Ok(files.pop().map(|f| f.bytes).unwrap_or_default())
}

/// The summary lines the partner adds to its first groove's.
pub fn summary(pair: &PairAnalysis) -> String {
    let p = &pair.partner;
    let v = &p.standard.validation;
    let mut s = format!(
        "  partner         pins F ({:.3}, {:.3}), E ({:.3}, {:.3}); standard problem {}\n",
        p.partner.f.x,
        p.partner.f.y,
        p.partner.e.x,
        p.partner.e.y,
        crate::report::status_word(&p.standard.profile),
    );
    s += &format!(
        "    e_peak        {:+.6} mm at {:.3}° (its standard design: {:+.6} mm)\n",
        p.peak.error,
        p.peak.angle.to_degrees(),
        v.rotation.peak.error
    );
    s += &format!(
        "    validation    {}: {} error(s), {} warning(s)\n",
        if v.passed() { "passed" } else { "failed" },
        v.count(crate::check::Severity::Error),
        v.count(crate::check::Severity::Warning)
    );
    for f in v.at_least(crate::check::Severity::Warning) {
        let word = match f.severity {
            crate::check::Severity::Error => "error",
            _ => "warning",
        };
        s += &format!("      {word} [{}] {}\n", f.check.name(), f.message);
    }
    if let Some(least) = pair
        .clearance
        .iter()
        .min_by(|a, b| (a.least - a.required).total_cmp(&(b.least - b.required)))
    {
        s += &format!(
            "    pins to the other cable: least margin at pin {}: {:.3} mm (needs {:.3} mm)\n",
            least.pin, least.least, least.required
        );
    }
    s
}
