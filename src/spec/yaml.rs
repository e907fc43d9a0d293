//! Strict YAML loading: spec text → any serde mirror (`RawSpec`, the search's `RawSearchSpec`).
//!
//! Takes the bytes or text of a spec-like file; gives the deserialised value or a
//! `SpecError::Syntax` with the key path (from serde_path_to_error, with serde-saphyr's
//! `Spanned` segments dropped), the line and column (from serde-saphyr) and the first line of
//! the parser's message. YAML 1.2 booleans only.

use super::error::{SpecError, SpecLocation};
use serde::de::DeserializeOwned;
use std::path::Path;

/// Reads a spec-like file (a regular file of at most `input::SPEC_LIMIT` bytes) as UTF-8 text,
/// naming the file on failure.
pub fn read_text(path: &Path) -> Result<String, SpecError> {
    let bytes = super::input::read_bounded(path, super::input::SPEC_LIMIT, "a spec file");
    let bytes = bytes.map_err(|source| SpecError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| SpecError::Syntax {
        file: path.to_path_buf(),
        path: String::new(),
        location: None,
        message: format!(
            "not UTF-8 text (invalid byte at offset {}): expected a YAML spec",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// Deserialises YAML strictly into `T`, with the key path and location of any error.
pub fn parse_yaml<T: DeserializeOwned>(text: &str, file: &Path) -> Result<T, SpecError> {
    let blank = text
        .lines()
        .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'));
    if blank {
        return Err(SpecError::Syntax {
            file: file.to_path_buf(),
            path: String::new(),
            location: None,
            message: "the file is empty: expected a YAML mapping (see configs/optimal.yaml)".into(),
        });
    }
    let mut path = String::new();
    // YAML 1.2 booleans only: `yes`, `no`, `on` and `off` are strings, not true and false.
    let options = serde_saphyr::options! { strict_booleans: true };
    let result = serde_saphyr::with_deserializer_from_str_with_options(text, options, |de| {
        serde_path_to_error::deserialize::<_, T>(de).map_err(|e| {
            path = clean_path(&e.path().to_string());
            e.into_inner()
        })
    });
    result.map_err(|e| SpecError::Syntax {
        file: file.to_path_buf(),
        path,
        location: e.location().as_ref().and_then(SpecLocation::of),
        message: clean_message(&e.to_string()),
    })
}

/// Drops the `.value` segments that `Spanned` adds and the `?` of unnamed positions.
fn clean_path(path: &str) -> String {
    let mut out = String::new();
    // `Spanned` shows up as a `value` segment, or as `value[3]` on a spanned list.
    for seg in path.split('.') {
        let index = seg.strip_prefix("value").filter(|r| r.starts_with('['));
        match index {
            Some(idx) => out.push_str(idx),
            None if seg == "value" || seg == "?" || seg.is_empty() => {}
            None => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(seg);
            }
        }
    }
    out
}

/// The first line of a serde-saphyr message without its own location prefix.
fn clean_message(message: &str) -> String {
    let first = message.lines().next().unwrap_or("").trim();
    let first = first.strip_prefix("error: ").unwrap_or(first);
    let first = match first.strip_prefix("line ") {
        Some(rest) => rest.split_once(": ").map_or(rest, |(_, m)| m),
        None => first,
    };
    let first = first
        .split(", set DuplicateKeyPolicy")
        .next()
        .unwrap_or(first);
    if first.contains("did not match any variant of untagged enum RawPin") {
        return "expected [x, y] or {y: value} (pin E, x = arc_bc.l_oc), or a round guide \
                {at: [x, y] (or y: value for pin E), diameter: mm, wrap: cw|ccw, travel_deg: angle}"
            .into();
    }
    first.to_string()
}

#[cfg(test)]
mod tests {
    #[test]
    fn spanned_segments_are_dropped() {
        assert_eq!(super::clean_path("arc_bc.dc.value"), "arc_bc.dc");
        assert_eq!(
            super::clean_path("search.stages.value[0].colour"),
            "search.stages[0].colour"
        );
        assert_eq!(super::clean_path("arc_bc.?"), "arc_bc");
    }
}
