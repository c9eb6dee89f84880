//! Statistics as in the paper's tables, in a fixed JSON schema and as CSV.

use serde::Serialize;

/// Block counts of the five complexes; the base complex and its reduction
/// are `None` unless they were computed.
#[derive(Clone, Debug, Default, Serialize, PartialEq, Eq)]
pub struct BlockCounts {
    /// Base complex.
    pub bc: Option<usize>,
    /// Reduced base complex (BC⁻).
    pub bc_reduced: Option<usize>,
    /// Raw motorcycle complex.
    pub raw: usize,
    /// Motorcycle complex with walls at singularities kept (MC⁺).
    pub mc_plus: usize,
    /// Fully reduced motorcycle complex.
    pub mc: usize,
}

/// Seconds per stage.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Seconds {
    /// Reading and building the mesh (for parametrizations: parsing and
    /// the exact checks).
    pub read: f64,
    /// Making a float parametrization exactly seamless (`None` for hex
    /// meshes; zero when the input needed nothing).
    pub sanitize: Option<f64>,
    /// The fires.
    pub trace: f64,
    /// Discovery, including torus cuts.
    pub build: f64,
    /// Reduction.
    pub reduce: f64,
    /// Validation (stages on two threads add up).
    pub validate: f64,
    /// Everything, validation included.
    pub total: f64,
}

/// The statistics of one input. Element counts (`walls` … `nodes`) are of
/// the fully reduced MC; `torus_splits` and `facets_tagged` of the raw MC.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Statistics {
    /// The input's path or name.
    pub input: String,
    /// `hex` or `param`.
    pub kind: String,
    /// Vertices (referenced by cells).
    pub vertices: usize,
    /// Cells.
    pub cells: usize,
    /// Singular edges.
    pub singular_edges: usize,
    /// Parametrizations: tets of the input (`None` for hex meshes).
    pub tets: Option<usize>,
    /// Parametrizations: tets after the motorcycle fire's splits.
    pub tets_after_trace: Option<usize>,
    /// Parametrizations: edge splits made by the motorcycle fire and its torus cuts.
    pub tet_splits: Option<usize>,
    /// Parametrizations: feature faces and edges given in the file.
    pub features: Option<usize>,
    /// Parametrizations: true when the input was sanitized (paper Sec. 6)
    /// before the fire.
    pub sanitized: Option<bool>,
    /// Blocks per complex.
    pub blocks: BlockCounts,
    /// Walls of the MC (boundary walls included).
    pub walls: usize,
    /// Arcs of the MC.
    pub arcs: usize,
    /// T-arcs of the MC.
    pub t_arcs: usize,
    /// Singular arcs of the MC.
    pub singular_arcs: usize,
    /// Nodes of the MC.
    pub nodes: usize,
    /// Toroidal blocks cut in the raw MC.
    pub torus_splits: usize,
    /// Facets burnt by the MC fire (and its torus cuts).
    pub facets_tagged: usize,
    /// Time per stage.
    pub seconds: Seconds,
    /// Peak resident memory of the process, where the system reports it.
    pub peak_rss_bytes: Option<u64>,
    /// What could not be computed, and why (e.g. a base complex too large).
    pub warnings: Vec<String>,
}

/// The CSV columns, in order: `input`, `error`, then the statistics with
/// nested keys joined by `_`.
pub const CSV_COLUMNS: &[&str] = &[
    "input",
    "error",
    "kind",
    "vertices",
    "cells",
    "singular_edges",
    "tets",
    "tets_after_trace",
    "tet_splits",
    "features",
    "sanitized",
    "blocks_bc",
    "blocks_bc_reduced",
    "blocks_raw",
    "blocks_mc_plus",
    "blocks_mc",
    "walls",
    "arcs",
    "t_arcs",
    "singular_arcs",
    "nodes",
    "torus_splits",
    "facets_tagged",
    "seconds_read",
    "seconds_sanitize",
    "seconds_trace",
    "seconds_build",
    "seconds_reduce",
    "seconds_validate",
    "seconds_total",
    "peak_rss_bytes",
    "warnings",
];

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn opt<T: ToString>(x: &Option<T>) -> String {
    x.as_ref().map(T::to_string).unwrap_or_default()
}

