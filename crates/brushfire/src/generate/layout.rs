//! Coarse block layouts refined into hex meshes.
//!
//! A [`Layout`] is a coarse hex mesh (a few big hexahedra glued along faces).
//! Refining it splits every coarse hex into n×n×n hexes with trilinear
//! positions. A fine vertex is identified by its trilinear weights over the
//! coarse vertices, so fine vertices on shared coarse faces and edges are
//! shared, whatever corner order each coarse hex uses.

use std::path::PathBuf;

use rustc_hash::FxHashMap;

use crate::api::{Input, Parametrization};
use crate::error::{InputError, Result};
use crate::hex::{HexMesh, RawHexMesh};
use crate::hexmesh::{BlockMesh, Expected};
use crate::shapes::hex::CORNER_PARAMS;

/// A coarse hex mesh to be refined.
#[derive(Clone, Debug, Default)]
pub struct Layout {
    /// A name for messages and file names.
    pub name: String,
    /// Coarse vertex positions.
    pub vertices: Vec<[f64; 3]>,
    /// Coarse hexes (VTK corner order) over `vertices`.
    pub hexes: Vec<[u32; 8]>,
}

/// The nonzero weights of a lattice point on a coarse hex's surface,
/// sorted, padded with `(u32::MAX, 0)`.
type SurfaceKey = [(u32, u32); 4];

/// Trilinear weights of corner `c` (VTK order) at lattice point (i, j, k) of n.
fn weight(c: usize, [i, j, k]: [u32; 3], n: u32) -> u32 {
    let f = |bit: i64, t: u32| if bit == 1 { t } else { n - t };
    let b = CORNER_PARAMS[c];
    f(b[0], i) * f(b[1], j) * f(b[2], k)
}

impl Layout {
    /// An empty layout called `name`.
    pub fn new(name: &str) -> Layout {
        Layout {
            name: name.to_string(),
            ..Layout::default()
        }
    }

    /// Add a coarse vertex; returns its index.
    pub fn vertex(&mut self, p: [f64; 3]) -> u32 {
        self.vertices.push(p);
        (self.vertices.len() - 1) as u32
    }

    /// Add a coarse hex over existing vertices (VTK order).
    pub fn hex(&mut self, corners: [u32; 8]) {
        self.hexes.push(corners);
    }

    /// The hexes of this layout refined `n` times along each axis.
    ///
    /// Fine vertices are numbered by first appearance, coarse hex by coarse
    /// hex in lattice order. Only lattice points on a coarse hex's surface
    /// can be shared; they are looked up by their (at most four) nonzero
    /// weights, interior points are new, so the work is linear.
    pub(crate) fn refine(&self, n: u32) -> RawHexMesh {
        assert!(n >= 1, "refinement must be at least 1");
        let mut index: FxHashMap<SurfaceKey, u32> = FxHashMap::default();
        let per_hex = (n as usize).pow(3);
        let mut positions = Vec::with_capacity(self.hexes.len() * per_hex + 1);
        let mut hexes = Vec::with_capacity(self.hexes.len() * per_hex);
        let total = f64::from(n).powi(3);
        let side = n + 1;
        let mut lattice = vec![0u32; (side as usize).pow(3)];
        let at = |i: u32, j: u32, k: u32| (i + side * (j + side * k)) as usize;
        for coarse in &self.hexes {
            for k in 0..=n {
                for j in 0..=n {
                    for i in 0..=n {
                        let mut key = [(u32::MAX, 0u32); 8];
                        let mut len = 0;
                        for (c, &v) in coarse.iter().enumerate() {
                            let w = weight(c, [i, j, k], n);
                            if w > 0 {
                                key[len] = (v, w);
                                len += 1;
                            }
                        }
                        let key = &mut key[..len];
                        key.sort_unstable();
                        let position = |key: &[(u32, u32)]| {
                            let mut p = [0.0; 3];
                            for &(v, w) in key {
                                for (a, x) in p.iter_mut().enumerate() {
                                    *x += self.vertices[v as usize][a] * f64::from(w) / total;
                                }
                            }
                            p
                        };
                        let on_surface = [i, j, k].iter().any(|&t| t == 0 || t == n);
                        let id = if on_surface {
                            let mut surface = [(u32::MAX, 0u32); 4];
                            surface[..len].copy_from_slice(key);
                            *index.entry(surface).or_insert_with(|| {
                                positions.push(position(key));
                                (positions.len() - 1) as u32
                            })
                        } else {
                            positions.push(position(key));
                            (positions.len() - 1) as u32
                        };
                        lattice[at(i, j, k)] = id;
                    }
                }
            }
            for k in 0..n {
                for j in 0..n {
                    for i in 0..n {
                        hexes.push([
                            lattice[at(i, j, k)],
                            lattice[at(i + 1, j, k)],
                            lattice[at(i + 1, j + 1, k)],
                            lattice[at(i, j + 1, k)],
                            lattice[at(i, j, k + 1)],
                            lattice[at(i + 1, j, k + 1)],
                            lattice[at(i + 1, j + 1, k + 1)],
                            lattice[at(i, j + 1, k + 1)],
                        ]);
                    }
                }
            }
        }
        RawHexMesh {
            path: PathBuf::from(format!("<generated {}>", self.name)),
            positions,
            hexes,
            notes: Vec::new(),
        }
    }

