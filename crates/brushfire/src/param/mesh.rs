//! A tet mesh with a chart per tet, fixed in shape: the [`CellMesh`] that
//! discovery, reduction, validation and output see.
//!
//! The same type holds the input (where it checks that the parametrization
//! is valid and exactly seamless) and every refinement the fire makes.

use std::borrow::Cow;
use std::sync::atomic::{AtomicU8, Ordering::Relaxed};

use rayon::prelude::*;

use rustc_hash::{FxHashMap, FxHashSet};
use std::path::{Path, PathBuf};

use super::geom::{
    aligned_axis, area2_fraction, cone6_fraction, fit, fit_with, orientation, small_rotation,
    small_units, sub, volume, volume6, P3,
};
use super::lineage::{first_untiled, Lineage, Tets};
use super::rounded::RoundedCorners;
use super::transitions::FacetTransitions;
use super::turns::{quarter_turns_about, stepped_turns, sweep, sweep_with};
use super::wall_area::{wall_area, HalfFacet};
use crate::cells::{Canonical, CellMesh, EdgeFan, FacetArea};
use crate::error::{InputError, InputErrorKind, Location};
use crate::exact::{Fraction, FractionSum, Rational};
use crate::frame::{Axis, Dir, Rotation, Transition};
use crate::ids::{CellId, EdgeId, FacetId, HalfFacetId, VertexId};
use crate::shapes::tet::{SHAPE, TET_EDGES, TET_FACETS};
use crate::topology::{Connectivity, NO_CELL};

/// Where a mesh's singular edges and transitions come from.
pub enum Singularities<'a> {
    /// The input: count the parametric angle around every edge, and fit a
    /// transition to every interior facet.
    Compute,
    /// A refinement of `input`: these vertex pairs (lower id first) are
    /// singular, and the transition across a facet between pieces of two
    /// input tets is the input's between them (checked on the facet).
    /// `across` pairs the half-facets (`4 · tet + local`) as the refinement
    /// kept them, each with the one on the other side or [`NO_CELL`]. Its
    /// tets' orientations are implied, not checked (see
    /// [`TetMesh::build_or_return`]).
    Given {
        singular: &'a FxHashSet<[u32; 2]>,
        input: &'a TetMesh,
        across: &'a [u32],
    },
}

/// Whether every tet's corners are in [`small_units`] (files quantized to
/// integers and halves), decided once for an input mesh rather than at
/// every facet and spoke.
enum Units {
    /// Not decided (a refinement, which fits few facets): each fit looks.
    Undecided,
    /// Some tet's corners are not.
    Not,
    /// Every tet's corners, in small units.
    All(Vec<[[i16; 3]; 4]>),
}

/// A facet's transitions as first fitted, before they are stored compactly.
enum Fitted {
    Identity,
    /// From the first cell's chart to the second's, and back.
    Other(Box<[Transition; 2]>),
    NotSeamless,
}

/// What [`TetMesh::build`] makes a mesh of.
pub struct TetMeshParts<'a> {
    /// The file (for messages).
    pub path: &'a Path,
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Corners, four per tet.
    pub tets: Vec<VertexId>,
    /// Per tet, its corners' parameters.
    pub params: Vec<[P3; 4]>,
    /// Per tet, the input tet it lies in (its own index for an input).
    pub original: Vec<u32>,
    /// Where the singular edges and transitions come from.
    pub singularities: Singularities<'a>,
    /// Names a tet for messages.
    pub locate: &'a dyn Fn(usize) -> Location,
}

/// A mesh whose check failed: the error and the parameters handed back.
pub type Rejected = Box<(InputError, Vec<[P3; 4]>)>;

/// A tet mesh with per-tet charts and exact transitions across its facets.
#[derive(Debug)]
pub struct TetMesh {
    pub(crate) path: PathBuf,
    pub(crate) positions: Vec<[f64; 3]>,
    /// Corners, four per tet, each tet positively oriented in its chart.
    pub(crate) tets: Vec<VertexId>,
    /// Per tet, its corners' parameters.
    pub(crate) params: Vec<[P3; 4]>,
    /// Per tet, the input tet it lies in (whose chart it uses).
    pub(crate) original: Vec<u32>,
    pub(crate) conn: Connectivity,
    /// Per facet, the transitions from its first cell's chart to its
    /// second's and back (identity on the boundary).
    pub(crate) transitions: FacetTransitions,
    pub(crate) edge_singular: Vec<bool>,
    /// Per edge, true for a feature edge.
    edge_feature: Vec<bool>,
    /// Per facet, true for (a piece of) a feature face.
    facet_feature: Vec<bool>,
    /// Per vertex, true for a feature vertex.
    vertex_feature: Vec<bool>,
    /// The numbering-free order of the elements, computed when first asked for.
    canonical: std::sync::OnceLock<Canonical>,
    /// Per tet, the sign of its parametric volume, computed when first
    /// asked for.
    orientations: std::sync::OnceLock<Vec<i8>>,
    /// The parametric volume of the whole mesh (a refined mesh's is its
    /// input's: [`TetMesh::refinement_mismatch`] checks that its pieces tile
    /// their input tets).
    total_volume: std::sync::OnceLock<Rational>,
    /// Per tet, which corners bound the box of its corners in its chart,
    /// computed when first asked for (see [`box_corners`]).
    box_corners: std::sync::OnceLock<Vec<u16>>,
    /// Per half-facet, its outward normal as it is first asked for (see
    /// [`FacetNormals`]): discovery and validation ask about the same
    /// half-facets again and again.
    facet_normals: FacetNormals,
    /// Quarter turns of sectors around edges, as asked for (those
    /// [`TetMesh::sector_steps`] do not give).
    sector_turns: std::sync::Mutex<FxHashMap<(u32, u32, u32), u32>>,
    /// Per edge, the steps of the input check's sweep around its whole fan
    /// ([`super::turns::Sweep::steps`]), from which a sector between two
    /// aligned facets takes its quarter turns with no sweep of its own
    /// ([`super::turns::stepped_turns`]); empty for a refinement.
    sector_steps: Vec<u64>,
    /// The splits that made this mesh from its input (none for the input).
    pub(crate) lineage: Lineage,
}

