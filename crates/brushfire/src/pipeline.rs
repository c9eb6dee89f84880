//! The one pipeline, for every kind of input: fires, torus cuts and
//! discovery, the reductions, validation, and their stage times.
//!
//! What differs between a hex mesh and a parametrization (how a fire burns,
//! how a torus is cut, whether the mesh is refined on the way) is behind
//! [`Terrain`]; [`run`] is the same for both.

use std::path::Path;
use std::time::{Duration, Instant};

use crate::cells::CellMesh;
use crate::complex::{discover, Complex, Discovered, ToroidalBlock};
use crate::error::{Error, InputError, InputErrorKind, InternalError, Location};
use crate::exact::Rational;
use crate::fire::{FireRule, Ignition, SerialCount};
use crate::ids::CellId;
use crate::reduce::{
    best_plans, realize_plan, reduce_best, Candidates, McPlusRule, Plan, ReductionRule, TieBreak,
};
use crate::search::{orders, Effort};
use crate::walls::Walls;

/// What to compute.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Also compute the base complex and its reduction.
    pub base_complex: bool,
    /// Run the validator on every complex (on by default; it is cheap).
    pub validate: bool,
    /// How many fire and reduction orders to try, keeping the smallest
    /// complexes ([`Effort`]; `Fast` is the paper's algorithms with one order).
    pub effort: Effort,
    /// The seed of `Effort::Best`'s pseudo-random start delays and tie orders.
    pub seed: u64,
    /// Which walls the MC⁺ keeps ([`McPlusRule`]): those a singular arc
    /// bounds (the default), or also those at a singular node.
    pub mc_plus_rule: McPlusRule,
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
    /// Sparse serial construction (paper Sec. 4.2 remark; hex meshes and
    /// parametrizations): fire sources one at a time, each traced to
    /// exhaustion, a source skipped unless needed to keep every sector at
    /// 180° or less. Replaces the search over ignition orders.
    pub serial: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            base_complex: false,
            validate: true,
            effort: Effort::Default,
            seed: 0,
            mc_plus_rule: McPlusRule::Arc,
            input_walls: false,
            max_tets: 4_000_000,
            split_self_adjacent: false,
            serial: false,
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
    /// Validation, including the check that a refinement keeps the
    /// input's volume.
    pub validate: Duration,
}

impl Stages {
    /// Add the times of `other` (a task that ran beside this one).
    fn add(&mut self, other: Stages) {
        self.trace += other.trace;
        self.build += other.build;
        self.reduce += other.reduce;
        self.validate += other.validate;
    }
}

/// What a fire leaves: the mesh it burnt (refined, for a parametrization),
/// the complex discovered after the torus cuts, and its walls.
pub(crate) struct Burnt<M> {
    /// The mesh the complex lives on.
    pub mesh: M,
    /// The complex.
    pub complex: Complex,
    /// Its walls, with their fire distances.
    pub walls: Walls,
    /// Edges the fire and the cuts split.
    pub splits: usize,
    /// What a sparse serial fire did with its sources.
    pub serial: Option<SerialCount>,
}

/// The complexes of one input, on the meshes they live on.
pub(crate) struct Run<M> {
    /// The mesh of the raw complex, the MC⁺ and the MC.
    pub mesh: M,
    /// The raw motorcycle complex (after torus cuts).
    pub raw: Complex,
    /// The motorcycle complex with walls at singularities kept.
    pub mc_plus: Complex,
    /// The fully reduced motorcycle complex.
    pub mc: Complex,
    /// The base complex and its reduction, on their own mesh, when asked
    /// for and computed.
    pub base: Option<(M, Complex, Complex)>,
    /// Facets burnt by the motorcycle fire and its torus cuts.
    pub facets_tagged: usize,
    /// Edge splits made by the motorcycle fire and its torus cuts.
    pub edge_splits: usize,
    /// What the motorcycle fire did with its sources, when it was sparse serial.
    pub serial: Option<SerialCount>,
    /// What could not be computed, and why.
    pub warnings: Vec<String>,
    /// Time per stage.
    pub stages: Stages,
}

