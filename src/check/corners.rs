//! Corners the cable cannot bend around, and what rounding them costs.
//!
//! Takes the exported polygon, its rounding to the cable's minimum bend radius R (made once by
//! the caller with `round_to_bend`, which may also export it) and the rotation sweep laid on the
//! polygon; gives findings and `CornerFigures`: the corners and the true error of the rounded
//! outline. It measures only; which outline is exported is the pipeline's choice. A cable that cannot bend
//! tighter than R does not follow a corner: it lies on the outline's opening by R
//! (`profile::rounding`). So a *corner* is a run of vertices where that opening lies more than
//! `CORNER_DEPTH` inside the outline, and it matters to the cable when the cable touches it at
//! some angle of the joint range (the chain between the two contact points of the sweep).
//!
//! This measures what the radius-of-curvature check cannot: a single sharp vertex between long
//! edges (the envelope method's junction B) reads there as the radius of a fillet over the whole
//! span. The cost of rounding is measured, not estimated: the rotation check is laid again on
//! the rounded polygon, and both true e_peaks are reported.

use super::rotation;
use super::{Check, Finding, Limits, Location, Severity, opt_point};
use crate::cable::{Lay, Sweep};
use crate::geom::{Contour, Point2, cross, dist};
use crate::profile::Profile;
use crate::profile::outline::Section;
use crate::profile::rounding::{self, Rounded, RoundingError};
use serde::Serialize;

/// A vertex that a cable of the bend radius misses by more than this (mm) is a corner: it is
/// below what laser cutting or FDM printing hold, and below the exported chord tolerance's order.
pub const CORNER_DEPTH: f64 = 0.01;

/// One corner of the outline.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Corner {
    /// First and last vertex of the run (polygon indices, counter-clockwise).
    pub first: usize,
    /// Last vertex of the run.
    pub last: usize,
    /// The vertex the rounded outline misses most, its part and position.
    pub vertex: usize,
    /// Section the vertex belongs to.
    pub part: Section,
    /// Position of the vertex (body frame).
    #[serde(serialize_with = "opt_point")]
    pub point: Option<Point2>,
    /// How far inside that vertex the rounded outline lies (mm).
    pub depth: f64,
    /// "at B", "on Arc AB at vertex 612", … for messages and drawings.
    pub name: String,
    /// Turning angle of the outline over the run (degrees).
    pub turn_deg: f64,
    /// Arc length of the run (mm).
    pub length: f64,
    /// Whether the cable touches it at some angle of the joint range.
    pub wrapped: bool,
}

/// What rounding the outline to the cable's bend radius gives.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CornerFigures {
    /// Bend radius used (mm).
    pub radius: f64,
    /// Every corner, touched by the cable or not, in outline order.
    pub corners: Vec<Corner>,
    /// Largest distance the rounded outline lies inside the cable's parts (Arc BC, Arc AB), mm.
    pub max_depth_on_cable_parts: f64,
    /// True e_peak of the outline as exported and of the rounded one (mm); `None` when the
    /// outline could not be rounded.
    pub e_peak: f64,
    /// True e_peak of the rounded outline (mm).
    pub rounded_e_peak: Option<f64>,
    /// Why the outline could not be rounded.
    pub not_rounded: Option<String>,
    /// Whether the exported outline is itself the rounded one (`part.round_corners`).
    pub applied: bool,
}

impl CornerFigures {
    /// The true e_peak of the outline the cable really lies on (mm): the exported outline's
    /// opening by the cable's bend radius (a cable that cannot bend tighter than R does not
    /// follow sharper corners), which is the exported outline itself when it was exported
    /// rounded. With where it comes from, in words. `None` when the outline could not be
    /// rounded.
    pub fn built_peak(&self) -> Option<(f64, String)> {
        let peak = self.rounded_e_peak?;
        let source = if self.applied {
            format!(
                "rotation check of the exported outline, rounded to the cable's bend radius {:.3} mm",
                self.radius
            )
        } else {
            format!(
                "rotation check of the outline as the cable of bend radius {:.3} mm lies on it",
                self.radius
            )
        };
        Some((peak, source))
    }
}