/// The fewest tets, facets or edges a parallel task of the checks takes:
/// each costs some hundreds to thousands of instructions (FEMUR_SHELL0: a
/// tet's orientation 1.7 K, an edge's sweep 4.8 K, a facet's transition
/// 400; see [`crate::par`]).
const PAR_CHUNK: usize = crate::par::min_len(1_000);

/// Facets per parallel task of the total volume's exact sum: each task's
/// sum is merged into the total (a union of factor lists), and the sum
/// runs beside the fire, on a core the fire leaves free.
const VOLUME_CHUNK: usize = 1024;

fn error(path: &Path, location: Location, kind: InputErrorKind) -> InputError {
    InputError::new(path, location, kind)
}

impl TetMesh {
    /// Build a tet mesh and check its parametrization: every tet positively
    /// oriented, a cube-rotation transition fitting exactly across every
    /// interior facet, every boundary facet aligned, and (when computed)
    /// every singular edge aligned.
    pub fn build(parts: TetMeshParts) -> Result<TetMesh, InputError> {
        TetMesh::build_or_return(parts).map_err(|rejected| rejected.0)
    }

    /// [`TetMesh::build`], handing the parameters back with the error when
    /// a check fails (boxed, as errors are rare): a caller that sanitizes
    /// them then needs no copy.
    pub fn build_or_return(parts: TetMeshParts) -> Result<TetMesh, Rejected> {
        let TetMeshParts {
            path,
            positions,
            tets,
            params,
            original,
            singularities,
            locate,
        } = parts;
        let nt = params.len();
        if nt == 0 {
            return Err(Box::new((
                error(path, Location::File, InputErrorKind::Empty),
                params,
            )));
        }
        // Half-facets (4 per tet) are numbered in 32 bits.
        if nt > (u32::MAX / 4) as usize || positions.len() > u32::MAX as usize {
            let kind = InputErrorKind::Unsupported(format!("{nt} tets (too many)"));
            return Err(Box::new((error(path, Location::File, kind), params)));
        }
        let input = match singularities {
            Singularities::Compute => None,
            Singularities::Given { input, .. } => Some(input),
        };
        // The first tet (in order, on any thread count) that repeats a
        // vertex (`true`) or is not positively oriented in its chart.
        //
        // A refinement's tets (`Singularities::Given`) are not oriented
        // again: each is an input tet (positive, checked when the input was
        // built) or a child of a split, which is its parent with one end `x`
        // of an edge `(x, y)` replaced by `m = x + λ (y − x)`, `0 < λ < 1`
        // (the first child; the second replaces `y`). The orientation is a
        // determinant, linear in each corner, and zero with two equal
        // corners, so the children's are `(1 − λ)` and `λ` times the
        // parent's: positive, by induction from the input tet. The
        // refinement check (`param::lineage`, run whenever the pipeline
        // validates) verifies exactly these premises: children are their
        // parent with one end replaced, `m` on the open segment in the
        // parent's chart, the root the input tet.
        let refined = input.is_some();
        let first_bad = || {
            (0..nt)
                .into_par_iter()
                .with_min_len(PAR_CHUNK)
                .find_map_first(|t| {
                    let c = &tets[4 * t..4 * t + 4];
                    if (0..4).any(|i| (i + 1..4).any(|j| c[i] == c[j])) {
                        return Some((t, true));
                    }
                    (!refined && orientation(&params[t]) <= 0).then_some((t, false))
                })
        };
        let (nv, file_vertex) = (positions.len(), &|v: VertexId| v.index());
        let connect = || match &singularities {
            Singularities::Compute => Connectivity::build(&SHAPE, &tets, nv, path, file_vertex),
            Singularities::Given { across, .. } => {
                Connectivity::build_paired(&SHAPE, &tets, nv, across.to_vec(), path, file_vertex)
            }
        };
        // The connectivity reads the corners, not the parameters, and takes
        // a tet that repeats a vertex too: it is built beside the tets'
        // check (its serial parts leave a core to the check), whose error,
        // the first in order, is reported before any of its own. Corners
        // out of range (a parametrization from memory) are left to the
        // order of one after the other.
        let in_range = || {
            (tets.par_iter())
                .with_min_len(1 << 12)
                .all(|v| v.index() < nv)
        };
        let (bad, conn) = rayon::join(first_bad, || in_range().then(connect));
        if let Some((t, repeats)) = bad {
            let kind = if repeats {
                InputErrorKind::DegenerateCell(format!("tet {t} repeats a vertex"))
            } else {
                let volume = &volume6(&params[t]) / &Rational::from_int(6);
                InputErrorKind::InvertedChart { tet: t, volume }
            };
            return Err(Box::new((error(path, locate(t), kind), params)));
        }
        let conn = conn.unwrap_or_else(connect);
        let conn = match conn {
            Ok(conn) => conn,
            Err(e) => return Err(Box::new((e, params))),
        };
        let mut mesh = TetMesh {
            positions,
            tets,
            params,
            original,
            conn,
            ..TetMesh::empty(path.to_path_buf())
        };
        // Every tet is positively oriented: the validator's sign check reads this.
        let _ = mesh.orientations.set(vec![1; nt]);
        match mesh.check_charts(&singularities, input, locate) {
            Ok(()) => Ok(mesh),
            Err(e) => Err(Box::new((e, std::mem::take(&mut mesh.params)))),
        }
    }

