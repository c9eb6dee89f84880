//! A hex mesh as a tet mesh with an exact integer-grid parametrization:
//! every hex becomes 24 tets through its face centres and its centre, with
//! the hex's own unit-cube chart. The walls of its complexes run along hex
//! faces, so the tet fire (paper Alg. 2) must find what the hex fire finds.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::Layout;
use crate::api::{write_file, Input, Parametrization, Source, WriteOptions};
use crate::cells::CellMesh;
use crate::error::{Error, Result};
use crate::exact::Rational;
use crate::hex::HexMesh;
use crate::ids::CellId;
use crate::io::hexex::RawParamMesh;
use crate::param::geom::{orientation, P3};
use crate::shapes::hex::{CORNER_PARAMS, HEX_FACES};

/// Tets per hex in [`tetrahedralize`]: four per face, each face's four
/// around its centre, coned to the hex's centre.
pub const TETS_PER_HEX: u64 = 24;

/// The most tets a generated parametrization may have: vertex and tet ids
/// stay `u32`.
pub const MAX_GENERATED_TETS: u64 = 1 << 30;

impl Layout {
    /// The refinement `n` whose 24-tet parametrization
    /// ([`Layout::parametrization`]) has the tet count nearest to `tets`.
    ///
    /// ```
    /// let bracket = brushfire::generate::bracket();
    /// let n = bracket.refinement_for_tets(1_000_000);
    /// let tets = 24 * bracket.hexes.len() as u64 * u64::from(n).pow(3);
    /// assert!((800_000..1_200_000).contains(&tets), "{tets}");
    /// ```
    pub fn refinement_for_tets(&self, tets: u64) -> u32 {
        self.refinement_for((tets + TETS_PER_HEX / 2) / TETS_PER_HEX)
    }

    /// Write the layout refined `n` times as its 24-tet parametrization
    /// ([`Layout::parametrization`]) to `path`, a `.hexex` file with exact
    /// parameters, atomically. Returns the tet count.
    ///
    /// ```no_run
    /// let bracket = brushfire::generate::bracket();
    /// let n = bracket.refinement_for_tets(100_000);
    /// bracket.write_parametrization(n, std::path::Path::new("bracket-100k.hexex"))?;
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn write_parametrization(&self, n: u32, path: &Path) -> Result<u64> {
        let hexes = self.hexes.len() as u128 * u128::from(n).pow(3);
        let tets = u128::from(TETS_PER_HEX) * hexes;
        if tets > u128::from(MAX_GENERATED_TETS) {
            return Err(Error::HexLimit {
                path: path.to_path_buf(),
                hexes,
                max_hexes: MAX_GENERATED_TETS / TETS_PER_HEX,
            });
        }
        let p = self.parametrization(n)?;
        write_file(path, p.to_hexex(&WriteOptions::default()).as_bytes())?;
        Ok(p.tets.len() as u64)
    }
}

/// The mean of some points.
fn mean<const N: usize>(points: [[f64; 3]; N]) -> [f64; 3] {
    std::array::from_fn(|i| points.iter().map(|p| p[i]).sum::<f64>() / N as f64)
}

/// The mean of some parameters, exactly.
fn mean_param<const N: usize>(points: [&P3; N]) -> P3 {
    let n = Rational::from_int(N as i64);
    std::array::from_fn(|i| &points.iter().map(|p| &p[i]).sum::<Rational>() / &n)
}

/// The 24-tet parametrization of a hex mesh input (`None` for a
/// parametrization): every hex split through its face centres and its
/// centre, with the hex's unit-cube chart, so that its complexes are the hex
/// mesh's.
///
/// ```
/// use brushfire::{generate, run, Input, Options, ReadOptions};
///
/// let hexes = generate::wedges(5, 1).input(1)?;
/// let tets = generate::tetrahedralize(&hexes).expect("a hex mesh");
/// let input = Input::from_parametrization(tets, &ReadOptions::default())?;
/// let (a, b) = (run(&hexes, &Options::default())?, run(&input, &Options::default())?);
/// assert_eq!(a.mc().complex().block_count(), b.mc().complex().block_count());
/// # Ok::<(), brushfire::Error>(())
/// ```
pub fn tetrahedralize(input: &Input) -> Option<Parametrization> {
    match input.source() {
        Source::Hex(mesh) => Some(tetrahedralize_mesh(mesh, PathBuf::from(input.name()))),
        Source::Param(_) => None,
    }
}

/// The 24-tet parametrized mesh of `mesh`, named `path`.
pub(crate) fn tetrahedralize_mesh(mesh: &HexMesh, path: PathBuf) -> RawParamMesh {
    let mut positions: Vec<[f64; 3]> = (0..mesh.vertex_count())
        .map(|v| mesh.position(crate::ids::VertexId::new(v)))
        .collect();
    let mut face_centre: HashMap<[u32; 4], u32> = HashMap::new();
    let mut tets = Vec::with_capacity(24 * mesh.cell_count());
    let mut params = Vec::with_capacity(24 * mesh.cell_count());
    for c in 0..mesh.cell_count() {
        let cell = CellId::new(c);
        let corners: Vec<u32> = mesh.cell_vertices(cell).iter().map(|v| v.0).collect();
        let corner_param: Vec<P3> = CORNER_PARAMS
            .iter()
            .map(|p| p.map(Rational::from_int))
            .collect();
        let at = |k: usize| positions[corners[k] as usize];
        let centre = positions.len() as u32;
        positions.push(mean(std::array::from_fn::<_, 8, _>(at)));
        let half = Rational::new(1, 2).expect("nonzero");
        let centre_param: P3 = [half.clone(), half.clone(), half];
        for face in HEX_FACES {
            let mut key = face.map(|k| corners[k]);
            key.sort_unstable();
            let fc = *face_centre.entry(key).or_insert_with(|| {
                positions.push(mean(face.map(|k| positions[corners[k] as usize])));
                (positions.len() - 1) as u32
            });
            let fc_param = mean_param(face.map(|k| &corner_param[k]));
            for i in 0..4 {
                let (a, b) = (face[i], face[(i + 1) % 4]);
                let mut tet = [corners[a], corners[b], fc, centre];
                let mut p = [
                    corner_param[a].clone(),
                    corner_param[b].clone(),
                    fc_param.clone(),
                    centre_param.clone(),
                ];
                if orientation(&p) < 0 {
                    tet.swap(0, 1);
                    p.swap(0, 1);
                }
                tets.push(tet);
                params.push(p);
            }
        }
    }
    RawParamMesh {
        path,
        positions,
        tets,
        params,
        tet_lines: Vec::new(),
        walls: None,
        features: None,
    }
}
