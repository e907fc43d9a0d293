//! The one place outputs reach the disk. Takes a command's rendered files and its output folder
//! `-o`; gives the files in place, all of them or none, and never outside `-o`.
//!
//! A set (`write_set`) goes into `<out>/<name>/` in three steps: every file is written into a
//! fresh staging folder `<out>/.pulleygen-stage-<pid>-<name>` beside the target (the same file
//! system), the files of the previous folder that are not this command's own are linked into it
//! (`carry`: a user's files are never deleted), then the staging folder and the target are
//! exchanged in one rename (`swap`: Linux's `renameat2(RENAME_EXCHANGE)`), so that a reader
//! sees the old set or the new one, never a mix, and the previous set, now in the staging
//! folder, is removed. The command's own earlier files that the new set does not have (the part
//! files of a build that failed validation, the stages of a longer search) go with it and are
//! listed in `Written::removed`. Staging folders and temporary files of runs that were killed
//! are removed at the start of the next one (`stale`).
//!
//! Containment: every path component of the set is checked against the name rule
//! (`spec::is_path_name`) before anything is written, and every folder that receives a file
//! is canonicalised and must lie under the canonical staging folder, itself directly under the
//! canonical `-o`.
//!
//! A `Watch` is told of every step before it is taken and can cancel the write (SIGINT or
//! SIGTERM): up to the swap, the staging folder is removed and the previous set stays as it was.

mod carry;
mod stale;
mod swap;

use crate::export::Rendered;
use crate::spec::{NAME_RULE, is_path_name};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// What one command writes into `<out>/<name>/`.
pub struct OutputSet<'a> {
    /// The folder's name under `-o` (one path component, `spec::is_path_name`).
    pub name: &'a str,
    /// The files: a '/'-separated path inside the folder and the bytes, in writing order.
    pub files: Vec<(String, &'a [u8])>,
    /// Which paths of a previous folder (files as `a/b.ext`, folders as `a/`) are this command's
    /// own: those the new set does not have are removed, every other file is kept.
    pub owns: &'a dyn Fn(&str) -> bool,
}

impl<'a> OutputSet<'a> {
    /// A set of files named by their `Rendered::file_name`.
    pub fn of(name: &'a str, files: &'a [Rendered], owns: &'a dyn Fn(&str) -> bool) -> Self {
        OutputSet {
            name,
            files: files
                .iter()
                .map(|f| (f.file_name.clone(), f.bytes.as_slice()))
                .collect(),
            owns,
        }
    }
}

/// Told of every step of a write before it is taken; can cancel it.
pub trait Watch {
    /// Step `k` (from 1) is about to be taken: `what` names it.
    fn step(&self, _k: usize, _what: &str) {}
    /// Whether the write should stop (the staging folder is then removed).
    fn cancelled(&self) -> bool {
        false
    }
}

/// No watcher: nothing is told, nothing cancels.
impl Watch for () {}

/// What a write did besides putting the new files in place.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Written {
    /// The folder, as `-o` names it (`<out>/<name>`).
    pub folder: PathBuf,
    /// This command's own files of the previous folder that the new set does not have,
    /// removed with it (paths inside the folder).
    pub removed: Vec<String>,
    /// Other files of the previous folder, kept (paths inside the folder).
    pub kept: Vec<String>,
    /// Leftovers of killed runs removed, as paths to show: staging folders beside the folder,
    /// temporary files in it.
    pub stale: Vec<String>,
    /// What could not be tidied once the new set was in place (the set itself is complete).
    pub warnings: Vec<String>,
}

/// Why a set could not be written. Whatever the reason, the previous folder is as it was.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// A path of the set breaks the name rule.
    #[error("the output path {path:?} has the component {component:?}: expected {NAME_RULE}")]
    Name {
        /// The path inside the output folder.
        path: String,
        /// Its offending component.
        component: String,
    },
    /// A folder that receives a file does not lie under the output folder.
    #[error("{resolved} is not under the output folder {out}: refusing to write there")]
    Escapes {
        /// The canonical output folder.
        out: PathBuf,
        /// Where the write would have gone.
        resolved: PathBuf,
    },
    /// Something that is not a folder is where the output folder goes.
    #[error("{0} is {1}: expected a folder (or nothing) there; nothing was written")]
    InTheWay(PathBuf, &'static str),
    /// One of the user's files is where the new set puts a file or folder.
    #[error(
        "{0} is in the way of the new files (a file or folder pulleygen does not write, where it \
         writes one): move it away and run again; nothing was changed"
    )]
    Clash(PathBuf),
    /// A file or folder could not be made.
    #[error("cannot write {0}")]
    Io(PathBuf, #[source] io::Error),
    /// The write was cancelled (SIGINT or SIGTERM) before the new set was in place.
    #[error(
        "interrupted before the new files were in place: {0} is as it was and nothing of this \
         run was kept"
    )]
    Interrupted(PathBuf),
}

