//! From the steps to one straight-line program computing every branch without a branch: each step is
//! instantiated once per sign choice (the common prefixes are shared by the program's common-subexpression
//! elimination), roots are clamped and validity is a product of 0/1 flags.

use super::derivation::Step;
use crate::sym::{Angle, Expr, Func, Name, Output, Program, Q};
use std::collections::HashMap;

/// The signs of branch `b` for `k` branching steps: digit `k-1-i` of `b` is step `i`'s sign (0 = +1, 1 = -1).
#[must_use]
pub(crate) fn signs_of(b: usize, k: usize) -> Vec<i64> {
    (0..k).map(|i| if (b >> (k - 1 - i)) & 1 == 1 { -1 } else { 1 }).collect()
}

/// A program under construction: every node is a binding, equal nodes are one binding (hash-consing), so a
/// value used by many branches (the wrist centre, q1 of four branches) is computed once.
#[derive(Default)]
struct Dag {
    lets: Vec<Expr>,
    table: HashMap<Expr, usize>,
}

impl Dag {
    fn push(&mut self, e: Expr) -> Expr {
        if let Some(i) = self.table.get(&e) {
            return Expr::Var(*i);
        }
        self.lets.push(e.clone());
        self.table.insert(e, self.lets.len() - 1);
        Expr::Var(self.lets.len() - 1)
    }

    /// `e` with every inner node a binding; `env` gives bound names (joints, intermediates, signs) as bindings
    /// or numbers, `trig` the cosine and sine of solved joints.
    fn number(&mut self, e: &Expr, env: &HashMap<Name, Expr>, trig: &HashMap<Name, (Expr, Expr)>) -> Expr {
        let node = match e {
            Expr::Sym(n) => return env.get(n).cloned().unwrap_or_else(|| e.clone()),
            Expr::Num(_) | Expr::Var(_) => return e.clone(),
            Expr::Cos(a) => return self.cos_sin(a, env, trig).0,
            Expr::Sin(a) => return self.cos_sin(a, env, trig).1,
            Expr::Add(ts) => Expr::add(ts.iter().map(|t| self.number(t, env, trig)).collect()),
            Expr::Mul(fs) => Expr::mul(fs.iter().map(|f| self.number(f, env, trig)).collect()),
            Expr::Neg(x) => Expr::neg(self.number(x, env, trig)),
            Expr::Pow(b, k) => Expr::pow(self.number(b, env, trig), *k),
            Expr::Div(a, b) => Expr::div(self.number(a, env, trig), self.number(b, env, trig)),
            Expr::Call(f, args) => Expr::call(*f, args.iter().map(|a| self.number(a, env, trig)).collect()),
        };
        self.leaf_or_push(node)
    }

    fn leaf_or_push(&mut self, node: Expr) -> Expr {
        match node {
            // folding may leave a leaf (`1*x`, `0 + x`)
            Expr::Num(_) | Expr::Sym(_) | Expr::Var(_) => node,
            Expr::Neg(ref x) if matches!(**x, Expr::Num(_)) => node,
            node => match self.sign_out(&node) {
                Some((true, positive)) => {
                    let inner = self.leaf_or_push(positive);
                    self.negate(inner)
                }
                Some((false, positive)) => self.leaf_or_push(positive),
                None => match self.bound_negative(&node) {
                    Some(twin) => self.negate(twin),
                    None => self.push(node),
                },
            },
        }
    }

    /// A sum whose negative is already bound (`-a + b` where `a - b` is): that binding. The other sign choice of a
    /// branching step often gives such a twin, and reusing it lets [`Dag::angle_of`] reuse the angle too.
    fn bound_negative(&self, node: &Expr) -> Option<Expr> {
        let Expr::Add(ts) = node else { return None };
        let flipped: Option<Vec<Expr>> = ts
            .iter()
            .map(|t| {
                self.unsigned(t).or_else(|| self.table.get(&Expr::Neg(Box::new(t.clone()))).map(|i| Expr::Var(*i)))
            })
            .collect();
        let twin = Expr::add(flipped?);
        self.table.get(&twin).map(|i| Expr::Var(*i))
    }

