//! Writers for a complex over its cell mesh: `.vtu` (ParaView), legacy VTK
//! Writers for a complex over its cell mesh: `.vtu` (ParaView), legacy VTK
//! 3.0 and MEDIT `.mesh`, streamed from one flattened [`Scene`]. Files are
//! written to a temporary name and renamed into place, so a failed write
//! never leaves half a file; several outputs of one run are written all or
//! none ([`write_files`]).

mod medit;
mod scene;
mod vtk;
mod vtu;

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::Error;

pub use scene::Scene;

/// Write `bytes` to `path` atomically (see [`write_files`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    write_files(vec![(
        path,
        Box::new(|w: &mut dyn Write| w.write_all(bytes)),
    )])
}

/// What writes one output's content into a writer (called once).
pub type Fill<'a> = Box<dyn FnOnce(&mut dyn Write) -> std::io::Result<()> + 'a>;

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

/// Where one output goes: a temporary file renamed into place (regular
/// and new files), or the special file itself (devices, pipes), written
/// when every temporary file is ready.
enum Staged {
    /// A temporary file holding the content, and where it goes.
    Rename { tmp: PathBuf, to: PathBuf },
    /// An existing special file.
    Direct,
}

/// Fill `out` through a buffer, flushed.
fn fill_buffered(out: std::fs::File, fill: Fill<'_>) -> std::io::Result<std::fs::File> {
    let mut w = BufWriter::new(out);
    fill(&mut w)?;
    w.into_inner().map_err(|e| e.into_error())
}

/// Write every `(path, fill)` or none: each regular file is filled into a
/// temporary file beside it first, and only when all of them (and every
/// special file) are written are they renamed into place, so that a failed
/// write leaves no file changed and no half file. Symbolic links are
/// written through (their target is replaced); devices and pipes are
/// written directly, never replaced.
pub fn write_files(files: Vec<(&Path, Fill<'_>)>) -> Result<(), Error> {
    let mut staged: Vec<(&Path, Staged)> = Vec::with_capacity(files.len());
    let mut direct: Vec<(&Path, Fill<'_>)> = Vec::new();
    let clean = |staged: &[(&Path, Staged)]| {
        for (_, s) in staged {
            if let Staged::Rename { tmp, .. } = s {
                let _ = std::fs::remove_file(tmp);
            }
        }
    };
    for (path, fill) in files {
        let to = through_links(path);
        let kind = std::fs::metadata(&to).map(|m| m.file_type());
        if kind.as_ref().is_ok_and(|k| k.is_dir()) {
            clean(&staged);
            return Err(Error::io(path, std::io::Error::other("is a folder")));
        }
        if kind.is_ok_and(|k| !k.is_file()) {
            staged.push((path, Staged::Direct));
            direct.push((path, fill));
            continue;
        }
        let name = to
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = to.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
        let written = std::fs::File::create(&tmp)
            .and_then(|f| fill_buffered(f, fill))
            .and_then(|f| f.sync_all());
        staged.push((path, Staged::Rename { tmp, to }));
        if let Err(e) = written {
            clean(&staged);
            return Err(Error::io(path, e));
        }
    }
    for (path, fill) in direct {
        let written = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|f| fill_buffered(f, fill))
            .and_then(|mut f| f.flush());
        if let Err(e) = written {
            clean(&staged);
            return Err(Error::io(path, e));
        }
    }
    for (i, (path, s)) in staged.iter().enumerate() {
        if let Staged::Rename { tmp, to } = s {
            if let Err(e) = std::fs::rename(tmp, to) {
                clean(&staged[i..]);
                return Err(Error::io(path, e));
            }
        }
    }
    Ok(())
}

/// The formats a scene is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// VTK XML unstructured grid (`.vtu`).
    Vtu,
    /// Legacy VTK 3.0 ASCII (`.vtk`).
    Vtk,
    /// MEDIT ASCII (`.mesh`).
    Medit,
}

/// Write a scene in `format` to `out`.
pub fn write_scene(scene: &Scene, format: Format, out: &mut dyn Write) -> std::io::Result<()> {
    match format {
        Format::Vtu => vtu::write(scene, out),
        Format::Vtk => vtk::write(scene, out),
        Format::Medit => medit::write(scene, out),
    }
}
