//! Exact linear algebra of the sanitizer: sparse linear forms over the
//! global unknowns (sheet translations and alignment values), a union-find
//! of scalar unknowns related by `x = ±y + form`, and the small core system
//! of the constraints the union-find cannot absorb, kept in row echelon
//! form.

use crate::exact::Rational;

/// A sparse linear form `Σ coefficient · g` over global unknowns, sorted by
/// unknown, without zero coefficients.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Form(pub Vec<(u32, Rational)>);

impl Form {
    /// The form of one unknown.
    pub fn unknown(g: u32) -> Form {
        Form(vec![(g, Rational::ONE)])
    }

    /// `a · self + b · other`.
    pub fn combine(&self, a: &Rational, other: &Form, b: &Rational) -> Form {
        let (x, y) = (&self.0, &other.0);
        let (mut i, mut j) = (0, 0);
        let mut out = Vec::with_capacity(x.len() + y.len());
        while i < x.len() || j < y.len() {
            let (g, c) = match (x.get(i), y.get(j)) {
                (Some((gx, cx)), Some((gy, _))) if gx < gy => {
                    i += 1;
                    (*gx, a * cx)
                }
                (Some((gx, _)), Some((gy, cy))) if gy < gx => {
                    j += 1;
                    (*gy, b * cy)
                }
                (Some((gx, cx)), Some((_, cy))) => {
                    i += 1;
                    j += 1;
                    (*gx, &(a * cx) + &(b * cy))
                }
                (Some((gx, cx)), None) => {
                    i += 1;
                    (*gx, a * cx)
                }
                (None, Some((gy, cy))) => {
                    j += 1;
                    (*gy, b * cy)
                }
                (None, None) => unreachable!("loop condition"),
            };
            if !c.is_zero() {
                out.push((g, c));
            }
        }
        Form(out)
    }

    /// `self + s · other` for a sign `s`.
    pub fn plus_signed(&self, s: i8, other: &Form) -> Form {
        self.combine(&Rational::ONE, other, &Rational::from_int(s.into()))
    }

    /// `s · self` for a sign `s`.
    pub fn signed(&self, s: i8) -> Form {
        if s > 0 {
            self.clone()
        } else {
            Form(self.0.iter().map(|(g, c)| (*g, -c)).collect())
        }
    }

    /// The value at `values`.
    pub fn eval(&self, values: &[Rational]) -> Rational {
        let mut sum = crate::exact::Sum::default();
        for (g, c) in &self.0 {
            sum.add(&(c * &values[*g as usize]));
        }
        sum.value()
    }

    /// The value at approximate `values`.
    pub fn eval_f64(&self, values: &[f64]) -> f64 {
        self.0
            .iter()
            .map(|(g, c)| c.to_f64() * values[*g as usize])
            .sum()
    }
}

/// The constraints `form = 0` among the global unknowns, in echelon form:
/// each row has a pivot unknown (coefficient 1) that no earlier row
/// mentions, so that back substitution from the last row solves them.
/// Adding a row costs its own fill-in, not a pass over all rows.
#[derive(Default)]
pub struct Core {
    /// Rows in the order they were added: pivot and form.
    rows: Vec<(u32, Form)>,
    /// Per pivot unknown, its row.
    pivot_row: std::collections::HashMap<u32, usize>,
}

impl Core {
    /// Add the constraint `form = 0`.
    pub fn add(&mut self, form: Form) {
        let mut f = form;
        // Eliminate pivots, earliest row first: a row holds only pivots of
        // later rows, so this ends within one pass over the rows.
        while let Some((r, c)) =
            f.0.iter()
                .filter_map(|(g, c)| self.pivot_row.get(g).map(|&r| (r, c)))
                .min_by_key(|(r, _)| *r)
        {
            let c = -c;
            f = f.combine(&Rational::ONE, &self.rows[r].1, &c);
        }
        let Some((p, c)) = f.0.last().cloned() else {
            return;
        };
        let inv = c.recip().expect("nonzero coefficient");
        let f = f.combine(&inv, &Form::default(), &Rational::ZERO);
        self.pivot_row.insert(p, self.rows.len());
        self.rows.push((p, f));
    }

    /// Number of independent constraints.
    pub fn rank(&self) -> usize {
        self.rows.len()
    }

    /// Exact values of all unknowns: the free ones as `free` gives them, the
    /// pivots as the constraints imply.
    pub fn solve(&self, n: usize, free: &dyn Fn(usize) -> Rational) -> Vec<Rational> {
        let mut values: Vec<Rational> = (0..n as u32)
            .map(|g| {
                if self.pivot_row.contains_key(&g) {
                    Rational::ZERO
                } else {
                    free(g as usize)
                }
            })
            .collect();
        for (p, row) in self.rows.iter().rev() {
            // row = p + Σ others = 0; the others are free or pivots of later rows.
            let rest = Form(row.0.iter().filter(|(g, _)| g != p).cloned().collect());
            values[*p as usize] = -rest.eval(&values);
        }
        values
    }
}

