//! Random polycubes through the whole pipeline into the validator: as hex
//! meshes, and as their 24-tet parametrizations (which must give the same
//! base complex and reductions).

use brushfire::{generate, run, validate, Complexes, Input, Options, ReadOptions, Sanitize};
use proptest::prelude::*;

/// A stack of voxels over a `w × d` grid whose heights (1 to 3) never grow
/// along x or y (a plane partition): a solid with concave edges and corners
/// that is always a manifold.
fn staircase(w: usize, heights: &[u8]) -> Vec<[i32; 3]> {
    let d = heights.len() / w;
    let mut h: Vec<Vec<u8>> = heights.chunks(w).take(d).map(|r| r.to_vec()).collect();
    for row in &mut h {
        row.sort_unstable_by(|a, b| b.cmp(a));
    }
    for x in 0..w {
        let mut column: Vec<u8> = h.iter().map(|r| r[x]).collect();
        column.sort_unstable_by(|a, b| b.cmp(a));
        for (y, v) in column.into_iter().enumerate() {
            h[y][x] = v;
        }
    }
    let mut cells = Vec::new();
    for (y, row) in h.iter().enumerate() {
        for (x, &top) in row.iter().enumerate() {
            for z in 0..top {
                cells.push([x as i32, y as i32, i32::from(z)]);
            }
        }
    }
    cells
}

/// Every complex valid, the invariants kept.
fn check(c: &Complexes) -> Result<(), TestCaseError> {
    for complex in c.iter() {
        let report = validate(&complex);
        prop_assert!(report.is_valid(), "{:?}: {report}", complex.which());
    }
    c.check_invariants(false).map_err(TestCaseError::fail)?;
    Ok(())
}

fn all_five() -> Options {
    Options {
        base_complex: true,
        ..Options::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_polycubes_give_valid_complexes(
        w in 1usize..4,
        heights in proptest::collection::vec(1u8..4, 1..10),
        n in 1u32..3,
    ) {
        prop_assume!(heights.len() >= w);
        let layout = generate::polycube("random", &staircase(w, &heights));
        let input = layout.input(n).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let hexes = run(&input, &all_five()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        check(&hexes)?;
        if n == 1 {
            let never = ReadOptions { sanitize: Sanitize::Never };
            let p = generate::tetrahedralize(&input).expect("a hex mesh");
            let tets = Input::from_parametrization(p, &never).map_err(|e| TestCaseError::fail(e.to_string()))?;
            let tets = run(&tets, &all_five()).map_err(|e| TestCaseError::fail(e.to_string()))?;
            check(&tets)?;
            let (h, t) = (&hexes.statistics().blocks, &tets.statistics().blocks);
            prop_assert_eq!(h.bc, t.bc, "the base complex is unique");
        }
    }
}
