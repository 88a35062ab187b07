//! Exact division in the canonical trig algebra: `p / g` when `g` divides `p`.
//!
//! The algebra `Q[x, c, s] / (s^2 + c^2 - 1)` is not a polynomial ring, so dividing canonical forms term by term
//! can fail even when `g` divides `p` (`s1 * s1 = 1 - c1^2` has no term divisible by `s1`). The tangent half-angle
//! substitution `c = (1 - t^2)/(1 + t^2)`, `s = 2t/(1 + t^2)` embeds it into rational functions of `t`; clearing the
//! denominators `(1 + t^2)^d` (with `d` the degree of each angle, which is additive under products) turns the
//! question into exact division in an ordinary polynomial ring, where the division algorithm by one divisor is
//! complete. The quotient is mapped back by `t^(2a+b) / (1+t^2)^k = ((1-c)/2)^a (s/2)^b ((1+c)/2)^(k-a-b)` and
//! checked by multiplying out.

use super::{Atom, Mono, Name, Poly, TrigPoly, Q};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet};

/// An atom of the substituted ring: a symbol, the half-angle tangent of an angle, or `cos(pi/4)` or `cos(pi/6)`
/// as they are (numbers with rational squares, not angles: their sines are not atoms of the algebra).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Half {
    Sym(Name),
    Tan(Name),
    Root(Name),
}

/// The degree of `p` in the angle `n`: the largest `a + b` over its terms `c_n^a s_n^b`.
fn angle_degrees(p: &TrigPoly) -> BTreeMap<Name, u32> {
    let mut out = BTreeMap::new();
    for (m, _) in p.poly().terms() {
        let mut here: BTreeMap<Name, u32> = BTreeMap::new();
        for (a, e) in m.pairs().iter().filter(|(a, _)| a.known_square().is_none()) {
            if let Atom::Cos(n) | Atom::Sin(n) = a {
                *here.entry(*n).or_default() += e;
            }
        }
        for (n, d) in here {
            let slot = out.entry(n).or_insert(0);
            *slot = (*slot).max(d);
        }
    }
    out
}

fn tan(n: Name) -> Poly<Half> {
    Poly::atom(Half::Tan(n))
}

fn power(p: &Poly<Half>, e: u32) -> Poly<Half> {
    (0..e).fold(Poly::one(), |acc, _| &acc * p)
}

/// `p * prod_n (1 + t_n^2)^clear[n]` with `c_n, s_n` replaced by their half-angle forms: a polynomial.
fn to_half_angle(p: &TrigPoly, clear: &BTreeMap<Name, u32>) -> Poly<Half> {
    let mut cache: BTreeMap<(Name, u32, u32), Poly<Half>> = BTreeMap::new();
    let mut out = Poly::zero();
    for (m, c) in p.poly().terms() {
        let mut syms = Vec::new();
        let mut trig: BTreeMap<Name, (u32, u32)> = clear.keys().map(|n| (*n, (0, 0))).collect();
        for (a, e) in m.pairs() {
            match a {
                Atom::Sym(n) => syms.push((Half::Sym(*n), *e)),
                Atom::Cos(n) if a.known_square().is_some() => syms.push((Half::Root(*n), *e)),
                Atom::Cos(n) => trig.entry(*n).or_default().0 += e,
                Atom::Sin(n) => trig.entry(*n).or_default().1 += e,
            }
        }
        let mut term = Poly::term(c.clone(), Mono::from_pairs(syms));
        for (n, (a, b)) in trig {
            let k = clear.get(&n).copied().unwrap_or(0);
            let f = cache.entry((n, a, b)).or_insert_with(|| {
                let t = tan(n);
                let t2 = &t * &t;
                let one_minus = Poly::one() - t2.clone();
                let one_plus = Poly::one() + t2;
                let two_t = t.scale(&Q::from(2));
                let rest = k.checked_sub(a + b).expect("clearing degree covers every term");
                &(&power(&one_minus, a) * &power(&two_t, b)) * &power(&one_plus, rest)
            });
            term = &term * f;
        }
        out = out + term;
    }
    out
}

/// Lexicographic order with the largest atom first: a monomial order, so one divisor is a Gröbner basis.
fn lex(a: &Mono<Half>, b: &Mono<Half>) -> Ordering {
    let (mut x, mut y) = (a.pairs().iter().rev(), b.pairs().iter().rev());
    loop {
        match (x.next(), y.next()) {
            (None, None) => return Ordering::Equal,
            (Some(_), None) => return Ordering::Greater,
            (None, Some(_)) => return Ordering::Less,
            (Some((p, e)), Some((q, f))) => match p.cmp(q).then(e.cmp(f)) {
                Ordering::Equal => {}
                o => return o,
            },
        }
    }
}

fn leading(p: &Poly<Half>) -> Option<(Mono<Half>, Q)> {
    p.terms().max_by(|a, b| lex(a.0, b.0)).map(|(m, c)| (m.clone(), c.clone()))
}

