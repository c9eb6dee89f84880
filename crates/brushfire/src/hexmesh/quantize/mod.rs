//! Quantization of a motorcycle complex (paper Sec. 7.1, Eqs. 3–4): one
//! integer length `ℓ_a ≥ 1` per arc such that the two opposite sides of every
//! wall have equal sums, minimizing `Σ_a (ℓ_a − s·‖a‖)²`.
//!
//! [`solve`] checks the input exactly (the exact lengths must satisfy every
//! equality: then the problem is always feasible), then presolves: arcs
//! forced equal (an equality with one arc on each side, also after earlier
//! merges cancel) become one variable, trivial equalities go, and the rest
//! splits into independent subproblems. A subproblem whose rounded targets
//! (each variable's own best integer, at least 1) meet its equalities is
//! solved: every term is at its minimum. Any other starts from a feasible
//! point made from its continuous relaxation through an exact integer
//! parametrization of its equalities (`lattice`, `relax`), with an exact
//! lower bound from the same relaxation, and is solved by microlp as the
//! exact piecewise-linear model of its objective (`pwl`).
//!
//! Ties between optima are broken by microlp's search order over variables
//! numbered by their smallest arc (and, on the fast path, exact halves of a
//! target round down): the answer is deterministic for a given input, and
//! its objective does not depend on the numbering of arcs, but which of
//! several equally good length vectors is returned can.

mod integer;
mod lattice;
mod presolve;
mod pwl;
mod relax;
pub mod synthetic;

use std::time::{Duration, Instant};

use crate::exact::Rational;
use integer::{floor, integer_argmin, primitive_multiple};
use lattice::Lattice;
use presolve::{presolve, Subproblem};
use relax::Terms;

/// The relative tolerance of `optimal` without microlp's proof: a subproblem
/// is also optimal when its objective exceeds its exact lower bound by at
/// most this times `max(1, its objective)`.
pub const OPTIMALITY_TOLERANCE: f64 = 1e-6;

/// The largest target `s·‖a‖` accepted (2⁴⁰): lengths, their squares and the
/// search's floating-point relaxation stay far from overflow and rounding.
pub const MAX_TARGET: i64 = 1 << 40;

/// One quantization problem: integer lengths `ℓ_a ≥ 1` per arc, Eq. 3 per
/// wall, objective `Σ_a (ℓ_a − s·‖a‖)²`.
#[derive(Clone, Debug)]
pub struct Problem {
    /// Per arc, its exact parametric length `‖a‖` (> 0).
    pub lengths: Vec<Rational>,
    /// The sizing scale `s ≥ 0`. `s = 0` asks for the coarsest result.
    pub scale: Rational,
    /// Per wall and in-plane axis: the sum of `ℓ` over `lhs` equals that over `rhs`.
    pub equalities: Vec<Equality>,
}

/// `Σ_{a ∈ lhs} ℓ_a = Σ_{a ∈ rhs} ℓ_a` over arc indices (an arc may repeat).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Equality {
    /// The arcs of one side of the wall.
    pub lhs: Vec<usize>,
    /// The arcs of the opposite side.
    pub rhs: Vec<usize>,
}

/// How [`solve`] may spend its time.
#[derive(Clone, Debug, Default)]
pub struct SolveOptions {
    /// Stop searching after this long and return the best solution found,
    /// with `optimal = false` when it is not proven. `None`: search to the end.
    pub time_limit: Option<Duration>,
}

