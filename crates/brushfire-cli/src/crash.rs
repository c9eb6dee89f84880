//! Panics: one line naming the input and exit code 70, instead of Rust's
//! message and 101; in `stats`, one failed row instead of a lost batch.

use std::panic::{self, AssertUnwindSafe};
use std::sync::Mutex;

use brushfire::error::abbreviate;

/// The message and place of the last panic, kept by the hook for [`guarded`].
static LAST_PANIC: Mutex<Option<String>> = Mutex::new(None);

/// Replace Rust's panic message by a record of it for [`guarded`].
pub fn install_hook() {
    panic::set_hook(Box::new(|info| {
        let payload = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic".into());
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = Some(format!("{payload}{place}"));
        }
    }));
}

/// Run `work`; a panic in it (or in a thread it joins) becomes a one-line
/// internal error naming `input`.
pub fn guarded<R>(input: &str, work: impl FnOnce() -> R) -> Result<R, String> {
    panic::catch_unwind(AssertUnwindSafe(work)).map_err(|_| {
        let what = LAST_PANIC
            .lock()
            .ok()
            .and_then(|mut last| last.take())
            .unwrap_or_else(|| "a panic".into());
        abbreviate(&format!(
            "{input}: internal error: {what} (this is a bug in brushfire; please report it with {input})"
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_one_line_naming_the_input() {
        install_hook();
        let e = guarded("cube.mesh", || -> u32 { panic!("index out of\nbounds") }).unwrap_err();
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(
            e.starts_with("cube.mesh: internal error: index out of bounds at "),
            "{e}"
        );
        assert!(e.ends_with("please report it with cube.mesh)"), "{e}");
        // A panic in a worker thread reaches the caller with its own message.
        let e = guarded("t.hexex", || {
            std::thread::scope(|s| {
                s.spawn(|| panic!("in a worker"))
                    .join()
                    .unwrap_or_else(|p| panic::resume_unwind(p))
            })
        })
        .unwrap_err();
        assert!(e.contains("in a worker"), "{e}");
        assert_eq!(guarded("ok.mesh", || 7), Ok(7));
    }
}
