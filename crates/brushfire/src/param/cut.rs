//! Cutting a toroidal block of a parametrization: a fire in one iso-plane
//! across the block's winding axis, from a seed face (split out of a tet
//! where no tet face lies in such a plane).

use rustc_hash::FxHashMap;

use super::arena::{broken, face, Arena, Face, Level};
use super::fire::{Fire, Plane};
use crate::complex::ToroidalBlock;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::Dir;

/// Cut every toroidal block by an iso-plane across its winding axis, from a
/// seed face (see [`seed`]). Cuts go on through flat walls into other tori
/// of the same round.
pub(super) fn cut_tori(fire: &mut Fire, tori: &[ToroidalBlock]) -> Result<usize, InternalError> {
    // Per tet: the torus it lies in.
    let mut owner: FxHashMap<u32, usize> = FxHashMap::default();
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
        for f in fire.cut(seed, plane, &may_cross)? {
            let t = fire
                .arena
                .half_face(&f, 0)
                .ok_or_else(|| broken(format!("the cut face {f:?} does not exist")))?;
            let o = fire.arena.opposite[t as usize];
            let t = t / 4;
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
fn seed(fire: &mut Fire, torus: &ToroidalBlock) -> Result<(Face, Plane), InternalError> {
    for may_split in [false, true] {
        if let Some(found) = seed_with(fire, torus, may_split)? {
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
) -> Result<Option<(Face, Plane)>, InternalError> {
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
            let value = fire.arena.param(t, v)?[k].clone();
            let others: Vec<u32> = tet.iter().copied().filter(|&x| x != v).collect();
            // The side of the plane each other corner is on, by comparison
            // (a filter on doubles, exact when close), not the sign of a
            // difference, which reduces a wide value.
            let mut signs = Vec::with_capacity(3);
            for &x in &others {
                signs.push(fire.arena.param(t, x)?[k].cmp(&value) as i32);
            }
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
                let h = fire
                    .arena
                    .half_of(t, &f)
                    .ok_or_else(|| broken(format!("tet {t} does not have the face {f:?}")))?;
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
                let u = fire
                    .arena
                    .tet_with(&[x, y], t)
                    .ok_or_else(|| broken(format!("the edge {:?} does not exist", [x, y])))?;
                let (px, py) = (
                    fire.arena.param(u, x)?[k].clone(),
                    fire.arena.param(u, y)?[k].clone(),
                );
                let lambda = &(&value - &px) / &(&py - &px);
                let (lambda, e) = if x < y {
                    (lambda, [x, y])
                } else {
                    (&Rational::ONE - &lambda, [y, x])
                };
                // The plane's value is the new point's coordinate when it
                // was read in the chart the ends were.
                let chart = fire.arena.original[t as usize];
                let level = (fire.arena.original[u as usize] == chart).then_some(Level {
                    chart,
                    axis: k,
                    value: &value,
                });
                corners.push(fire.arena.split(e, &lambda, u, level)?);
                fire.splits += 1;
            }
            let f = face(corners[0], corners[1], corners[2]);
            let holder = fire
                .arena
                .tet_with(&f, t)
                .ok_or_else(|| broken(format!("the seed face {f:?} does not exist")))?;
            let plane = Plane {
                axis,
                value,
                chart: fire.arena.original[holder as usize],
            };
            return Ok(Some((f, plane)));
        }
    }
    Ok(None)
}
