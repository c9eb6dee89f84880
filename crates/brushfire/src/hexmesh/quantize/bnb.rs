//! Branch and bound over one subproblem: depth first, nearer child first,
//! each node bounded by the exact Lagrangian bound of [`super::relax`] after
//! exact interval propagation of the rows over the node's box.
//!
//! Every box is finite: the incumbent bounds each variable (`w_i·(x_i − m_i)²`
//! cannot exceed the incumbent's excess over the unconstrained minimum), and
//! the search starts with an incumbent, so it always terminates.

use std::time::Instant;

use super::lattice::Lattice;
use super::relax::{ascend, exact_bound, Terms};
use super::{QuantizeError, OPTIMALITY_TOLERANCE};
use crate::exact::Rational;

/// The result of one search.
pub(crate) struct Outcome {
    /// The best solution found.
    pub values: Vec<i64>,
    /// A proven lower bound on `Σ w·x² + b·x` over all solutions.
    pub lower_bound: Rational,
    /// True when the search finished: the values are optimal within the tolerance.
    pub finished: bool,
    /// Nodes solved.
    pub nodes: usize,
}

/// A box of the search with its parent's multipliers and bound.
struct Node {
    lo: Vec<i64>,
    hi: Vec<i64>,
    lambda: Vec<f64>,
    bound: Rational,
}

/// Tightens `[lo, hi]` by the rows (each variable's range against the rest of
/// its row), to a fixpoint or a visit limit; false when a row cannot be met.
fn propagate(terms: &Terms, lo: &mut [i64], hi: &mut [i64]) -> bool {
    let mut queued = vec![true; terms.rows.len()];
    let mut queue: Vec<usize> = (0..terms.rows.len()).rev().collect();
    let mut visits = 20 * terms.rows.len() + 100;
    while let Some(r) = queue.pop() {
        queued[r] = false;
        visits -= 1;
        if visits == 0 {
            break;
        }
        let row = &terms.rows[r];
        let range = |j: usize, a: i64, lo: &[i64], hi: &[i64]| {
            let (p, q) = (a as i128 * lo[j] as i128, a as i128 * hi[j] as i128);
            (p.min(q), p.max(q))
        };
        let (mut min, mut max) = (0i128, 0i128);
        for &(j, a) in row {
            let (p, q) = range(j, a, lo, hi);
            min += p;
            max += q;
        }
        if min > 0 || max < 0 {
            return false;
        }
        for &(j, a) in row {
            // a·x_j ∈ [−(max − its max), −(min − its min)].
            let (p, q) = range(j, a, lo, hi);
            let (low, high) = (-(max - q), -(min - p));
            let a = a as i128;
            let (new_lo, new_hi) = if a > 0 {
                (
                    low.div_euclid(a) + i128::from(low.rem_euclid(a) != 0),
                    high.div_euclid(a),
                )
            } else {
                let (b, l, h) = (-a, -high, -low);
                (
                    l.div_euclid(b) + i128::from(l.rem_euclid(b) != 0),
                    h.div_euclid(b),
                )
            };
            let (new_lo, new_hi) = (
                new_lo.max(lo[j] as i128) as i64,
                new_hi.min(hi[j] as i128) as i64,
            );
            if new_lo > new_hi {
                return false;
            }
            if (new_lo, new_hi) != (lo[j], hi[j]) {
                (lo[j], hi[j]) = (new_lo, new_hi);
                for &(q, _) in &terms.columns[j] {
                    if q != r && !queued[q] {
                        queued[q] = true;
                        queue.push(q);
                    }
                }
            }
        }
    }
    true
}

/// The box outside which no point beats an incumbent of value `value`:
/// `w_j·(x_j − m_j)² ≤ value − Σ_k min_ℝ(w_k x² + b_k x)`, widened for
/// rounding.
pub(crate) fn incumbent_box(terms: &Terms, value: &Rational) -> (Vec<i64>, Vec<i64>) {
    let minima: f64 = (0..terms.len())
        .map(|k| -(terms.weights[k] as f64) * terms.centre[k].powi(2))
        .sum();
    let value = value.to_f64();
    let excess = (value - minima).max(0.0) + 1e-9 * (value.abs() + minima.abs());
    let limit = 4.0e18;
    (0..terms.len())
        .map(|j| {
            let r = (excess / terms.weights[j] as f64).sqrt() * (1.0 + 1e-9) + 1.0;
            let m = terms.centre[j];
            let lo = (m - r).floor().clamp(1.0, limit) as i64;
            let hi = (m + r).ceil().clamp(1.0, limit) as i64;
            (lo, hi)
        })
        .unzip()
}

