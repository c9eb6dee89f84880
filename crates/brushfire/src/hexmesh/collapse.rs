//! Where a quantization is too short for a mesh: lengths of 1 are valid
//! for the map (every block and wall keeps its extent) but can glue hexes
//! that are not neighbours. Three shapes do it: a closed arc of fewer than
//! three hex edges, two arcs between the same two nodes both one edge long
//! (two hex edges with the same ends), and two blocks meeting across both
//! of one's opposite faces (the halves of a cut torus), or a block meeting
//! itself so, with too few hexes around the ring (two hexes on the same
//! eight vertices). Each is repaired by cutting an arc into pieces, which
//! makes it quantize to at least that many; the caller quantizes again.

use std::collections::HashMap;

use super::layout::Sides;
use super::sigma::BlockSigma;
use crate::complex::Complex;
use crate::frame::{Axis, Dir};
use crate::ids::NodeId;

/// Arcs to cut, with the number of pieces each needs, so that `lengths`
/// (per arc) no longer collapse hexes; empty when they do not.
pub(crate) fn too_short(
    complex: &Complex,
    sides: &Sides,
    arc_lengths: &[u64],
    sigmas: &[BlockSigma],
) -> Vec<(usize, u32)> {
    let mut out = Vec::new();
    let mut between: HashMap<[NodeId; 2], Vec<usize>> = HashMap::new();
    for (a, arc) in complex.arcs.iter().enumerate() {
        let [n, m] = arc.nodes;
        if n == m {
            if arc_lengths[a] < 3 {
                out.push((a, 3));
            }
        } else if arc_lengths[a] == 1 {
            between.entry([n.min(m), n.max(m)]).or_default().push(a);
        }
    }
    let mut groups: Vec<Vec<usize>> = between.into_values().filter(|g| g.len() > 1).collect();
    groups.sort();
    for mut unit in groups {
        // All but the shortest (then the lowest id) take two hex edges.
        unit.sort_by(|&a, &b| {
            sides.arc_length[a]
                .cmp(&sides.arc_length[b])
                .then(a.cmp(&b))
        });
        out.extend(unit[1..].iter().map(|&a| (a, 2)));
    }
    out.extend(rings(complex, sides, sigmas));
    out
}

/// Rings of one or two blocks with too few hexes around them, each with
/// the arc to cut and into how many pieces.
fn rings(complex: &Complex, sides: &Sides, sigmas: &[BlockSigma]) -> Vec<(usize, u32)> {
    // Per block and face, the blocks across it.
    let mut across: Vec<[Vec<usize>; 6]> = vec![Default::default(); complex.blocks.len()];
    for w in &complex.walls {
        if let [Some(x), Some(y)] = w.sides {
            across[x.block.index()][x.face.index()].push(y.block.index());
            across[y.block.index()][y.face.index()].push(x.block.index());
        }
    }
    // (block, the block across both its faces on an axis, that axis)
    let mut rings: Vec<(usize, usize, usize)> = Vec::new();
    for (b, faces) in across.iter().enumerate() {
        for axis in Axis::ALL {
            let [pos, neg] = [true, false].map(|p| &faces[Dir::new(axis, p).index()]);
            if let Some(&c) = pos.iter().find(|c| neg.contains(c)) {
                rings.push((b, c, axis.index()));
            }
        }
    }
    let mut out = Vec::new();
    let mut done: Vec<[usize; 2]> = Vec::new();
    for &(b, c, _) in &rings {
        let pair = [b.min(c), b.max(c)];
        if done.contains(&pair) {
            continue;
        }
        done.push(pair);
        let mine: Vec<&(usize, usize, usize)> = rings
            .iter()
            .filter(|r| [r.0.min(r.1), r.0.max(r.1)] == pair)
            .collect();
        // Hexes around the ring: one block's, or the sum of two blocks'.
        let around: i64 = if b == c {
            sigmas[b].size[mine[0].2]
        } else {
            [b, c]
                .iter()
                .map(|&x| {
                    mine.iter()
                        .find(|r| r.0 == x)
                        .map_or(1, |r| sigmas[x].size[r.2])
                })
                .sum()
        };
        if around >= 3 {
            continue;
        }
        // Lengthen the block longer along the ring (then the lower id).
        let &&(block, _, axis) = mine
            .iter()
            .max_by(|x, y| {
                let key = |r: &(usize, usize, usize)| {
                    (&complex.blocks[r.0].dims[r.2], std::cmp::Reverse(r.0))
                };
                key(x).cmp(&key(y))
            })
            .expect("the pair has a ring");
        if let Some(a) = sides.longest_arc(block, axis) {
            let need = 3 - around + sigmas[block].size[axis];
            out.push((a.index(), need as u32));
        }
    }
    out
}