    /// `e = -inner` for a bound negation, a negated leaf or a negative number: `inner`.
    fn unsigned(&self, e: &Expr) -> Option<Expr> {
        match e {
            Expr::Num(q) if q.is_negative() => Some(Expr::Num(-q.clone())),
            _ => self.negated(e),
        }
    }

    /// The node with its signs moved out: `Some((negative, p))` for `node = -p` or `node = p`, `p` free of the
    /// negations found (factors of a product, the terms of a sum when all are negated, the base of a power, the
    /// parts of a quotient, a double negation); `None` when nothing moves. This is exact in floating point (a
    /// negation flips the sign bit only, and rounding is symmetric), and it makes the two sign choices of a
    /// branching step give the same bindings up to a sign, which [`Dag::angle_of`] then reuses.
    fn sign_out(&self, node: &Expr) -> Option<(bool, Expr)> {
        let strip = |e: &Expr| self.unsigned(e).map_or((false, e.clone()), |inner| (true, inner));
        let odd = |parts: &[(bool, Expr)]| parts.iter().filter(|(n, _)| *n).count() % 2 == 1;
        match node {
            Expr::Neg(x) => self.negated(x).map(|inner| (false, inner)),
            Expr::Mul(fs) => {
                let parts: Vec<(bool, Expr)> = fs.iter().map(strip).collect();
                parts
                    .iter()
                    .any(|(n, _)| *n)
                    .then(|| (odd(&parts), Expr::mul(parts.into_iter().map(|p| p.1).collect())))
            }
            Expr::Add(ts) => {
                let parts: Vec<(bool, Expr)> = ts.iter().map(strip).collect();
                parts.iter().all(|(n, _)| *n).then(|| (true, Expr::add(parts.into_iter().map(|p| p.1).collect())))
            }
            Expr::Pow(b, k) => self.unsigned(b).map(|inner| (k % 2 != 0, Expr::pow(inner, *k))),
            Expr::Div(a, b) => {
                let parts = [strip(a), strip(b)];
                (parts[0].0 || parts[1].0).then(|| (odd(&parts), Expr::div(parts[0].1.clone(), parts[1].1.clone())))
            }
            _ => None,
        }
    }

    /// `-e`, a double negation cancelled.
    fn negate(&mut self, e: Expr) -> Expr {
        match self.negated(&e) {
            Some(inner) => inner,
            None => self.leaf_or_push(Expr::neg(e)),
        }
    }

    /// `(cos, sin)` of an integer combination of angles by the addition theorems, from the solved joints'
    /// cosines and sines (no trigonometric call) or, for any other angle, from `cos`/`sin` calls.
    fn cos_sin(&mut self, a: &Angle, env: &HashMap<Name, Expr>, trig: &HashMap<Name, (Expr, Expr)>) -> (Expr, Expr) {
        let mut acc: Option<(Expr, Expr)> = None;
        for (n, k) in a.terms() {
            let base = match trig.get(n) {
                Some(p) => p.clone(),
                None => {
                    let x = env.get(n).cloned().unwrap_or(Expr::Sym(*n));
                    (self.push(Expr::call(Func::Cos, vec![x.clone()])), self.push(Expr::call(Func::Sin, vec![x])))
                }
            };
            let (c, s) = (base.0, if *k < 0 { self.leaf_or_push(Expr::neg(base.1)) } else { base.1 });
            for _ in 0..k.unsigned_abs() {
                acc = Some(match acc.take() {
                    None => (c.clone(), s.clone()),
                    Some((ca, sa)) => {
                        let prod =
                            |d: &mut Dag, x: &Expr, y: &Expr| d.leaf_or_push(Expr::mul(vec![x.clone(), y.clone()]));
                        let (cc, ss, sc, cs) =
                            (prod(self, &ca, &c), prod(self, &sa, &s), prod(self, &sa, &c), prod(self, &ca, &s));
                        (self.leaf_or_push(Expr::sub(cc, ss)), self.leaf_or_push(Expr::add(vec![sc, cs])))
                    }
                });
            }
        }
        acc.unwrap_or((Expr::int(1), Expr::int(0)))
    }

