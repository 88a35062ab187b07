//! Straight-line programs: the one meeting point of the emitters and the evaluator.
//!
//! A program has inputs (names), bindings `t_i = expr` in order, and named outputs. Invariant, checked where a
//! binding is added: a binding refers only to earlier bindings (children before parents), so evaluation and code
//! generation are a single pass. Building one from output expressions (1) regroups each linear combination by
//! coefficient (`regroup.rs`), (2) turns every `c23`-style atom into bindings, one `sin`/`cos` pair per joint
//! angle and angle sums by the addition theorems, (3) numbers every subtree so that a subtree met twice is computed
//! once (common-subexpression elimination; signs taken out of products, and a sum whose negative is bound reused
//! negated), (4) shares the common pairs of factors of longer products (`share.rs`), then (5) inlines the bindings
//! used only once, combines like terms (`like_terms.rs`), folds negations into their users (`negation.rs`) and
//! drops the unused bindings.

use super::regroup::regroup;
use super::{share, Angle, Expr, Func, Name, OpCount};
use std::collections::HashMap;

/// A named output of a program.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    /// The name, such as `n_x` or `J11`.
    pub name: String,
    /// Its value, in terms of inputs and bindings.
    pub expr: Expr,
}

/// A straight-line program.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The inputs, in order.
    pub inputs: Vec<Name>,
    /// Bindings: `lets[i]` may use `Expr::Var(j)` only for `j < i`.
    pub lets: Vec<Expr>,
    /// The outputs.
    pub outputs: Vec<Output>,
}

#[derive(Default)]
struct Builder {
    lets: Vec<Expr>,
    table: HashMap<Expr, usize>,
    trig: HashMap<Angle, (usize, usize)>,
    /// Every sum bound so far, by its terms with their signs apart: a sum whose negative is bound is that
    /// binding negated (`s23 - c2` is `-(c2 - s23)`), exact in floating point since rounding is symmetric.
    sums: HashMap<Vec<(bool, Expr)>, usize>,
}

impl Builder {
    fn push(&mut self, e: Expr) -> usize {
        if let Some(i) = self.table.get(&e) {
            return *i;
        }
        debug_assert!(refs_below(&e, self.lets.len()), "a binding may only use earlier bindings");
        self.lets.push(e.clone());
        self.table.insert(e, self.lets.len() - 1);
        self.lets.len() - 1
    }

    /// `(cos, sin)` bindings of an angle combination.
    fn trig(&mut self, a: &Angle) -> (usize, usize) {
        if let Some(p) = self.trig.get(a) {
            return *p;
        }
        let terms = a.terms();
        let pair = if let [(n, 1)] = terms {
            let x = Expr::Sym(*n);
            (self.push(Expr::call(Func::Cos, vec![x.clone()])), self.push(Expr::call(Func::Sin, vec![x])))
        } else {
            // a = rest + sign * x
            let (n, k) = *terms.last().expect("non-empty angle");
            let sign = k.signum();
            let rest = Angle::from_terms(terms[..terms.len() - 1].iter().copied().chain([(n, k - sign)]).collect());
            let unit = Angle::single(n);
            let (cx, sx) = self.trig(&unit);
            let (c, s, cx, sx) = if rest.terms().is_empty() {
                // a = -x
                let (cx, sx) = (Expr::Var(cx), Expr::Var(sx));
                (cx.clone(), Expr::neg(sx.clone()), cx, sx)
            } else {
                let (cr, sr) = self.trig(&rest);
                (Expr::Var(cr), Expr::Var(sr), Expr::Var(cx), Expr::Var(sx))
            };
            if rest.terms().is_empty() {
                (self.push(c), self.push(s))
            } else {
                let prod = |a: &Expr, b: &Expr| Expr::Mul(vec![a.clone(), b.clone()]);
                let (cos, sin) = if sign > 0 {
                    (Expr::sub(prod(&c, &cx), prod(&s, &sx)), Expr::add(vec![prod(&s, &cx), prod(&c, &sx)]))
                } else {
                    (Expr::add(vec![prod(&c, &cx), prod(&s, &sx)]), Expr::sub(prod(&s, &cx), prod(&c, &sx)))
                };
                (self.push(cos), self.push(sin))
            }
        };
        self.trig.insert(a.clone(), pair);
        pair
    }

