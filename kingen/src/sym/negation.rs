//! Negations folded into their users. A binding whose value costs a negation (`t = -(a + b)`, `t = -a - b`,
//! `t = -x * y`) is bound as its opposite where every use can take the sign instead: a term of a sum becomes a
//! subtraction, a product with a number flips the number. Each fold is kept only when the program's count goes
//! down. The values are the same: a negation only flips the sign bit, and the rest is the order of a sum's terms
//! (a sum that a bound `-x` joins is flattened), which may change the last bit.

use super::program::collect_direct_vars;
use super::{Expr, OpCount, Program};

/// Arithmetic and negations: what a fold may save.
fn cost(e: &Expr) -> usize {
    OpCount::of(e).operations()
}

/// A term that a sum writes as a subtraction.
fn negated_term(e: &Expr) -> bool {
    matches!(e, Expr::Neg(_))
}

/// A sum with a positive term first, when it has one (a leading negated term would cost a negation).
fn positive_first(mut ts: Vec<Expr>) -> Expr {
    if ts.first().is_some_and(negated_term) {
        if let Some(k) = ts.iter().position(|t| !negated_term(t)) {
            let t = ts.remove(k);
            ts.insert(0, t);
        }
    }
    Expr::Add(ts)
}

/// A product with one sign taken out of it: into a number factor when it has one (`-1` disappears), else
/// in front.
fn signed_product(mut fs: Vec<Expr>, negative: bool) -> Expr {
    if !negative {
        return Expr::Mul(fs);
    }
    let Some(k) = fs.iter().position(|f| matches!(f, Expr::Num(_))) else {
        return Expr::Neg(Box::new(Expr::Mul(fs)));
    };
    let Expr::Num(q) = &fs[k] else { unreachable!("a number at k") };
    let flipped = -q.clone();
    if flipped.is_one() {
        fs.remove(k);
    } else {
        fs[k] = Expr::Num(flipped);
    }
    match fs.len() {
        1 => fs.pop().expect("one factor"),
        _ => Expr::Mul(fs),
    }
}

/// `-e`, simplified where the sign can go: a negation dropped, a sum's terms flipped, a number flipped.
fn opposite(e: &Expr) -> Expr {
    match e {
        Expr::Neg(x) => (**x).clone(),
        Expr::Num(q) => Expr::Num(-q.clone()),
        Expr::Add(ts) => positive_first(ts.iter().map(opposite).collect()),
        Expr::Mul(fs) => match fs.iter().position(negated_term) {
            Some(k) => {
                let mut fs = fs.clone();
                fs[k] = opposite(&fs[k]);
                Expr::Mul(fs)
            }
            None => signed_product(fs.clone(), true),
        },
        e => Expr::Neg(Box::new(e.clone())),
    }
}

/// `e` with binding `i` read as its opposite, the signs moved outwards as far as they go (`None` when `e`
/// does not read `i`).
fn with_opposite(e: &Expr, i: usize) -> Option<Expr> {
    match e {
        Expr::Var(j) if *j == i => Some(Expr::Neg(Box::new(e.clone()))),
        Expr::Num(_) | Expr::Sym(_) | Expr::Var(_) | Expr::Cos(_) | Expr::Sin(_) => None,
        Expr::Add(ts) => {
            let mapped: Vec<Option<Expr>> = ts.iter().map(|t| with_opposite(t, i)).collect();
            if mapped.iter().all(Option::is_none) {
                return None;
            }
            let terms = ts.iter().zip(mapped).map(|(t, m)| m.unwrap_or_else(|| t.clone()));
            Some(positive_first(terms.collect()))
        }
        Expr::Mul(fs) => {
            let mapped: Vec<Option<Expr>> = fs.iter().map(|f| with_opposite(f, i)).collect();
            if mapped.iter().all(Option::is_none) {
                return None;
            }
            let mut negative = false;
            let factors = fs
                .iter()
                .zip(mapped)
                .map(|(f, m)| match m {
                    Some(Expr::Neg(x)) => {
                        negative ^= true;
                        *x
                    }
                    Some(x) => x,
                    None => f.clone(),
                })
                .collect();
            Some(signed_product(factors, negative))
        }
        Expr::Neg(x) => with_opposite(x, i).map(Expr::neg),
        Expr::Pow(b, k) => with_opposite(b, i).map(|m| match m {
            Expr::Neg(y) if k % 2 == 0 => Expr::Pow(y, *k),
            Expr::Neg(y) => Expr::Neg(Box::new(Expr::Pow(y, *k))),
            m => Expr::Pow(Box::new(m), *k),
        }),
        Expr::Div(a, b) => {
            let (ma, mb) = (with_opposite(a, i), with_opposite(b, i));
            if ma.is_none() && mb.is_none() {
                return None;
            }
            let split = |m: Option<Expr>, x: &Expr| match m {
                Some(Expr::Neg(y)) => (true, *y),
                Some(y) => (false, y),
                None => (false, x.clone()),
            };
            let ((na, a), (nb, b)) = (split(ma, a), split(mb, b));
            let q = Expr::Div(Box::new(a), Box::new(b));
            Some(if na ^ nb { Expr::Neg(Box::new(q)) } else { q })
        }
        Expr::Call(f, xs) => {
            let mapped: Vec<Option<Expr>> = xs.iter().map(|x| with_opposite(x, i)).collect();
            if mapped.iter().all(Option::is_none) {
                return None;
            }
            Some(Expr::Call(*f, xs.iter().zip(mapped).map(|(x, m)| m.unwrap_or_else(|| x.clone())).collect()))
        }
    }
}

