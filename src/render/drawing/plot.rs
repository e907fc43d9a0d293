//! The error plot of the drawing (the paper's Fig. 14): e_n and the running e_t against the
//! joint angle with e_peak marked, and the rotation check's true length error over them; behind
//! them, when the drawing has a tolerance budget, the as-built band (p5–p95 of Δ(θ) over the
//! budget's all-source Monte Carlo samples).
//!
//! Takes the drawing input; gives one group. `Axes` (ranges, ticks on `geom::format`'s rule,
//! grid) also serves the curves of the both-methods panel. Layout: the plot's box, the
//! plotted curves (`ErrorCurves`), `Axes` with its tick-label style, then the plot, its e_peak
//! marker and its legend.

use super::DrawingInput;
use super::view::{Rect, coord, dot, line, path, polyline_d, rect, text};
use crate::geom::eps;
use crate::geom::format::{FINE_STEPS, decimals_for, fixed_text, signed, tick_step};
use ::svg::Node;
use ::svg::node::element::{Group, Rectangle};

pub(super) const PLOT: Rect = Rect {
    x: 245.0,
    y: 24.0,
    w: 158.0,
    h: 52.0,
};

/// The plotted curves, (angle in degrees, error in mm), and the band, (angle in degrees, p5,
/// p95 in mm).
struct ErrorCurves {
    e_t: Vec<(f64, f64)>,
    e_n: Vec<(f64, f64)>,
    check: Vec<(f64, f64)>,
    band: Vec<(f64, f64, f64)>,
}

impl ErrorCurves {
    /// The method's own step record (e_t, e_n) is drawn only where it describes the exported
    /// outline: the paper's method on its own, unrounded outline. The envelope method's record
    /// is its design law, and a rounded outline is not the method's; there the true error is
    /// the rotation check's curve alone.
    fn new(drawing: &DrawingInput) -> Self {
        let profile = drawing.profile;
        let dtheta = profile.step_angle();
        // x is the joint's travel: the pulley's angle over the belt ratio.
        let k = profile.design.ratio;
        let at = |n: usize| (n as f64 * dtheta / k).to_degrees();
        let own_record = profile.record_describes(drawing.outline);
        let steps = if own_record { &profile.steps[..] } else { &[] };
        ErrorCurves {
            e_t: (own_record.then_some((0.0, 0.0)).into_iter())
                .chain(steps.iter().map(|s| (at(s.n), s.e_t)))
                .collect(),
            e_n: steps.iter().map(|s| (at(s.n), s.e_n)).collect(),
            check: (drawing.validation.rotation.curve.iter())
                .map(|p| ((p.angle / k).to_degrees(), p.error))
                .collect(),
            band: (drawing.tolerance.iter().flat_map(|b| &b.band))
                .map(|p| ((p.angle / k).to_degrees(), p.p5, p.p95))
                .collect(),
        }
    }
}

/// Axis ranges and ticks of a plot of error (mm) against joint angle (degrees) in `rect`;
/// `map` takes (degrees, mm) to the sheet.
pub(super) struct Axes {
    rect: Rect,
    /// Added to the x tick labels: the joint's home angle (degrees), so that x runs over the
    /// joint's travel 0 … Θ and the labels read the robot's joint angles.
    x_label_offset: f64,
    x_hi: f64,
    x_step: f64,
    y_lo: f64,
    y_hi: f64,
    y_step: f64,
}

/// How the tick labels of a plot are set: their class and their distances from the frame (mm).
pub(super) struct TickLabels {
    pub(super) class: &'static str,
    pub(super) below: f64,
    pub(super) left: f64,
    pub(super) raise: f64,
}

/// The main plot's tick labels.
const PLOT_TICKS: TickLabels = TickLabels {
    class: "small",
    below: 3.5,
    left: 1.5,
    raise: 0.7,
};

impl Axes {
    /// Axes over 0 … `range_deg` and over `values` and 0, with about `y_count` ticks on y.
    pub(super) fn fit(
        values: impl Iterator<Item = f64>,
        range_deg: f64,
        rect: Rect,
        y_count: f64,
    ) -> Self {
        let (lo, hi) = values.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let y_step = tick_step(hi - lo, y_count, FINE_STEPS);
        let y_lo = (lo / y_step).floor() * y_step;
        let y_hi = ((hi / y_step).ceil() * y_step).max(y_lo + y_step);
        Axes {
            rect,
            x_label_offset: 0.0,
            x_hi: range_deg.max(1e-9),
            x_step: tick_step(range_deg, 6.0, FINE_STEPS),
            y_lo,
            y_hi,
            y_step,
        }
    }

