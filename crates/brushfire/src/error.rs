//! Error types.
//!
//! Problems with the user's input ([`InputError`]) are kept apart from broken
//! invariants inside the engine ([`InternalError`]): the first says what is
//! wrong with the file and where, the second asks to be reported.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where in an input file a problem was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// A 1-based line of the file.
    Line(usize),
    /// An element of the mesh, by its 0-based index in the file.
    Element {
        /// What kind of element ("cell", "vertex", "edge", "facet").
        kind: &'static str,
        /// Its index as read.
        index: usize,
    },
    /// The file as a whole.
    File,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(l) => write!(f, "line {l}"),
            Location::Element { kind, index } => write!(f, "{kind} {index}"),
            Location::File => Ok(()),
        }
    }
}

/// What is wrong with an input.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum InputErrorKind {
    /// A token that is not what the format requires here.
    #[error("expected {expected}, found `{found}`")]
    Syntax {
        /// What the reader needed.
        expected: String,
        /// What the file had.
        found: String,
    },
    /// The file ends before a section is complete.
    #[error("file ends early: expected {expected}")]
    Truncated {
        /// What the reader still needed.
        expected: String,
    },
    /// A keyword or section the reader does not know.
    #[error("unknown keyword `{0}`")]
    UnknownKeyword(String),
    /// A file kind or variant that is not supported.
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// A vertex (or other element) index outside the declared range.
    #[error("index {index} is out of range (there are {count})")]
    IndexOutOfRange {
        /// The index as written in the file (1-based where the format is).
        index: i64,
        /// How many elements there are.
        count: usize,
    },
    /// A cell that is not a hexahedron.
    #[error("not a hexahedron: {0}")]
    NonHexCell(String),
    /// A cell with repeated vertices or collapsed faces.
    #[error("degenerate cell: {0}")]
    DegenerateCell(String),
    /// A face shared by more than two cells.
    #[error("non-manifold facet with vertices {vertices:?}: shared by {cells} cells")]
    NonManifoldFacet {
        /// The facet's vertices (0-based, as read).
        vertices: Vec<usize>,
        /// How many cells share it.
        cells: usize,
    },
    /// An edge whose cells do not form one fan.
    #[error("non-manifold edge ({a}, {b}): its cells do not form a single fan")]
    NonManifoldEdge {
        /// One end (0-based, as read).
        a: usize,
        /// The other end.
        b: usize,
    },
    /// A vertex whose cells fall apart into several pieces.
    #[error("non-manifold vertex {0}: its cells are not connected through faces")]
    NonManifoldVertex(usize),
    /// A tet whose chart is inverted or degenerate (parametric volume ≤ 0).
    #[error("invalid chart: {0}")]
    InvertedChart(String),
    /// Charts that no cube rotation and translation relate across a face.
    #[error("not exactly seamless: {0}")]
    NotSeamless(String),
    /// A boundary face or singular edge that is not aligned with the parameter axes.
    #[error("not aligned: {0}")]
    NotAligned(String),
    /// A cell that shares more than one facet with an earlier cell (given
    /// here): the same cell listed twice, or two cells folded onto each other.
    #[error("shares more than one facet with cell {0} (the same cell listed twice, or two cells folded onto each other)")]
    SharedFacets(usize),
    /// Walls given in the file (for `--input-walls`) that do not cut the
    /// mesh into cuboid blocks.
    #[error("the walls given in the file do not cut the mesh into cuboid blocks: {0}")]
    BadWalls(String),
    /// A feature edge or face that does not follow the parametrization's
    /// axes (sanitizing does not move features).
    #[error("feature not aligned with the parametrization: {0}")]
    MisalignedFeature(String),
    /// Cells whose orientations cannot be made consistent.
    #[error(
        "the cells cannot be oriented consistently (non-orientable or inconsistent face order)"
    )]
    NonOrientable,
    /// No cells at all.
    #[error("the mesh has no cells")]
    Empty,
    /// Something beyond a size limit of the readers (the message says which).
    #[error("too large: {0}")]
    TooLarge(String),
}

