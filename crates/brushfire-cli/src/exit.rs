//! Exit codes: one per kind of failure.

use brushfire::Error;

/// Success.
pub const OK: u8 = 0;
/// `stats`: some inputs failed (their rows carry the error).
pub const SOME_INPUTS_FAILED: u8 = 1;
/// A file could not be read or written.
pub const IO: u8 = 3;
/// The input is malformed (syntax, truncation, indices out of range).
pub const BAD_FORMAT: u8 = 4;
/// The input is well-formed but not a valid mesh for this tool.
pub const BAD_MESH: u8 = 5;
/// The input or the work would exceed a limit (the tets a fire may make, the
/// size of an exact number).
pub const LIMIT: u8 = 6;
/// A bug: an invariant broke inside brushfire.
pub const INTERNAL: u8 = 70;

/// The text shown under `--help`.
pub const EXIT_CODES_HELP: &str = "Exit codes: 0 success, 1 some inputs failed (stats), 2 usage error, \
3 file not readable or writable, 4 malformed input, 5 invalid mesh, 6 limit reached (--max-tets, exact numbers of over 1500 digits), 70 internal error (please report).";

/// The exit code for an error.
pub fn code(e: &Error) -> u8 {
    match e {
        Error::Io { .. } => IO,
        Error::Input(i) if i.kind.is_limit() => LIMIT,
        Error::Input(i) if i.kind.is_format() => BAD_FORMAT,
        Error::Input(_) => BAD_MESH,
        Error::Limit { .. } => LIMIT,
        Error::Internal(_) => INTERNAL,
    }
}
