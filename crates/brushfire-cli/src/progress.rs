//! A one-line progress display on standard error, shown only on a terminal.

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
