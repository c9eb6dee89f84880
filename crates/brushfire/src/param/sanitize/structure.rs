//! What the sanitizer reads off a nearly seamless parametrization, with a
//! tolerance relative to its size: each facet's rotation, the cut facets
//! and their sheets, the boundary facets' aligned axes and their sheets, and
//! the sectors of tet corners around each vertex.

use std::collections::VecDeque;

use crate::error::{InputError, InputErrorKind};
use crate::exact::Rational;
use crate::frame::Rotation;
use crate::ids::{EdgeId, VertexId};
use crate::io::hexex::RawParamMesh;
use crate::shapes::tet::SHAPE;
use crate::topology::{Connectivity, NO_CELL};

type V = [f64; 3];

/// A cut facet, oriented as its sheet is.
pub struct CutFacet {
    /// Its sheet.
    pub sheet: usize,
    /// Per vertex: its corner (`4 · tet + local`) on the sheet's back side
    /// and on its front side.
    pub corners: [(usize, usize); 3],
}

/// A cut sheet: `front = R · back + T` on all its facets.
pub struct CutSheet {
    /// Per component `i` of the image: the source component and its sign.
    pub rotation_map: [(usize, i8); 3],
    /// The translation estimated from the input.
    pub translation: V,
}

/// A boundary facet.
pub struct BoundaryFacet {
    /// Its align sheet.
    pub sheet: usize,
    /// The constant component.
    pub axis: usize,
    /// Its corners (`4 · tet + local`).
    pub corners: [usize; 3],
}

/// The structure of a parametrization.
pub struct Structure {
    /// The largest parameter magnitude (at least 1).
    pub scale: f64,
    /// The tolerance of every decision.
    pub tolerance: f64,
    /// Per corner (`4 · tet + local`), its sector.
    pub sector: Vec<usize>,
    /// Number of sectors.
    pub sector_count: usize,
    /// Per scalar sector unknown (`3 · sector + component`), the average
    /// of its corners' input values.
    pub estimate: Vec<f64>,
    /// The cut facets.
    pub cut_facets: Vec<CutFacet>,
    /// The cut sheets.
    pub cut_sheets: Vec<CutSheet>,
    /// The boundary facets.
    pub boundary_facets: Vec<BoundaryFacet>,
    /// Per align sheet, its value estimated from the input.
    pub align_sheets: Vec<f64>,
}

/// A facet's fitted transition from its first tet's chart to its second's.
#[derive(Clone, Copy)]
struct Fit {
    rotation: Rotation,
    translation: V,
    cut: bool,
}

