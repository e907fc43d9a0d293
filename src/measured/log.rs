//! Bench logs: CSV with a header, one file per run.
//!
//! Takes the text of a log, its file name and the spec's joint range; gives a `Run` or every
//! problem found, each with the file, line, column, value and what was expected. Columns:
//! `joint_deg` (or `joint_rad`), one or both of `length_mm` (`length_um`, `length_m`) and
//! `upper_joint_deg` (`upper_joint_rad`), optionally `direction` (+1 / −1; without it a run's
//! direction is that of its angles). Lines whose first non-blank character is `#` are comments,
//! blank lines are skipped, other columns (a time stamp) are read past; a leading UTF-8 byte
//! order mark (Excel's "CSV UTF-8") is skipped. Within a stretch of one
//! direction the joint angle must move strictly that way; every angle must lie in [0, Θ].

use super::{Direction, Run, Sample};
use crate::geom::eps;
use std::fmt;
use std::path::{Path, PathBuf};

/// One problem of a log (line and column from 1; column 0 when the whole line is meant).
#[derive(Clone, Debug, PartialEq)]
pub struct LogProblem {
    /// The line in the file.
    pub line: usize,
    /// The column (character) where the value starts.
    pub column: usize,
    /// What is wrong: the column's name, the value and what was expected.
    pub message: String,
}

/// Why a log could not be read.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    /// The file could not be read.
    #[error("{file}: cannot read the log")]
    Read {
        /// The log file.
        file: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file is not a log the comparison can use.
    #[error("{}: {}", .file.display(), problems_text(.problems))]
    Invalid {
        /// The log file.
        file: PathBuf,
        /// The problems, in file order (at most `MAX_PROBLEMS`).
        problems: Vec<LogProblem>,
    },
}

/// How many problems a file reports at most.
pub const MAX_PROBLEMS: usize = 20;

impl fmt::Display for LogProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {} column {}: {}",
            self.line, self.column, self.message
        )
    }
}

fn problems_text(problems: &[LogProblem]) -> String {
    match problems {
        [one] => one.to_string(),
        many => {
            let mut s = format!("{} problems:", many.len());
            for p in many {
                s += &format!("\n  {p}");
            }
            s
        }
    }
}

/// What a column holds and the factor to mm or radians.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Quantity {
    Joint(f64),
    Length(f64),
    Upper(f64),
    Direction,
    Other,
}

const ANGLE_UNITS: &[(&str, f64)] = &[("deg", std::f64::consts::PI / 180.0), ("rad", 1.0)];
const LENGTH_UNITS: &[(&str, f64)] = &[("mm", 1.0), ("um", 1e-3), ("m", 1e3)];

/// The quantity a header name stands for, or what was expected.
fn quantity(name: &str) -> Result<Quantity, String> {
    if name == "direction" {
        return Ok(Quantity::Direction);
    }
    let known = [
        (
            "upper_joint",
            ANGLE_UNITS,
            Quantity::Upper as fn(f64) -> Quantity,
        ),
        ("joint", ANGLE_UNITS, Quantity::Joint),
        ("length", LENGTH_UNITS, Quantity::Length),
    ];
    for (base, units, make) in known {
        let Some(rest) = name.strip_prefix(base) else {
            continue;
        };
        let expected = || {
            let list: Vec<String> = units.iter().map(|u| format!("{base}_{}", u.0)).collect();
            list.join(" or ")
        };
        let Some(unit) = rest.strip_prefix('_') else {
            if rest.is_empty() {
                return Err(format!(
                    "no unit in the column name: expected {}",
                    expected()
                ));
            }
            continue;
        };
        return match units.iter().find(|u| u.0 == unit) {
            Some(u) => Ok(make(u.1)),
            None => Err(format!(
                "unit `{unit}` cannot be read: expected {}",
                expected()
            )),
        };
    }
    Ok(Quantity::Other)
}

/// The fields of a line with the column (from 1) where each starts, trimmed.
fn fields(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for part in line.split(',') {
        let lead = part.len() - part.trim_start().len();
        let column = line[..start + lead].chars().count() + 1;
        out.push((column, part.trim()));
        start += part.len() + 1;
    }
    out
}

/// The header's columns: where each quantity is (field index) and its factor.
#[derive(Default)]
struct Columns {
    names: Vec<String>,
    joint: Option<(usize, f64)>,
    length: Option<(usize, f64)>,
    upper: Option<(usize, f64)>,
    direction: Option<usize>,
}

