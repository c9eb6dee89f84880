//! One run of the pipeline over an input, and its result: the five
//! complexes, each on the mesh it lives on.

use std::time::Instant;

use super::input::{Input, Source};
use crate::complex::Complex;
use crate::error::{InputError, InputErrorKind, Location, Result};
use crate::hex::HexMesh;
use crate::param::mesh::TetMesh;
use crate::pipeline::{Options, Run};
use crate::stats::Statistics;

/// Compute the complexes of `input`: the raw motorcycle complex, its
/// reductions MC⁺ and MC, and (with [`Options::base_complex`]) the base
/// complex and its reduction BC⁻, each validated unless
/// [`Options::validate`] is off.
///
/// Hex meshes and parametrizations go through the same pipeline; a
/// parametrization's tets are split where walls cross them, so its
/// complexes live on a refined mesh ([`MeshComplex`] keeps the two
/// together).
///
/// ```
/// use brushfire::{run, Input, Options, ReadOptions};
///
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.mesh");
/// let input = Input::read(path, &ReadOptions::default())?;
/// let options = Options { base_complex: true, ..Options::default() };
/// let complexes = run(&input, &options)?;
/// let blocks = &complexes.statistics().blocks;
/// assert_eq!((blocks.raw, blocks.mc_plus, blocks.mc), (5, 5, 3));
/// assert!(complexes.bc().is_some());
/// # Ok::<(), brushfire::Error>(())
/// ```
pub fn run(input: &Input, options: &Options) -> Result<Complexes> {
    let start = Instant::now();
    match input.source() {
        Source::Hex(mesh) => {
            let run = crate::pipeline::run(&**mesh, options)?;
            let statistics = Statistics::of(input, &**mesh, &run, start);
            let (parts, _, _) = Parts::of(run);
            Ok(Complexes {
                input: input.clone(),
                meshes: Meshes::Input,
                parts,
                statistics,
                split_self_adjacent: options.split_self_adjacent,
                mc_plus_rule: options.mc_plus_rule,
                serial: options.serial,
                input_walls: options.input_walls,
            })
        }
        Source::Param(param) => {
            if options.input_walls && param.walls.is_none() {
                return Err(InputError::new(
                    param.path(),
                    Location::File,
                    InputErrorKind::Unsupported("--input-walls: the file lists no walls".into()),
                )
                .into());
            }
            let run = crate::pipeline::run(&**param, options)?;
            let mut statistics = Statistics::of(input, &param.mesh, &run, start);
            statistics.add_parametrization(input, param, &run.mesh, run.edge_splits);
            let (parts, mc, bc) = Parts::of(run);
            Ok(Complexes {
                input: input.clone(),
                meshes: Meshes::Refined { mc, bc },
                parts,
                statistics,
                split_self_adjacent: options.split_self_adjacent,
                mc_plus_rule: options.mc_plus_rule,
                serial: options.serial,
                input_walls: options.input_walls,
            })
        }
    }
}

/// Which of the five complexes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Which {
    /// The raw motorcycle complex (after torus cuts).
    Raw,
    /// The motorcycle complex with walls at singularities kept (MC⁺).
    McPlus,
    /// The fully reduced motorcycle complex (MC).
    Mc,
    /// The base complex (BC).
    Bc,
    /// The reduced base complex (BC⁻).
    BcReduced,
}

impl Which {
    /// All five, in the order the paper's tables list them.
    pub const ALL: [Which; 5] = [
        Which::Bc,
        Which::BcReduced,
        Which::Raw,
        Which::McPlus,
        Which::Mc,
    ];

    /// A short name: `BC`, `BC-`, `raw`, `MC+`, `MC`.
    pub fn name(self) -> &'static str {
        match self {
            Which::Raw => "raw",
            Which::McPlus => "MC+",
            Which::Mc => "MC",
            Which::Bc => "BC",
            Which::BcReduced => "BC-",
        }
    }
}

/// The complexes of a run, without their meshes.
#[derive(Debug)]
struct Parts {
    raw: Complex,
    mc_plus: Complex,
    mc: Complex,
    base: Option<(Complex, Complex)>,
}

