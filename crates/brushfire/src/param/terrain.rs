//! A parametrization as the pipeline's terrain: the exact fire of paper
//! Alg. 2 burns a refinable tet arena, whose state is snapshot into a fixed
//! [`TetMesh`] for discovery after the fire and after each torus cut.

use std::path::Path;

use rustc_hash::FxHashMap;

use super::arena::Arena;
use super::cut::cut_tori;
use super::fire::Fire;
use super::input::ParamInput;
use super::mesh::{Singularities, TetMesh, TetMeshParts};
use crate::cells::CellMesh;
use crate::complex::ToroidalBlock;
use crate::error::{Error, InputError, InputErrorKind, InternalError, Location};
use crate::fire::{FireRule, Ignition, SerialCount};
use crate::ids::FacetId;
use crate::pipeline::Terrain;
use crate::walls::Walls;

impl Terrain for ParamInput {
    type Cells = TetMesh;
    type Mesh<'a> = Box<TetMesh>;
    type Fire<'a> = Fire<'a>;
    const REFINES: bool = true;

    fn path(&self) -> &Path {
        ParamInput::path(self)
    }

    fn burn(
        &self,
        rule: FireRule,
        ignition: Ignition,
        max_cells: usize,
    ) -> Result<Option<(Fire<'_>, Box<TetMesh>, Walls)>, InternalError> {
        let mut fire = Fire::new(self, rule)?;
        let finished = if ignition == Ignition::Serial && rule == FireRule::Motorcycle {
            fire.run_serial(max_cells)?
        } else {
            fire.run(ignition, max_cells)?
        };
        if !finished {
            return Ok(None);
        }
        let (mesh, walls) = snapshot(&mut fire.arena, &self.mesh)?;
        Ok(Some((fire, Box::new(mesh), walls)))
    }

    fn cut_tori<'a>(
        &'a self,
        fire: &mut Fire<'a>,
        mesh: &mut Box<TetMesh>,
        walls: &mut Walls,
        tori: &[ToroidalBlock],
    ) -> Result<usize, InternalError> {
        // The arena takes back the parameters it lent the snapshot.
        fire.arena.reclaim(mesh);
        let cut = cut_tori(fire, tori)?;
        // The old snapshot is freed before the new one is built.
        mesh.release();
        *walls = Walls::new(0);
        let (m, w) = snapshot(&mut fire.arena, &self.mesh)?;
        (**mesh, *walls) = (m, w);
        Ok(cut)
    }

    fn splits(&self, fire: &Fire<'_>) -> usize {
        fire.splits
    }

    fn serial_count(&self, fire: &Fire<'_>) -> Option<SerialCount> {
        fire.serial
    }

    /// A wall triangle that is no iso-surface is named as the input's error.
    fn given_walls(&self) -> Result<Option<(Box<TetMesh>, Walls)>, Error> {
        let Some(given) = &self.walls else {
            return Ok(None);
        };
        let mut arena = Arena::new(self)?;
        for (f, d) in given {
            let h = arena.half_face(f, 0).ok_or_else(|| {
                InternalError::new("given walls", format!("wall triangle {f:?} is not a face"))
            })?;
            arena.tag(h, d.clone());
        }
        arena.tag_boundary();
        let (mesh, walls) = snapshot(&mut arena, &self.mesh)?;
        let index: FxHashMap<[u32; 3], usize> = given
            .iter()
            .enumerate()
            .map(|(i, (f, _))| (*f, i))
            .collect();
        for f in (0..mesh.facet_count()).map(FacetId::new) {
            let mut face = [0u32; 3];
            for (k, v) in face.iter_mut().zip(mesh.facet_vertices(f)) {
                *k = v.0;
            }
            face.sort_unstable();
            let Some(&i) = index.get(&face) else { continue };
            let h = mesh.facet_half_facets(f)[0];
            if h.and_then(|h| mesh.half_facet_normal(h)).is_none() {
                let at = Location::Element {
                    kind: "wall triangle",
                    index: i,
                };
                let kind = InputErrorKind::WallNotIsoSurface { face };
                return Err(InputError::new(self.path(), at, kind).into());
            }
        }
        Ok(Some((Box::new(mesh), walls)))
    }

    /// The input's total volume, which the refinement inherits: neither
    /// the fire nor discovery reads it.
    fn before_validation(&self) {
        self.mesh.total_volume();
    }

    fn check_refinement(&self, mesh: &mut Box<TetMesh>) -> Result<(), InternalError> {
        check_tiling(&self.mesh, mesh)
    }
}

/// The static mesh and walls of an arena's current state (which refines
/// `input`). A refined mesh takes the arena's parameters instead of a copy
/// (the two would be held at once through discovery, the largest arrays of
/// both), and its lineage: a torus cut gives them back with
/// [`Arena::reclaim`] before it splits again.
pub(crate) fn snapshot(
    arena: &mut Arena,
    input: &TetMesh,
) -> Result<(TetMesh, Walls), InternalError> {
    arena.shrink_to_fit();
    let mesh = if arena.tet_count() == input.tet_count() {
        // Nothing was split: the input mesh as it is.
        input.duplicate()
    } else {
        refined_mesh(arena, input)?
    };
    let mut walls = Walls::new(mesh.facet_count());
    for f in 0..mesh.facet_count() {
        let [h, other] = mesh.conn.facet_halves[f];
        if arena.feature[h as usize] {
            walls.mark_feature(FacetId::new(f));
        } else if other != crate::topology::NO_CELL && arena.cut[h as usize] {
            walls.burn_cut(FacetId::new(f));
        } else if other != crate::topology::NO_CELL && arena.tagged[h as usize] {
            walls.burn(FacetId::new(f), arena.distance[h as usize].clone());
        }
    }
    walls.tag_boundary(&mesh);
    Ok((mesh, walls))
}

/// The checked tet mesh of an arena that split some tets of `input`, with
/// the features carried over and the volumes of unchanged tets inherited.
fn refined_mesh(arena: &mut Arena, input: &TetMesh) -> Result<TetMesh, InternalError> {
    let mesh = TetMesh::build(TetMeshParts {
        path: &input.path,
        positions: arena.positions.clone(),
        tets: arena.flat_tets(),
        params: std::mem::take(&mut arena.params),
        original: arena.original.clone(),
        singularities: Singularities::Given {
            singular: &arena.singular,
            input,
            across: &arena.opposite,
        },
        locate: &|t| Location::Element {
            kind: "tet",
            index: t,
        },
    })
    .map_err(|e| InternalError::new("refinement", format!("the refined mesh is invalid: {e}")))?;
    let mut mesh = mesh;
    mesh.mark_feature_edges(&arena.feature_edges);
    mesh.mark_feature_faces(&arena.feature_faces());
    mesh.inherit_feature_vertices(input);
    arena.lend_lineage(&mut mesh);
    Ok(mesh)
}

/// The refinement must tile the input: the pieces of every split tet are
/// the leaves of its recorded splits, each at a point inside its edge (see
/// [`super::lineage`]), so they add up to its exact volume, and the refined
/// mesh's total is the input's.
fn check_tiling(input: &TetMesh, refined: &mut TetMesh) -> Result<(), InternalError> {
    refined.inherit_total_volume(input);
    if let Some(t) = refined.refinement_mismatch(input) {
        return Err(InternalError::new(
            "refinement",
            format!("the pieces of input tet {t} are not the leaves of its recorded splits"),
        ));
    }
    Ok(())
}
