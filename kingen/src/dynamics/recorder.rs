//! Straight-line derivation in the canonical algebra: every intermediate quantity that is more than a single
//! atom is bound to a temporary, itself an atom of the algebra, so a recursive algorithm such as Newton–Euler
//! stays small (nothing is ever expanded) while each step is still simplified exactly (zeros, constants, `s^2 +
//! c^2 = 1` within a step). The bindings become a [`Program`]; substituting them back gives the exact expanded
//! closed form.
//!
//! Invariant, kept by [`Recorder::bind`]: binding `k` uses only temporaries `j < k`.

use super::vec3::{M3, V3};
use crate::sym::{Atom, Expr, Func, Mono, Name, OpCount, Poly, Program, TrigPoly, Q};
use std::collections::{BTreeSet, HashMap};

/// The name of temporary `k`: a kind of name of its own, apart from every symbol a robot file can hold.
fn temp_name(k: usize) -> Name {
    Name::temporary(k)
}

fn temp_index(n: Name) -> Option<usize> {
    n.temporary_index()
}

/// The bindings of one derivation.
#[derive(Clone, Debug, Default)]
pub(crate) struct Recorder {
    bindings: Vec<TrigPoly>,
    /// Each binding, normalised (first coefficient one), to its index and its first coefficient: proportional
    /// quantities share one temporary.
    table: HashMap<TrigPoly, (usize, Q)>,
}

/// True when a polynomial costs nothing to use again: zero, a constant, or a multiple of one atom.
fn trivial(p: &TrigPoly) -> bool {
    match p.poly().len() {
        0 => true,
        1 => p.poly().terms().next().is_some_and(|(m, _)| m.degree() <= 1),
        _ => false,
    }
}

impl Recorder {
    /// `p` itself when it is trivial, else a temporary `t` bound to `p`; a quantity proportional to one bound
    /// before is `k * t` of that one's temporary (bindings keep the scale first met, so that a use costs no
    /// multiplication by a constant unless it really is a multiple).
    pub(crate) fn bind(&mut self, p: TrigPoly) -> TrigPoly {
        let p = self.through_identities(p);
        if trivial(&p) {
            return p;
        }
        let lead = p.poly().terms().next().map(|(_, c)| c.clone()).expect("non-trivial is non-zero");
        let normal = p.scale(&(Q::one() / lead.clone()));
        let (k, bound_lead) = match self.table.get(&normal) {
            Some(found) => found.clone(),
            None => {
                self.bindings.push(p);
                self.table.insert(normal, (self.bindings.len() - 1, lead.clone()));
                (self.bindings.len() - 1, lead.clone())
            }
        };
        TrigPoly::sym(temp_name(k)).scale(&(lead / bound_lead))
    }

    /// `p` with an identity applied that the temporaries hide, each being an atom, until it applies no more (a
    /// turned pair may be one in turn): a pair turned by an angle keeps its length, so `a^2 + b^2` of temporaries
    /// bound to `x c + y s` and `y c - x s` (a velocity carried to the next frame) is `x^2 + y^2`. Exact; it
    /// saves the squares and sums of the turned pair where nothing else needs them.
    fn through_identities(&self, mut p: TrigPoly) -> TrigPoly {
        // small bindings only: the identities are between the velocities' components
        const SMALL: usize = 8;
        let small = |k: usize| self.bindings[k].poly().len() <= SMALL;
        let temp = |a: &Atom| match a {
            Atom::Sym(n) => temp_index(*n).filter(|k| small(*k)),
            _ => None,
        };
        for _ in 0..8 {
            let mut squared = BTreeSet::new();
            for (m, _) in p.poly().terms() {
                for (a, e) in m.pairs() {
                    if let (Some(k), 2) = (temp(a), e) {
                        squared.insert(k);
                    }
                }
            }
            let squared: Vec<usize> = squared.into_iter().collect();
            let turned = squared
                .iter()
                .enumerate()
                .find_map(|(i, &a)| squared[i + 1..].iter().find_map(|&b| self.turned_pair(&p, a, b)));
            match turned.or_else(|| self.written_out(&p)) {
                Some(q) => p = q,
                None => break,
            }
        }
        p
    }