    /// A joint angle `atan2(y, x)` with its cosine and sine `x/h`, `y/h` (`h = |(x, y)|`): one root and one
    /// division instead of two trigonometric calls. Where `x = y = 0` the angle is 0 (`x` is taken as 1), so the
    /// three always agree.
    fn angle(
        &mut self,
        (y, x): (&Expr, &Expr),
        norm: Option<&Expr>,
        env: &HashMap<Name, Expr>,
        trig: &HashMap<Name, (Expr, Expr)>,
    ) -> (Expr, Expr, Expr) {
        let y = self.number(y, env, trig);
        let x = self.number(x, env, trig);
        let norm = norm.map(|h| self.number(h, env, trig));
        self.angle_of(y, x, norm.as_ref())
    }

    /// The angle `a - K` for an angle `a` with cosine `c` and sine `s` (from [`Dag::angle`]) and a sum `K` of
    /// solved joints: its cosine and sine by the addition theorem, the angle brought back into `(-pi, pi]` by whole
    /// turns with branch-free steps (`a` and every joint of `K` lie in `(-pi, pi]`, so `|a - K| <= (1 + |K|) pi`
    /// bounds how many turns can be needed).
    fn minus_angle(
        &mut self,
        (a, c, s): (Expr, Expr, Expr),
        k: &Angle,
        env: &HashMap<Name, Expr>,
        trig: &HashMap<Name, (Expr, Expr)>,
    ) -> (Expr, Expr, Expr) {
        let (ck, sk) = self.cos_sin(k, env, trig);
        let prod = |d: &mut Dag, x: &Expr, y: &Expr| d.leaf_or_push(Expr::mul(vec![x.clone(), y.clone()]));
        let (cc, ss, sc, cs) = (prod(self, &c, &ck), prod(self, &s, &sk), prod(self, &s, &ck), prod(self, &c, &sk));
        let cos = self.leaf_or_push(Expr::add(vec![cc, ss]));
        let sin = self.leaf_or_push(Expr::sub(sc, cs));
        let mut terms = vec![a];
        for (n, kn) in k.terms() {
            let v = env.get(n).cloned().unwrap_or(Expr::Sym(*n));
            terms.push(self.leaf_or_push(Expr::mul(vec![Expr::int(-kn), v])));
        }
        let d = self.leaf_or_push(Expr::add(terms));
        let pi = Expr::Sym(crate::sym::pi_name());
        let turns: i64 = k.terms().iter().map(|(_, kn)| kn.abs()).sum();
        let mut parts = vec![d.clone()];
        for m in 1..=(turns + 1) / 2 {
            let bound = Expr::mul(vec![Expr::int(2 * m - 1), pi.clone()]);
            let above = self.leaf_or_push(Expr::call(Func::Gt, vec![d.clone(), bound.clone()]));
            let below = self.leaf_or_push(Expr::call(Func::Ge, vec![Expr::neg(bound), d.clone()]));
            parts.push(Expr::mul(vec![Expr::int(-2), pi.clone(), above]));
            parts.push(Expr::mul(vec![Expr::int(2), pi.clone(), below]));
        }
        (self.leaf_or_push(Expr::add(parts)), cos, sin)
    }

    /// `e = -inner` (a negated binding, or a negated leaf): `inner`.
    fn negated(&self, e: &Expr) -> Option<Expr> {
        match e {
            Expr::Neg(inner) => Some((**inner).clone()),
            Expr::Var(i) => match &self.lets[*i] {
                Expr::Neg(inner) => Some((**inner).clone()),
                _ => None,
            },
            _ => None,
        }
    }

