//! `pulleygen check SPEC [--json] [--no-budget]`: a pulley spec, or a spool spec (`law:`).

use super::Outcome;

use pulleygen::jobs::{Checkable, SpoolJob};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

pub fn run(path: &Path, json: bool, no_budget: bool) -> anyhow::Result<Outcome> {
    let job = match Checkable::load(path)? {
        Checkable::Pulley(job) => job,
        Checkable::Spool(spool) => return spool_check(&spool, json),
    };
    if no_budget {
        job.skip_budget();
    }
    let mut out = std::io::stdout().lock();
    if json {
        out.write_all(&job.report()?)?;
    } else {
        write!(out, "{}", super::pair::summary(&job))?;
    }
    Ok(super::pair::outcome(&job))
}

/// A spool pulley: its outline synthesised from the law and checked as exported.
fn spool_check(job: &SpoolJob, json: bool) -> anyhow::Result<Outcome> {
    let mut out = std::io::stdout().lock();
    if json {
        out.write_all(&job.report())?;
    } else {
        write!(out, "{}", spool_summary(job))?;
    }
    Ok(if job.passed() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

pub(super) fn spool_summary(job: &SpoolJob) -> String {
    let (spec, law) = (&job.spec, &job.spec.law);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: spool pulley, {:.1}° turn, spring {} N/mm with {} N preload",
        spec.name,
        law.range.to_degrees(),
        law.spring.stiffness,
        law.spring.preload
    );
    let a = match &job.result {
        Ok(a) => a,
        Err(e) => {
            let _ = writeln!(s, "  no outline: {e}");
            let _ = writeln!(s, "  validation: FAILED");
            return s;
        }
    };
    let c = &a.check;
    let (first, last) = (&c.samples[0], &c.samples[c.samples.len() - 1]);
    let anchor = a.spool.polygon[a.spool.anchor];
    let _ = writeln!(
        s,
        "  outline: overall radius {:.3} mm, {} vertices, anchor at ({:.3}, {:.3}) mm",
        a.overall_radius(),
        a.spool.polygon.len(),
        anchor.x,
        anchor.y
    );
    let _ = writeln!(
        s,
        "  spring: tension {:.3} → {:.3} N, cable wound {:.3} mm",
        first.tension, last.tension, last.length
    );
    let _ = writeln!(
        s,
        "  torque error (rotation check of the outline as exported): {:.6} N·mm at θ = {:.2}°, {:.4} % of the target's peak {:.3} N·mm",
        c.torque_error.0,
        c.torque_error.1.to_degrees(),
        c.torque_error_percent(),
        c.target_peak
    );
    let _ = writeln!(
        s,
        "  length error: {:.6} mm at θ = {:.2}°",
        c.length_error.0,
        c.length_error.1.to_degrees()
    );
    if let Some(b) = job.part() {
        let part = &b.part;
        let hub = part.hub.describe(|v| format!("{v:.3}"));
        let _ = write!(
            s,
            "  part: overall radius {:.3} mm, {hub}, bore ⌀{:.3}",
            b.extent.overall_radius,
            2.0 * part.bore.radius
        );
        if let Some(h) = part.anchor_hole {
            let _ = write!(
                s,
                ", cable-end hole ⌀{:.3} at ({:.3}, {:.3}) mm, wall {:.3} mm",
                h.diameter, h.center.x, h.center.y, h.wall
            );
        }
        s.push('\n');
    }
    let problems = job.problems();
    for p in &problems {
        let _ = writeln!(s, "  error: {p}");
    }
    let verdict = if problems.is_empty() {
        "passed"
    } else {
        "FAILED"
    };
    let _ = writeln!(s, "  validation: {verdict}");
    s
}