    /// `p` with a temporary written out where that cancels terms: `k t4 - k t3` of `t4 = t3 + x` is `k x`. The
    /// temporaries are atoms, so the sum cannot see that its two terms differ by little; `None` when none
    /// cancels.
    fn written_out(&self, p: &TrigPoly) -> Option<TrigPoly> {
        // a binding of two or three terms, read linearly: what can cancel against another term of `p`
        const SHORT: usize = 3;
        let mut temps: BTreeSet<usize> = BTreeSet::new();
        for (m, _) in p.poly().terms() {
            for (a, e) in m.pairs() {
                if let (Atom::Sym(n), 1) = (a, e) {
                    temps.extend(temp_index(*n).filter(|k| (2..=SHORT).contains(&self.bindings[*k].poly().len())));
                }
            }
        }
        // a term of the binding, times the rest of a term that reads it, is a term of `p` already
        let meets = |k: usize| {
            let t = Atom::Sym(temp_name(k));
            let unit = Mono::atom(t);
            p.poly()
                .terms()
                .filter(|(m, _)| m.exponent(&t) == 1)
                .filter_map(|(m, _)| m.div(&unit))
                .any(|rest| self.bindings[k].poly().terms().any(|(b, _)| !p.poly().coeff(&rest.mul(b)).is_zero()))
        };
        temps.into_iter().filter(|&k| meets(k)).find_map(|k| {
            let binding = &self.bindings[k];
            let q = p.substitute(&|n| (temp_index(n) == Some(k)).then(|| binding.clone()), &|_| None);
            (q.poly().len() < p.poly().len()).then_some(q)
        })
    }

    /// `p` with each `m (a^2 + b^2)` written `m (x^2 + y^2)`, when temporaries `a` and `b` are a turned pair of
    /// `x` and `y` (their squares sum to two squares of atoms); `None` when there is none.
    fn turned_pair(&self, p: &TrigPoly, a: usize, b: usize) -> Option<TrigPoly> {
        let sum = &self.bindings[a].pow(2) + &self.bindings[b].pow(2);
        let squares = sum.poly().len() <= 2 && sum.poly().terms().all(|(m, _)| matches!(m.pairs(), [(_, 2)]));
        if !squares {
            return None;
        }
        let (ta, tb) = (Atom::Sym(temp_name(a)), Atom::Sym(temp_name(b)));
        let (a2, b2) = (Mono::from_pairs(vec![(ta, 2)]), Mono::from_pairs(vec![(tb, 2)]));
        let mut out = p.poly().clone();
        let mut hit = false;
        for (m, c) in p.poly().terms() {
            if m.exponent(&ta) != 2 || m.exponent(&tb) != 0 {
                continue;
            }
            let rest = m.div(&a2).expect("a^2 divides m");
            let twin = rest.mul(&b2);
            if p.poly().coeff(&twin) == *c {
                out.add_term(-c.clone(), m.clone());
                out.add_term(-c.clone(), twin);
                out.add_scaled(c, &rest, sum.poly());
                hit = true;
            }
        }
        hit.then(|| TrigPoly::reduce(out))
    }

    /// Binds each component.
    pub(crate) fn bind3(&mut self, v: V3) -> V3 {
        let [x, y, z] = v;
        [self.bind(x), self.bind(y), self.bind(z)]
    }

    /// Binds each entry.
    pub(crate) fn bind_matrix(&mut self, m: M3) -> M3 {
        m.map(|row| self.bind3(row))
    }

    /// The time derivatives of `outputs` along the rates `(variable, its rate)`: `dp/dt = sum_k dp/dq_k qd_k`
    /// through every temporary, each temporary's derivative bound in turn (in binding order, so a derivative uses
    /// only derivatives bound before it), which keeps the cost linear in the bindings.
    pub(crate) fn time_derivatives(&mut self, outputs: &[TrigPoly], rates: &[(Name, TrigPoly)]) -> Vec<TrigPoly> {
        let needed = self.needed(outputs);
        let derivative = |p: &TrigPoly, dots: &[TrigPoly]| -> TrigPoly {
            let mut acc = TrigPoly::zero();
            for (q, qd) in rates {
                acc = &acc + &(&p.diff(*q) * qd);
            }
            for k in temps_of(p) {
                acc = &acc + &(&p.diff(temp_name(k)) * &dots[k]);
            }
            acc
        };
        let mut dots: Vec<TrigPoly> = vec![TrigPoly::zero(); self.bindings.len()];
        for j in 0..dots.len() {
            if needed[j] {
                let dot = derivative(&self.bindings[j], &dots);
                dots[j] = self.bind(dot);
            }
        }
        outputs.iter().map(|p| derivative(p, &dots)).collect()
    }