    /// The checks of a built mesh's charts: a transition fitted across
    /// every facet, the boundary aligned, the singular edges found and
    /// checked (or taken as given, for a refinement of `input`).
    fn check_charts(
        &mut self,
        singularities: &Singularities,
        input: Option<&TetMesh>,
        locate: &dyn Fn(usize) -> Location,
    ) -> Result<(), InputError> {
        let units = match singularities {
            Singularities::Compute => self.small_units(),
            Singularities::Given { .. } => Units::Undecided,
        };
        self.fit_transitions(input, &units, locate)?;
        self.check_boundary_alignment(locate)?;
        self.edge_singular = match singularities {
            Singularities::Compute => {
                let (singular, steps) = self.find_singular_edges(&units, locate)?;
                self.sector_steps = steps;
                singular
            }
            Singularities::Given { singular: set, .. } => self
                .conn
                .edge_vertices
                .iter()
                .map(|[a, b]| set.contains(&[a.0, b.0]))
                .collect(),
        };
        Ok(())
    }

    /// A mesh of nothing, with its path.
    fn empty(path: PathBuf) -> TetMesh {
        TetMesh {
            path,
            positions: Vec::new(),
            tets: Vec::new(),
            params: Vec::new(),
            original: Vec::new(),
            conn: Connectivity::default(),
            transitions: FacetTransitions::default(),
            edge_singular: Vec::new(),
            edge_feature: Vec::new(),
            facet_feature: Vec::new(),
            vertex_feature: Vec::new(),
            canonical: std::sync::OnceLock::new(),
            orientations: std::sync::OnceLock::new(),
            total_volume: std::sync::OnceLock::new(),
            box_corners: std::sync::OnceLock::new(),
            facet_normals: FacetNormals::default(),
            sector_turns: Default::default(),
            sector_steps: Vec::new(),
            lineage: Lineage::default(),
        }
    }

    /// Free this mesh's arrays and caches, keeping its path: a snapshot
    /// about to be replaced by a new one releases its memory first, so that
    /// the two are never held at once.
    pub(crate) fn release(&mut self) {
        *self = TetMesh::empty(std::mem::take(&mut self.path));
    }

    /// The corner of tet `t` holding vertex `v`.
    fn corner(&self, t: usize, v: VertexId) -> usize {
        self.tets[4 * t..4 * t + 4]
            .iter()
            .position(|&x| x == v)
            .expect("vertex of tet")
    }

    /// The parameters of facet `f`'s corners in the chart of tet `t`.
    fn facet_params(&self, f: usize, t: usize) -> [&P3; 3] {
        self.facet_corners(f, t).map(|k| &self.params[t][k])
    }

    /// The corners of tet `t` at facet `f`'s corners.
    fn facet_corners(&self, f: usize, t: usize) -> [usize; 3] {
        let vs = &self.conn.facet_vertices[3 * f..3 * f + 3];
        std::array::from_fn(|k| self.corner(t, vs[k]))
    }

    /// Every tet's corners in [`small_units`], when every tet has them.
    fn small_units(&self) -> Units {
        let units: Option<Vec<[[i16; 3]; 4]>> = self
            .params
            .par_iter()
            .with_min_len(PAR_CHUNK)
            .map(|p| {
                let mut out = [[0i16; 3]; 4];
                for (q, x) in out.iter_mut().flatten().zip(p.iter().flatten()) {
                    *q = i16::try_from(small_units(x)?).ok()?;
                }
                Some(out)
            })
            .collect();
        units.map_or(Units::Not, Units::All)
    }

    /// The vertices of facet `f`.
    fn facet_ids(&self, f: usize) -> [u32; 3] {
        let vs = &self.conn.facet_vertices[3 * f..3 * f + 3];
        [vs[0].0, vs[1].0, vs[2].0]
    }

    /// The transition from input tet `a`'s chart to the chart of input tet
    /// `b`, a neighbour across a facet.
    pub(crate) fn input_transition(&self, a: u32, b: u32) -> Option<&Transition> {
        (0..4).find_map(|local| {
            let h = 4 * a + local;
            let f = self.conn.cell_facets[h as usize].index();
            let [x, y] = self.conn.facet_halves[f];
            let other = if x == h { y } else { x };
            (other != NO_CELL && other / 4 == b)
                .then(|| self.transitions.get(f, usize::from(x != h)))
        })
    }

    fn fit_transitions(
        &mut self,
        input: Option<&TetMesh>,
        units: &Units,
        locate: &dyn Fn(usize) -> Location,
    ) -> Result<(), InputError> {
        let this = &*self;
        // Identities (most facets) stay unboxed in the parallel pass.
        let fitted: Vec<Fitted> = (0..self.conn.facet_halves.len())
            .into_par_iter()
            .with_min_len(PAR_CHUNK)
            .map(|f| match this.facet_transition(f, input, units) {
                None => Fitted::NotSeamless,
                Some(t) if t.is_identity() => Fitted::Identity,
                Some(t) => {
                    let back = t.inverse();
                    Fitted::Other(Box::new([t, back]))
                }
            })
            .collect();
        if let Some(f) = fitted.iter().position(|x| matches!(x, Fitted::NotSeamless)) {
            let [a, b] = self.conn.facet_halves[f];
            let (ta, tb) = (a as usize / 4, b as usize / 4);
            return Err(error(
                &self.path,
                locate(ta),
                InputErrorKind::NotSeamless {
                    face: self.facet_ids(f),
                    tets: [ta, tb],
                    off: None,
                },
            ));
        }
        self.transitions = FacetTransitions::new(fitted.into_iter().map(|x| match x {
            Fitted::Other(pair) => Some(*pair),
            _ => None,
        }));
        Ok(())
    }

