//! Writing a complex: `.vtu` for ParaView, legacy `.vtk`, MEDIT `.mesh`,
//! and for a parametrization `.hexex` with the walls (MC3D's layout).

use std::io::Write;
use std::path::{Path, PathBuf};

use super::run::{with_mesh, MeshComplex, MeshRef};
use super::Parametrization;
use super::Source;
use crate::error::{Error, InputError, InputErrorKind, Location, Result};
use crate::io::hexex::Numbers;
use crate::io::write::{write_files, write_scene, Fill, Format as SceneFormat, Scene};

/// An output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// VTK XML unstructured grid (`.vtu`), for ParaView.
    Vtu,
    /// Legacy VTK 3.0 ASCII (`.vtk`).
    Vtk,
    /// MEDIT ASCII (`.mesh`).
    Medit,
    /// A parametrization's refined tet mesh with the complex's wall
    /// triangles and their fire distances (`.hexex`, as MC3D writes it).
    Hexex,
}

impl Format {
    /// The format `path`'s extension names.
    ///
    /// ```
    /// use brushfire::Format;
    ///
    /// assert_eq!(Format::of("part.vtu")?, Format::Vtu);
    /// assert!(Format::of("part.txt").is_err());
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn of(path: impl AsRef<Path>) -> Result<Format> {
        let path = path.as_ref();
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("vtu") => Ok(Format::Vtu),
            Some("vtk") => Ok(Format::Vtk),
            Some("mesh") => Ok(Format::Medit),
            Some("hexex") => Ok(Format::Hexex),
            _ => Err(unsupported(
                path,
                "output extension (use .vtu, .vtk or .mesh, or .hexex for a parametrization)",
            )),
        }
    }
}

pub(super) fn unsupported(path: &Path, what: &str) -> Error {
    InputError::new(
        path,
        Location::File,
        InputErrorKind::Unsupported(what.into()),
    )
    .into()
}

/// How to write.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WriteOptions {
    /// An exploded view (`.vtu`, `.vtk`, `.mesh`): each block moved by this
    /// factor times the vector from the model's centre to its own.
    pub explode: Option<f64>,
    /// `.hexex`: parameters as the nearest doubles (each written as its
    /// exact decimal expansion) instead of exact rationals.
    pub float: bool,
}

/// Write `complex` to `path` in the format its extension names
/// ([`Format::of`]), replacing the file whole or not at all (see
/// [`Outputs`]).
///
/// Every cell carries its block id and block dimensions, every wall facet
/// its wall id, fire distance and singularity flag, every arc edge its arc.
///
/// ```
/// use brushfire::{run, write, Input, Options, ReadOptions, WriteOptions};
///
/// let input = Input::read(
///     concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex"),
///     &ReadOptions::default(),
/// )?;
/// let complexes = run(&input, &Options::default())?;
/// let out = std::env::temp_dir().join("brushfire-doc-wedges-mc.vtu");
/// write(&complexes.mc(), &out, &WriteOptions::default())?;
/// let text = std::fs::read_to_string(&out)?;
/// assert!(text.contains("<VTKFile type=\"UnstructuredGrid\""));
/// # std::fs::remove_file(&out)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write(
    complex: &MeshComplex<'_>,
    path: impl AsRef<Path>,
    options: &WriteOptions,
) -> Result<()> {
    let mut outputs = Outputs::new();
    outputs.complex(*complex, path, options)?;
    outputs.write()
}

/// Write `bytes` to `path` as brushfire writes every output (see
/// [`Outputs`]).
pub fn write_file(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    let mut outputs = Outputs::new();
    outputs.bytes(path, bytes);
    outputs.write()
}

/// Several outputs of one run, written all or none: each regular file to a
/// temporary file beside it, all renamed into place only once every one is
/// written, so that a failed write leaves no file changed and no half file.
/// A symbolic link is written through (its target is replaced); a device
/// or pipe is written directly, never replaced.
///
/// ```
/// use brushfire::{generate, run, Options, Outputs, WriteOptions};
///
/// let complexes = run(&generate::staircase().input(2)?, &Options::default())?;
/// let dir = std::env::temp_dir();
/// let (mesh, json) = (dir.join("brushfire-doc-stairs.vtk"), dir.join("brushfire-doc-stairs.json"));
/// let mut outputs = Outputs::new();
/// outputs.complex(complexes.mc(), &mesh, &WriteOptions::default())?;
/// outputs.bytes(&json, complexes.statistics().to_json());
/// outputs.write()?;
/// assert!(std::fs::read_to_string(&mesh)?.starts_with("# vtk DataFile"));
/// # std::fs::remove_file(&mesh)?;
/// # std::fs::remove_file(&json)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Default)]
pub struct Outputs<'a> {
    files: Vec<(PathBuf, Fill<'a>)>,
}

