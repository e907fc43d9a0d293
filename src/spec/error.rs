//! Errors of spec loading: each names the file, the key path, the YAML location, the value and
//! what is allowed.

use std::fmt;
use std::path::PathBuf;

/// Where in the file a problem is (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpecLocation {
    /// Line, from 1.
    pub line: u64,
    /// Column, from 1.
    pub column: u64,
}

impl SpecLocation {
    pub(crate) fn of(loc: &serde_saphyr::Location) -> Option<Self> {
        (loc.line() > 0).then(|| SpecLocation {
            line: loc.line(),
            column: loc.column(),
        })
    }
}

/// One value that is out of range or inconsistent.
#[derive(Clone, Debug, PartialEq)]
pub struct SpecProblem {
    /// Key path, e.g. `arc_bc.dc`.
    pub path: String,
    /// Where the key is in the file, when known.
    pub location: Option<SpecLocation>,
    /// The value as written (or computed, for derived quantities).
    pub value: String,
    /// What is allowed.
    pub expected: String,
}

impl fmt::Display for SpecProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(l) = self.location {
            write!(f, "line {} column {}: ", l.line, l.column)?;
        }
        write!(
            f,
            "{} = {}: expected {}",
            self.path, self.value, self.expected
        )
    }
}

/// Why a spec could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum SpecError {
    /// The file could not be read.
    #[error("{file}: cannot read the spec")]
    Read {
        /// The spec file.
        file: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file is not YAML of the spec's shape.
    #[error("{file}: {}", syntax_text(.path, .location, .message))]
    Syntax {
        /// The spec file.
        file: PathBuf,
        /// Key path where the parser was ("" at the top).
        path: String,
        /// Where the parser stopped, when known.
        location: Option<SpecLocation>,
        /// The parser's message.
        message: String,
    },
    /// Values are out of range or inconsistent.
    #[error("{file}: {}", problems_text(.problems))]
    Invalid {
        /// The spec file.
        file: PathBuf,
        /// Every problem found, in file order.
        problems: Vec<SpecProblem>,
    },
}

impl SpecError {
    /// The file the error is about.
    pub fn file(&self) -> &std::path::Path {
        match self {
            SpecError::Read { file, .. }
            | SpecError::Syntax { file, .. }
            | SpecError::Invalid { file, .. } => file,
        }
    }
}

fn syntax_text(path: &str, location: &Option<SpecLocation>, message: &str) -> String {
    let mut s = String::new();
    if let Some(l) = location {
        s.push_str(&format!("line {} column {}: ", l.line, l.column));
    }
    if !path.is_empty() {
        s.push_str(&format!("{path}: "));
    }
    s.push_str(message);
    s
}

fn problems_text(problems: &[SpecProblem]) -> String {
    match problems {
        [one] => one.to_string(),
        many => {
            let lines: Vec<String> = many.iter().map(|p| format!("\n  {p}")).collect();
            format!("{} problems:{}", many.len(), lines.concat())
        }
    }
}
