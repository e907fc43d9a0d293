//! Leftovers of runs that were killed: staging folders `.pulleygen-stage-<pid>-<name>` and
//! folders set aside `.pulleygen-old-<pid>-<name>` beside an output folder, temporary files
//! `.pulleygen-<pid>-….tmp`. Those of a process that no longer runs are removed by the next
//! run; a folder set aside whose output folder is missing (killed between the two renames of
//! `swap::aside`) is put back instead. A running process's leftovers are never touched.

use std::path::Path;

/// Prefix of a staging folder.
pub(super) const STAGE: &str = ".pulleygen-stage-";
/// Prefix of a previous folder set aside.
pub(super) const OLD: &str = ".pulleygen-old-";
/// Prefix of a temporary file (and of every leftover).
pub(super) const TEMP: &str = ".pulleygen-";

/// Whether a file name is one of pulleygen's temporary files (of any version).
pub(super) fn is_temporary(name: &str) -> bool {
    name.starts_with(TEMP) && name.ends_with(".tmp")
}

/// The pid and the rest of `name` after `prefix`: `<pid>-<rest>`.
fn pid_of<'a>(name: &'a str, prefix: &str) -> Option<(u32, &'a str)> {
    let (pid, rest) = name.strip_prefix(prefix)?.split_once('-')?;
    Some((pid.parse().ok()?, rest))
}

/// Whether process `pid` runs (ours does; an unknown answer counts as running).
fn running(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    #[cfg(unix)]
    {
        let Some(p) = i32::try_from(pid)
            .ok()
            .and_then(rustix::process::Pid::from_raw)
        else {
            return false;
        };
        !matches!(
            rustix::process::test_kill_process(p),
            Err(rustix::io::Errno::SRCH)
        )
    }
    #[cfg(not(unix))]
    true
}

/// Removes the leftovers of dead runs in `out` (the folder that holds output folders); gives
/// their names.
pub(super) fn remove(out: &Path) -> Vec<String> {
    let mut done = remove_temporaries(out);
    for (name, path) in entries(out) {
        let stage = pid_of(&name, STAGE);
        let old = pid_of(&name, OLD);
        let Some((pid, folder)) = stage.or(old) else {
            continue;
        };
        if running(pid) {
            continue;
        }
        let target = out.join(folder);
        if old.is_some() && std::fs::symlink_metadata(&target).is_err() {
            if std::fs::rename(&path, &target).is_ok() {
                done.push(format!("{name} (put back as {folder})"));
            }
        } else if std::fs::remove_dir_all(&path).is_ok() {
            done.push(name);
        }
    }
    done
}

/// Removes the temporary files of dead runs in `dir`; gives their names.
pub(super) fn remove_temporaries(dir: &Path) -> Vec<String> {
    let mut done = Vec::new();
    for (name, path) in entries(dir) {
        let dead = is_temporary(&name) && pid_of(&name, TEMP).is_some_and(|(pid, _)| !running(pid));
        if dead && std::fs::remove_file(&path).is_ok() {
            done.push(name);
        }
    }
    done
}

/// The leftover-looking entries of `dir`, sorted.
fn entries(dir: &Path) -> Vec<(String, std::path::PathBuf)> {
    let mut out: Vec<_> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_str()?.to_string();
            name.starts_with(TEMP).then(|| (name, e.path()))
        })
        .collect();
    out.sort();
    out
}
