//! From the steps to one straight-line program computing every branch without a branch: each step is
//! instantiated once per sign choice (the common prefixes are shared by the program's common-subexpression
//! elimination), roots are clamped and validity is a product of 0/1 flags.

use super::derivation::Step;
use crate::sym::{Angle, Expr, Func, Name, Program, Q};
use std::collections::HashMap;

/// Replaces symbols by their values in `env`; `cos`/`sin` of an angle with a replaced name become calls on the
/// value of the angle.
pub(crate) fn subst(e: &Expr, env: &HashMap<Name, Expr>) -> Expr {
    let angle = |a: &Angle| -> Option<Expr> {
        if a.terms().iter().all(|(n, _)| !env.contains_key(n)) {
            return None;
        }
        let terms = a
            .terms()
            .iter()
            .map(|(n, k)| Expr::mul(vec![Expr::int(*k), env.get(n).cloned().unwrap_or(Expr::Sym(*n))]))
            .collect();
        Some(Expr::add(terms))
    };
    match e {
        Expr::Sym(n) => env.get(n).cloned().unwrap_or_else(|| e.clone()),
        Expr::Cos(a) => angle(a).map_or_else(|| e.clone(), |x| Expr::call(Func::Cos, vec![x])),
        Expr::Sin(a) => angle(a).map_or_else(|| e.clone(), |x| Expr::call(Func::Sin, vec![x])),
        Expr::Num(_) | Expr::Var(_) => e.clone(),
        Expr::Add(ts) => Expr::add(ts.iter().map(|t| subst(t, env)).collect()),
        Expr::Mul(fs) => Expr::mul(fs.iter().map(|f| subst(f, env)).collect()),
        Expr::Neg(x) => Expr::neg(subst(x, env)),
        Expr::Pow(b, k) => Expr::pow(subst(b, env), *k),
        Expr::Div(a, b) => Expr::div(subst(a, env), subst(b, env)),
        Expr::Call(f, args) => Expr::call(*f, args.iter().map(|a| subst(a, env)).collect()),
    }
}

/// The signs of branch `b` for `k` branching steps: digit `k-1-i` of `b` is step `i`'s sign (0 = +1, 1 = -1).
#[must_use]
pub(crate) fn signs_of(b: usize, k: usize) -> Vec<i64> {
    (0..k).map(|i| if (b >> (k - 1 - i)) & 1 == 1 { -1 } else { 1 }).collect()
}

/// Builds the program: outputs `q{b}_{j}` (branch `b` from 0, joint `j` from 1) and `valid{b}` (1 or 0), for
/// every branch. `check` lists `(closed form of a pose entry in the joints, the pose input)` pairs a branch must
/// also reproduce (for arms with fewer than six joints, whose pose has entries the joints cannot choose).
pub(crate) fn build(steps: &[Step], joints: &[Name], inputs: Vec<Name>, check: &[(Expr, Expr)]) -> (Program, usize) {
    let signs: Vec<Name> = steps.iter().filter_map(|s| s.sign).collect();
    let branches = 1usize << signs.len();
    let mut outputs = Vec::new();
    for b in 0..branches {
        let mut env: HashMap<Name, Expr> = HashMap::new();
        for (s, v) in signs.iter().zip(signs_of(b, signs.len())) {
            env.insert(*s, Expr::int(v));
        }
        let mut flags = Vec::new();
        for step in steps {
            for (n, e) in &step.eval.lets {
                let v = subst(e, &env);
                env.insert(*n, v);
            }
            flags.extend(step.eval.conditions.iter().map(|c| subst(c, &env)));
        }
        for (closed, input) in check {
            let error = Expr::call(Func::Abs, vec![Expr::sub(subst(closed, &env), input.clone())]);
            let allowed = Expr::mul(vec![check_tolerance(), Expr::add(vec![Expr::int(1), Expr::call(Func::Abs, vec![input.clone()])])]);
            flags.push(Expr::call(Func::Ge, vec![allowed, error]));
        }
        for (j, q) in joints.iter().enumerate() {
            outputs.push((format!("q{b}_{}", j + 1), env.get(q).cloned().unwrap_or(Expr::int(0))));
        }
        let valid = if flags.is_empty() { Expr::int(1) } else { Expr::mul(flags) };
        outputs.push((format!("valid{b}"), valid));
    }
    (Program::build(inputs, outputs), branches)
}

/// How closely a branch of an arm with fewer than six joints must reproduce the pose entries it cannot choose:
/// `1e-9 (1 + |entry|)`.
fn check_tolerance() -> Expr {
    Expr::Num(Q::new(1, 1_000_000_000))
}