impl InputErrorKind {
    /// True for a parametrization that sanitization may repair: not exactly
    /// seamless, not exactly aligned, or with a degenerate chart.
    pub fn is_sanitizable(&self) -> bool {
        matches!(
            self,
            InputErrorKind::NotSeamless(_)
                | InputErrorKind::NotAligned(_)
                | InputErrorKind::InvertedChart(_)
        )
    }

    /// Append to the message of a kind that carries one.
    pub fn append(&mut self, more: &str) {
        if let InputErrorKind::NotSeamless(m)
        | InputErrorKind::NotAligned(m)
        | InputErrorKind::InvertedChart(m) = self
        {
            m.push_str(more);
        }
    }

    /// True for input beyond a size limit (a number too large to compute with).
    pub fn is_limit(&self) -> bool {
        matches!(self, InputErrorKind::TooLarge(_))
    }

    /// True for problems with the file's syntax, false for a well-formed file
    /// that describes an invalid mesh.
    pub fn is_format(&self) -> bool {
        matches!(
            self,
            InputErrorKind::Syntax { .. }
                | InputErrorKind::Truncated { .. }
                | InputErrorKind::UnknownKeyword(_)
                | InputErrorKind::Unsupported(_)
                | InputErrorKind::IndexOutOfRange { .. }
        )
    }
}

/// Digits of a number shown in full in a message; longer ones are shortened.
const MESSAGE_DIGITS: usize = 40;
/// Characters of a token quoted in full in a message.
const MESSAGE_TOKEN: usize = 60;

/// `text` for a one-line message: every run of more than 40 digits (an
/// exact number) shortened to its leading digits, `…` and its digit count;
/// line breaks replaced by spaces.
pub fn abbreviate(text: &str) -> String {
    let mut out = String::with_capacity(text.len().min(4 * MESSAGE_TOKEN));
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| c.is_ascii_digit()) {
        out.push_str(&rest[..start]);
        rest = &rest[start..];
        let len = rest
            .find(|c: char| !c.is_ascii_digit())
            .unwrap_or(rest.len());
        if len > MESSAGE_DIGITS {
            out.push_str(&rest[..MESSAGE_DIGITS / 2]);
            out.push_str(&format!("…({len} digits)"));
        } else {
            out.push_str(&rest[..len]);
        }
        rest = &rest[len..];
    }
    out.push_str(rest);
    out.replace(['\n', '\r'], " ")
}

/// A token quoted in a message: abbreviated, and cut after 60 characters.
fn quoted(token: &str) -> String {
    let short = abbreviate(token);
    match short.char_indices().nth(MESSAGE_TOKEN) {
        Some((cut, _)) => format!("{}…({} bytes)", &short[..cut], token.len()),
        None => short,
    }
}

impl InputErrorKind {
    /// The same kind with every text in it fit for a one-line message.
    fn abbreviated(self) -> InputErrorKind {
        use InputErrorKind as K;
        match self {
            K::Syntax { expected, found } => K::Syntax {
                expected: abbreviate(&expected),
                found: quoted(&found),
            },
            K::Truncated { expected } => K::Truncated {
                expected: abbreviate(&expected),
            },
            K::UnknownKeyword(k) => K::UnknownKeyword(quoted(&k)),
            K::Unsupported(m) => K::Unsupported(abbreviate(&m)),
            K::NonHexCell(m) => K::NonHexCell(abbreviate(&m)),
            K::DegenerateCell(m) => K::DegenerateCell(abbreviate(&m)),
            K::InvertedChart(m) => K::InvertedChart(abbreviate(&m)),
            K::NotSeamless(m) => K::NotSeamless(abbreviate(&m)),
            K::NotAligned(m) => K::NotAligned(abbreviate(&m)),
            K::BadWalls(m) => K::BadWalls(abbreviate(&m)),
            K::MisalignedFeature(m) => K::MisalignedFeature(abbreviate(&m)),
            K::TooLarge(m) => K::TooLarge(abbreviate(&m)),
            other => other,
        }
    }
}

