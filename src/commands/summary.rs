//! The human summary of a solved and validated spec, as `check` prints it and `build` (through
//! `pair::Job`) prints it before writing.

use pulleygen::analysis::Analysis;
use pulleygen::check::{Finding, Severity, Validation, causes};
use pulleygen::report::{self, DerivedFigures};

/// The human summary of a solved and validated spec.
/// `v` is the findings to list: the analysis's own, or a pair's.
pub fn summary(a: &Analysis, v: &Validation) -> String {
    let (spec, profile) = (&a.spec, &a.profile);
    let e = a.reported.errors;
    let fig = DerivedFigures::new(spec, profile, &e);
    let status = if profile.satisfied() && !v.passed() {
        "solved, validation FAILED"
    } else {
        report::status_word(profile)
    };
    let mut s = format!(
        "{}: {status} (method {}, N = {})\n",
        spec.name,
        spec.solver.method.name(),
        spec.solver.steps
    );
    s += &levers(&spec.design, spec.part.hub_teeth);
    s += &built(a);
    if let Some(f) = profile.summary.failure {
        s += &format!(
            "  failed at step {} of {} (joint angle {:.3}°): {}\n",
            f.step,
            spec.solver.steps,
            spec.design
                .joint_angle(f.step as f64 * profile.step_angle())
                .to_degrees(),
            f.reason.describe()
        );
        s += &format!("  figures below cover steps 1..{}\n", f.step - 1);
    }
    // The paper's method on its own outline reports its step record; otherwise the figures
    // are the rotation check's (analysis::analyse).
    let (peak_is, max_is) = if profile.record_describes(&a.outline) {
        (
            "largest |e_n| or running |e_t|",
            "largest |e_n| or final |e_t|",
        )
    } else {
        (
            "true length error, rotation check",
            "largest true step change or final error",
        )
    };
    s += &format!(
        "  e_peak          {:+.6} mm  (ideal cable: {peak_is})\n",
        e.e_peak
    );
    s += &format!("  e_max_eq21      {:+.6} mm  ({max_is})\n", e.e_max_eq21);
    s += &format!("  final e_t       {:+.6} mm\n", e.e_final);
    if let Some(env) = &profile.envelope {
        s += &format!(
            "  E1              {:.6} mm  (error forced on any convex Arc AB with these pins and Arc BC)\n",
            env.e1
        );
    }
    let rot = &a.validation.rotation;
    s += &format!(
        "  rotation check  peak {:+.6} mm at {:.3}°, |check − e_t| ≤ {:.1e} mm\n",
        rot.peak.error,
        spec.design.joint_angle(rot.peak.angle).to_degrees(),
        rot.max_disagreement
    );
    s += &format!(
        "  steps on bound  lower {}, upper {}, free {}\n",
        fig.steps_on_lower_bound, fig.steps_on_upper_bound, fig.steps_free
    );
    s += &format!(
        "  without compensation r1·Θ = {:.3} mm ({:.2}° upper-joint coupling)\n",
        fig.uncompensated_change, fig.uncompensated_coupling_angle_deg
    );
    s += &format!(
        "  predicted upper-joint coupling {:+.3}° (e_peak / {} mm upper pulley radius)\n",
        fig.coupling_angle_deg, spec.upper_pulley_radius
    );
    if let Some(budget) = a.budget() {
        s += &super::tolerance::line(budget);
    }
    s += &methods(a);
    s + &findings(v)
}

/// The headline: the built part's true e_peak (the cable of the spec's bend radius on the
/// exported outline) and its size, when the profile is satisfied.
fn built(a: &Analysis) -> String {
    if !a.profile.satisfied() {
        return String::new();
    }
    let mut s = match a.validation.figures.corners.built_peak() {
        Some((peak, source)) => format!("  e_peak built    {peak:+.6} mm  ({source})\n"),
        None => format!(
            "  e_peak built    not measured: {}\n",
            a.validation
                .figures
                .corners
                .not_rounded
                .as_deref()
                .unwrap_or("the outline could not be rounded")
        ),
    };
    if let Some(b) = &a.built {
        let x = &b.extent;
        let [x0, y0, x1, y1] = x.bounds;
        s += &format!(
            "  part            overall radius {:.3} mm, {:.3} × {:.3} × {:.3} mm (x × y × height)\n",
            x.overall_radius,
            x1 - x0,
            y1 - y0,
            b.print.height
        );
    }
    s
}

