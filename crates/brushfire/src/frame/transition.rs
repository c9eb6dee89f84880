//! Chart transitions: a rotation from the cube group plus an exact translation.

use super::direction::Dir;
use super::rotation::Rotation;
use crate::exact::Rational;

/// The map `x ↦ R x + t` between two parametric charts.
///
/// Composition reads left to right, as for [`Rotation`]: `a.then(&b)` maps
/// through `a` first, then through `b`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub struct Transition {
    /// The rotational part.
    pub rotation: Rotation,
    /// The translation, applied after the rotation.
    pub shift: [Rational; 3],
}

impl Transition {
    /// The identity map.
    pub fn identity() -> Transition {
        Transition::default()
    }

    /// A transition with the given parts.
    pub fn new(rotation: Rotation, shift: [Rational; 3]) -> Transition {
        Transition { rotation, shift }
    }

    /// A transition with an integer translation.
    pub fn from_int(rotation: Rotation, shift: [i64; 3]) -> Transition {
        Transition {
            rotation,
            shift: shift.map(Rational::from_int),
        }
    }

    /// True for the identity map.
    pub fn is_identity(&self) -> bool {
        self.rotation == Rotation::IDENTITY && self.shift.iter().all(Rational::is_zero)
    }

    /// The image of a point.
    #[inline]
    pub fn apply(&self, x: &[Rational; 3]) -> [Rational; 3] {
        self.rotation.apply_shifted(x, &self.shift)
    }

    /// Coordinate `i` of the image of a point.
    pub fn apply_coordinate(&self, x: &[Rational; 3], i: usize) -> Rational {
        self.rotation.apply_shifted_coordinate(x, &self.shift, i)
    }

    /// The image of a direction (translation does not act on directions).
    pub fn apply_dir(&self, d: Dir) -> Dir {
        self.rotation.apply_dir(d)
    }

    /// `self` first, then `next`: `x ↦ next(self(x))`.
    pub fn then(&self, next: &Transition) -> Transition {
        if next.is_identity() {
            return self.clone();
        }
        if self.is_identity() {
            return next.clone();
        }
        Transition {
            rotation: self.rotation.then(next.rotation),
            shift: next.rotation.apply_shifted(&self.shift, &next.shift),
        }
    }

    /// True when `self.then(next) == *target`; the identity (most facet
    /// steps are) needs no composition.
    pub fn then_is(&self, next: &Transition, target: &Transition) -> bool {
        if self.is_identity() {
            next == target
        } else {
            self.then(next) == *target
        }
    }

    /// The inverse map.
    pub fn inverse(&self) -> Transition {
        let inv = self.rotation.inverse();
        let back = inv.apply(&self.shift);
        Transition {
            rotation: inv,
            shift: back.map(|c| -c),
        }
    }

    /// The same map followed by a translation by `delta`.
    pub fn shifted(&self, delta: &[Rational; 3]) -> Transition {
        Transition {
            rotation: self.rotation,
            shift: std::array::from_fn(|i| &self.shift[i] + &delta[i]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(i: u8) -> Transition {
        let r = Rotation::from_index(i % 24).unwrap();
        let s = [i as i64, -(i as i64) / 2, 3].map(Rational::from_int);
        Transition::new(
            r,
            [s[0].clone(), &s[1] / &Rational::from_int(3), s[2].clone()],
        )
    }

    #[test]
    fn then_is_application_order() {
        let x = [1, -2, 5].map(Rational::from_int);
        for i in 0..24 {
            for j in (0..24).step_by(5) {
                let (a, b) = (sample(i), sample(j));
                assert_eq!(a.then(&b).apply(&x), b.apply(&a.apply(&x)));
            }
        }
    }

    #[test]
    fn inverse_undoes() {
        let x = [7, 0, -3].map(Rational::from_int);
        for i in 0..24 {
            let a = sample(i);
            assert_eq!(a.inverse().apply(&a.apply(&x)), x);
            assert!(a.then(&a.inverse()).is_identity());
        }
    }
}
