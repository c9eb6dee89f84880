//! One complex to one hex mesh: the sizing's scale, the quantization, σ,
//! the extraction, every check, quality, smoothing and (for a tet mesh)
//! the integer-grid map, each timed.

use std::time::{Duration, Instant};

use serde::Serialize;

use super::check::{check, euler_characteristics, CheckReport, Expected};
use super::collapse::too_short;
use super::embed::Embedded;
use super::extract::{extract, Extracted};
use super::failure::EdgeValence;
use super::igm::materialize;
use super::igm_map::Igm;
use super::layout::{Layout, Sides};
use super::mesh::BlockMesh;
use super::parametric::{check_counts, check_lengths, ParametricViolation};
use super::quality::QualityStats;
use super::quantize::{self, Equality, Problem, SolveOptions};
use super::sigma::BlockSigma;
use super::smooth::{smooth, BoundarySurface};
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::{Error, InternalError};
use crate::exact::Rational;
use crate::param::mesh::TetMesh;

/// How fine the hexes are: the scale `s` of the objective
/// `Σ_a (ℓ_a − s·‖a‖)²`, where `‖a‖` is an arc's exact parametric length.
#[derive(Clone, Debug, PartialEq)]
pub enum Sizing {
    /// This `s`; 1 is the parametrization's own unit (what an extractor
    /// such as HexEx would make of it).
    Scale(Rational),
    /// About this many hexes: `s = ∛(N / parametric volume)`.
    TargetHexes(u64),
    /// `s = 0`: as few hexes as the complex allows.
    Coarsest,
}

/// Which complex is quantized.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum QuantizedComplex {
    /// The MC⁺ (walls at singularities kept), with no block meeting itself.
    #[default]
    McPlus,
    /// The fully reduced MC: fewer blocks, arcs of T-junctions everywhere.
    Mc,
}

/// What to make.
#[derive(Clone, Debug)]
pub struct HexMeshOptions {
    /// How fine.
    pub sizing: Sizing,
    /// Of which complex.
    pub complex: QuantizedComplex,
    /// Rounds of smoothing (0: none).
    pub smooth: usize,
    /// How long the quantization may search before it takes the best
    /// solution found (and reports the gap to its bound).
    pub solver_time: Duration,
    /// Also make the integer-grid map ψ = σ∘φ on a refinement of the tet
    /// mesh (parametrizations only; a hex mesh is its own).
    pub igm: bool,
    /// The most hexes to make: lengths that would make more are refused
    /// before any hex is made ([`Error::HexLimit`]).
    pub max_hexes: u64,
}

impl Default for HexMeshOptions {
    fn default() -> Self {
        HexMeshOptions {
            sizing: Sizing::Scale(Rational::ONE),
            complex: QuantizedComplex::McPlus,
            smooth: 0,
            solver_time: Duration::from_secs(60),
            igm: false,
            max_hexes: 20_000_000,
        }
    }
}

/// Seconds per step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct HexMeshSeconds {
    /// Reading the complex as rectangles.
    pub layout: f64,
    /// The integer program.
    pub quantize: f64,
    /// σ and the extraction.
    pub extract: f64,
    /// The parametric and combinatorial checks.
    pub check: f64,
    /// Smoothing.
    pub smooth: f64,
    /// The integer-grid map, with its checks.
    pub igm: f64,
}

/// The `hexmesh` statistics (the same fields whatever was asked for, so
/// that they flatten into fixed CSV columns).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct HexMeshStatistics {
    /// The complex quantized.
    pub complex: QuantizedComplex,
    /// Its blocks.
    pub blocks: usize,
    /// The scale `s` used.
    pub scale: f64,
    /// Its arcs.
    pub arcs: usize,
    /// The quantization's unknowns: arcs, pieces of arcs where boundary
    /// walls are cut into rectangles, and those cuts.
    pub segments: usize,
    /// Times the quantization ran: more than once when lengths of 1 would
    /// have glued hexes that are no neighbours (a ring of one or two
    /// blocks, a closed arc, parallel unit arcs) and arcs were cut into
    /// pieces that must each be at least 1.
    pub rounds: usize,
    /// Independent subproblems after merging segments forced equal.
    pub subproblems: usize,
    /// Unknowns after that merging.
    pub variables: usize,
    /// `Σ (ℓ − s·‖·‖)²` over the segments.
    pub objective: f64,
    /// A proven lower bound on it.
    pub lower_bound: f64,
    /// True when the quantization is proven optimal.
    pub optimal: bool,
    /// `(objective − bound) / objective` (0 when optimal).
    pub gap: f64,
    /// Hexes.
    pub hexes: usize,
    /// Vertices.
    pub vertices: usize,
    /// The counts the combinatorial checks found.
    pub check: CheckReport,
    /// Scaled Jacobians as extracted.
    pub quality: QualityStats,
    /// Rounds of smoothing run.
    pub smooth_rounds: usize,
    /// Scaled Jacobians after smoothing (as extracted when no round ran).
    pub smoothed: QualityStats,
    /// Tets of the integer-grid map, when made.
    pub igm_tets: Option<usize>,
    /// Tets of the tet mesh the integer-grid map had to split.
    pub igm_split_tets: Option<usize>,
    /// Blocks on which σ is affine, whose tets are kept whole.
    pub igm_whole_blocks: Option<usize>,
    /// Seconds per step.
    pub seconds: HexMeshSeconds,
}

