//! Error types.
//!
//! Problems with the user's input ([`InputError`]) are kept apart from broken
//! invariants inside the engine ([`InternalError`]): the first says what is
//! wrong with the file and where, the second asks to be reported.

use std::fmt;
use std::path::{Path, PathBuf};

pub use crate::exact::ParseError;
use crate::exact::Rational;

/// Vertices as a message names them: `(v1, v2, v3)`.
fn vertices(v: &[u32]) -> String {
    let names: Vec<String> = v.iter().map(|x| format!("v{x}")).collect();
    format!("({})", names.join(", "))
}

/// ` (off by …)` when a measure is known.
fn off_by(off: &Option<f64>) -> String {
    off.map(|o| format!(" (off by {o:e})")).unwrap_or_default()
}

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
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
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
    #[error(
        "invalid chart: tet {tet} has parametric volume {} (inverted or degenerate chart)",
        abbreviate(&volume.to_string())
    )]
    InvertedChart {
        /// The tet (0-based).
        tet: usize,
        /// Its parametric volume (exact; as estimated when sanitizing).
        volume: Rational,
    },
    /// Two tets whose charts no cube rotation and translation relate across
    /// their common face.
    #[error(
        "not exactly seamless: no rotation and translation maps the charts of tets {} and {} onto each other across face {}{}",
        tets[0], tets[1], vertices(face), off_by(off)
    )]
    NotSeamless {
        /// The face's vertices.
        face: [u32; 3],
        /// The tets on its two sides.
        tets: [usize; 2],
        /// When sanitizing: how far the best rotation is off.
        off: Option<f64>,
    },
    /// The faces of a cut around a face turn the charts differently.
    #[error(
        "not exactly seamless: the transitions of the cut around face {} are not consistent: neighbouring cut faces turn the charts differently",
        vertices(face)
    )]
    InconsistentCut {
        /// The face's vertices.
        face: [u32; 3],
    },
    /// The charts around an interior edge do not come back turned about the
    /// edge by the angle they sweep.
    #[error(
        "not exactly seamless: the charts around edge {} do not come back turned about it by the angle they sweep",
        vertices(edge)
    )]
    Holonomy {
        /// The edge's vertices.
        edge: [u32; 2],
    },
    /// Sanitizing would move parameters far beyond the input's tolerance.
    #[error(
        "not exactly seamless: sanitizing would move a parameter by {change:e}, far more than the input's tolerance {tolerance:e}: its transitions are not consistent"
    )]
    TooFarToSanitize {
        /// The largest change.
        change: f64,
        /// The tolerance (relative to the parametrization's size).
        tolerance: f64,
    },
    /// A boundary face that is not aligned with an iso-plane.
    #[error(
        "not aligned: boundary face {} of tet {tet} is not aligned with an iso-plane{}",
        vertices(face), spread.map(|s| format!(" (it spans {s:e} along its flattest axis)")).unwrap_or_default()
    )]
    BoundaryNotAligned {
        /// The face's vertices.
        face: [u32; 3],
        /// Its tet.
        tet: usize,
        /// When sanitizing: how far it spans along its flattest axis.
        spread: Option<f64>,
    },
    /// A singular edge that is not aligned with a parameter axis.
    #[error(
        "not aligned: singular edge {} is not aligned with a parameter axis{}",
        vertices(edge),
        off_by(off)
    )]
    SingularEdgeNotAligned {
        /// The edge's vertices.
        edge: [u32; 2],
        /// When sanitizing: how far it is off its axis.
        off: Option<f64>,
    },
    /// A cell that shares more than one facet with an earlier cell (given
    /// here): the same cell listed twice, or two cells folded onto each other.
    #[error("shares more than one facet with cell {0} (the same cell listed twice, or two cells folded onto each other)")]
    SharedFacets(usize),
    /// A wall triangle given in the file (for `--input-walls`) that is no
    /// iso-surface of the parametrization.
    #[error(
        "the walls given in the file do not cut the mesh into cuboid blocks: {} does not lie in a plane of constant u, v or w",
        vertices(face)
    )]
    WallNotIsoSurface {
        /// The triangle's vertices.
        face: [u32; 3],
    },
    /// Walls given in the file (for `--input-walls`) that do not cut the
    /// mesh into cuboid blocks (what discovery found).
    #[error("the walls given in the file do not cut the mesh into cuboid blocks: {0}")]
    BadWalls(String),
    /// A feature edge that does not run along a parameter axis (sanitizing
    /// does not move features).
    #[error(
        "feature not aligned with the parametrization: feature edge {} does not run along a parameter axis",
        vertices(edge)
    )]
    FeatureEdgeNotAligned {
        /// The edge's vertices.
        edge: [u32; 2],
    },
    /// A feature face that does not lie in an iso-plane (sanitizing does not
    /// move features).
    #[error(
        "feature not aligned with the parametrization: feature face {} does not lie in a plane of constant u, v or w",
        vertices(face)
    )]
    FeatureFaceNotAligned {
        /// The face's vertices.
        face: [u32; 3],
    },
    /// Cells whose orientations cannot be made consistent.
    #[error(
        "the cells cannot be oriented consistently (non-orientable or inconsistent face order)"
    )]
    NonOrientable,
    /// No cells at all.
    #[error("the mesh has no cells")]
    Empty,
    /// An exact number too large to compute with: its numerator or
    /// denominator would have more than 1,500 decimal digits.
    #[error(
        "too large: {what}: a number of {digits} digits, more than the {} allowed for the numerator or denominator of an exact number",
        crate::exact::MAX_DIGITS
    )]
    TooLarge {
        /// What the number is (`a parameter`, `a vertex coordinate`, …).
        what: String,
        /// Decimal digits of its larger part (saturating).
        digits: u64,
    },
    /// A parametrization that is not exactly seamless as read, which
    /// sanitizing could not repair.
    #[error("{found}; sanitizing did not help: {why}")]
    NotSanitizable {
        /// What the exact check found.
        found: Box<InputErrorKind>,
        /// Why sanitizing failed.
        why: Box<InputErrorKind>,
    },
    /// A complex's file (`--complex-json`) that is not a complex of this
    /// mesh: an id out of range, an element listed twice, lists that
    /// disagree.
    #[error("not a complex of this mesh: {0}")]
    BadComplex(String),
    /// A problem the exact check found after sanitizing (which keeps every
    /// boundary face on its plane).
    #[error("{0} (after sanitizing, which keeps every boundary face on its plane)")]
    AfterSanitizing(Box<InputErrorKind>),
}

