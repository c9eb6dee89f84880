//! Hand-derived cases and a comparison with brute force on random tilings.

use proptest::prelude::*;

use super::synthetic::tiling;
use super::*;

fn r(n: i64, d: i64) -> Rational {
    Rational::new(n, d).unwrap()
}

fn eq(lhs: &[usize], rhs: &[usize]) -> Equality {
    Equality {
        lhs: lhs.to_vec(),
        rhs: rhs.to_vec(),
    }
}

fn solved(problem: &Problem) -> Quantization {
    let q = solve(problem, &SolveOptions::default()).expect("solvable");
    assert_feasible(problem, &q);
    assert!(q.optimal, "not proven optimal: {q:?}");
    q
}

/// Every length ≥ 1, every equality exact, the objective recomputed, the bound below it.
fn assert_feasible(problem: &Problem, q: &Quantization) {
    assert_eq!(q.lengths.len(), problem.lengths.len());
    assert!(q.lengths.iter().all(|&l| l >= 1), "{:?}", q.lengths);
    for e in &problem.equalities {
        let sum = |s: &[usize]| s.iter().map(|&a| q.lengths[a]).sum::<u64>();
        assert_eq!(sum(&e.lhs), sum(&e.rhs), "{e:?} with {:?}", q.lengths);
    }
    assert_eq!(q.objective, objective(problem, &q.lengths));
    assert!(q.lower_bound <= q.objective);
}

fn objective(problem: &Problem, lengths: &[u64]) -> Rational {
    lengths
        .iter()
        .zip(&problem.lengths)
        .map(|(&l, a)| {
            let d = &Rational::from_int(l as i64) - &(&problem.scale * a);
            &d * &d
        })
        .sum()
}

/// Two unit squares A (left) and B (right) on top of a 2×h rectangle C:
/// arcs 0 C bottom (2), 1 A bottom, 2 B bottom, 3 C left (h), 4 C right (h),
/// 5 A top, 6 B top, 7 A left, 8 A|B, 9 B right (all 1).
fn t_junction(h: Rational, scale: Rational) -> Problem {
    let one = Rational::ONE;
    Problem {
        lengths: vec![
            r(2, 1),
            one.clone(),
            one.clone(),
            h.clone(),
            h,
            one.clone(),
            one.clone(),
            one.clone(),
            one.clone(),
            one,
        ],
        scale,
        equalities: vec![
            eq(&[0], &[1, 2]),
            eq(&[3], &[4]),
            eq(&[1], &[5]),
            eq(&[7], &[8]),
            eq(&[2], &[6]),
            eq(&[8], &[9]),
        ],
    }
}

#[test]
fn t_junction_at_scale_one_is_the_input() {
    let q = solved(&t_junction(r(3, 1), Rational::ONE));
    assert_eq!(q.lengths, vec![2, 1, 1, 3, 3, 1, 1, 1, 1, 1]);
    assert_eq!(q.objective, Rational::ZERO);
    assert_eq!(q.nodes, 0, "the fast path");
}

#[test]
fn coarsest_t_junction_cannot_be_all_ones() {
    // The long side is the sum of two short ones: 2, all else 1: 9 + 4.
    let q = solved(&t_junction(r(3, 1), Rational::ZERO));
    assert_eq!(q.lengths, vec![2, 1, 1, 1, 1, 1, 1, 1, 1, 1]);
    assert_eq!(q.objective, Rational::from_int(13));
    // {1, 5}, {2, 6}, {3, 4} and {7, 8, 9} merge; {0, {1, 5}, {2, 6}} is the T.
    assert_eq!(q.variables, 5);
    assert_eq!(q.subproblems, 3);
}

#[test]
fn coarsest_without_t_junctions_is_all_ones() {
    // The T-junction's rectangles side by side instead (C's bottom split
    // too, at 1): every equality has one arc a side.
    let mut problem = t_junction(r(3, 1), Rational::ZERO);
    problem.lengths[0] = Rational::ONE;
    problem.equalities[0] = eq(&[0], &[1]);
    let q = solved(&Problem {
        scale: Rational::ZERO,
        ..problem
    });
    assert!(q.lengths.iter().all(|&l| l == 1));
    assert_eq!(q.nodes, 0);
}

#[test]
fn rounding_is_repaired() {
    // ℓ0 = ℓ1 + ℓ2 with targets 13/5, 13/10, 13/10: rounding gives 3, 1, 1.
    // (2, 1, 1): 9/25 + 9/100 + 9/100 = 27/50, against (3, 2, 1) at 37/50.
    let problem = Problem {
        lengths: vec![r(13, 5), r(13, 10), r(13, 10)],
        scale: Rational::ONE,
        equalities: vec![eq(&[0], &[1, 2])],
    };
    let q = solved(&problem);
    assert_eq!(q.lengths, vec![2, 1, 1]);
    assert_eq!(q.objective, r(27, 50));
    assert!((&q.objective - &q.lower_bound).to_f64() <= 1e-9);
}