/// A solution of a [`Problem`].
#[derive(Clone, Debug, PartialEq)]
pub struct Quantization {
    /// Per arc, its integer length: every one ≥ 1, every equality exact.
    pub lengths: Vec<u64>,
    /// The exact objective `Σ_a (ℓ_a − s·‖a‖)²`.
    pub objective: Rational,
    /// A lower bound on the optimal objective: per subproblem the larger of
    /// the exact Lagrangian bound of its continuous relaxation and microlp's
    /// final bound (floating point, as a dyadic rational).
    pub lower_bound: Rational,
    /// True when every subproblem is optimal: microlp proved it (a complete
    /// search with no gap allowed, in floating point with its default
    /// tolerances: 1e-6 on integrality; the values are then checked
    /// exactly), or its objective is within [`OPTIMALITY_TOLERANCE`] of the
    /// exact bound.
    pub optimal: bool,
    /// The number of independent subproblems after presolve.
    pub subproblems: usize,
    /// The number of variables after merging arcs forced equal.
    pub variables: usize,
    /// microlp's branch-and-bound nodes (0 when presolve and rounding sufficed).
    pub nodes: usize,
    /// Wall-clock seconds spent.
    pub seconds: f64,
}

/// Why a problem could not be solved. Every input error is the caller's
/// bug: a problem built from an exact seamless parametrization has none.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum QuantizeError {
    /// An arc length is zero or negative.
    #[error("arc {arc}: its length {length} is not positive")]
    NonPositiveLength {
        /// The arc.
        arc: usize,
        /// Its length.
        length: Rational,
    },
    /// The scale is negative.
    #[error("the scale {0} is negative")]
    NegativeScale(Rational),
    /// An equality names an arc that does not exist.
    #[error("equality {equality} names arc {arc}, but there are {arcs} arcs")]
    UnknownArc {
        /// The equality.
        equality: usize,
        /// The arc it names.
        arc: usize,
        /// The number of arcs.
        arcs: usize,
    },
    /// The exact lengths violate an equality: the input is inconsistent.
    #[error("equality {equality} does not hold for the exact lengths ({lhs} against {rhs}): the input is inconsistent")]
    Inconsistent {
        /// The equality.
        equality: usize,
        /// The exact sum over its left side.
        lhs: Rational,
        /// The exact sum over its right side.
        rhs: Rational,
    },
    /// A target `s·‖a‖` exceeds [`MAX_TARGET`].
    #[error("arc {arc}: its target length {target} exceeds 2^40")]
    TargetTooLarge {
        /// The arc.
        arc: usize,
        /// Its target `s·‖a‖`.
        target: Rational,
    },
    /// An integer of the search exceeded 64 bits (lengths with huge
    /// denominators in a non-unimodular subproblem).
    #[error("an integer of the quantization exceeded 64 bits")]
    Overflow,
    /// A broken invariant of the solver (a bug).
    #[error("internal error in quantization: {0}")]
    Internal(&'static str),
}

/// Checks the input: positive lengths, a non-negative scale, arcs that exist,
/// equalities met by the exact lengths. Returns the targets `s·‖a‖`.
fn check(problem: &Problem) -> Result<Vec<Rational>, QuantizeError> {
    let arcs = problem.lengths.len();
    if let Some((arc, length)) = problem
        .lengths
        .iter()
        .enumerate()
        .find(|(_, l)| l.signum() <= 0)
    {
        return Err(QuantizeError::NonPositiveLength {
            arc,
            length: length.clone(),
        });
    }
    if problem.scale.signum() < 0 {
        return Err(QuantizeError::NegativeScale(problem.scale.clone()));
    }
    for (equality, e) in problem.equalities.iter().enumerate() {
        if let Some(&arc) = e.lhs.iter().chain(&e.rhs).find(|&&a| a >= arcs) {
            return Err(QuantizeError::UnknownArc {
                equality,
                arc,
                arcs,
            });
        }
        let sum = |side: &[usize]| side.iter().map(|&a| &problem.lengths[a]).sum::<Rational>();
        let (lhs, rhs) = (sum(&e.lhs), sum(&e.rhs));
        if lhs != rhs {
            return Err(QuantizeError::Inconsistent { equality, lhs, rhs });
        }
    }
    problem
        .lengths
        .iter()
        .enumerate()
        .map(|(arc, l)| {
            let target = &problem.scale * l;
            match floor(&target) {
                Some(f) if f < MAX_TARGET => Ok(target),
                _ => Err(QuantizeError::TargetTooLarge { arc, target }),
            }
        })
        .collect()
}