    /// [`Dag::angle`] of numbered `y`, `x`. A branch whose sign negates `y` or `x` (or both) reuses the angle of
    /// the unnegated pair: `atan2(-y, x) = -a`, `atan2(-y, -x) = a -+ pi`, `atan2(y, -x) = +-pi - a` (`pi` taken
    /// with the sign of `a`, branch-free), its cosine and sine negated to match; one root, division and `atan2`
    /// fewer per such branch.
    ///
    /// With `norm` (`|(x, y)|` known by construction, [`super::derivation::Eval::norm`]) the cosine and sine are
    /// `x/norm`, `y/norm`: no square root, and no division where the norm is 1.
    fn angle_of(&mut self, y: Expr, x: Expr, norm: Option<&Expr>) -> (Expr, Expr, Expr) {
        let (neg_y, neg_x) = (self.negated(&y), self.negated(&x));
        if neg_y.is_some() || neg_x.is_some() {
            let (y0, x0) = (neg_y.clone().unwrap_or(y), neg_x.clone().unwrap_or(x));
            let (a, c, s) = self.angle_of(y0, x0, norm);
            // pi with the sign of a, as (2 [a cmp 0] - 1) pi: `Ge` gives +pi at a = 0, `Gt` gives -pi there
            let signed_pi = |d: &mut Dag, a: &Expr, cmp: Func| {
                let step = d.leaf_or_push(Expr::call(cmp, vec![a.clone(), Expr::int(0)]));
                let sign = d.leaf_or_push(Expr::sub(Expr::mul(vec![Expr::int(2), step]), Expr::int(1)));
                d.leaf_or_push(Expr::mul(vec![Expr::Sym(crate::sym::pi_name()), sign]))
            };
            return match (neg_y.is_some(), neg_x.is_some()) {
                (true, false) => (self.negate(a), c, self.negate(s)),
                (true, true) => {
                    // a - pi for a > 0, a + pi for a <= 0: in (-pi, pi] (a = 0 gives pi, as atan2(-0, -x) = -pi would not)
                    let p = signed_pi(self, &a, Func::Gt);
                    let q = self.leaf_or_push(Expr::sub(a, p));
                    (q, self.negate(c), self.negate(s))
                }
                _ => {
                    let p = signed_pi(self, &a, Func::Ge);
                    let q = self.leaf_or_push(Expr::sub(p, a));
                    (q, self.negate(c), s)
                }
            };
        }
        if let Some(h) = norm {
            let q = self.leaf_or_push(Expr::call(Func::Atan2, vec![y.clone(), x.clone()]));
            if matches!(h, Expr::Num(k) if k.is_one()) {
                return (q, x, y);
            }
            let inv = self.leaf_or_push(Expr::div(Expr::int(1), h.clone()));
            let c = self.leaf_or_push(Expr::mul(vec![x, inv.clone()]));
            let s = self.leaf_or_push(Expr::mul(vec![y, inv]));
            return (q, c, s);
        }
        let sq = |d: &mut Dag, e: &Expr| d.leaf_or_push(Expr::pow(e.clone(), 2));
        let (yy, xx) = (sq(self, &y), sq(self, &x));
        let h2 = self.leaf_or_push(Expr::add(vec![yy, xx]));
        let zero = self.leaf_or_push(Expr::call(Func::Ge, vec![Expr::int(0), h2.clone()]));
        let x = self.leaf_or_push(Expr::add(vec![x, zero.clone()]));
        let h = self.leaf_or_push(Expr::call(Func::Sqrt, vec![Expr::add(vec![h2, zero])]));
        let inv = self.leaf_or_push(Expr::div(Expr::int(1), h));
        let q = self.leaf_or_push(Expr::call(Func::Atan2, vec![y.clone(), x.clone()]));
        let c = self.leaf_or_push(Expr::mul(vec![x, inv.clone()]));
        let s = self.leaf_or_push(Expr::mul(vec![y, inv]));
        (q, c, s)
    }

    /// The program: bindings used once are written into their user (except `sin`/`cos` calls, kept so an
    /// emitter can pair them), unused ones dropped, the rest renumbered in order.
    fn finish(self, inputs: Vec<Name>, outputs: Vec<(String, Expr)>) -> Program {
        let n = self.lets.len();
        let mut uses = vec![0usize; n];
        let mut live = vec![false; n];
        let mut stack: Vec<usize> = Vec::new();
        for (_, e) in &outputs {
            vars(e, &mut stack);
        }
        for &i in &stack {
            uses[i] += 1;
        }
        while let Some(i) = stack.pop() {
            if !live[i] {
                live[i] = true;
                let mut inner = Vec::new();
                vars(&self.lets[i], &mut inner);
                for &j in &inner {
                    uses[j] += 1;
                }
                stack.extend(inner);
            }
        }
        let mut resolved: Vec<Expr> = Vec::with_capacity(n);
        let mut lets = Vec::new();
        for (i, l) in self.lets.iter().enumerate() {
            if !live[i] {
                resolved.push(Expr::int(0));
                continue;
            }
            let body = l.map_vars(&|i| resolved[i].clone());
            let trig = matches!(l, Expr::Call(Func::Sin | Func::Cos, _));
            if uses[i] >= 2 || trig {
                lets.push(body);
                resolved.push(Expr::Var(lets.len() - 1));
            } else {
                resolved.push(body);
            }
        }
        let outputs =
            outputs.into_iter().map(|(name, e)| Output { name, expr: e.map_vars(&|i| resolved[i].clone()) }).collect();
        Program { inputs, lets, outputs }
    }
}

