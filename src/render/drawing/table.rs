//! The parameter table and the findings panel of the drawing.
//!
//! Takes the drawing input (the table: design, solver switches, error figures, the rotation
//! check's agreement and the coupling angles) and the validation (the panel: verdict and
//! findings, wrapped) and, with round guides, the wrap table (the rotation check's wraps and
//! capstan ratios); gives one group each. Layout: the table's box and its two columns of rows,
//! the table; the panel's box, the panel and one finding; the wrap table.

use super::DrawingInput;
use super::view::{Rect, line, text, wrap};
use crate::cable::WrapSpan;
use crate::check::{Finding, Severity, Validation};
use crate::geom::Point2;
use crate::geom::format::{fixed_text, signed};
use crate::model::guide::Guide;
use ::svg::Node;
use ::svg::node::element::Group;

const TABLE: Rect = Rect {
    x: 232.0,
    y: 153.0,
    w: 171.0,
    h: 0.0,
};

/// One row of the parameter table: name and value.
type TableRow = (&'static str, String);

/// The design and the solver's switches.
fn design_rows(drawing: &DrawingInput) -> Vec<TableRow> {
    let p = drawing.profile;
    let d = &p.design;
    let k = drawing.outline.corners();
    let mm = |v: f64| format!("{} mm", fixed_text(v, 3));
    let point = |v: Point2| format!("({}, {}) mm", fixed_text(v.x, 3), fixed_text(v.y, 3));
    let o = &p.options;
    let mut rows = vec![
        ("joint range Θ", joint_range(d)),
        (
            "steps N (Δθ)",
            format!(
                "{} ({}°)",
                o.steps,
                fixed_text(p.step_angle().to_degrees(), 4)
            ),
        ),
        ("joint pulley r1", mm(d.r1)),
        ("pin F (Fx, Fy)", point(d.f)),
        ("pin E (Ex, Ey)", point(d.e)),
        ("l_OC", mm(d.l_oc)),
        ("dc", format!("{} mm/°", fixed_text(d.dc, 4))),
        ("r at B", mm(k.b.coords.norm())),
        ("|OA|", mm(k.a.coords.norm())),
        (
            "method",
            format!(
                "{:?}, first point {:?}, {:?}",
                o.method, o.first_convexity_point, o.unsolvable
            )
            .to_lowercase(),
        ),
    ];
    rows.splice(2..2, lever_rows(d));
    rows
}

/// "90°", or with a home angle "90° (−45° … 45°)".
fn joint_range(d: &crate::model::Design) -> String {
    let range = format!("{}°", fixed_text(d.range.to_degrees(), 3));
    if d.home == 0.0 {
        return range;
    }
    let ends = [d.joint_angle(0.0), d.joint_angle(d.turn())].map(|a| fixed_text(a.to_degrees(), 3));
    format!("{range} ({}° … {}°)", ends[0], ends[1])
}

/// The belt ratio and the Arc BC span, when they are not the paper's.
fn lever_rows(d: &crate::model::Design) -> Vec<TableRow> {
    let mut rows = Vec::new();
    if d.ratio != 1.0 {
        let turn = fixed_text(d.turn().to_degrees(), 3);
        let rate = fixed_text(d.rate(), 3);
        let text = format!(
            "k = {}: pulley turns {turn}°, r1/k = {rate} mm/rad",
            fixed_text(d.ratio, 4)
        );
        rows.push(("belt ratio", text));
    }
    if d.span != std::f64::consts::FRAC_PI_2 {
        rows.push((
            "Arc BC span",
            format!("{}°", fixed_text(d.span.to_degrees(), 3)),
        ));
    }
    rows
}

/// The outcome: status, error figures, the check's agreement and the coupling angles.
fn figure_rows(drawing: &DrawingInput) -> Vec<TableRow> {
    let p = drawing.profile;
    let rotation = &drawing.validation.rotation;
    let errors = drawing.errors;
    let (lower, upper, free) = p.bound_counts();
    let status = match p.summary.failure {
        None if !drawing.validation.passed() => "solved, validation FAILED".to_string(),
        None => "satisfied".to_string(),
        Some(f) => format!("unsatisfied at step {} ({:?})", f.step, f.reason).to_lowercase(),
    };
    let up = drawing.upper_pulley_radius;
    let uncompensated = p.design.r1 * p.design.range;
    let degrees = |length: f64, decimals| fixed_text((length / up).to_degrees(), decimals);
    // The paper's method on its own outline reports its step record; otherwise the figures
    // are the rotation check's and the step record is a prediction (analysis::analyse).
    let own_record = p.record_describes(drawing.outline);
    let (peak_is, record_is) = if own_record {
        ("e_peak (method)", "check vs running e_t")
    } else {
        ("e_peak (rotation check)", "check vs predicted e_t")
    };
    let corners = &drawing.validation.figures.corners;
    let built = match corners.built_peak() {
        Some((peak, _)) => format!("{} mm", signed(peak, 4)),
        None => "not measured".to_string(),
    };
    vec![
        ("status", status),
        ("e_peak built (cable as bent)", built),
        (
            "steps on b_l / upper / free",
            format!("{lower} / {upper} / {free}"),
        ),
        (peak_is, format!("{} mm", signed(errors.e_peak, 4))),
        (
            "e_max (eq. 21 figure)",
            format!("{} mm", signed(errors.e_max_eq21, 4)),
        ),
        (
            "true peak (rotation check)",
            format!(
                "{} mm at {}°",
                signed(rotation.peak.error, 4),
                fixed_text(p.design.joint_angle(rotation.peak.angle).to_degrees(), 2)
            ),
        ),
        (record_is, format!("≤ {:.1e} mm", rotation.max_disagreement)),
        (
            "uncompensated r1·Θ",
            format!("{} mm", fixed_text(uncompensated, 3)),
        ),
        ("upper pulley radius", format!("{} mm", fixed_text(up, 3))),
        (
            "predicted coupling",
            format!(
                "{}° (true {}°)",
                degrees(errors.e_peak, 3),
                degrees(rotation.peak.error, 3)
            ),
        ),
        (
            "circular pulley coupling",
            format!("{}°", degrees(uncompensated, 2)),
        ),
    ]
}

/// The two columns of the parameter table (design, figures) and the note on coupling angles.
pub(super) fn parameter_table(drawing: &DrawingInput) -> Group {
    let mut g = Group::new().set("id", "parameters");
    g.append(text(TABLE.x, TABLE.y - 4.0, "Parameters and figures").set("class", "h2"));
    let col = TABLE.w / 2.0;
    let columns = [design_rows(drawing), figure_rows(drawing)];
    for (side, rows) in columns.iter().enumerate() {
        let x = TABLE.x + side as f64 * col;
        for (k, (name, value)) in rows.iter().enumerate() {
            let y = TABLE.y + 3.6 * k as f64 + 1.0;
            g.append(text(x, y, *name).set("class", "small"));
            let value = text(x + col - 3.0, y, value.as_str());
            g.append(value.set("class", "small mono").set("text-anchor", "end"));
            g.append(line((x, y + 1.0), (x + col - 3.0, y + 1.0), "rule"));
        }
    }
    let rows = columns.iter().map(Vec::len).max().unwrap_or(0) as f64;
    g.append(
        text(
            TABLE.x,
            TABLE.y + 3.6 * rows + 2.0,
            "coupling angle = length error / upper pulley radius; the paper measured 0.67° \
             (noncircular) and 77.74° (circular).",
        )
        .set("class", "tiny"),
    );
    g
}

const FINDINGS: Rect = Rect {
    x: 232.0,
    y: 203.0,
    w: 171.0,
    h: 56.0,
};

/// Characters per line of a finding: the panel's whole width, or its left part when the
/// tolerance budget's bars stand beside it (`budget::PANEL`).
pub(super) const FINDING_CHARS: usize = 150;
/// Characters per line of a finding beside the budget's bars.
pub(super) const FINDING_CHARS_BESIDE_BUDGET: usize = 90;

/// The validation verdict and as many findings as fit, errors first, with a count of the rest;
/// each finding wrapped at `chars` characters.
pub(super) fn findings_panel(v: &Validation, chars: usize) -> Group {
    let mut g = Group::new().set("id", "validation");
    let (e, w, i) = (
        v.count(Severity::Error),
        v.count(Severity::Warning),
        v.count(Severity::Info),
    );
    let (class, verdict) = if v.passed() {
        ("h2 t-pass", "PASSED")
    } else {
        ("h2 t-error", "FAILED")
    };
    let heading = format!("Validation {verdict}: {e} error(s), {w} warning(s), {i} note(s)");
    g.append(text(FINDINGS.x, FINDINGS.y - 4.0, heading).set("class", class));
    // Errors come first (the findings are sorted); one line stays free for "… more".
    let line_height = 2.5;
    let room = (FINDINGS.h / line_height).floor() as usize - 1;
    let mut used = 0;
    let mut shown = 0;
    // A failed design's findings one per cause (`check::causes`), like `check` prints them.
    let listed: Vec<(&Finding, String)> = if v.passed() {
        v.findings().iter().map(|f| (f, String::new())).collect()
    } else {
        let by_cause = crate::check::causes::of(v.findings(), Severity::Info);
        let mut out: Vec<(&Finding, String)> = by_cause
            .listed
            .iter()
            .map(|c| {
                let more = match c.more {
                    0 => String::new(),
                    n => format!(" (and {n} more like it)"),
                };
                (c.first, more)
            })
            .collect();
        let n = by_cause.following.len();
        if let Some(root) = by_cause.root.filter(|_| n > 0) {
            for (f, more) in out.iter_mut() {
                if std::ptr::eq(*f, root) {
                    *more += &format!(" ({n} finding(s) that follow from it in report.json)");
                }
            }
        }
        out
    };
    let total = listed.len();
    for (finding, more) in listed {
        let mut lines = finding_lines(finding, chars);
        if !more.is_empty() {
            lines = wrap(
                &format!("{}: {}{more}", finding.check.name(), finding.message),
                chars,
            );
        }
        if used + lines.len() > room {
            break;
        }
        let y = FINDINGS.y + line_height * used as f64;
        finding_text(&mut g, finding.severity, &lines, y, line_height);
        used += lines.len();
        shown += 1;
    }
    if shown < total {
        let more = format!("… {} more finding(s) not shown", total - shown);
        let y = FINDINGS.y + line_height * used as f64;
        g.append(text(FINDINGS.x + 12.0, y, more).set("class", "tiny"));
    }
    g
}

/// One finding: its severity tag, then its wrapped lines.
fn finding_text(g: &mut Group, severity: Severity, lines: &[String], y: f64, step: f64) {
    let (tag_class, tag) = match severity {
        Severity::Error => ("tiny t-error", "ERROR"),
        Severity::Warning => ("tiny t-warning", "WARNING"),
        Severity::Info => ("tiny t-info", "note"),
    };
    g.append(text(FINDINGS.x, y, tag).set("class", tag_class));
    for (k, l) in lines.iter().enumerate() {
        let t = text(FINDINGS.x + 12.0, y + step * k as f64, l.as_str());
        g.append(t.set("class", "tiny"));
    }
}

fn finding_lines(f: &Finding, chars: usize) -> Vec<String> {
    wrap(&format!("{}: {}", f.check.name(), f.message), chars)
}

const WRAPS: Rect = Rect {
    x: 232.0,
    y: 263.0,
    w: 55.0,
    h: 0.0,
};

/// With round guides: the cable's wrap on guide F, the pulley and guide E over the range
/// (min–max), the total at θ = 0 and Θ and the capstan ratio e^(μ·total) there; in the corner
/// left of the title block. `None` with point pins or no wrapped cable.
pub(super) fn wrap_table(drawing: &DrawingInput) -> Option<Group> {
    let wraps = drawing.validation.rotation.wraps.as_ref()?;
    let design = &drawing.profile.design;
    let deg = |v: f64, decimals| fixed_text(v.to_degrees(), decimals);
    let span = |s: &WrapSpan| format!("{}–{}°", deg(s.min, 2), deg(s.max, 2));
    let guide = |name: &str, g: Option<Guide>, s: Option<&WrapSpan>| match (g, s) {
        (Some(g), Some(s)) => (
            format!(
                "{name} (⌀ {}, {})",
                fixed_text(g.diameter, 3),
                g.sense.word()
            ),
            span(s),
        ),
        _ => (format!("{name} (a point)"), "—".to_string()),
    };
    let (start, end) = wraps.capstan(drawing.friction);
    let range = deg(design.range, 0);
    let rows = [
        guide("guide F", design.guides.f, wraps.guide_f.as_ref()),
        ("pulley".to_string(), span(&wraps.pulley)),
        guide("guide E", design.guides.e, wraps.guide_e.as_ref()),
        (
            format!("total at 0° / {range}°"),
            format!(
                "{}° / {}°",
                deg(wraps.total_at_start, 1),
                deg(wraps.total_at_end, 1)
            ),
        ),
        (
            format!("capstan e^(μ·total), μ {}", fixed_text(drawing.friction, 3)),
            format!("{} / {}", fixed_text(start, 3), fixed_text(end, 3)),
        ),
    ];
    let mut g = Group::new().set("id", "wraps");
    let heading = format!("Cable wraps over 0–{range}°");
    g.append(text(WRAPS.x, WRAPS.y - 3.2, heading).set("class", "small t-info"));
    for (k, (name, value)) in rows.iter().enumerate() {
        let y = WRAPS.y + 3.0 * k as f64 + 1.0;
        g.append(text(WRAPS.x, y, name.as_str()).set("class", "small"));
        let value = text(WRAPS.x + WRAPS.w - 2.0, y, value.as_str());
        g.append(value.set("class", "small mono").set("text-anchor", "end"));
        let rule = (WRAPS.x + WRAPS.w - 2.0, y + 0.9);
        g.append(line((WRAPS.x, y + 0.9), rule, "rule"));
    }
    Some(g)
}
