//! The 24 orientation-preserving signed permutations of (u, v, w).
//!
//! A [`Rotation`] is an index into a table built at compile time, with
//! precomputed composition and inverse tables. Composition reads left to
//! right: `a.then(b)` applies `a` first, then `b`.

use super::direction::{Axis, Dir};
use crate::exact::Rational;

/// A signed permutation matrix: `(R x)[i] = sign[i] * x[perm[i]]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct SignedPerm {
    perm: [u8; 3],
    sign: [i8; 3],
}

const fn perm_parity(p: [u8; 3]) -> i8 {
    let mut inversions = 0;
    let mut i = 0;
    while i < 3 {
        let mut j = i + 1;
        while j < 3 {
            if p[i] > p[j] {
                inversions += 1;
            }
            j += 1;
        }
        i += 1;
    }
    if inversions % 2 == 0 {
        1
    } else {
        -1
    }
}

const PERMS: [[u8; 3]; 6] = [
    [0, 1, 2],
    [0, 2, 1],
    [1, 0, 2],
    [1, 2, 0],
    [2, 0, 1],
    [2, 1, 0],
];

const fn build_table() -> [SignedPerm; 24] {
    let mut out = [SignedPerm {
        perm: [0, 1, 2],
        sign: [1, 1, 1],
    }; 24];
    let mut n = 0;
    let mut p = 0;
    while p < 6 {
        let mut bits = 0;
        while bits < 8 {
            let sign = [
                if bits & 1 != 0 { -1 } else { 1 },
                if bits & 2 != 0 { -1 } else { 1 },
                if bits & 4 != 0 { -1 } else { 1 },
            ];
            if perm_parity(PERMS[p]) * sign[0] * sign[1] * sign[2] == 1 {
                out[n] = SignedPerm {
                    perm: PERMS[p],
                    sign,
                };
                n += 1;
            }
            bits += 1;
        }
        p += 1;
    }
    out
}

const TABLE: [SignedPerm; 24] = build_table();

const fn index_of(m: SignedPerm) -> u8 {
    let mut i = 0;
    while i < 24 {
        let t = TABLE[i];
        if t.perm[0] == m.perm[0]
            && t.perm[1] == m.perm[1]
            && t.perm[2] == m.perm[2]
            && t.sign[0] == m.sign[0]
            && t.sign[1] == m.sign[1]
            && t.sign[2] == m.sign[2]
        {
            return i as u8;
        }
        i += 1;
    }
    panic!("not an orientation-preserving signed permutation")
}

/// `a` then `b`: `(b(a x))[i] = sb[i] * sa[pb[i]] * x[pa[pb[i]]]`.
const fn compose_perms(a: SignedPerm, b: SignedPerm) -> SignedPerm {
    let mut perm = [0u8; 3];
    let mut sign = [0i8; 3];
    let mut i = 0;
    while i < 3 {
        let k = b.perm[i] as usize;
        perm[i] = a.perm[k];
        sign[i] = b.sign[i] * a.sign[k];
        i += 1;
    }
    SignedPerm { perm, sign }
}

const fn build_compose() -> [[u8; 24]; 24] {
    let mut out = [[0u8; 24]; 24];
    let mut a = 0;
    while a < 24 {
        let mut b = 0;
        while b < 24 {
            out[a][b] = index_of(compose_perms(TABLE[a], TABLE[b]));
            b += 1;
        }
        a += 1;
    }
    out
}

const fn build_inverse(compose: &[[u8; 24]; 24]) -> [u8; 24] {
    let mut out = [0u8; 24];
    let mut a = 0;
    while a < 24 {
        let mut b = 0;
        while b < 24 {
            if compose[a][b] == 0 {
                out[a] = b as u8;
            }
            b += 1;
        }
        a += 1;
    }
    out
}

const COMPOSE: [[u8; 24]; 24] = build_compose();
const INVERSE: [u8; 24] = build_inverse(&COMPOSE);

/// One of the 24 rotations of the cube, as an index with table lookups.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Rotation(u8);

impl Rotation {
    /// The identity.
    pub const IDENTITY: Rotation = Rotation(0);

    /// All 24 rotations.
    pub fn all() -> impl Iterator<Item = Rotation> {
        (0..24).map(Rotation)
    }

    /// The rotation with table index `i` (0..24).
    #[cfg(test)]
    pub fn from_index(i: u8) -> Option<Rotation> {
        (i < 24).then_some(Rotation(i))
    }

    /// The rotation mapping each `from[k]` to `to[k]`, if the three pairs are
    /// consistent with one orientation-preserving signed permutation.
    pub fn from_dir_map(from: [Dir; 3], to: [Dir; 3]) -> Option<Rotation> {
        Rotation::all().find(|r| (0..3).all(|k| r.apply_dir(from[k]) == to[k]))
    }

    /// `self` first, then `next`.
    pub fn then(self, next: Rotation) -> Rotation {
        Rotation(COMPOSE[self.0 as usize][next.0 as usize])
    }

    /// The inverse rotation.
    pub fn inverse(self) -> Rotation {
        Rotation(INVERSE[self.0 as usize])
    }

