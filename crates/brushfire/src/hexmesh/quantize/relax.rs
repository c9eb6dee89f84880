//! The Lagrangian relaxation of a subproblem over an integer box: for
//! multipliers λ of the rows, `g(λ) = Σ_i min_{x_i ∈ [lo_i, hi_i] ∩ ℤ} (w_i·x_i² + (b_i + (Aᵀλ)_i)·x_i)`
//! is a lower bound on every integer point of the box that meets the rows,
//! for *any* λ. The multipliers come from dual coordinate ascent on the
//! continuous relaxation in floating point; the bound is then evaluated
//! exactly at a dyadic rounding of them, so it is proven.
//!
//! For a separable convex objective this bound equals that of the linear
//! relaxation of the exact piecewise-linear model at unit breakpoints.

use super::integer::{int, integer_argmin};
use super::presolve::Row;
use crate::exact::Rational;

/// A subproblem's objective `Σ_i w_i·x_i² + b_i·x_i` and rows `A·x = 0`.
pub(crate) struct Terms {
    /// Per variable, `w_i` (the number of arcs of its class).
    pub weights: Vec<i64>,
    /// Per variable, `b_i = −2·Σ s·‖a‖` over its class's arcs.
    pub linear: Vec<Rational>,
    /// Per variable, `b_i` rounded.
    pub linear_f64: Vec<f64>,
    /// Per variable, the unconstrained minimizer `−b_i / 2w_i`, rounded.
    pub centre: Vec<f64>,
    /// The rows.
    pub rows: Vec<Row>,
    /// Per variable, its `(row, coefficient)` entries.
    pub columns: Vec<Vec<(usize, i64)>>,
}

impl Terms {
    /// The terms of `weights`, `linear` and `rows` over `weights.len()` variables.
    pub(crate) fn new(weights: Vec<i64>, linear: Vec<Rational>, rows: Vec<Row>) -> Terms {
        let linear_f64: Vec<f64> = linear.iter().map(Rational::to_f64).collect();
        let centre = weights
            .iter()
            .zip(&linear_f64)
            .map(|(&w, b)| -b / (2.0 * w as f64))
            .collect();
        let mut columns = vec![Vec::new(); weights.len()];
        for (r, row) in rows.iter().enumerate() {
            row.iter().for_each(|&(j, a)| columns[j].push((r, a)));
        }
        Terms {
            weights,
            linear,
            linear_f64,
            centre,
            rows,
            columns,
        }
    }

    /// The number of variables.
    pub(crate) fn len(&self) -> usize {
        self.weights.len()
    }

    /// The exact objective `Σ w·x² + b·x` at `x`.
    pub(crate) fn value(&self, x: &[i64]) -> Rational {
        (0..self.len())
            .map(|i| super::integer::quadratic(self.weights[i], &self.linear[i], x[i]))
            .sum()
    }

    /// True when `x ≥ 1` meets every row exactly.
    pub(crate) fn feasible(&self, x: &[i64]) -> bool {
        x.iter().all(|&v| v >= 1)
            && self.rows.iter().all(|row| {
                row.iter()
                    .map(|&(j, a)| a as i128 * x[j] as i128)
                    .sum::<i128>()
                    == 0
            })
    }

    /// The minimizer of variable `j`'s Lagrangian term for the row price `c`
    /// over the real box.
    fn primal(&self, j: usize, c: f64, lo: f64, hi: f64) -> f64 {
        (self.centre[j] - c / (2.0 * self.weights[j] as f64)).clamp(lo, hi)
    }
}

/// The over-relaxation of each coordinate step (successive over-relaxation:
/// measured 1.5–2× fewer sweeps than exact steps on synthetic tilings; any
/// λ gives a valid bound, so overshooting costs only time).
const OVER_RELAXATION: f64 = 1.6;

/// `(Aᵀλ)_j` per variable.
fn prices(terms: &Terms, lambda: &[f64]) -> Vec<f64> {
    terms
        .columns
        .iter()
        .map(|col| col.iter().map(|&(r, a)| a as f64 * lambda[r]).sum())
        .collect()
}