    /// Numbers a tree: every inner node becomes a binding (shared when met again); leaves stay.
    fn number(&mut self, e: &Expr) -> Expr {
        let node = match e {
            Expr::Num(_) | Expr::Sym(_) | Expr::Var(_) => return e.clone(),
            Expr::Cos(a) => return Expr::Var(self.trig(a).0),
            Expr::Sin(a) => return Expr::Var(self.trig(a).1),
            Expr::Add(xs) => {
                let terms: Vec<Expr> = xs.iter().map(|x| self.number(x)).collect();
                return self.sum(terms);
            }
            Expr::Mul(xs) => {
                // signs come out of products, so that `a (-b)` and `a b` share one binding
                let mut negative = false;
                let factors: Vec<Expr> = xs
                    .iter()
                    .map(|x| {
                        let n = self.number(x);
                        let (neg, f) = self.signed(n);
                        negative ^= neg;
                        f
                    })
                    .collect();
                let v = Expr::Var(self.push(Expr::Mul(factors)));
                return if negative { self.negate(v) } else { v };
            }
            Expr::Neg(x) => {
                let v = self.number(x);
                return self.negate(v);
            }
            Expr::Call(f, xs) => Expr::Call(*f, xs.iter().map(|x| self.number(x)).collect()),
            Expr::Pow(x, k) => Expr::pow(self.number(x), *k),
            Expr::Div(a, b) => Expr::Div(Box::new(self.number(a)), Box::new(self.number(b))),
        };
        Expr::Var(self.push(node))
    }

    /// A numbered value as its sign and magnitude: `(true, b)` for a bound `-b` or a negative number.
    fn signed(&self, e: Expr) -> (bool, Expr) {
        match e {
            Expr::Var(i) => match &self.lets[i] {
                Expr::Neg(inner) => (true, (**inner).clone()),
                _ => (false, e),
            },
            Expr::Num(q) if q.is_negative() => (true, Expr::Num(-q)),
            e => (false, e),
        }
    }

    /// The negation of a numbered value (a double negation cancels).
    fn negate(&mut self, e: Expr) -> Expr {
        match self.signed(e) {
            (true, m) => m,
            (false, Expr::Num(q)) => Expr::Num(-q),
            (false, m) => Expr::Var(self.push(Expr::Neg(Box::new(m)))),
        }
    }

    /// A numbered sum: its terms positive first (a leading negative term would cost a negation), bound once, and
    /// when its negative is bound, that binding negated.
    fn sum(&mut self, terms: Vec<Expr>) -> Expr {
        let mut key: Vec<(bool, Expr)> = terms.iter().map(|t| self.signed(t.clone())).collect();
        key.sort_by_cached_key(|(neg, t)| (format!("{t:?}"), *neg));
        if let Some(&i) = self.sums.get(&key) {
            return Expr::Var(i);
        }
        let flipped: Vec<(bool, Expr)> = key.iter().map(|(neg, t)| (!neg, t.clone())).collect();
        if let Some(&i) = self.sums.get(&flipped) {
            return self.negate(Expr::Var(i));
        }
        let mut ordered = terms;
        ordered.sort_by_key(|t| self.signed(t.clone()).0);
        let i = self.push(Expr::Add(ordered));
        self.sums.insert(key, i);
        Expr::Var(i)
    }
}

/// `e` itself when it is a leaf, else a new binding of it at the end of `lets` (so that it is computed once): for
/// programs written binding by binding.
pub(crate) fn bind(lets: &mut Vec<Expr>, e: Expr) -> Expr {
    if matches!(e, Expr::Var(_) | Expr::Sym(_) | Expr::Num(_)) {
        return e;
    }
    lets.push(e);
    Expr::Var(lets.len() - 1)
}

fn refs_below(e: &Expr, n: usize) -> bool {
    let mut ok = true;
    e.visit(&mut |x| {
        if let Expr::Var(i) = x {
            ok &= *i < n;
        }
    });
    ok
}

impl Program {
    /// Builds a program computing `outputs` from `inputs`, sharing common subexpressions.
    #[must_use]
    pub fn build(inputs: Vec<Name>, outputs: Vec<(String, Expr)>) -> Program {
        let mut b = Builder::default();
        let numbered: Vec<(String, Expr)> = outputs.iter().map(|(n, e)| (n.clone(), b.number(&regroup(e)))).collect();
        Program::from_numbered(inputs, b.lets, numbered)
    }

