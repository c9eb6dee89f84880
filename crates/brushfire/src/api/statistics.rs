//! The statistics of a run, gathered at the front door from the input,
//! the mesh and the pipeline's result.

use std::time::Instant;

use super::input::Input;
use crate::cells::CellMesh;
use crate::ids::EdgeId;
use crate::param::input::ParamInput;
use crate::param::mesh::TetMesh;
use crate::pipeline::Run;
use crate::stats::{peak_rss_bytes, BlockCounts, Seconds, SerialSources, Statistics};

impl Statistics {
    /// The statistics of a run over `mesh` (the input's), started at `start`.
    pub(crate) fn of<M: CellMesh, R>(
        input: &Input,
        mesh: &M,
        run: &Run<R>,
        start: Instant,
    ) -> Statistics {
        let singular_edges = (0..mesh.edge_count())
            .filter(|&e| mesh.is_singular(EdgeId::new(e)))
            .count();
        let base = run.base.as_ref();
        let sanitize = input.sanitized().map_or(0.0, |r| r.seconds);
        let c = &run.mc;
        Statistics {
            input: input.name().to_string(),
            kind: if M::KIND == "hex" { "hex" } else { "param" }.into(),
            vertices: mesh.vertex_count(),
            cells: mesh.cell_count(),
            singular_edges,
            tets: None,
            tets_after_trace: None,
            tet_splits: None,
            features: None,
            sanitized: None,
            blocks: BlockCounts {
                bc: base.map(|b| b.1.blocks.len()),
                bc_reduced: base.map(|b| b.2.blocks.len()),
                raw: run.raw.blocks.len(),
                mc_plus: run.mc_plus.blocks.len(),
                mc: c.blocks.len(),
            },
            walls: c.walls.len(),
            arcs: c.arcs.len(),
            t_arcs: c.t_arc_count(),
            singular_arcs: c.singular_arc_count(),
            nodes: c.nodes.len(),
            torus_splits: run.raw.torus_splits,
            facets_tagged: run.facets_tagged,
            serial: run
                .serial
                .map_or_else(SerialSources::default, |c| SerialSources {
                    sources: Some(c.sources),
                    traced: Some(c.traced),
                    skipped: Some(c.skipped),
                    already_burnt: Some(c.burnt),
                }),
            seconds: Seconds {
                read: input.read_seconds(),
                sanitize: None,
                trace: run.stages.trace.as_secs_f64(),
                build: run.stages.build.as_secs_f64(),
                reduce: run.stages.reduce.as_secs_f64(),
                validate: run.stages.validate.as_secs_f64(),
                total: input.read_seconds() + sanitize + start.elapsed().as_secs_f64(),
            },
            peak_rss_bytes: peak_rss_bytes(),
            warnings: run.warnings.clone(),
            hexmesh: None,
        }
    }

    /// Add what only a parametrization has: its tets before and after the
    /// motorcycle fire (`refined`, after `splits` edge splits), its
    /// features, and whether and how long it was sanitized.
    pub(crate) fn add_parametrization(
        &mut self,
        input: &Input,
        param: &ParamInput,
        refined: &TetMesh,
        splits: usize,
    ) {
        self.tets = Some(param.mesh.tet_count());
        self.tets_after_trace = Some(refined.tet_count());
        self.tet_splits = Some(splits);
        self.features = Some(param.feature_count());
        self.seconds.sanitize = Some(input.sanitized().map_or(0.0, |r| r.seconds));
        self.sanitized = Some(input.sanitized().is_some());
    }
}