fn vars(e: &Expr, out: &mut Vec<usize>) {
    e.visit(&mut |x| {
        if let Expr::Var(i) = x {
            out.push(*i);
        }
    });
}

/// Builds the program: outputs `q{b}_{j}` (branch `b` from 0, joint `j` from 1) and `valid{b}` (1 or 0), for
/// every branch. `check` lists `(closed form of a pose entry in the joints, the pose input)` pairs a branch must
/// also reproduce (for arms with fewer than six joints, whose pose has entries the joints cannot choose).
pub(crate) fn build(steps: &[Step], joints: &[Name], inputs: Vec<Name>, check: &[(Expr, Expr)]) -> (Program, usize) {
    let signs: Vec<Name> = steps.iter().filter_map(|s| s.sign).collect();
    let branches = 1usize << signs.len();
    let mut dag = Dag::default();
    let mut outputs = Vec::new();
    for b in 0..branches {
        let mut env: HashMap<Name, Expr> = HashMap::new();
        for (s, v) in signs.iter().zip(signs_of(b, signs.len())) {
            env.insert(*s, Expr::int(v));
        }
        let mut trig: HashMap<Name, (Expr, Expr)> = HashMap::new();
        let mut flags = Vec::new();
        for step in steps {
            for (n, e) in &step.eval.lets {
                let v = match e {
                    Expr::Call(Func::Atan2, args) if joints.contains(n) => {
                        let unknown = step.unknown.first() == Some(n);
                        let norm = step.eval.norm.as_ref().filter(|_| unknown);
                        let (q, c, s) = dag.angle((&args[0], &args[1]), norm, &env, &trig);
                        let (q, c, s) = match &step.eval.sum {
                            Some((k, u)) if unknown => {
                                let (q, c, s) = dag.minus_angle((q, c, s), k, &env, &trig);
                                if *u < 0 {
                                    (dag.leaf_or_push(Expr::neg(q)), c, dag.leaf_or_push(Expr::neg(s)))
                                } else {
                                    (q, c, s)
                                }
                            }
                            _ => (q, c, s),
                        };
                        trig.insert(*n, (c, s));
                        q
                    }
                    e => dag.number(e, &env, &trig),
                };
                env.insert(*n, v);
            }
            flags.extend(step.eval.conditions.iter().map(|c| dag.number(c, &env, &trig)));
        }
        for (closed, input) in check {
            let error = Expr::call(Func::Abs, vec![Expr::sub(closed.clone(), input.clone())]);
            let allowed = Expr::mul(vec![
                check_tolerance(),
                Expr::add(vec![Expr::int(1), Expr::call(Func::Abs, vec![input.clone()])]),
            ]);
            flags.push(dag.number(&Expr::call(Func::Ge, vec![allowed, error]), &env, &trig));
        }
        for (j, q) in joints.iter().enumerate() {
            // a joint no step solves is a free joint, an input
            let fixed = if inputs.contains(q) { Expr::Sym(*q) } else { Expr::int(0) };
            outputs.push((format!("q{b}_{}", j + 1), env.get(q).cloned().unwrap_or(fixed)));
        }
        let valid = if flags.is_empty() {
            Expr::int(1)
        } else {
            dag.number(&Expr::mul(flags), &HashMap::new(), &HashMap::new())
        };
        outputs.push((format!("valid{b}"), valid));
    }
    (dag.finish(inputs, outputs), branches)
}

/// How closely a branch of an arm with fewer than six joints must reproduce the pose entries it cannot choose:
/// `1e-9 (1 + |entry|)`.
fn check_tolerance() -> Expr {
    Expr::Num(Q::new(1, 1_000_000_000))
}
