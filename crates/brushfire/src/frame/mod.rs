//! Parametric frames: axes, directions, the cube rotation group and chart
//! transitions.

mod direction;
mod grid;
mod rotation;
mod transition;

pub use direction::{Axis, Dir};
pub use grid::GridTransition;
pub use rotation::Rotation;
pub use transition::Transition;