/// What a fire burns: a hex mesh, or a parametrization whose tet mesh the
/// fire refines. The pipeline asks it to burn, to cut tori, and for the
/// mesh a complex lives on.
pub(crate) trait Terrain: Sync {
    /// The kind of mesh the complexes live on.
    type Cells: CellMesh + Sync;
    /// A handle on the mesh the complexes live on: the input itself, or a
    /// refinement of it.
    type Mesh<'a>: std::ops::Deref<Target = Self::Cells> + Send
    where
        Self: 'a;
    /// The state of one fire, kept for cutting tori.
    type Fire<'a>: Send
    where
        Self: 'a;
    /// True when fires refine the mesh, so that every fire has a mesh of
    /// its own (and only one ignition order is tried: the reductions
    /// compare candidates on one mesh).
    const REFINES: bool;

    /// The input's path, for messages.
    fn path(&self) -> &Path;
    /// Burn with `rule`, igniting the singularities in `ignition` order:
    /// the fire, the mesh it burnt and its walls (the boundary tagged).
    /// `None` when the fire would refine the mesh beyond `max_cells` cells.
    #[allow(clippy::type_complexity)]
    fn burn(
        &self,
        rule: FireRule,
        ignition: Ignition,
        max_cells: usize,
    ) -> Result<Option<(Self::Fire<'_>, Self::Mesh<'_>, Walls)>, InternalError>;
    /// Cut `tori` across their axes with `fire`, updating `mesh` and
    /// `walls`; returns how many blocks were cut.
    fn cut_tori<'a>(
        &'a self,
        fire: &mut Self::Fire<'a>,
        mesh: &mut Self::Mesh<'a>,
        walls: &mut Walls,
        tori: &[ToroidalBlock],
    ) -> Result<usize, InternalError>;
    /// Edges `fire` split.
    fn splits(&self, _fire: &Self::Fire<'_>) -> usize {
        0
    }
    /// What `fire` did with its sources, when it was sparse serial.
    fn serial_count(&self, _fire: &Self::Fire<'_>) -> Option<SerialCount> {
        None
    }
    /// The mesh and walls of the walls the input lists (MC3D's
    /// `--input-has-walls`), when it lists any. A listed wall that cannot
    /// be one is the input's error.
    fn given_walls(&self) -> Result<Option<(Self::Mesh<'_>, Walls)>, Error> {
        Ok(None)
    }
    /// Fill the caches the fires share (the canonical order), before fires
    /// run as parallel tasks: a task must never wait on a cache whose
    /// filling runs on the same thread pool.
    fn before_parallel_fires(&self) {}
    /// What validation will read of the input that no fire or discovery
    /// reads (a parametrization's exact total volume), computed beside the
    /// first fires on a core they leave free. Nothing the fires or
    /// discovery run may wait on what this fills, or a thread filling it
    /// could take such a task while it waits for its own parts.
    fn before_validation(&self) {}
    /// Check that a refined mesh keeps the input's exact volume (before its
    /// complexes are validated).
    fn check_refinement(&self, _mesh: &mut Self::Mesh<'_>) -> Result<(), InternalError> {
        Ok(())
    }
}

/// How many rounds of torus cutting to try before giving up.
const MAX_CUT_ROUNDS: usize = 8;

/// What [`burn`] leaves: the fire's state, the mesh it burnt and its walls.
type Fire<'a, T> = (<T as Terrain>::Fire<'a>, <T as Terrain>::Mesh<'a>, Walls);

/// Burn with `rule`, igniting in `ignition` order. `None` when the fire
/// would refine the mesh beyond `options.max_tets`.
fn burn<'a, T: Terrain>(
    terrain: &'a T,
    rule: FireRule,
    ignition: Ignition,
    options: &Options,
    stages: &mut Stages,
) -> Result<Option<Fire<'a, T>>, InternalError> {
    let what = match rule {
        FireRule::Motorcycle => "motorcycle fire",
        FireRule::BaseComplex => "base-complex fire",
    };
    log::info!("{}: {what} ({ignition:?})", terrain.path().display());
    let t = Instant::now();
    let burnt = terrain.burn(rule, ignition, options.max_tets)?;
    stages.trace += t.elapsed();
    Ok(burnt)
}