/// Signs put where they cost nothing, node by node, the value unchanged: a sum with a positive term first,
/// `-(a - b)` as `b - a`.
fn tidy(e: &Expr) -> Expr {
    let e = e.map_children(&tidy);
    let candidate = match &e {
        // `-(k x) + ...` as `(-k) x + ...`: the sign goes into the number
        Expr::Add(ts) => positive_first(
            ts.iter()
                .enumerate()
                .map(|(i, t)| match t {
                    Expr::Neg(m)
                        if i == 0 && matches!(&**m, Expr::Mul(fs) if fs.iter().any(|f| matches!(f, Expr::Num(_)))) =>
                    {
                        opposite(m)
                    }
                    t => t.clone(),
                })
                .collect(),
        ),
        Expr::Neg(x) if matches!(**x, Expr::Add(_)) => opposite(x),
        _ => return e,
    };
    if cost(&candidate) < cost(&e) {
        candidate
    } else {
        e
    }
}

/// Folds the negations of the bindings into their users wherever that lowers the count: a binding `-x` of a
/// name or a binding is read as `x` with the sign where that is free, any other binding that costs a negation
/// is bound as its opposite.
pub(super) fn fold_negations(p: &mut Program) {
    for l in &mut p.lets {
        *l = tidy(l);
    }
    for o in &mut p.outputs {
        o.expr = tidy(&o.expr);
    }
    let n = p.lets.len();
    // who reads each binding directly (a fold only rewrites readers; a bound `-x` read as `x` adds readers of
    // an earlier binding, which is past its turn)
    let mut readers: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut direct = Vec::new();
    for (k, e) in p.lets.iter().chain(p.outputs.iter().map(|o| &o.expr)).enumerate() {
        direct.clear();
        collect_direct_vars(e, &mut direct);
        direct.sort_unstable();
        direct.dedup();
        direct.iter().for_each(|&j| readers[j].push(k));
    }
    for (i, readers) in readers.iter().enumerate() {
        let users = |p: &Program| -> Vec<(usize, Expr)> {
            readers.iter().filter_map(|&k| with_opposite(read(p, k), i).map(|m| (k, m))).collect()
        };
        if let Expr::Neg(x) = &p.lets[i] {
            if matches!(**x, Expr::Var(_) | Expr::Sym(_)) {
                // a bound `-x` of a leaf: a use that takes the sign for free (a sum, a number) reads `x` itself;
                // so does a binding left a sum of negated terms only, which is folded in its turn (the emitters
                // write the negation inline there anyway); the binding stays for the other uses
                let x = (**x).clone();
                for (k, m) in users(p) {
                    let m = m.map_vars(&|j| if j == i { x.clone() } else { Expr::Var(j) });
                    let added = cost(&m) as isize - cost(read(p, k)) as isize;
                    let foldable = k < n && matches!(&m, Expr::Add(ts) if ts.iter().all(negated_term));
                    if added <= 0 || (added == 1 && foldable) {
                        put(p, k, m);
                    }
                }
                continue;
            }
        }
        // any other binding that costs a negation is bound as its opposite, when its users' count grows less
        let flipped = opposite(&p.lets[i]);
        if matches!(flipped, Expr::Var(_) | Expr::Sym(_) | Expr::Num(_)) {
            continue;
        }
        let mut saving = cost(&p.lets[i]) as isize - cost(&flipped) as isize;
        if saving <= 0 {
            continue;
        }
        let users = users(p);
        for (k, m) in &users {
            saving -= cost(m) as isize - cost(read(p, *k)) as isize;
        }
        if saving <= 0 {
            continue;
        }
        p.lets[i] = flipped;
        for (k, m) in users {
            put(p, k, m);
        }
    }
}

