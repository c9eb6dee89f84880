//! Coarse block layouts refined into hex meshes.
//!
//! A [`Layout`] is a coarse hex mesh (a few big hexahedra glued along faces).
//! Refining it splits every coarse hex into n×n×n hexes with trilinear
//! positions. A fine vertex is identified by its trilinear weights over the
//! coarse vertices, so fine vertices on shared coarse faces and edges are
//! shared, whatever corner order each coarse hex uses.

use std::collections::HashMap;
use std::path::PathBuf;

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
    pub(crate) fn refine(&self, n: u32) -> RawHexMesh {
        assert!(n >= 1, "refinement must be at least 1");
        let mut index: HashMap<Vec<(u32, u32)>, u32> = HashMap::new();
        let mut positions = Vec::new();
        let mut hexes = Vec::with_capacity(self.hexes.len() * (n * n * n) as usize);
        let total = (n * n * n) as f64;
        for coarse in &self.hexes {
            let mut lattice = vec![0u32; ((n + 1) * (n + 1) * (n + 1)) as usize];
            let at = |i: u32, j: u32, k: u32| (i + (n + 1) * (j + (n + 1) * k)) as usize;
            for k in 0..=n {
                for j in 0..=n {
                    for i in 0..=n {
                        let mut key: Vec<(u32, u32)> = (0..8)
                            .map(|c| (coarse[c], weight(c, [i, j, k], n)))
                            .filter(|&(_, w)| w > 0)
                            .collect();
                        key.sort_unstable();
                        let id = *index.entry(key).or_insert_with_key(|key| {
                            let mut p = [0.0; 3];
                            for &(v, w) in key {
                                for (a, x) in p.iter_mut().enumerate() {
                                    *x += self.vertices[v as usize][a] * w as f64 / total;
                                }
                            }
                            positions.push(p);
                            (positions.len() - 1) as u32
                        });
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