#[test]
fn ties_are_broken_the_same_way_every_time() {
    // Targets 3, 3/2, 3/2: (3, 2, 1) and (3, 1, 2) both cost 1/2.
    let problem = Problem {
        lengths: vec![r(3, 1), r(3, 2), r(3, 2)],
        scale: Rational::ONE,
        equalities: vec![eq(&[0], &[1, 2])],
    };
    let q = solved(&problem);
    assert_eq!(q.objective, r(1, 2));
    assert_eq!(q.lengths[0], 3);
    for _ in 0..3 {
        assert_eq!(solved(&problem).lengths, q.lengths);
    }
}

#[test]
fn chains_merge_into_one_variable() {
    // ℓ0 = ℓ1 = ℓ2 = ℓ3 (a chain of walls, listed out of order), all of
    // length 1 at scale 5/2.
    let problem = Problem {
        lengths: vec![r(1, 1); 4],
        scale: r(5, 2),
        equalities: vec![eq(&[0], &[1]), eq(&[2], &[1]), eq(&[3], &[2])],
    };
    let q = solved(&problem);
    // Targets 5/2 each: a tie between 2 and 3, broken low; 4 · 1/4.
    assert_eq!(q.lengths, vec![2; 4]);
    assert_eq!(q.variables, 1);
    assert_eq!(q.objective, Rational::ONE);
}

#[test]
fn cancelled_arcs_leave_the_rest_equal() {
    // ℓ0 + ℓ1 = ℓ0 + ℓ2 is ℓ1 = ℓ2; ℓ1 + ℓ1 = ℓ3 then makes ℓ3 even.
    let problem = Problem {
        lengths: vec![r(1, 1), r(1, 1), r(1, 1), r(2, 1)],
        scale: r(3, 4),
        equalities: vec![eq(&[0, 1], &[0, 2]), eq(&[1, 2], &[3])],
    };
    // Targets 3/4, 3/4, 3/4, 3/2: (1, 1, 1, 2) costs 3 · 1/16 + 1/4.
    let q = solved(&problem);
    assert_eq!(q.lengths, vec![1, 1, 1, 2]);
    assert_eq!(q.variables, 3);
    assert_eq!(q.objective, r(7, 16));
}

#[test]
fn non_unimodular_rows_are_solved_exactly() {
    // 2·ℓ0 = 3·ℓ1 (arcs repeated on a side): ℓ = k·(3, 2), coarsest k = 1.
    let problem = Problem {
        lengths: vec![r(3, 2), r(1, 1)],
        scale: Rational::ZERO,
        equalities: vec![eq(&[0, 0], &[1, 1, 1])],
    };
    let q = solved(&problem);
    assert_eq!(q.lengths, vec![3, 2]);
    assert_eq!(q.objective, Rational::from_int(13));
    // Scale 4: targets 6 and 4 are a solution.
    let q = solved(&Problem {
        scale: Rational::from_int(4),
        ..problem
    });
    assert_eq!(q.lengths, vec![6, 4]);
}

#[test]
fn dyadic_lengths_with_large_denominators() {
    // A T-junction whose short sides are 1/3 ± 2^-36 of the long one, at a
    // scale that makes the long side's target 7 + 1/3.
    let tiny = r(1, 1 << 36);
    let a = &r(1, 3) + &tiny;
    let b = &r(2, 3) - &tiny;
    let problem = Problem {
        lengths: vec![Rational::ONE, a, b],
        scale: r(22, 3),
        equalities: vec![eq(&[0], &[1, 2])],
    };
    let q = solved(&problem);
    // Targets 22/3, ≈ 22/9, ≈ 44/9: (7, 2, 5) costs 1/9 + 16/81 + 1/81 ≈ 0.32;
    // (7, 3, 4) about 1/9 + 25/81 + 64/81 ≈ 1.2.
    assert_eq!(q.lengths, vec![7, 2, 5]);
}

#[test]
fn bad_input_is_refused() {
    let good = t_junction(r(3, 1), Rational::ONE);
    let mut bad = good.clone();
    bad.lengths[0] = r(3, 1);
    assert!(matches!(
        solve(&bad, &SolveOptions::default()),
        Err(QuantizeError::Inconsistent { equality: 0, .. })
    ));
    let mut bad = good.clone();
    bad.lengths[4] = Rational::ZERO;
    assert!(matches!(
        solve(&bad, &SolveOptions::default()),
        Err(QuantizeError::NonPositiveLength { arc: 4, .. })
    ));
    let bad = Problem {
        scale: r(-1, 2),
        ..good.clone()
    };
    assert!(matches!(
        solve(&bad, &SolveOptions::default()),
        Err(QuantizeError::NegativeScale(_))
    ));
    let mut bad = good.clone();
    bad.equalities.push(eq(&[10], &[0]));
    assert!(matches!(
        solve(&bad, &SolveOptions::default()),
        Err(QuantizeError::UnknownArc {
            equality: 6,
            arc: 10,
            arcs: 10
        })
    ));
    let bad = Problem {
        scale: Rational::from_int(1 << 41),
        ..good
    };
    assert!(matches!(
        solve(&bad, &SolveOptions::default()),
        Err(QuantizeError::TargetTooLarge { arc: 0, .. })
    ));
}