    /// The transition across facet `f` from its first tet's chart to its
    /// second's (identity on the boundary and between pieces of one input
    /// tet; the input's, checked, for a refinement), or `None` when no cube
    /// rotation and translation fits.
    fn facet_transition(
        &self,
        f: usize,
        input: Option<&TetMesh>,
        units: &Units,
    ) -> Option<Transition> {
        let [a, b] = self.conn.facet_halves[f];
        if b == NO_CELL {
            return Some(Transition::identity());
        }
        let (ta, tb) = (a as usize / 4, b as usize / 4);
        let (oa, ob) = (self.original[ta], self.original[tb]);
        if oa == ob {
            return Some(Transition::identity());
        }
        // A refinement's pieces carry their input tets' charts, and a split
        // point is the same affine combination in both charts: the input's
        // transition holds exactly (the validator checks every facet again).
        if let Some(t) = input.and_then(|i| i.input_transition(oa, ob)) {
            return Some(t.clone());
        }
        let (ka, kb) = (self.facet_corners(f, ta), self.facet_corners(f, tb));
        let (pa, pb) = (
            ka.map(|k| &self.params[ta][k]),
            kb.map(|k| &self.params[tb][k]),
        );
        match units {
            Units::Undecided => fit(pa, pb),
            Units::Not => fit_with(pa, pb, || None),
            Units::All(u) => fit_with(pa, pb, || {
                let corners = |t: usize, k: [usize; 3]| k.map(|k| u[t][k].map(i64::from));
                Some(small_rotation(corners(ta, ka), corners(tb, kb)))
            }),
        }
    }

    fn check_boundary_alignment(
        &self,
        locate: &dyn Fn(usize) -> Location,
    ) -> Result<(), InputError> {
        // The first boundary facet (in order, on any thread count) that is
        // not aligned.
        let bad = self
            .conn
            .facet_halves
            .par_iter()
            .enumerate()
            .with_min_len(PAR_CHUNK)
            .find_map_first(|(f, &[a, b])| {
                let t = a as usize / 4;
                (b == NO_CELL && aligned_axis(&self.facet_params(f, t)).is_none()).then_some(f)
            });
        let Some(f) = bad else {
            return Ok(());
        };
        let t = self.conn.facet_halves[f][0] as usize / 4;
        Err(error(
            &self.path,
            locate(t),
            InputErrorKind::BoundaryNotAligned {
                face: self.facet_ids(f),
                tet: t,
                spread: None,
            },
        ))
    }

    /// Singular edges: those around which the parametric angle is not a full
    /// (interior) or half (boundary) turn, or the charts do not come back;
    /// and per edge its sweep's steps ([`TetMesh::sector_steps`]).
    fn find_singular_edges(
        &self,
        units: &Units,
        locate: &dyn Fn(usize) -> Location,
    ) -> Result<(Vec<bool>, Vec<u64>), InputError> {
        let mut out = vec![false; self.conn.edge_vertices.len()];
        // Wide or fractional parameters meet the filter: round each corner
        // once rather than in every sweep around its tet's edges.
        let rounded = matches!(units, Units::Not).then(|| RoundedCorners::of(&self.params));
        let sweeps: Vec<_> = (0..out.len())
            .into_par_iter()
            .with_min_len(PAR_CHUNK)
            .map(|e| {
                let id = EdgeId::new(e);
                let n = self.conn.fan(id).cells.len();
                match units {
                    Units::All(u) => sweep_with(
                        self,
                        id,
                        0,
                        n,
                        &|c: CellId, k: usize| Some(u[c.index()][k].map(i64::from)),
                        None,
                    ),
                    Units::Not => sweep_with(self, id, 0, n, &|_, _| None, rounded.as_ref()),
                    Units::Undecided => sweep(self, id, 0, n),
                }
            })
            .collect();
        let steps = sweeps.iter().map(|s| s.steps).collect();
        for ((e, flag), s) in out.iter_mut().enumerate().zip(sweeps) {
            let id = EdgeId::new(e);
            let fan = self.conn.fan(id);
            let singular = if fan.is_boundary() {
                s.turns != 2
            } else {
                s.turns != 4 || s.rotation != Rotation::IDENTITY
            };
            if !singular {
                continue;
            }
            let t0 = fan.cells[0].index();
            let [v0, v1] = self.conn.edge_vertices[e];
            let dir = sub(
                &self.params[t0][self.corner(t0, v1)],
                &self.params[t0][self.corner(t0, v0)],
            );
            let zeros = dir.iter().filter(|x| x.is_zero()).count();
            if zeros != 2 {
                return Err(error(
                    &self.path,
                    locate(t0),
                    InputErrorKind::SingularEdgeNotAligned {
                        edge: [v0.0, v1.0],
                        off: None,
                    },
                ));
            }
            if !fan.is_boundary() {
                // The charts must come back turned by the swept angle about the edge.
                let axis =
                    Axis::from_index(dir.iter().position(|x| !x.is_zero()).expect("one non-zero"));
                let expected =
                    quarter_turns_about(Dir::new(axis, dir[axis.index()].signum() > 0), s.turns);
                if s.rotation != expected {
                    return Err(error(
                        &self.path,
                        locate(t0),
                        InputErrorKind::Holonomy { edge: [v0.0, v1.0] },
                    ));
                }
            }
            *flag = true;
        }
        Ok((out, steps))
    }

    /// Number of tets.
    pub fn tet_count(&self) -> usize {
        self.params.len()
    }

    /// Mark the feature edges (vertex pairs, lower id first).
    pub fn mark_feature_edges(&mut self, features: &FxHashSet<[u32; 2]>) {
        self.edge_feature = self
            .conn
            .edge_vertices
            .iter()
            .map(|[a, b]| features.contains(&[a.0, b.0]))
            .collect();
    }

    /// Mark the feature faces (sorted vertex triples).
    pub fn mark_feature_faces(&mut self, features: &FxHashSet<[u32; 3]>) {
        self.facet_feature = (0..self.facet_count())
            .map(|f| {
                let v = &self.conn.facet_vertices[3 * f..3 * f + 3];
                let mut key = [v[0].0, v[1].0, v[2].0];
                key.sort_unstable();
                features.contains(&key)
            })
            .collect();
    }

    /// Mark the feature vertices.
    pub fn mark_feature_vertices(&mut self, features: &FxHashSet<u32>) {
        self.vertex_feature = (0..self.positions.len() as u32)
            .map(|v| features.contains(&v))
            .collect();
    }

