//! Statistics as in the paper's tables: one `Serialize` struct whose fields
//! are the JSON schema and, flattened, the CSV columns.

use serde::Serialize;

use crate::hexmesh::HexMeshStatistics;

mod flatten;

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

/// What the sparse serial fire (`--serial`, [`Options::serial`](crate::Options::serial))
/// did with its sources: a singular edge and an inner face (a hex mesh) or
/// a half-plane (a parametrization) at it. Every field is `None` for the
/// simultaneous fire.
#[derive(Clone, Debug, Default, Serialize, PartialEq, Eq)]
pub struct SerialSources {
    /// Sources in all (`traced + skipped + already_burnt`).
    pub sources: Option<usize>,
    /// Sources traced, each to exhaustion.
    pub traced: Option<usize>,
    /// Sources skipped as not necessary (their neighbours around the edge
    /// already keep every sector at 180° or less).
    pub skipped: Option<usize>,
    /// Sources an earlier source's fire had burnt when their turn came.
    pub already_burnt: Option<usize>,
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
    /// Validation, including the check that a refined parametrization
    /// keeps the input's exact volume (stages on two threads add up).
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
    /// The sparse serial fire's sources (all `None` without `--serial`).
    pub serial: SerialSources,
    /// Time per stage.
    pub seconds: Seconds,
    /// Peak resident memory of the process, where the system reports it.
    pub peak_rss_bytes: Option<u64>,
    /// What could not be computed, and why (e.g. a base complex too large).
    pub warnings: Vec<String>,
    /// The hex mesh made from the complex, when one was asked for
    /// (`stats --hexmesh`, `hexmesh --json`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hexmesh: Option<HexMeshStatistics>,
}

impl Statistics {
    /// The statistics as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("statistics serialize")
    }

    /// The CSV header: `input`, `error`, then every other field of the JSON
    /// schema with nested keys joined by `_` (`blocks_mc`, `seconds_total`);
    /// with `hexmesh`, the hex mesh's columns after them (`hexmesh_hexes`).
    ///
    /// ```
    /// use brushfire::Statistics;
    ///
    /// let header = Statistics::csv_header(false);
    /// assert!(header.starts_with("input,error,kind,vertices,"));
    /// assert!(header.contains(",blocks_mc_plus,blocks_mc,"));
    /// assert!(Statistics::csv_header(true).starts_with(&header));
    /// assert!(Statistics::csv_header(true).contains(",hexmesh_hexes,"));
    /// ```
    pub fn csv_header(hexmesh: bool) -> String {
        let like = Statistics {
            hexmesh: hexmesh.then(HexMeshStatistics::default),
            ..Statistics::default()
        };
        let mut names = vec!["input".to_string(), "error".to_string()];
        names.extend(
            flatten::fields(&like)
                .into_iter()
                .skip(1)
                .map(|(name, _)| name),
        );
        names.join(",")
    }

    /// This input's CSV row, in [`Statistics::csv_header`]'s columns (with
    /// the hex mesh's when it has them).
    pub fn csv_row(&self) -> String {
        let fields = flatten::fields(self);
        let mut row = vec![csv_field(&fields[0].1), String::new()];
        row.extend(fields.into_iter().skip(1).map(|(_, v)| csv_field(&v)));
        row.join(",")
    }

    /// The CSV row of an input that failed with `error`: its name, the
    /// error, and empty columns (as many as [`Statistics::csv_header`]
    /// has with `hexmesh`).
    pub fn csv_error_row(input: &str, error: &str, hexmesh: bool) -> String {
        let columns = Statistics::csv_header(hexmesh).split(',').count();
        let mut row = vec![csv_field(input), csv_field(error)];
        row.resize(columns, String::new());
        row.join(",")
    }

    /// Reset the process's peak resident memory, so that the next
    /// statistics report only what follows (Linux; a no-op elsewhere).
    pub fn reset_peak_rss() {
        let _ = std::fs::write("/proc/self/clear_refs", "5");
    }
}

/// A CSV field, quoted when it has to be.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The process's peak resident set size so far (Linux: `VmHWM`).
pub(crate) fn peak_rss_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