#[test]
fn out_of_time_still_gives_a_feasible_answer() {
    let problem = Problem {
        scale: Rational::ZERO,
        ..tiling(3, 60, 8, 3, 7)
    };
    let q = solve(
        &problem,
        &SolveOptions {
            time_limit: Some(Duration::ZERO),
        },
    )
    .unwrap();
    assert_feasible(&problem, &q);
    let full = solved(&problem);
    assert!(full.objective <= q.objective);
    assert!(q.lower_bound <= full.objective);
    // Out of time, optimal only when the start already was (within tolerance).
    assert!(!q.optimal || q.objective == full.objective);
}

/// The optimum by enumeration: every arc within `radius` of its target (and
/// ≥ 1), equalities checked as soon as their arcs are set.
fn brute_force(problem: &Problem, radius: i64) -> Rational {
    let n = problem.lengths.len();
    let targets: Vec<f64> = problem
        .lengths
        .iter()
        .map(|l| (&problem.scale * l).to_f64())
        .collect();
    // An equality is checked at its largest arc.
    let mut due: Vec<Vec<&Equality>> = vec![Vec::new(); n];
    for e in &problem.equalities {
        if let Some(&last) = e.lhs.iter().chain(&e.rhs).max() {
            due[last].push(e);
        }
    }
    fn go(
        a: usize,
        x: &mut Vec<u64>,
        t: &[f64],
        radius: i64,
        due: &[Vec<&Equality>],
        p: &Problem,
        best: &mut Option<Rational>,
    ) {
        if a == x.len() {
            let v = objective(p, x);
            if best.as_ref().is_none_or(|b| v < *b) {
                *best = Some(v);
            }
            return;
        }
        let lo = (t[a].round() as i64 - radius).max(1);
        for l in lo..=t[a].round() as i64 + radius {
            x[a] = l as u64;
            let sum = |s: &[usize]| s.iter().map(|&b| x[b]).sum::<u64>();
            if due[a].iter().all(|e| sum(&e.lhs) == sum(&e.rhs)) {
                go(a + 1, x, t, radius, due, p, best);
            }
        }
    }
    let mut best = None;
    go(
        0,
        &mut vec![0; n],
        &targets,
        radius,
        &due,
        problem,
        &mut best,
    );
    best.expect("a feasible point in range")
}

#[test]
fn synthetic_tilings_are_consistent() {
    for (dims, splits) in [(2, 30), (3, 30)] {
        let problem = tiling(dims, splits, 12, 4, 3);
        // 2D: one wall per tile; 3D: at least the six faces of each tile's box.
        let walls = problem.equalities.len() / 2;
        assert!(
            if dims == 2 {
                walls == splits + 1
            } else {
                walls >= 3 * (splits + 1)
            },
            "{dims}D: {walls} walls"
        );
        let q = solved(&problem);
        assert_eq!(q.objective, objective(&problem, &q.lengths));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// On small random tilings at random scales the solver's optimum is the
    /// enumerated one (the optimum lies within √objective of the targets).
    #[test]
    fn matches_brute_force(splits in 1usize..4, bits in 1u32..3, seed in 1u64..10_000, scale in 0i64..12) {
        let problem = Problem { scale: r(scale, 4), ..tiling(2, splits, 3, bits, seed) };
        let q = solved(&problem);
        let radius = q.objective.to_f64().sqrt().ceil() as i64 + 1;
        prop_assert_eq!(brute_force(&problem, radius), q.objective);
    }

    /// Larger tilings: no constructed feasible point (the exact lengths
    /// scaled to integers, and every arc set to the tile grid count) beats it.
    #[test]
    fn beats_constructed_points(dims in 2usize..4, splits in 5usize..40, seed in 1u64..10_000, scale in 0i64..12) {
        let bits = 2;
        let problem = Problem { scale: r(scale, 2), ..tiling(dims, splits, 6, bits, seed) };
        let q = solved(&problem);
        let grid: Vec<u64> = problem.lengths.iter().map(|l| (l * &Rational::from_int(1 << bits)).to_i64().unwrap() as u64).collect();
        prop_assert!(q.objective <= objective(&problem, &grid));
        for k in 1..4u64 {
            let coarse: Option<Vec<u64>> = problem.lengths.iter().map(|l| {
                let v = l * &Rational::from_int(k as i64);
                v.to_i64().filter(|&v| v >= 1).map(|v| v as u64)
            }).collect();
            if let Some(coarse) = coarse {
                prop_assert!(q.objective <= objective(&problem, &coarse));
            }
        }
    }
}
