//! The param pipeline: exact fires on refining tet meshes, torus cuts,
//! discovery and reduction, through the shared complex.

use std::collections::HashMap;
use std::time::Instant;

use super::arena::{face, Arena};
use super::fire::{Fire, Plane};
use super::input::ParamInput;
use super::mesh::{Singularities, TetMesh};
use crate::cells::CellMesh;
use crate::complex::{discover, Complex, Discovered, ToroidalBlock};
use crate::error::{Error, InternalError, Location};
use crate::exact::Rational;
use crate::frame::Dir;
use crate::fire::{FireRule, Ignition};
use crate::ids::FacetId;
use crate::pipeline::{reduce_base, reduce_both, self_adjacent_blocks, Complexes, Options, Stages};
use crate::reduce::TieBreak;
use crate::walls::Walls;

/// The outcome of the param pipeline.
#[derive(Debug)]
pub struct ParamRun {
    /// The refined mesh the raw complex, MC⁺ and MC live on.
    pub mesh: TetMesh,
    /// The refined mesh of the base complex, when computed.
    pub bc_mesh: Option<TetMesh>,
    /// The complexes.
    pub complexes: Complexes,
    /// Edge splits the motorcycle fire (and its torus cuts) made.
    pub edge_splits: usize,
    /// What could not be computed, and why.
    pub warnings: Vec<String>,
}

/// The static mesh and walls of an arena's current state (which refines `input`).
pub fn snapshot(arena: &Arena, input: &TetMesh) -> Result<(TetMesh, Walls), InternalError> {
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
        } else if other != crate::topology::NO_CELL && arena.tagged[h as usize] {
            walls.burn(FacetId::new(f), arena.distance[h as usize].clone());
        }
    }
    walls.tag_boundary(&mesh);
    Ok((mesh, walls))
}

/// The checked tet mesh of an arena that split some tets of `input`, with
/// the features carried over and the volumes of unchanged tets inherited.
fn refined_mesh(arena: &Arena, input: &TetMesh) -> Result<TetMesh, InternalError> {
    let mesh = TetMesh::build(
        &input.path,
        arena.positions.clone(),
        arena.flat_tets(),
        arena.params.clone(),
        arena.original.clone(),
        Singularities::Given(&arena.singular, input),
        &|t| Location::Element {
            kind: "tet",
            index: t,
        },
    )
    .map_err(|e| InternalError::new("refinement", format!("the refined mesh is invalid: {e}")))?;
    let mut mesh = mesh;
    mesh.mark_feature_edges(&arena.feature_edges);
    mesh.mark_feature_faces(&arena.feature_faces());
    mesh.inherit_feature_vertices(input);
    Ok(mesh)
}

/// Cut every toroidal block by an iso-plane across its winding axis, from a
/// seed face (see [`seed`]). Cuts go on through flat walls into other tori
/// of the same round.
fn cut_tori(fire: &mut Fire, tori: &[ToroidalBlock]) -> Result<usize, InternalError> {
    // Per tet: the torus it lies in.
    let mut owner: HashMap<u32, usize> = HashMap::new();
    for (i, t) in tori.iter().enumerate() {
        for c in &t.cells {
            owner.insert(c.0, i);
        }
    }
    let known = fire.arena.tet_count();
    let mut cut = vec![false; tori.len()];
    for (i, torus) in tori.iter().enumerate() {
        if cut[i] {
            continue;
        }
        let (seed, plane) = seed(fire, torus)?;
        let owner_now = owner.clone();
        let cut_now = cut.clone();
        // Tets split off since discovery belong where their ancestor did.
        let may_cross = move |arena: &Arena, t: u32| {
            owner_now
                .get(&arena.ancestor(t, known))
                .is_some_and(|&u| !cut_now[u])
        };
        for f in fire.cut(seed, plane, &may_cross) {
            let t = fire.arena.tet_with(&f, 0).expect("cut face");
            let o = fire.arena.opposite[fire.arena.half_of(t, &f).expect("face") as usize];
            for u in [
                t,
                if o == crate::topology::NO_CELL {
                    t
                } else {
                    o / 4
                },
            ] {
                if let Some(&j) = owner.get(&fire.arena.ancestor(u, known)) {
                    cut[j] = true;
                }
            }
        }
        cut[i] = true;
    }
    Ok(tori.len())
}

