//! `pulleygen optimize SEARCH [-o DIR]`: the staged search; its tables, plots, summary and the
//! best set as a pulley spec (the list is `export::outputs`), written as one set into
//! DIR/<name>/ (`output::write_set`), and a summary on stderr, with its progress as
//! `progress` shows it.

use super::Outcome;
use super::output;
use anyhow::Context;
use pulleygen::export::write::OutputSet;
use pulleygen::geom::format;
use pulleygen::jobs::optimize::{owns, search_files};
use pulleygen::report::figures;
use pulleygen::search::{self, Param, ParamSet, SearchResult, SearchSpec};
use std::path::Path;

pub fn run(path: &Path, out: &Path) -> anyhow::Result<Outcome> {
    output::install();
    let spec = search::spec::load(path)?;
    let progress = super::progress::from_env();
    let result =
        search::run(&spec, progress.as_ref()).with_context(|| path.display().to_string())?;
    let files = search_files(&spec, &result)?;
    let written = output::write_set(out, &OutputSet::of(&spec.base.name, &files, &owns))?;
    eprint!("{}", summary(&spec, &result));
    eprintln!(
        "wrote {} files to {}",
        files.len(),
        written.folder.display()
    );
    output::report(&written);
    Ok(if result.best.is_some() {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

fn params(s: &ParamSet) -> String {
    s.to_string()
}

/// Up to six decimals, without trailing zeros.
fn short(v: f64) -> String {
    format::short(v, 6)
}

/// The human summary of a search.
fn summary(spec: &SearchSpec, r: &SearchResult) -> String {
    let mut s = format!("{}: {} stages\n", spec.base.name, r.stages.len());
    for (i, (st, ss)) in r.stages.iter().zip(&spec.stages).enumerate() {
        let keep = match ss.keep {
            search::Keep::All => "all".to_string(),
            search::Keep::Best(k) => format!("best {k}"),
        };
        s += &format!(
            "  stage {} ({}), N = {}: {} sets: {}; {} passed the filters, {} kept ({keep} by |{}|)\n",
            i + 1,
            st.name,
            st.steps,
            st.sets.len(),
            outcomes(st),
            st.passed,
            st.kept.len(),
            ss.rank.name()
        );
        if let Some(u) = st.first_unmade() {
            s += &format!(
                "    {} of the sets it could keep cannot be made; the best-ranked ({}): {}: {}\n",
                st.unmade.len(),
                params(&st.sets[u.set].set),
                u.check.name(),
                u.message
            );
        }
        match &st.ranges {
            Some(ranges) => {
                let parts: Vec<String> = Param::ALL
                    .iter()
                    .map(|&p| {
                        let iv = ranges[p.index()];
                        if iv.min == iv.max {
                            format!("{} {}", p.name(), short(iv.min))
                        } else {
                            format!("{} {}..{}", p.name(), short(iv.min), short(iv.max))
                        }
                    })
                    .collect();
                s += &format!("    ranges passed on: {}\n", parts.join(", "));
            }
            None => s += "    kept no set\n",
        }
        if let Some(b) = st.best() {
            s += &format!("    best: {}: {}\n", params(&b.set), figures(b));
        }
        let edges = st.best_on_edges();
        if !edges.is_empty() {
            let parts: Vec<String> = edges
                .iter()
                .map(|e| {
                    format!(
                        "{} {} ({} end of {}..{})",
                        e.param.name(),
                        short(e.value),
                        if e.upper { "upper" } else { "lower" },
                        short(e.range[0]),
                        short(e.range[1])
                    )
                })
                .collect();
            s += &format!(
                "    warning: the best set is at the grid's edge in {}: the optimum may lie past it; widen the range to see\n",
                parts.join(", ")
            );
        }
    }
    match &r.best {
        Some(b) => {
            s += &format!(
                "  best: {}\n        {} (best.yaml)\n",
                params(&b.set),
                figures(b)
            )
        }
        None => match r.stages.last().and_then(|st| st.first_unmade()) {
            Some(u) => {
                s += &format!(
                    "  no set of the last stage can be made, so no best.yaml: {}: {}\n  widen the grid towards sets that can, or change the part (docs/search.md#sets-that-can-be-made)\n",
                    u.check.name(),
                    u.message
                )
            }
            None => s += "  no set survived the last stage\n",
        },
    }
    if let Some(f) = r.refinement.as_ref().filter(|f| f.unmade.is_none()) {
        let grid = f.metric.of(&f.grid_best).abs();
        let pct = if grid > 0.0 {
            100.0 * f.improvement() / grid
        } else {
            0.0
        };
        s += &format!(
            "  refined (Nelder–Mead over {}, {} starts, {} evaluations): {}\n        {}: |{}| {:.6} mm ({:.2} %) below the grid optimum (refined.yaml)\n",
            f.free
                .iter()
                .map(|p| p.param.name())
                .collect::<Vec<_>>()
                .join(", "),
            f.starts.len(),
            f.evaluations(),
            params(&f.best.set),
            figures(&f.best),
            f.metric.name(),
            f.improvement(),
            pct
        );
    }
    if let Some((e, u)) = r.refinement.as_ref().and_then(|f| f.unmade.as_ref()) {
        s += &format!(
            "  the refinement's optimum ({}) cannot be made: {}: {}; no refined.yaml\n",
            params(&e.set),
            u.check.name(),
            u.message
        );
    }
    if let Some(p) = &r.pareto {
        s += &format!(
            "  pareto front (stage {} sets at N = {}): {} candidates, {} satisfied, {} on the front of |e_peak|, bounding radius, |Ey| (pareto.csv)\n",
            p.stage + 1,
            p.steps,
            p.candidates,
            p.points.len(),
            p.front.len()
        );
    }
    s
}

/// A stage's sets by outcome: "13874 satisfied (among them 4 invalid), 13846 unsatisfied, …", the
/// solver's count first (the paper's figure), leaving out the empty ones.
fn outcomes(st: &search::StageResult) -> String {
    let o = st.outcomes();
    let solved_unmade = |reason| {
        st.unmade
            .iter()
            .filter(|u| u.reason == reason && st.sets[u.set].satisfied())
            .count()
    };
    let (invalid, unbuildable) = (
        solved_unmade(search::SetFailureReason::Invalid),
        solved_unmade(search::SetFailureReason::Unbuildable),
    );
    let of_them: Vec<String> = [(invalid, "invalid"), (unbuildable, "unbuildable")]
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, what)| format!("{n} {what}"))
        .collect();
    let mut parts = vec![if of_them.is_empty() {
        format!("{} satisfied", st.satisfied)
    } else {
        format!(
            "{} satisfied (among them {})",
            st.satisfied,
            of_them.join(", ")
        )
    }];
    parts.extend(
        [
            (o.unsatisfied, "unsatisfied"),
            (o.screened, "screened"),
            (o.invalid - invalid, "invalid"),
            (o.unbuildable - unbuildable, "unbuildable"),
        ]
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, what)| format!("{n} {what}")),
    );
    parts.join(", ")
}
