//! Exit codes: one per kind of failure.

use brushfire::Error;

/// Why a command failed.
#[derive(Debug)]
pub enum Failure {
    /// A mistake on the command line; the message names the option.
    Usage(String),
    /// The library refused the input or failed.
    Run(Error),
    /// A panic, as one line naming the input.
    Crash(String),
}

impl From<Error> for Failure {
    fn from(e: Error) -> Failure {
        Failure::Run(e)
    }
}

impl From<brushfire::error::InputError> for Failure {
    fn from(e: brushfire::error::InputError) -> Failure {
        Failure::Run(e.into())
    }
}

impl From<brushfire::error::InternalError> for Failure {
    fn from(e: brushfire::error::InternalError) -> Failure {
        Failure::Run(e.into())
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Usage(m) | Failure::Crash(m) => f.write_str(m),
            Failure::Run(e) => write!(f, "{e}"),
        }
    }
}

impl Failure {
    /// The exit code for this failure.
    pub fn code(&self) -> u8 {
        match self {
            Failure::Usage(_) => USAGE,
            Failure::Run(e) => code(e),
            Failure::Crash(_) => INTERNAL,
        }
    }
}

/// Success.
pub const OK: u8 = 0;
/// `stats`: some inputs failed (their rows carry the error).
pub const SOME_INPUTS_FAILED: u8 = 1;
/// A mistake on the command line (an option's value, an output's name).
pub const USAGE: u8 = 2;
/// A file could not be read or written.
pub const IO: u8 = 3;
/// The input is malformed (syntax, truncation, indices out of range).
pub const BAD_FORMAT: u8 = 4;
/// The input is well-formed but not a valid mesh for this tool.
pub const BAD_MESH: u8 = 5;
/// The input or the work would exceed a limit (the tets a fire may make, the
/// hexes a hex mesh may have, the size of an exact number).
pub const LIMIT: u8 = 6;
/// A bug: an invariant broke inside brushfire.
pub const INTERNAL: u8 = 70;

/// The text shown under `--help`.
pub const EXIT_CODES_HELP: &str = "Exit codes: 0 success, 1 some inputs failed (stats), 2 usage error, \
3 file not readable or writable, 4 malformed input, 5 invalid mesh, 6 limit reached (--max-tets, --max-hexes, a T-mesh of over 50 million cells, exact numbers of over 1500 digits), 70 internal error (please report).";

/// The exit code for an error.
pub fn code(e: &Error) -> u8 {
    match e {
        Error::Io { .. } => IO,
        Error::Input(i) if i.kind.is_limit() => LIMIT,
        Error::Input(i) if i.kind.is_format() => BAD_FORMAT,
        Error::Input(_) => BAD_MESH,
        Error::Limit { .. } | Error::HexLimit { .. } | Error::TMeshLimit { .. } => LIMIT,
        Error::Internal(_) => INTERNAL,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_limit_exits_with_the_limit_code() {
        let path = std::path::PathBuf::from("in.mesh");
        let tmesh = Error::TMeshLimit {
            path: path.clone(),
            cells: 45,
            max_cells: 44,
        };
        assert_eq!(code(&tmesh), LIMIT);
        assert!(tmesh
            .to_string()
            .starts_with("in.mesh: the T-mesh would have 45 cells"));
        let hexes = Error::HexLimit {
            path,
            hexes: 10,
            max_hexes: 9,
        };
        assert_eq!(code(&hexes), LIMIT);
    }
}