impl InputErrorKind {
    /// True for a parametrization that sanitization may repair: not exactly
    /// seamless, not exactly aligned, or with a degenerate chart.
    pub(crate) fn is_sanitizable(&self) -> bool {
        matches!(
            self,
            InputErrorKind::NotSeamless { .. }
                | InputErrorKind::Holonomy { .. }
                | InputErrorKind::BoundaryNotAligned { .. }
                | InputErrorKind::SingularEdgeNotAligned { .. }
                | InputErrorKind::InvertedChart { .. }
        )
    }

    /// True for input beyond a size limit (a number too large to compute with).
    pub fn is_limit(&self) -> bool {
        matches!(self, InputErrorKind::TooLarge { .. })
    }

    /// True for problems with the file's syntax, false for a well-formed file
    /// that describes an invalid mesh.
    pub fn is_format(&self) -> bool {
        if let InputErrorKind::AfterSanitizing(kind) = self {
            return kind.is_format();
        }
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
            K::BadWalls(m) => K::BadWalls(abbreviate(&m)),
            K::BadComplex(m) => K::BadComplex(abbreviate(&m)),
            K::NotSanitizable { found, why } => K::NotSanitizable {
                found: Box::new(found.abbreviated()),
                why: Box::new(why.abbreviated()),
            },
            K::AfterSanitizing(kind) => K::AfterSanitizing(Box::new(kind.abbreviated())),
            other => other,
        }
    }
}