/// `p / g` in a polynomial ring, when exact.
fn divide_polys(p: &Poly<Half>, g: &Poly<Half>) -> Option<Poly<Half>> {
    let (gm, gc) = leading(g)?;
    let mut r = p.clone();
    let mut q = Poly::zero();
    while let Some((m, c)) = leading(&r) {
        let t = m.div(&gm)?;
        let k = c / gc.clone();
        q.add_term(k.clone(), t.clone());
        r.add_scaled(&-k, &t, g);
    }
    Some(q)
}

/// Back from a polynomial in the tangents, divided by `prod (1 + t_n^2)^k[n]`, to a trig polynomial.
fn from_half_angle(p: &Poly<Half>, k: &BTreeMap<Name, u32>) -> Option<TrigPoly> {
    let half = Q::new(1, 2);
    let (cos, sin) = (|n: Name| TrigPoly::cos(n), |n: Name| TrigPoly::sin(n));
    let mut out = TrigPoly::zero();
    for (m, c) in p.terms() {
        let mut term = TrigPoly::constant(c.clone());
        let mut powers: BTreeMap<Name, u32> = k.keys().map(|n| (*n, 0)).collect();
        for (a, e) in m.pairs() {
            match a {
                Half::Sym(n) => term = &term * &TrigPoly::sym(*n).pow(*e),
                Half::Root(n) => term = &term * &TrigPoly::cos(*n).pow(*e),
                Half::Tan(n) => *powers.entry(*n).or_default() += e,
            }
        }
        for (n, j) in powers {
            let kn = k.get(&n).copied().unwrap_or(0);
            if j > 2 * kn {
                return None;
            }
            let (a, b) = (j / 2, j % 2);
            let one = TrigPoly::one();
            let one_minus_c = (&one - &cos(n)).scale(&half);
            let one_plus_c = (&one + &cos(n)).scale(&half);
            let s = sin(n).scale(&half);
            term = &term * &(&(&one_minus_c.pow(a) * &s.pow(b)) * &one_plus_c.pow(kn - a - b));
        }
        out = &out + &term;
    }
    Some(out)
}

impl TrigPoly {
    /// `self / g` when `g` divides `self` exactly in the algebra (the quotient is a trig polynomial), else
    /// `None`. A `Some` is always verified: `g * q == self`.
    ///
    /// # Example
    /// ```
    /// use kingen::sym::parse;
    /// let t = |s: &str| parse(s).unwrap().to_trig().unwrap();
    /// // 1 - c1^2 = s1 * s1, although no term of 1 - c1^2 contains s1
    /// assert_eq!(t("1 - c1^2").exact_div(&t("s1")), Some(t("s1")));
    /// assert_eq!(t("c12*(a + b*s2)").exact_div(&t("a + b*s2")), Some(t("c12")));
    /// assert_eq!(t("c1 + s1").exact_div(&t("c1")), None);
    /// ```
    #[must_use]
    pub fn exact_div(&self, g: &TrigPoly) -> Option<TrigPoly> {
        if g.is_zero() {
            return None;
        }
        if self.is_zero() {
            return Some(TrigPoly::zero());
        }
        let (dp, dg) = (angle_degrees(self), angle_degrees(g));
        let names: BTreeSet<Name> = dp.keys().chain(dg.keys()).copied().collect();
        let mut k = BTreeMap::new();
        for n in &names {
            let (a, b) = (dp.get(n).copied().unwrap_or(0), dg.get(n).copied().unwrap_or(0));
            k.insert(*n, a.checked_sub(b)?);
        }
        let clear_p: BTreeMap<Name, u32> = names.iter().map(|n| (*n, dp.get(n).copied().unwrap_or(0))).collect();
        let clear_g: BTreeMap<Name, u32> = names.iter().map(|n| (*n, dg.get(n).copied().unwrap_or(0))).collect();
        let quotient = divide_polys(&to_half_angle(self, &clear_p), &to_half_angle(g, &clear_g))?;
        let q = from_half_angle(&quotient, &k)?;
        (&q * g == *self).then_some(q)
    }
}

#[cfg(test)]
mod tests {
    use crate::sym::{parse, TrigPoly};

    fn t(s: &str) -> TrigPoly {
        parse(s).unwrap().to_trig().unwrap()
    }

    #[test]
    fn divides_products_whose_canonical_form_hides_the_factor() {
        let elbow = t("a3*s3 - d4*c3");
        let shoulder = t("a2*c2 + a3*c23 - d4*s23");
        let product = &elbow * &shoulder;
        assert_eq!(product.exact_div(&elbow), Some(shoulder.clone()));
        assert_eq!(product.exact_div(&shoulder), Some(elbow.clone()));
        assert_eq!(product.exact_div(&t("a3*s3 + d4*c3")), None);
        assert_eq!(t("s2^2*c1").exact_div(&t("s2")), Some(t("s2*c1")));
        assert_eq!(t("2*x*y + 2*y").exact_div(&t("x + 1")), Some(t("2*y")));
        assert_eq!(t("x").exact_div(&t("x*y")), None);
    }
}
