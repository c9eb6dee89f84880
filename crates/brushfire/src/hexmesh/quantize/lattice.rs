//! The integer solutions of a subproblem's rows, `{x ∈ ℤⁿ : A·x = 0}`, as
//! `x = N·z` for free integer `z` (exact elimination).
//!
//! Rows are eliminated in order. A row with a coefficient ±1 eliminates that
//! variable; otherwise unimodular substitutions (Euclid's algorithm on the
//! coefficients) first make one coefficient ±1, so the parametrization is of
//! the whole lattice, not a sublattice. `z = M·x` recovers the free values of
//! any solution, which turns a real point into a nearby integer solution.

use super::presolve::Row;
use super::QuantizeError;

/// `x = N·z`, `z = M·x` for the integer solutions of the rows.
pub(crate) struct Lattice {
    /// Per variable, its form over the free values (`(free index, coefficient)`).
    forms: Vec<Row>,
    /// Per free value, its form over the variables.
    inverse: Vec<Row>,
    /// The rows that were not combinations of earlier ones (indices).
    pub independent: Vec<usize>,
}

/// `a + k·b` for sparse sorted rows, zeros dropped.
fn add_scaled(a: &[(usize, i64)], k: i64, b: &[(usize, i64)]) -> Result<Row, QuantizeError> {
    let (mut i, mut j) = (0, 0);
    let mut out = Vec::with_capacity(a.len() + b.len());
    let scaled = |c: i64| c.checked_mul(k).ok_or(QuantizeError::Overflow);
    while i < a.len() || j < b.len() {
        let (v, c) = match (a.get(i), b.get(j)) {
            (Some(&(va, ca)), Some(&(vb, cb))) if va == vb => {
                i += 1;
                j += 1;
                (
                    va,
                    ca.checked_add(scaled(cb)?).ok_or(QuantizeError::Overflow)?,
                )
            }
            (Some(&(va, ca)), Some(&(vb, _))) if va < vb => {
                i += 1;
                (va, ca)
            }
            (Some(&(va, ca)), None) => {
                i += 1;
                (va, ca)
            }
            (_, Some(&(vb, cb))) => {
                j += 1;
                (vb, scaled(cb)?)
            }
            (None, None) => unreachable!("the loop condition"),
        };
        if c != 0 {
            out.push((v, c));
        }
    }
    Ok(out)
}

fn coefficient(row: &[(usize, i64)], v: usize) -> i64 {
    row.binary_search_by_key(&v, |&(w, _)| w)
        .map_or(0, |k| row[k].1)
}

impl Lattice {
    /// Eliminates `rows` over `n` variables.
    pub(crate) fn new(n: usize, rows: &[Row]) -> Result<Lattice, QuantizeError> {
        // Slot v is the free value z_v; forms[i] = x_i over slots.
        let mut forms: Vec<Row> = (0..n).map(|i| vec![(i, 1)]).collect();
        let mut inverse: Vec<Row> = (0..n).map(|i| vec![(i, 1)]).collect();
        // Per slot, the variables whose forms may hold it (a superset).
        let mut users: Vec<Vec<usize>> = (0..n).map(|i| vec![i]).collect();
        let mut eliminated = vec![false; n];
        let mut independent = Vec::new();
        for (index, row) in rows.iter().enumerate() {
            let mut lrow: Row = Vec::new();
            for &(i, c) in row {
                lrow = add_scaled(&lrow, c, &forms[i])?;
            }
            let g = super::integer::gcd_all(lrow.iter().map(|&(_, c)| c));
            if g == 0 {
                continue; // dependent on earlier rows
            }
            independent.push(index);
            lrow.iter_mut().for_each(|(_, c)| *c /= g);
            // Euclid on the coefficients until one is ±1: substitute
            // z_j = z_j' − Σ q_k z_k with j the smallest coefficient.
            while !lrow.iter().any(|&(_, c)| c.abs() == 1) {
                let &(j, cj) = lrow
                    .iter()
                    .min_by_key(|&&(v, c)| (c.abs(), v))
                    .expect("nonempty");
                let quotients: Vec<(usize, i64)> = lrow
                    .iter()
                    .filter(|&&(v, _)| v != j)
                    .map(|&(v, c)| (v, c / cj))
                    .collect();
                for &(k, q) in quotients.iter().filter(|&&(_, q)| q != 0) {
                    // x = … + a z_j → … + a z_j' − a q z_k for every user of z_j.
                    for u in users[j].clone() {
                        let a = coefficient(&forms[u], j);
                        if a != 0 {
                            forms[u] = add_scaled(
                                &forms[u],
                                -a.checked_mul(q).ok_or(QuantizeError::Overflow)?,
                                &[(k, 1)],
                            )?;
                            users[k].push(u);
                        }
                    }
                    lrow = add_scaled(
                        &lrow,
                        -q.checked_mul(cj).ok_or(QuantizeError::Overflow)?,
                        &[(k, 1)],
                    )?;
                    inverse[j] = add_scaled(&inverse[j], q, &inverse[k].clone())?;
                }
            }
            // Eliminate the unit-coefficient slot used by the fewest forms.
            let &(p, cp) = lrow
                .iter()
                .filter(|&&(_, c)| c.abs() == 1)
                .min_by_key(|&&(v, _)| (users[v].len(), v))
                .expect("a unit coefficient");
            // z_p = −cp · Σ_{k≠p} c_k z_k.
            let rest: Row = lrow
                .iter()
                .filter(|&&(v, _)| v != p)
                .map(|&(v, c)| (v, -cp * c))
                .collect();
            for u in std::mem::take(&mut users[p]) {
                let a = coefficient(&forms[u], p);
                if a != 0 {
                    let without = add_scaled(&forms[u], -a, &[(p, 1)])?;
                    forms[u] = add_scaled(&without, a, &rest)?;
                    rest.iter().for_each(|&(k, _)| users[k].push(u));
                }
            }
            eliminated[p] = true;
            users.iter_mut().for_each(|list| {
                list.sort_unstable();
                list.dedup();
            });
        }
        // Renumber the free slots densely.
        let mut dense = vec![usize::MAX; n];
        let mut kept_inverse = Vec::new();
        for v in (0..n).filter(|&v| !eliminated[v]) {
            dense[v] = kept_inverse.len();
            kept_inverse.push(std::mem::take(&mut inverse[v]));
        }
        for form in &mut forms {
            form.iter_mut().for_each(|(v, _)| *v = dense[*v]);
        }
        Ok(Lattice {
            forms,
            inverse: kept_inverse,
            independent,
        })
    }