/// A problem with the user's input: the file, where in it, and what.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}: {}{kind}", file.display(), located(location))]
pub struct InputError {
    /// The file.
    pub file: PathBuf,
    /// Where in the file.
    pub location: Location,
    /// What is wrong.
    pub kind: InputErrorKind,
}

/// A location followed by `: `, or nothing for the whole file.
fn located(location: &Location) -> String {
    match location {
        Location::File => String::new(),
        other => format!("{other}: "),
    }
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

    /// This error of the exact check, with `why` sanitizing did not repair it.
    pub(crate) fn not_sanitized(self, why: InputErrorKind) -> InputError {
        InputError {
            kind: InputErrorKind::NotSanitizable {
                found: Box::new(self.kind),
                why: Box::new(why.abbreviated()),
            },
            ..self
        }
    }

    /// This error, found after sanitizing.
    pub(crate) fn after_sanitizing(self) -> InputError {
        InputError {
            kind: InputErrorKind::AfterSanitizing(Box::new(self.kind)),
            ..self
        }
    }
}

/// A broken invariant inside the engine. This is a bug: please report it with
/// the input that caused it.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "{}internal error in {stage}: {message} (this is a bug in brushfire; please report it with {})",
    file.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default(),
    file.as_ref().map(|f| f.display().to_string()).unwrap_or_else(|| "the input file".into())
)]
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
    /// A fire would refine a parametrization beyond the most tets the
    /// options allow.
    #[error(
        "{}: the {fire} would refine the mesh beyond {max_tets} tets (--max-tets)",
        path.display()
    )]
    Limit {
        /// The input.
        path: PathBuf,
        /// Which fire: `motorcycle fire` or `base-complex fire`.
        fire: &'static str,
        /// The limit ([`Options::max_tets`](crate::Options::max_tets)).
        max_tets: usize,
    },
    /// A T-mesh would have more cells than the options allow.
    #[error(
        "{}: the T-mesh would have {cells} cells or more, more than {max_cells} (TMeshOptions::max_cells; fewer --layers make fewer)",
        path.display()
    )]
    TMeshLimit {
        /// The input.
        path: PathBuf,
        /// The cells it would have at least (the count when refinement stopped).
        cells: u64,
        /// The limit ([`TMeshOptions::max_cells`](crate::TMeshOptions::max_cells)).
        max_cells: u64,
    },
    /// The quantized lengths would make more hexes than the options allow.
    #[error(
        "{}: the hex mesh would have {hexes} hexes, more than {max_hexes} (--max-hexes; a smaller --scale or --target-hexes makes fewer)",
        path.display()
    )]
    HexLimit {
        /// The input.
        path: PathBuf,
        /// The hexes the lengths make.
        hexes: u128,
        /// The limit ([`HexMeshOptions::max_hexes`](crate::HexMeshOptions::max_hexes)).
        max_hexes: u64,
    },
}

impl Error {
    /// The same error; an internal one, a hex limit or a T-mesh limit names
    /// `file` as the input unless it names one already.
    pub fn in_file(self, file: &Path) -> Error {
        match self {
            Error::Internal(e) => Error::Internal(e.in_file(file)),
            Error::HexLimit {
                path,
                hexes,
                max_hexes,
            } if path.as_os_str().is_empty() => Error::HexLimit {
                path: file.to_path_buf(),
                hexes,
                max_hexes,
            },
            Error::TMeshLimit {
                path,
                cells,
                max_cells,
            } if path.as_os_str().is_empty() => Error::TMeshLimit {
                path: file.to_path_buf(),
                cells,
                max_cells,
            },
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
            InputErrorKind::InvertedChart {
                tet: 0,
                volume: Rational::parse(&long).expect("a fraction"),
            },
        );
        assert_eq!(
            e.to_string(),
            "c.hexex: line 7: invalid chart: tet 0 has parametric volume \
             1/60000000000000000000…(201 digits) (inverted or degenerate chart)"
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
