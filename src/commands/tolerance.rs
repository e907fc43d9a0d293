//! `pulleygen tolerance SPEC [--json]`: the tolerance budget of a spec's built part.

use super::Outcome;
use pulleygen::analysis::{self, Analysis};
use pulleygen::geom::format::with_interval;
use pulleygen::spec;
use pulleygen::tolerance::{Budget, SourceKind};
use std::io::Write;
use std::path::Path;

pub fn run(path: &Path, json: bool) -> anyhow::Result<Outcome> {
    let analysis = analysis::analyse(spec::load(path)?);
    if !analysis.profile.satisfied() {
        anyhow::bail!(
            "{}: the design is unsatisfied; there is no part to budget",
            path.display()
        );
    }
    let budget = analysis
        .budget()
        .ok_or_else(|| anyhow::anyhow!("{}: the nominal rig has no cable path", path.display()))?;
    let mut out = std::io::stdout().lock();
    if json {
        serde_json::to_writer_pretty(&mut out, &budget)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", table(&analysis, budget))?;
    }
    Ok(Outcome::Success)
}

/// The one-line summary `check` prints.
pub fn line(b: &Budget) -> String {
    let mc = &b.monte_carlo;
    format!(
        "  as built        nominal {:.6} mm; backlash loop {:.4} mm; p95 of {} samples:\n\
         \x20                 design sources {}\n\
         \x20                 all            {}\n\
         \x20                 after a trim   {}\n",
        b.nominal_mm,
        b.backlash.loop_mm,
        mc.feasible,
        with_interval(mc.design.p95, mc.design.p95_interval, "mm"),
        with_interval(mc.all.p95, mc.all.p95_interval, "mm"),
        with_interval(b.trim.p95_after_mm, b.trim.p95_after_interval, "mm"),
    )
}

fn table(a: &Analysis, b: &Budget) -> String {
    let t = &a.spec.tolerances;
    let mut s = format!(
        "{}: the error as built (exact cable model, {} angles, {} Monte Carlo samples, seed {})\n",
        a.spec.name,
        b.band.len(),
        t.samples,
        t.seed
    );
    s += &format!("  nominal |e_peak|   {:.6} mm\n", b.nominal_mm);
    s += "  source            tolerance   first-order term   share   kind\n";
    for term in &b.first_order {
        let unit = if term.source == "phase" { "°" } else { "mm" };
        s += &format!(
            "  {:<16} ±{:<6} {:<3} {:>10.6} mm    {:>5.1} %   {}\n",
            term.source,
            term.tolerance,
            unit,
            term.term_mm,
            100.0 * term.share,
            match term.kind {
                SourceKind::Design => "design",
                SourceKind::Rig => "rig",
            }
        );
    }
    s += &format!(
        "  RSS {:.6} mm, worst-case sum {:.6} mm\n",
        b.rss_mm, b.worst_case_mm
    );
    let mc = &b.monte_carlo;
    s += &format!(
        "  Monte Carlo ({} of {} samples feasible), |e_peak|:\n",
        mc.feasible, mc.samples
    );
    s += &format!(
        "    design sources   p50 {:.6}  max {:.6} mm  p95 {} (one-at-a-time model, what \
         rank: e_peak_p95 uses: p95 {:.6} mm)\n",
        mc.design.p50,
        mc.design.max,
        with_interval(mc.design.p95, mc.design.p95_interval, "mm"),
        mc.design_model_p95
    );
    s += &format!(
        "    all but backlash p50 {:.6}  max {:.6} mm  p95 {}\n",
        mc.all.p50,
        mc.all.max,
        with_interval(mc.all.p95, mc.all.p95_interval, "mm"),
    );
    s += &format!(
        "  belt slack {:.4} mm (the pulley lags {:.2}°): hysteresis loop {:.6} mm wide (at least \
         {:.6} mm where it lags fully)\n",
        b.backlash.belt_slack_mm,
        b.backlash.backlash_deg.to_degrees(),
        b.backlash.loop_mm,
        b.backlash.loop_min_mm
    );
    s += &format!(
        "  rate trim: {:+.6} mm per joint degree ({:+.6}° of upper joint per degree) leaves {:.6} mm \
         on the nominal part; each part trimmed on its own leaves p95 {} (its slope within \
         ±{:.6} mm/° of the nominal, p95)\n",
        b.trim.mm_per_deg,
        b.trim.upper_deg_per_deg,
        b.trim.nominal_after_mm,
        with_interval(b.trim.p95_after_mm, b.trim.p95_after_interval, "mm"),
        b.trim.p95_slope_spread_mm_per_deg
    );
    s
}