    /// The same computation with its common subexpressions shared again (equal subtrees and common pairs of
    /// factors), for programs written binding by binding (Newton–Euler) rather than built from closed forms.
    #[must_use]
    pub fn shared(&self) -> Program {
        let mut b = Builder::default();
        let mut vars: Vec<Expr> = Vec::with_capacity(self.lets.len());
        for l in &self.lets {
            let e = b.number(&share::with_vars(&regroup(l), &|i| vars[i].clone()));
            vars.push(e);
        }
        let numbered = self
            .outputs
            .iter()
            .map(|o| (o.name.clone(), b.number(&share::with_vars(&regroup(&o.expr), &|i| vars[i].clone()))))
            .collect();
        Program::from_numbered(self.inputs.clone(), b.lets, numbered)
    }

    /// The program of a numbered form (every inner node a binding of leaves): common pairs of factors shared, then
    /// the bindings used once inlined and the unused ones dropped.
    fn from_numbered(inputs: Vec<Name>, mut numbered_lets: Vec<Expr>, numbered: Vec<(String, Expr)>) -> Program {
        share::share_products(&mut numbered_lets);
        let (names, mut exprs): (Vec<String>, Vec<Expr>) = numbered.into_iter().unzip();
        let numbered_lets = share::topological(&numbered_lets, &mut exprs);
        let numbered: Vec<(String, Expr)> = names.into_iter().zip(exprs).collect();
        // Count uses; a binding used once is inlined into its user, except sin/cos calls (kept so that an
        // emitter can pair them into one sin_cos).
        let mut uses = vec![0usize; numbered_lets.len()];
        let count = |e: &Expr, uses: &mut Vec<usize>| {
            let mut direct = Vec::new();
            collect_direct_vars(e, &mut direct);
            for i in direct {
                uses[i] += 1;
            }
        };
        for l in &numbered_lets {
            count(l, &mut uses);
        }
        for (_, e) in &numbered {
            count(e, &mut uses);
        }
        let keep: Vec<bool> = numbered_lets
            .iter()
            .zip(&uses)
            .map(|(l, u)| *u >= 2 || (*u >= 1 && matches!(l, Expr::Call(Func::Sin | Func::Cos, _))))
            .collect();
        // Rebuild in order: kept bindings get new numbers, inlined ones are substituted where used.
        let mut resolved: Vec<Expr> = Vec::with_capacity(numbered_lets.len());
        let mut lets = Vec::new();
        for (i, l) in numbered_lets.iter().enumerate() {
            let body = l.map_vars(&|j| resolved[j].clone());
            if keep[i] {
                lets.push(body);
                resolved.push(Expr::Var(lets.len() - 1));
            } else {
                resolved.push(body);
            }
        }
        let outputs =
            numbered.into_iter().map(|(name, e)| Output { name, expr: e.map_vars(&|j| resolved[j].clone()) }).collect();
        let mut p = Program { inputs, lets, outputs };
        p.cancel_paired_negations();
        p.combine_like_terms();
        super::negation::fold_negations(&mut p);
        p.drop_unused();
        p
    }

    /// `Some(x)` for each binding `-x` of a name or a binding (the emitters write it inline as a negation).
    fn bound_negations(&self) -> Vec<Option<Expr>> {
        let negation = |l: &Expr| match l {
            Expr::Neg(x) if matches!(**x, Expr::Var(_) | Expr::Sym(_)) => Some((**x).clone()),
            _ => None,
        };
        self.lets.iter().map(negation).collect()
    }

    /// Like terms combined in every sum (`x - x` gone, `a x + b x` one product), and a binding that becomes a
    /// constant put into its users (see [`super::like_terms`]).
    fn combine_like_terms(&mut self) {
        use super::like_terms::{combine, Bindings};
        let negations = self.bound_negations();
        let negation = |i: usize| negations[i].clone();
        let mut constants: Vec<Option<super::Q>> = Vec::with_capacity(self.lets.len());
        for k in 0..self.lets.len() {
            let constant = |i: usize| constants[i].clone();
            if let Some(e) = combine(&self.lets[k], &Bindings { constant: &constant, negation: &negation }) {
                self.lets[k] = e;
            }
            constants.push(match &self.lets[k] {
                Expr::Num(q) => Some(q.clone()),
                _ => None,
            });
        }
        let constant = |i: usize| constants[i].clone();
        let bindings = Bindings { constant: &constant, negation: &negation };
        for o in &mut self.outputs {
            if let Some(e) = combine(&o.expr, &bindings) {
                o.expr = e;
            }
        }
    }