#[derive(Default)]
pub(crate) struct CornerCheck {
    pub findings: Vec<Finding>,
    pub figures: CornerFigures,
}

/// `poly` rounded to the cable's bend radius, arcs sampled to the chord tolerance: the outline
/// the corner check measures and `part.round_corners` exports.
pub fn round_to_bend(poly: &Contour<Section>, limits: &Limits) -> Result<Rounded, RoundingError> {
    rounding::round(poly, limits.min_bend_radius, limits.chord_tolerance)
}

/// Finds the corners of `poly` from its `rounding` (`round_to_bend`) and lays the cable on the
/// rounded polygon; `e_peak` is the true e_peak of `poly`.
pub(crate) fn check(
    poly: &Contour<Section>,
    rounding: &Result<Rounded, RoundingError>,
    sweep: &Sweep,
    profile: &Profile,
    e_peak: f64,
    limits: &Limits,
) -> CornerCheck {
    let mut figures = CornerFigures {
        radius: limits.min_bend_radius,
        e_peak,
        ..CornerFigures::default()
    };
    let rounded = match rounding {
        Ok(r) => r,
        Err(e) => {
            figures.not_rounded = Some(e.to_string());
            let finding = Finding {
                check: Check::Corners,
                severity: Severity::Info,
                message: format!("corners not measured: {e}"),
                location: Location::default(),
            };
            return CornerCheck {
                findings: vec![finding],
                figures,
            };
        }
    };
    let wrapped = wrapped_vertices(poly, sweep);
    figures.corners = corners(poly, &rounded.departure, &wrapped);
    figures.max_depth_on_cable_parts = (0..poly.len())
        .filter(|&i| poly.vertex_in(i, Section::ArcBc) || poly.vertex_in(i, Section::ArcAb))
        .map(|i| rounded.departure[i])
        .fold(0.0, f64::max);
    let substeps = sweep.substeps;
    let rounded_check = rotation::of(&rounded.polygon, profile, substeps);
    figures.rounded_e_peak = Some(rounded_check.peak.error);
    CornerCheck {
        findings: findings(&figures),
        figures,
    }
}

/// For each vertex, whether the cable lies on it at some checked angle: the polygon chain from
/// the E contact counter-clockwise to the F contact.
fn wrapped_vertices(poly: &Contour<Section>, sweep: &Sweep) -> Vec<bool> {
    let n = poly.len();
    // +1 where a chain starts, −1 after it ends; chains that pass vertex 0 are split in two.
    let mut marks = vec![0i64; n + 1];
    for sample in &sweep.samples {
        let Lay::Wrapped { f, e } = sample.lay else {
            continue;
        };
        if e <= f {
            marks[e] += 1;
            marks[f + 1] -= 1;
        } else {
            marks[e] += 1;
            marks[n] -= 1;
            marks[0] += 1;
            marks[f + 1] -= 1;
        }
    }
    let mut run = 0;
    marks[..n]
        .iter()
        .map(|m| {
            run += m;
            run > 0
        })
        .collect()
}

/// The runs of vertices the rounded outline misses by more than `CORNER_DEPTH`.
fn corners(poly: &Contour<Section>, departure: &[f64], wrapped: &[bool]) -> Vec<Corner> {
    let n = poly.len();
    let deep = |i: usize| departure[i] > CORNER_DEPTH;
    // Start the scan at a vertex that is not part of a corner, so no run is split.
    let Some(start) = (0..n).find(|&i| !deep(i)) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut k = 0;
    while k < n {
        let i = (start + k) % n;
        if !deep(i) {
            k += 1;
            continue;
        }
        let mut run = vec![i];
        k += 1;
        while k < n && deep((start + k) % n) {
            run.push((start + k) % n);
            k += 1;
        }
        out.push(corner(poly, departure, wrapped, &run));
    }
    out.sort_by_key(|c| c.first);
    out
}

