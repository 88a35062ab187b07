//! Sparse multivariate polynomials with exact rational coefficients, generic over the kind of atom.
//!
//! The same arithmetic serves the canonical algebra (atoms `x`, `cos x`, `sin x` of single names, see
//! [`crate::sym::TrigPoly`]) and the presentation layer (atoms `cos(q2+q3)` after angle-sum compaction).
//! Invariant: no stored coefficient is zero, no monomial holds an exponent of zero, and a monomial's atoms are
//! strictly increasing; so two equal polynomials have equal term maps.

use super::Q;
use std::collections::BTreeMap;
use std::ops::{Add, Mul, Neg, Sub};

/// A product of atoms with positive exponents, atoms strictly increasing.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug, Default)]
pub struct Mono<A>(Vec<(A, u32)>);

impl<A: Ord + Clone> Mono<A> {
    /// The empty product, 1.
    #[must_use]
    pub fn one() -> Self {
        Mono(Vec::new())
    }
    /// A single atom.
    #[must_use]
    pub fn atom(a: A) -> Self {
        Mono(vec![(a, 1)])
    }
    /// Builds a monomial from `(atom, exponent)` pairs in any order, merging repeats and dropping zero exponents.
    #[must_use]
    pub fn from_pairs(mut pairs: Vec<(A, u32)>) -> Self {
        pairs.sort_by(|x, y| x.0.cmp(&y.0));
        let mut out: Vec<(A, u32)> = Vec::with_capacity(pairs.len());
        for (a, e) in pairs {
            match out.last_mut() {
                Some((b, f)) if *b == a => *f += e,
                _ => out.push((a, e)),
            }
        }
        out.retain(|(_, e)| *e > 0);
        Mono(out)
    }
    /// The `(atom, exponent)` pairs, atoms increasing.
    #[must_use]
    pub fn pairs(&self) -> &[(A, u32)] {
        &self.0
    }
    /// True for the empty product.
    #[must_use]
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }
    /// Total degree.
    #[must_use]
    pub fn degree(&self) -> u32 {
        self.0.iter().map(|(_, e)| e).sum()
    }
    /// The exponent of `a` (0 when absent).
    #[must_use]
    pub fn exponent(&self, a: &A) -> u32 {
        self.0.binary_search_by(|(b, _)| b.cmp(a)).map_or(0, |i| self.0[i].1)
    }
    /// The product of two monomials (a merge of two sorted lists).
    #[must_use]
    pub fn mul(&self, other: &Self) -> Self {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    out.push((a[i].0.clone(), a[i].1 + b[j].1));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Mono(out)
    }
    /// `self / other` when `other` divides `self`.
    #[must_use]
    pub fn div(&self, other: &Self) -> Option<Self> {
        let mut out = self.0.clone();
        for (a, e) in &other.0 {
            let i = out.binary_search_by(|(b, _)| b.cmp(a)).ok()?;
            if out[i].1 < *e {
                return None;
            }
            out[i].1 -= e;
        }
        out.retain(|(_, e)| *e > 0);
        Some(Mono(out))
    }
    /// The greatest common divisor (least exponents).
    #[must_use]
    pub fn gcd(&self, other: &Self) -> Self {
        Mono(
            self.0
                .iter()
                .filter_map(|(a, e)| {
                    let f = other.exponent(a);
                    (f > 0).then(|| (a.clone(), (*e).min(f)))
                })
                .collect(),
        )
    }
}

/// A polynomial: a map from monomials to non-zero rational coefficients.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Poly<A: Ord> {
    terms: BTreeMap<Mono<A>, Q>,
}

impl<A: Ord + Clone> Default for Poly<A> {
    fn default() -> Self {
        Poly::zero()
    }
}

