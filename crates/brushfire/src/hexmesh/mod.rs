//! Hex meshes from a motorcycle complex (paper Sec. 7.1): integer arc lengths
//! ([`quantize`]), then per-block grids conforming across walls.

pub mod quantize;