fn header(line_no: usize, line: &str, problems: &mut Vec<LogProblem>) -> Columns {
    let mut c = Columns::default();
    for (i, (column, name)) in fields(line).into_iter().enumerate() {
        let mut problem = |message: String| {
            problems.push(LogProblem {
                line: line_no,
                column,
                message,
            })
        };
        if c.names.iter().any(|n| n == name) {
            problem(format!("column `{name}` appears twice"));
        }
        c.names.push(name.to_string());
        let slot = match quantity(name) {
            Ok(Quantity::Joint(f)) => Some((&mut c.joint, f)),
            Ok(Quantity::Length(f)) => Some((&mut c.length, f)),
            Ok(Quantity::Upper(f)) => Some((&mut c.upper, f)),
            Ok(Quantity::Direction) => {
                c.direction = Some(i);
                None
            }
            Ok(Quantity::Other) => None,
            Err(why) => {
                problem(format!("column `{name}`: {why}"));
                None
            }
        };
        if let Some((slot, factor)) = slot {
            if slot.is_some() {
                problem(format!(
                    "column `{name}`: a second column of the same quantity"
                ));
            }
            *slot = Some((i, factor));
        }
    }
    let mut missing = |message: &str| {
        problems.push(LogProblem {
            line: line_no,
            column: 1,
            message: message.to_string(),
        })
    };
    if c.joint.is_none() {
        missing("no joint angle column: expected joint_deg (or joint_rad)");
    }
    if c.length.is_none() && c.upper.is_none() {
        missing("no measurement column: expected length_mm or upper_joint_deg (or both)");
    }
    c
}

/// One parsed data row before the direction and monotonicity checks.
struct Row {
    line: usize,
    joint_column: usize,
    joint: f64,
    joint_text: String,
    direction: Option<Direction>,
    length: Option<f64>,
    upper: Option<f64>,
}

fn number(
    field: (usize, &str),
    name: &str,
    line: usize,
    problems: &mut Vec<LogProblem>,
) -> Option<f64> {
    let (column, text) = field;
    let bad = |what: &str| LogProblem {
        line,
        column,
        message: format!("{name} = `{text}`: expected {what}"),
    };
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Some(v),
        Ok(_) => {
            problems.push(bad("a finite number (not NaN or infinity)"));
            None
        }
        Err(_) => {
            problems.push(bad("a number"));
            None
        }
    }
}

fn row(
    line_no: usize,
    line: &str,
    c: &Columns,
    range: f64,
    problems: &mut Vec<LogProblem>,
) -> Option<Row> {
    let f = fields(line);
    if f.len() != c.names.len() {
        let column = f
            .get(c.names.len())
            .map_or(line.chars().count() + 1, |x| x.0);
        problems.push(LogProblem {
            line: line_no,
            column,
            message: format!(
                "{} fields: expected {} (the header's columns {})",
                f.len(),
                c.names.len(),
                c.names.join(", ")
            ),
        });
        return None;
    }
    let before = problems.len();
    let (ji, jf) = c.joint?;
    let name = |i: usize| c.names[i].as_str();
    let joint = number(f[ji], name(ji), line_no, problems).map(|v| v * jf);
    let mut read = |slot: Option<(usize, f64)>| {
        slot.and_then(|(i, k)| number(f[i], name(i), line_no, problems).map(|v| v * k))
    };
    let length = read(c.length);
    let upper = read(c.upper);
    let direction = c.direction.and_then(|i| match f[i].1 {
        "1" | "+1" => Some(Direction::Forward),
        "-1" => Some(Direction::Back),
        other => {
            problems.push(LogProblem {
                line: line_no,
                column: f[i].0,
                message: format!("direction = `{other}`: expected +1 or -1"),
            });
            None
        }
    });
    let joint = joint?;
    // A rounding slack of 1e-9 rad at the ends of the range.
    if !(-eps::ANGLE_ROUNDING..=range + eps::ANGLE_ROUNDING).contains(&joint) {
        problems.push(LogProblem {
            line: line_no,
            column: f[ji].0,
            message: format!(
                "{} = {}: expected a joint angle in the spec's range [0, {}]°",
                name(ji),
                f[ji].1,
                crate::geom::format::short(range.to_degrees(), 6)
            ),
        });
    }
    (problems.len() == before).then(|| Row {
        line: line_no,
        joint_column: f[ji].0,
        joint,
        joint_text: f[ji].1.to_string(),
        direction,
        length,
        upper,
    })
}

/// The rows' directions (given, or that of the angles) and turning points; a step against its
/// row's direction is a problem.
fn samples(rows: &[Row], joint_name: &str, problems: &mut Vec<LogProblem>) -> Vec<Sample> {
    let inferred = match rows {
        [a, b, ..] if b.joint < a.joint => Direction::Back,
        _ => Direction::Forward,
    };
    let mut out: Vec<Sample> = Vec::with_capacity(rows.len());
    for (k, r) in rows.iter().enumerate() {
        let direction = r.direction.unwrap_or(inferred);
        let previous = k.checked_sub(1).map(|i| (&rows[i], out[i]));
        let turn =
            match previous {
                Some((p, s)) if s.direction == direction => {
                    let step = r.joint - p.joint;
                    let ok = match direction {
                        Direction::Forward => step > 0.0,
                        Direction::Back => step < 0.0,
                    };
                    if !ok {
                        problems.push(LogProblem {
                        line: r.line,
                        column: r.joint_column,
                        message: format!(
                            "{joint_name} = {}: expected {} than {} on line {} (the angles of a \
                             run must move one way{})",
                            r.joint_text,
                            if direction == Direction::Forward { "more" } else { "less" },
                            p.joint_text,
                            p.line,
                            if r.direction.is_some() {
                                " within a direction"
                            } else {
                                "; give a direction column for runs back and forth"
                            }
                        ),
                    });
                    }
                    s.turn
                }
                _ => r.joint,
            };
        out.push(Sample {
            joint: r.joint,
            direction,
            turn,
            length: r.length,
            upper: r.upper,
            line: r.line,
        });
    }
    out
}