/// Binding `k`, or output `k - lets` past the bindings.
fn read(p: &Program, k: usize) -> &Expr {
    p.lets.get(k).unwrap_or_else(|| &p.outputs[k - p.lets.len()].expr)
}

/// Puts `e` in place of binding `k`, or of output `k - lets` past the bindings.
fn put(p: &mut Program, k: usize, e: Expr) {
    match p.lets.get_mut(k) {
        Some(l) => *l = e,
        None => p.outputs[k - p.lets.len()].expr = e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{parse, Name, Output};

    fn x(s: &str) -> Expr {
        parse(s).unwrap()
    }

    /// `t0 = -a - b`, `t1 = -c` (a negated name), read by sums, a product with a number and a bare product.
    fn program() -> Program {
        Program {
            inputs: Vec::new(),
            lets: vec![
                Expr::Add(vec![Expr::Neg(Box::new(x("a"))), Expr::Neg(Box::new(x("b")))]),
                Expr::Neg(Box::new(x("c"))),
                Expr::Add(vec![Expr::Var(0), x("d")]),
                Expr::Mul(vec![Expr::Num(crate::sym::Q::from(3)), Expr::Var(0)]),
                Expr::Add(vec![Expr::Var(1), Expr::Neg(Box::new(x("d")))]),
                Expr::Mul(vec![Expr::Var(1), x("a")]),
            ],
            outputs: vec![
                Output { name: "o2".into(), expr: Expr::Var(2) },
                Output { name: "o3".into(), expr: Expr::Var(3) },
                Output { name: "o4".into(), expr: Expr::Add(vec![Expr::Var(4), x("e")]) },
                Output { name: "o5".into(), expr: Expr::Var(5) },
            ],
        }
    }

    #[test]
    fn folding_lowers_the_count_and_keeps_every_value_exactly() {
        let before = program();
        let mut after = before.clone();
        fold_negations(&mut after);
        let count = |p: &Program| p.op_count().operations();
        assert!(count(&after) < count(&before), "{} -> {}: {after:?}", count(&before), count(&after));
        // `t0` is bound as `a + b`; `t4 = t1 - d` became `-c - d` and is folded in its turn
        assert_eq!(after.lets[0], x("a + b"));
        assert_eq!(after.lets[4], x("c + d"));
        for seed in 0..50u32 {
            let v = |n: Name| {
                let k = n.as_str().bytes().next().map_or(0, u32::from);
                Some(f64::from((seed * 31 + k * 17) % 97) / 7.0 - 6.0)
            };
            let (a, b) = (before.eval(&v).unwrap(), after.eval(&v).unwrap());
            assert_eq!(a, b, "the same values bit for bit");
        }
    }

    #[test]
    fn a_negation_a_use_cannot_take_stays() {
        // `t0 = -(a + b)` read alone as an output: the output would need the negation back
        let mut p = Program {
            inputs: Vec::new(),
            lets: vec![Expr::Neg(Box::new(x("a + b")))],
            outputs: vec![
                Output { name: "o".into(), expr: Expr::Var(0) },
                Output { name: "p".into(), expr: Expr::Mul(vec![Expr::Var(0), x("c")]) },
            ],
        };
        let before = p.clone();
        fold_negations(&mut p);
        assert_eq!(p, before);
    }

    #[test]
    fn tidy_puts_a_positive_term_first_and_signs_into_numbers() {
        assert_eq!(
            tidy(&Expr::Add(vec![Expr::Neg(Box::new(x("a"))), x("b")])),
            Expr::Add(vec![x("b"), Expr::Neg(Box::new(x("a")))])
        );
        let minus_half_a = Expr::Neg(Box::new(x("0.5*a")));
        let tidied = tidy(&Expr::Add(vec![minus_half_a, Expr::Neg(Box::new(x("b")))]));
        assert_eq!(OpCount::of(&tidied).negs, 0, "{tidied:?}");
        assert_eq!(
            tidy(&Expr::Neg(Box::new(Expr::Add(vec![x("a"), Expr::Neg(Box::new(x("b")))])))),
            Expr::Add(vec![x("b"), Expr::Neg(Box::new(x("a")))])
        );
    }
}