fn corner(poly: &Contour<Section>, departure: &[f64], wrapped: &[bool], run: &[usize]) -> Corner {
    let v = &poly.points;
    let vertex = run
        .iter()
        .copied()
        .max_by(|&a, &b| departure[a].total_cmp(&departure[b]))
        .expect("invariant: a run has a vertex");
    let turn: f64 = run
        .iter()
        .map(|&i| {
            let a = v[i] - v[poly.prev(i)];
            let b = v[poly.next(i)] - v[i];
            cross(a, b).atan2(a.dot(&b))
        })
        .sum();
    let length = run
        .windows(2)
        .map(|w| dist(v[w[0]], v[w[1]]))
        .fold(0.0, |a, b| a + b);
    let part = poly.part_of_vertex(vertex);
    let name = match poly.junction(vertex) {
        Some(j) => format!("at {j}"),
        None => format!("on {} at vertex {vertex}", part.name()),
    };
    Corner {
        name,
        first: run[0],
        last: run[run.len() - 1],
        vertex,
        part,
        point: Some(v[vertex]),
        depth: departure[vertex],
        turn_deg: turn.to_degrees(),
        length,
        wrapped: run.iter().any(|&i| wrapped[i]),
    }
}

/// "corner at B: the outline turns 47.5° over 9.10 mm (mean radius 10.98 mm) with a bend tighter
/// than …": a run's turn and length give its mean radius, which can be wider than the bend
/// radius while a vertex inside it is sharper; the depth says by how much the cable misses.
fn corner_message(c: &Corner, radius: f64) -> String {
    let how = if c.first == c.last {
        "at this one vertex, tighter than".to_string()
    } else {
        let turn = c.turn_deg.to_radians();
        let mean = if turn > 0.0 {
            c.length / turn
        } else {
            f64::INFINITY
        };
        format!(
            "over {:.2} mm (mean radius {mean:.2} mm) with a bend in it tighter than",
            c.length
        )
    };
    format!(
        "corner {}: the outline turns {:.1}° {how} the cable's minimum bend radius {radius:.3} mm; the cable lies up to {:.3} mm inside it",
        c.name, c.turn_deg, c.depth
    )
}