impl<'a> Outputs<'a> {
    /// No outputs yet.
    pub fn new() -> Outputs<'a> {
        Outputs::default()
    }

    /// Add `complex`, to be written to `path` as [`write()`] writes it. What
    /// the format cannot hold is refused here, before anything is written.
    pub fn complex(
        &mut self,
        complex: MeshComplex<'a>,
        path: impl AsRef<Path>,
        options: &WriteOptions,
    ) -> Result<&mut Outputs<'a>> {
        let path = path.as_ref();
        let format = Format::of(path)?;
        check(&complex, format, options, path)?;
        let options = *options;
        let fill = move |out: &mut dyn Write| fill(&complex, format, &options, out);
        self.files.push((path.to_path_buf(), Box::new(fill)));
        Ok(self)
    }

    /// Add `bytes`, to be written to `path`.
    pub fn bytes(&mut self, path: impl AsRef<Path>, bytes: impl Into<Vec<u8>>) -> &mut Outputs<'a> {
        let bytes = bytes.into();
        let fill = move |out: &mut dyn Write| out.write_all(&bytes);
        self.files
            .push((path.as_ref().to_path_buf(), Box::new(fill)));
        self
    }

    /// Add a file `fill` writes.
    pub(super) fn push(&mut self, path: &Path, fill: Fill<'a>) -> &mut Outputs<'a> {
        self.files.push((path.to_path_buf(), fill));
        self
    }

    /// Write every output, or none.
    pub fn write(self) -> Result<()> {
        let (paths, fills): (Vec<PathBuf>, Vec<Fill<'a>>) = self.files.into_iter().unzip();
        write_files(paths.iter().map(PathBuf::as_path).zip(fills).collect())
    }
}

/// Write `complex` in `format` to any writer (see [`write()`]).
pub fn write_to(
    complex: &MeshComplex<'_>,
    format: Format,
    options: &WriteOptions,
    out: &mut dyn Write,
) -> Result<()> {
    let name = Path::new(complex.input().name());
    check(complex, format, options, name)?;
    fill(complex, format, options, out).map_err(|e| Error::io(name, e))
}

/// Refuse what `format` cannot hold.
fn check(
    complex: &MeshComplex<'_>,
    format: Format,
    options: &WriteOptions,
    path: &Path,
) -> Result<()> {
    if format != Format::Hexex {
        return Ok(());
    }
    if options.explode.is_some() {
        return Err(unsupported(
            path,
            "an exploded view in .hexex (use .vtu, .vtk or .mesh)",
        ));
    }
    if !complex.input().is_parametrization() {
        return Err(unsupported(
            path,
            ".hexex output of a hex mesh (use .vtu, .vtk or .mesh)",
        ));
    }
    Ok(())
}

fn fill(
    complex: &MeshComplex<'_>,
    format: Format,
    options: &WriteOptions,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let scene_format = match format {
        Format::Vtu => SceneFormat::Vtu,
        Format::Vtk => SceneFormat::Vtk,
        Format::Medit => SceneFormat::Medit,
        Format::Hexex => {
            let (MeshRef::Tet(mesh), Source::Param(input)) =
                (complex.mesh(), complex.input().source())
            else {
                return Err(std::io::Error::other("not a parametrization"));
            };
            let numbers = if options.float {
                Numbers::Float
            } else {
                Numbers::Exact
            };
            let text = crate::param::output::hexex_text(mesh, complex.complex(), input, numbers);
            return out.write_all(text.as_bytes());
        }
    };
    let scene = with_mesh!(complex.mesh(), m => match options.explode {
        Some(f) => Scene::exploded(m, complex.complex(), f),
        None => Scene::new(m, complex.complex()),
    });
    write_scene(&scene, scene_format, out)
}

impl Parametrization {
    /// The `.hexex` text: exact rationals, or with
    /// [`WriteOptions::float`] the nearest doubles (each written as its
    /// exact decimal expansion).
    pub fn to_hexex(&self, options: &WriteOptions) -> String {
        self.render(if options.float {
            Numbers::Float
        } else {
            Numbers::Exact
        })
    }

    /// Write [`Parametrization::to_hexex`] to `path` (replacing it whole or
    /// not at all).
    pub fn write(&self, path: impl AsRef<Path>, options: &WriteOptions) -> Result<()> {
        write_file(path, self.to_hexex(options).as_bytes())
    }
}