/// Burn with `rule`, then discover, cutting toroidal blocks and
/// discovering again until every block is a cuboid (and, with
/// `split_self_adjacent`, until no block meets itself). `None` when the fire
/// would refine the mesh beyond `options.max_tets`.
fn burn_and_discover<'a, T: Terrain>(
    terrain: &'a T,
    rule: FireRule,
    ignition: Ignition,
    options: &Options,
    stages: &mut Stages,
) -> Result<Option<Burnt<T::Mesh<'a>>>, InternalError> {
    match burn(terrain, rule, ignition, options, stages)? {
        Some(fire) => discover_cutting(terrain, fire, options, stages).map(Some),
        None => Ok(None),
    }
}

/// Discover the complex of a fire's walls, cutting toroidal blocks (and,
/// with `split_self_adjacent`, self-adjacent ones) and discovering again
/// until every block is a cuboid.
fn discover_cutting<'a, T: Terrain>(
    terrain: &'a T,
    (mut fire, mut mesh, mut walls): Fire<'a, T>,
    options: &Options,
    stages: &mut Stages,
) -> Result<Burnt<T::Mesh<'a>>, InternalError> {
    let serial = terrain.serial_count(&fire);
    if let Some(c) = serial {
        log::info!(
            "{}: sparse serial fire: {} sources, {} traced, {} skipped, {} already burnt",
            terrain.path().display(),
            c.sources,
            c.traced,
            c.skipped,
            c.burnt
        );
    }
    let t = Instant::now();
    let mut splits = 0;
    for _ in 0..MAX_CUT_ROUNDS {
        let tori = match discover(&*mesh, &walls)? {
            Discovered::Complex(mut c) => {
                let halve = if options.split_self_adjacent {
                    self_adjacent_blocks(&*mesh, &c)
                } else {
                    Vec::new()
                };
                if halve.is_empty() {
                    c.torus_splits = splits;
                    c.facet_cut = walls.cut_facets().to_vec();
                    // The walls burn no more: their distances are kept
                    // until the reductions, only where they are read.
                    walls.compact();
                    stages.build += t.elapsed();
                    let splits = terrain.splits(&fire);
                    return Ok(Burnt {
                        mesh,
                        complex: *c,
                        walls,
                        splits,
                        serial,
                    });
                }
                halve
            }
            Discovered::Tori(tori) => tori,
        };
        log::info!(
            "{}: cutting {} blocks",
            terrain.path().display(),
            tori.len()
        );
        splits += terrain.cut_tori(&mut fire, &mut mesh, &mut walls, &tori)?;
    }
    Err(InternalError::new(
        "discovery",
        format!("toroidal blocks remain after {MAX_CUT_ROUNDS} rounds of cutting"),
    ))
}

/// The motorcycle fire for each ignition order, as parallel tasks, then
/// the discovery of each fire whose walls neither an earlier fire of these
/// nor one of `earlier` left (a fire that burns the same facets at the same
/// distances as an earlier one gives the same complexes, and the earlier
/// one wins every tie), also as parallel tasks; results in order, one per
/// fire discovered. The stage times add up the tasks'. The terrain's shared
/// caches must be filled before.
#[allow(clippy::type_complexity)]
fn burn_all<'a, T: Terrain>(
    terrain: &'a T,
    ignitions: &[Ignition],
    earlier: &[&Walls],
    options: &Options,
    stages: &mut Stages,
) -> Vec<Result<Option<Burnt<T::Mesh<'a>>>, InternalError>> {
    use rayon::prelude::*;
    let fires: Vec<_> = ignitions
        .par_iter()
        .map(|&ignition| {
            let mut own = Stages::default();
            let fire = burn(terrain, FireRule::Motorcycle, ignition, options, &mut own);
            (fire, own)
        })
        .collect();
    let mut distinct: Vec<Result<Option<Fire<'a, T>>, InternalError>> = Vec::new();
    for (fire, own) in fires {
        stages.add(own);
        let seen = |w: &Walls| {
            earlier.contains(&w)
                || (distinct.iter()).any(|d| matches!(d, Ok(Some((_, _, v))) if v == w))
        };
        if !matches!(&fire, Ok(Some((_, _, w))) if seen(w)) {
            distinct.push(fire);
        }
    }
    if distinct.len() < ignitions.len() {
        log::info!(
            "{}: {} of {} fires burnt alike",
            terrain.path().display(),
            ignitions.len() - distinct.len(),
            ignitions.len()
        );
    }
    let runs: Vec<_> = distinct
        .into_par_iter()
        .map(|fire| {
            let mut own = Stages::default();
            let burnt = match fire {
                Ok(Some(fire)) => discover_cutting(terrain, fire, options, &mut own).map(Some),
                other => other.map(|_| None),
            };
            (burnt, own)
        })
        .collect();
    runs.into_iter()
        .map(|(burnt, own)| {
            stages.add(own);
            burnt
        })
        .collect()
}

