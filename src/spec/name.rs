//! The one rule for every name that becomes a file or folder name (a design's `name`, a robot's
//! `robot`, its joints, hence its cables and passings): 1 to 100 of `[A-Za-z0-9._-]`, not
//! starting with '.'. Such a name is one path component that cannot climb (`..`), hide, start
//! an option, or carry a separator, newline or markup; the output writer
//! (`export::write`) checks every component again before it writes.

use super::Checker;
use serde_saphyr::Spanned;

/// The longest name (characters; the longest file made of one is `<name>-cut.svg`).
pub const MAX_NAME_LEN: usize = 100;

/// The rule as the messages say it.
pub const NAME_RULE: &str = "1 to 100 of [A-Za-z0-9._-], not starting with '.'";

/// Whether `name` obeys the rule.
pub fn is_path_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= MAX_NAME_LEN
        && !name.starts_with('.')
        && name
            .chars()
            .all(|ch| ch.is_ascii_alphanumeric() || matches!(ch, '.' | '_' | '-'))
}

impl Checker {
    /// A name that becomes a path: reported at `path` with its location, the value quoted (a
    /// newline shows as `\n`) and `what_for` (what it names) after the rule.
    pub(crate) fn path_name(&mut self, path: &str, name: &Spanned<String>, what_for: &str) {
        if !is_path_name(&name.value) {
            let expected = format!("{NAME_RULE} ({what_for})");
            self.report(
                path,
                &name.referenced,
                format!("{:?}", name.value),
                &expected,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::is_path_name;

    #[test]
    fn names_that_cannot_leave_their_folder() {
        for good in [
            "optimal",
            "arm3",
            "shoulder-elbow",
            "a.b_c-9",
            "a..b",
            &"x".repeat(100),
        ] {
            assert!(is_path_name(good), "{good:?}");
        }
        let long = "x".repeat(101);
        for bad in [
            "",
            ".",
            "..",
            ".hidden",
            "../../escape/sh",
            "/abs/dir/sh",
            "a/b",
            "a\\b",
            "sh\n<b>x</b>",
            "a b",
            "ü",
            "a\0b",
            &long,
        ] {
            assert!(!is_path_name(bad), "{bad:?}");
        }
    }
}
