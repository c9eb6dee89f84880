//! Quantization placeholder.
fn main() {}