    /// The number of free values.
    #[cfg(test)]
    pub(crate) fn dimension(&self) -> usize {
        self.inverse.len()
    }

    /// The integer solution whose free values are `M·x` rounded, or `None`
    /// on overflow.
    pub(crate) fn round(&self, x: &[f64]) -> Option<Vec<i64>> {
        let z: Vec<i64> = self
            .inverse
            .iter()
            .map(|form| {
                form.iter()
                    .map(|&(i, c)| c as f64 * x[i])
                    .sum::<f64>()
                    .round()
            })
            .map(|v| (v.abs() < 9.0e15).then_some(v as i64))
            .collect::<Option<_>>()?;
        self.forms
            .iter()
            .map(|form| {
                form.iter()
                    .try_fold(0i64, |s, &(v, c)| s.checked_add(c.checked_mul(z[v])?))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `A·x` is zero for every row.
    fn satisfies(rows: &[Row], x: &[i64]) -> bool {
        rows.iter()
            .all(|row| row.iter().map(|&(i, c)| c * x[i]).sum::<i64>() == 0)
    }

    #[test]
    fn unit_rows_eliminate_one_variable_each() {
        // x0 = x1 + x2, x3 = x0 + x1.
        let rows = vec![
            vec![(0, 1), (1, -1), (2, -1)],
            vec![(0, 1), (1, 1), (3, -1)],
        ];
        let lattice = Lattice::new(4, &rows).unwrap();
        assert_eq!(lattice.dimension(), 2);
        let x = lattice.round(&[3.2, 1.1, 2.0, 4.2]).unwrap();
        assert!(satisfies(&rows, &x), "{x:?}");
    }

    #[test]
    fn non_unit_rows_parametrize_the_whole_lattice() {
        // 2·x0 = 3·x1: the solutions are k·(3, 2).
        let rows = vec![vec![(0, 2), (1, -3)]];
        let lattice = Lattice::new(2, &rows).unwrap();
        assert_eq!(lattice.dimension(), 1);
        for (target, expected) in [
            ([3.0, 2.0], [3, 2]),
            ([6.1, 3.9], [6, 4]),
            ([0.2, 0.1], [0, 0]),
        ] {
            assert_eq!(lattice.round(&target).unwrap(), expected.to_vec());
        }
        // 6·x0 + 10·x1 = 15·x2 (gcd 1, no unit coefficient).
        let rows = vec![vec![(0, 6), (1, 10), (2, -15)]];
        let lattice = Lattice::new(3, &rows).unwrap();
        assert_eq!(lattice.dimension(), 2);
        let x = lattice.round(&[5.0, 3.0, 4.0]).unwrap();
        assert!(satisfies(&rows, &x), "{x:?}");
        assert_eq!(x, vec![5, 3, 4]);
    }

    #[test]
    fn dependent_rows_are_skipped() {
        let rows = vec![
            vec![(0, 1), (1, -1)],
            vec![(1, 1), (2, -1)],
            vec![(0, 1), (2, -1)],
        ];
        let lattice = Lattice::new(3, &rows).unwrap();
        assert_eq!(lattice.dimension(), 1);
    }
}