    /// Take the feature vertices of `input`, which this mesh refines (its
    /// vertices keep their ids; new ones are never feature vertices).
    pub fn inherit_feature_vertices(&mut self, input: &TetMesh) {
        let n = self.positions.len();
        self.vertex_feature = (0..n)
            .map(|v| input.vertex_feature.get(v).copied().unwrap_or(false))
            .collect();
    }

    /// True when facet `f` is (a piece of) a feature face.
    pub fn is_feature_facet(&self, f: FacetId) -> bool {
        self.facet_feature.get(f.index()).copied().unwrap_or(false)
    }

    /// A copy, caches included (for a refinement that split nothing).
    pub fn duplicate(&self) -> TetMesh {
        let memo = self
            .sector_turns
            .lock()
            .expect("no panic holds the lock")
            .clone();
        TetMesh {
            path: self.path.clone(),
            positions: self.positions.clone(),
            tets: self.tets.clone(),
            params: self.params.clone(),
            original: self.original.clone(),
            conn: self.conn.clone(),
            transitions: self.transitions.clone(),
            edge_singular: self.edge_singular.clone(),
            edge_feature: self.edge_feature.clone(),
            facet_feature: self.facet_feature.clone(),
            vertex_feature: self.vertex_feature.clone(),
            canonical: self.canonical.clone(),
            orientations: self.orientations.clone(),
            total_volume: self.total_volume.clone(),
            box_corners: self.box_corners.clone(),
            facet_normals: self.facet_normals.clone(),
            sector_turns: std::sync::Mutex::new(memo),
            sector_steps: self.sector_steps.clone(),
            lineage: self.lineage.clone(),
        }
    }

    /// The outward normal of half-facet `h` in its tet's chart, when the
    /// facet lies on an iso-plane (see [`CellMesh::half_facet_normal`],
    /// which keeps it).
    fn facet_normal(&self, h: HalfFacetId) -> Option<Dir> {
        let (t, local) = (h.index() / 4, h.index() % 4);
        let p = &self.params[t];
        let corners = TET_FACETS[local].map(|k| &p[k]);
        let k = aligned_axis(&corners)?;
        // Facet `local` lies opposite corner `local`: the outward normal points away from it.
        let inside_above = p[local][k] > corners[0][k];
        Some(Dir::new(Axis::from_index(k), !inside_above))
    }

    /// Per tet, the corners that bound its box ([`box_corners`]), found in
    /// parallel when first asked for.
    fn cell_box_corners(&self) -> &[u16] {
        self.box_corners.get_or_init(|| {
            (self.params.par_iter())
                .with_min_len(PAR_CHUNK)
                .map(box_corners)
                .collect()
        })
    }

    /// Take the total volume of `input`, which this mesh refines (that the
    /// refinement keeps it, its pieces tiling their input tets, is what
    /// [`TetMesh::refinement_mismatch`] checks).
    pub fn inherit_total_volume(&mut self, input: &TetMesh) {
        let _ = self.total_volume.set(input.total_volume().into_owned());
    }

    /// The first input tet whose pieces here are not exactly the leaves of
    /// its split tree in this mesh's lineage (see [`super::lineage`]): its
    /// pieces then need not tile it, nor add up to its parametric volume in
    /// `input` (which this mesh refines). An input tet kept whole, with the
    /// same corners and parameters, is its own only piece.
    pub fn refinement_mismatch(&self, input: &TetMesh) -> Option<usize> {
        first_untiled(
            self.as_tets(),
            &self.original,
            input.as_tets(),
            &self.lineage,
        )
    }

    /// The corners and parameters, as the refinement check reads them.
    fn as_tets(&self) -> Tets<'_> {
        Tets {
            corners: &self.tets,
            params: &self.params,
        }
    }
}

/// Per half-facet, a byte: its outward normal's [`Dir`] index, [`FacetNormals::NONE`]
/// for a facet on no iso-plane, or [`FacetNormals::UNKNOWN`] until first
/// asked for. The array is made (unknown) on first use; a byte is written
/// by whichever thread first computes it, with the one value any thread
/// would (relaxed atomics: no order with other memory is needed).
#[derive(Debug, Default)]
struct FacetNormals(std::sync::OnceLock<Vec<AtomicU8>>);

impl FacetNormals {
    const UNKNOWN: u8 = u8::MAX;
    const NONE: u8 = 6;

    /// The normal of half-facet `h` of `count` half-facets, from `compute`
    /// the first time.
    fn get(&self, h: usize, count: usize, compute: impl FnOnce() -> Option<Dir>) -> Option<Dir> {
        let bytes = self
            .0
            .get_or_init(|| (0..count).map(|_| AtomicU8::new(Self::UNKNOWN)).collect());
        match bytes[h].load(Relaxed) {
            Self::UNKNOWN => {
                let normal = compute();
                bytes[h].store(normal.map_or(Self::NONE, |d| d.index() as u8), Relaxed);
                normal
            }
            Self::NONE => None,
            d => Some(Dir::from_index(usize::from(d))),
        }
    }
}

impl Clone for FacetNormals {
    fn clone(&self) -> FacetNormals {
        let copy = std::sync::OnceLock::new();
        if let Some(bytes) = self.0.get() {
            let _ = copy.set(
                bytes
                    .iter()
                    .map(|b| AtomicU8::new(b.load(Relaxed)))
                    .collect(),
            );
        }
        FacetNormals(copy)
    }
}

