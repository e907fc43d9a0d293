//! `pulleygen check SPEC [--json]`.

use super::Outcome;
use pulleygen::export::report::{self, Figures};
use pulleygen::profile::{self, Profile};
use pulleygen::spec::{self, Spec};
use std::io::Write;
use std::path::Path;

pub fn run(path: &Path, json: bool) -> anyhow::Result<Outcome> {
    let spec = spec::load(path)?;
    let profile = profile::solve(&spec.design, &spec.solver);
    let mut out = std::io::stdout().lock();
    if json {
        report::write::<()>(&spec, &profile, None, &mut out)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", summary(&spec, &profile))?;
    }
    Ok(if profile.satisfied() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

/// The human summary of a solved spec.
pub fn summary(spec: &Spec, profile: &Profile) -> String {
    let e = profile.summary.errors;
    let fig = Figures::new(spec, profile);
    let mut s = format!(
        "{}: {} (method {}, N = {})\n",
        spec.name,
        report::status_word(profile),
        spec.solver.method.name(),
        spec.solver.steps
    );
    if let Some(f) = profile.summary.failure {
        s += &format!(
            "  failed at step {} of {} (joint angle {:.3}°): {}\n",
            f.step,
            spec.solver.steps,
            (f.step as f64 * profile.step_angle()).to_degrees(),
            f.reason.describe()
        );
        s += &format!("  figures below cover steps 1..{}\n", f.step - 1);
    }
    s += &format!(
        "  e_peak          {:+.6} mm  (largest |e_n| or running |e_t|)\n",
        e.e_peak
    );
    s += &format!(
        "  e_max_eq21      {:+.6} mm  (largest |e_n| or final |e_t|)\n",
        e.e_max_eq21
    );
    s += &format!("  final e_t       {:+.6} mm\n", e.e_final);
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
    s
}