    /// `(-a) * (-b) -> a * b` and `(-a)^2 -> a^2` where `-a`, `-b` are bindings of negated names: the signs
    /// cancel, and the negations need not be evaluated there (exact: a negation only flips the sign bit).
    fn cancel_paired_negations(&mut self) {
        let negated = self.bound_negations();
        let operand = |e: &Expr| match e {
            Expr::Var(i) => negated[*i].clone(),
            _ => None,
        };
        fn rewrite(e: &Expr, operand: &dyn Fn(&Expr) -> Option<Expr>) -> Expr {
            let e = e.map_children(&|x| rewrite(x, operand));
            match e {
                Expr::Pow(b, k) if k % 2 == 0 => match operand(&b) {
                    Some(x) => Expr::Pow(Box::new(x), k),
                    None => Expr::Pow(b, k),
                },
                Expr::Mul(fs) => {
                    let paired = fs.iter().filter(|f| operand(f).is_some()).count() / 2 * 2;
                    let mut left = paired;
                    Expr::Mul(
                        fs.into_iter()
                            .map(|f| match operand(&f) {
                                Some(x) if left > 0 => {
                                    left -= 1;
                                    x
                                }
                                _ => f,
                            })
                            .collect(),
                    )
                }
                e => e,
            }
        }
        for l in &mut self.lets {
            *l = rewrite(l, &operand);
        }
        for o in &mut self.outputs {
            o.expr = rewrite(&o.expr, &operand);
        }
    }

    /// Removes bindings nothing uses (after inlining, a binding may be left unused) and renumbers.
    /// The program with `other`'s bindings appended, `other`'s outputs replacing this one's of the same name, equal
    /// bindings merged (the same `cos(q2)` computed once) and unused ones dropped: a cheaper form of some outputs
    /// put in place.
    #[must_use]
    pub(crate) fn with_outputs_of(&self, other: &Program) -> Program {
        let mut lets: Vec<Expr> = Vec::with_capacity(self.lets.len() + other.lets.len());
        let mut seen: HashMap<Expr, usize> = HashMap::new();
        let mut merge = |e: Expr, lets: &mut Vec<Expr>| -> usize {
            *seen.entry(e.clone()).or_insert_with(|| {
                lets.push(e);
                lets.len() - 1
            })
        };
        let mut mine = Vec::with_capacity(self.lets.len());
        for l in &self.lets {
            let e = l.map_vars(&|i| Expr::Var(mine[i]));
            mine.push(merge(e, &mut lets));
        }
        let mut theirs = Vec::with_capacity(other.lets.len());
        for l in &other.lets {
            let e = l.map_vars(&|i| Expr::Var(theirs[i]));
            theirs.push(merge(e, &mut lets));
        }
        let outputs = self
            .outputs
            .iter()
            .map(|o| match other.output(&o.name) {
                Some(e) => Output { name: o.name.clone(), expr: e.map_vars(&|i| Expr::Var(theirs[i])) },
                None => Output { name: o.name.clone(), expr: o.expr.map_vars(&|i| Expr::Var(mine[i])) },
            })
            .collect();
        let mut out = Program { inputs: self.inputs.clone(), lets, outputs };
        out.drop_unused();
        out
    }

    pub(crate) fn drop_unused(&mut self) {
        let n = self.lets.len();
        let mut live = vec![false; n];
        let mut stack: Vec<usize> = Vec::new();
        for o in &self.outputs {
            collect_direct_vars(&o.expr, &mut stack);
        }
        while let Some(i) = stack.pop() {
            if !live[i] {
                live[i] = true;
                collect_direct_vars(&self.lets[i], &mut stack);
            }
        }
        let mut new_index = vec![usize::MAX; n];
        let mut lets = Vec::new();
        for i in 0..n {
            if live[i] {
                lets.push(self.lets[i].map_vars(&|j| Expr::Var(new_index[j])));
                new_index[i] = lets.len() - 1;
            }
        }
        for o in &mut self.outputs {
            o.expr = o.expr.map_vars(&|j| Expr::Var(new_index[j]));
        }
        self.lets = lets;
    }

    /// Evaluates every output.
    ///
    /// # Errors
    /// The first input without a value.
    pub fn eval(&self, values: &dyn Fn(Name) -> Option<f64>) -> Result<Vec<f64>, Name> {
        let mut vars = Vec::with_capacity(self.lets.len());
        for l in &self.lets {
            let v = l.eval(values, &vars)?;
            vars.push(v);
        }
        self.outputs.iter().map(|o| o.expr.eval(values, &vars)).collect()
    }