impl<A: Ord + Clone> Poly<A> {
    /// The zero polynomial.
    #[must_use]
    pub fn zero() -> Self {
        Poly { terms: BTreeMap::new() }
    }
    /// A constant.
    #[must_use]
    pub fn constant(c: Q) -> Self {
        Poly::term(c, Mono::one())
    }
    /// One.
    #[must_use]
    pub fn one() -> Self {
        Poly::constant(Q::one())
    }
    /// A single atom.
    #[must_use]
    pub fn atom(a: A) -> Self {
        Poly::term(Q::one(), Mono::atom(a))
    }
    /// `c * m`.
    #[must_use]
    pub fn term(c: Q, m: Mono<A>) -> Self {
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(m, c);
        }
        Poly { terms }
    }
    /// True for zero.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// The constant value, when the polynomial is a constant.
    #[must_use]
    pub fn as_constant(&self) -> Option<Q> {
        match self.terms.len() {
            0 => Some(Q::zero()),
            1 => self.terms.get(&Mono::one()).cloned(),
            _ => None,
        }
    }
    /// The number of terms.
    #[must_use]
    pub fn len(&self) -> usize {
        self.terms.len()
    }
    /// True when there are no terms (the polynomial is zero).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }
    /// The terms in monomial order.
    pub fn terms(&self) -> impl Iterator<Item = (&Mono<A>, &Q)> {
        self.terms.iter()
    }
    /// The terms from `m` on (in the same order as [`Poly::terms`]).
    pub fn terms_from<'a>(&'a self, m: &Mono<A>) -> impl Iterator<Item = (&'a Mono<A>, &'a Q)> {
        self.terms.range(m.clone()..)
    }

    /// The coefficient of `m`.
    #[must_use]
    pub fn coeff(&self, m: &Mono<A>) -> Q {
        self.terms.get(m).cloned().unwrap_or_default()
    }
    /// Adds `c * m` in place.
    pub fn add_term(&mut self, c: Q, m: Mono<A>) {
        if c.is_zero() {
            return;
        }
        match self.terms.entry(m) {
            std::collections::btree_map::Entry::Vacant(v) => {
                v.insert(c);
            }
            std::collections::btree_map::Entry::Occupied(mut o) => {
                let sum = o.get().clone() + c;
                if sum.is_zero() {
                    o.remove();
                } else {
                    *o.get_mut() = sum;
                }
            }
        }
    }
    /// Adds `c * m * other` in place.
    pub fn add_scaled(&mut self, c: &Q, m: &Mono<A>, other: &Self) {
        for (om, oc) in &other.terms {
            self.add_term(c * oc, m.mul(om));
        }
    }
    /// Multiplies by a rational.
    #[must_use]
    pub fn scale(&self, c: &Q) -> Self {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly { terms: self.terms.iter().map(|(m, k)| (m.clone(), k * c)).collect() }
    }
    /// The set of atoms that occur.
    #[must_use]
    pub fn atoms(&self) -> std::collections::BTreeSet<A> {
        self.terms.keys().flat_map(|m| m.0.iter().map(|(a, _)| a.clone())).collect()
    }
    /// Rebuilds the polynomial with every atom replaced by a polynomial of another kind (or the same kind):
    /// `f(atom)` gives the replacement, and `mul` multiplies in the target ring (which may reduce).
    pub fn map_atoms<B: Ord + Clone>(
        &self,
        mut f: impl FnMut(&A) -> Poly<B>,
        mul: impl Fn(&Poly<B>, &Poly<B>) -> Poly<B>,
    ) -> Poly<B> {
        let mut cache: BTreeMap<(A, u32), Poly<B>> = BTreeMap::new();
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let mut prod = Poly::constant(c.clone());
            for (a, e) in &m.0 {
                let key = (a.clone(), *e);
                if !cache.contains_key(&key) {
                    let base = f(a);
                    let mut p = Poly::one();
                    for _ in 0..*e {
                        p = mul(&p, &base);
                    }
                    cache.insert(key.clone(), p);
                }
                prod = mul(&prod, &cache[&key]);
            }
            out = out + prod;
        }
        out
    }
    /// The content: the positive gcd of the coefficients times the gcd of the monomials.
    #[must_use]
    pub fn content(&self) -> (Q, Mono<A>) {
        let mut iter = self.terms.iter();
        let Some((m0, c0)) = iter.next() else { return (Q::one(), Mono::one()) };
        let (mut g, mut mg) = (c0.abs(), m0.clone());
        for (m, c) in iter {
            g = g.gcd(c);
            mg = mg.gcd(m);
        }
        (g, mg)
    }
    /// Divides every term by `c * m` (which must divide each term).
    #[must_use]
    pub fn div_term(&self, c: &Q, m: &Mono<A>) -> Self {
        let inv = Q::one() / c.clone();
        let mut out = Poly::zero();
        for (tm, tc) in &self.terms {
            out.add_term(tc * &inv, tm.div(m).expect("monomial divides each term"));
        }
        out
    }
}

impl<A: Ord + Clone> Add for Poly<A> {
    type Output = Poly<A>;
    fn add(mut self, rhs: Poly<A>) -> Poly<A> {
        if self.terms.len() < rhs.terms.len() {
            return rhs + self;
        }
        let work = rhs.terms.len() as u64;
        for (m, c) in rhs.terms {
            self.add_term(c, m);
        }
        super::budget::charge(work, self.terms.len());
        self
    }
}
impl<A: Ord + Clone> Neg for Poly<A> {
    type Output = Poly<A>;
    fn neg(self) -> Poly<A> {
        Poly { terms: self.terms.into_iter().map(|(m, c)| (m, -c)).collect() }
    }
}
impl<A: Ord + Clone> Sub for Poly<A> {
    type Output = Poly<A>;
    fn sub(self, rhs: Poly<A>) -> Poly<A> {
        self + (-rhs)
    }
}
impl<A: Ord + Clone> Mul for &Poly<A> {
    type Output = Poly<A>;
    fn mul(self, rhs: &Poly<A>) -> Poly<A> {
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            out.add_scaled(c, m, rhs);
        }
        super::budget::charge((self.terms.len() * rhs.terms.len()) as u64, out.terms.len());
        out
    }
}
