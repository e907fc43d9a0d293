//! The page's live view of one analysis: its report without the tolerance budget (the same
//! writer as `check --json`, with the budget's Monte Carlo left out so that a drag is answered
//! in milliseconds) and what the drawing needs beside it: the cable laid on the exported outline
//! at `CABLE_ANGLES` joint angles, the round guides, and both methods' true-error curves.
//!
//! Takes an `Analysis`; gives the JSON bytes `{"report": …, "view": …}`.

use crate::analysis::Analysis;
use crate::analysis::compare::MethodRun;
use crate::cable::{CableAt, GuideArc};
use crate::geom::Point2;
use crate::jobs::Job;
use crate::model::guide::{Guide, Sense};
use serde::Serialize;

/// Joint angles the cable is laid at: 0, Θ/(n − 1), …, Θ.
pub const CABLE_ANGLES: usize = 31;
/// Most points of a method's curve sent to the page (every k-th point, and the last).
pub const CURVE_POINTS: usize = 451;

/// What the drawing needs beside the report (lengths mm, angles degrees, fixed frame; the
/// outline is in the body frame and turns clockwise by the joint angle).
#[derive(Debug, Serialize)]
pub struct LiveView {
    /// Whether the profile is satisfied and validation found no error (`check`'s exit 0).
    pub passed: bool,
    /// Whether the part could be made (part files can be downloaded with `allow_invalid`).
    pub has_part: bool,
    /// The pulley's turn over the joint range, kΘ (degrees; Θ with a 1:1 belt): the angles of
    /// `cables` and the slider.
    pub range_deg: f64,
    /// Round guides at F and E (`null`: a point pin).
    pub guides: [Option<GuideView>; 2],
    /// The cable at each of `CABLE_ANGLES` angles.
    pub cables: Vec<CableView>,
    /// The paper's method on these pins: true error against the joint angle.
    pub paper_curve: Vec<[f64; 2]>,
    /// The envelope method on these pins.
    pub envelope_curve: Vec<[f64; 2]>,
}

/// A round guide.
#[derive(Debug, Serialize)]
pub struct GuideView {
    /// Its centre (the pin).
    pub centre: [f64; 2],
    /// Post or roller radius.
    pub radius: f64,
    /// The cable centreline's wrap radius.
    pub wrap_radius: f64,
    /// `cw` or `ccw`.
    pub sense: &'static str,
}

/// The cable at one joint angle (`wrap` empty and `ok` false when it misses the pulley).
#[derive(Debug, Serialize)]
pub struct CableView {
    /// Joint angle (degrees).
    pub angle_deg: f64,
    /// Whether the cable could be laid.
    pub ok: bool,
    /// Pin F side to pin E side: the free line's start, the wrapped vertices, the line's end.
    pub points: Vec<[f64; 2]>,
    /// The wraps on the guides (centre, radius, start and end polar angles in degrees).
    pub arcs: Vec<ArcView>,
}

/// The cable's arc on a round guide.
#[derive(Debug, Serialize)]
pub struct ArcView {
    /// Centre.
    pub centre: [f64; 2],
    /// Wrap radius.
    pub radius: f64,
    /// Polar angle where the cable comes on (degrees).
    pub start_deg: f64,
    /// Polar angle where it leaves (degrees).
    pub end_deg: f64,
}

/// The live answer: `{"report": <report.json without the budget>, "view": <LiveView>}`; a
/// pair's report has its `partner` section, as `check --json`'s has.
pub fn answer(job: &Job) -> std::io::Result<Vec<u8>> {
    let partner = match job {
        Job::Pair(p) => Some(crate::jobs::pair::report_section(p)),
        Job::Single(_) => None,
    };
    let report = crate::jobs::build::report(job.exported(), None, partner.as_ref())?;
    let view = LiveView {
        passed: job.passed(),
        has_part: job.exported().built.is_some(),
        ..view(job.first())
    };
    let view = serde_json::to_vec(&view).map_err(std::io::Error::other)?;
    let mut out = Vec::with_capacity(report.len() + view.len() + 24);
    out.extend_from_slice(b"{\"report\":");
    out.extend_from_slice(report.trim_ascii_end());
    out.extend_from_slice(b",\"view\":");
    out.extend_from_slice(&view);
    out.extend_from_slice(b"}\n");
    Ok(out)
}

/// The drawing's figures of an analysis.
pub fn view(a: &Analysis) -> LiveView {
    let design = &a.profile.design;
    let poly = &a.polygon;
    let angles: Vec<f64> = (0..CABLE_ANGLES)
        .map(|i| design.turn() * i as f64 / (CABLE_ANGLES - 1) as f64)
        .collect();
    let cables = if a.profile.satisfied() {
        crate::cable::cable_paths(&poly.points, design, &angles)
    } else {
        Vec::new()
    };
    LiveView {
        passed: a.passed(),
        has_part: a.built.is_some(),
        range_deg: design.turn().to_degrees(),
        guides: [
            design.guides.f.map(|g| guide(design.f, &g)),
            design.guides.e.map(|g| guide(design.e, &g)),
        ],
        cables: cables.iter().map(cable).collect(),
        paper_curve: a
            .methods
            .as_ref()
            .map_or_else(Vec::new, |m| curve(&m.paper)),
        envelope_curve: a
            .methods
            .as_ref()
            .map_or_else(Vec::new, |m| curve(&m.envelope)),
    }
}

fn xy(p: Point2) -> [f64; 2] {
    [p.x, p.y]
}

fn guide(centre: Point2, g: &Guide) -> GuideView {
    GuideView {
        centre: xy(centre),
        radius: g.diameter / 2.0,
        wrap_radius: g.wrap_radius,
        sense: match g.sense {
            Sense::Cw => "cw",
            Sense::Ccw => "ccw",
        },
    }
}

fn cable(c: &CableAt) -> CableView {
    let Some(path) = &c.path else {
        return CableView {
            angle_deg: c.angle.to_degrees(),
            ok: false,
            points: Vec::new(),
            arcs: Vec::new(),
        };
    };
    let mut points = vec![xy(path.f_touch)];
    points.extend(path.wrap.iter().map(|&p| xy(p)));
    points.push(xy(path.e_touch));
    CableView {
        angle_deg: c.angle.to_degrees(),
        ok: true,
        points,
        arcs: [path.f_arc, path.e_arc].iter().flatten().map(arc).collect(),
    }
}

fn arc(g: &GuideArc) -> ArcView {
    ArcView {
        centre: xy(g.centre),
        radius: g.radius,
        start_deg: g.start.to_degrees(),
        end_deg: g.end.to_degrees(),
    }
}

/// Every k-th point of a method's curve (and its last), as (angle in degrees, error in mm).
fn curve(run: &MethodRun) -> Vec<[f64; 2]> {
    let n = run.curve.len();
    if n == 0 {
        return Vec::new();
    }
    let k = n.div_ceil(CURVE_POINTS).max(1);
    let mut out: Vec<[f64; 2]> = run
        .curve
        .iter()
        .step_by(k)
        .map(|p| [p.angle.to_degrees(), p.error])
        .collect();
    if (n - 1) % k != 0 {
        let last = run.curve[n - 1];
        out.push([last.angle.to_degrees(), last.error]);
    }
    out
}