    /// The number of bindings.
    pub(crate) fn len(&self) -> usize {
        self.bindings.len()
    }

    /// The exact closed forms of `outputs`: every temporary substituted back, in order.
    pub(crate) fn expand(&self, outputs: &[TrigPoly]) -> Vec<TrigPoly> {
        let needed = self.needed(outputs);
        let mut expanded: Vec<Option<TrigPoly>> = vec![None; self.bindings.len()];
        for k in 0..self.bindings.len() {
            if needed[k] {
                let e = substitute(&self.bindings[k], &expanded);
                expanded[k] = Some(e);
            }
        }
        outputs.iter().map(|p| substitute(p, &expanded)).collect()
    }

    /// The closed forms of `outputs` that stay within `max_terms` terms: as [`Recorder::expand`], but a binding
    /// whose expansion grows past `max_terms` (or whose substitution passes eight times that in an intermediate
    /// product) is abandoned, and so is every output that uses it (`None`). The cost stays bounded by the limit,
    /// whatever the size of the full expansion; an output that would cancel back to a small form through an
    /// abandoned binding is reported as too large too.
    pub(crate) fn expand_within(&self, outputs: &[TrigPoly], max_terms: usize) -> Vec<Option<TrigPoly>> {
        let needed = self.needed(outputs);
        let limit = crate::sym::budget::Budget {
            max_terms: max_terms.saturating_mul(8),
            max_work: (max_terms as u64).saturating_mul(max_terms as u64).saturating_mul(64),
        };
        let expanded_within = |p: &TrigPoly, expanded: &[Option<TrigPoly>]| -> Option<TrigPoly> {
            let temps = temps_of(p);
            if temps.iter().any(|k| expanded[*k].is_none()) {
                return None;
            }
            let e = crate::sym::budget::within(limit, || substitute(p, expanded)).ok()?;
            (e.poly().len() <= max_terms).then_some(e)
        };
        let mut expanded: Vec<Option<TrigPoly>> = vec![None; self.bindings.len()];
        for k in 0..self.bindings.len() {
            if needed[k] {
                expanded[k] = expanded_within(&self.bindings[k], &expanded);
            }
        }
        outputs.iter().map(|p| expanded_within(p, &expanded)).collect()
    }

    /// Which bindings the outputs use, directly or through other bindings.
    fn needed(&self, outputs: &[TrigPoly]) -> Vec<bool> {
        let mut needed = vec![false; self.bindings.len()];
        let mut stack: Vec<usize> = outputs.iter().flat_map(temps_of).collect();
        while let Some(k) = stack.pop() {
            if !needed[k] {
                needed[k] = true;
                stack.extend(temps_of(&self.bindings[k]));
            }
        }
        needed
    }

