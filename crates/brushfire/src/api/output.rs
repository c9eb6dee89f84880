//! Writing a complex: `.vtu` for ParaView, legacy `.vtk`, MEDIT `.mesh`,
//! and for a parametrization `.hexex` with the walls (MC3D's layout).

use std::io::Write;
use std::path::Path;

use super::run::{with_mesh, MeshComplex, MeshRef};
use super::Parametrization;
use super::Source;
use crate::error::{Error, InputError, InputErrorKind, Location, Result};
use crate::io::hexex::Numbers;
use crate::io::write::{write_atomic_with, write_scene, Format as SceneFormat, Scene};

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

fn unsupported(path: &Path, what: &str) -> Error {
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
/// ([`Format::of`]), replacing the file whole or not at all.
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
    let path = path.as_ref();
    let format = Format::of(path)?;
    check(complex, format, options, path)?;
    write_atomic_with(path, |out| fill(complex, format, options, out))
}

/// Write `bytes` to `path` as brushfire writes every output: to a
/// temporary file beside it, renamed into place, so that a failed write
/// never leaves half a file.
pub fn write_file(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    crate::io::write::write_atomic(path.as_ref(), bytes)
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
        crate::io::write::write_atomic(path.as_ref(), self.to_hexex(options).as_bytes())
    }
}
