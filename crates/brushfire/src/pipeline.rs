//! The parts of the pipeline shared by every input kind: cutting tori until
//! discovery yields cuboids, the five complexes, and their stage times.

use std::time::Duration;

use crate::cells::CellMesh;
use crate::complex::{discover, Complex, Discovered, ToroidalBlock};
use crate::error::InternalError;
use crate::exact::Rational;
use crate::ids::CellId;
use crate::reduce::{reduce_best, ReductionRule, TieBreak};
use crate::walls::Walls;

/// What to compute.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Also compute the base complex and its reduction.
    pub base_complex: bool,
    /// Run the validator on every complex (on by default; it is cheap).
    pub validate: bool,
    /// Explore both fire ignition orders and every reduction tie order, and
    /// keep the smallest complexes (on by default). Off: one fire, one order,
    /// as the paper states the algorithms.
    pub search: bool,
    /// For parametrizations: build the raw complex from the walls the file
    /// lists instead of a fire (MC3D's `--input-has-walls`).
    pub input_walls: bool,
    /// For parametrizations: the most tets a fire may refine the mesh to.
    /// A base-complex fire that needs more is dropped with a warning (in a
    /// parametrization that is not integer-grid, its walls need not close);
    /// a motorcycle fire that needs more is an error.
    pub max_tets: usize,
    /// Leave no block adjacent to itself: cut each block a torus cut left
    /// self-adjacent once more (halving it), and never remove a wall whose
    /// removal would make a block meet itself.
    pub split_self_adjacent: bool,
    /// For parametrizations: when to sanitize (paper Sec. 6) before the fire.
    pub sanitize: crate::param::input::Sanitize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            base_complex: false,
            validate: true,
            search: true,
            input_walls: false,
            max_tets: 4_000_000,
            split_self_adjacent: false,
            sanitize: crate::param::input::Sanitize::Auto,
        }
    }
}

/// Wall-clock time per stage.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stages {
    /// The fires.
    pub trace: Duration,
    /// Discovery, including torus cuts.
    pub build: Duration,
    /// Reduction, including rediscovery.
    pub reduce: Duration,
    /// Validation.
    pub validate: Duration,
}

/// The complexes of one input.
#[derive(Debug)]
pub struct Complexes {
    /// The raw motorcycle complex (after torus cuts).
    pub raw: Complex,
    /// The motorcycle complex with walls at singularities kept.
    pub mc_plus: Complex,
    /// The fully reduced motorcycle complex.
    pub mc: Complex,
    /// The base complex, when asked for.
    pub bc: Option<Complex>,
    /// The reduced base complex, when asked for.
    pub bc_reduced: Option<Complex>,
    /// Facets burnt by the motorcycle fire and its torus cuts.
    pub facets_tagged: usize,
    /// Time per stage.
    pub stages: Stages,
}

/// How many rounds of torus cutting to try before giving up.
const MAX_CUT_ROUNDS: usize = 8;

/// Discover the complex of `walls`, cutting toroidal blocks with `cut` and
/// discovering again until every block is a cuboid (and, with
/// `split_self_adjacent`, until no block meets itself). `cut` returns how
/// many blocks it cut.
pub fn build_cutting_tori<M: CellMesh>(
    mesh: &M,
    walls: &mut Walls,
    split_self_adjacent: bool,
    mut cut: impl FnMut(&mut Walls, &[ToroidalBlock]) -> Result<usize, InternalError>,
) -> Result<Complex, InternalError> {
    let mut splits = 0;
    for _ in 0..MAX_CUT_ROUNDS {
        match discover(mesh, walls)? {
            Discovered::Complex(mut c) => {
                let halve = if split_self_adjacent {
                    self_adjacent_blocks(mesh, &c)
                } else {
                    Vec::new()
                };
                if halve.is_empty() {
                    c.torus_splits = splits;
                    return Ok(*c);
                }
                splits += cut(walls, &halve)?;
            }
            Discovered::Tori(tori) => splits += cut(walls, &tori)?,
        }
    }
    Err(InternalError::new(
        "discovery",
        format!("toroidal blocks remain after {MAX_CUT_ROUNDS} rounds of cutting"),
    ))
}