fn sub(a: &V, b: &V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn norm(a: &V) -> f64 {
    a.iter().fold(0f64, |m, x| m.max(x.abs()))
}

fn corner_of(raw: &RawParamMesh, t: usize, v: VertexId) -> usize {
    4 * t
        + raw.tets[t]
            .iter()
            .position(|&x| x == v.0)
            .expect("a corner")
}

/// A union-find over corners.
fn find(parent: &mut [u32], x: usize) -> usize {
    let mut r = x;
    while parent[r] as usize != r {
        r = parent[r] as usize;
    }
    let mut y = x;
    while parent[y] as usize != r {
        let next = parent[y] as usize;
        parent[y] = r as u32;
        y = next;
    }
    r
}

impl Structure {
    /// Read the structure of `raw`, or say why it cannot be sanitized.
    pub fn analyze(raw: &RawParamMesh) -> Result<Structure, InputError> {
        let fail =
            |t: usize, kind: InputErrorKind| InputError::new(&raw.path, raw.tet_location(t), kind);
        let p: Vec<[V; 4]> = raw
            .params
            .iter()
            .map(|c| std::array::from_fn(|k| std::array::from_fn(|i| c[k][i].to_f64())))
            .collect();
        let scale = p
            .iter()
            .flatten()
            .flatten()
            .fold(1f64, |m, x| m.max(x.abs()));
        let tolerance = 1e-6 * scale;
        for (t, c) in p.iter().enumerate() {
            let [a, b, d] = [sub(&c[1], &c[0]), sub(&c[2], &c[0]), sub(&c[3], &c[0])];
            let det = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
                + a[2] * (b[0] * d[1] - b[1] * d[0]);
            if det < -tolerance.powi(3) {
                return Err(fail(
                    t,
                    InputErrorKind::InvertedChart {
                        tet: t,
                        volume: Rational::parse(&format!("{:.3e}", det / 6.0))
                            .unwrap_or(Rational::ZERO),
                    },
                ));
            }
        }
        let cells: Vec<VertexId> = raw.tets.iter().flatten().map(|&v| VertexId(v)).collect();
        let conn = Connectivity::build(&SHAPE, &cells, raw.positions.len(), &raw.path, &|v| {
            v.index()
        })?;
        let nf = conn.facet_halves.len();
        let facet_vertices = |f: usize| &conn.facet_vertices[3 * f..3 * f + 3];
        let face_ids = |f: usize| {
            let v = facet_vertices(f);
            [v[0].0, v[1].0, v[2].0]
        };
        // Per interior facet: the rotation that fits best, and whether it is a cut.
        let mut fits: Vec<Option<Fit>> = vec![None; nf];
        for (f, fit) in fits.iter_mut().enumerate() {
            let [a, b] = conn.facet_halves[f];
            if b == NO_CELL {
                continue;
            }
            let (ta, tb) = (a as usize / 4, b as usize / 4);
            let vs = facet_vertices(f);
            let pa: Vec<V> = vs
                .iter()
                .map(|&v| p[ta][corner_of(raw, ta, v) % 4])
                .collect();
            let pb: Vec<V> = vs
                .iter()
                .map(|&v| p[tb][corner_of(raw, tb, v) % 4])
                .collect();
            let (best, err) = Rotation::all()
                .map(|r| {
                    let e = (1..3)
                        .map(|k| {
                            norm(&sub(
                                &r.apply_to(&sub(&pa[k], &pa[0])),
                                &sub(&pb[k], &pb[0]),
                            ))
                        })
                        .fold(0f64, f64::max);
                    (r, e)
                })
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .expect("24 rotations");
            if err > 1e3 * tolerance {
                return Err(fail(
                    ta,
                    InputErrorKind::NotSeamless {
                        face: face_ids(f),
                        tets: [ta, tb],
                        off: Some(err),
                    },
                ));
            }
            let mut translation = [0f64; 3];
            for k in 0..3 {
                let moved = best.apply_to(&pa[k]);
                for i in 0..3 {
                    translation[i] += (pb[k][i] - moved[i]) / 3.0;
                }
            }
            let cut = best != Rotation::IDENTITY || norm(&translation) > tolerance;
            *fit = Some(Fit {
                rotation: best,
                translation,
                cut,
            });
        }
        // Sectors: corners at one vertex joined across facets that are no cut.
        let mut parent: Vec<u32> = (0..4 * raw.tets.len() as u32).collect();
        for (f, fit) in fits.iter().enumerate() {
            let Some(fit) = fit else { continue };
            if fit.cut {
                continue;
            }
            let [a, b] = conn.facet_halves[f];
            for &v in facet_vertices(f) {
                let (x, y) = (
                    corner_of(raw, a as usize / 4, v),
                    corner_of(raw, b as usize / 4, v),
                );
                let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
                parent[rx] = ry as u32;
            }
        }
        let mut sector_id = vec![usize::MAX; parent.len()];
        let mut sector = vec![0usize; parent.len()];
        let mut count = 0;
        for (c, slot) in sector.iter_mut().enumerate() {
            let r = find(&mut parent, c);
            if sector_id[r] == usize::MAX {
                sector_id[r] = count;
                count += 1;
            }
            *slot = sector_id[r];
        }
        let mut estimate = vec![0f64; 3 * count];
        let mut members = vec![0u32; count];
        for (c, &s) in sector.iter().enumerate() {
            members[s] += 1;
            for i in 0..3 {
                estimate[3 * s + i] += p[c / 4][c % 4][i];
            }
        }
        for (x, e) in estimate.iter_mut().enumerate() {
            *e /= f64::from(members[x / 3]);
        }
        let mut s = Structure {
            scale,
            tolerance,
            sector,
            sector_count: count,
            estimate,
            cut_facets: Vec::new(),
            cut_sheets: Vec::new(),
            boundary_facets: Vec::new(),
            align_sheets: Vec::new(),
        };
        s.cut_sheets(raw, &conn, &fits, &p)?;
        s.align_sheets(raw, &conn, &p)?;
        Ok(s)
    }

    /// Group the cut facets into sheets, oriented consistently, across the
    /// interior regular edges that hold exactly two cut facets.
    fn cut_sheets(
        &mut self,
        raw: &RawParamMesh,
        conn: &Connectivity,
        fits: &[Option<Fit>],
        p: &[[V; 4]],
    ) -> Result<(), InputError> {
        let nf = conn.facet_halves.len();
        // Per cut facet: its neighbours in a sheet, with the orientation
        // parity between them.
        let mut links: Vec<Vec<(usize, u8)>> = vec![Vec::new(); nf];
        for e in 0..conn.edge_vertices.len() {
            if conn.edge_boundary[e] {
                continue;
            }
            let fan = conn.fan(EdgeId::new(e));
            let n = fan.cells.len();
            // The rotation from cells[i − 1]'s chart to cells[i]'s.
            let step = |i: usize| -> Option<Rotation> {
                let f = fan.facets[i].index();
                let fit = fits[f]?;
                let from = fan.cells[(i + n - 1) % n].0;
                let first = conn.facet_halves[f][0] / 4;
                Some(if from == first {
                    fit.rotation
                } else {
                    fit.rotation.inverse()
                })
            };
            let mut around = Rotation::IDENTITY;
            for i in 0..n {
                around = around.then(step(i).expect("interior facets have fits"));
            }
            let cuts: Vec<usize> = (0..n)
                .filter(|&i| fits[fan.facets[i].index()].is_some_and(|x| x.cut))
                .collect();
            if around != Rotation::IDENTITY {
                self.check_singular_edge(raw, conn, e, around, p, fan.cells[n - 1].index())?;
                continue;
            }
            let [i, j] = cuts[..] else { continue };
            let (fi, fj) = (fan.facets[i].index(), fan.facets[j].index());
            // fi from cells[i − 1] ⟺ fj from cells[j] (both cross from the run before i).
            let from_i = u8::from(conn.facet_halves[fi][0] / 4 != fan.cells[(i + n - 1) % n].0);
            let from_j = u8::from(conn.facet_halves[fj][0] / 4 != fan.cells[j].0);
            links[fi].push((fj, from_i ^ from_j));
            links[fj].push((fi, from_i ^ from_j));
        }
        let mut sheet = vec![usize::MAX; nf];
        let mut flip = vec![0u8; nf];
        for root in 0..nf {
            if sheet[root] != usize::MAX || !fits[root].is_some_and(|x| x.cut) {
                continue;
            }
            let id = self.cut_sheets.len();
            sheet[root] = id;
            let oriented = |f: usize, flip: u8| {
                let fit = fits[f].expect("cut facets are interior");
                if flip == 0 {
                    (fit.rotation, fit.translation)
                } else {
                    let r = fit.rotation.inverse();
                    let t = r.apply_to(&fit.translation);
                    (r, [-t[0], -t[1], -t[2]])
                }
            };
            let (rotation, _) = oriented(root, 0);
            let mut sum = [0f64; 3];
            let mut facets = 0f64;
            let mut queue = VecDeque::from([root]);
            while let Some(f) = queue.pop_front() {
                let (r, t) = oriented(f, flip[f]);
                if r != rotation {
                    return Err(self.inconsistent(raw, conn, f));
                }
                for i in 0..3 {
                    sum[i] += t[i];
                }
                facets += 1.0;
                self.cut_facets
                    .push(self.cut_facet(raw, conn, f, flip[f], id));
                for &(g, parity) in &links[f] {
                    let want = flip[f] ^ parity;
                    if sheet[g] == usize::MAX {
                        sheet[g] = id;
                        flip[g] = want;
                        queue.push_back(g);
                    } else if sheet[g] == id && flip[g] != want {
                        return Err(self.inconsistent(raw, conn, g));
                    }
                }
            }
            self.cut_sheets.push(CutSheet {
                rotation_map: rotation_map(rotation),
                translation: sum.map(|x| x / facets),
            });
        }
        Ok(())
    }

    fn cut_facet(
        &self,
        raw: &RawParamMesh,
        conn: &Connectivity,
        f: usize,
        flip: u8,
        sheet: usize,
    ) -> CutFacet {
        let [a, b] = conn.facet_halves[f];
        let (back, front) = if flip == 0 {
            (a / 4, b / 4)
        } else {
            (b / 4, a / 4)
        };
        let vs = &conn.facet_vertices[3 * f..3 * f + 3];
        CutFacet {
            sheet,
            corners: std::array::from_fn(|k| {
                (
                    corner_of(raw, back as usize, vs[k]),
                    corner_of(raw, front as usize, vs[k]),
                )
            }),
        }
    }

    fn inconsistent(&self, raw: &RawParamMesh, conn: &Connectivity, f: usize) -> InputError {
        let t = conn.facet_halves[f][0] as usize / 4;
        let v = &conn.facet_vertices[3 * f..3 * f + 3];
        InputError::new(
            &raw.path,
            raw.tet_location(t),
            InputErrorKind::InconsistentCut {
                face: [v[0].0, v[1].0, v[2].0],
            },
        )
    }

    /// A singular edge must turn about its own direction, and lie along it.
    fn check_singular_edge(
        &self,
        raw: &RawParamMesh,
        conn: &Connectivity,
        e: usize,
        around: Rotation,
        p: &[[V; 4]],
        t: usize,
    ) -> Result<(), InputError> {
        let [a, b] = conn.edge_vertices[e];
        let d = sub(
            &p[t][corner_of(raw, t, b) % 4],
            &p[t][corner_of(raw, t, a) % 4],
        );
        let k = (0..3)
            .max_by(|&i, &j| d[i].abs().total_cmp(&d[j].abs()))
            .expect("three axes");
        let off = (0..3)
            .filter(|&i| i != k)
            .fold(0f64, |m, i| m.max(d[i].abs()));
        let here = |kind| InputError::new(&raw.path, raw.tet_location(t), kind);
        if off > 1e3 * self.tolerance {
            return Err(here(InputErrorKind::SingularEdgeNotAligned {
                edge: [a.0, b.0],
                off: Some(off),
            }));
        }
        if around.fixed_axis().map(|x| x.index()) != Some(k) {
            return Err(here(InputErrorKind::Holonomy { edge: [a.0, b.0] }));
        }
        Ok(())
    }

    /// The boundary facets' aligned axes, grouped into sheets across
    /// boundary edges where both facets share axis and sectors.
    fn align_sheets(
        &mut self,
        raw: &RawParamMesh,
        conn: &Connectivity,
        p: &[[V; 4]],
    ) -> Result<(), InputError> {
        let nf = conn.facet_halves.len();
        let mut axis = vec![usize::MAX; nf];
        for (f, ax) in axis.iter_mut().enumerate() {
            let [a, b] = conn.facet_halves[f];
            if b != NO_CELL {
                continue;
            }
            let t = a as usize / 4;
            let vs = &conn.facet_vertices[3 * f..3 * f + 3];
            let q: Vec<V> = vs.iter().map(|&v| p[t][corner_of(raw, t, v) % 4]).collect();
            let spread = |i: usize| {
                let (lo, hi) = q
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x[i]), h.max(x[i])));
                hi - lo
            };
            let k = (0..3)
                .min_by(|&i, &j| spread(i).total_cmp(&spread(j)))
                .expect("three axes");
            if spread(k) > 1e3 * self.tolerance {
                return Err(InputError::new(
                    &raw.path,
                    raw.tet_location(t),
                    InputErrorKind::BoundaryNotAligned {
                        face: [vs[0].0, vs[1].0, vs[2].0],
                        tet: t,
                        spread: Some(spread(k)),
                    },
                ));
            }
            *ax = k;
        }
        let corners = |f: usize| -> [usize; 3] {
            let t = conn.facet_halves[f][0] as usize / 4;
            let vs = &conn.facet_vertices[3 * f..3 * f + 3];
            std::array::from_fn(|k| corner_of(raw, t, vs[k]))
        };
        // Links across boundary edges.
        let mut links: Vec<Vec<usize>> = vec![Vec::new(); nf];
        for e in 0..conn.edge_vertices.len() {
            if !conn.edge_boundary[e] {
                continue;
            }
            let fan = conn.fan(EdgeId::new(e));
            let (f, g) = (
                fan.facets[0].index(),
                fan.facets[fan.facets.len() - 1].index(),
            );
            if axis[f] != axis[g] {
                continue;
            }
            let same_sectors = conn.edge_vertices[e].iter().all(|&v| {
                let sector_in = |h: usize| {
                    let t = conn.facet_halves[h][0] as usize / 4;
                    self.sector[corner_of(raw, t, v)]
                };
                sector_in(f) == sector_in(g)
            });
            if same_sectors {
                links[f].push(g);
                links[g].push(f);
            }
        }
        let mut sheet = vec![usize::MAX; nf];
        for root in 0..nf {
            if axis[root] == usize::MAX || sheet[root] != usize::MAX {
                continue;
            }
            let id = self.align_sheets.len();
            sheet[root] = id;
            let (mut sum, mut n) = (0f64, 0f64);
            let mut queue = VecDeque::from([root]);
            while let Some(f) = queue.pop_front() {
                let c = corners(f);
                for &x in &c {
                    sum += p[x / 4][x % 4][axis[f]];
                    n += 1.0;
                }
                self.boundary_facets.push(BoundaryFacet {
                    sheet: id,
                    axis: axis[f],
                    corners: c,
                });
                for &g in &links[f] {
                    if sheet[g] == usize::MAX {
                        sheet[g] = id;
                        queue.push_back(g);
                    }
                }
            }
            self.align_sheets.push(sum / n);
        }
        Ok(())
    }
}

/// Per image component `i`: the source component and sign of `r`.
fn rotation_map(r: Rotation) -> [(usize, i8); 3] {
    std::array::from_fn(|i| {
        (0..3)
            .find_map(|j| {
                let mut e = [0i64; 3];
                e[j] = 1;
                let image = r.apply_int(e)[i];
                (image != 0).then_some((j, image as i8))
            })
            .expect("a signed permutation")
    })
}
