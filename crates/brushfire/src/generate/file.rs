//! Refined layouts written as hex-mesh files (`.mesh`, `.vtk`), fast enough
//! for ten million hexes: the text is formatted in parallel chunks (in
//! order, so the bytes do not depend on the thread count) and written once.

use std::io::Write;
use std::path::Path;

use rayon::prelude::*;

use super::Layout;
use crate::error::{Error, InputError, InputErrorKind, Location, Result};
use crate::hex::RawHexMesh;

/// The most hexes a generated file may have: vertex and hex ids stay `u32`.
pub const MAX_GENERATED_HEXES: u64 = 1 << 30;

/// Elements formatted per parallel chunk.
const CHUNK: usize = 1 << 16;

/// The file formats [`Layout::write_refined`] writes, by extension.
pub const GENERATED_EXTENSIONS: &[&str] = &["mesh", "vtk"];

impl Layout {
    /// Write the layout refined `n` times to `path`, as MEDIT `.mesh` or
    /// legacy VTK `.vtk` by extension, atomically. Returns the hex count.
    ///
    /// ```no_run
    /// let bracket = brushfire::generate::bracket();
    /// let n = bracket.refinement_for(1_000_000);
    /// bracket.write_refined(n, std::path::Path::new("bracket-1m.mesh"))?;
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn write_refined(&self, n: u32, path: &Path) -> Result<u64> {
        let hexes = self.hexes.len() as u128 * u128::from(n).pow(3);
        if hexes > u128::from(MAX_GENERATED_HEXES) {
            return Err(Error::HexLimit {
                path: path.to_path_buf(),
                hexes,
                max_hexes: MAX_GENERATED_HEXES,
            });
        }
        let extension = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let write: fn(&RawHexMesh, &mut dyn Write) -> std::io::Result<()> =
            match extension.as_deref() {
                Some("mesh") => write_medit,
                Some("vtk") => write_vtk,
                other => {
                    return Err(InputError::new(
                        path,
                        Location::File,
                        InputErrorKind::Unsupported(format!(
                            "output extension {:?} (generated meshes: .mesh, .vtk)",
                            other.unwrap_or("")
                        )),
                    )
                    .into())
                }
            };
        let mesh = self.refine(n);
        crate::io::write::write_files(vec![(
            path,
            Box::new(|out: &mut dyn Write| write(&mesh, out)),
        )])?;
        Ok(mesh.hexes.len() as u64)
    }
}

/// Parse a hex-mesh file (`.mesh`, `.vtk`, `.ovm`) without building its
/// connectivity: (vertices, hexes). For the large-mesh benchmark's read
/// throughput.
#[doc(hidden)]
pub fn parse_only(path: &Path) -> Result<(usize, usize)> {
    let raw = crate::io::read_hex_mesh(path)?;
    Ok((raw.positions.len(), raw.hexes.len()))
}

/// Format `items` in parallel chunks with `line`, writing the chunks to
/// `out` in order.
fn write_chunked<T: Sync>(
    out: &mut dyn Write,
    items: &[T],
    line: impl Fn(&mut Vec<u8>, &T) + Sync,
) -> std::io::Result<()> {
    for group in items.chunks(CHUNK * rayon::current_num_threads().max(1)) {
        let texts: Vec<Vec<u8>> = group
            .par_chunks(CHUNK)
            .map(|chunk| {
                let mut text = Vec::with_capacity(chunk.len() * 48);
                for item in chunk {
                    line(&mut text, item);
                }
                text
            })
            .collect();
        for text in texts {
            out.write_all(&text)?;
        }
    }
    Ok(())
}

/// Append `value` in decimal.
fn push_int(text: &mut Vec<u8>, mut value: u64) {
    let mut digits = [0u8; 20];
    let mut at = digits.len();
    loop {
        at -= 1;
        digits[at] = b'0' + (value % 10) as u8;
        value /= 10;
        if value == 0 {
            break;
        }
    }
    text.extend_from_slice(&digits[at..]);
}

/// Append a point's three coordinates (shortest round-trip form), spaced.
fn push_point(text: &mut Vec<u8>, p: &[f64; 3]) {
    for (a, x) in p.iter().enumerate() {
        if a > 0 {
            text.push(b' ');
        }
        // Writing into a vector cannot fail.
        let _ = write!(text, "{x}");
    }
}

/// MEDIT text: vertices with reference 0, hexes 1-based with reference 0.
fn write_medit(mesh: &RawHexMesh, out: &mut dyn Write) -> std::io::Result<()> {
    write!(
        out,
        "MeshVersionFormatted 2\nDimension 3\nVertices\n{}\n",
        mesh.positions.len()
    )?;
    write_chunked(out, &mesh.positions, |text, p| {
        push_point(text, p);
        text.extend_from_slice(b" 0\n");
    })?;
    write!(out, "Hexahedra\n{}\n", mesh.hexes.len())?;
    write_chunked(out, &mesh.hexes, |text, h| {
        for &v in h {
            push_int(text, u64::from(v) + 1);
            text.push(b' ');
        }
        text.extend_from_slice(b"0\n");
    })?;
    out.write_all(b"End\n")
}

/// Legacy VTK 3.0 text: points, cells with their counts, type 12.
fn write_vtk(mesh: &RawHexMesh, out: &mut dyn Write) -> std::io::Result<()> {
    let name = mesh.path.display();
    write!(
        out,
        "# vtk DataFile Version 3.0\n{name}\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS {} double\n",
        mesh.positions.len()
    )?;
    write_chunked(out, &mesh.positions, |text, p| {
        push_point(text, p);
        text.push(b'\n');
    })?;
    writeln!(out, "CELLS {} {}", mesh.hexes.len(), mesh.hexes.len() * 9)?;
    write_chunked(out, &mesh.hexes, |text, h| {
        text.push(b'8');
        for &v in h {
            text.push(b' ');
            push_int(text, u64::from(v));
        }
        text.push(b'\n');
    })?;
    writeln!(out, "CELL_TYPES {}", mesh.hexes.len())?;
    write_chunked(out, &mesh.hexes, |text, _| text.extend_from_slice(b"12\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_files_read_back_as_the_refinement() {
        let dir = std::env::temp_dir().join(format!("brushfire-generate-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let layout = super::super::bracket();
        let raw = layout.refine(2);
        for ext in GENERATED_EXTENSIONS {
            let path = dir.join(format!("bracket.{ext}"));
            let hexes = layout.write_refined(2, &path).unwrap();
            assert_eq!(hexes as usize, raw.hexes.len());
            let back = crate::io::read_hex_mesh(&path).unwrap();
            assert_eq!(back.hexes, raw.hexes, "{ext}");
            assert_eq!(back.positions, raw.positions, "{ext}");
        }
        let e = layout
            .write_refined(2, &dir.join("bracket.vtu"))
            .unwrap_err();
        assert!(matches!(e, Error::Input(_)), "{e}");
        let e = layout
            .write_refined(1 << 12, &dir.join("b.mesh"))
            .unwrap_err();
        assert!(matches!(e, Error::HexLimit { .. }), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn refinement_for_is_nearest() {
        let cube = super::super::cube();
        assert_eq!(cube.refinement_for(0), 1);
        assert_eq!(cube.refinement_for(1_000_000), 100);
        assert_eq!(cube.refinement_for(1_030_300), 101);
    }
}