/// The complex of the walls the input lists. Walls that do not cut the
/// mesh into cuboid blocks are the input's fault: whatever discovery finds
/// wrong is reported as an input error.
fn given_walls<'a, T: Terrain>(
    terrain: &'a T,
    stages: &mut Stages,
) -> Result<Option<Burnt<T::Mesh<'a>>>, Error> {
    let t = Instant::now();
    let Some((mesh, walls)) = terrain.given_walls()? else {
        return Ok(None);
    };
    let refused = |why: String| -> Error {
        InputError::new(
            terrain.path(),
            Location::File,
            InputErrorKind::BadWalls(why),
        )
        .into()
    };
    let complex = match discover(&*mesh, &walls) {
        Ok(Discovered::Complex(c)) => *c,
        Ok(Discovered::Tori(t)) => {
            return Err(refused(format!("they leave {} toroidal blocks", t.len())))
        }
        Err(e) => return Err(refused(e.message)),
    };
    stages.build += t.elapsed();
    Ok(Some(Burnt {
        mesh,
        complex,
        walls,
        splits: 0,
        serial: None,
    }))
}

/// Compute the raw motorcycle complex, its reductions MC⁺ and MC, and (when
/// asked) the base complex and its reduction, validating each.
///
/// The fires and tie orders tried follow `options.effort` ([`orders`]). On a
/// terrain that does not refine, the raw complex, the MC⁺ and the MC
/// reported are each the smallest found (so the MC⁺ and MC may come from
/// different raw complexes); where each fire refines a mesh of its own, the
/// fire whose MC⁺ and MC add up to the fewest blocks is kept whole. With
/// `options.input_walls`, the raw complex is that of the walls the input
/// lists instead of a fire's. Internal errors name the input.
pub(crate) fn run<'a, T: Terrain>(
    terrain: &'a T,
    options: &Options,
) -> Result<Run<T::Mesh<'a>>, Error> {
    run_stages(terrain, options).map_err(|e| e.in_file(terrain.path()))
}