/// A seed face for cutting `torus`: a face of its tets that lies in a plane
/// across the winding axis, when one does (no split needed, as in an
/// integer-grid map); else, in its first tet that the plane through one of
/// its corners crosses, that corner and the points where the plane crosses
/// the opposite face.
fn seed(
    fire: &mut Fire,
    torus: &ToroidalBlock,
) -> Result<(super::arena::Face, Plane), InternalError> {
    for may_split in [false, true] {
        if let Some(found) = seed_with(fire, torus, may_split) {
            return Ok(found);
        }
    }
    Err(InternalError::new(
        "torus splitting",
        format!(
            "no plane across toroidal block {} passes through its tets",
            torus.block
        ),
    ))
}

/// [`seed`]'s search, splitting edges only when `may_split`.
fn seed_with(
    fire: &mut Fire,
    torus: &ToroidalBlock,
    may_split: bool,
) -> Option<(super::arena::Face, Plane)> {
    for (c, chart) in torus.cells.iter().zip(&torus.charts) {
        let t = c.0;
        let axis = chart
            .rotation
            .inverse()
            .apply_dir(Dir::new(torus.axis, true))
            .axis();
        let k = axis.index();
        let tet = fire.arena.tets[t as usize];
        for v in tet {
            let value = fire.arena.param(t, v)[k].clone();
            let others: Vec<u32> = tet.iter().copied().filter(|&x| x != v).collect();
            let sign = |arena: &Arena, x: u32| (&arena.param(t, x)[k] - &value).signum();
            let signs: Vec<i32> = others.iter().map(|&x| sign(&fire.arena, x)).collect();
            let in_plane = signs.iter().filter(|&&s| s == 0).count() == 2;
            let crosses = signs.contains(&1) && signs.contains(&-1);
            if !(in_plane || may_split && crosses) {
                continue;
            }
            if in_plane {
                // The face in the plane must not be a wall already (the wall
                // a block meets itself across, when halving one).
                let zeros: Vec<u32> = (0..3)
                    .filter(|&i| signs[i] == 0)
                    .map(|i| others[i])
                    .collect();
                let f = face(v, zeros[0], zeros[1]);
                let h = fire.arena.half_of(t, &f).expect("a face of the tet");
                if fire.arena.tagged[h as usize] {
                    continue;
                }
            }
            // Split the opposite face's edges that the plane crosses.
            let mut corners = vec![v];
            let mut crossing = Vec::new();
            for i in 0..3 {
                for j in i + 1..3 {
                    if signs[i] * signs[j] < 0 {
                        crossing.push((others[i], others[j]));
                    }
                }
                if signs[i] == 0 {
                    corners.push(others[i]);
                }
            }
            for (x, y) in crossing {
                let u = fire.arena.tet_with(&[x, y], t).expect("edge");
                let (px, py) = (
                    fire.arena.param(u, x)[k].clone(),
                    fire.arena.param(u, y)[k].clone(),
                );
                let lambda = &(&value - &px) / &(&py - &px);
                let (lambda, e) = if x < y {
                    (lambda, [x, y])
                } else {
                    (&Rational::ONE - &lambda, [y, x])
                };
                corners.push(fire.arena.split(e, &lambda, u));
                fire.splits += 1;
            }
            let f = face(corners[0], corners[1], corners[2]);
            let holder = fire.arena.tet_with(&f, t).expect("the seed face exists");
            let plane = Plane {
                axis,
                value,
                chart: fire.arena.original[holder as usize],
            };
            return Some((f, plane));
        }
    }
    None
}

/// A complex on its refined mesh, with its walls and the edge splits made.
type Refined = (TetMesh, Complex, Walls, usize);

/// Burn, then discover, cutting tori until every block is a cuboid. `None`
/// when the fire would refine the mesh beyond `max_tets` tets.
fn complex_of(
    input: &ParamInput,
    rule: FireRule,
    options: &Options,
    stages: &mut Stages,
) -> Result<Option<Refined>, InternalError> {
    let max_tets = options.max_tets;
    let t = Instant::now();
    let mut fire = Fire::new(input, rule);
    let finished = fire.run(Ignition::Forward, max_tets);
    stages.trace += t.elapsed();
    if !finished {
        return Ok(None);
    }
    let t = Instant::now();
    let mut splits = 0;
    for _ in 0..8 {
        let (mesh, walls) = snapshot(&fire.arena, &input.mesh)?;
        match discover(&mesh, &walls)? {
            Discovered::Complex(mut c) => {
                let halve = if options.split_self_adjacent {
                    self_adjacent_blocks(&mesh, &c)
                } else {
                    Vec::new()
                };
                if halve.is_empty() {
                    c.torus_splits = splits;
                    stages.build += t.elapsed();
                    return Ok(Some((mesh, *c, walls, fire.splits)));
                }
                splits += cut_tori(&mut fire, &halve)?;
            }
            Discovered::Tori(tori) => splits += cut_tori(&mut fire, &tori)?,
        }
    }
    Err(InternalError::new(
        "discovery",
        "toroidal blocks remain after 8 rounds of cutting",
    ))
}

