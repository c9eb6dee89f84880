use brushfire::exact::Rational;
use brushfire::hexmesh::quantize::{solve, synthetic::tiling, Problem, SolveOptions};
use std::time::Duration;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dims: usize = args[1].parse().unwrap();
    let splits: usize = args[2].parse().unwrap();
    let extent: usize = args[3].parse().unwrap();
    let bits: u32 = args[4].parse().unwrap();
    let (sn, sd): (i64, i64) = (args[5].parse().unwrap(), args[6].parse().unwrap());
    for seed in 1..=3u64 {
        let p = tiling(dims, splits, extent, bits, seed);
        let p = Problem {
            scale: Rational::new(sn, sd).unwrap(),
            ..p
        };
        let q = solve(
            &p,
            &SolveOptions {
                time_limit: Some(Duration::from_secs(20)),
                microlp: std::env::var("MICROLP").is_ok(),
            },
        )
        .unwrap();
        println!(
            "seed {seed}: arcs {} eqs {} vars {} subs {} nodes {} opt {} obj {:.4} lb {:.4} {:.4}s",
            p.lengths.len(),
            p.equalities.len(),
            q.variables,
            q.subproblems,
            q.nodes,
            q.optimal,
            q.objective.to_f64(),
            q.lower_bound.to_f64(),
            q.seconds
        );
    }
}
