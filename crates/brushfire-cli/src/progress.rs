//! Progress on standard error, shown only on a terminal: a bar over the
//! inputs of `stats`, and a status line with the running time of each
//! stage the library reports.

use std::io::{IsTerminal, Write};
use std::time::Instant;

/// Progress over a known number of steps.
pub struct Progress {
    total: usize,
    start: Instant,
    shown: bool,
}

impl Progress {
    /// Progress over `total` steps; silent when standard error is not a terminal.
    pub fn new(total: usize) -> Progress {
        Progress {
            total,
            start: Instant::now(),
            shown: std::io::stderr().is_terminal(),
        }
    }

    /// Show that step `done` (0-based) is starting on `what`.
    pub fn step(&self, done: usize, what: &str) {
        if !self.shown {
            return;
        }
        let elapsed = self.start.elapsed().as_secs_f64();
        let eta = if done > 0 {
            elapsed / done as f64 * (self.total - done) as f64
        } else {
            0.0
        };
        let width = 24;
        let filled = width * done / self.total.max(1);
        let bar: String = "#".repeat(filled) + &"-".repeat(width - filled);
        let name: String = what
            .chars()
            .rev()
            .take(40)
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r[{bar}] {done}/{} eta {eta:.0}s {name:<40}",
            self.total
        );
        let _ = err.flush();
    }

    /// Clear the line.
    pub fn finish(&self) {
        if self.shown {
            let _ = write!(std::io::stderr(), "\r{:100}\r", "");
        }
    }
}

/// The stage now running, shown on a terminal as one status line.
struct Stage {
    line: String,
    start: Instant,
}

/// The stage shown, shared by the logger and its ticker.
static STAGE: std::sync::Mutex<Option<Stage>> = std::sync::Mutex::new(None);

/// A logger that shows the library's progress lines (level info) on a
/// terminal as a status line with the stage's running time, updated four
/// times a second once a stage takes over a second, and ended with the
/// stage's time when the next line comes. Other records, and everything
/// when standard error is not a terminal, go to `inner` unchanged, so
/// scripts and logs see plain lines.
pub struct StageLogger {
    inner: env_logger::Logger,
    terminal: bool,
}

impl StageLogger {
    /// Wrap `inner`; on a terminal, start the ticker.
    pub fn new(inner: env_logger::Logger) -> StageLogger {
        let terminal = std::io::stderr().is_terminal();
        if terminal {
            std::thread::spawn(|| loop {
                std::thread::sleep(std::time::Duration::from_millis(250));
                if let Some(stage) = STAGE.lock().unwrap_or_else(|e| e.into_inner()).as_ref() {
                    let seconds = stage.start.elapsed().as_secs_f64();
                    if seconds >= 1.0 {
                        let _ = write!(std::io::stderr(), "\r{} … {seconds:.0} s", stage.line);
                    }
                }
            });
        }
        StageLogger { inner, terminal }
    }

    /// The most verbose level the wrapped logger shows.
    pub fn inner_level(&self) -> log::LevelFilter {
        self.inner.filter()
    }
}

/// End the status line of the stage shown, if any, with its time.
pub fn end_stage() {
    let mut stage = STAGE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(s) = stage.take() {
        let seconds = s.start.elapsed().as_secs_f64();
        let _ = writeln!(std::io::stderr(), "\r{} ({seconds:.1} s)   ", s.line);
    }
}

impl log::Log for StageLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        self.inner.enabled(metadata)
    }

    fn log(&self, record: &log::Record) {
        if !self.inner.matches(record) {
            return;
        }
        end_stage();
        if self.terminal && record.level() == log::Level::Info {
            let line = record.args().to_string();
            let _ = write!(std::io::stderr(), "{line}");
            *STAGE.lock().unwrap_or_else(|e| e.into_inner()) = Some(Stage {
                line,
                start: Instant::now(),
            });
        } else {
            self.inner.log(record);
        }
    }

    fn flush(&self) {
        self.inner.flush();
    }
}
