//! The subcommands.

mod complex;
mod demo;
mod generate;
pub(crate) mod hexmesh;
mod render;
mod sanitize;
mod stats;
mod tmesh;
mod validate;
mod view;

pub use complex::complex;
pub use demo::demo;
pub use generate::{generate, GenerateArgs};
pub use hexmesh::{hexmesh, HexMeshArgs, SizingFlags};
pub use render::{parse_factor, render, RenderArgs};
pub use sanitize::sanitize;
pub use stats::stats;
pub use tmesh::{tmesh, TMeshArgs};
pub use validate::validate;
pub use view::{view, ViewArgs};

/// Print an input's notes on standard error.
fn print_notes(input: &std::path::Path, notes: &[String]) {
    for n in notes {
        eprintln!("note: {}: {n}", input.display());
    }
}