/// [`run`], with internal errors not yet naming the input.
fn run_stages<'a, T: Terrain>(
    terrain: &'a T,
    options: &Options,
) -> Result<Run<T::Mesh<'a>>, Error> {
    let mut stages = Stages::default();
    let mut orders = orders(options.effort, options.seed, T::REFINES);
    if options.serial {
        orders.ignitions = vec![Ignition::Serial];
    }
    let (ignitions, ties) = (orders.ignitions.clone(), orders.ties.clone());
    let (ignitions, ties) = (&ignitions[..], &ties[..]);
    if T::REFINES && ignitions.len() > 1 && !options.input_walls {
        let mut best: Option<(Burnt<T::Mesh<'a>>, Complex, Complex)> = None;
        for &ignition in ignitions {
            let fire = burn_and_discover(
                terrain,
                FireRule::Motorcycle,
                ignition,
                options,
                &mut stages,
            )?;
            let Some(mut raw) = fire else {
                return Err(Error::Limit {
                    path: terrain.path().to_path_buf(),
                    fire: "motorcycle fire",
                    max_tets: options.max_tets,
                });
            };
            if options.validate {
                check_refinement(terrain, &mut raw.mesh, &mut stages)?;
            }
            let candidates = [(&raw.complex, &raw.walls)];
            let (plus, mc) = reduce_both(&*raw.mesh, &candidates, ties, options, &mut stages)?;
            let size = |p: &Complex, m: &Complex| (p.blocks.len() + m.blocks.len(), p.blocks.len());
            if best
                .as_ref()
                .is_none_or(|(_, p, m)| size(&plus, &mc) < size(p, m))
            {
                best = Some((raw, plus, mc));
            }
        }
        let (raw, mc_plus, mc) = best.expect("at least one fire");
        let base = base_complex(terrain, ties, options, &mut stages)?;
        return Ok(finish(raw, mc_plus, mc, base, stages));
    }
    let limit = || Error::Limit {
        path: terrain.path().to_path_buf(),
        fire: "motorcycle fire",
        max_tets: options.max_tets,
    };
    let mut raws = Vec::with_capacity(ignitions.len());
    let mut base_stages = Stages::default();
    let mut base = None;
    if options.input_walls {
        raws.push(
            given_walls(terrain, &mut stages)?
                .ok_or_else(|| InternalError::new("discovery", "the input lists no walls"))?,
        );
    } else {
        // The fires do not refine the mesh, so they run side by side: all
        // of them when `fit` keeps every order and no base complex is
        // asked for, else the first two (which `fit` never drops), then the
        // rest (beside the base complex).
        terrain.before_parallel_fires();
        let first = if orders.fit_keeps_all() && !options.base_complex {
            orders.ignitions.len()
        } else {
            orders.ignitions.len().min(2)
        };
        let (burnt, ()) = rayon::join(
            || {
                burn_all(
                    terrain,
                    &orders.ignitions[..first],
                    &[],
                    options,
                    &mut stages,
                )
            },
            || {
                if options.validate {
                    terrain.before_validation();
                }
            },
        );
        for burnt in burnt {
            raws.push(burnt?.ok_or_else(limit)?);
        }
        orders.fit(raws[0].complex.blocks.len());
        let rest = &orders.ignitions[first..];
        let earlier: Vec<&Walls> = raws.iter().map(|b| &b.walls).collect();
        let later = if T::REFINES || rest.is_empty() {
            burn_all(terrain, rest, &earlier, options, &mut stages)
        } else {
            // The base complex burns the same mesh: it runs beside these
            // fires (which leave a core free when there is one), so that it
            // is done, and its fire and discovery freed, before the
            // reductions start.
            let (later, b) = rayon::join(
                || burn_all(terrain, rest, &earlier, options, &mut stages),
                || base_complex(terrain, &orders.ties, options, &mut base_stages),
            );
            base = Some(b);
            later
        };
        drop(earlier);
        for burnt in later {
            raws.push(burnt?.ok_or_else(limit)?);
        }
    }
    let ties = &orders.ties[..];
    if options.validate {
        check_refinement(terrain, &mut raws[0].mesh, &mut stages)?;
    }
    let candidates: Vec<(&Complex, &Walls)> = raws.iter().map(|b| (&b.complex, &b.walls)).collect();
    log::info!(
        "{}: reducing{}",
        terrain.path().display(),
        if options.validate {
            " and validating"
        } else {
            ""
        }
    );
    let mesh: &T::Cells = &raws[0].mesh;
    let (reduced, base) = match base {
        Some(base) => (
            reduce_both(mesh, &candidates, ties, options, &mut stages),
            base,
        ),
        // No fire was left to run beside: the base complex runs beside the
        // reductions (a refined mesh's base-complex fire, one thread for
        // most of its time, beside the motorcycle complex's reductions and
        // validation, which are done long before that fire is).
        None => rayon::join(
            || reduce_both(mesh, &candidates, ties, options, &mut stages),
            || base_complex(terrain, ties, options, &mut base_stages),
        ),
    };
    let (mc_plus, mc) = reduced?;
    let base = base?;
    stages.add(base_stages);
    drop(candidates);
    let smallest = (0..raws.len())
        .min_by_key(|&i| raws[i].complex.blocks.len())
        .unwrap_or(0);
    let raw = raws.swap_remove(smallest);
    // The other fires' complexes are freed on another thread: thousands of
    // small lists take a while to free (TOY1_INPUT: 30 ms), and nothing
    // waits for them.
    let rest: Vec<(Complex, Walls)> = raws.into_iter().map(|b| (b.complex, b.walls)).collect();
    if !rest.is_empty() {
        rayon::spawn(move || drop(rest));
    }
    Ok(finish(raw, mc_plus, mc, base, stages))
}

