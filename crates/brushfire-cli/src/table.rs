//! Plain-text tables of statistics for the terminal.

use brushfire::Statistics;

fn opt(x: Option<usize>) -> String {
    x.map(|v| v.to_string()).unwrap_or_else(|| "-".into())
}

/// The header line.
pub fn header() -> String {
    format!(
        "{:<44} {:>7} {:>6} {:>6} {:>6} {:>6} {:>6} {:>5} {:>5} {:>5} {:>5} {:>8}",
        "input", "cells", "sing", "BC", "BC-", "raw", "MC+", "MC", "arcs", "T", "tori", "seconds"
    )
}

/// One line per input.
pub fn row(s: &Statistics) -> String {
    let name: String = s
        .input
        .chars()
        .rev()
        .take(44)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    format!(
        "{:<44} {:>7} {:>6} {:>6} {:>6} {:>6} {:>6} {:>5} {:>5} {:>5} {:>5} {:>8.3}",
        name,
        s.cells,
        s.singular_edges,
        opt(s.blocks.bc),
        opt(s.blocks.bc_reduced),
        s.blocks.raw,
        s.blocks.mc_plus,
        s.blocks.mc,
        s.arcs,
        s.t_arcs,
        s.torus_splits,
        s.seconds.total
    )
}
