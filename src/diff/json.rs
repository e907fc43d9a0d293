//! report.json: same keys and array lengths; numbers within the tolerance; the rest equal.

use super::{Diff, DiffError, read};
use serde_json::Value;
use std::path::Path;

/// At most this many differences are listed.
const MAX_LISTED: usize = 20;

pub fn compare(a: &Path, b: &Path, tol: f64) -> Result<Diff, DiffError> {
    let parse = |p: &Path| -> Result<Value, DiffError> {
        serde_json::from_slice(&read(p)?)
            .map_err(|e| DiffError::Parse(p.to_path_buf(), "JSON", e.to_string()))
    };
    let mut diff = Diff::default();
    walk(&parse(a)?, &parse(b)?, "", tol, &mut diff);
    let extra = diff.differences.len().saturating_sub(MAX_LISTED);
    if extra > 0 {
        diff.differences.truncate(MAX_LISTED);
        diff.note(format!("… and {extra} more"));
    }
    Ok(diff)
}

fn walk(a: &Value, b: &Value, path: &str, tol: f64, diff: &mut Diff) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            let d = (x - y).abs();
            diff.distance(d);
            if super::beyond(d, tol) {
                diff.note(format!("{path}: {x} vs {y} (differs by {d:.3e})"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            if x.len() != y.len() {
                diff.note(format!("{path}: {} vs {} elements", x.len(), y.len()));
            }
            for (i, (u, v)) in x.iter().zip(y).enumerate() {
                walk(u, v, &format!("{path}[{i}]"), tol, diff);
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            for (k, u) in x {
                let sub = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                match y.get(k) {
                    Some(v) => walk(u, v, &sub, tol, diff),
                    None => diff.note(format!("{sub}: only in the first file")),
                }
            }
            for k in y.keys().filter(|k| !x.contains_key(*k)) {
                diff.note(format!("{path}.{k}: only in the second file"));
            }
        }
        _ if a == b => {}
        _ => diff.note(format!("{path}: {a} vs {b}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn run(a: Value, b: Value, tol: f64) -> Diff {
        let mut d = Diff::default();
        walk(&a, &b, "", tol, &mut d);
        d
    }

    #[test]
    fn numbers_within_tolerance_pass_and_beyond_fail() {
        let a = json!({"e": 0.1, "pts": [[1.0, 2.0]], "s": "x"});
        assert!(
            run(
                a.clone(),
                json!({"e": 0.1 + 1e-10, "pts": [[1.0, 2.0]], "s": "x"}),
                1e-9
            )
            .within_tolerance()
        );
        let d = run(
            a.clone(),
            json!({"e": 0.2, "pts": [[1.0, 2.0]], "s": "x"}),
            1e-9,
        );
        assert_eq!(d.differences.len(), 1);
        assert!(d.differences[0].starts_with("e: 0.1 vs 0.2"));
        let d = run(a, json!({"e": 0.1, "pts": [], "s": "y"}), 1e-9);
        assert_eq!(d.differences.len(), 2);
    }
}