/// Which corners of a tet hold the low and the high end of its box on each
/// axis: two bits per end, the low end of axis `i` at bit `4 i`, the high
/// end at bit `4 i + 2`.
fn box_corners(p: &[P3; 4]) -> u16 {
    // Each value rounded once, not once per comparison: a wide value's
    // rounding decides its comparisons unless they are close
    // (`Rational::cmp_rounded`).
    let r: [[f64; 3]; 4] = p.each_ref().map(|q| q.each_ref().map(Rational::to_f64));
    (0..3).fold(0, |bits, i| {
        let (mut low, mut high) = (0, 0);
        for (k, q) in p.iter().enumerate().skip(1) {
            if q[i].cmp_rounded(&p[low][i], r[k][i], r[low][i]).is_lt() {
                low = k;
            }
            if q[i].cmp_rounded(&p[high][i], r[k][i], r[high][i]).is_gt() {
                high = k;
            }
        }
        bits | ((low | high << 2) as u16) << (4 * i)
    })
}

impl CellMesh for TetMesh {
    type FacetVertices<'a> = &'a [VertexId];
    type FacetEdges<'a> = &'a [EdgeId];

    const FACETS_PER_CELL: usize = 4;
    const CORNERS_PER_CELL: usize = 4;
    const KIND: &'static str = "tet";

    fn cell_count(&self) -> usize {
        self.params.len()
    }

    fn facet_count(&self) -> usize {
        self.conn.facet_halves.len()
    }

    fn edge_count(&self) -> usize {
        self.conn.edge_vertices.len()
    }

    fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    fn cell_vertices(&self, c: CellId) -> &[VertexId] {
        &self.tets[4 * c.index()..4 * c.index() + 4]
    }

    fn cell_facets(&self, c: CellId) -> &[FacetId] {
        &self.conn.cell_facets[4 * c.index()..4 * c.index() + 4]
    }

    fn cell_edges(&self, c: CellId) -> &[EdgeId] {
        &self.conn.cell_edges[6 * c.index()..6 * c.index() + 6]
    }

    fn local_edge_corners(&self, local: usize) -> [usize; 2] {
        TET_EDGES[local]
    }