/// A hex mesh with its statistics, and the integer-grid map when asked for.
#[derive(Debug)]
pub struct HexMeshResult {
    /// The hexes.
    pub mesh: BlockMesh,
    /// What it took and what came out.
    pub statistics: HexMeshStatistics,
    /// ψ = σ∘φ on a refinement of the tet mesh.
    pub(crate) igm: Option<Igm>,
}

/// How many times quantization may lengthen arcs that glue hexes.
const MAX_ROUNDS: usize = 16;

/// The quantization of `layout` at scale `scale`.
fn solve(
    layout: &Layout,
    scale: &Rational,
    time: Duration,
) -> Result<quantize::Quantization, InternalError> {
    let problem = Problem {
        lengths: layout.segments.iter().map(|s| s.length.clone()).collect(),
        scale: scale.clone(),
        equalities: layout
            .equalities
            .iter()
            .map(|[lhs, rhs]| Equality {
                lhs: lhs.clone(),
                rhs: rhs.clone(),
            })
            .collect(),
    };
    let options = SolveOptions {
        time_limit: Some(time),
    };
    quantize::solve(&problem, &options)
        .map_err(|e| InternalError::new("quantization", e.to_string()))
}

/// The scale a sizing asks for on a mesh of parametric volume `volume`.
fn scale_of(sizing: &Sizing, volume: &Rational) -> Rational {
    match sizing {
        Sizing::Scale(s) => s.clone(),
        Sizing::Coarsest => Rational::ZERO,
        Sizing::TargetHexes(n) => {
            let s = (*n as f64 / volume.to_f64()).cbrt();
            Rational::parse(&format!("{s:.9e}")).unwrap_or(Rational::ONE)
        }
    }
}

fn failed(v: ParametricViolation) -> InternalError {
    InternalError::new("hex meshing", v.to_string())
}

/// A complex quantized: its rectangles, its segments' lengths and every
/// block's σ.
pub(crate) struct Quantized {
    pub layout: Layout,
    pub lengths: Vec<u64>,
    pub sigmas: Vec<BlockSigma>,
}

impl Quantized {
    /// σ of every block of `complex` for the segment lengths `lengths`,
    /// after P1.
    pub fn new(
        complex: &Complex,
        layout: Layout,
        lengths: Vec<u64>,
    ) -> Result<Self, InternalError> {
        check_lengths(&layout, &lengths).map_err(failed)?;
        let sigmas = (0..complex.blocks.len())
            .map(|b| BlockSigma::new(complex, &layout, b, &lengths))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Quantized {
            layout,
            lengths,
            sigmas,
        })
    }

    /// The hexes the lengths make, `Σ_b L_u·L_v·L_w` (saturating).
    pub fn hex_count(&self) -> u128 {
        self.sigmas
            .iter()
            .map(|s| {
                s.size
                    .iter()
                    .fold(1u128, |p, &l| p.saturating_mul(l as u128))
            })
            .fold(0, u128::saturating_add)
    }

    /// Per arc, its quantized length: its segments' sum.
    pub fn arc_lengths(&self) -> Vec<u64> {
        self.layout
            .arc_segments
            .iter()
            .map(|segments| segments.iter().map(|&s| self.lengths[s]).sum())
            .collect()
    }

    /// The hexes, after P3.
    pub fn extract<M: Embedded>(
        &self,
        mesh: &M,
        complex: &Complex,
    ) -> Result<Extracted, InternalError> {
        let out = extract(mesh, complex, &self.layout, &self.sigmas, &self.lengths)?;
        check_counts(complex, &self.layout, &self.sigmas, &self.lengths, &out).map_err(failed)?;
        Ok(out)
    }
}

/// What the combinatorial checks expect of the hexes of `complex` over
/// `mesh`: the mesh's Euler characteristics, and along every singular arc
/// irregular edges of the arc's valence.
fn expected<M: CellMesh>(mesh: &M, complex: &Complex, out: &Extracted) -> Expected {
    let euler = euler_characteristics(mesh);
    let singular_edges = out
        .singular_edges
        .iter()
        .map(|&(a, edge)| {
            let arc = &complex.arcs[a.index()];
            let valence = arc.sectors.iter().map(|s| s.quarter_turns).sum();
            (
                edge,
                EdgeValence {
                    valence,
                    boundary: arc.boundary,
                },
            )
        })
        .collect();
    Expected {
        euler_volume: euler.volume,
        euler_boundary: euler.boundary,
        singular_edges,
    }
}