    /// The refinement `n` whose n×n×n split of every coarse hex gives the
    /// hex count nearest to `cells` (at least 1).
    ///
    /// ```
    /// let bracket = brushfire::generate::bracket();
    /// let n = bracket.refinement_for(1_000_000);
    /// let hexes = bracket.hexes.len() as u64 * u64::from(n).pow(3);
    /// assert!((900_000..1_100_000).contains(&hexes), "{hexes}");
    /// ```
    pub fn refinement_for(&self, cells: u64) -> u32 {
        let coarse = self.hexes.len().max(1) as u64;
        let count = |n: u64| coarse.saturating_mul(n.saturating_pow(3));
        let mut n = ((cells as f64 / coarse as f64).cbrt().floor() as u64).max(1);
        if cells.abs_diff(count(n + 1)) < cells.abs_diff(count(n)) {
            n += 1;
        }
        n.min(u64::from(u32::MAX)) as u32
    }

    /// The layout refined `n` times as a block mesh, each coarse hex a block
    /// (the refinement lists each coarse hex's hexes in grid order, corners
    /// along its axes), the vertices of singular edges marked; with what its
    /// checks expect.
    #[doc(hidden)]
    pub fn block_mesh(&self, n: u32) -> Result<(BlockMesh, Expected), InputError> {
        let raw = self.refine(n);
        let per_block = (n * n * n) as usize;
        let hexes = raw.hexes.len();
        let mut m = BlockMesh {
            hex_block: (0..hexes).map(|h| (h / per_block) as u32).collect(),
            hex_grid: (0..hexes)
                .map(|h| {
                    let i = (h % per_block) as u32;
                    [i % n, (i / n) % n, i / (n * n)]
                })
                .collect(),
            vertex_singular: vec![false; raw.positions.len()],
            positions: raw.positions,
            hexes: raw.hexes,
        };
        let expected = Expected::of_hexes(&m)?;
        for ([a, b], _) in &expected.singular_edges {
            m.vertex_singular[*a as usize] = true;
            m.vertex_singular[*b as usize] = true;
        }
        Ok((m, expected))
    }

    /// The refined hex mesh with its connectivity.
    pub(crate) fn hex_mesh(&self, n: u32) -> Result<HexMesh, InputError> {
        HexMesh::build(self.refine(n))
    }

    /// The layout refined `n` times along each axis, as an input.
    ///
    /// ```
    /// let input = brushfire::generate::bracket().input(2)?;
    /// assert!(!input.is_parametrization());
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn input(&self, n: u32) -> Result<Input> {
        Input::generated(self.refine(n), &self.name)
    }

    /// The layout refined `n` times, each hex split into 24 tets with the
    /// hex's unit-cube chart: an exactly seamless integer-grid
    /// parametrization with the same complexes.
    pub fn parametrization(&self, n: u32) -> Result<Parametrization> {
        let mesh = self.hex_mesh(n)?;
        Ok(super::tets::tetrahedralize_mesh(
            &mesh,
            PathBuf::from(format!("<generated {}>", self.name)),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_faces_share_vertices_whatever_the_corner_order() {
        // Two unit cubes side by side; the second lists its corners rotated
        // by a quarter turn about the shared face's normal.
        let mut l = Layout::new("pair");
        let p: Vec<u32> = (0..12)
            .map(|i| l.vertex([(i % 3) as f64, ((i / 3) % 2) as f64, (i / 6) as f64]))
            .collect();
        let v = |x: usize, y: usize, z: usize| p[x + 3 * y + 6 * z];
        l.hex([
            v(0, 0, 0),
            v(1, 0, 0),
            v(1, 1, 0),
            v(0, 1, 0),
            v(0, 0, 1),
            v(1, 0, 1),
            v(1, 1, 1),
            v(0, 1, 1),
        ]);
        l.hex([
            v(1, 1, 0),
            v(1, 0, 0),
            v(2, 0, 0),
            v(2, 1, 0),
            v(1, 1, 1),
            v(1, 0, 1),
            v(2, 0, 1),
            v(2, 1, 1),
        ]);
        let raw = l.refine(3);
        assert_eq!(raw.hexes.len(), 54);
        assert_eq!(raw.positions.len(), 7 * 4 * 4);
    }
}
