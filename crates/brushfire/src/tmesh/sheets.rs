//! Conforming refinement: every cut goes on into the block across each wall
//! piece its trace crosses, with its offset carried through the transition,
//! until it reaches the boundary or closes on itself (a sheet insertion).

use super::faces::{Faces, Piece};
use super::rings::Cuts;
use crate::error::Error;
use crate::exact::Rational;
use crate::frame::{Dir, Transition};

/// The plane `x_axis = value` of one block's chart in the chart `map`
/// leads to: its axis and value there.
pub(super) fn carry(map: &Transition, axis: usize, value: &Rational) -> (usize, Rational) {
    let to = map.apply_dir(Dir::from_index(2 * axis)).axis().index();
    let mut point: [Rational; 3] = std::array::from_fn(|_| Rational::ZERO);
    point[axis] = value.clone();
    (to, map.apply_coordinate(&point, to))
}

/// True when the plane `x_axis = value` crosses `piece` strictly inside.
pub(super) fn crosses(piece: &Piece, axis: usize, value: &Rational) -> bool {
    piece.lo[axis] < *value && *value < piece.hi[axis]
}

/// Propagate every cut of `cuts` as a sheet. More than `max_cuts` cuts in
/// all is a limit error (cells are at least cuts + 1).
pub(super) fn propagate(faces: &Faces, cuts: &mut Cuts, max_cuts: usize) -> Result<(), Error> {
    let mut queue: Vec<(usize, usize, Rational)> = Vec::new();
    for (b, axes) in cuts.iter().enumerate() {
        for (i, set) in axes.iter().enumerate() {
            queue.extend(set.iter().map(|x| (b, i, x.clone())));
        }
    }
    let mut total = queue.len();
    while let Some((b, i, x)) = queue.pop() {
        for (d, pieces) in faces.pieces[b].iter().enumerate() {
            if Dir::from_index(d).axis().index() == i {
                continue;
            }
            for p in pieces {
                let Some((other, map)) = &p.across else {
                    continue;
                };
                if !crosses(p, i, &x) {
                    continue;
                }
                let (j, y) = carry(map, i, &x);
                if cuts[*other][j].insert(y.clone()) {
                    total += 1;
                    if total > max_cuts {
                        return Err(super::too_many(total as u64 + 1, max_cuts as u64));
                    }
                    queue.push((*other, j, y));
                }
            }
        }
    }
    Ok(())
}
