//! Reading the shape of an equation in one unknown: `A c + B s + C` in the cosine and sine of a joint angle,
//! powers of a slide, a monomial factor shared by the terms of an unknown's coefficients.
//!
//! Everything works on the canonical form of [`TrigPoly`] (where `s^2 = 1 - c^2` is applied), so "linear in `c`
//! and `s`" is a property of the term map, not of how an expression happens to be written.

use crate::sym::{Atom, Mono, Name, Poly, TrigPoly};
use std::collections::BTreeSet;

/// The name an atom is about.
pub(crate) fn atom_name(a: &Atom) -> Name {
    match a {
        Atom::Sym(n) | Atom::Cos(n) | Atom::Sin(n) => *n,
    }
}

/// The names of `among` that occur in `p`.
pub(crate) fn names_among(p: &TrigPoly, among: &BTreeSet<Name>) -> BTreeSet<Name> {
    p.names().into_iter().filter(|n| among.contains(n)).collect()
}

/// True when no name of `among` occurs in `p`.
pub(crate) fn free_of(p: &TrigPoly, among: &BTreeSet<Name>) -> bool {
    p.names().iter().all(|n| !among.contains(n))
}

/// `p = A cos u + B sin u + C` with `A`, `B`, `C` free of `u`; `None` when `p` is not of that form (a power of
/// `cos u`, a product `cos u sin u`, or `u` used as a plain symbol).
pub(crate) fn split_cos_sin(p: &TrigPoly, u: Name) -> Option<[TrigPoly; 3]> {
    let (cu, su) = (Atom::Cos(u), Atom::Sin(u));
    let mut parts = [Poly::zero(), Poly::zero(), Poly::zero()];
    for (m, k) in p.poly().terms() {
        if m.exponent(&Atom::Sym(u)) > 0 {
            return None;
        }
        let (slot, atom) = match (m.exponent(&cu), m.exponent(&su)) {
            (0, 0) => (2, None),
            (1, 0) => (0, Some(&cu)),
            (0, 1) => (1, Some(&su)),
            _ => return None,
        };
        let rest = match atom {
            Some(a) => m.div(&Mono::atom(*a)).expect("the atom divides the term"),
            None => m.clone(),
        };
        parts[slot].add_term(k.clone(), rest);
    }
    let [a, b, c] = parts;
    Some([TrigPoly::reduce(a), TrigPoly::reduce(b), TrigPoly::reduce(c)])
}

/// The coefficients of `p` as a polynomial in the symbol `u`: `p = sum_k out[k] u^k`; `None` when `u` also occurs
/// inside a cosine or sine.
pub(crate) fn split_powers(p: &TrigPoly, u: Name) -> Option<Vec<TrigPoly>> {
    let mut out: Vec<Poly<Atom>> = Vec::new();
    for (m, k) in p.poly().terms() {
        if m.exponent(&Atom::Cos(u)) > 0 || m.exponent(&Atom::Sin(u)) > 0 {
            return None;
        }
        let e = m.exponent(&Atom::Sym(u)) as usize;
        while out.len() <= e {
            out.push(Poly::zero());
        }
        let rest = if e == 0 {
            m.clone()
        } else {
            m.div(&Mono::from_pairs(vec![(Atom::Sym(u), e as u32)])).expect("the power divides the term")
        };
        out[e].add_term(k.clone(), rest);
    }
    Some(out.into_iter().map(TrigPoly::reduce).collect())
}

/// The largest monomial in the atoms of `among` that divides every term of every polynomial of `ps` (the zero
/// polynomials ignored); `None` when all are zero.
pub(crate) fn shared_factor(ps: &[&TrigPoly], among: &BTreeSet<Name>) -> Option<Mono<Atom>> {
    let mut acc: Option<Mono<Atom>> = None;
    for p in ps {
        for (m, _) in p.poly().terms() {
            let part =
                Mono::from_pairs(m.pairs().iter().filter(|(a, _)| among.contains(&atom_name(a))).cloned().collect());
            acc = Some(match acc {
                None => part,
                Some(g) => g.gcd(&part),
            });
        }
    }
    acc
}

/// `p / m` for a monomial `m` dividing every term of `p`.
pub(crate) fn div_monomial(p: &TrigPoly, m: &Mono<Atom>) -> TrigPoly {
    TrigPoly::reduce(p.poly().div_term(&crate::sym::Q::one(), m))
}

/// A monomial as a polynomial.
pub(crate) fn monomial_poly(m: &Mono<Atom>) -> TrigPoly {
    TrigPoly::reduce(Poly::term(crate::sym::Q::one(), m.clone()))
}

/// The value of `p` and the sum of the absolute values of its terms (the size roundoff is relative to); `None`
/// when a name has no value.
pub(crate) fn eval_with_scale(p: &TrigPoly, values: &dyn Fn(Name) -> Option<f64>) -> Option<(f64, f64)> {
    let (mut v, mut scale) = (0.0, 0.0);
    for (m, k) in p.poly().terms() {
        let mut t = k.to_f64();
        for (a, e) in m.pairs() {
            let x = crate::sym::trig::value_of(atom_name(a), values).ok()?;
            let x = match a {
                Atom::Sym(_) => x,
                Atom::Cos(_) => x.cos(),
                Atom::Sin(_) => x.sin(),
            };
            t *= x.powi(*e as i32);
        }
        v += t;
        scale += t.abs();
    }
    Some((v, scale))
}

/// The number of terms, a measure of how big a formula will print.
pub(crate) fn size(p: &TrigPoly) -> usize {
    p.poly().len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    fn tp(s: &str) -> TrigPoly {
        parse(s).unwrap().to_trig().unwrap()
    }
    fn n(s: &str) -> Name {
        Name::new(s).unwrap()
    }

    #[test]
    fn splits_a_cos_plus_b_sin() {
        // -s1 wx + c1 wy - d2: A = wy, B = -wx, C = -d2
        let [a, b, c] = split_cos_sin(&tp("-s1*wx + c1*wy - d2"), n("q1")).unwrap();
        assert_eq!(a, tp("wy"));
        assert_eq!(b, tp("-wx"));
        assert_eq!(c, tp("-d2"));
        // angle sums expand first: c12 = c1 c2 - s1 s2 is linear in (c2, s2)
        let [a, b, _] = split_cos_sin(&tp("c12 - r11"), n("q2")).unwrap();
        assert_eq!((a, b), (tp("c1"), tp("-s1")));
        // s1^2 = 1 - c1^2 is quadratic in c1: not of the form
        assert!(split_cos_sin(&tp("c1*c1 + s1"), n("q1")).is_none());
        assert!(split_cos_sin(&tp("c1*s1"), n("q1")).is_none());
    }

    #[test]
    fn splits_powers_and_factors() {
        let p = tp("q3^2 + d2^2 - wx^2");
        let k = split_powers(&p, n("q3")).unwrap();
        assert_eq!(k.len(), 3);
        assert_eq!(k[2], TrigPoly::one());
        assert!(k[1].is_zero());
        let among: BTreeSet<Name> = [n("q5"), n("q6")].into_iter().collect();
        let (a, b) = (tp("s5*m13"), tp("2*s5"));
        let f = shared_factor(&[&a, &b], &among).unwrap();
        assert_eq!(monomial_poly(&f), tp("s5"));
        assert_eq!(div_monomial(&a, &f), tp("m13"));
    }
}
