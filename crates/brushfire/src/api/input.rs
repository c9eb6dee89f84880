//! Reading an input: a hex mesh or a parametrization, from a file or from
//! memory, checked and (for a parametrization, when asked) sanitized.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use crate::error::{InputError, InputErrorKind, Location, Result};
use crate::exact::Rational;
use crate::hex::HexMesh;
use crate::io::hexex::RawParamMesh;
use crate::io::RawHexMesh;
use crate::param::input::ParamInput;
use crate::param::sanitize::{sanitize, SanitizeReport};

/// When to sanitize a parametrization (paper Sec. 6) before using it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Sanitize {
    /// When it is not exactly seamless, aligned and positive as read.
    #[default]
    Auto,
    /// Always.
    Always,
    /// Never: refuse what is not exactly seamless.
    Never,
}

/// How to read an input.
///
/// ```
/// use brushfire::{ReadOptions, Sanitize};
///
/// let strict = ReadOptions { sanitize: Sanitize::Never };
/// assert_eq!(ReadOptions::default().sanitize, Sanitize::Auto);
/// # let _ = strict;
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReadOptions {
    /// When to sanitize a parametrization.
    pub sanitize: Sanitize,
}

/// A checked input: a hexahedral mesh, or a tet mesh with an exactly
/// seamless parametrization. Cheap to clone (it is shared).
///
/// ```
/// use brushfire::{Input, ReadOptions};
///
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
/// let input = Input::read(path, &ReadOptions::default())?;
/// assert!(input.is_parametrization());
/// assert_eq!(input.cell_count(), 960); // 40 hexes of 24 tets each
/// assert!(input.singular_edge_count() > 0);
/// # Ok::<(), brushfire::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Input {
    inner: Arc<Loaded>,
}

#[derive(Debug)]
struct Loaded {
    name: String,
    source: Source,
    read_seconds: f64,
    sanitized: Option<SanitizeReport>,
}

/// What an input holds.
#[derive(Debug)]
pub(crate) enum Source {
    /// A hexahedral mesh.
    Hex(Box<HexMesh>),
    /// A tet mesh with a seamless parametrization.
    Param(Box<ParamInput>),
}

/// The file extensions of the inputs [`Input::read`] knows: hex meshes
/// (`.mesh`, `.vtk`, `.ovm`) and parametrizations (`.hexex`).
pub const INPUT_EXTENSIONS: &[&str] = crate::io::INPUT_EXTENSIONS;

/// True when `path` names a `.hexex` parametrization.
pub(crate) fn is_param(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("hexex"))
}

impl Input {
    /// Read an input file, choosing the reader by extension: MEDIT `.mesh`,
    /// legacy VTK `.vtk` or OpenVolumeMesh `.ovm` hex meshes, or a `.hexex`
    /// parametrization (sanitized as `options` say).
    pub fn read(path: impl AsRef<Path>, options: &ReadOptions) -> Result<Input> {
        let path = path.as_ref();
        log::info!("{}: reading", path.display());
        let start = Instant::now();
        if is_param(path) {
            let raw = RawParamMesh::read(path)?;
            return Input::param(raw, options.sanitize, start);
        }
        let raw = crate::io::read_hex_mesh(path)?;
        Input::hex(raw, start)
    }

    /// A hex mesh from memory: vertex positions and hexahedra as 0-based
    /// vertex indices in VTK corner order (0–3 the bottom face, 4–7 the top,
    /// 4 above 0). Either orientation is accepted.
    ///
    /// ```
    /// use brushfire::{run, Input, Options};
    ///
    /// // Two unit cubes side by side.
    /// let mut vertices = Vec::new();
    /// for x in 0..3 {
    ///     for (y, z) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
    ///         vertices.push([x as f64, y as f64, z as f64]);
    ///     }
    /// }
    /// let v = |x: u32, k: u32| 4 * x + k;
    /// let hexes = (0..2)
    ///     .map(|x| [v(x, 0), v(x + 1, 0), v(x + 1, 3), v(x, 3), v(x, 1), v(x + 1, 1), v(x + 1, 2), v(x, 2)])
    ///     .collect();
    /// let input = Input::from_hexes(vertices, hexes)?;
    /// let complexes = run(&input, &Options::default())?;
    /// assert_eq!(complexes.mc().complex().block_count(), 1);
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn from_hexes(vertices: Vec<[f64; 3]>, hexes: Vec<[u32; 8]>) -> Result<Input> {
        let start = Instant::now();
        let path = std::path::PathBuf::from("<memory>");
        let count = vertices.len();
        for (h, hex) in hexes.iter().enumerate() {
            if let Some(&v) = hex.iter().find(|&&v| v as usize >= count) {
                return Err(InputError::new(
                    &path,
                    Location::Element {
                        kind: "cell",
                        index: h,
                    },
                    InputErrorKind::IndexOutOfRange {
                        index: i64::from(v),
                        count,
                    },
                )
                .into());
            }
        }
        let raw = RawHexMesh {
            path,
            positions: vertices,
            hexes,
            notes: Vec::new(),
        };
        Input::hex(raw, start)
    }

