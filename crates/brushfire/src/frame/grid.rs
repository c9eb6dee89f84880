//! Chart transitions with integer shifts: what a hex mesh's charts (unit
//! cubes glued by rotations) compose to, kept in machine integers.

use super::direction::Dir;
use super::rotation::Rotation;
use super::transition::Transition;
use crate::exact::Rational;

/// The map `x ↦ R x + t` with an integer `t`, composed as [`Transition`] is
/// (`a.then(&b)` maps through `a` first).
///
/// The shift is an `i32`: on a hex mesh a developed chart's shift is bounded
/// by the number of cells on the path that composed it, and meshes have
/// fewer than `u32::MAX / 12` cells, so no composition discovery makes
/// overflows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct GridTransition {
    /// The rotational part.
    pub rotation: Rotation,
    /// The translation, applied after the rotation.
    pub shift: [i32; 3],
}

impl GridTransition {
    /// The identity map.
    pub const IDENTITY: GridTransition = GridTransition {
        rotation: Rotation::IDENTITY,
        shift: [0; 3],
    };

    /// The image of an integer point.
    #[inline]
    pub fn apply(&self, x: [i32; 3]) -> [i32; 3] {
        let r = self.rotation.apply_to(&x);
        std::array::from_fn(|i| r[i] + self.shift[i])
    }

    /// The image of a direction.
    #[inline]
    pub fn apply_dir(&self, d: Dir) -> Dir {
        self.rotation.apply_dir(d)
    }

    /// `self` first, then `next`: `x ↦ next(self(x))`.
    #[inline]
    pub fn then(&self, next: &GridTransition) -> GridTransition {
        GridTransition {
            rotation: self.rotation.then(next.rotation),
            shift: next.apply(self.shift),
        }
    }

    /// The inverse map.
    pub fn inverse(&self) -> GridTransition {
        let inv = self.rotation.inverse();
        GridTransition {
            rotation: inv,
            shift: inv.apply_to(&self.shift).map(|c| -c),
        }
    }

    /// The same map followed by a translation by `delta`.
    #[inline]
    pub fn shifted(&self, delta: [i32; 3]) -> GridTransition {
        GridTransition {
            rotation: self.rotation,
            shift: std::array::from_fn(|i| self.shift[i] + delta[i]),
        }
    }

    /// The same map with exact coordinates.
    pub fn to_exact(self) -> Transition {
        Transition::new(
            self.rotation,
            self.shift.map(|c| Rational::from_int(i64::from(c))),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(i: u8) -> GridTransition {
        GridTransition {
            rotation: Rotation::from_index(i % 24).unwrap(),
            shift: [i as i32, -(i as i32) / 2, 3],
        }
    }

    #[test]
    fn composes_as_the_exact_transition() {
        let x = [1, -2, 5];
        let exact_x = x.map(|c| Rational::from_int(i64::from(c)));
        for i in 0..24 {
            for j in (0..24).step_by(5) {
                let (a, b) = (sample(i), sample(j));
                assert_eq!(a.then(&b).apply(x), b.apply(a.apply(x)));
                assert_eq!(a.then(&b).to_exact(), a.to_exact().then(&b.to_exact()));
                assert_eq!(
                    a.apply(x).map(|c| Rational::from_int(i64::from(c))),
                    a.to_exact().apply(&exact_x)
                );
            }
            let a = sample(i);
            assert_eq!(a.inverse().to_exact(), a.to_exact().inverse());
            assert_eq!(a.then(&a.inverse()), GridTransition::IDENTITY);
        }
    }
}