/// One solved subproblem: its variables' values and proven bound (without
/// the objective's constant).
struct Solved {
    values: Vec<i64>,
    lower_bound: Rational,
    optimal: bool,
    nodes: usize,
}

/// A feasible start and an exact lower bound from the continuous relaxation.
///
/// The start is the better of two: the relaxation's optimum `x*` (by dual
/// ascent) scaled by the first `k` of 1, 3/2, 2, 3, 4, 8, … that makes its
/// rounding through the lattice at least 1 everywhere, and the rounded
/// targets through the lattice lifted by the smallest multiple of the exact
/// lengths' primitive vector that does (always feasible: the exact lengths
/// are positive and meet every row). The bound is the exact Lagrangian
/// bound at the relaxation's multipliers.
fn initial_point(
    terms: &Terms,
    lattice: &Lattice,
    rounded: &[i64],
    primitive: &[i64],
) -> Result<(Vec<i64>, Rational), QuantizeError> {
    let n = terms.len();
    let (lo, hi) = (vec![1; n], vec![i64::MAX / 4; n]);
    let mut lambda = vec![0.0; terms.rows.len()];
    let relaxed = relax::ascend(terms, &lo, &hi, &mut lambda, 200 + 4 * n);
    let bound = relax::exact_bound(terms, &lo, &hi, &lambda).ok_or(QuantizeError::Overflow)?;
    let scaled = [1.0, 1.5, 2.0, 3.0, 4.0, 8.0, 16.0, 64.0]
        .into_iter()
        .find_map(|k| {
            let x: Vec<f64> = relaxed.iter().map(|v| v * k).collect();
            lattice.round(&x).filter(|x| terms.feasible(x))
        });
    let start: Vec<f64> = rounded.iter().map(|&v| v as f64).collect();
    let lifted = match lattice.round(&start) {
        None => primitive.to_vec(),
        Some(mut x) => {
            let lift = x
                .iter()
                .zip(primitive)
                .filter(|(&v, _)| v < 1)
                .map(|(&v, &p)| (1 - v + p - 1) / p)
                .max()
                .unwrap_or(0);
            for (v, &p) in x.iter_mut().zip(primitive) {
                *v = lift
                    .checked_mul(p)
                    .and_then(|d| v.checked_add(d))
                    .ok_or(QuantizeError::Overflow)?;
            }
            x
        }
    };
    if !terms.feasible(&lifted) {
        return Err(QuantizeError::Internal("the lifted start is infeasible"));
    }
    let start = match scaled {
        Some(x) if terms.value(&x) <= terms.value(&lifted) => x,
        _ => lifted,
    };
    Ok((start, bound))
}