fn io_at(path: &Path) -> impl FnOnce(io::Error) -> WriteError + '_ {
    move |e| WriteError::Io(path.to_path_buf(), e)
}

/// Checks every component of `path` (inside the output folder) against the name rule.
fn check_path(path: &str) -> Result<(), WriteError> {
    match path.split('/').find(|c| !is_path_name(c)) {
        Some(component) => Err(WriteError::Name {
            path: path.to_string(),
            component: component.to_string(),
        }),
        None => Ok(()),
    }
}

/// `dir` canonicalised, which must lie under `root` (both canonical).
fn contained(root: &Path, dir: &Path) -> Result<PathBuf, WriteError> {
    let resolved = dir.canonicalize().map_err(io_at(dir))?;
    if resolved.starts_with(root) {
        Ok(resolved)
    } else {
        Err(WriteError::Escapes {
            out: root.to_path_buf(),
            resolved,
        })
    }
}

/// The set's folder and everything it found: its canonical `-o`, the target, the staging folder.
struct Places {
    out: PathBuf,
    target: PathBuf,
    staging: PathBuf,
    shown: PathBuf,
}

/// `names` (inside `dir`) as paths to show.
fn shown_in(dir: &Path, names: Vec<String>) -> Vec<String> {
    names
        .into_iter()
        .map(|n| dir.join(n).display().to_string())
        .collect()
}

/// Removes the staging folder unless the write got past the swap.
struct Staging<'a> {
    path: &'a Path,
    armed: bool,
}

impl Drop for Staging<'_> {
    fn drop(&mut self) {
        if self.armed {
            let _ = std::fs::remove_dir_all(self.path);
        }
    }
}

/// Writes `set` into `<out>/<name>/`, all of it or nothing (see the module's doc).
pub fn write_set(out: &Path, set: &OutputSet, watch: &dyn Watch) -> Result<Written, WriteError> {
    if !is_path_name(set.name) {
        return Err(WriteError::Name {
            path: set.name.to_string(),
            component: set.name.to_string(),
        });
    }
    for (path, _) in &set.files {
        check_path(path)?;
    }
    debug_assert!(
        set.files.iter().all(|(p, _)| (set.owns)(p)),
        "invariant: a command owns every file it writes (or the next run would keep it)"
    );
    std::fs::create_dir_all(out).map_err(io_at(out))?;
    let canonical = out.canonicalize().map_err(io_at(out))?;
    let places = Places {
        target: canonical.join(set.name),
        staging: canonical.join(format!(
            "{}{}-{}",
            stale::STAGE,
            std::process::id(),
            set.name
        )),
        shown: out.join(set.name),
        out: canonical,
    };
    let mut written = Written {
        folder: places.shown.clone(),
        stale: shown_in(out, stale::remove(&places.out)),
        ..Written::default()
    };
    let previous = previous(&places)?;
    let _ = std::fs::remove_dir_all(&places.staging);
    std::fs::create_dir(&places.staging).map_err(io_at(&places.shown))?;
    let mut guard = Staging {
        path: &places.staging,
        armed: true,
    };
    let staging = contained(&places.out, &places.staging)?;
    let mut step = 0;
    let mut next = |what: &str| {
        step += 1;
        watch.step(step, what);
        if watch.cancelled() {
            Err(WriteError::Interrupted(places.shown.clone()))
        } else {
            Ok(())
        }
    };
    for (path, bytes) in &set.files {
        next(&format!("write {path}"))?;
        stage_file(&staging, path, bytes)?;
    }
    if let Some(mode) = previous.clone() {
        let mut found = carry::Found::default();
        carry::walk(
            &places.target,
            &staging,
            "",
            set,
            carry::How::Link,
            &mut found,
        )?;
        (written.removed, written.kept) = (found.removed, found.kept);
        written.stale.extend(shown_in(&places.shown, found.junk));
        let _ = std::fs::set_permissions(&staging, mode);
    }
    next("swap")?;
    let exchanged = swap::swap(&places.staging, &places.target, previous.is_some())
        .map_err(io_at(&places.shown))?;
    guard.armed = false;
    if let Some(old) = exchanged {
        written
            .warnings
            .extend(tidy(&old, &places, set, watch, step + 1));
    }
    swap::sync_dir(&places.out);
    Ok(written)
}