/// The blocks of `c` that meet themselves across a wall, described for a
/// torus cut across that wall's normal, their middle cell first so that the
/// cut halves them.
pub fn self_adjacent_blocks<M: CellMesh>(mesh: &M, c: &Complex) -> Vec<ToroidalBlock> {
    let mut out: Vec<ToroidalBlock> = Vec::new();
    for w in &c.walls {
        let [Some(a), Some(b)] = w.sides else {
            continue;
        };
        if a.block != b.block || out.iter().any(|t| t.block == a.block) {
            continue;
        }
        let axis = a.face.axis();
        let mid = &c.blocks[a.block.index()].dims[axis.index()] / &Rational::from_int(2);
        let mut cells: Vec<CellId> = (0..mesh.cell_count())
            .map(CellId::new)
            .filter(|x| c.cell_block[x.index()] == a.block)
            .collect();
        let spans_mid = |x: &CellId| {
            let cell = mesh.cell_box(*x);
            let chart = &c.cell_chart[x.index()];
            let [p, q] = [chart.apply(&cell[0]), chart.apply(&cell[1])];
            let (lo, hi) = (
                p[axis.index()].clone().min(q[axis.index()].clone()),
                p[axis.index()].clone().max(q[axis.index()].clone()),
            );
            lo <= mid && mid <= hi
        };
        if let Some(i) = cells.iter().position(spans_mid) {
            cells.swap(0, i);
        }
        let charts = cells
            .iter()
            .map(|x| c.cell_chart[x.index()].clone())
            .collect();
        out.push(ToroidalBlock {
            block: a.block,
            cells,
            charts,
            axis,
        });
    }
    out
}

/// Validate the candidates (raw complexes with their fires) and compute
/// their MC⁺ and MC, each the smallest over the tie orders, each validated.
/// The three jobs (the candidates' validation, the MC⁺, the MC) run as
/// parallel tasks: they share nothing but read-only data (the mesh's caches
/// are filled before), so the result is the same as one after the other.
/// Stage times add up the tasks.
pub fn reduce_both<M: CellMesh + Sync>(
    mesh: &M,
    candidates: &[(&Complex, &Walls)],
    ties: &[TieBreak],
    options: &Options,
    stages: &mut Stages,
) -> Result<(Complex, Complex), InternalError> {
    let one = |rule: ReductionRule, what: &str| {
        let mut own = Stages::default();
        let t = std::time::Instant::now();
        let c = reduce_best(mesh, candidates, rule, ties, options.split_self_adjacent)?;
        own.reduce += t.elapsed();
        check(mesh, &c, what, options, &mut own)?;
        Ok::<_, InternalError>((c, own))
    };
    if options.validate {
        mesh.fill_caches();
    }
    let raw = || {
        let mut own = Stages::default();
        candidates
            .iter()
            .try_for_each(|(raw, _)| check(mesh, raw, "raw motorcycle complex", options, &mut own))
            .map(|()| own)
    };
    let ((raw, plus), full) = rayon::join(
        || rayon::join(raw, || one(ReductionRule::KeepSingularWalls, "MC+")),
        || one(ReductionRule::Full, "MC"),
    );
    let (raw, (mc_plus, a), (mc, b)) = (raw?, plus?, full?);
    for s in [raw, a, b] {
        stages.reduce += s.reduce;
        stages.validate += s.validate;
    }
    Ok((mc_plus, mc))
}

/// Validate a base complex (burnt into `walls`), reduce it fully (the
/// smallest over the tie orders) and validate the result: its BC⁻.
pub fn reduce_base<M: CellMesh>(
    mesh: &M,
    bc: &Complex,
    walls: &Walls,
    ties: &[TieBreak],
    options: &Options,
    stages: &mut Stages,
) -> Result<Complex, InternalError> {
    check(mesh, bc, "base complex", options, stages)?;
    let t = std::time::Instant::now();
    let reduced = reduce_best(
        mesh,
        &[(bc, walls)],
        ReductionRule::Full,
        ties,
        options.split_self_adjacent,
    );
    stages.reduce += t.elapsed();
    let reduced = reduced?;
    check(mesh, &reduced, "reduced base complex", options, stages)?;
    Ok(reduced)
}

/// Validate `complex` when `options` ask for it, adding the time to `stages`.
pub fn check<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    what: &str,
    options: &Options,
    stages: &mut Stages,
) -> Result<(), InternalError> {
    if !options.validate {
        return Ok(());
    }
    let t = std::time::Instant::now();
    let r = crate::validate::validate(mesh, complex).into_result(what);
    stages.validate += t.elapsed();
    r
}
