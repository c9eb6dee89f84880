//! Parametric frames: axes, directions, the cube rotation group and chart
//! transitions.

mod direction;
mod rotation;
mod transition;

pub use direction::{Axis, Dir};
pub use rotation::Rotation;
pub use transition::Transition;
