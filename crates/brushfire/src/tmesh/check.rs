//! The T-mesh's checker: the refined complex is a cuboid complex whose cells
//! tile every block and meet consistently across walls.

use std::collections::BTreeSet;

use super::faces::Piece;
use super::rings::side_traces;
use super::sheets::{carry, crosses};
use super::{Conformity, TMesh};
use crate::exact::Rational;
use crate::frame::Dir;

/// The first problem with `t`, if any:
/// - every cut lies strictly inside its block, so every cell is a box of
///   positive size, and the cells' volumes add up to the blocks';
/// - every wall piece seen from one block is the same rectangle seen from
///   the block across;
/// - on every wall emanating from a singular arc, the cells on both sides
///   meet in the same lines inside the ring, and there are at least `L` of
///   them (no T-junction inside a ring);
/// - conforming: on every wall piece the cells of both sides meet in the
///   same lines (no T-junction anywhere).
pub(super) fn check(t: &TMesh) -> Result<(), String> {
    let mut volume = Rational::ZERO;
    let mut blocks = Rational::ZERO;
    for (b, dims) in t.dims.iter().enumerate() {
        for (i, (extent, cuts)) in dims.iter().zip(&t.cuts[b]).enumerate() {
            if let Some(x) = cuts.iter().find(|x| x.signum() <= 0 || *x >= extent) {
                return Err(format!(
                    "block {b}: cut {x} across axis {i} outside (0, {extent})"
                ));
            }
        }
        blocks = &blocks + &(&(&dims[0] * &dims[1]) * &dims[2]);
    }
    for cell in t.cells() {
        let k = cell.knots();
        if k.iter().any(|x| x.signum() <= 0) {
            return Err(format!("a cell of block {} is empty", cell.block));
        }
        volume = &volume + &(&(&k[0] * &k[1]) * &k[2]);
    }
    if volume != blocks {
        return Err(format!(
            "cells' volume {volume} differs from the blocks' {blocks}"
        ));
    }
    for (b, faces) in t.faces.pieces.iter().enumerate() {
        for (d, pieces) in faces.iter().enumerate() {
            for p in pieces {
                check_piece(t, b, Dir::from_index(d), p)?;
            }
        }
    }
    for w in &t.rings {
        let mut seen: Option<BTreeSet<Rational>> = None;
        for s in &w.sides {
            let traces = side_traces(&t.dims, &t.cuts, w, s);
            if traces.len() < t.layers as usize {
                return Err(format!(
                    "block {}: {} ring lines on a wall of arc {}, fewer than {}",
                    s.block,
                    traces.len(),
                    w.arc,
                    t.layers
                ));
            }
            if seen.as_ref().is_some_and(|x| *x != traces) {
                return Err(format!(
                    "block {}: a T-junction inside the ring of arc {}",
                    s.block, w.arc
                ));
            }
            seen = Some(traces);
        }
    }
    Ok(())
}

/// The piece across matches `p`, and, conforming, so do the cells' lines.
fn check_piece(t: &TMesh, b: usize, face: Dir, p: &Piece) -> Result<(), String> {
    let Some((other, map)) = &p.across else {
        return Ok(());
    };
    let [a, z] = [map.apply(&p.lo), map.apply(&p.hi)];
    let lo: [Rational; 3] = std::array::from_fn(|i| a[i].clone().min(z[i].clone()));
    let hi: [Rational; 3] = std::array::from_fn(|i| a[i].clone().max(z[i].clone()));
    let mirror = t.faces.pieces[*other]
        .iter()
        .flatten()
        .find(|q| q.wall == p.wall && q.lo == lo && q.hi == hi);
    let Some(mirror) = mirror else {
        return Err(format!(
            "block {b}: wall {} on face {} has no matching piece in block {other}",
            p.wall,
            face.name()
        ));
    };
    if t.conformity == Conformity::NonConforming {
        return Ok(());
    }
    for i in (0..3).filter(|&i| i != face.axis().index()) {
        let mine: BTreeSet<(usize, Rational)> = t.cuts[b][i]
            .iter()
            .filter(|x| crosses(p, i, x))
            .map(|x| carry(map, i, x))
            .collect();
        let j = map.apply_dir(Dir::from_index(2 * i)).axis().index();
        let theirs: BTreeSet<(usize, Rational)> = t.cuts[*other][j]
            .iter()
            .filter(|x| crosses(mirror, j, x))
            .map(|x| (j, x.clone()))
            .collect();
        if mine != theirs {
            return Err(format!(
                "block {b}: cells meet block {other}'s across wall {} in different lines (a T-junction in a conforming T-mesh)",
                p.wall
            ));
        }
    }
    Ok(())
}
