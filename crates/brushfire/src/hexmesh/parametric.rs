//! The parametric checks of a quantized complex and the hexes made from it
//! (APPLICATIONS §1.9): P1, every segment at least 1 long and Eq. 3 on
//! every tile; P3, the hex and vertex counts equal their formulas and every
//! vertex is a corner of some hex. (P2, the meta-tets' orientation, and the
//! closing of lengths around every block face are checked where σ is built.)

use std::fmt;

use super::extract::Extracted;
use super::layout::{Layout, Owner};
use super::sigma::BlockSigma;
use crate::complex::Complex;

/// A broken parametric property.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ParametricViolation {
    /// P1: a segment quantized to less than 1.
    ShortSegment {
        /// The segment.
        segment: usize,
        /// Its length.
        length: u64,
    },
    /// P1: Eq. 3 fails on a tile: opposite sides differ.
    UnequalSides {
        /// The wall the tile lies on.
        wall: usize,
        /// The two sums.
        sums: [u64; 2],
    },
    /// P3: the hex count differs from Σ_b L_u·L_v·L_w.
    HexCount {
        /// The formula's count.
        expected: u64,
        /// The extracted count.
        found: u64,
    },
    /// P3: the vertex count differs from its formula.
    VertexCount {
        /// The formula's count.
        expected: u64,
        /// The extracted count.
        found: u64,
    },
    /// P3: a vertex is no corner of any hex.
    UnusedVertex {
        /// The vertex.
        vertex: u32,
    },
}

impl fmt::Display for ParametricViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::ShortSegment { segment, length } => {
                write!(f, "P1: segment {segment} is quantized to {length}")
            }
            Self::UnequalSides { wall, sums } => write!(
                f,
                "P1: a tile of wall w{wall} has opposite sides of {} and {}",
                sums[0], sums[1]
            ),
            Self::HexCount { expected, found } => {
                write!(
                    f,
                    "P3: {found} hexes where the blocks' sizes make {expected}"
                )
            }
            Self::VertexCount { expected, found } => write!(
                f,
                "P3: {found} vertices where nodes, arcs, walls and blocks make {expected}"
            ),
            Self::UnusedVertex { vertex } => write!(f, "P3: vertex {vertex} is no hex corner"),
        }
    }
}

/// P1 on the quantized lengths of `layout`'s segments.
pub(crate) fn check_lengths(layout: &Layout, lengths: &[u64]) -> Result<(), ParametricViolation> {
    if let Some(s) = lengths.iter().position(|&l| l < 1) {
        return Err(ParametricViolation::ShortSegment {
            segment: s,
            length: lengths[s],
        });
    }
    let sum = |ids: &[usize]| ids.iter().map(|&s| lengths[s]).sum::<u64>();
    for t in layout.block_tiles.iter().flatten() {
        let mut sides: [u64; 4] = [0; 4];
        let axes = t.plane_axes();
        for e in &t.edges {
            let k = if e.from[axes[1]] == e.to[axes[1]] {
                if e.to[axes[0]] > e.from[axes[0]] {
                    0
                } else {
                    2
                }
            } else if e.to[axes[1]] > e.from[axes[1]] {
                1
            } else {
                3
            };
            sides[k] += sum(&[e.segment]);
        }
        for pair in [[sides[0], sides[2]], [sides[1], sides[3]]] {
            if pair[0] != pair[1] {
                return Err(ParametricViolation::UnequalSides {
                    wall: t.wall.index(),
                    sums: pair,
                });
            }
        }
    }
    Ok(())
}

/// P3: the counts of `out` against the formulas over the complex's elements.
pub(crate) fn check_counts(
    complex: &Complex,
    layout: &Layout,
    sigmas: &[BlockSigma],
    lengths: &[u64],
    out: &Extracted,
) -> Result<(), ParametricViolation> {
    let size = |s: &BlockSigma| s.size.map(|l| l as u64);
    let hexes: u64 = sigmas.iter().map(|s| size(s).iter().product::<u64>()).sum();
    if hexes != out.hexes.len() as u64 {
        return Err(ParametricViolation::HexCount {
            expected: hexes,
            found: out.hexes.len() as u64,
        });
    }
    let arcs: u64 = layout
        .arc_segments
        .iter()
        .map(|segments| segments.iter().map(|&s| lengths[s]).sum::<u64>() - 1)
        .sum();
    let mut walls = 0u64;
    for (b, sigma) in sigmas.iter().enumerate() {
        for fan in sigma.faces.iter().flatten() {
            let tile = &layout.block_tiles[b][fan.tile];
            if tile.side != 0 {
                continue;
            }
            let [i, j] = tile.plane_axes();
            let inner = |k: usize| (fan.qhi[k] - fan.qlo[k]) as u64 - 1;
            walls += inner(i) * inner(j);
        }
    }
    let cuts: u64 = layout
        .segments
        .iter()
        .enumerate()
        .filter(|(_, s)| matches!(s.owner, Owner::Cut(_)))
        .map(|(k, _)| lengths[k] - 1)
        .sum();
    let blocks: u64 = sigmas
        .iter()
        .map(|s| size(s).iter().map(|l| l - 1).product::<u64>())
        .sum();
    let vertices = complex.nodes.len() as u64 + arcs + walls + cuts + blocks;
    if vertices != out.positions.len() as u64 {
        return Err(ParametricViolation::VertexCount {
            expected: vertices,
            found: out.positions.len() as u64,
        });
    }
    let mut used = vec![false; out.positions.len()];
    for h in &out.hexes {
        for &v in h {
            used[v as usize] = true;
        }
    }
    if let Some(v) = used.iter().position(|&u| !u) {
        return Err(ParametricViolation::UnusedVertex { vertex: v as u32 });
    }
    Ok(())
}