    /// The operations the program performs.
    #[must_use]
    pub fn op_count(&self) -> OpCount {
        let mut c = OpCount::default();
        for e in self.lets.iter().chain(self.outputs.iter().map(|o| &o.expr)) {
            c += OpCount::of(e);
        }
        c
    }

    /// The symbols the program reads (inputs and parameters, as used in its bindings and outputs).
    #[must_use]
    pub fn symbols(&self) -> std::collections::BTreeSet<Name> {
        let mut used = std::collections::BTreeSet::new();
        for e in self.lets.iter().chain(self.outputs.iter().map(|o| &o.expr)) {
            e.visit(&mut |x| {
                if let Expr::Sym(n) = x {
                    used.insert(*n);
                }
            });
        }
        used
    }

    /// The output named `name`.
    #[must_use]
    pub fn output(&self, name: &str) -> Option<&Expr> {
        self.outputs.iter().find(|o| o.name == name).map(|o| &o.expr)
    }
}

pub(super) fn collect_direct_vars(e: &Expr, out: &mut Vec<usize>) {
    e.visit(&mut |x| {
        if let Expr::Var(i) = x {
            out.push(*i);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    #[test]
    fn shares_subexpressions_and_evaluates() {
        let a = parse("c1*(a2*c23 + d4) ").unwrap();
        let b = parse("s1*(a2*c23 + d4)").unwrap();
        let p = Program::build(vec![Name::joint(1)], vec![("x".into(), a.clone()), ("y".into(), b.clone())]);
        // a2*c23 + d4 is bound once (c23, used only there, inlined into it) and both outputs use that binding
        assert_eq!(p.lets.len(), 7, "six sin/cos and the shared sum: {p:?}");
        assert!(matches!(&p.lets[6], Expr::Add(_)));
        assert!(p.outputs.iter().all(|o| matches!(&o.expr, Expr::Mul(f) if f.contains(&Expr::Var(6)))));
        let vals = |n: Name| match n.as_str() {
            "q1" => Some(0.3),
            "q2" => Some(-1.1),
            "q3" => Some(0.7),
            "a2" => Some(0.4),
            "d4" => Some(0.2),
            _ => None,
        };
        let out = p.eval(&vals).unwrap();
        assert!((out[0] - a.eval(&vals, &[]).unwrap()).abs() < 1e-15);
        assert!((out[1] - b.eval(&vals, &[]).unwrap()).abs() < 1e-15);
    }

    fn evaluates_like(p: &Program, exprs: &[Expr]) {
        let vals = |n: Name| Some(0.1 + 0.37 * f64::from(n.as_str().bytes().map(u32::from).sum::<u32>() % 17));
        let out = p.eval(&vals).unwrap();
        for (o, e) in out.iter().zip(exprs) {
            assert!((o - e.eval(&vals, &[]).unwrap()).abs() < 1e-12, "{o} against {e:?}");
        }
    }

    #[test]
    fn products_share_their_common_pairs_of_factors() {
        let exprs: Vec<Expr> =
            ["c4*c5*c6 - s4*s6", "s4*c5*c6 + c4*s6", "x*c5*c6"].iter().map(|s| parse(s).unwrap()).collect();
        let p = Program::build(
            vec![Name::joint(4), Name::joint(5), Name::joint(6)],
            exprs.iter().enumerate().map(|(i, e)| (format!("o{i}"), e.clone())).collect(),
        );
        // c5*c6 once, then one product per output and the two of s4*s6, c4*s6: 1 + 3 + 2
        assert_eq!(p.op_count().muls, 6, "{p:?}");
        evaluates_like(&p, &exprs);
    }

    #[test]
    fn a_sum_whose_negative_is_bound_is_that_binding_negated() {
        let exprs: Vec<Expr> =
            ["x*(c2 - s23 + 1)", "y*(s23 - c2 - 1)", "z*(s23 - c2 - 1)"].iter().map(|s| parse(s).unwrap()).collect();
        let p = Program::build(
            vec![Name::joint(2), Name::joint(3)],
            exprs.iter().enumerate().map(|(i, e)| (format!("o{i}"), e.clone())).collect(),
        );
        // the sum is computed once (two additions), its sign taken out of the products
        assert_eq!(p.op_count().adds, 2 + 1, "the sum's two, once, and s23's one: {p:?}");
        evaluates_like(&p, &exprs);
    }
}
