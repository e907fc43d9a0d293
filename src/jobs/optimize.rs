//! The files of a staged search, written into `DIR/<name>/` in this order: per stage
//! `stage-N.csv`, `stage-N-l_oc.svg` and `stage-N-dc.svg`; `summary.json`; `best.yaml` when a set
//! survived the last stage (it can be made: `search::make`); `refined.yaml` with a refinement
//! whose optimum can be made; `pareto.csv`, `pareto-radius.svg`
//! and `pareto-ey.svg` with a Pareto front.

use crate::export::{Rendered, csv};
use crate::render::search::{self as plot, Size};
use crate::report::search::{self as json, SearchSummary, figures};
use crate::search::{self, Param, SearchResult, SearchSpec};
use crate::spec::emit;
use std::io;

/// Whether `path` (inside the search's folder) is a file `optimize` writes: `stage-N.csv`,
/// `stage-N-l_oc.svg`, `stage-N-dc.svg`, `summary.json`, `best.yaml`, `refined.yaml`,
/// `pareto.csv`, `pareto-radius.svg`, `pareto-ey.svg`.
pub fn owns(path: &str) -> bool {
    const FIXED: [&str; 6] = [
        "summary.json",
        "best.yaml",
        "refined.yaml",
        "pareto.csv",
        "pareto-radius.svg",
        "pareto-ey.svg",
    ];
    let stage = |rest: &str| {
        let digits = rest.len() - rest.trim_start_matches(|c: char| c.is_ascii_digit()).len();
        digits > 0 && matches!(&rest[digits..], ".csv" | "-l_oc.svg" | "-dc.svg")
    };
    FIXED.contains(&path) || path.strip_prefix("stage-").is_some_and(stage)
}

/// Every file of a search, in the order listed above.
pub fn search_files(spec: &SearchSpec, r: &SearchResult) -> io::Result<Vec<Rendered>> {
    let mut files = Vec::new();
    for (i, (stage, stage_spec)) in r.stages.iter().zip(&spec.stages).enumerate() {
        let n = i + 1;
        files.push(Rendered::new(
            format!("stage-{n}.csv"),
            csv::stage_bytes(stage),
        ));
        for p in [Param::LOc, Param::Dc] {
            let svg = plot::stage_error_against(stage, n, stage_spec.rank, p);
            files.push(Rendered::new(format!("stage-{n}-{}.svg", p.name()), svg));
        }
    }
    let mut summary = Vec::new();
    json::write(&SearchSummary::of(spec, r), &mut summary)?;
    files.push(Rendered::new("summary.json", summary));
    let last_steps = r.stages.last().map_or(spec.base.solver.steps, |s| s.steps);
    if let Some(best) = &r.best {
        let best_spec = search::spec_of(spec, &best.set, last_steps, "-best");
        let comment = format!(
            "Best set of the staged search {} (last stage, N = {}): {}",
            spec.base.name,
            last_steps,
            figures(best)
        );
        files.push(Rendered::new(
            "best.yaml",
            emit::to_yaml(&best_spec, &comment),
        ));
    }
    if let Some(refined) = r.refinement.as_ref().filter(|f| f.unmade.is_none()) {
        let s = search::spec_of(spec, &refined.best.set, refined.steps, "-refined");
        let comment = format!(
            "Nelder–Mead refinement of the staged search {} (N = {}): {}\n|{}| {:.6} mm below the grid optimum",
            spec.base.name,
            refined.steps,
            figures(&refined.best),
            refined.metric.name(),
            refined.improvement()
        );
        files.push(Rendered::new("refined.yaml", emit::to_yaml(&s, &comment)));
    }
    if let Some(front) = &r.pareto {
        let mut table = Vec::new();
        csv::write_pareto(front, &mut table)?;
        files.push(Rendered::new("pareto.csv", table));
        files.push(Rendered::new(
            "pareto-radius.svg",
            plot::pareto_against(front, Size::BoundingRadius),
        ));
        files.push(Rendered::new(
            "pareto-ey.svg",
            plot::pareto_against(front, Size::AbsEy),
        ));
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_searchs_own_files() {
        for own in [
            "stage-1.csv",
            "stage-12-l_oc.svg",
            "stage-3-dc.svg",
            "best.yaml",
            "pareto-ey.svg",
        ] {
            assert!(super::owns(own), "{own}");
        }
        for other in [
            "stage-.csv",
            "stage-1.txt",
            "stage-x-dc.svg",
            "notes.md",
            "report.json",
            "a/best.yaml",
        ] {
            assert!(!super::owns(other), "{other}");
        }
    }
}