    /// The straight-line program computing `outputs` from `inputs` (the parameters are free symbols): one
    /// `cos`/`sin` binding per angle used, then the temporaries, each factored; temporaries used once are
    /// inlined and unused ones dropped.
    pub(crate) fn program(&self, inputs: Vec<Name>, outputs: &[(String, TrigPoly)]) -> Program {
        let outputs: Vec<(String, TrigPoly)> =
            outputs.iter().map(|(n, p)| (n.clone(), self.through_identities(p.clone()))).collect();
        let polys: Vec<TrigPoly> = outputs.iter().map(|(_, p)| p.clone()).collect();
        let needed = self.needed(&polys);
        // slots: trig calls first, then the needed temporaries in order
        let mut angles: BTreeSet<(Name, bool)> = BTreeSet::new();
        for p in self.bindings.iter().zip(&needed).filter(|(_, n)| **n).map(|(p, _)| p).chain(&polys) {
            for a in p.poly().atoms() {
                match a {
                    Atom::Cos(n) => {
                        angles.insert((n, false));
                    }
                    Atom::Sin(n) => {
                        angles.insert((n, true));
                    }
                    Atom::Sym(_) => {}
                }
            }
        }
        let mut angles: Vec<(Name, bool)> = angles.into_iter().collect();
        angles.sort_by(|a, b| a.0.natural_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut slot_of_angle: HashMap<(Name, bool), usize> = HashMap::new();
        let mut slots: Vec<Expr> = Vec::new();
        for (n, sin) in &angles {
            slot_of_angle.insert((*n, *sin), slots.len());
            let f = if *sin { Func::Sin } else { Func::Cos };
            slots.push(Expr::call(f, vec![Expr::Sym(*n)]));
        }
        let first_temp = slots.len();
        let mut slot_of_temp: Vec<usize> = vec![usize::MAX; self.bindings.len()];
        let leaf = |a: &Atom, slot_of_temp: &[usize]| -> Expr {
            match *a {
                Atom::Sym(n) => temp_index(n).map_or(Expr::Sym(n), |k| Expr::Var(slot_of_temp[k])),
                Atom::Cos(n) => Expr::Var(slot_of_angle[&(n, false)]),
                Atom::Sin(n) => Expr::Var(slot_of_angle[&(n, true)]),
            }
        };
        for (k, p) in self.bindings.iter().enumerate() {
            if needed[k] {
                let e = horner(p.poly(), &|a| leaf(a, &slot_of_temp));
                slot_of_temp[k] = slots.len();
                slots.push(e);
            }
        }
        let outs: Vec<(String, Expr)> =
            outputs.iter().map(|(name, p)| (name.clone(), horner(p.poly(), &|a| leaf(a, &slot_of_temp)))).collect();
        inline_and_number(inputs, slots, first_temp, outs).shared()
    }
}

fn temps_of(p: &TrigPoly) -> Vec<usize> {
    p.poly()
        .atoms()
        .into_iter()
        .filter_map(|a| match a {
            Atom::Sym(n) => temp_index(n),
            _ => None,
        })
        .collect()
}

fn substitute(p: &TrigPoly, expanded: &[Option<TrigPoly>]) -> TrigPoly {
    if temps_of(p).is_empty() {
        return p.clone();
    }
    p.substitute(
        &|n| temp_index(n).map(|k| expanded[k].clone().expect("a binding uses only earlier, expanded ones")),
        &|_| None,
    )
}

fn monomial(c: &Q, m: &Mono<Atom>, leaf: &dyn Fn(&Atom) -> Expr) -> Expr {
    let mut factors = vec![Expr::Num(c.clone())];
    factors.extend(m.pairs().iter().map(|(a, e)| Expr::pow(leaf(a), *e as i32)));
    Expr::mul(factors)
}

fn cost(e: &Expr) -> usize {
    OpCount::of(e).operations()
}

/// A cheap form of a small polynomial for a program: greedy multivariate Horner (pull out the atom most terms
/// share, then a coefficient all terms share), kept only where it saves operations. Unlike the presentation's
/// [`crate::sym::factor`] it never pulls out a rational content (`(1/455)*(455*x - 12*y)`), which reads well
/// but costs a multiplication.
fn horner(p: &Poly<Atom>, leaf: &dyn Fn(&Atom) -> Expr) -> Expr {
    let flat = || Expr::add(p.terms().map(|(m, c)| monomial(c, m, leaf)).collect());
    if p.len() <= 1 {
        return flat();
    }
    let mut counts: HashMap<Atom, usize> = HashMap::new();
    for (m, _) in p.terms() {
        for (a, _) in m.pairs() {
            *counts.entry(*a).or_default() += 1;
        }
    }
    let best = counts.into_iter().filter(|(_, k)| *k >= 2).max_by(|x, y| x.1.cmp(&y.1).then(y.0.cmp(&x.0)));
    let factored = if let Some((x, _)) = best {
        let unit = Mono::atom(x);
        let (mut with, mut without) = (Poly::zero(), Poly::zero());
        for (m, c) in p.terms() {
            match m.div(&unit) {
                Some(q) => with.add_term(c.clone(), q),
                None => without.add_term(c.clone(), m.clone()),
            }
        }
        Expr::add(vec![Expr::mul(vec![leaf(&x), horner(&with, leaf)]), horner(&without, leaf)])
    } else {
        // no shared atom: a coefficient shared by every term (up to sign) is multiplied once
        let first = p.terms().next().map(|(_, c)| c.abs()).expect("two terms or more");
        if first.is_one() || p.terms().any(|(_, c)| c.abs() != first) {
            return flat();
        }
        Expr::mul(vec![Expr::Num(first.clone()), horner(&p.scale(&(Q::one() / first)), leaf)])
    };
    let plain = flat();
    if cost(&factored) < cost(&plain) {
        factored
    } else {
        plain
    }
}

fn direct_vars(e: &Expr, out: &mut Vec<usize>) {
    e.visit(&mut |x| {
        if let Expr::Var(i) = x {
            out.push(*i);
        }
    });
}

/// Numbers the slots as program bindings: a temporary (slot `>= first_temp`) used exactly once is inlined into
/// its user, a slot nothing uses is dropped; `sin`/`cos` calls always stay bindings (an emitter pairs them).
fn inline_and_number(inputs: Vec<Name>, slots: Vec<Expr>, first_temp: usize, outputs: Vec<(String, Expr)>) -> Program {
    let mut uses = vec![0usize; slots.len()];
    let mut vars = Vec::new();
    for e in slots.iter().chain(outputs.iter().map(|(_, e)| e)) {
        vars.clear();
        direct_vars(e, &mut vars);
        for &v in &vars {
            uses[v] += 1;
        }
    }
    // Walk backwards so that a slot's uses are known to be final: a slot inlined into an unused slot is unused.
    let mut live = vec![false; slots.len()];
    for (_, e) in &outputs {
        vars.clear();
        direct_vars(e, &mut vars);
        vars.iter().for_each(|&v| live[v] = true);
    }
    for i in (0..slots.len()).rev() {
        if live[i] {
            vars.clear();
            direct_vars(&slots[i], &mut vars);
            vars.iter().for_each(|&v| live[v] = true);
        }
    }
    let mut resolved: Vec<Expr> = Vec::with_capacity(slots.len());
    let mut lets = Vec::new();
    for (i, e) in slots.iter().enumerate() {
        let body = distribute(&e.map_vars(&|i| resolved[i].clone()));
        if !live[i] {
            resolved.push(Expr::int(0)); // never read
        } else if i >= first_temp && uses[i] == 1 {
            resolved.push(body);
        } else {
            lets.push(body);
            resolved.push(Expr::Var(lets.len() - 1));
        }
    }
    let outputs = outputs
        .into_iter()
        .map(|(name, e)| crate::sym::Output { name, expr: distribute(&e.map_vars(&|i| resolved[i].clone())) })
        .collect();
    Program { inputs, lets, outputs }
}

/// `k*(a + b) -> k*a + k*b` wherever that is cheaper: an inlined temporary brings its scale factor with it
/// (temporaries are bound with a leading coefficient of one), which its terms' own coefficients can absorb.
fn distribute(e: &Expr) -> Expr {
    match e {
        Expr::Add(xs) => Expr::add(xs.iter().map(distribute).collect()),
        Expr::Mul(xs) => {
            let xs: Vec<Expr> = xs.iter().map(distribute).collect();
            if let [Expr::Num(k), Expr::Add(ts)] = xs.as_slice() {
                let spread = Expr::add(ts.iter().map(|t| Expr::mul(vec![Expr::Num(k.clone()), t.clone()])).collect());
                let kept = Expr::mul(xs.clone());
                return if cost(&spread) < cost(&kept) { spread } else { kept };
            }
            Expr::mul(xs)
        }
        Expr::Neg(x) => Expr::neg(distribute(x)),
        Expr::Call(g, xs) => Expr::Call(*g, xs.iter().map(distribute).collect()),
        Expr::Pow(x, k) => Expr::pow(distribute(x), *k),
        Expr::Div(a, b) => Expr::Div(Box::new(distribute(a)), Box::new(distribute(b))),
        leaf => leaf.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;

    fn poly(s: &str) -> TrigPoly {
        parse(s).unwrap().to_trig().unwrap()
    }

    #[test]
    fn equal_quantities_share_one_temporary_and_expand_back() {
        let mut rec = Recorder::default();
        let a = rec.bind(poly("x*c1 + y*s1"));
        let b = rec.bind(poly("3*x*c1 + 3*y*s1"));
        assert_eq!(b, a.scale(&Q::from(3)), "a multiple reuses the binding");
        assert_eq!(rec.bind(poly("2*x")), poly("2*x"), "a multiple of an atom is not bound");
        let c = rec.bind(&a * &a - poly("x^2"));
        assert_eq!(rec.len(), 2);
        let expanded = rec.expand(std::slice::from_ref(&c));
        assert_eq!(expanded[0], &poly("(x*c1 + y*s1)^2") - &poly("x^2"));
        let program = rec.program(vec![Name::joint(1)], &[("out".into(), c)]);
        let values = |n: Name| match n.as_str() {
            "q1" => Some(0.4),
            "x" => Some(1.5),
            "y" => Some(-0.7),
            _ => None,
        };
        let want = expanded[0].eval(&values).unwrap();
        assert!((program.eval(&values).unwrap()[0] - want).abs() < 1e-14);
        // the temporary used once is inlined: only cos q1, sin q1 remain as bindings
        assert_eq!(program.lets.len(), 2, "{program:?}");
    }

    #[test]
    fn a_turned_pair_keeps_its_length() {
        // a = x c1 + y s1 and b = y c1 - x s1, as a velocity carried to the next frame: a^2 + b^2 = x^2 + y^2
        let mut rec = Recorder::default();
        let a = rec.bind(poly("x*c1 + y*s1"));
        let b = rec.bind(poly("y*c1 - x*s1"));
        let length = rec.bind(&(&(&a * &a) + &(&b * &b)) * &poly("z"));
        assert_eq!(length, rec.bind(poly("x^2*z + y^2*z")), "{length:?}");
        // and the closed forms are unchanged
        let expanded = rec.expand(std::slice::from_ref(&length));
        assert_eq!(expanded[0], poly("(x^2 + y^2)*z"));
        // a pair that is not turned is left alone
        let c = rec.bind(poly("x*c1 + y*s2"));
        let d = rec.bind(poly("y*c1 - x*s2"));
        let sum = &(&c * &c) + &(&d * &d);
        assert_eq!(rec.through_identities(sum.clone()), sum);
    }

    #[test]
    fn a_temporary_is_written_out_where_its_terms_cancel() {
        // t1 = t0 + z s2 (an angular acceleration's component and its sum with a term): 3 t0 - 3 t1 is -3 z s2
        let mut rec = Recorder::default();
        let t0 = rec.bind(poly("x*c1 + y*s1"));
        let t1 = rec.bind(&t0 + &poly("z*s2"));
        assert_eq!(rec.len(), 2, "a sum that cancels nothing is bound as it is");
        let difference = &(&t0 - &t1).scale(&Q::from(3)) + &poly("w");
        let bound = rec.bind(difference.clone());
        assert_eq!(bound, rec.bind(poly("w - 3*z*s2")));
        assert_eq!(rec.expand(std::slice::from_ref(&bound)), rec.expand(&[difference]));
    }

    #[test]
    fn a_bounded_expansion_gives_the_small_outputs_and_abandons_the_large() {
        let mut rec = Recorder::default();
        let sum = rec.bind(poly("x*c1 + y*s1 + z*c2 + w*s2"));
        let small = rec.bind(&sum + &poly("u"));
        let large = rec.bind(&(&sum * &sum) * &sum);
        let outputs = [small.clone(), large.clone(), &small * &poly("v")];
        let full = rec.expand(&outputs);
        assert!(full[1].poly().len() > 10, "{} terms", full[1].poly().len());
        let bounded = rec.expand_within(&outputs, 10);
        assert_eq!(bounded[0].as_ref(), Some(&full[0]));
        assert_eq!(bounded[1], None, "the cube has more than 10 terms");
        assert_eq!(bounded[2].as_ref(), Some(&full[2]));
        // with room for everything it is the full expansion
        let roomy: Vec<TrigPoly> = rec.expand_within(&outputs, 10_000).into_iter().map(Option::unwrap).collect();
        assert_eq!(roomy, full);
    }
}