/// Searches from a feasible `incumbent` until done or past `deadline` (the
/// root is always solved, so the bound is the root's at least).
/// `constant` is the objective's constant part (so that the tolerance is
/// relative to `Σ (ℓ − s‖a‖)²`).
pub(crate) fn branch_and_bound(
    terms: &Terms,
    lattice: &Lattice,
    incumbent: Vec<i64>,
    constant: &Rational,
    deadline: Option<Instant>,
) -> Result<Outcome, QuantizeError> {
    debug_assert!(terms.feasible(&incumbent));
    let n = terms.len();
    let mut best_value = terms.value(&incumbent);
    let mut best = incumbent;
    let (mut box_lo, mut box_hi) = incumbent_box(terms, &best_value);
    let mut tolerance = None;
    let mut closed: Option<Rational> = None;
    let mut stack = vec![Node {
        lo: vec![1; n],
        hi: vec![i64::MAX / 4; n],
        lambda: vec![0.0; terms.rows.len()],
        bound: Rational::from_int(i64::MIN / 4),
    }];
    let mut nodes = 0;
    let sweeps = 200 + 4 * n;
    while let Some(mut node) = stack.pop() {
        if nodes > 0 && deadline.is_some_and(|d| Instant::now() >= d) {
            stack.push(node);
            break;
        }
        nodes += 1;
        for j in 0..n {
            node.lo[j] = node.lo[j].max(box_lo[j]);
            node.hi[j] = node.hi[j].min(box_hi[j]);
        }
        if node.lo.iter().zip(&node.hi).any(|(l, h)| l > h)
            || !propagate(terms, &mut node.lo, &mut node.hi)
        {
            continue;
        }
        // Enough to prune, with a margin for the exact bound's rounding.
        let enough = best_value.to_f64() - 0.5 * tolerance.unwrap_or(0.0);
        let x = ascend(terms, &node.lo, &node.hi, &mut node.lambda, sweeps, enough);
        let (bound, argmin) =
            exact_bound(terms, &node.lo, &node.hi, &node.lambda).ok_or(QuantizeError::Overflow)?;
        // Never weaker than the parent's (both are valid for this box).
        let bound = bound.max(node.bound.clone());
        let tol = *tolerance
            .get_or_insert_with(|| OPTIMALITY_TOLERANCE * (&bound + constant).to_f64().max(1.0));
        let rounded: Vec<i64> = x.iter().map(|v| v.round() as i64).collect();
        let candidates = [Some(argmin), Some(rounded), lattice.round(&x)];
        for candidate in candidates.into_iter().flatten() {
            if terms.feasible(&candidate) {
                let value = terms.value(&candidate);
                if value < best_value {
                    (best_value, best) = (value, candidate);
                    (box_lo, box_hi) = incumbent_box(terms, &best_value);
                }
            }
        }
        if (&best_value - &bound).to_f64() <= tol {
            closed = Some(closed.map_or(bound.clone(), |c| c.min(bound)));
            continue;
        }
        // Branch on the most fractional variable, else on the widest range.
        let free = (0..n).filter(|&j| node.lo[j] < node.hi[j]);
        let fractional = free.clone().max_by(|&a, &b| {
            let f = |j: usize| (x[j] - x[j].round()).abs();
            f(a).total_cmp(&f(b)).then(b.cmp(&a))
        });
        let Some(mut j) = fractional else {
            // A single point that is not feasible: nothing in the box.
            continue;
        };
        if (x[j] - x[j].round()).abs() < 1e-6 {
            j = free
                .max_by_key(|&k| (node.hi[k] - node.lo[k], std::cmp::Reverse(k)))
                .expect("a free variable");
        }
        let split = (x[j].floor() as i64).clamp(node.lo[j], node.hi[j] - 1);
        let below_first = x[j] - split as f64 <= 0.5;
        let mut below = Node {
            lo: node.lo.clone(),
            hi: node.hi.clone(),
            lambda: node.lambda.clone(),
            bound: bound.clone(),
        };
        below.hi[j] = split;
        let mut above = Node {
            lo: node.lo,
            hi: node.hi,
            lambda: node.lambda,
            bound,
        };
        above.lo[j] = split + 1;
        if below_first {
            stack.extend([above, below]);
        } else {
            stack.extend([below, above]);
        }
    }
    let finished = stack.is_empty();
    let open = stack.into_iter().map(|node| node.bound);
    let lower_bound = open.chain(closed).fold(best_value.clone(), Rational::min);
    Ok(Outcome {
        values: best,
        lower_bound,
        finished,
        nodes,
    })
}