impl Statistics {
    /// One CSV row (matching [`CSV_COLUMNS`]) for a successful input.
    pub fn csv_row(&self) -> String {
        let b = &self.blocks;
        let s = &self.seconds;
        let fields = [
            csv_field(&self.input),
            String::new(),
            self.kind.clone(),
            self.vertices.to_string(),
            self.cells.to_string(),
            self.singular_edges.to_string(),
            opt(&self.tets),
            opt(&self.tets_after_trace),
            opt(&self.tet_splits),
            opt(&self.features),
            opt(&self.sanitized),
            opt(&b.bc),
            opt(&b.bc_reduced),
            b.raw.to_string(),
            b.mc_plus.to_string(),
            b.mc.to_string(),
            self.walls.to_string(),
            self.arcs.to_string(),
            self.t_arcs.to_string(),
            self.singular_arcs.to_string(),
            self.nodes.to_string(),
            self.torus_splits.to_string(),
            self.facets_tagged.to_string(),
            format!("{:.6}", s.read),
            s.sanitize.map(|x| format!("{x:.6}")).unwrap_or_default(),
            format!("{:.6}", s.trace),
            format!("{:.6}", s.build),
            format!("{:.6}", s.reduce),
            format!("{:.6}", s.validate),
            format!("{:.6}", s.total),
            opt(&self.peak_rss_bytes),
            csv_field(&self.warnings.join("; ")),
        ];
        fields.join(",")
    }

    /// One CSV row for an input that failed with `error`.
    pub fn csv_error_row(input: &str, error: &str) -> String {
        let mut fields = vec![csv_field(input), csv_field(error)];
        fields.resize(CSV_COLUMNS.len(), String::new());
        fields.join(",")
    }
}

/// The process's peak resident set size so far (Linux: `VmHWM`).
pub fn peak_rss_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Reset the peak resident set size, so that the next reading covers only
/// what follows (Linux; a no-op elsewhere).
pub fn reset_peak_rss() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

impl Statistics {
    /// The statistics of a pipeline run over `mesh`.
    pub fn of<M: crate::cells::CellMesh>(
        input: &str,
        mesh: &M,
        c: &crate::pipeline::Complexes,
        read_seconds: f64,
        total_seconds: f64,
    ) -> Statistics {
        let singular_edges = (0..mesh.edge_count())
            .filter(|&e| mesh.is_singular(crate::ids::EdgeId::new(e)))
            .count();
        Statistics {
            input: input.to_string(),
            kind: if M::KIND == "hex" {
                "hex".into()
            } else {
                "param".into()
            },
            vertices: mesh.vertex_count(),
            cells: mesh.cell_count(),
            singular_edges,
            tets: None,
            tets_after_trace: None,
            tet_splits: None,
            features: None,
            sanitized: None,
            blocks: BlockCounts {
                bc: c.bc.as_ref().map(|b| b.blocks.len()),
                bc_reduced: c.bc_reduced.as_ref().map(|b| b.blocks.len()),
                raw: c.raw.blocks.len(),
                mc_plus: c.mc_plus.blocks.len(),
                mc: c.mc.blocks.len(),
            },
            walls: c.mc.walls.len(),
            arcs: c.mc.arcs.len(),
            t_arcs: c.mc.t_arc_count(),
            singular_arcs: c.mc.singular_arc_count(),
            nodes: c.mc.nodes.len(),
            torus_splits: c.raw.torus_splits,
            facets_tagged: c.facets_tagged,
            seconds: Seconds {
                read: read_seconds,
                sanitize: None,
                trace: c.stages.trace.as_secs_f64(),
                build: c.stages.build.as_secs_f64(),
                reduce: c.stages.reduce.as_secs_f64(),
                validate: c.stages.validate.as_secs_f64(),
                total: total_seconds,
            },
            peak_rss_bytes: peak_rss_bytes(),
            warnings: Vec::new(),
        }
    }

    /// The statistics as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("statistics serialize")
    }
}