/// Runs at most `sweeps` sweeps of dual coordinate ascent from `lambda` (kept
/// up to date) on the box `[lo, hi]`, and returns the continuous primal point
/// `x(λ)`. Each step sets one row's residual to zero exactly along its
/// multiplier (a monotone piecewise-linear equation).
pub(crate) fn ascend(
    terms: &Terms,
    lo: &[i64],
    hi: &[i64],
    lambda: &mut [f64],
    sweeps: usize,
) -> Vec<f64> {
    let mut c = prices(terms, lambda);
    let scale = 1.0 + terms.centre.iter().fold(0.0f64, |m, &v| m.max(v.abs()));
    let mut points: Vec<f64> = Vec::new();
    for _ in 0..sweeps {
        let mut worst = 0.0f64;
        for (r, row) in terms.rows.iter().enumerate() {
            // h(δ) = Σ a_j x_j(c_j + a_j δ), nonincreasing in δ.
            let h = |d: f64| -> f64 {
                row.iter()
                    .map(|&(j, a)| {
                        a as f64 * terms.primal(j, c[j] + a as f64 * d, lo[j] as f64, hi[j] as f64)
                    })
                    .sum()
            };
            let h0 = h(0.0);
            worst = worst.max(h0.abs());
            if h0.abs() <= 1e-13 * scale {
                continue;
            }
            let up = h0 > 0.0;
            points.clear();
            for &(j, a) in row {
                let (w2, a) = (2.0 * terms.weights[j] as f64, a as f64);
                let u = terms.centre[j] - c[j] / w2;
                for bound in [lo[j] as f64, hi[j] as f64] {
                    let d = (u - bound) * w2 / a;
                    if (up && d > 0.0) || (!up && d < 0.0) {
                        points.push(d);
                    }
                }
            }
            points.sort_by(|x, y| if up { x.total_cmp(y) } else { y.total_cmp(x) });
            let (mut prev, mut hprev) = (0.0, h0);
            let mut step = None;
            for &d in &points {
                let hd = h(d);
                if (up && hd <= 0.0) || (!up && hd >= 0.0) {
                    step = Some(if hd == hprev {
                        d
                    } else {
                        prev + hprev * (d - prev) / (hprev - hd)
                    });
                    break;
                }
                (prev, hprev) = (d, hd);
            }
            // No sign change: every variable is at its bound beyond the last
            // breakpoint (a row tight at the box's corner).
            let d = step.unwrap_or(prev) * OVER_RELAXATION;
            lambda[r] += d;
            row.iter().for_each(|&(j, a)| c[j] += a as f64 * d);
        }
        if worst <= 1e-10 * scale {
            break;
        }
    }
    (0..terms.len())
        .map(|j| terms.primal(j, c[j], lo[j] as f64, hi[j] as f64))
        .collect()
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

/// `x` rounded to a dyadic rational with at most 40 fractional bits (fewer
/// when the value is large).
pub(crate) fn dyadic(x: f64) -> Rational {
    let mut bits = 40;
    while bits > 0 && (x * (1u64 << bits) as f64).abs() >= 4.0e18 {
        bits -= 4;
    }
    let den = 1i64 << bits;
    let num = (x * den as f64).round();
    if !num.is_finite() || num.abs() >= 9.0e18 {
        return Rational::ZERO;
    }
    Rational::new(num as i64, den).expect("a nonzero denominator")
}

/// The exact Lagrangian bound `g(λ)` on the box (λ rounded to dyadics);
/// `None` on overflow.
pub(crate) fn exact_bound(
    terms: &Terms,
    lo: &[i64],
    hi: &[i64],
    lambda: &[f64],
) -> Option<Rational> {
    let lambda: Vec<Rational> = lambda.iter().map(|&l| dyadic(l)).collect();
    let mut total = Rational::ZERO;
    for j in 0..terms.len() {
        let price: Rational = terms.columns[j]
            .iter()
            .map(|&(r, a)| &int(a) * &lambda[r])
            .sum();
        let (_, value) = integer_argmin(
            terms.weights[j],
            &(&terms.linear[j] + &price),
            lo[j],
            Some(hi[j]),
        )?;
        // g(λ) = Σ_j (w x² + (b + price) x): the prices' part sums to λᵀA·x.
        total = &total + &value;
    }
    Some(total)
}