/// A problem with the user's input: the file, where in it, and what.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The file.
    pub file: PathBuf,
    /// Where in the file.
    pub location: Location,
    /// What is wrong.
    pub kind: InputErrorKind,
}

impl InputError {
    /// An error at `location` of `file` (long numbers and tokens in `kind`
    /// abbreviated, see [`abbreviate`]).
    pub fn new(file: &Path, location: Location, kind: InputErrorKind) -> InputError {
        InputError {
            file: file.to_path_buf(),
            location,
            kind: kind.abbreviated(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.location {
            Location::File => write!(f, "{}: {}", self.file.display(), self.kind),
            _ => write!(
                f,
                "{}: {}: {}",
                self.file.display(),
                self.location,
                self.kind
            ),
        }
    }
}

impl std::error::Error for InputError {}

/// A broken invariant inside the engine. This is a bug: please report it with
/// the input that caused it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InternalError {
    /// The pipeline stage that found the problem.
    pub stage: &'static str,
    /// What was found.
    pub message: String,
    /// The input being processed, once known.
    pub file: Option<PathBuf>,
}

impl InternalError {
    /// An internal error found in `stage` (long numbers in `message`
    /// abbreviated, see [`abbreviate`]).
    pub fn new(stage: &'static str, message: impl Into<String>) -> InternalError {
        InternalError {
            stage,
            message: abbreviate(&message.into()),
            file: None,
        }
    }

    /// The same error, naming `file` as the input unless it names one already.
    pub fn in_file(mut self, file: &Path) -> InternalError {
        self.file.get_or_insert_with(|| file.to_path_buf());
        self
    }
}

impl fmt::Display for InternalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(file) => write!(
                f,
                "{}: internal error in {}: {} (this is a bug in brushfire; please report it with {})",
                file.display(),
                self.stage,
                self.message,
                file.display()
            ),
            None => write!(
                f,
                "internal error in {}: {} (this is a bug in brushfire; please report it with the input file)",
                self.stage, self.message
            ),
        }
    }
}

impl std::error::Error for InternalError {}

/// Any error the library returns.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The input is malformed or describes an invalid mesh.
    #[error(transparent)]
    Input(#[from] InputError),
    /// An invariant broke inside the engine.
    #[error(transparent)]
    Internal(#[from] InternalError),
    /// The work would exceed a limit set in the options (the message says which).
    #[error("{}: {message}", path.display())]
    Limit {
        /// The input.
        path: PathBuf,
        /// What grew too large.
        message: String,
    },
}

impl Error {
    /// The same error; an internal one names `file` as the input unless it
    /// names one already.
    pub fn in_file(self, file: &Path) -> Error {
        match self {
            Error::Internal(e) => Error::Internal(e.in_file(file)),
            other => other,
        }
    }

    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Error {
        Error::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_and_tokens_are_abbreviated() {
        let long = format!("1/6{}", "0".repeat(200));
        let e = InputError::new(
            Path::new("c.hexex"),
            Location::Line(7),
            InputErrorKind::InvertedChart(format!("tet 0 has parametric volume {long}")),
        );
        assert_eq!(
            e.to_string(),
            "c.hexex: line 7: invalid chart: tet 0 has parametric volume \
             1/60000000000000000000…(201 digits)"
        );
        let e = InputError::new(
            Path::new("g.mesh"),
            Location::Line(1),
            InputErrorKind::Syntax {
                expected: "a keyword".into(),
                found: "x".repeat(100_000),
            },
        );
        let text = e.to_string();
        assert!(
            text.len() < 200 && text.ends_with("…(100000 bytes)`"),
            "{text}"
        );
        assert_eq!(abbreviate("a 12 b\nc"), "a 12 b c");
    }
}
