//! How the commands write their files: through `export::write` (a whole set swapped in, never
//! outside `-o`), with SIGINT and SIGTERM turned into a clean stop, and what the write did
//! besides (files of the previous run removed, the user's kept, leftovers of killed runs)
//! printed on stderr.
//!
//! Outside the write phase a signal ends the process at once (exit 130 for SIGINT, 143 for
//! SIGTERM: nothing is on disk yet); during it, the writer is told to stop at its next step,
//! removes its staging folder and leaves the previous folder as it was (`WriteError::
//! Interrupted`, the same exit codes).
//!
//! `PULLEYGEN_TEST_PAUSE_AT=k` (for the kill tests of tests/it/outputs.rs) pauses the write
//! before its k-th step, says so on stderr and waits for a signal.

use pulleygen::export::write::{self, OutputSet, Watch, WriteError, Written};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The signals' flags: which arrived, and whether the process is outside the write phase.
struct Flags {
    interrupt: Arc<AtomicBool>,
    terminate: Arc<AtomicBool>,
    idle: Arc<AtomicBool>,
}

static FLAGS: std::sync::OnceLock<Option<Flags>> = std::sync::OnceLock::new();

/// Installs the handlers once (`None` when the system refused them: signals then keep their
/// default action).
fn flags() -> Option<&'static Flags> {
    FLAGS
        .get_or_init(|| {
            use signal_hook::consts::{SIGINT, SIGTERM};
            use signal_hook::flag;
            let f = Flags {
                interrupt: Arc::new(AtomicBool::new(false)),
                terminate: Arc::new(AtomicBool::new(false)),
                idle: Arc::new(AtomicBool::new(true)),
            };
            let installed = flag::register_conditional_shutdown(SIGINT, 130, f.idle.clone())
                .and(flag::register_conditional_shutdown(
                    SIGTERM,
                    143,
                    f.idle.clone(),
                ))
                .and(flag::register(SIGINT, f.interrupt.clone()))
                .and(flag::register(SIGTERM, f.terminate.clone()));
            installed.ok().map(|_| f)
        })
        .as_ref()
}

/// Installs the signal handlers of a command that writes files; call it before its work starts.
pub fn install() {
    let _ = flags();
}

/// The exit code of an error: 130 or 143 when a signal stopped the write, else 2.
pub fn exit_code(e: &anyhow::Error) -> u8 {
    let interrupted = e
        .chain()
        .any(|c| matches!(c.downcast_ref(), Some(WriteError::Interrupted(_))));
    match flags() {
        Some(f) if interrupted && f.terminate.load(Ordering::SeqCst) => 143,
        _ if interrupted => 130,
        _ => 2,
    }
}

/// The watcher of a write: the signals' flags and the test pause.
struct Control {
    pause_at: Option<usize>,
}

impl Control {
    fn new() -> Self {
        Control {
            pause_at: std::env::var("PULLEYGEN_TEST_PAUSE_AT")
                .ok()
                .and_then(|v| v.parse().ok()),
        }
    }
}

impl Watch for Control {
    fn step(&self, k: usize, what: &str) {
        if self.pause_at == Some(k) {
            eprintln!("pulleygen: paused before write step {k} ({what})");
            while !self.cancelled() {
                std::thread::sleep(std::time::Duration::from_millis(5));
            }
        }
    }

    fn cancelled(&self) -> bool {
        flags().is_some_and(|f| {
            f.interrupt.load(Ordering::SeqCst) || f.terminate.load(Ordering::SeqCst)
        })
    }
}

/// Runs `write` as the write phase: signals cancel it instead of ending the process.
fn phase<T>(write: impl FnOnce(&Control) -> Result<T, WriteError>) -> Result<T, WriteError> {
    let control = Control::new();
    let f = flags();
    if let Some(f) = f {
        f.idle.store(false, Ordering::SeqCst);
    }
    let result = write(&control);
    if let Some(f) = f {
        f.idle.store(true, Ordering::SeqCst);
    }
    result
}

/// Writes `set` into `<out>/<name>/` (`report` says what else the write did).
pub fn write_set(out: &Path, set: &OutputSet) -> Result<Written, WriteError> {
    phase(|c| write::write_set(out, set, c))
}

/// Writes one file (`simulate-run -o`).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<Written, WriteError> {
    phase(|c| write::write_file(path, bytes, c))
}

/// Says on stderr what a write did besides writing the set: leftovers of interrupted runs and
/// earlier files removed, the user's files kept, what could not be tidied.
pub fn report(w: &Written) {
    let folder = w.folder.display();
    if !w.stale.is_empty() {
        eprintln!("removed what interrupted runs left: {}", w.stale.join(", "));
    }
    if !w.removed.is_empty() {
        eprintln!(
            "removed from {folder} the files of an earlier run that this run does not make: {}",
            w.removed.join(", ")
        );
    }
    if !w.kept.is_empty() {
        eprintln!(
            "kept in {folder} the files this run does not make: {}",
            w.kept.join(", ")
        );
    }
    for warning in &w.warnings {
        eprintln!("pulleygen: warning: {warning}");
    }
}