    /// A parametrization from memory (see [`Parametrization::new`]),
    /// sanitized as `options` say.
    pub fn from_parametrization(p: Parametrization, options: &ReadOptions) -> Result<Input> {
        Input::param(p, options.sanitize, Instant::now())
    }

    fn hex(raw: RawHexMesh, start: Instant) -> Result<Input> {
        let name = raw.path.display().to_string();
        let mesh = HexMesh::build(raw)?;
        Ok(Input::new(name, Source::Hex(Box::new(mesh)), start, None))
    }

    /// A generated hex mesh called `name` (its statistics' input name).
    pub(crate) fn generated(raw: RawHexMesh, name: &str) -> Result<Input> {
        let start = Instant::now();
        let mesh = HexMesh::build(raw)?;
        Ok(Input::new(
            name.to_string(),
            Source::Hex(Box::new(mesh)),
            start,
            None,
        ))
    }

    fn param(raw: RawParamMesh, when: Sanitize, start: Instant) -> Result<Input> {
        let name = raw.path.display().to_string();
        let (input, report) = check(raw, when)?;
        Ok(Input::new(
            name,
            Source::Param(Box::new(input)),
            start,
            report,
        ))
    }

    fn new(
        name: String,
        source: Source,
        start: Instant,
        sanitized: Option<SanitizeReport>,
    ) -> Input {
        let sanitize = sanitized.as_ref().map_or(0.0, |r| r.seconds);
        Input {
            inner: Arc::new(Loaded {
                name,
                source,
                read_seconds: start.elapsed().as_secs_f64() - sanitize,
                sanitized,
            }),
        }
    }

    /// The path it was read from (`<memory>` for an input from memory).
    pub fn name(&self) -> &str {
        &self.inner.name
    }

    /// True for a parametrization, false for a hex mesh.
    pub fn is_parametrization(&self) -> bool {
        matches!(self.inner.source, Source::Param(_))
    }

    /// Cells: hexahedra, or the parametrization's tets.
    pub fn cell_count(&self) -> usize {
        use crate::cells::CellMesh;
        match &self.inner.source {
            Source::Hex(m) => m.cell_count(),
            Source::Param(p) => p.mesh.cell_count(),
        }
    }

    /// Vertices (those in cells, for a hex mesh).
    pub fn vertex_count(&self) -> usize {
        use crate::cells::CellMesh;
        match &self.inner.source {
            Source::Hex(m) => m.vertex_count(),
            Source::Param(p) => p.mesh.vertex_count(),
        }
    }

    /// Singular edges.
    pub fn singular_edge_count(&self) -> usize {
        match &self.inner.source {
            Source::Hex(m) => m.singular_edge_count(),
            Source::Param(p) => p.singular_edge_count(),
        }
    }

    /// True for a parametrization whose file lists walls (as MC3D writes
    /// them), which [`Options::input_walls`](crate::Options::input_walls) uses.
    pub fn has_walls(&self) -> bool {
        matches!(&self.inner.source, Source::Param(p) if p.walls.is_some())
    }

    /// Things about the input worth telling the user (dropped vertices,
    /// reoriented hexes, sanitization).
    pub fn notes(&self) -> &[String] {
        match &self.inner.source {
            Source::Hex(m) => &m.notes,
            Source::Param(p) => &p.notes,
        }
    }

    /// What sanitizing did, when the parametrization was sanitized.
    pub fn sanitized(&self) -> Option<&SanitizeReport> {
        self.inner.sanitized.as_ref()
    }

    /// Seconds reading and checking took (sanitizing not included).
    pub(crate) fn read_seconds(&self) -> f64 {
        self.inner.read_seconds
    }