    fn new(series: &ErrorCurves, design: &crate::model::Design) -> Self {
        let all = series.e_t.iter().chain(&series.e_n).chain(&series.check);
        let band = series.band.iter().flat_map(|p| [p.1, p.2]);
        let axes = Axes::fit(
            all.map(|p| p.1).chain(band),
            design.range.to_degrees(),
            PLOT,
            6.0,
        );
        axes.labelled_from(design.home.to_degrees())
    }

    /// The same axes with x labels that start at `home_deg` (the joint's angle at x = 0).
    pub(super) fn labelled_from(self, home_deg: f64) -> Self {
        Axes {
            x_label_offset: home_deg,
            ..self
        }
    }

    fn x_label(&self, x: f64) -> String {
        let x = if self.x_label_offset == 0.0 {
            x
        } else {
            x + self.x_label_offset
        };
        fixed_text(x, decimals_for(self.x_step))
    }

    pub(super) fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let r = self.rect;
        (
            r.x + r.w * x / self.x_hi,
            r.y + r.h * (self.y_hi - y) / (self.y_hi - self.y_lo),
        )
    }

    /// Grid, tick labels and the zero line (the caller adds the frame over what it draws).
    pub(super) fn draw_grid(&self, g: &mut Group, labels: &TickLabels) {
        let r = self.rect;
        let x_ticks = (self.x_hi / self.x_step + eps::WHOLE_COUNT).floor() as usize;
        for k in 0..=x_ticks {
            let x = k as f64 * self.x_step;
            let (sx, _) = self.map((x, 0.0));
            g.append(line((sx, r.y), (sx, r.y + r.h), "grid"));
            let label = text(sx, r.y + r.h + labels.below, self.x_label(x));
            g.append(
                label
                    .set("class", labels.class)
                    .set("text-anchor", "middle"),
            );
        }
        let y_ticks = ((self.y_hi - self.y_lo) / self.y_step + eps::WHOLE_COUNT).floor() as usize;
        for k in 0..=y_ticks {
            let y = self.y_lo + k as f64 * self.y_step;
            let (_, sy) = self.map((0.0, y));
            g.append(line((r.x, sy), (r.x + r.w, sy), "grid"));
            let label = text(
                r.x - labels.left,
                sy + labels.raise,
                fixed_text(y, decimals_for(self.y_step)),
            );
            g.append(label.set("class", labels.class).set("text-anchor", "end"));
        }
        let (_, zero) = self.map((0.0, 0.0));
        g.append(line((r.x, zero), (r.x + r.w, zero), "thin"));
    }

    /// The main plot's grid and its axis titles.
    fn draw(&self, g: &mut Group) {
        self.draw_grid(g, &PLOT_TICKS);
        g.append(rect(PLOT, "box"));
        let x_title = text(
            PLOT.x + PLOT.w / 2.0,
            PLOT.y + PLOT.h + 8.0,
            "joint angle θ (°)",
        );
        g.append(x_title.set("text-anchor", "middle"));
        let (tx, ty) = (PLOT.x - 11.0, PLOT.y + PLOT.h / 2.0);
        g.append(
            text(tx, ty, "length error (mm), > 0: cable longer")
                .set("text-anchor", "middle")
                .set(
                    "transform",
                    format!("rotate(-90 {} {})", coord(tx), coord(ty)),
                ),
        );
    }
}