/// Reads the log `text` of `file` for a joint range of `range` radians.
pub fn parse(file: &Path, text: &str, range: f64) -> Result<Run, LogError> {
    // Excel's "CSV UTF-8" starts with a byte order mark; it is no part of the first column.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut problems = Vec::new();
    let mut columns = None;
    let mut header_ok = false;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line_no = i + 1;
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        match &columns {
            None => {
                columns = Some(header(line_no, line, &mut problems));
                header_ok = problems.is_empty();
            }
            Some(c) => {
                if header_ok {
                    rows.extend(row(line_no, line, c, range, &mut problems));
                }
            }
        }
        if problems.len() >= MAX_PROBLEMS {
            break;
        }
    }
    let last = text.lines().count().max(1);
    let invalid = |problems: Vec<LogProblem>| LogError::Invalid {
        file: file.to_path_buf(),
        problems,
    };
    let Some(c) = columns else {
        return Err(invalid(vec![LogProblem {
            line: last,
            column: 1,
            message: "no header line: expected column names such as joint_deg,length_mm".into(),
        }]));
    };
    if problems.is_empty() && rows.is_empty() {
        problems.push(LogProblem {
            line: last,
            column: 1,
            message: "no data rows after the header".into(),
        });
    }
    if !problems.is_empty() {
        return Err(invalid(problems));
    }
    let joint_name = c.joint.map_or("joint_deg", |(i, _)| c.names[i].as_str());
    let samples = samples(&rows, joint_name, &mut problems);
    problems.truncate(MAX_PROBLEMS);
    if !problems.is_empty() {
        return Err(invalid(problems));
    }
    Ok(Run {
        file: file.to_path_buf(),
        samples,
    })
}

/// Reads the log at `path`.
pub fn read(path: &Path, range: f64) -> Result<Run, LogError> {
    use crate::spec::input::{LOG_LIMIT, read_bounded};
    let read = |source| LogError::Read {
        file: path.to_path_buf(),
        source,
    };
    let bytes = read_bounded(path, LOG_LIMIT, "a bench log (CSV)").map_err(read)?;
    let text = String::from_utf8(bytes).map_err(|e| {
        read(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (invalid byte at offset {}): expected a CSV log",
                e.utf8_error().valid_up_to()
            ),
        ))
    })?;
    parse(path, &text, range)
}

#[cfg(test)]
mod tests {
    use super::*;

    const RANGE: f64 = std::f64::consts::FRAC_PI_2;

    fn problems(text: &str) -> Vec<LogProblem> {
        match parse(Path::new("t.csv"), text, RANGE) {
            Err(LogError::Invalid { problems, .. }) => problems,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn reads_units_comments_and_directions() {
        let text = "# a comment\njoint_deg, direction, length_um, time_s\n0,+1,0,0\n\
                    45,+1,10,1\n90,+1,20,2\n90,-1,21,3\n30,-1,5,4\n";
        let run = parse(Path::new("t.csv"), text, RANGE).expect("reads");
        assert_eq!(run.samples.len(), 5);
        assert_eq!(run.samples[2].length, Some(0.02));
        assert_eq!(run.samples[1].joint, 45f64.to_radians());
        assert_eq!(run.samples[4].direction, Direction::Back);
        assert_eq!(run.samples[4].turn, RANGE);
        assert_eq!(run.samples[4].line, 7);
    }

    #[test]
    fn columns_are_counted_in_characters() {
        let p = problems("joint_deg,length_mm\n0,0\n  5,  nan\n");
        assert_eq!((p[0].line, p[0].column), (3, 7), "{p:?}");
        assert!(p[0].message.contains("length_mm = `nan`"), "{p:?}");
    }

    #[test]
    fn a_run_without_direction_must_be_monotonic() {
        let p = problems("joint_deg,length_mm\n0,0\n10,0\n5,0\n");
        assert_eq!((p[0].line, p[0].column), (4, 1), "{p:?}");
        let p = problems("joint_deg,length_mm\n20,0\n10,0\n15,0\n");
        assert_eq!(p[0].line, 4, "{p:?}");
    }
}
