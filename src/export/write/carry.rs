//! What of a previous output folder goes on into the new one. Takes the previous folder and the
//! set; sorts every entry into the command's own (`OutputSet::owns`: left behind, and listed as
//! removed when the new set does not have it), leftovers of killed runs (`.pulleygen-*.tmp`:
//! left behind) and the user's (kept: hard-linked into the staging folder before the swap, so
//! the previous folder still has them if the run dies; copied where a link cannot be made;
//! moved after the swap when one arrived in between).

use super::{OutputSet, WriteError, stale};
use std::io;
use std::path::{Path, PathBuf};

/// How a kept file reaches the new folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum How {
    /// Before the swap: a hard link (or a copy) into the staging folder.
    Link,
    /// After the swap: a rename of what the link step did not see.
    Move,
}

/// What a walk found, as paths inside the folder.
#[derive(Debug, Default)]
pub(super) struct Found {
    pub(super) removed: Vec<String>,
    pub(super) kept: Vec<String>,
    pub(super) junk: Vec<String>,
}

/// Walks `from/rel` and takes the user's entries into `to/rel` (`to` canonical, the new
/// folder or the staging folder).
pub(super) fn walk(
    from: &Path,
    to: &Path,
    rel: &str,
    set: &OutputSet,
    how: How,
    found: &mut Found,
) -> Result<(), WriteError> {
    let dir = from.join(rel);
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .and_then(|r| r.collect::<io::Result<Vec<_>>>())
        .map_err(|e| WriteError::Io(dir.clone(), e))?;
    entries.sort_by_key(|e| e.file_name());
    if entries.is_empty() && !rel.is_empty() && !(set.owns)(&format!("{rel}/")) {
        // A folder of the user's, empty: it stays.
        ensure_dir(to, &to.join(rel)).map_err(|_| WriteError::Clash(dir.clone()))?;
    }
    for entry in entries {
        let name = entry.file_name();
        let text = name.to_string_lossy();
        let path = if rel.is_empty() {
            text.to_string()
        } else {
            format!("{rel}/{text}")
        };
        let kind = entry
            .file_type()
            .map_err(|e| WriteError::Io(entry.path(), e))?;
        let utf8 = name.to_str().is_some();
        if kind.is_dir() {
            walk(from, to, &path, set, how, found)?;
        } else if stale::is_temporary(&text) {
            found.junk.push(path);
        } else if utf8 && (set.owns)(&path) {
            let in_new = set.files.iter().any(|(p, _)| *p == path);
            if how == How::Link && !in_new {
                found.removed.push(path);
            }
        } else {
            let dest = to.join(rel).join(&name);
            keep(&entry.path(), &dest, to, how)?;
            if how == How::Link || !found.kept.contains(&path) {
                found.kept.push(path);
            }
        }
    }
    Ok(())
}

/// Takes one of the user's files from `src` to `dest` (under `root`); a clash names `src`, the
/// user's own path.
fn keep(src: &Path, dest: &Path, root: &Path, how: How) -> Result<(), WriteError> {
    let exists = std::fs::symlink_metadata(dest).is_ok();
    match how {
        How::Move if exists => return Ok(()),
        How::Link if exists => return Err(WriteError::Clash(src.to_path_buf())),
        _ => {}
    }
    let parent = dest.parent().unwrap_or(root);
    let in_the_way = || WriteError::Clash(src.parent().unwrap_or(src).to_path_buf());
    ensure_dir(root, parent).map_err(|_| in_the_way())?;
    super::contained(root, parent)?;
    let done = match how {
        How::Move => std::fs::rename(src, dest),
        How::Link => std::fs::hard_link(src, dest).or_else(|_| copy(src, dest)),
    };
    done.map_err(|e| WriteError::Io(dest.to_path_buf(), e))
}

/// A copy where a hard link cannot be made (another file system, a file system without links):
/// the bytes and permissions of a file, the target of a symbolic link.
fn copy(src: &Path, dest: &Path) -> io::Result<()> {
    let m = std::fs::symlink_metadata(src)?;
    if m.file_type().is_symlink() {
        #[cfg(unix)]
        return std::os::unix::fs::symlink(std::fs::read_link(src)?, dest);
    }
    std::fs::copy(src, dest).map(|_| ())
}

/// Makes the folders from `root` down to `dir` (one of its descendants), one at a time; fails
/// when something else than a folder has one of their names.
pub(super) fn ensure_dir(root: &Path, dir: &Path) -> io::Result<()> {
    let rest = dir.strip_prefix(root).map_err(io::Error::other)?;
    let mut at = PathBuf::from(root);
    for part in rest.components() {
        at.push(part);
        match std::fs::symlink_metadata(&at) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => return Err(io::Error::from(io::ErrorKind::AlreadyExists)),
            Err(e) if e.kind() == io::ErrorKind::NotFound => std::fs::create_dir(&at)?,
            Err(e) => return Err(e),
        }
    }
    Ok(())
}