/// Solves one subproblem.
fn solve_subproblem(
    sub: &Subproblem,
    classes: &[presolve::Class],
    constant: &Rational,
    deadline: Option<Instant>,
) -> Result<Solved, QuantizeError> {
    let weights: Vec<i64> = sub
        .classes
        .iter()
        .map(|&c| classes[c].arcs.len() as i64)
        .collect();
    let linear: Vec<Rational> = sub
        .classes
        .iter()
        .map(|&c| -(&Rational::from_int(2) * &classes[c].target_sum))
        .collect();
    // Each variable's own best integer ≥ 1: optimal when it meets the rows.
    let rounded: Vec<i64> = weights
        .iter()
        .zip(&linear)
        .map(|(&w, b)| {
            integer_argmin(w, b, 1, None)
                .map(|(x, _)| x)
                .ok_or(QuantizeError::Overflow)
        })
        .collect::<Result<_, _>>()?;
    let all_rows = Terms::new(weights.clone(), linear.clone(), sub.rows.clone());
    if all_rows.feasible(&rounded) {
        let lower_bound = all_rows.value(&rounded);
        return Ok(Solved {
            values: rounded,
            lower_bound,
            optimal: true,
            nodes: 0,
        });
    }
    // Rows that are combinations of others change no solution set, integer
    // or real: only the independent ones go on.
    let lattice = Lattice::new(weights.len(), &sub.rows)?;
    let independent = lattice
        .independent
        .iter()
        .map(|&r| sub.rows[r].clone())
        .collect();
    let terms = Terms::new(weights, linear, independent);
    let lengths: Vec<&Rational> = sub.classes.iter().map(|&c| &classes[c].length).collect();
    let primitive = primitive_multiple(&lengths).ok_or(QuantizeError::Overflow)?;
    let (start, root_bound) = initial_point(&terms, &lattice, &rounded, &primitive)?;
    let (lo, hi) = relax::incumbent_box(&terms, &terms.value(&start));
    let milp = pwl::solve(&terms, &lo, &hi, &start, deadline);
    let value = terms.value(&milp.values);
    let float_bound = milp
        .bound
        .map(|b| relax::dyadic(b.min(value.to_f64())))
        .unwrap_or(root_bound.clone());
    let lower_bound = root_bound.max(float_bound).min(value.clone());
    let tolerance = OPTIMALITY_TOLERANCE * (&value + constant).to_f64().max(1.0);
    let optimal = milp.proven || (&value - &lower_bound).to_f64() <= tolerance;
    Ok(Solved {
        values: milp.values,
        lower_bound,
        optimal,
        nodes: milp.nodes,
    })
}

/// Solves `problem` to proven optimality, or, when `options.time_limit`
/// runs out, returns the best solution found with `optimal = false`. Fails
/// only on invalid input (or integers beyond 64 bits), never for lack of time.
pub fn solve(problem: &Problem, options: &SolveOptions) -> Result<Quantization, QuantizeError> {
    let started = Instant::now();
    let deadline = options.time_limit.map(|t| started + t);
    let targets = check(problem)?;
    let presolved = presolve(&targets, &problem.lengths, &problem.equalities)?;
    let mut class_value = vec![0i64; presolved.classes.len()];
    let squares: Rational = targets.iter().map(|t| t * t).sum();
    let mut lower_bound = squares.clone();
    let (mut optimal, mut nodes) = (true, 0);
    for sub in &presolved.subproblems {
        let constant: Rational = sub
            .classes
            .iter()
            .flat_map(|&c| &presolved.classes[c].arcs)
            .map(|&a| &targets[a] * &targets[a])
            .sum();
        let solved = solve_subproblem(sub, &presolved.classes, &constant, deadline)?;
        sub.classes
            .iter()
            .zip(&solved.values)
            .for_each(|(&c, &v)| class_value[c] = v);
        lower_bound = &lower_bound + &solved.lower_bound;
        optimal &= solved.optimal;
        nodes += solved.nodes;
    }
    let mut class_of_arc = vec![0; targets.len()];
    for (c, class) in presolved.classes.iter().enumerate() {
        class.arcs.iter().for_each(|&a| class_of_arc[a] = c);
    }
    let lengths: Vec<u64> = class_of_arc
        .iter()
        .map(|&c| class_value[c] as u64)
        .collect();
    let holds = |e: &Equality| {
        let sum = |side: &[usize]| side.iter().map(|&a| lengths[a] as u128).sum::<u128>();
        sum(&e.lhs) == sum(&e.rhs)
    };
    if lengths.iter().any(|&l| l < 1) || !problem.equalities.iter().all(holds) {
        return Err(QuantizeError::Internal("the solution violates an equality"));
    }
    let objective: Rational = lengths
        .iter()
        .zip(&targets)
        .map(|(&l, t)| {
            let d = &Rational::from_int(l as i64) - t;
            &d * &d
        })
        .sum();
    Ok(Quantization {
        lengths,
        lower_bound: lower_bound.min(objective.clone()),
        objective,
        optimal,
        subproblems: presolved.subproblems.len(),
        variables: presolved.classes.len(),
        nodes,
        seconds: started.elapsed().as_secs_f64(),
    })
}

#[cfg(test)]
mod tests;
