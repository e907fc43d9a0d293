//! Which kind of file a spec path holds, from its text alone, so that a file given to the wrong
//! command is refused with the command that takes it instead of a parser's "unknown field".
//!
//! Takes the file's text; gives its `FileKind` and, for a loader that expects another kind, the
//! error that names the right subcommand. The rules are the top-level keys only one kind has
//! (`search:` for a search spec, `law:` for a spool spec, `robot:` or `joints:` for a robot) and, for a run log, a first
//! line of comma-separated names with no `:`.

use super::error::{SpecError, SpecLocation};
use std::path::Path;

/// What a file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A pulley spec (`check`, `build`, `tolerance`, `serve`).
    Pulley,
    /// A search spec: a pulley spec with `search:` (`optimize`).
    Search,
    /// A spool spec: the pulley's law (`law:`) instead of its pins (`check`).
    Spool,
    /// A robot spec (`robot`).
    Robot,
    /// A bench run log, CSV (`measured`).
    RunLog,
}

impl FileKind {
    /// What it is, in words, and the command that takes it.
    fn words(self) -> (&'static str, &'static str) {
        match self {
            FileKind::Pulley => ("a pulley spec", "pulleygen build"),
            FileKind::Search => ("a search spec", "pulleygen optimize"),
            FileKind::Spool => ("a spool spec", "pulleygen check"),
            FileKind::Robot => ("a robot spec", "pulleygen robot"),
            FileKind::RunLog => ("a run log (CSV)", "pulleygen measured SPEC"),
        }
    }
}

/// The kind of `text`, and the line that tells it (1-based; 0 for a pulley spec).
pub fn sniff(text: &str) -> (FileKind, u64) {
    let mut first = true;
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim_start_matches('\u{feff}').trim_end();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let at = i as u64 + 1;
        if first && trimmed.contains(',') && !trimmed.contains(':') {
            return (FileKind::RunLog, at);
        }
        first = false;
        let key = trimmed.split(':').next().unwrap_or("").trim_end();
        if trimmed.contains(':') && !line.starts_with([' ', '\t']) {
            match key {
                "search" => return (FileKind::Search, at),
                "robot" | "joints" => return (FileKind::Robot, at),
                "law" => return (FileKind::Spool, at),
                _ => {}
            }
        }
    }
    (FileKind::Pulley, 0)
}

/// `Err` when `text` is not of the kind `expected`: it names what the file is and the command
/// that takes it.
pub fn expect(text: &str, expected: FileKind, file: &Path) -> Result<(), SpecError> {
    let (kind, line) = sniff(text);
    if kind == expected {
        return Ok(());
    }
    let (what, command) = kind.words();
    let (wanted, _) = expected.words();
    Err(SpecError::Syntax {
        file: file.to_path_buf(),
        path: String::new(),
        location: (line > 0).then_some(SpecLocation { line, column: 1 }),
        message: format!(
            "this is {what}, not {wanted}: run `{command} {}`",
            file.display()
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_from_their_keys() {
        assert_eq!(sniff("pulleygen: 1\nname: a\n").0, FileKind::Pulley);
        assert_eq!(
            sniff("pulleygen: 1\nsearch:\n  stages: []\n"),
            (FileKind::Search, 2)
        );
        assert_eq!(
            sniff("# c\npulleygen: 1\nrobot: arm\n"),
            (FileKind::Robot, 3)
        );
        assert_eq!(
            sniff("\u{feff}joint_deg,length_mm\n0,1\n"),
            (FileKind::RunLog, 1)
        );
        // A nested `search:` key is not a search spec.
        assert_eq!(sniff("part:\n  search: 1\n").0, FileKind::Pulley);
    }

    #[test]
    fn the_wrong_kind_names_the_command() {
        let e = expect(
            "pulleygen: 1\nsearch:\n",
            FileKind::Pulley,
            Path::new("s.yaml"),
        )
        .expect_err("a search spec is not a pulley spec");
        let text = e.to_string();
        assert!(text.contains("line 2"), "{text}");
        assert!(text.contains("run `pulleygen optimize s.yaml`"), "{text}");
        assert!(expect("name: x\n", FileKind::Pulley, Path::new("p.yaml")).is_ok());
    }
}
