//! How `optimize` shows its progress on stderr: a bar on a terminal, plain lines otherwise (a
//! log, a CI job, `2>err.txt`), or nothing. `PULLEYGEN_PROGRESS` = `bar` | `lines` | `off`
//! chooses; unset, a terminal gets the bar and anything else the lines after a task's first
//! 2 s (`lines` prints them from the start) (docs/search.md).
//!
//! A line names the task, the sets done of its total, the rate and the time left:
//! `progress: stage 2 (narrow), N = 90: 12000/32175 sets (37 %), 410 sets/s, about 49 s left`.
//! None in a task's first 2 s (a fast search prints none), then one per 10 % of the task or
//! per 10 s, whichever comes first, never two within 2 s; a task that printed any ends with
//! one line of its total and time.

use indicatif::{ProgressBar, ProgressStyle};
use pulleygen::search::Progress;
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// No line before a task has run this long, and none within this of the last.
const QUIET: Duration = Duration::from_secs(2);
/// A line at least this often once they have started.
const EVERY: Duration = Duration::from_secs(10);

/// The progress display `PULLEYGEN_PROGRESS` (`bar`, `lines`, `off`) or the terminal chooses.
pub fn from_env() -> Box<dyn Progress> {
    let terminal = std::io::stderr().is_terminal();
    match std::env::var("PULLEYGEN_PROGRESS").as_deref() {
        Ok("off") => Box::new(()),
        Ok("lines") => Box::new(Lines::after(Duration::ZERO)),
        Ok("bar") => Box::new(Bar::default()),
        _ if terminal => Box::new(Bar::default()),
        _ => Box::new(Lines::after(QUIET)),
    }
}

/// A progress bar (indicatif).
#[derive(Default)]
struct Bar {
    current: Mutex<Option<ProgressBar>>,
}

impl Bar {
    fn with(&self, f: impl FnOnce(&mut Option<ProgressBar>)) {
        if let Ok(mut guard) = self.current.lock() {
            f(&mut guard);
        }
    }
}

impl Progress for Bar {
    fn start(&self, task: &str, total: usize) {
        let bar = ProgressBar::new(total as u64);
        let style = ProgressStyle::with_template("{msg:32} [{bar:40}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style.progress_chars("=> "));
        bar.set_message(task.to_string());
        self.with(|c| *c = Some(bar));
    }

    fn advance(&self, done: usize) {
        self.with(|c| {
            if let Some(bar) = c {
                bar.inc(done as u64);
            }
        });
    }

    fn finish(&self) {
        self.with(|c| {
            if let Some(bar) = c.take() {
                bar.finish_and_clear();
            }
        });
    }
}

/// Plain progress lines.
struct Lines {
    /// No line before a task has run this long.
    quiet: Duration,
    task: Mutex<Option<Task>>,
}

/// The task the lines are about.
struct Task {
    name: String,
    total: usize,
    done: usize,
    started: Instant,
    /// No line before the task has run this long.
    quiet: Duration,
    /// When the last line was printed and how much was done then (`None`: no line yet).
    last: Option<(Instant, usize)>,
}

impl Task {
    /// The line to print now, if one is due.
    fn due(&mut self, now: Instant) -> Option<String> {
        let since_start = now - self.started;
        let (since_last, done_then) = match self.last {
            Some((at, done)) => (now - at, done),
            None => (since_start, 0),
        };
        let tenth = self.total.div_ceil(10).max(1);
        let due = since_start >= self.quiet
            && (self.last.is_none() || since_last >= QUIET)
            && (self.done - done_then.min(self.done) >= tenth || since_last >= EVERY);
        if !due {
            return None;
        }
        self.last = Some((now, self.done));
        Some(self.line(since_start))
    }

    fn line(&self, elapsed: Duration) -> String {
        let secs = elapsed.as_secs_f64();
        let rate = self.done as f64 / secs.max(1e-9);
        let left = if self.done > 0 && self.total >= self.done {
            format!(
                ", about {:.0} s left",
                (self.total - self.done) as f64 / rate
            )
        } else {
            String::new()
        };
        format!(
            "progress: {}: {}/{} sets ({:.0} %), {rate:.0} sets/s{left}",
            self.name,
            self.done,
            self.total,
            100.0 * self.done as f64 / self.total.max(1) as f64
        )
    }
}

impl Lines {
    fn after(quiet: Duration) -> Lines {
        Lines {
            quiet,
            task: Mutex::new(None),
        }
    }

    fn with(&self, f: impl FnOnce(&mut Option<Task>)) {
        if let Ok(mut guard) = self.task.lock() {
            f(&mut guard);
        }
    }
}

impl Progress for Lines {
    fn start(&self, task: &str, total: usize) {
        self.with(|t| {
            *t = Some(Task {
                name: task.to_string(),
                total,
                done: 0,
                started: Instant::now(),
                quiet: self.quiet,
                last: None,
            })
        });
    }

    fn advance(&self, done: usize) {
        self.with(|t| {
            if let Some(task) = t {
                task.done += done;
                if let Some(line) = task.due(Instant::now()) {
                    eprintln!("{line}");
                }
            }
        });
    }

    fn finish(&self) {
        self.with(|t| {
            if let Some(task) = t.take().filter(|task| task.last.is_some()) {
                let secs = task.started.elapsed().as_secs_f64();
                eprintln!(
                    "progress: {}: {} sets in {secs:.0} s ({:.0} sets/s)",
                    task.name,
                    task.done,
                    task.done as f64 / secs.max(1e-9)
                );
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn task(total: usize) -> (Task, Instant) {
        let started = Instant::now();
        let t = Task {
            name: "stage 1 (wide), N = 90".into(),
            total,
            done: 0,
            started,
            quiet: QUIET,
            last: None,
        };
        (t, started)
    }

    /// Nothing in the first 2 s, then a line per tenth, none within 2 s of the last.
    #[test]
    fn lines_come_after_two_seconds_and_per_tenth() {
        let (mut t, t0) = task(1000);
        t.done = 500;
        assert_eq!(t.due(t0 + Duration::from_millis(1900)), None);
        let line = t.due(t0 + Duration::from_secs(2)).expect("due after 2 s");
        assert_eq!(
            line,
            "progress: stage 1 (wide), N = 90: 500/1000 sets (50 %), 250 sets/s, about 2 s left"
        );
        t.done = 700;
        assert_eq!(t.due(t0 + Duration::from_secs(3)), None, "within 2 s");
        assert!(t.due(t0 + Duration::from_secs(4)).is_some(), "a tenth more");
        t.done = 720;
        assert_eq!(
            t.due(t0 + Duration::from_secs(7)),
            None,
            "less than a tenth"
        );
        assert!(
            t.due(t0 + Duration::from_secs(14)).is_some(),
            "10 s since the last"
        );
    }
}