impl Parts {
    /// The complexes of `run`, and the meshes of the motorcycle complexes
    /// and of the base complexes.
    fn of<M>(run: Run<M>) -> (Parts, M, Option<M>) {
        let (bc_mesh, base) = match run.base {
            Some((m, bc, bcr)) => (Some(m), Some((bc, bcr))),
            None => (None, None),
        };
        let parts = Parts {
            raw: run.raw,
            mc_plus: run.mc_plus,
            mc: run.mc,
            base,
        };
        (parts, run.mesh, bc_mesh)
    }
}

/// Where the complexes live.
#[derive(Debug)]
enum Meshes {
    /// On the input's hex mesh.
    Input,
    /// On the refinements of the input's tet mesh that the fires made.
    Refined {
        mc: Box<TetMesh>,
        bc: Option<Box<TetMesh>>,
    },
}

/// The complexes of one input, each with the mesh it lives on, and the
/// run's statistics.
///
/// ```
/// use brushfire::{generate, run, Options, Which};
///
/// let input = generate::torus(12, 1).input(1)?;
/// let complexes = run(&input, &Options::default())?;
/// for which in [Which::Raw, Which::McPlus, Which::Mc] {
///     let c = complexes.get(which).expect("always computed");
///     assert!(brushfire::validate(&c).is_valid());
/// }
/// assert_eq!(complexes.raw().complex().torus_splits(), 1);
/// assert!(complexes.bc().is_none());
/// # Ok::<(), brushfire::Error>(())
/// ```
#[derive(Debug)]
pub struct Complexes {
    input: Input,
    meshes: Meshes,
    parts: Parts,
    statistics: Statistics,
    split_self_adjacent: bool,
    /// The rule the MC⁺ was reduced by.
    mc_plus_rule: crate::McPlusRule,
    /// True for a sparse serial construction.
    serial: bool,
    /// True when the raw complex came from the input's walls.
    input_walls: bool,
}

impl Complexes {
    /// One of the complexes, on its mesh; the base complexes only when
    /// computed.
    pub fn get(&self, which: Which) -> Option<MeshComplex<'_>> {
        let p = &self.parts;
        let complex = match which {
            Which::Raw => &p.raw,
            Which::McPlus => &p.mc_plus,
            Which::Mc => &p.mc,
            Which::Bc => &p.base.as_ref()?.0,
            Which::BcReduced => &p.base.as_ref()?.1,
        };
        let mesh = match (&self.meshes, self.input.source()) {
            (Meshes::Input, Source::Hex(mesh)) => MeshRef::Hex(mesh),
            (Meshes::Refined { mc, bc }, _) => MeshRef::Tet(match which {
                Which::Bc | Which::BcReduced => bc.as_ref()?,
                _ => mc,
            }),
            (Meshes::Input, Source::Param(_)) => return None,
        };
        Some(MeshComplex {
            which,
            complex,
            mesh,
            input: &self.input,
            split_self_adjacent: self.split_self_adjacent,
            singular_on_edges: which == Which::Bc
                || (!self.serial
                    && !self.input_walls
                    && matches!(which, Which::Raw | Which::McPlus)),
        })
    }

    /// The raw motorcycle complex.
    pub fn raw(&self) -> MeshComplex<'_> {
        self.always(Which::Raw)
    }

    /// The MC⁺: walls at singularities kept.
    pub fn mc_plus(&self) -> MeshComplex<'_> {
        self.always(Which::McPlus)
    }

    /// The MC: fully reduced.
    pub fn mc(&self) -> MeshComplex<'_> {
        self.always(Which::Mc)
    }

    /// The base complex, when computed.
    pub fn bc(&self) -> Option<MeshComplex<'_>> {
        self.get(Which::Bc)
    }

    /// The reduced base complex BC⁻, when computed.
    pub fn bc_reduced(&self) -> Option<MeshComplex<'_>> {
        self.get(Which::BcReduced)
    }

    fn always(&self, which: Which) -> MeshComplex<'_> {
        self.get(which)
            .expect("the motorcycle complexes are always computed")
    }

    /// The complexes computed, in [`Which::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = MeshComplex<'_>> {
        Which::ALL.into_iter().filter_map(|w| self.get(w))
    }

    /// The input.
    pub fn input(&self) -> &Input {
        &self.input
    }

    /// The statistics of the run: block and element counts, stage times.
    pub fn statistics(&self) -> &Statistics {
        &self.statistics
    }

    /// What could not be computed, and why (a base complex too large).
    pub fn warnings(&self) -> &[String] {
        &self.statistics.warnings
    }

    /// Check what every run must keep: MC ≤ MC⁺ ≤ raw, BC⁻ ≤ BC, raw ≤ BC
    /// without torus cuts, and the reduced complexes irreducible under
    /// their rules. For tests.
    #[doc(hidden)]
    pub fn check_invariants(&self, keep_apart: bool) -> std::result::Result<(), String> {
        let p = &self.parts;
        let base = p.base.as_ref().map(|(bc, bcr)| (bc, bcr));
        super::invariants::check(
            self.input.name(),
            [&p.raw, &p.mc_plus, &p.mc],
            base,
            self.mc_plus_rule,
            keep_apart,
        )
    }
}