    fn local_facet_corners(&self, local: usize) -> &'static [usize] {
        &TET_FACETS[local]
    }

    fn facet_half_facets(&self, f: FacetId) -> [Option<HalfFacetId>; 2] {
        self.conn.facet_halves[f.index()].map(|s| (s != NO_CELL).then_some(HalfFacetId(s)))
    }

    fn facet_vertices(&self, f: FacetId) -> &[VertexId] {
        &self.conn.facet_vertices[3 * f.index()..3 * f.index() + 3]
    }

    fn facet_edges(&self, f: FacetId) -> &[EdgeId] {
        &self.conn.facet_edges[3 * f.index()..3 * f.index() + 3]
    }

    fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        self.conn.edge_vertices[e.index()]
    }

    fn edge_fan(&self, e: EdgeId) -> EdgeFan<'_> {
        self.conn.fan(e)
    }

    fn is_singular(&self, e: EdgeId) -> bool {
        self.edge_singular[e.index()]
    }

    fn is_feature_edge(&self, e: EdgeId) -> bool {
        self.edge_feature.get(e.index()).copied().unwrap_or(false)
    }

    fn is_feature_vertex(&self, v: VertexId) -> bool {
        self.vertex_feature.get(v.index()).copied().unwrap_or(false)
    }

    fn position(&self, v: VertexId) -> [f64; 3] {
        self.positions[v.index()]
    }

    fn canonical(&self) -> &Canonical {
        self.canonical.get_or_init(|| Canonical::of(self))
    }

    fn transition(&self, h: HalfFacetId) -> Cow<'_, Transition> {
        let f = self.half_facet_facet(h);
        let side = usize::from(self.conn.facet_halves[f.index()][0] != h.0);
        Cow::Borrowed(self.transitions.get(f.index(), side))
    }

    fn corner_param(&self, c: CellId, local_corner: usize) -> Cow<'_, [Rational; 3]> {
        Cow::Borrowed(&self.params[c.index()][local_corner])
    }

    #[inline]
    fn corner_param_f64(&self, c: CellId, local_corner: usize) -> [f64; 3] {
        // Rounded when asked: a cache would take 96 bytes a tet.
        self.params[c.index()][local_corner]
            .each_ref()
            .map(Rational::to_f64)
    }

    fn cell_box(&self, c: CellId) -> Cow<'_, [[Rational; 3]; 2]> {
        // Two bytes per tet instead of a copy of the box's six rationals.
        let corners = self.cell_box_corners();
        let (p, bits) = (&self.params[c.index()], corners[c.index()]);
        let end = |i: usize, high: usize| p[usize::from(bits >> (4 * i + 2 * high) & 3)][i].clone();
        Cow::Owned([0, 1].map(|high| std::array::from_fn(|i| end(i, high))))
    }

    fn half_facet_normal(&self, h: HalfFacetId) -> Option<Dir> {
        let count = 4 * self.params.len();
        self.facet_normals
            .get(h.index(), count, || self.facet_normal(h))
    }
    fn cell_volume(&self, c: CellId) -> Cow<'_, Rational> {
        Cow::Owned(volume(&self.params[c.index()]))
    }

    fn cell_orientation(&self, c: CellId) -> i32 {
        let signs = self.orientations.get_or_init(|| {
            self.params
                .par_iter()
                .with_min_len(PAR_CHUNK)
                .map(|p| orientation(p) as i8)
                .collect()
        });
        i32::from(signs[c.index()])
    }

    /// The sum of the tets' volumes, without a volume per tet. Six times a
    /// tet's volume is the sum over its faces, oriented outwards, of `det
    /// [a b c]` (the cone over the face from its chart's origin):
    /// `det [p1 − p0, p2 − p0, p3 − p0] = Σ_k (−1)^k det [the corners but
    /// p_k, in order]`. Across a facet whose transition is the identity the
    /// two tets' cones cancel (the same corners, oriented both ways), so
    /// only boundary facets and cut facets (each side in its own tet's
    /// chart) are summed; on a boundary facet, on an iso-plane, a cone is a
    /// coordinate times an area in the plane ([`cone6_fraction`]). In
    /// parallel chunks of facets: unreduced, over the product of the
    /// mesh's distinct odd parts of denominators, and reduced once.
    fn total_volume(&self) -> Cow<'_, Rational> {
        Cow::Borrowed(self.total_volume.get_or_init(|| {
            let cone = |h: u32| {
                let (t, local) = (h as usize / 4, h as usize % 4);
                let p = &self.params[t];
                let [a, b, c] = [0, 1, 2].map(|k| &p[k + usize::from(k >= local)]);
                let cone = cone6_fraction(a, b, c);
                if local % 2 == 1 {
                    cone.negated()
                } else {
                    cone
                }
            };
            let chunks: Vec<Fraction> = self
                .conn
                .facet_halves
                .par_chunks(VOLUME_CHUNK)
                .enumerate()
                .map(|(chunk, halves)| {
                    let mut sum = FractionSum::default();
                    for (i, &[h0, h1]) in halves.iter().enumerate() {
                        let f = chunk * VOLUME_CHUNK + i;
                        let open = h0 == NO_CELL || h1 == NO_CELL;
                        if open || !self.transitions.get(f, 0).is_identity() {
                            for h in [h0, h1].into_iter().filter(|&h| h != NO_CELL) {
                                sum.add(cone(h));
                            }
                        }
                    }
                    sum.total()
                })
                .collect();
            let mut sum = FractionSum::default();
            for c in chunks {
                sum.add(c);
            }
            sum.total().sixth().to_rational()
        }))
    }

    /// In `h`'s cell's chart (the same in either chart: transitions are
    /// rigid), unreduced; computed when asked, not kept (it costs less than
    /// a reduced value would, and a cache would take bytes per facet).
    fn facet_area(&self, h: HalfFacetId) -> FacetArea {
        let (t, local) = (h.index() / 4, h.index() % 4);
        let p = &self.params[t];
        let [a, b, c] = TET_FACETS[local].map(|k| &p[k]);
        let k = aligned_axis(&[a, b, c]).unwrap_or(0);
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        FacetArea::Fraction(area2_fraction(a, b, c, i, j).half_magnitude())
    }

    fn wall_area(&self, facets: &[FacetId]) -> Option<Rational> {
        let mut halves = Vec::with_capacity(facets.len());
        for &f in facets {
            let h = self.facet_half_facets(f)[0]?;
            let t = h.index() / 4;
            halves.push(HalfFacet {
                vertices: &self.tets[4 * t..4 * t + 4],
                params: &self.params[t],
                local: h.index() % 4,
                outward: self.half_facet_normal(h)?,
            });
        }
        Some(wall_area(&halves))
    }

    /// From the input check's sweep of the whole fan when the sector lies
    /// between two aligned facets (a whole number of quarter turns, see
    /// [`super::turns::stepped_turns`]); otherwise swept, and kept.
    ///
    /// The validator stays independent of discovery this way: both read
    /// the mesh's own sweep of its parameters (made when the input was
    /// checked, exactly as a sweep of the sector would count), never a
    /// value discovery derived or stored in the complex.
    fn sector_quarter_turns(&self, e: EdgeId, first: usize, count: usize) -> u32 {
        if let Some(&steps) = self.sector_steps.get(e.index()) {
            let fan = self.conn.fan(e);
            let (n, nf) = (fan.cells.len(), fan.facets.len());
            let [c_in, c_out] = [first, first + count - 1].map(|i| fan.cells[i % n]);
            let [f_in, f_out] = [first, first + count].map(|i| fan.facets[i % nf]);
            let aligned = [(f_in, c_in), (f_out, c_out)]
                .into_iter()
                .all(|(f, c)| self.half_facet_normal(self.half_facet_of(f, c)).is_some());
            if let Some(turns) = aligned
                .then(|| stepped_turns(steps, n, first, count))
                .flatten()
            {
                return turns;
            }
        }
        // Discovery and validation ask about the same sectors again and again.
        let key = (e.0, first as u32, count as u32);
        let mut memo = self.sector_turns.lock().expect("no panic holds the lock");
        *memo
            .entry(key)
            .or_insert_with(|| sweep(self, e, first, count).turns)
    }

    /// From the facets that bound the sector, when both are aligned: the
    /// outward normals of its first cell through the first facet and of its
    /// last cell through the last (brought into the first cell's chart by
    /// the rotations of the transitions between) are equal exactly when the
    /// sector spans `2 mod 4` quarter turns; at an edge that is not
    /// singular, a sector spans four or fewer (four only as a whole
    /// interior fan), so that is exactly a half turn. Otherwise the turns
    /// are counted.
    fn regular_sector_is_flat(&self, e: EdgeId, first: usize, count: usize) -> bool {
        let fan = self.conn.fan(e);
        let (n, nf) = (fan.cells.len(), fan.facets.len());
        let [c_in, c_out] = [first, first + count - 1].map(|i| fan.cells[i % n]);
        let [f_in, f_out] = [first, first + count].map(|i| fan.facets[i % nf]);
        let normals = [(f_in, c_in), (f_out, c_out)]
            .map(|(f, c)| self.half_facet_normal(self.half_facet_of(f, c)));
        let [Some(start), Some(end)] = normals else {
            return self.sector_quarter_turns(e, first, count) == 2;
        };
        let mut to_first = Rotation::IDENTITY;
        for i in 1..count {
            let j = (first + i) % n;
            let h = self.half_facet_of(fan.facets[j], fan.cells[j]);
            to_first = self.transition(h).rotation.then(to_first);
        }
        to_first.apply_dir(end) == start
    }

    fn fill_caches(&self) {
        self.total_volume();
    }

    fn fill_cell_boxes(&self) {
        self.cell_box_corners();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{self, tetrahedralize_mesh};
    use crate::param::input::ParamInput;

    /// The total volume from boundary and cut facets equals the sum of the
    /// tets' volumes: on models with a chart per hex (every facet between
    /// hexes cut, with rotations on the wedges), as given and moved by one
    /// affine map to wide, non-dyadic parameters (scaled by 2/3, shifted by
    /// multiples of 3⁻⁴⁵ and 2⁻⁷⁰).
    #[test]
    fn total_volume_from_facets_is_the_sum_of_the_tets_volumes() {
        let third = |k: u32| {
            Rational::from_big(
                num_bigint::BigInt::from(1),
                num_bigint::BigInt::from(3).pow(k),
            )
            .expect("nonzero")
        };
        let scale = Rational::new(2, 3).expect("nonzero");
        let shift = [
            third(45),
            -&third(45),
            &third(2) + &Rational::from_big(1.into(), num_bigint::BigInt::from(2).pow(70)).unwrap(),
        ];
        for layout in [
            generate::l_shape(),
            generate::wedges(5, 1),
            generate::staircase(),
        ] {
            let hexes = layout.hex_mesh(2).expect("a valid model");
            let plain = tetrahedralize_mesh(&hexes, "m.hexex".into());
            let mut moved = plain.clone();
            for corner in moved.params.iter_mut().flatten() {
                for (x, s) in corner.iter_mut().zip(&shift) {
                    *x = &(&*x * &scale) + s;
                }
            }
            for raw in [plain, moved] {
                let mesh = ParamInput::build(raw).expect("seamless").mesh;
                let by_tets = mesh
                    .params
                    .iter()
                    .fold(Rational::ZERO, |sum, p| &sum + &volume(p));
                assert_eq!(*mesh.total_volume(), by_tets, "{}", layout.name);
                assert!(by_tets.signum() > 0);
            }
        }
    }

    /// The flat-sector test from the facets' normals agrees with counting
    /// the quarter turns, on every sector of every edge that is not
    /// singular (whose bounding facets are aligned or not).
    #[test]
    fn regular_sectors_are_flat_exactly_when_they_span_two_quarter_turns() {
        for layout in [
            generate::l_shape(),
            generate::wedges(5, 1),
            generate::staircase(),
        ] {
            let hexes = layout.hex_mesh(2).expect("a valid model");
            let input =
                ParamInput::build(tetrahedralize_mesh(&hexes, "m.hexex".into())).expect("seamless");
            let mesh = &input.mesh;
            let (mut flat, mut bent) = (0, 0);
            for e in (0..mesh.edge_count()).map(EdgeId::new) {
                if mesh.is_singular(e) {
                    continue;
                }
                let fan = mesh.edge_fan(e);
                let n = fan.cells.len();
                for first in 0..n {
                    let most = if fan.is_boundary() { n - first } else { n };
                    for count in 1..=most {
                        let turns = sweep(mesh, e, first, count).turns;
                        let is_flat = mesh.regular_sector_is_flat(e, first, count);
                        assert_eq!(is_flat, turns == 2, "{}: edge {e}", layout.name);
                        if is_flat {
                            flat += 1
                        } else {
                            bent += 1
                        }
                    }
                }
            }
            assert!(flat > 0 && bent > 0, "{}", layout.name);
        }
    }

    /// A sector's quarter turns from the input check's steps are its own
    /// sweep's, on every sector of every edge (singular ones, whose
    /// interior fans come back turned, included), with small dyadic and
    /// wide non-dyadic parameters; and the steps answer most of them.
    #[test]
    fn sector_turns_from_the_whole_fans_steps_are_the_sectors_sweeps() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
        let text = std::fs::read_to_string(path).unwrap();
        let raw = crate::io::hexex::parse(&text, path.as_ref()).unwrap();
        let mut wide = crate::io::hexex::parse(&text, path.as_ref()).unwrap();
        let scale = Rational::new(7, 3).unwrap();
        let offset = Rational::from_big(1.into(), num_bigint::BigInt::from(3).pow(50)).unwrap();
        for x in wide.params.iter_mut().flatten().flatten() {
            *x = &(&*x * &scale) + &offset;
        }
        let staircase = generate::staircase().hex_mesh(2).expect("a valid model");
        for raw in [raw, wide, tetrahedralize_mesh(&staircase, "s.hexex".into())] {
            let input = ParamInput::build(raw).expect("seamless");
            let mesh = &input.mesh;
            let (mut stepped, mut singular) = (0, 0);
            for e in (0..mesh.edge_count()).map(EdgeId::new) {
                let fan = mesh.edge_fan(e);
                let n = fan.cells.len();
                for first in 0..n {
                    let most = if fan.is_boundary() { n - first } else { n };
                    for count in 1..=most {
                        let sweep = sweep(mesh, e, first, count).turns;
                        assert_eq!(
                            mesh.sector_quarter_turns(e, first, count),
                            sweep,
                            "edge {e}"
                        );
                        let key = (e.0, first as u32, count as u32);
                        if !mesh.sector_turns.lock().unwrap().contains_key(&key) {
                            stepped += 1;
                            singular += usize::from(mesh.is_singular(e));
                        }
                    }
                }
            }
            assert!(stepped > 100 && singular > 0, "{stepped} {singular}");
        }
    }

    #[test]
    fn a_cell_box_bounds_its_corners_and_touches_them_on_every_side() {
        let hexes = generate::l_shape().hex_mesh(2).expect("a valid model");
        let input =
            ParamInput::build(tetrahedralize_mesh(&hexes, "l.hexex".into())).expect("seamless");
        let mesh = &input.mesh;
        for c in (0..mesh.tet_count()).map(CellId::new) {
            let [low, high] = mesh.cell_box(c).into_owned();
            let corners = &mesh.params[c.index()];
            for i in 0..3 {
                let values: Vec<&Rational> = corners.iter().map(|p| &p[i]).collect();
                assert_eq!(&low[i], *values.iter().min().unwrap(), "tet {c:?}");
                assert_eq!(&high[i], *values.iter().max().unwrap(), "tet {c:?}");
                assert!(low[i] < high[i], "a positive tet spans every axis");
            }
        }
    }
}