/// The complex of the walls given in the file (MC3D's `--input-has-walls`).
fn given_walls(
    input: &ParamInput,
    stages: &mut Stages,
) -> Result<(TetMesh, Complex, Walls), InternalError> {
    let t = Instant::now();
    let mut arena = Arena::new(input);
    for (f, d) in input.walls.as_deref().unwrap_or_default() {
        let h = arena.half_face(f, 0).expect("wall triangles are faces");
        arena.tag(h, d.clone());
    }
    arena.tag_boundary();
    let (mesh, walls) = snapshot(&arena, &input.mesh)?;
    let c = match discover(&mesh, &walls)? {
        Discovered::Complex(c) => *c,
        Discovered::Tori(t) => {
            return Err(InternalError::new(
                "discovery",
                format!(
                    "the walls given in the file leave {} toroidal blocks",
                    t.len()
                ),
            ))
        }
    };
    stages.build += t.elapsed();
    Ok((mesh, c, walls))
}

/// The exact volume must survive refinement. Only the validator needs the
/// refined tets' volumes: they are computed here (those of unchanged tets
/// taken from the input).
fn check_volume(
    input: &TetMesh,
    refined: &mut TetMesh,
    options: &Options,
) -> Result<(), InternalError> {
    if !options.validate {
        return Ok(());
    }
    refined.inherit_volumes(input);
    if let Some(t) = refined.volume_mismatch(input) {
        return Err(InternalError::new(
            "refinement",
            format!("the pieces of input tet {t} do not add up to its parametric volume"),
        ));
    }
    Ok(())
}

/// Compute the raw motorcycle complex of a checked parametrization, its
/// reductions MC⁺ and MC, and (when asked) the base complex and its
/// reduction; validate each. With `options.input_walls`, the raw complex is
/// that of the walls given in the file instead of a fire's.
pub fn run(input: &ParamInput, options: &Options) -> Result<ParamRun, Error> {
    let mut stages = Stages::default();
    let ties: &[TieBreak] = if options.search {
        &TieBreak::ALL
    } else {
        &[TieBreak::ReachLowId]
    };
    let (mut mesh, raw, fire, splits) = if options.input_walls {
        let (m, c, w) = given_walls(input, &mut stages)?;
        (m, c, w, 0)
    } else {
        complex_of(input, FireRule::Motorcycle, options, &mut stages)?.ok_or_else(|| {
            Error::Limit {
                path: input.path().to_path_buf(),
                message: format!(
                    "the motorcycle fire would refine the mesh beyond {} tets (--max-tets)",
                    options.max_tets
                ),
            }
        })?
    };
    check_volume(&input.mesh, &mut mesh, options)?;
    let (mc_plus, mc) = reduce_both(&mesh, &[(&raw, &fire)], ties, options, &mut stages)?;
    let mut warnings = Vec::new();
    let base = if options.base_complex {
        complex_of(input, FireRule::BaseComplex, options, &mut stages)?
    } else {
        None
    };
    if options.base_complex && base.is_none() {
        warnings.push(format!(
            "base complex not computed: its fire would refine the mesh beyond {} tets \
             (walls of a parametrization that is not integer-grid need not close)",
            options.max_tets
        ));
    }
    let (bc_mesh, bc, bc_reduced) = if let Some((mut bm, bc, bw, _)) = base {
        check_volume(&input.mesh, &mut bm, options)?;
        let bcr = reduce_base(&bm, &bc, &bw, ties, options, &mut stages)?;
        (Some(bm), Some(bc), Some(bcr))
    } else {
        (None, None, None)
    };
    let complexes = Complexes {
        raw,
        mc_plus,
        mc,
        bc,
        bc_reduced,
        facets_tagged: fire.burnt_count(),
        stages,
    };
    Ok(ParamRun {
        mesh,
        bc_mesh,
        complexes,
        edge_splits: splits,
        warnings,
    })
}