/// The error plot: the curves over the axes, e_peak marked, E1 when the envelope method gave it.
pub(super) fn error_plot(drawing: &DrawingInput) -> Group {
    let series = ErrorCurves::new(drawing);
    let axes = Axes::new(&series, &drawing.profile.design);
    let mut g = Group::new().set("id", "error-plot");
    let title = "Length error during the motion (paper Fig. 14)";
    g.append(text(PLOT.x - 14.0, PLOT.y - 9.0, title).set("class", "h2"));
    axes.draw(&mut g);
    if !series.band.is_empty() {
        let upper = series.band.iter().map(|p| axes.map((p.0, p.2)));
        let lower = series.band.iter().rev().map(|p| axes.map((p.0, p.1)));
        let d = polyline_d(upper.chain(lower)) + " Z";
        g.append(path(d, "band"));
    }
    for (points, class) in [
        (&series.e_n, "curve-en"),
        (&series.e_t, "curve-et"),
        (&series.check, "curve-check"),
    ] {
        g.append(path(polyline_d(points.iter().map(|&p| axes.map(p))), class));
    }
    peak_marker(&mut g, &axes, &series, drawing.errors.e_peak);
    if let Some(env) = &drawing.profile.envelope {
        let (x0, y) = axes.map((0.0, env.e1));
        g.append(line((x0, y), (PLOT.x + PLOT.w, y), "cmp-e1"));
        let label = format!(
            "E1 = {} mm (forced by the pins and Arc BC)",
            fixed_text(env.e1, 4)
        );
        // Away from the e_peak label, which sits above its point when e_peak < 0.
        let below = drawing.errors.e_peak < 0.0;
        let ty = if below { y + 2.2 } else { y - 0.8 };
        let t = text(PLOT.x + PLOT.w - 1.0, ty, label).set("class", "tiny");
        g.append(t.set("text-anchor", "end"));
    }
    let band_samples = (drawing.tolerance)
        .filter(|_| !series.band.is_empty())
        .map(|b| b.monte_carlo.feasible);
    plot_legend(
        &mut g,
        drawing.validation.rotation.curve.len(),
        !series.e_t.is_empty(),
        band_samples,
    );
    g
}

/// The method's e_peak, marked where it occurs (on e_t or on an e_n).
fn peak_marker(g: &mut Group, axes: &Axes, series: &ErrorCurves, e_peak: f64) {
    let found = (series.e_t.iter().chain(&series.e_n).chain(&series.check))
        .find(|p| p.1 == e_peak && e_peak != 0.0);
    let Some(&(px, py)) = found else {
        return;
    };
    let s = axes.map((px, py));
    g.append(dot(s, 0.7, "peak"));
    let right = px > 0.6 * axes.x_hi;
    g.append(
        text(
            s.0 + if right { -2.0 } else { 2.0 },
            s.1 + if py >= 0.0 { 4.0 } else { -2.0 },
            format!(
                "e_peak = {} mm at {}°",
                signed(e_peak, 4),
                fixed_text(px, 2)
            ),
        )
        .set("class", "h2")
        .set("text-anchor", if right { "end" } else { "start" }),
    );
}

/// The key inside the plot's upper left corner; the band's row when it is drawn, over
/// `band_samples` samples.
fn plot_legend(g: &mut Group, check_angles: usize, own_record: bool, band_samples: Option<usize>) {
    let check = (
        "curve-check",
        format!("rotation check: true error, {check_angles} angles"),
    );
    let rows = if own_record {
        vec![
            ("curve-et", "running e_t(n) (eq. 21)".to_string()),
            ("curve-en", "step error e_n (eq. 20)".to_string()),
            check,
        ]
    } else {
        vec![check]
    };
    let band = band_samples
        .map(|n| format!("as built: p5–p95 of {n} Monte Carlo samples (all sources but backlash)"));
    let (lx, ly) = (PLOT.x + 3.0, PLOT.y + 4.0);
    let count = rows.len() + usize::from(band.is_some());
    g.append(
        Rectangle::new()
            .set("x", coord(lx - 1.5))
            .set("y", coord(ly - 3.0))
            .set("width", coord(if band.is_some() { 84.0 } else { 70.0 }))
            .set("height", coord(3.2 * count as f64 + 0.9))
            .set("fill", "#fff")
            .set("fill-opacity", "0.85")
            .set("stroke", "#bbb")
            .set("stroke-width", "0.12"),
    );
    for (k, (class, label)) in rows.iter().enumerate() {
        let y = ly + 3.2 * k as f64;
        g.append(line((lx, y - 0.8), (lx + 7.0, y - 0.8), class));
        g.append(text(lx + 9.0, y, label.as_str()).set("class", "small"));
    }
    if let Some(label) = band {
        let y = ly + 3.2 * rows.len() as f64;
        let swatch = Rect {
            x: lx,
            y: y - 1.7,
            w: 7.0,
            h: 1.8,
        };
        g.append(rect(swatch, "band"));
        g.append(text(lx + 9.0, y, label).set("class", "small"));
    }
}
