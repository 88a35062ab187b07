//! Sharing that equal subtrees miss: common pairs of factors inside longer products.
//!
//! Hash-consing shares a subtree met twice, but not part of a product: `c4 c5 c6` and `s4 c5 c6` have no equal
//! subtree, yet both contain `c5 c6`. On a program in *numbered form* (every inner node is a binding whose
//! children are leaves: inputs, numbers or earlier bindings), the pass below binds the pair of factors shared by
//! the most products, rewrites those products to use it, and repeats while some pair is shared by two or more (the
//! greedy method of common-factor extraction in compilers and in SymPy's `cse`). Each round saves one
//! multiplication per product beyond the first, so the count never grows; the value changes only by the rounding
//! of a different association.

use super::Expr;
use std::collections::HashMap;

/// Rewrites the products of `lets` (numbered form) to share their common pairs of factors, appending the pair
/// bindings at the end of `lets`; afterwards `lets` may refer forwards, so the caller reorders (see
/// [`topological`]).
pub(crate) fn share_products(lets: &mut Vec<Expr>) {
    // Leaves are interned so that a pair is two small integers.
    let mut leaves = Interner::default();
    // The existing two-factor products, so that a shared pair already bound is reused.
    let mut bound: HashMap<(usize, usize), usize> = HashMap::new();
    for (i, l) in lets.iter().enumerate() {
        if let Expr::Mul(fs) = l {
            if fs.len() == 2 && fs.iter().all(is_leaf) {
                bound.entry(ordered(leaves.id(&fs[0]), leaves.id(&fs[1]))).or_insert(i);
            }
        }
    }
    let long: Vec<usize> = (0..lets.len())
        .filter(|&i| matches!(&lets[i], Expr::Mul(fs) if fs.len() >= 3 && fs.iter().all(is_leaf)))
        .collect();
    loop {
        let mut counts: HashMap<(usize, usize), usize> = HashMap::new();
        for &i in &long {
            let Expr::Mul(fs) = &lets[i] else { continue };
            let keys: Vec<usize> = fs.iter().map(|f| leaves.id(f)).collect();
            let mut pairs: Vec<(usize, usize)> = Vec::new();
            for a in 0..keys.len() {
                for b in a + 1..keys.len() {
                    let p = ordered(keys[a], keys[b]);
                    if !pairs.contains(&p) {
                        pairs.push(p);
                    }
                }
            }
            for p in pairs {
                *counts.entry(p).or_insert(0) += 1;
            }
        }
        // A pair already bound is worth binding from one use on: the binding exists.
        // ties broken by the leaves' text, so that the choice does not depend on the order names were made in
        let text = |p: &(usize, usize)| (format!("{:?}", leaves.all[p.0]), format!("{:?}", leaves.all[p.1]));
        let best = counts
            .iter()
            .map(|(p, c)| (c + usize::from(bound.contains_key(p)), *p))
            .filter(|(c, _)| *c >= 2)
            .max_by(|(c1, p1), (c2, p2)| c1.cmp(c2).then_with(|| text(p2).cmp(&text(p1))));
        let Some((_, pair)) = best else { break };
        let (x, y) = (leaves.all[pair.0].clone(), leaves.all[pair.1].clone());
        let t = *bound.entry(pair).or_insert_with(|| {
            lets.push(Expr::Mul(vec![x.clone(), y.clone()]));
            lets.len() - 1
        });
        for &i in &long {
            let Expr::Mul(fs) = &mut lets[i] else { continue };
            if let (Some(a), Some(b)) = (fs.iter().position(|f| *f == x), fs.iter().rposition(|f| *f == y)) {
                if a != b {
                    let (first, second) = (a.min(b), a.max(b));
                    fs.remove(second);
                    fs[first] = Expr::Var(t);
                }
            }
        }
        // a product left with two factors is an ordinary binding now; it stays in `long` harmlessly (no pair of
        // it can count twice within it)
    }
}

/// Distinct leaves numbered in the order first met (so that ties break the same way on every run).
#[derive(Default)]
struct Interner {
    ids: HashMap<Expr, usize>,
    all: Vec<Expr>,
}

impl Interner {
    fn id(&mut self, e: &Expr) -> usize {
        if let Some(&k) = self.ids.get(e) {
            return k;
        }
        self.all.push(e.clone());
        self.ids.insert(e.clone(), self.all.len() - 1);
        self.all.len() - 1
    }
}

fn is_leaf(e: &Expr) -> bool {
    matches!(e, Expr::Var(_) | Expr::Sym(_) | Expr::Num(_))
}

fn ordered(a: usize, b: usize) -> (usize, usize) {
    (a.min(b), a.max(b))
}

/// Reorders `lets` so that every binding comes after those it uses (children first, otherwise in the original
/// order), merging bindings that have become equal, and renumbers `outputs` to match.
pub(crate) fn topological(lets: &[Expr], outputs: &mut [Expr]) -> Vec<Expr> {
    const UNSEEN: usize = usize::MAX;
    let mut new_index = vec![UNSEEN; lets.len()];
    let mut out: Vec<Expr> = Vec::with_capacity(lets.len());
    let mut table: HashMap<Expr, usize> = HashMap::new();
    for root in 0..lets.len() {
        // iterative depth-first walk: a node is placed once all its children are
        let mut stack = vec![(root, false)];
        while let Some((i, children_done)) = stack.pop() {
            if new_index[i] != UNSEEN {
                continue;
            }
            if children_done {
                let body = with_vars(&lets[i], &|j| Expr::Var(new_index[j]));
                let k = *table.entry(body.clone()).or_insert_with(|| {
                    out.push(body);
                    out.len() - 1
                });
                new_index[i] = k;
            } else {
                stack.push((i, true));
                let mut children = Vec::new();
                lets[i].visit(&mut |e| {
                    if let Expr::Var(j) = e {
                        children.push(*j);
                    }
                });
                stack.extend(children.into_iter().rev().filter(|&j| new_index[j] == UNSEEN).map(|j| (j, false)));
            }
        }
    }
    for o in outputs.iter_mut() {
        *o = with_vars(o, &|j| Expr::Var(new_index[j]));
    }
    out
}

/// `e` with every `Var(i)` replaced by `f(i)`, the structure kept as it is (unlike [`Expr::map_vars`], no smart
/// constructor flattens or folds: a numbered form stays numbered).
pub(crate) fn with_vars(e: &Expr, f: &dyn Fn(usize) -> Expr) -> Expr {
    let map = |xs: &[Expr]| xs.iter().map(|x| with_vars(x, f)).collect::<Vec<_>>();
    match e {
        Expr::Var(i) => f(*i),
        Expr::Add(xs) => Expr::Add(map(xs)),
        Expr::Mul(xs) => Expr::Mul(map(xs)),
        Expr::Call(g, xs) => Expr::Call(*g, map(xs)),
        Expr::Neg(x) => Expr::Neg(Box::new(with_vars(x, f))),
        Expr::Pow(x, k) => Expr::pow(with_vars(x, f), *k),
        Expr::Div(a, b) => Expr::Div(Box::new(with_vars(a, f)), Box::new(with_vars(b, f))),
        leaf => leaf.clone(),
    }
}
