//! A subproblem as a mixed-integer linear program solved by microlp: the
//! exact piecewise-linear epigraph of each variable's convex term at unit
//! breakpoints (`y_i ≥` every chord of `w_i·x² + b_i·x` between consecutive
//! integers of its range, exact at every integer), the rows as equalities.

use std::time::Instant;

use microlp::{ComparisonOp, LinearExpr, OptimizationDirection, SolutionStatus};

use super::relax::Terms;

/// At most this many breakpoints over a subproblem's ranges; a wider box is
/// narrowed around the start, and the result is then not proven optimal.
const MAX_BREAKPOINTS: i64 = 2_000_000;

/// What microlp made of a subproblem.
pub(crate) struct Milp {
    /// The best solution (the start when microlp found none better).
    pub values: Vec<i64>,
    /// True when microlp proved it optimal over the whole box.
    pub proven: bool,
    /// microlp's lower bound (floating point), when it has one.
    pub bound: Option<f64>,
    /// Branch-and-bound nodes microlp solved.
    pub nodes: usize,
}

/// Minimizes over the integer box `[lo, hi]` (which holds every solution
/// better than `start`) from the feasible `start`, until `deadline`.
pub(crate) fn solve(
    terms: &Terms,
    lo: &[i64],
    hi: &[i64],
    start: &[i64],
    deadline: Option<Instant>,
) -> Milp {
    let unsolved = Milp {
        values: start.to_vec(),
        proven: false,
        bound: None,
        nodes: 0,
    };
    let n = terms.len();
    let (mut lo, mut hi) = (lo.to_vec(), hi.to_vec());
    let mut whole = true;
    let width: i64 = lo.iter().zip(&hi).map(|(l, h)| h - l).sum();
    if width > MAX_BREAKPOINTS {
        let radius = (MAX_BREAKPOINTS / n as i64 / 2).max(1);
        for j in 0..n {
            lo[j] = lo[j].max(start[j] - radius);
            hi[j] = hi[j].min(start[j] + radius);
        }
        whole = false;
    }
    if hi.iter().any(|&h| h > i32::MAX as i64) {
        return unsolved;
    }
    let f = |j: usize, x: i64| {
        let x = x as f64;
        terms.weights[j] as f64 * x * x + terms.linear_f64[j] * x
    };
    let mut p = microlp::Problem::new(OptimizationDirection::Minimize);
    let xs: Vec<_> = (0..n)
        .map(|j| p.add_integer_var(0.0, (lo[j] as i32, hi[j] as i32)))
        .collect();
    let ys: Vec<_> = (0..n)
        .map(|_| p.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY)))
        .collect();
    for j in 0..n {
        for k in lo[j]..hi[j].max(lo[j] + 1) {
            // y ≥ f(k) + (f(k+1) − f(k))·(x − k).
            let slope = f(j, k + 1) - f(j, k);
            let mut chord = LinearExpr::empty();
            chord.add(ys[j], 1.0);
            chord.add(xs[j], -slope);
            p.add_constraint(chord, ComparisonOp::Ge, f(j, k) - slope * k as f64);
        }
    }
    for row in &terms.rows {
        let mut sum = LinearExpr::empty();
        row.iter().for_each(|&(j, a)| sum.add(xs[j], a as f64));
        p.add_constraint(sum, ComparisonOp::Eq, 0.0);
    }
    let mut options = microlp::SolveOptions::default();
    options.time_limit = deadline.map(|d| d.saturating_duration_since(Instant::now()));
    let warm = (0..n).flat_map(|j| [(xs[j], start[j] as f64), (ys[j], f(j, start[j]))]);
    options.warm_start = Some(warm.collect());
    let Some(solution) = p
        .solve_with(options)
        .ok()
        .and_then(|o| o.into_solution().ok())
    else {
        return unsolved;
    };
    let stats = solution.stats();
    let values: Vec<i64> = xs
        .iter()
        .map(|&x| solution.var_value(x).round() as i64)
        .collect();
    // Rounded values are checked exactly; a better start is kept.
    let accepted = terms.feasible(&values) && terms.value(&values) <= terms.value(start);
    Milp {
        values: if accepted { values } else { start.to_vec() },
        proven: accepted && whole && solution.status() == SolutionStatus::Optimal,
        bound: if whole { stats.best_bound } else { None },
        nodes: stats.nodes_solved as usize,
    }
}
