//! Linear combinations written with the fewest multiplications by constants.
//!
//! A sum of terms with numeric coefficients `k1 m1 + k2 m2 + ...` costs one multiplication per coefficient that
//! is not `±1`, however the terms are nested: `0.4318 c2 + 0.0203 c23 - 0.4318 s23` costs three, but
//! `0.4318 (c2 - s23) + 0.0203 c23` two; `0.023751 (A + 14.74 qdd1) + 0.784 qdd1` merges its two `qdd1` terms.
//! [`regroup`] flattens every sum through the constant factors that scale it (exactly: the coefficients are
//! rationals), merges equal terms, groups the terms of equal coefficient magnitude, and takes out the one common
//! constant that leaves the fewest non-unit coefficients. The additions never grow (a sum of `n` distinct terms
//! costs `n - 1` however grouped); the value changes only by the rounding of a different association.

use super::{Expr, Q};
use std::collections::HashMap;

/// `e` with every sum rewritten as above (also inside products, calls, powers and quotients).
#[must_use]
pub(crate) fn regroup(e: &Expr) -> Expr {
    match e {
        Expr::Add(_) => combination(e),
        Expr::Mul(fs) if scaled_sum(fs).is_some() => combination(e),
        // negations and powers through their smart constructors (`-(-x)` is `x`), the rest as it stands
        Expr::Neg(x) => Expr::neg(regroup(x)),
        Expr::Pow(x, k) => Expr::pow(regroup(x), *k),
        _ => e.map_children(&regroup),
    }
}

/// `(k, sum)` when a product is a number times one sum (or a negated one): a combination to flatten.
fn scaled_sum(fs: &[Expr]) -> Option<(Q, &Expr)> {
    let mut k = Q::one();
    let mut rest = None;
    for f in fs {
        match f {
            Expr::Num(q) => k = k * q.clone(),
            Expr::Add(_) | Expr::Neg(_) if rest.is_none() => rest = Some(f),
            _ => return None,
        }
    }
    rest.map(|r| (k, r))
}

/// The terms of a linear combination: `(coefficient, term)`, a constant as the term `1`.
fn collect(e: &Expr, scale: &Q, out: &mut Vec<(Q, Expr)>) {
    match e {
        Expr::Add(ts) => ts.iter().for_each(|t| collect(t, scale, out)),
        Expr::Neg(x) => collect(x, &-scale.clone(), out),
        Expr::Num(q) => out.push((scale.clone() * q.clone(), Expr::int(1))),
        Expr::Mul(fs) => match scaled_sum(fs) {
            Some((k, sum)) => collect(sum, &(scale.clone() * k), out),
            None => {
                let mut k = scale.clone();
                let mut rest = Vec::with_capacity(fs.len());
                for f in fs {
                    match f {
                        Expr::Num(q) => k = k * q.clone(),
                        f => rest.push(regroup(f)),
                    }
                }
                let term = if rest.len() == 1 { rest.pop().expect("one factor") } else { Expr::Mul(rest) };
                out.push((k, term));
            }
        },
        other => out.push((scale.clone(), regroup(other))),
    }
}

fn combination(e: &Expr) -> Expr {
    let mut raw = Vec::new();
    collect(e, &Q::one(), &mut raw);
    // equal terms merged, in the order first met
    let mut terms: Vec<(Q, Expr)> = Vec::with_capacity(raw.len());
    let mut index: HashMap<Expr, usize> = HashMap::new();
    for (k, t) in raw {
        match index.get(&t) {
            Some(&i) => terms[i].0 = terms[i].0.clone() + k,
            None => {
                index.insert(t.clone(), terms.len());
                terms.push((k, t));
            }
        }
    }
    let one = Expr::int(1);
    let constant: Q = terms.iter().filter(|(_, t)| *t == one).map(|(k, _)| k.clone()).fold(Q::zero(), |a, b| a + b);
    terms.retain(|(k, t)| !k.is_zero() && *t != one);
    // groups of equal magnitude, in the order first met
    let mut groups: Vec<(Q, Vec<(bool, Expr)>)> = Vec::new();
    for (k, t) in terms {
        let m = k.abs();
        let member = (k.is_negative(), t);
        match groups.iter_mut().find(|(g, _)| *g == m) {
            Some((_, members)) => members.push(member),
            None => groups.push((m, vec![member])),
        }
    }
    // the common constant: the magnitude that, taken out, leaves the fewest coefficients other than one
    let cost = |c: &Q| usize::from(!c.is_one()) + groups.iter().filter(|(g, _)| *g != *c).count();
    let mut scale = Q::one();
    for (g, _) in &groups {
        if cost(g) < cost(&scale) {
            scale = g.clone();
        }
    }
    let mut parts: Vec<Expr> = groups
        .into_iter()
        .map(|(g, members)| {
            let mut members = members;
            members.sort_by_key(|(neg, _)| *neg); // positive terms first: a leading minus would cost a negation
            let sum = Expr::add(members.into_iter().map(|(neg, t)| if neg { Expr::neg(t) } else { t }).collect());
            Expr::mul(vec![Expr::Num(g / scale.clone()), sum])
        })
        .collect();
    parts.sort_by_key(|p| matches!(p, Expr::Neg(_)));
    if !constant.is_zero() {
        parts.push(Expr::Num(constant / scale.clone()));
    }
    Expr::mul(vec![Expr::Num(scale), Expr::add(parts)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{parse, OpCount};

    fn muls(s: &str) -> (usize, usize) {
        let e = regroup(&parse(s).unwrap());
        let c = OpCount::of(&e);
        (c.muls, c.adds)
    }

    #[test]
    fn equal_coefficients_share_one_multiplication() {
        assert_eq!(muls("0.4318*c2 + 0.0203*c23 - 0.4318*s23"), (2, 2));
    }

    #[test]
    fn scaled_sums_are_flattened_and_like_terms_merged() {
        // 2 (x + 3 y) + 5 y = 2 x + 11 y
        assert_eq!(muls("2*(x + 3*y) + 5*y"), (2, 1));
        // 3 (x + y) stays one multiplication
        assert_eq!(muls("3*x + 3*y"), (1, 1));
        // 6 x + 6 y + 2 z: 2 (3 (x + y) + z)? no: 6 (x + y) + 2 z costs two as well, and keeps the scale one
        assert_eq!(muls("6*x + 6*y + 2*z"), (2, 2));
    }

    #[test]
    fn the_value_is_kept() {
        for s in ["0.4318*c2 + 0.0203*c23 - 0.4318*s23 + 1.5", "2*(x + 3*y) - 5*y*(z - 2*(x + 0.5))", "-(x + y) * 3"] {
            let e = parse(s).unwrap();
            let r = regroup(&e);
            assert_eq!(e.to_trig().unwrap(), r.to_trig().unwrap(), "{s} -> {r:?}");
        }
    }
}
