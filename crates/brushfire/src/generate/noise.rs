//! Noise on a parametrization: what a numerical solver's output looks like,
//! for the sanitizer's demo and tests.

use crate::exact::Rational;
use crate::io::hexex::RawParamMesh;

/// A deterministic stream of numbers in [−1, 1] (xorshift).
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// `raw` with every parameter of every corner moved by up to `relative` of
/// its size (at least 1), independently and the same way for the same
/// `seed`: no face is exactly seamless any more. The values are doubles.
pub fn perturbed(raw: &RawParamMesh, relative: f64, seed: u64) -> RawParamMesh {
    let mut noise = Noise(seed.max(1));
    let mut out = raw.clone();
    for corners in &mut out.params {
        for x in corners.iter_mut().flatten() {
            let v = x.to_f64();
            let moved = v + relative * v.abs().max(1.0) * noise.next();
            *x = Rational::parse(&crate::io::hexex::exact_decimal(moved))
                .expect("an exact decimal parses");
        }
    }
    out
}
