//! The exact piecewise-linear epigraph at unit breakpoints, solved by microlp.

use std::time::Instant;

use microlp::{ComparisonOp, LinearExpr, OptimizationDirection, Problem};

use super::relax::Terms;

/// Solves over the box `[lo, hi]` from `incumbent`; `(values, proven)`.
pub(crate) fn solve_pwl(
    terms: &Terms,
    lo: &[i64],
    hi: &[i64],
    incumbent: &[i64],
    deadline: Option<Instant>,
) -> (Vec<i64>, bool) {
    let mut p = Problem::new(OptimizationDirection::Minimize);
    let n = terms.len();
    let f = |i: usize, x: i64| {
        terms.weights[i] as f64 * (x as f64).powi(2) + terms.linear[i].to_f64() * x as f64
    };
    let xs: Vec<_> = (0..n)
        .map(|i| p.add_integer_var(0.0, (lo[i] as i32, hi[i].min(i32::MAX as i64) as i32)))
        .collect();
    let ys: Vec<_> = (0..n)
        .map(|_| p.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY)))
        .collect();
    for i in 0..n {
        for k in lo[i]..hi[i].max(lo[i] + 1) {
            // y ≥ f(k) + (f(k+1) − f(k))(x − k)
            let slope = f(i, k + 1) - f(i, k);
            let mut e = LinearExpr::empty();
            e.add(ys[i], 1.0);
            e.add(xs[i], -slope);
            p.add_constraint(e, ComparisonOp::Ge, f(i, k) - slope * k as f64);
        }
    }
    for row in &terms.rows {
        let mut e = LinearExpr::empty();
        row.iter().for_each(|&(j, a)| e.add(xs[j], a as f64));
        p.add_constraint(e, ComparisonOp::Eq, 0.0);
    }
    let mut opts = microlp::SolveOptions::default();
    opts.time_limit = deadline.map(|d| d.saturating_duration_since(Instant::now()));
    let mut warm: Vec<_> = (0..n).map(|i| (xs[i], incumbent[i] as f64)).collect();
    warm.extend((0..n).map(|i| (ys[i], f(i, incumbent[i]))));
    opts.warm_start = Some(warm);
    match p.solve_with(opts).ok().and_then(|o| o.into_solution().ok()) {
        Some(sol) => {
            let values: Vec<i64> = xs
                .iter()
                .map(|&v| sol.var_value(v).round() as i64)
                .collect();
            let proven = matches!(sol.status(), microlp::SolutionStatus::Optimal);
            if terms.feasible(&values) {
                (values, proven)
            } else {
                (incumbent.to_vec(), false)
            }
        }
        None => (incumbent.to_vec(), false),
    }
}
