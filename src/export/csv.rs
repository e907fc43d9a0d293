//! stage-N.csv and pareto.csv: the table of a stage's sets and of the Pareto front, fixed
//! formatting, rows in tuple order.
//!
//! Takes a `StageResult` or a `ParetoFront`; gives bytes or writes them to a writer.
//! Parameters print as their grid values (`-0.09`, `34.5`); error figures with nine decimals
//! (`geom::format::write_fixed`); −0 is written as 0. Rows are rendered in parallel chunks and
//! joined in order, so the bytes do not depend on the thread count. Layout: the headers, the
//! stage table (with its per-column cache of formatted grid values), the Pareto table, then
//! the cell formats. The span column (`span_deg`, after `r1`) is written only when some set
//! has a span other than the paper's 90°, so the tables of a search without one keep their
//! shape.

use crate::geom::format::{norm_zero, write_fixed};
use crate::search::evaluate::{Evaluated, SetFailureReason};
use crate::search::stage::StageResult;
use crate::search::{PAPER_SPAN_DEG, PARAM_COUNT, Param, ParamSet, ParetoFront};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::io::{self, Write};

/// The header of a stage table.
pub const STAGE_HEADER: &str =
    "fx,fy,ex,ey,l_oc,dc,r1,status,failure_step,failure_reason,e_max_eq21,e_peak,e_final";

/// The span column, inserted after `r1` when a table has one.
const SPAN_COLUMN: &str = ",span_deg";

/// `header` with the span column after `r1` when `with_span`.
fn header(header: &str, with_span: bool) -> String {
    if with_span {
        header.replacen(",r1,", &format!(",r1{SPAN_COLUMN},"), 1)
    } else {
        header.to_string()
    }
}

/// Whether any of `sets` has a span other than the paper's.
fn has_span<'a>(mut sets: impl Iterator<Item = &'a ParamSet>) -> bool {
    sets.any(|s| s.get(Param::Span) != PAPER_SPAN_DEG)
}

/// The column a stage that ranks or filters by `e_peak_p95` adds (empty for the sets it did
/// not compute it for: those that failed the stage's other filters).
pub const ROBUST_COLUMN: &str = ",e_peak_p95";

/// The header of the Pareto table.
pub const PARETO_HEADER: &str =
    "fx,fy,ex,ey,l_oc,dc,r1,e_max_eq21,e_peak,e_final,abs_e_peak,bounding_radius,abs_ey";

/// Rows rendered per parallel task.
const ROWS_PER_TASK: usize = 2048;

/// Writes the stage's table.
pub fn write_stage(stage: &StageResult, out: &mut impl Write) -> io::Result<()> {
    out.write_all(&stage_bytes(stage))
}

/// The stage's table as bytes.
pub fn stage_bytes(stage: &StageResult) -> Vec<u8> {
    let columns = GridColumns::of(stage);
    let parts: Vec<String> = stage
        .sets
        .par_chunks(ROWS_PER_TASK)
        .enumerate()
        .map(|(k, rows)| {
            let mut s = String::with_capacity(rows.len() * 112);
            for (j, e) in rows.iter().enumerate() {
                let unmade = stage.unmade_of(k * ROWS_PER_TASK + j).map(|u| u.reason);
                stage_row(&columns, e, unmade, stage.robust, &mut s);
            }
            s
        })
        .collect();
    let mut bytes = Vec::with_capacity(parts.iter().map(String::len).sum::<usize>() + 128);
    bytes.extend_from_slice(header(STAGE_HEADER, columns.with_span).as_bytes());
    if stage.robust {
        bytes.extend_from_slice(ROBUST_COLUMN.as_bytes());
    }
    bytes.push(b'\n');
    for p in parts {
        bytes.extend_from_slice(p.as_bytes());
    }
    bytes
}

/// Each parameter's grid values already formatted: a grid has few values per parameter.
struct GridColumns {
    values: [Vec<(u64, String)>; PARAM_COUNT],
    /// Whether the table has the span column.
    with_span: bool,
}

impl GridColumns {
    fn of(stage: &StageResult) -> Self {
        let format = |values: &[f64]| {
            values
                .iter()
                .map(|&v| {
                    let mut s = String::new();
                    param(v, &mut s);
                    (v.to_bits(), s)
                })
                .collect()
        };
        let l_oc = stage.axes[Param::LOc.index()].values().unwrap_or(&[]);
        GridColumns {
            values: Param::ALL.map(|p| format(stage.axes[p.index()].values().unwrap_or(l_oc))),
            with_span: has_span(stage.sets.iter().map(|e| &e.set)),
        }
    }

