//! Writers for a complex over its cell mesh: `.vtu` (ParaView), legacy VTK
//! 3.0 and MEDIT `.mesh`. Files are written to a temporary name and renamed
//! into place, so a failed write never leaves half a file; several outputs
//! of one run are written all or none ([`write_files`]).

mod medit;
mod scene;
mod vtk;
mod vtu;

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::{Error, InputError, InputErrorKind, Location};

pub use scene::Scene;

/// Write `bytes` to `path` atomically (see [`write_files`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    write_files(&[(path, bytes)])
}

/// The file a write to `path` lands in: `path` with every symbolic link
/// followed (a link is written through, not replaced), or `path` itself.
fn through_links(path: &Path) -> PathBuf {
    let mut at = path.to_path_buf();
    // As many links as the system follows; a longer chain is left as it is.
    for _ in 0..40 {
        match std::fs::symlink_metadata(&at) {
            Ok(m) if m.file_type().is_symlink() => match std::fs::read_link(&at) {
                Ok(to) => {
                    at = match at.parent() {
                        Some(dir) if to.is_relative() => dir.join(to),
                        _ => to,
                    }
                }
                Err(_) => break,
            },
            _ => break,
        }
    }
    at
}

/// How a file is written: regular (and new) files to a temporary file
/// renamed into place, special files (devices, pipes) directly.
enum Staged {
    /// A temporary file holding the bytes, and where it goes.
    Rename { tmp: PathBuf, to: PathBuf },
    /// An existing special file, written when everything else is ready.
    Direct,
}

/// Write every `(path, bytes)` or none: each regular file goes to a
/// temporary file beside it first, and only when all of them (and every
/// special file) are written are they renamed into place, so that a failed
/// write leaves no file changed and no half file. Symbolic links are
/// written through (their target is replaced); devices and pipes are
/// written directly, never replaced.
pub fn write_files(files: &[(&Path, &[u8])]) -> Result<(), Error> {
    let mut staged: Vec<Staged> = Vec::with_capacity(files.len());
    let clean = |staged: &[Staged]| {
        for s in staged {
            if let Staged::Rename { tmp, .. } = s {
                let _ = std::fs::remove_file(tmp);
            }
        }
    };
    for &(path, bytes) in files {
        let to = through_links(path);
        let kind = std::fs::metadata(&to).map(|m| m.file_type());
        if kind.as_ref().is_ok_and(|k| k.is_dir()) {
            clean(&staged);
            return Err(Error::io(path, std::io::Error::other("is a folder")));
        }
        if kind.is_ok_and(|k| !k.is_file()) {
            staged.push(Staged::Direct);
            continue;
        }
        let name = to
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = to.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
        let written = std::fs::File::create(&tmp).and_then(|mut f| {
            f.write_all(bytes)?;
            f.sync_all()
        });
        staged.push(Staged::Rename { tmp, to });
        if let Err(e) = written {
            clean(&staged);
            return Err(Error::io(path, e));
        }
    }
    for (&(path, bytes), s) in files.iter().zip(&staged) {
        if let Staged::Direct = s {
            let written = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .and_then(|mut f| f.write_all(bytes).and_then(|()| f.flush()));
            if let Err(e) = written {
                clean(&staged);
                return Err(Error::io(path, e));
            }
        }
    }
    for (i, (&(path, _), s)) in files.iter().zip(&staged).enumerate() {
        if let Staged::Rename { tmp, to } = s {
            if let Err(e) = std::fs::rename(tmp, to) {
                clean(&staged[i..]);
                return Err(Error::io(path, e));
            }
        }
    }
    Ok(())
}

/// The output formats, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// VTK XML unstructured grid (`.vtu`).
    Vtu,
    /// Legacy VTK 3.0 ASCII (`.vtk`).
    Vtk,
    /// MEDIT ASCII (`.mesh`).
    Medit,
}

impl Format {
    /// The format named by `path`'s extension.
    pub fn of(path: &Path) -> Result<Format, Error> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("vtu") => Ok(Format::Vtu),
            Some("vtk") => Ok(Format::Vtk),
            Some("mesh") => Ok(Format::Medit),
            _ => Err(Error::Input(InputError::new(
                path,
                Location::File,
                InputErrorKind::Unsupported("output extension (use .vtu, .vtk or .mesh)".into()),
            ))),
        }
    }
}

/// Render `complex` over `mesh` in `format`.
pub fn render<M: CellMesh>(mesh: &M, complex: &Complex, format: Format) -> String {
    render_scene(&Scene::new(mesh, complex), format)
}

/// Render a scene in `format`.
pub fn render_scene(scene: &Scene, format: Format) -> String {
    match format {
        Format::Vtu => vtu::render(scene),
        Format::Vtk => vtk::render(scene),
        Format::Medit => medit::render(scene),
    }
}

/// Write `complex` over `mesh` to `path`, in the format its extension names.
pub fn write_complex<M: CellMesh>(mesh: &M, complex: &Complex, path: &Path) -> Result<(), Error> {
    let format = Format::of(path)?;
    write_atomic(path, render(mesh, complex, format).as_bytes())
}

/// Write `complex` over `mesh` to `path` exploded by `factor` (see
/// [`Scene::exploded`]), in the format its extension names.
pub fn write_exploded<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    factor: f64,
    path: &Path,
) -> Result<(), Error> {
    let format = Format::of(path)?;
    let scene = Scene::exploded(mesh, complex, factor);
    write_atomic(path, render_scene(&scene, format).as_bytes())
}