/// [`Terrain::check_refinement`], timed as validation.
fn check_refinement<'a, T: Terrain>(
    terrain: &'a T,
    mesh: &mut T::Mesh<'a>,
    stages: &mut Stages,
) -> Result<(), InternalError> {
    let t = Instant::now();
    terrain.check_refinement(mesh)?;
    stages.validate += t.elapsed();
    Ok(())
}

/// The base complex and its reduction on their mesh, when asked for and
/// computed, with the warnings of a base complex that could not be.
type Base<M> = (Option<(M, Complex, Complex)>, Vec<String>);

/// The base complex and its reduction, when `options` ask for them.
fn base_complex<'a, T: Terrain>(
    terrain: &'a T,
    ties: &[TieBreak],
    options: &Options,
    stages: &mut Stages,
) -> Result<Base<T::Mesh<'a>>, Error> {
    let mut warnings = Vec::new();
    if !options.base_complex {
        return Ok((None, warnings));
    }
    match burn_and_discover(
        terrain,
        FireRule::BaseComplex,
        Ignition::Forward,
        options,
        stages,
    )? {
        Some(mut bc) => {
            if options.validate {
                check_refinement(terrain, &mut bc.mesh, stages)?;
            }
            let reduced = reduce_base(&*bc.mesh, &bc.complex, &bc.walls, ties, options, stages)?;
            Ok((Some((bc.mesh, bc.complex, reduced)), warnings))
        }
        None => {
            let warning = format!(
                "base complex not computed: its fire would refine the mesh beyond {} tets \
                 (walls of a parametrization that is not integer-grid need not close)",
                options.max_tets
            );
            log::warn!("{}: {warning}", terrain.path().display());
            warnings.push(warning);
            Ok((None, warnings))
        }
    }
}

/// The run of the fire `raw` was burnt by, with its reductions and the
/// base complex.
fn finish<M>(
    raw: Burnt<M>,
    mc_plus: Complex,
    mc: Complex,
    (base, warnings): Base<M>,
    stages: Stages,
) -> Run<M> {
    Run {
        mesh: raw.mesh,
        raw: raw.complex,
        mc_plus,
        mc,
        base,
        facets_tagged: raw.walls.burnt_count(),
        edge_splits: raw.splits,
        serial: raw.serial,
        warnings,
        stages,
    }
}