/// The previous folder's permissions, or `None` when there is none; anything else in its place
/// is refused.
fn previous(places: &Places) -> Result<Option<std::fs::Permissions>, WriteError> {
    match std::fs::symlink_metadata(&places.target) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(WriteError::Io(places.shown.clone(), e)),
        Ok(m) if m.is_dir() => Ok(Some(m.permissions())),
        Ok(m) if m.file_type().is_symlink() => Err(WriteError::InTheWay(
            places.shown.clone(),
            "a symbolic link (pulleygen replaces its output folder as a whole and writes only \
             under -o)",
        )),
        Ok(_) => Err(WriteError::InTheWay(places.shown.clone(), "a file")),
    }
}

/// After the swap: moves any file of the user's that reached the previous folder after it was
/// scanned into the new one, then removes the previous folder (at `old`). Gives what failed.
fn tidy(old: &Path, places: &Places, set: &OutputSet, watch: &dyn Watch, k: usize) -> Vec<String> {
    let mut warnings = Vec::new();
    let mut found = carry::Found::default();
    if let Err(e) = carry::walk(old, &places.target, "", set, carry::How::Move, &mut found) {
        warnings.push(format!(
            "{e:#}: the previous files are kept in {}",
            old.display()
        ));
        return warnings;
    }
    watch.step(k, "remove the previous files");
    if let Err(e) = std::fs::remove_dir_all(old) {
        warnings.push(format!(
            "cannot remove the previous files in {}: {e} (the next run removes them)",
            old.display()
        ));
    }
    warnings
}

/// Writes one file of the set into `staging` (canonical), making its folders; every folder that
/// receives a file is checked to lie under `staging`.
fn stage_file(staging: &Path, path: &str, bytes: &[u8]) -> Result<(), WriteError> {
    let file = staging.join(path);
    let dir = file.parent().unwrap_or(staging);
    carry::ensure_dir(staging, dir).map_err(|_| WriteError::Clash(file.clone()))?;
    contained(staging, dir)?;
    let mut f = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&file)
        .map_err(io_at(&file))?;
    f.write_all(bytes).map_err(io_at(&file))?;
    set_shareable(&f).map_err(io_at(&file))?;
    f.sync_all().map_err(io_at(&file))
}

/// Outputs are ordinary shareable files (0644), whatever the umask or tempfile's 0600.
fn set_shareable(f: &std::fs::File) -> io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        f.set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    #[cfg(not(unix))]
    let _ = f;
    Ok(())
}

/// Writes one file at `path` (a single output such as `simulate-run -o`): a temporary file
/// `.pulleygen-<pid>-….tmp` in its folder, then a rename, so a reader sees the old file or the
/// new one; the temporary files of killed runs in that folder are removed first. Cancelled
/// before the rename, nothing is left.
pub fn write_file(path: &Path, bytes: &[u8], watch: &dyn Watch) -> Result<Written, WriteError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let stale = shown_in(dir, stale::remove_temporaries(dir));
    watch.step(1, "write");
    let mut tmp = tempfile::Builder::new()
        .prefix(&format!("{}{}-", stale::TEMP, std::process::id()))
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(io_at(path))?;
    tmp.as_file_mut().write_all(bytes).map_err(io_at(path))?;
    set_shareable(tmp.as_file()).map_err(io_at(path))?;
    tmp.as_file().sync_all().map_err(io_at(path))?;
    watch.step(2, "rename");
    if watch.cancelled() {
        return Err(WriteError::Interrupted(path.to_path_buf()));
    }
    tmp.persist(path)
        .map_err(|e| WriteError::Io(path.to_path_buf(), e.error))?;
    Ok(Written {
        folder: dir.to_path_buf(),
        stale,
        ..Written::default()
    })
}

/// `write_file` without a watcher, as an `io::Result`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_file(path, bytes, &())
        .map(|_| ())
        .map_err(|e| match e {
            WriteError::Io(_, e) => e,
            other => io::Error::other(other.to_string()),
        })
}

#[cfg(test)]
mod tests;