    /// What the input holds.
    pub(crate) fn source(&self) -> &Source {
        &self.inner.source
    }
}

/// Check a parametrization as read, sanitizing it as `when` says; with the
/// sanitizer's report when it ran.
fn check(
    raw: RawParamMesh,
    when: Sanitize,
) -> Result<(ParamInput, Option<SanitizeReport>), InputError> {
    let (exact, raw) = match when {
        Sanitize::Always => (None, raw),
        Sanitize::Never => return Ok((ParamInput::build(raw)?, None)),
        Sanitize::Auto => match ParamInput::check(raw) {
            Ok(input) => return Ok((input, None)),
            Err((e, raw)) if e.kind.is_sanitizable() => (Some(e), *raw),
            Err((e, _)) => return Err(e),
        },
    };
    log::info!("{}: sanitizing", raw.path.display());
    let (sanitized, report) = sanitize(&raw).map_err(|e| match exact {
        // The exact check's finding, with why sanitizing did not help.
        Some(first) => first.not_sanitized(e.kind),
        None => e,
    })?;
    let mut input = ParamInput::build(sanitized).map_err(InputError::after_sanitizing)?;
    input.notes.push(format!(
        "sanitized in {:.3} s: parameters moved by at most {:.3e}; {} cut sheets, {} boundary sheets, {} core constraints",
        report.seconds, report.max_change, report.cut_sheets, report.align_sheets, report.core_rank
    ));
    Ok((input, Some(report)))
}

/// A tet mesh with a parametrization, as data: what a solver produces or a
/// `.hexex` file holds, not yet checked. [`Input::from_parametrization`]
/// checks it (and sanitizes it when asked); [`Parametrization::sanitize`]
/// makes a nearly seamless one exactly seamless.
///
/// ```
/// use brushfire::{run, Input, Options, Parametrization, Rational, ReadOptions};
///
/// // The unit cube as six tets around its diagonal from corner 0 to corner
/// // 7 (corner `b` at `(b & 1, b >> 1 & 1, b >> 2 & 1)`), parametrized by
/// // its own coordinates.
/// let corner = |b: u32| [b & 1, (b >> 1) & 1, (b >> 2) & 1];
/// let vertices = (0..8).map(|b| corner(b).map(f64::from)).collect();
/// let tets = vec![[0, 1, 3, 7], [0, 3, 2, 7], [0, 2, 6, 7], [0, 6, 4, 7], [0, 4, 5, 7], [0, 5, 1, 7]];
/// let params = tets
///     .iter()
///     .map(|t: &[u32; 4]| t.map(|v| corner(v).map(|x| Rational::from_int(i64::from(x)))))
///     .collect();
/// let input = Input::from_parametrization(
///     Parametrization::new(vertices, tets, params),
///     &ReadOptions::default(),
/// )?;
/// assert_eq!(input.cell_count(), 6);
/// assert_eq!(run(&input, &Options::default())?.mc().complex().block_count(), 1);
/// # Ok::<(), brushfire::Error>(())
/// ```
pub use crate::io::hexex::RawParamMesh as Parametrization;

impl RawParamMesh {
    /// A parametrization from memory: vertex positions, tets as 0-based
    /// vertex indices, and per tet the `u v w` parameters of its four
    /// corners in its own chart.
    pub fn new(
        positions: Vec<[f64; 3]>,
        tets: Vec<[u32; 4]>,
        params: Vec<[[Rational; 3]; 4]>,
    ) -> Parametrization {
        RawParamMesh {
            path: "<memory>".into(),
            positions,
            tets,
            params,
            ..RawParamMesh::default()
        }
    }

    /// Read a `.hexex` file (exact numbers, no checks beyond the syntax).
    pub fn read(path: impl AsRef<Path>) -> Result<Parametrization> {
        let path = path.as_ref();
        let text = crate::io::read_text(path)?;
        Ok(crate::io::hexex::parse(&text, path)?)
    }

    /// Make a nearly seamless parametrization exactly seamless and aligned
    /// (paper Sec. 6), keeping its rotations, singularities and alignment:
    /// the result and what was done. Refused when the input's transitions
    /// are not consistent.
    pub fn sanitize(&self) -> Result<(Parametrization, SanitizeReport)> {
        Ok(sanitize(self)?)
    }
}
