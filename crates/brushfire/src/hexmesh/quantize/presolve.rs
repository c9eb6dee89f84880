//! Presolve: merge arcs forced equal into classes, drop equalities that
//! became trivial, and split the rest into independent subproblems.
//!
//! An equality is kept as a sparse integer row `Σ c·ℓ = 0` over classes. A
//! row whose classes cancel (after merging) is dropped; a row `ℓ_a − ℓ_b = 0`
//! merges `a` and `b`, and every row touching either is normalized again.
//! This is a closure: the rows left have at least three classes or
//! coefficients other than ±1.

use super::integer::gcd_all;
use super::{Equality, QuantizeError};
use crate::exact::Rational;

/// A sparse integer row: `(variable, coefficient)` with distinct variables,
/// sorted, no zero coefficient, and the first coefficient positive.
pub(crate) type Row = Vec<(usize, i64)>;

/// Arcs forced equal: they share one variable.
#[derive(Clone, Debug)]
pub(crate) struct Class {
    /// Its arcs, ascending.
    pub arcs: Vec<usize>,
    /// Σ s·‖a‖ over its arcs: its term is `|arcs|·x² − 2·target_sum·x + const`.
    pub target_sum: Rational,
    /// The exact length shared by its arcs.
    pub length: Rational,
}

/// An independent piece of the problem: classes linked by rows.
#[derive(Clone, Debug)]
pub(crate) struct Subproblem {
    /// Its classes (indices into [`Presolved::classes`]), ascending.
    pub classes: Vec<usize>,
    /// Its rows over local class indices, sorted and without duplicates.
    pub rows: Vec<Row>,
}

/// The presolved problem.
#[derive(Clone, Debug)]
pub(crate) struct Presolved {
    /// The classes, numbered by their smallest arc.
    pub classes: Vec<Class>,
    /// The subproblems, numbered by their smallest class.
    pub subproblems: Vec<Subproblem>,
}

/// Union-find with path halving; the root of a union is the smaller index.
struct UnionFind(Vec<usize>);

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind((0..n).collect())
    }

    fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }

    /// Joins the sets of `a` and `b`; returns `(kept root, absorbed root)`.
    fn union(&mut self, a: usize, b: usize) -> Option<(usize, usize)> {
        let (a, b) = (self.find(a), self.find(b));
        if a == b {
            return None;
        }
        let (keep, gone) = (a.min(b), a.max(b));
        self.0[gone] = keep;
        Some((keep, gone))
    }
}

/// `row` with its variables mapped through `uf`, combined, zeros dropped,
/// divided by the coefficients' gcd and signed so the first is positive.
fn normalize(row: &[(usize, i64)], uf: &mut UnionFind) -> Result<Row, QuantizeError> {
    let mut out: Row = row.iter().map(|&(v, c)| (uf.find(v), c)).collect();
    out.sort_unstable();
    let mut merged: Row = Vec::with_capacity(out.len());
    for (v, c) in out {
        match merged.last_mut() {
            Some((w, d)) if *w == v => *d = d.checked_add(c).ok_or(QuantizeError::Overflow)?,
            _ => merged.push((v, c)),
        }
    }
    merged.retain(|&(_, c)| c != 0);
    let g = gcd_all(merged.iter().map(|&(_, c)| c));
    let sign = if merged.first().is_some_and(|&(_, c)| c < 0) {
        -1
    } else {
        1
    };
    merged.iter_mut().for_each(|(_, c)| *c = *c / g * sign);
    Ok(merged)
}

/// Presolves equalities over arcs with the given targets `s·‖a‖` and exact
/// lengths (which satisfy every equality: checked by the caller).
pub(crate) fn presolve(
    targets: &[Rational],
    lengths: &[Rational],
    equalities: &[Equality],
) -> Result<Presolved, QuantizeError> {
    let n = targets.len();
    let mut rows: Vec<Row> = equalities
        .iter()
        .map(|e| {
            let signed = e
                .lhs
                .iter()
                .map(|&a| (a, 1))
                .chain(e.rhs.iter().map(|&a| (a, -1)));
            signed.collect::<Row>()
        })
        .collect();
    let mut uf = UnionFind::new(n);
    let mut rows_of: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (r, row) in rows.iter().enumerate() {
        row.iter().for_each(|&(a, _)| rows_of[a].push(r));
    }
    let mut alive = vec![true; rows.len()];
    let mut queue: Vec<usize> = (0..rows.len()).rev().collect();
    while let Some(r) = queue.pop() {
        if !alive[r] {
            continue;
        }
        rows[r] = normalize(&rows[r], &mut uf)?;
        match rows[r].as_slice() {
            [] => alive[r] = false,
            [_] => return Err(QuantizeError::Internal("a row forces a length to zero")),
            &[(a, 1), (b, -1)] => {
                alive[r] = false;
                let (keep, gone) = uf
                    .union(a, b)
                    .ok_or(QuantizeError::Internal("a row merged twice"))?;
                let moved = std::mem::take(&mut rows_of[gone]);
                queue.extend(moved.iter().rev().copied().filter(|&q| alive[q]));
                queue.extend(rows_of[keep].iter().rev().copied().filter(|&q| alive[q]));
                rows_of[keep].extend(moved);
            }
            _ => {}
        }
    }

    // Classes, numbered by their smallest arc.
    let mut class_of_root = vec![usize::MAX; n];
    let mut classes: Vec<Class> = Vec::new();
    let mut class_of_arc = vec![0; n];
    for a in 0..n {
        let root = uf.find(a);
        if class_of_root[root] == usize::MAX {
            class_of_root[root] = classes.len();
            classes.push(Class {
                arcs: Vec::new(),
                target_sum: Rational::ZERO,
                length: lengths[a].clone(),
            });
        }
        let c = class_of_root[root];
        class_of_arc[a] = c;
        classes[c].arcs.push(a);
        classes[c].target_sum = &classes[c].target_sum + &targets[a];
    }
    let mut class_rows: Vec<Row> = rows
        .iter()
        .zip(&alive)
        .filter(|(_, &alive)| alive)
        .map(|(row, _)| {
            let mut mapped: Row = row.iter().map(|&(a, c)| (class_of_arc[a], c)).collect();
            mapped.sort_unstable();
            if mapped[0].1 < 0 {
                mapped.iter_mut().for_each(|(_, c)| *c = -*c);
            }
            mapped
        })
        .collect();
    class_rows.sort();
    class_rows.dedup();

    // Components of classes through rows, numbered by their smallest class.
    let mut components = UnionFind::new(classes.len());
    for row in &class_rows {
        row.windows(2).for_each(|p| {
            components.union(p[0].0, p[1].0);
        });
    }
    let mut subproblem_of_root = vec![usize::MAX; classes.len()];
    let mut subproblems: Vec<Subproblem> = Vec::new();
    let mut local = vec![0; classes.len()];
    for (c, local_index) in local.iter_mut().enumerate() {
        let root = components.find(c);
        if subproblem_of_root[root] == usize::MAX {
            subproblem_of_root[root] = subproblems.len();
            subproblems.push(Subproblem {
                classes: Vec::new(),
                rows: Vec::new(),
            });
        }
        let s = &mut subproblems[subproblem_of_root[root]];
        *local_index = s.classes.len();
        s.classes.push(c);
    }
    for row in class_rows {
        let s = subproblem_of_root[components.find(row[0].0)];
        let row = row.into_iter().map(|(c, k)| (local[c], k)).collect();
        subproblems[s].rows.push(row);
    }
    Ok(Presolved {
        classes,
        subproblems,
    })
}