/// The blocks of `c` that meet themselves across a wall, described for a
/// torus cut across that wall's normal, their middle cell first so that the
/// cut halves them.
pub(crate) fn self_adjacent_blocks<M: CellMesh>(mesh: &M, c: &Complex) -> Vec<ToroidalBlock> {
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
        let mut cells: Vec<CellId> = (mesh.canonical().cells.iter().copied())
            .filter(|x| c.cell_block[x.index()] == a.block)
            .collect();
        let spans_mid = |x: &CellId| {
            let cell = mesh.cell_box(*x);
            let chart = c.cell_chart.get(x.index());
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
            .map(|x| c.cell_chart.get(x.index()).into_owned())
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

/// Validate the smallest of the candidates (raw complexes with their fires:
/// the one reported) and compute their MC⁺ and MC, each the smallest over
/// the candidates and tie orders, each validated (a reduction that is the
/// reported raw complex unchanged was validated as that: the MC⁺'s checks
/// are the raw complex's, the MC's a part of them).
/// The jobs (the raw complex's validation; the boards of the candidates,
/// then the games of both rules, then the MC⁺ and the MC, each rediscovered
/// and validated) run as parallel tasks: they share nothing but
/// read-only data (the mesh's caches are filled before), so the result is
/// the same as one after the other. Stage times add up the tasks.
fn reduce_both<M: CellMesh + Sync>(
    mesh: &M,
    candidates: &[(&Complex, &Walls)],
    ties: &[TieBreak],
    options: &Options,
    stages: &mut Stages,
) -> Result<(Complex, Complex), InternalError> {
    // Only the raw complex reported (the first with the fewest blocks, as
    // `run_stages` picks it) is validated: the other candidates are only
    // reduced, and their reductions are validated like any other.
    let reported = (0..candidates.len()).min_by_key(|&i| candidates[i].0.blocks.len());
    // Each rule rediscovers and validates its best plan.
    let one = |plan: Result<Plan, InternalError>, rule: ReductionRule, what: &str| {
        let mut own = Stages::default();
        let t = std::time::Instant::now();
        let r = realize_plan(mesh, candidates, plan?)?;
        own.reduce += t.elapsed();
        if r.unchanged.is_none() || r.unchanged != reported {
            check(
                mesh,
                &r.complex,
                what,
                rule != ReductionRule::Full && !options.serial && !options.input_walls,
                options,
                &mut own,
            )?;
        }
        Ok::<_, InternalError>((r.complex, own))
    };
    if options.validate {
        mesh.fill_caches();
    }
    let plus_rule = ReductionRule::McPlus(options.mc_plus_rule);
    let raw = || {
        let mut own = Stages::default();
        reported
            .into_iter()
            .try_for_each(|i| {
                // Sparse serial construction may leave a singular arc
                // inside a face (sectors up to 180°).
                let on_edges = !options.serial && !options.input_walls;
                check(
                    mesh,
                    candidates[i].0,
                    "raw motorcycle complex",
                    on_edges,
                    options,
                    &mut own,
                )
            })
            .map(|()| own)
    };
    // The games of both rules as one set of tasks, then (their boards
    // freed) the rediscovery and validation of each rule's best side by
    // side, so that neither is left alone at the end.
    let reduce = || {
        let t = std::time::Instant::now();
        let boards = Candidates::new(candidates, ties);
        let made = t.elapsed();
        let rules = [plus_rule, ReductionRule::Full];
        let ([plus, full], played) = best_plans(&boards, rules, ties, options.split_self_adjacent);
        drop(boards);
        let (plus, full) = rayon::join(
            move || one(plus, plus_rule, "MC+"),
            move || one(full, ReductionRule::Full, "MC"),
        );
        (made + played, plus, full)
    };
    let (raw, (made, plus, full)) = rayon::join(raw, reduce);
    let (raw, (mc_plus, a), (mc, b)) = (raw?, plus?, full?);
    stages.reduce += made;
    for s in [raw, a, b] {
        stages.reduce += s.reduce;
        stages.validate += s.validate;
    }
    Ok((mc_plus, mc))
}

/// Validate a base complex (burnt into `walls`), reduce it fully (the
/// smallest over the tie orders) and validate the result, unless it is the
/// base complex unchanged: its BC⁻.
fn reduce_base<M: CellMesh>(
    mesh: &M,
    bc: &Complex,
    walls: &Walls,
    ties: &[TieBreak],
    options: &Options,
    stages: &mut Stages,
) -> Result<Complex, InternalError> {
    check(mesh, bc, "base complex", true, options, stages)?;
    let t = std::time::Instant::now();
    let list = [(bc, walls)];
    let reduced = reduce_best(
        mesh,
        &Candidates::new(&list, ties),
        ReductionRule::Full,
        ties,
        options.split_self_adjacent,
    );
    stages.reduce += t.elapsed();
    let reduced = reduced?;
    if reduced.unchanged.is_none() {
        check(
            mesh,
            &reduced.complex,
            "reduced base complex",
            false,
            options,
            stages,
        )?;
    }
    Ok(reduced.complex)
}

/// Validate `complex` when `options` ask for it (with `singular_on_edges`,
/// also that its singularities lie on block edges), adding the time to
/// `stages`.
fn check<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    what: &str,
    singular_on_edges: bool,
    options: &Options,
    stages: &mut Stages,
) -> Result<(), InternalError> {
    if !options.validate {
        return Ok(());
    }
    let t = std::time::Instant::now();
    let report = if singular_on_edges {
        crate::validate::validate_singular_on_edges(mesh, complex)
    } else {
        crate::validate::validate(mesh, complex)
    };
    let r = report.into_result(what);
    stages.validate += t.elapsed();
    r
}
