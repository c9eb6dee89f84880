//! What every fire shares, whatever it burns: the stopping rule and the
//! order in which singularities are ignited.

/// Which fire to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FireRule {
    /// Stop where a front meets burnt terrain (stopping rule (i)): the motorcycle complex.
    Motorcycle,
    /// Burn whole sheets, stopping only at singularities and the boundary: the base complex.
    BaseComplex,
}

/// The order in which singular edges are ignited. Fronts that meet at the
/// same distance are resolved by queue order, so the two orders give two
/// equally valid raw complexes. Both follow the mesh's canonical order
/// ([`crate::cells::Canonical`]: by position), never its numbering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ignition {
    /// Singular edges in increasing canonical order.
    Forward,
    /// Singular edges in decreasing canonical order.
    Reverse,
    /// Sparse serial construction ([`crate::Options::serial`]): one source
    /// at a time, each traced to exhaustion, unnecessary ones skipped.
    Serial,
}