/// The mesh a complex lives on: the input hex mesh, or a (refined) tet mesh.
#[derive(Clone, Copy, Debug)]
pub(crate) enum MeshRef<'a> {
    /// A hex mesh.
    Hex(&'a HexMesh),
    /// A tet mesh.
    Tet(&'a TetMesh),
}

/// Call `$body` with `$m` bound to the concrete mesh of a [`MeshRef`].
macro_rules! with_mesh {
    ($mesh:expr, $m:ident => $body:expr) => {
        match $mesh {
            $crate::api::run::MeshRef::Hex($m) => $body,
            $crate::api::run::MeshRef::Tet($m) => $body,
        }
    };
}
pub(crate) use with_mesh;

/// A complex together with the mesh it lives on (and the input it came
/// from): what [`validate`](crate::validate), [`write`](crate::write) and
/// the pictures take.
#[derive(Clone, Copy, Debug)]
pub struct MeshComplex<'a> {
    which: Which,
    complex: &'a Complex,
    mesh: MeshRef<'a>,
    input: &'a Input,
    split_self_adjacent: bool,
    /// True when its singular arcs and nodes must lie on block edges (the
    /// raw complex and the MC⁺ of a run without sparse serial construction,
    /// and the base complex).
    singular_on_edges: bool,
}

impl<'a> MeshComplex<'a> {
    /// A complex on its mesh, made by a run with or without
    /// `split_self_adjacent`.
    pub(crate) fn new(
        which: Which,
        complex: &'a Complex,
        mesh: MeshRef<'a>,
        input: &'a Input,
        split_self_adjacent: bool,
    ) -> MeshComplex<'a> {
        MeshComplex {
            which,
            complex,
            mesh,
            input,
            split_self_adjacent,
            singular_on_edges: false,
        }
    }

    /// True when its singular arcs and nodes must lie on block edges.
    pub(crate) fn singular_on_edges(&self) -> bool {
        self.singular_on_edges
    }

    /// True when the run that made it split self-adjacent blocks.
    pub(crate) fn split_self_adjacent(&self) -> bool {
        self.split_self_adjacent
    }

    /// Which complex this is.
    pub fn which(&self) -> Which {
        self.which
    }

    /// The complex.
    pub fn complex(&self) -> &'a Complex {
        self.complex
    }

    /// Cells of the mesh it lives on (for a parametrization, the refined
    /// tets).
    pub fn cell_count(&self) -> usize {
        use crate::cells::CellMesh;
        with_mesh!(self.mesh, m => m.cell_count())
    }

    /// The input it came from.
    pub fn input(&self) -> &'a Input {
        self.input
    }

    /// The mesh it lives on.
    pub(crate) fn mesh(&self) -> MeshRef<'a> {
        self.mesh
    }
}