/// The hex mesh of `complex` over `mesh`; `tets` is the same mesh when it
/// is a tet mesh (for the integer-grid map).
pub(crate) fn hexmesh_of<M: Embedded>(
    mesh: &M,
    tets: Option<&TetMesh>,
    complex: &Complex,
    options: &HexMeshOptions,
) -> Result<HexMeshResult, Error> {
    let mut seconds = HexMeshSeconds::default();
    let t = Instant::now();
    let sides = Sides::new(mesh, complex)?;
    seconds.layout = t.elapsed().as_secs_f64();
    let scale = scale_of(&options.sizing, &mesh.total_volume());
    // Quantize, and again with arcs cut into pieces wherever lengths of 1
    // would glue hexes that are no neighbours.
    let mut pieces = vec![1u32; complex.arcs.len()];
    let mut rounds = 0;
    let (solved, quantized) = loop {
        let t = Instant::now();
        let layout = Layout::of(&sides, complex, &pieces)?;
        seconds.layout += t.elapsed().as_secs_f64();
        log::info!(
            "hex mesh: quantizing {} segments of {} arcs (round {})",
            layout.segments.len(),
            complex.arcs.len(),
            rounds + 1
        );
        let t = Instant::now();
        let solved = solve(&layout, &scale, options.solver_time)?;
        seconds.quantize += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let quantized = Quantized::new(complex, layout, solved.lengths.clone())?;
        seconds.extract += t.elapsed().as_secs_f64();
        let short = too_short(complex, &sides, &quantized.arc_lengths(), &quantized.sigmas);
        rounds += 1;
        if short.is_empty() {
            break (solved, quantized);
        }
        if rounds == MAX_ROUNDS {
            return Err(InternalError::new(
                "quantization",
                format!("lengths still glue hexes after {MAX_ROUNDS} rounds"),
            )
            .into());
        }
        for (a, n) in short {
            pieces[a] = pieces[a].max(n);
        }
    };
    let hexes = quantized.hex_count();
    if hexes > u128::from(options.max_hexes) {
        return Err(Error::HexLimit {
            path: Default::default(),
            hexes,
            max_hexes: options.max_hexes,
        });
    }
    log::info!("hex mesh: extracting {hexes} hexes");
    let t = Instant::now();
    let out = quantized.extract(mesh, complex)?;
    seconds.extract += t.elapsed().as_secs_f64();

    let t = Instant::now();
    let expected = expected(mesh, complex, &out);
    let mut hexes = BlockMesh {
        positions: out.positions,
        hexes: out.hexes,
        hex_block: out.hex_block,
        hex_grid: out.hex_grid,
        vertex_singular: out.vertex_singular,
    };
    let report =
        check(&hexes, &expected).map_err(|f| InternalError::new("hex meshing", f.to_string()))?;
    let quality = QualityStats::of(&hexes);
    seconds.check = t.elapsed().as_secs_f64();

    if options.smooth > 0 {
        log::info!("hex mesh: smoothing, {} rounds", options.smooth);
    }
    let t = Instant::now();
    let smoothed = if options.smooth > 0 {
        let surface = BoundarySurface::of_cell_mesh(mesh);
        let r = smooth(&mut hexes, options.smooth, &surface)
            .map_err(|f| InternalError::new("smoothing", f.to_string()))?;
        r.after
    } else {
        quality
    };
    seconds.smooth = t.elapsed().as_secs_f64();

    if options.igm && tets.is_some() {
        log::info!("hex mesh: the integer-grid map");
    }
    let t = Instant::now();
    let igm = match (options.igm, tets) {
        (true, Some(tets)) => Some(materialize(
            tets,
            complex,
            &quantized.layout,
            &quantized.sigmas,
        )?),
        _ => None,
    };
    seconds.igm = t.elapsed().as_secs_f64();

    let objective = solved.objective.to_f64();
    let lower_bound = solved.lower_bound.to_f64();
    let statistics = HexMeshStatistics {
        complex: options.complex,
        blocks: complex.blocks.len(),
        scale: scale.to_f64(),
        arcs: complex.arcs.len(),
        segments: quantized.layout.segments.len(),
        rounds,
        subproblems: solved.subproblems,
        variables: solved.variables,
        objective,
        lower_bound,
        optimal: solved.optimal,
        gap: if solved.optimal || objective <= 0.0 {
            0.0
        } else {
            ((objective - lower_bound) / objective).max(0.0)
        },
        hexes: hexes.hex_count(),
        vertices: hexes.vertex_count(),
        check: report,
        quality,
        smooth_rounds: options.smooth,
        smoothed,
        igm_tets: igm.as_ref().map(|g| g.tets.len()),
        igm_split_tets: igm.as_ref().map(|g| g.split_tets),
        igm_whole_blocks: igm.as_ref().map(|g| g.whole_blocks),
        seconds,
    };
    Ok(HexMeshResult {
        mesh: hexes,
        statistics,
        igm,
    })
}
