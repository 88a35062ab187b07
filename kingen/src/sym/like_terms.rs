//! Like terms of a program's sums combined: `a x + b x` is `(a + b) x` and `x - x` is nothing.
//!
//! The Newton–Euler recursion with some inputs zero (the velocity term is the torque at `qdd = 0`) leaves sums
//! such as `t2 + qdd1 s2` that become `t2` once the zero is put in, and then `0.69 (t2 - t2)` further up: the
//! sharing passes see two equal operands only after numbering. This pass runs on the numbered program: it
//! combines the coefficients exactly (rationals), drops the terms that cancel, and puts a binding that becomes a
//! constant into its users, where it folds. Untouched subtrees keep their form.

use super::{Expr, Q};

/// What the pass knows of the program's bindings.
pub(super) struct Bindings<'a> {
    /// The value of binding `i` when it is a constant.
    pub constant: &'a dyn Fn(usize) -> Option<Q>,
    /// `x` when binding `i` is `-x` (kept as a binding, written inline as a negation by the emitters).
    pub negation: &'a dyn Fn(usize) -> Option<Expr>,
}

/// `e` with like terms combined in every sum, and constant bindings put in; `None` when nothing changes.
pub(super) fn combine(e: &Expr, b: &Bindings<'_>) -> Option<Expr> {
    let children = |xs: &[Expr]| -> Option<Vec<Expr>> {
        let new: Vec<Option<Expr>> = xs.iter().map(|x| combine(x, b)).collect();
        new.iter()
            .any(Option::is_some)
            .then(|| new.into_iter().zip(xs).map(|(n, x)| n.unwrap_or_else(|| x.clone())).collect())
    };
    match e {
        Expr::Var(i) => (b.constant)(*i).map(Expr::Num),
        Expr::Add(ts) => {
            let changed = children(ts);
            let terms = changed.as_deref().unwrap_or(ts);
            match (combined_sum(terms, b), changed) {
                (Some(sum), _) => Some(sum),
                (None, Some(terms)) => Some(Expr::add(terms)),
                (None, None) => None,
            }
        }
        Expr::Mul(fs) => children(fs).map(Expr::mul),
        Expr::Neg(x) => combine(x, b).map(Expr::neg),
        Expr::Pow(x, k) => combine(x, b).map(|x| Expr::pow(x, *k)),
        Expr::Call(f, xs) => children(xs).map(|xs| Expr::Call(*f, xs)),
        Expr::Div(num, den) => match (combine(num, b), combine(den, b)) {
            (None, None) => None,
            (n, d) => Some(Expr::Div(
                Box::new(n.unwrap_or_else(|| (**num).clone())),
                Box::new(d.unwrap_or_else(|| (**den).clone())),
            )),
        },
        Expr::Num(_) | Expr::Sym(_) | Expr::Cos(_) | Expr::Sin(_) => None,
    }
}

/// A term as its rational coefficient and the rest: `-0.5 x y -> (-1/2, x y)`, `3 -> (3, 1)`, `x -> (1, x)`; a
/// binding of `-x` is `(-1, x)`.
fn coefficient(t: &Expr, b: &Bindings<'_>) -> (Q, Expr) {
    match t {
        Expr::Neg(x) => {
            let (q, body) = coefficient(x, b);
            (-q, body)
        }
        Expr::Var(i) => match (b.negation)(*i) {
            Some(x) => (-Q::one(), x),
            None => (Q::one(), t.clone()),
        },
        Expr::Num(q) => (q.clone(), Expr::int(1)),
        Expr::Mul(fs) if fs.iter().filter(|f| matches!(f, Expr::Num(_))).count() == 1 => {
            let mut q = Q::one();
            let mut rest = Vec::with_capacity(fs.len() - 1);
            for f in fs {
                match f {
                    Expr::Num(c) => q = c.clone(),
                    f => rest.push(f.clone()),
                }
            }
            (q, if rest.len() == 1 { rest.pop().expect("one factor") } else { Expr::Mul(rest) })
        }
        t => (Q::one(), t.clone()),
    }
}

/// The sum of `terms` with the terms that have the same rest combined, in the order they first appear; `None`
/// when no two terms are alike.
fn combined_sum(terms: &[Expr], b: &Bindings<'_>) -> Option<Expr> {
    let split: Vec<(Q, Expr)> = terms.iter().map(|t| coefficient(t, b)).collect();
    let mut groups: Vec<(Expr, Vec<usize>)> = Vec::new();
    for (k, (_, body)) in split.iter().enumerate() {
        match groups.iter_mut().find(|(b, _)| b == body) {
            Some((_, members)) => members.push(k),
            None => groups.push((body.clone(), vec![k])),
        }
    }
    if groups.len() == terms.len() {
        return None;
    }
    let out = groups.into_iter().filter_map(|(body, members)| {
        if let [k] = members[..] {
            return Some(terms[k].clone());
        }
        let q = members.iter().fold(Q::zero(), |acc, &k| acc + split[k].0.clone());
        (!q.is_zero()).then(|| Expr::mul(vec![Expr::Num(q), body]))
    });
    Some(Expr::add(out.collect()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    #[test]
    fn like_terms_combine_exactly_and_cancelling_ones_vanish() {
        let p = |s: &str| parse(s).unwrap();
        let (no_constant, no_negation) = (|_: usize| None, |_: usize| None);
        let none = Bindings { constant: &no_constant, negation: &no_negation };
        let e = Expr::Add(vec![p("x"), Expr::neg(p("x")), p("y")]);
        assert_eq!(combine(&e, &none), Some(p("y")));
        let e = Expr::Add(vec![
            Expr::Mul(vec![Expr::Num(Q::new(3, 2)), p("x")]),
            Expr::Mul(vec![Expr::Num(Q::new(1, 4)), p("x")]),
        ]);
        assert_eq!(combine(&e, &none).unwrap().to_trig().unwrap(), p("7/4*x").to_trig().unwrap());
        // a factor that cancels takes its product with it
        let e = Expr::Add(vec![
            Expr::Mul(vec![Expr::Num(Q::new(7, 10)), Expr::Add(vec![Expr::Var(0), Expr::neg(Expr::Var(0))])]),
            p("z"),
        ]);
        assert_eq!(combine(&e, &none), Some(p("z")));
        // a binding that became zero folds where it is used; nothing alike, nothing changes
        let zero = |i: usize| (i == 3).then(Q::zero);
        let b = Bindings { constant: &zero, negation: &no_negation };
        assert_eq!(combine(&Expr::Mul(vec![p("a"), Expr::Var(3)]), &b), Some(Expr::int(0)));
        // a bound negation is its operand negated: t1 = -t0, so t0 + t1 is nothing
        let negation = |i: usize| (i == 1).then_some(Expr::Var(0));
        let b = Bindings { constant: &no_constant, negation: &negation };
        assert_eq!(combine(&Expr::Add(vec![Expr::Var(0), Expr::Var(1), p("y")]), &b), Some(p("y")));
        assert_eq!(combine(&Expr::Add(vec![p("a"), p("b")]), &none), None);
    }
}