/// Scalar unknowns related by `x = sign · parent + offset`; a class's root may
/// be bound to a form. Relations that close a cycle become core constraints.
pub struct Classes {
    parent: Vec<u32>,
    sign: Vec<i8>,
    offset: Vec<Form>,
    binding: Vec<Option<Form>>,
    /// Per root, the size of its class.
    size: Vec<u32>,
    /// The constraints found.
    pub core: Core,
}

impl Classes {
    /// `n` unrelated unknowns.
    pub fn new(n: usize) -> Classes {
        Classes {
            parent: (0..n as u32).collect(),
            sign: vec![1; n],
            offset: vec![Form::default(); n],
            binding: vec![None; n],
            size: vec![1; n],
            core: Core::default(),
        }
    }

    /// `(root, s, o)` with `x = s · root + o`.
    pub fn find(&mut self, x: usize) -> (usize, i8, Form) {
        let p = self.parent[x] as usize;
        if p == x {
            return (x, 1, Form::default());
        }
        let (root, s, o) = self.find(p);
        // x = sx · p + ox = sx · (s · root + o) + ox
        let sx = self.sign[x];
        let ox = self.offset[x].plus_signed(sx, &o);
        self.parent[x] = root as u32;
        self.sign[x] = sx * s;
        self.offset[x] = ox.clone();
        (root, sx * s, ox)
    }

    /// Impose `root = form` on a root.
    fn bind_root(&mut self, root: usize, form: Form) {
        match &self.binding[root] {
            Some(old) => {
                let gap = old.plus_signed(-1, &form);
                self.core.add(gap);
            }
            None => self.binding[root] = Some(form),
        }
    }

    /// Impose `a = s · b + off`.
    pub fn relate(&mut self, a: usize, s: i8, b: usize, off: &Form) {
        let (ra, sa, oa) = self.find(a);
        let (rb, sb, ob) = self.find(b);
        // sa · ra + oa = s · (sb · rb + ob) + off
        // ra = (sa · s · sb) · rb + sa · (s · ob + off − oa)
        let sigma = sa * s * sb;
        let o = ob
            .signed(s)
            .plus_signed(1, off)
            .plus_signed(-1, &oa)
            .signed(sa);
        if ra == rb {
            if sigma > 0 {
                self.core.add(o);
            } else {
                // ra = −ra + o: a fixpoint.
                let half = Rational::new(1, 2).expect("nonzero");
                self.bind_root(ra, o.combine(&half, &Form::default(), &Rational::ZERO));
            }
            return;
        }
        self.link(ra, sigma, rb, o);
    }

    /// Join the classes of roots `ra = sigma · rb + o`, the smaller class
    /// under the larger (so that chains stay logarithmic).
    fn link(&mut self, ra: usize, sigma: i8, rb: usize, o: Form) {
        let (child, parent, o) = if self.size[ra] <= self.size[rb] {
            (ra, rb, o)
        } else {
            // rb = sigma · (ra − o)
            (rb, ra, o.signed(-sigma))
        };
        if let Some(bound) = self.binding[child].take() {
            // parent = sigma · (child − o)
            self.bind_root(parent, bound.plus_signed(-1, &o).signed(sigma));
        }
        self.parent[child] = parent as u32;
        self.sign[child] = sigma;
        self.offset[child] = o;
        self.size[parent] += self.size[child];
    }

    /// Impose `a = form`.
    pub fn bind(&mut self, a: usize, form: &Form) {
        let (r, s, o) = self.find(a);
        // s · r + o = form  →  r = s · (form − o)
        self.bind_root(r, form.plus_signed(-1, &o).signed(s));
    }

    /// The binding of a root, when it has one.
    pub fn binding(&self, root: usize) -> Option<&Form> {
        self.binding[root].as_ref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64) -> Rational {
        Rational::from_int(n)
    }

    #[test]
    fn long_chains_stay_shallow() {
        // x_i = x_{i+1} + g: linked one by one, a naive union-find would make
        // a chain as long as the input (and recurse as deep).
        let n = 300_000;
        let mut c = Classes::new(n + 1);
        for i in 0..n {
            c.relate(i, 1, i + 1, &Form::unknown(0));
        }
        let (root, s0, o0) = c.find(0);
        let (same, sn, on) = c.find(n);
        assert_eq!(root, same);
        // x_0 − x_n = n · g, and both are the root with the same sign.
        assert_eq!(sn, s0);
        let g = [r(1)];
        assert_eq!(&o0.eval(&g) - &on.eval(&g), r(n as i64));
    }

    #[test]
    fn a_cycle_becomes_a_constraint_and_a_flip_a_fixpoint() {
        // x0 = x1 + g0, x1 = x0 + g1 → g0 + g1 = 0.
        let mut c = Classes::new(2);
        c.relate(0, 1, 1, &Form::unknown(0));
        c.relate(1, 1, 0, &Form::unknown(1));
        assert_eq!(c.core.rank(), 1);
        let v = c.core.solve(2, &|_| r(3));
        assert_eq!(&v[0] + &v[1], r(0));
        // y = −y + g → y = g / 2.
        let mut c = Classes::new(1);
        c.relate(0, -1, 0, &Form::unknown(0));
        let (root, _, _) = c.find(0);
        let b = c.binding(root).expect("bound");
        assert_eq!(b.eval(&[r(4)]), r(2));
    }
}