/// The range levers, one line, when any is not the paper's.
fn levers(d: &pulleygen::Design, hub_teeth: u32) -> String {
    if d.is_paper_joint() {
        return String::new();
    }
    let joint_teeth = (d.ratio * hub_teeth as f64).round();
    format!(
        "  joint           {:.3}° from {:.3}°, belt {joint_teeth}:{hub_teeth} (k = {:.4}): pulley turns {:.3}°, r1/k = {:.4} mm; Arc BC span {:.3}°\n",
        d.range.to_degrees(),
        d.home.to_degrees(),
        d.ratio,
        d.turn().to_degrees(),
        d.rate(),
        d.span.to_degrees()
    )
}

/// Both methods on the same pins, and which to use.
fn methods(a: &Analysis) -> String {
    let Some(m) = &a.methods else {
        return "  both methods on these pins: the paper's method needs an Arc BC span of 90°\n"
            .to_string();
    };
    let mut s = String::from(
        "  both methods on these pins (true e_peak, sharp outlines):
",
    );
    for run in [&m.paper, &m.envelope] {
        let result = match (run.e_peak, run.failure) {
            (Some(e), _) => format!("{e:+.6} mm, outline radius {:.3} mm", run.outline_radius),
            (None, Some(f)) => format!("unsatisfied at step {}: {}", f.step, f.reason.describe()),
            (None, None) => "no profile".to_string(),
        };
        s += &format!(
            "    {:<9} {result}
",
            run.method.name()
        );
    }
    s += &format!(
        "    E1        {:.6} mm
",
        m.e1
    );
    s += &format!(
        "    so: {}
",
        m.advice()
    );
    s
}

/// The verdict and one line per cause of the warnings and errors (`check::causes`): repeats
/// counted on their first, the findings that follow from an earlier error counted under it.
fn findings(v: &Validation) -> String {
    let mut s = format!(
        "  validation      {}: {} error(s), {} warning(s), {} note(s)\n",
        if v.passed() { "passed" } else { "FAILED" },
        v.count(Severity::Error),
        v.count(Severity::Warning),
        v.count(Severity::Info)
    );
    let by_cause = causes::of(v.findings(), Severity::Warning);
    for c in &by_cause.listed {
        let f = c.first;
        let word = match f.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "note",
        };
        let at = f.location.describe();
        let at = if at.is_empty() {
            String::new()
        } else {
            format!(" ({at})")
        };
        let more = match (c.more, c.span.is_empty()) {
            (0, _) => String::new(),
            (n, true) => format!(" (and {n} more like it)"),
            (n, false) => format!(" (and {n} more like it, at {})", c.span),
        };
        s += &format!("    {word} [{}] {}{at}{more}\n", f.check.name(), f.message);
    }
    if let (Some(root), false) = (by_cause.root, by_cause.following.is_empty()) {
        s += &format!("    {}\n", following(root, &by_cause.following));
    }
    s
}

/// "and 3 findings that follow from the convexity error (contact, part): `pulleygen check --json`
/// lists them".
pub fn following(root: &Finding, following: &[&Finding]) -> String {
    let mut checks: Vec<&str> = Vec::new();
    for f in following {
        if !checks.contains(&f.check.name()) {
            checks.push(f.check.name());
        }
    }
    let n = following.len();
    format!(
        "and {n} finding{} that follow{} from the {} error ({}): `pulleygen check --json` lists {}",
        if n == 1 { "" } else { "s" },
        if n == 1 { "s" } else { "" },
        root.check.name(),
        checks.join(", "),
        if n == 1 { "it" } else { "them" }
    )
}
