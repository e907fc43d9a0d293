//! Putting a staged folder in place of the previous one. On Linux one
//! `renameat2(RENAME_EXCHANGE)` swaps the two names, so that at every instant the folder's name
//! holds a whole set; elsewhere, or on a file system without it, the previous folder is renamed
//! aside (`.pulleygen-old-<pid>-<name>`) and the staged one into place: for an instant there is
//! no folder, never a mixed one, and a run killed in that instant has its previous folder put
//! back by the next (`stale::remove`).

use super::stale;
use std::io;
use std::path::{Path, PathBuf};

/// Puts `staging` at `target`; with a previous folder there, gives where the previous folder
/// went (to be removed).
pub(super) fn swap(staging: &Path, target: &Path, previous: bool) -> io::Result<Option<PathBuf>> {
    if !previous {
        match rename_new(staging, target) {
            Ok(()) => return Ok(None),
            // A folder appeared meanwhile: exchange with it.
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {}
            Err(e) => return Err(e),
        }
    }
    match exchange(staging, target)? {
        true => Ok(Some(staging.to_path_buf())),
        false => aside(staging, target).map(Some),
    }
}

/// Renames `staging` to `target`, which must not exist.
#[cfg(target_os = "linux")]
fn rename_new(staging: &Path, target: &Path) -> io::Result<()> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    match renameat_with(CWD, staging, CWD, target, RenameFlags::NOREPLACE) {
        Err(e) if unsupported(e) => std::fs::rename(staging, target),
        other => other.map_err(Into::into),
    }
}

#[cfg(not(target_os = "linux"))]
fn rename_new(staging: &Path, target: &Path) -> io::Result<()> {
    std::fs::rename(staging, target)
}

/// Exchanges the two names in one step; `false` when the file system cannot.
#[cfg(target_os = "linux")]
fn exchange(staging: &Path, target: &Path) -> io::Result<bool> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    match renameat_with(CWD, staging, CWD, target, RenameFlags::EXCHANGE) {
        Ok(()) => Ok(true),
        Err(e) if unsupported(e) => Ok(false),
        Err(e) => Err(e.into()),
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(_staging: &Path, _target: &Path) -> io::Result<bool> {
    Ok(false)
}

#[cfg(target_os = "linux")]
fn unsupported(e: rustix::io::Errno) -> bool {
    use rustix::io::Errno;
    e == Errno::INVAL || e == Errno::NOSYS || e == Errno::OPNOTSUPP
}

/// The previous folder renamed aside, then the staged one into place (put back on failure).
fn aside(staging: &Path, target: &Path) -> io::Result<PathBuf> {
    let name = target.file_name().unwrap_or_default().to_string_lossy();
    let old = target.with_file_name(format!("{}{}-{name}", stale::OLD, std::process::id()));
    std::fs::rename(target, &old)?;
    if let Err(e) = std::fs::rename(staging, target) {
        let _ = std::fs::rename(&old, target);
        return Err(e);
    }
    Ok(old)
}

/// Makes the renames in `dir` durable (best effort: not every file system can sync a folder).
pub(super) fn sync_dir(dir: &Path) {
    #[cfg(unix)]
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}