fn findings(f: &CornerFigures) -> Vec<Finding> {
    let mut out: Vec<Finding> = f
        .corners
        .iter()
        .filter(|c| c.wrapped)
        .map(|c| Finding {
            check: Check::Corners,
            severity: Severity::Warning,
            message: corner_message(c, f.radius),
            location: Location::at_vertex(c.vertex, c.part, c.point.unwrap_or_default()),
        })
        .collect();
    let Some(rounded) = f.rounded_e_peak else {
        return out;
    };
    let wrapped = out.len();
    let message = if wrapped == 0 {
        format!(
            "no corner the cable touches makes a cable of bend radius {:.3} mm miss the outline \
             by more than {CORNER_DEPTH} mm (it misses Arc BC and Arc AB by at most {:.4} mm; \
             true e_peak {:+.6} mm rounded, {:+.6} mm as exported)",
            f.radius, f.max_depth_on_cable_parts, rounded, f.e_peak
        )
    } else {
        format!(
            "rounded to the bend radius {:.3} mm (the path a real cable takes) the true e_peak is \
             {:+.6} mm instead of {:+.6} mm; part.round_corners: true exports the rounded outline",
            f.radius, rounded, f.e_peak
        )
    };
    out.push(Finding {
        check: Check::Corners,
        severity: Severity::Info,
        message,
        location: Location::default(),
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Design, Method, SolverOptions};
    use crate::profile::{self, outline};

    fn run(design: &Design, method: Method) -> (Contour<Section>, CornerCheck) {
        let options = SolverOptions {
            method,
            ..SolverOptions::default()
        };
        let p = profile::solve(design, &options);
        let poly = outline::close(&p).contour.flatten(0.005);
        let sweep = rotation::sweep_of(&poly, &p, 10);
        let e_peak = rotation::check(&sweep, &p).peak.error;
        let limits = Limits::default();
        let rounding = round_to_bend(&poly, &limits);
        let check = check(&poly, &rounding, &sweep, &p, e_peak, &limits);
        (poly, check)
    }

    fn envelope_optimum() -> Design {
        Design {
            f: Point2::new(-40.0, 0.0),
            e: Point2::new(39.0, -40.0),
            l_oc: 39.0,
            dc: -0.05,
            ..Design::paper_optimum()
        }
    }

    #[test]
    fn envelope_optimum_has_a_wrapped_corner_at_b() {
        let (poly, c) = run(&envelope_optimum(), Method::Envelope);
        let b = poly.start_of(Section::ArcAb);
        let at_b: Vec<_> = c.figures.corners.iter().filter(|k| k.wrapped).collect();
        assert_eq!(at_b.len(), 1, "{:#?}", c.figures.corners);
        assert_eq!(at_b[0].vertex, b);
        assert!(at_b[0].turn_deg > 30.0, "{:?}", at_b[0]);
        assert!(at_b[0].depth > 0.1, "{:?}", at_b[0]);
        assert_eq!(c.findings[0].severity, Severity::Warning);
        // D (Line DA → Arc CD) is a corner too, but the cable never touches it.
        let d = poly.start_of(Section::ArcCd);
        assert!(
            c.figures
                .corners
                .iter()
                .any(|k| k.vertex == d && !k.wrapped)
        );
        assert!(c.figures.rounded_e_peak.is_some());
    }

    /// A fillet of radius R in a corner that turns by φ shortens a cable wrapped over it by at
    /// most 2R·tan(φ/2) − R·φ (two tangent lengths replaced by the arc), so rounding moves the
    /// true error by at most that much summed over the wrapped corners (the bound of
    /// tests/it/check.rs), and by something where the cable touches one.
    fn assert_within_fillet_bound(c: &CornerCheck) {
        let f = &c.figures;
        let r = f.radius;
        let bound: f64 = f
            .corners
            .iter()
            .filter(|k| k.wrapped)
            .map(|k| {
                let phi = k.turn_deg.to_radians();
                2.0 * r * (phi / 2.0).tan() - r * phi
            })
            .sum();
        let rounded = f.rounded_e_peak.expect("rounded");
        let moved = (rounded - f.e_peak).abs();
        assert!(
            moved <= bound && moved > 0.0,
            "rounded {rounded} vs sharp {}: beyond the fillet bound {bound}",
            f.e_peak
        );
    }

    /// What rounding to the default 2 mm bend radius costs, bounded by the fillet length. The
    /// paper optimum's sharp error is docs/method.md#reference-figures'; the envelope optimum's
    /// meets the envelope goal (≤ 0.01 mm, docs/method.md#envelope-method) and cannot be below
    /// its E1.
    #[test]
    fn rounding_costs() {
        let (_, paper) = run(&Design::paper_optimum(), Method::Paper);
        assert!(
            (paper.figures.e_peak - 0.113497387).abs() < 1e-8,
            "{}",
            paper.figures.e_peak
        );
        assert_within_fillet_bound(&paper);
        let design = envelope_optimum();
        let (_, envelope) = run(&design, Method::Envelope);
        assert_within_fillet_bound(&envelope);
        let options = SolverOptions {
            method: Method::Envelope,
            ..SolverOptions::default()
        };
        let e1 = profile::solve(&design, &options)
            .envelope
            .expect("diagnostics")
            .e1;
        let e_peak = envelope.figures.e_peak;
        assert!(
            e_peak.abs() <= 0.01 && e_peak.abs() >= e1,
            "e_peak {e_peak}, E1 {e1}"
        );
    }

    #[test]
    fn a_rounded_outline_has_no_corner() {
        let design = envelope_optimum();
        let options = SolverOptions {
            method: Method::Envelope,
            ..SolverOptions::default()
        };
        let p = profile::solve(&design, &options);
        let poly = outline::close(&p).contour.flatten(0.005);
        let rounded = rounding::round(&poly, 2.0, 0.005).expect("rounds");
        let again = rounding::round(&rounded.polygon, 2.0, 0.005).expect("rounds");
        let worst = again.departure.iter().fold(0.0f64, |a, &b| a.max(b));
        assert!(worst < CORNER_DEPTH, "rounding twice moves {worst} mm");
    }
}