    fn write(&self, set: &ParamSet, s: &mut String) {
        let count = if self.with_span {
            PARAM_COUNT
        } else {
            Param::Span.index()
        };
        for (column, v) in self.values.iter().zip(set.0).take(count) {
            match column.iter().find(|(bits, _)| *bits == v.to_bits()) {
                Some((_, text)) => s.push_str(text),
                None => param(v, s),
            }
        }
    }
}

/// One row; a set the solver satisfied that cannot be made (`unmade`) says why in
/// `failure_reason` (`invalid`, `unbuildable`) with no failure step.
fn stage_row(
    columns: &GridColumns,
    e: &Evaluated,
    unmade: Option<SetFailureReason>,
    robust: bool,
    s: &mut String,
) {
    columns.write(&e.set, s);
    match (e.failure, unmade) {
        (None, None) => s.push_str("satisfied,,,"),
        (None, Some(reason)) => {
            let _ = write!(s, "satisfied,,{},", reason.name());
        }
        (Some(f), _) => {
            let _ = write!(s, "unsatisfied,{},{},", f.step, f.reason.name());
        }
    }
    fixed(e.errors.e_max_eq21, s);
    s.push(',');
    fixed(e.errors.e_peak, s);
    s.push(',');
    fixed(e.errors.e_final, s);
    if robust {
        s.push(',');
        if let Some(p) = e.e_peak_p95 {
            fixed(p, s);
        }
    }
    s.push('\n');
}

/// Writes the Pareto front's table (front members only, best |e_peak| first).
pub fn write_pareto(front: &ParetoFront, out: &mut impl Write) -> io::Result<()> {
    let mut s = String::with_capacity(front.front.len() * 128 + 128);
    let with_span = has_span(front.front.iter().map(|&i| &front.points[i].set));
    s.push_str(&header(PARETO_HEADER, with_span));
    s.push('\n');
    for &i in &front.front {
        let p = &front.points[i];
        params(&p.set, with_span, &mut s);
        for v in [
            p.errors.e_max_eq21,
            p.errors.e_peak,
            p.errors.e_final,
            p.errors.e_peak.abs(),
            p.bounding_radius,
            p.set.get(Param::Ey).abs(),
        ] {
            fixed(v, &mut s);
            s.push(',');
        }
        s.pop();
        s.push('\n');
    }
    out.write_all(s.as_bytes())
}

/// The seven parameters, each followed by a comma.
fn params(set: &ParamSet, with_span: bool, s: &mut String) {
    let count = if with_span {
        PARAM_COUNT
    } else {
        Param::Span.index()
    };
    for &v in set.0.iter().take(count) {
        param(v, s);
    }
}

/// A parameter in shortest round-trip form (−0 as 0), followed by a comma.
fn param(v: f64, s: &mut String) {
    let _ = write!(s, "{},", norm_zero(v));
}

/// An error figure: nine decimals, −0 as 0.
fn fixed(v: f64, s: &mut String) {
    write_fixed(s, v, 9);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::ErrorFigures;
    use crate::search::evaluate::{SetFailure, SetFailureReason};

    #[test]
    fn fixed_normalises_negative_zero() {
        let mut s = String::new();
        fixed(-1e-12, &mut s);
        s.push(' ');
        fixed(-0.0, &mut s);
        s.push(' ');
        fixed(-0.1134973871, &mut s);
        assert_eq!(s, "0.000000000 0.000000000 -0.113497387");
    }

    #[test]
    fn rows_have_the_columns_of_the_header() {
        let e = Evaluated {
            set: ParamSet([-45.0, 2.0, 36.0, -20.0, 36.0, -0.09, 13.0, 90.0]),
            errors: ErrorFigures {
                e_peak: 0.1,
                e_max_eq21: -0.2,
                e_final: 0.0,
            },
            failure: Some(SetFailure {
                step: 7,
                reason: SetFailureReason::Bounds,
            }),
            e_peak_p95: None,
            made: None,
        };
        let mut s = String::new();
        let columns = GridColumns {
            values: std::array::from_fn(|_| Vec::new()),
            with_span: false,
        };
        stage_row(&columns, &e, None, false, &mut s);
        assert_eq!(
            s,
            "-45,2,36,-20,36,-0.09,13,unsatisfied,7,bounds,-0.200000000,0.100000000,0.000000000\n"
        );
        assert_eq!(
            s.trim_end().split(',').count(),
            STAGE_HEADER.split(',').count()
        );
        // A set the solver satisfied that cannot be made keeps its status and says why.
        let solved = Evaluated {
            failure: None,
            made: Some(false),
            ..e
        };
        let mut s = String::new();
        stage_row(
            &columns,
            &solved,
            Some(SetFailureReason::Unbuildable),
            false,
            &mut s,
        );
        assert_eq!(
            s,
            "-45,2,36,-20,36,-0.09,13,satisfied,,unbuildable,-0.200000000,0.100000000,0.000000000\n"
        );
    }
}