    /// The image of a direction.
    #[inline]
    pub fn apply_dir(self, d: Dir) -> Dir {
        let m = TABLE[self.0 as usize];
        let j = d.axis().index() as u8;
        let i = (0..3).find(|&i| m.perm[i] == j).expect("permutation");
        Dir::new(Axis::from_index(i), (m.sign[i] > 0) == d.is_positive())
    }

    /// The image of an integer vector.
    pub fn apply_int(self, x: [i64; 3]) -> [i64; 3] {
        let m = TABLE[self.0 as usize];
        std::array::from_fn(|i| m.sign[i] as i64 * x[m.perm[i] as usize])
    }

    /// The image of a vector of any signed number type.
    pub fn apply_to<T: Clone + std::ops::Neg<Output = T>>(self, x: &[T; 3]) -> [T; 3] {
        let m = TABLE[self.0 as usize];
        std::array::from_fn(|i| {
            let c = x[m.perm[i] as usize].clone();
            if m.sign[i] > 0 {
                c
            } else {
                -c
            }
        })
    }

    /// The image of an exact vector.
    #[inline]
    pub fn apply(self, x: &[Rational; 3]) -> [Rational; 3] {
        let m = TABLE[self.0 as usize];
        std::array::from_fn(|i| {
            let c = &x[m.perm[i] as usize];
            if m.sign[i] > 0 {
                c.clone()
            } else {
                -c
            }
        })
    }

    /// `self.apply(x) + shift`, without the intermediate point.
    pub fn apply_shifted(self, x: &[Rational; 3], shift: &[Rational; 3]) -> [Rational; 3] {
        std::array::from_fn(|i| self.apply_shifted_coordinate(x, shift, i))
    }

    /// Where coordinate `i` of an image comes from: coordinate `j` of the
    /// point, with `true` when it is taken as it is, `false` when negated.
    pub fn source(self, i: usize) -> (usize, bool) {
        let m = TABLE[self.0 as usize];
        (m.perm[i] as usize, m.sign[i] > 0)
    }

    /// Coordinate `i` of `self.apply(x) + shift`.
    pub fn apply_shifted_coordinate(
        self,
        x: &[Rational; 3],
        shift: &[Rational; 3],
        i: usize,
    ) -> Rational {
        let m = TABLE[self.0 as usize];
        let c = &x[m.perm[i] as usize];
        if m.sign[i] > 0 {
            c + &shift[i]
        } else {
            &shift[i] - c
        }
    }

    /// The axis this rotation turns about, for a rotation other than the
    /// identity that fixes one axis direction; `None` otherwise.
    pub fn fixed_axis(self) -> Option<Axis> {
        if self == Rotation::IDENTITY {
            return None;
        }
        Axis::ALL.into_iter().find(|&a| {
            let d = Dir::new(a, true);
            self.apply_dir(d) == d
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn group_axioms_hold() {
        assert_eq!(
            TABLE[0],
            SignedPerm {
                perm: [0, 1, 2],
                sign: [1, 1, 1]
            }
        );
        for a in Rotation::all() {
            assert_eq!(a.then(a.inverse()), Rotation::IDENTITY);
            assert_eq!(a.inverse().then(a), Rotation::IDENTITY);
            assert_eq!(a.then(Rotation::IDENTITY), a);
            for b in Rotation::all() {
                for c in Rotation::all() {
                    assert_eq!(a.then(b).then(c), a.then(b.then(c)));
                }
            }
        }
    }

    #[test]
    fn then_applies_left_first() {
        let x = [1, 2, 3];
        for a in Rotation::all() {
            for b in Rotation::all() {
                assert_eq!(a.then(b).apply_int(x), b.apply_int(a.apply_int(x)));
                for d in Dir::ALL {
                    assert_eq!(a.then(b).apply_dir(d), b.apply_dir(a.apply_dir(d)));
                }
            }
        }
    }

    #[test]
    fn dir_maps_determine_rotations() {
        for r in Rotation::all() {
            let from = [Dir::PosU, Dir::PosV, Dir::PosW];
            let to = from.map(|d| r.apply_dir(d));
            assert_eq!(Rotation::from_dir_map(from, to), Some(r));
            assert_eq!(
                r.apply_int(Dir::NegV.vector()),
                r.apply_dir(Dir::NegV).vector()
            );
        }
        // A reflection is not in the group.
        assert_eq!(
            Rotation::from_dir_map(
                [Dir::PosU, Dir::PosV, Dir::PosW],
                [Dir::NegU, Dir::PosV, Dir::PosW]
            ),
            None
        );
    }

    #[test]
    fn quarter_turns_fix_their_axis() {
        let quarter_w = Rotation::from_dir_map(
            [Dir::PosU, Dir::PosV, Dir::PosW],
            [Dir::PosV, Dir::NegU, Dir::PosW],
        )
        .unwrap();
        assert_eq!(quarter_w.fixed_axis(), Some(Axis::W));
        assert_eq!(Rotation::IDENTITY.fixed_axis(), None);
    }
}
