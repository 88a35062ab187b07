//! Presentation: from the canonical (expanded) form to the compact form a textbook prints.
//!
//! Two passes, each an exact identity:
//! - [`compact`]: angle-sum compaction, `c2 c3 - s2 s3 -> c23`, `s23 c4 + c23 s4 -> s234`, and differences
//!   `c2 c3 + s2 s3 -> cos(q2 - q3)`, applied until no pair of terms matches;
//! - [`factor`]: a multivariate Horner scheme that pulls out the atom shared by most terms, trying the few most
//!   shared atoms at each level and keeping the form with the fewest operations.

use super::{Angle, Atom, Expr, Mono, Name, OpCount, Poly, TrigPoly, Q};
use std::cmp::Ordering;
use std::collections::HashMap;

/// The most terms a form over cumulative angles is expanded to before it is presented (see [`present`]): every
/// built-in arm is below it (13 at most, and presenting its cumulative form directly gives the same text for
/// every FK and Jacobian entry of them); a run of seven planar joints (`p_x`: 127 terms) is above. Low, because
/// compaction costs far more than it gains beyond it.
const EXPAND_TO_PRESENT: u64 = 64;

/// An atom of the presentation layer: a symbol, or `cos`/`sin` of an angle combination.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum DAtom {
    /// A symbol.
    Sym(Name),
    /// `cos` of an angle combination.
    Cos(Angle),
    /// `sin` of an angle combination.
    Sin(Angle),
}

impl DAtom {
    fn angle(&self) -> Option<&Angle> {
        match self {
            DAtom::Sym(_) => None,
            DAtom::Cos(a) | DAtom::Sin(a) => Some(a),
        }
    }
    fn to_expr(&self) -> Expr {
        match self {
            DAtom::Sym(n) => Expr::Sym(*n),
            DAtom::Cos(a) => Expr::Cos(a.clone()),
            DAtom::Sin(a) => Expr::Sin(a.clone()),
        }
    }
}

impl Ord for DAtom {
    /// Reading order: parameters before trig, `q2` before `q10`, by angle, `c` before `s` of the same angle.
    fn cmp(&self, other: &DAtom) -> Ordering {
        match (self, other) {
            (DAtom::Sym(a), DAtom::Sym(b)) => a.natural_cmp(b),
            (DAtom::Sym(_), _) => Ordering::Less,
            (_, DAtom::Sym(_)) => Ordering::Greater,
            (x, y) => {
                let rank = |d: &DAtom| u8::from(matches!(d, DAtom::Sin(_)));
                let (ax, ay) = (x.angle().expect("trig"), y.angle().expect("trig"));
                ax.natural_cmp(ay).then(rank(x).cmp(&rank(y)))
            }
        }
    }
}
impl PartialOrd for DAtom {
    fn partial_cmp(&self, other: &DAtom) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// A polynomial of the presentation layer.
pub type DPoly = Poly<DAtom>;

/// The canonical form as a presentation polynomial (no compaction yet).
#[must_use]
pub fn to_display(p: &TrigPoly) -> DPoly {
    let mut out = DPoly::zero();
    for (m, c) in p.poly().terms() {
        let pairs = m
            .pairs()
            .iter()
            .map(|(a, e)| {
                // a cumulative angle is the sum of its joints' angles: `c123`
                let angle = |n: Name| match n.angle_run() {
                    Some((i, k)) => Angle::from_terms((i..=k).map(|j| (Name::joint(j), 1)).collect()),
                    None => Angle::single(n),
                };
                let d = match a {
                    Atom::Sym(n) => DAtom::Sym(*n),
                    Atom::Cos(n) => DAtom::Cos(angle(*n)),
                    Atom::Sin(n) => DAtom::Sin(angle(*n)),
                };
                (d, *e)
            })
            .collect();
        out.add_term(c.clone(), Mono::from_pairs(pairs));
    }
    out
}

/// Angle-sum compaction until no pair of terms matches. Each step replaces two terms `k R X(A) Y(B)` and
/// `±k R X'(A) Y'(B)` by one `k R Z(A ± B)`, so the number of terms strictly falls and the loop ends.
///
/// Each step merges the first term (in the polynomial's order) that has a partner. Rather than rescanning from
/// the start after every merge, the next scan starts at the first term that may have gained a partner: the
/// current one, a term whose coefficient changed, or a term whose partner that term could be. Every term before
/// it had no partner when it was last looked at, and nothing it depends on has changed since, so the result is
/// the rescan's, without re-reading the terms that cannot merge.
#[must_use]
pub fn compact(p: &DPoly) -> DPoly {
    let mut p = p.clone();
    let mut from: Option<Mono<DAtom>> = None;
    loop {
        let found = {
            let mut terms: Box<dyn Iterator<Item = (&Mono<DAtom>, &Q)>> = match &from {
                Some(m) => Box::new(p.terms_from(m)),
                None => Box::new(p.terms()),
            };
            terms.find_map(|(m, k)| partner_of(&p, m, k))
        };
        let Some((remove, add)) = found else { break };
        let mut start = remove[0].0.clone();
        let mut changed = Vec::with_capacity(3);
        for (m, c) in remove {
            p.add_term(-c, m.clone());
            changed.push(m);
        }
        p.add_term(add.1, add.0.clone());
        changed.push(add.0);
        // nothing can start before the first term: then the partners need not be looked for (the usual case)
        let first = p.terms().next().map(|(m, _)| m.clone());
        for c in changed {
            if first.as_ref().is_some_and(|f| *f >= start) {
                break;
            }
            for o in possible_partners(&c).into_iter().chain(std::iter::once(c)) {
                if o < start && !p.coeff(&o).is_zero() {
                    start = o;
                }
            }
        }
        from = Some(start);
    }
    p
}

type Term = (Mono<DAtom>, Q);

/// The terms whose partner `m` could be: for each pair of its trig atoms of disjoint angles, `m` with both
/// swapped between `cos` and `sin` (the partner relation is that swap).
fn possible_partners(m: &Mono<DAtom>) -> Vec<Mono<DAtom>> {
    let trig: Vec<&DAtom> = m.pairs().iter().filter(|(a, _)| a.angle().is_some()).map(|(a, _)| a).collect();
    let swap = |a: &DAtom| match a {
        DAtom::Cos(x) => DAtom::Sin(x.clone()),
        DAtom::Sin(x) => DAtom::Cos(x.clone()),
        other => other.clone(),
    };
    let mut out = Vec::new();
    for (i, x) in trig.iter().enumerate() {
        for y in &trig[i + 1..] {
            let (a, b) = (x.angle().expect("trig"), y.angle().expect("trig"));
            if !a.disjoint(b) {
                continue;
            }
            let Some(rest) = m.div(&Mono::from_pairs(vec![((*x).clone(), 1), ((*y).clone(), 1)])) else { continue };
            out.push(rest.mul(&Mono::from_pairs(vec![(swap(x), 1), (swap(y), 1)])));
        }
    }
    out
}

/// The first merge the term `k m` takes part in as the first of its pair: the two terms it removes and the one
/// it adds.
fn partner_of(p: &DPoly, m: &Mono<DAtom>, k: &Q) -> Option<([Term; 2], Term)> {
    let trig: Vec<&DAtom> = m.pairs().iter().filter(|(a, _)| a.angle().is_some()).map(|(a, _)| a).collect();
    for (i, x) in trig.iter().enumerate() {
        for y in &trig[i + 1..] {
            let (a, b) = (x.angle().expect("trig"), y.angle().expect("trig"));
            if !a.disjoint(b) {
                continue;
            }
            // (partner atoms, sign of partner's coefficient for a sum, result for sum, result for difference)
            let (px, py) = match (x, y) {
                (DAtom::Cos(_), DAtom::Cos(_)) => (DAtom::Sin(a.clone()), DAtom::Sin(b.clone())),
                (DAtom::Sin(_), DAtom::Cos(_)) => (DAtom::Cos(a.clone()), DAtom::Sin(b.clone())),
                (DAtom::Cos(_), DAtom::Sin(_)) => (DAtom::Sin(a.clone()), DAtom::Cos(b.clone())),
                _ => continue,
            };
            let rest = m.div(&Mono::from_pairs(vec![((*x).clone(), 1), ((*y).clone(), 1)])).expect("divides");
            let partner = rest.mul(&Mono::from_pairs(vec![(px, 1), (py, 1)]));
            let kp = p.coeff(&partner);
            if kp.is_zero() {
                continue;
            }
            let same = kp == *k;
            if !same && kp != -k.clone() {
                continue;
            }
            let sum = a.plus(b, 1);
            let diff = a.plus(b, -1);
            // cos A cos B ∓ sin A sin B = cos(A ± B); sin A cos B ± cos A sin B = sin(A ± B)
            let (atom, sign) = match (x, y, same) {
                (DAtom::Cos(_), _, false) if matches!(y, DAtom::Cos(_)) => (DAtom::Cos(sum), Q::one()),
                (DAtom::Cos(_), DAtom::Cos(_), true) => normalise_cos(diff),
                (DAtom::Sin(_), DAtom::Cos(_), true) => (DAtom::Sin(sum), Q::one()),
                (DAtom::Sin(_), DAtom::Cos(_), false) => normalise_sin(diff),
                (DAtom::Cos(_), DAtom::Sin(_), true) => (DAtom::Sin(sum), Q::one()),
                (DAtom::Cos(_), DAtom::Sin(_), false) => normalise_sin(b.plus(a, -1)),
                _ => continue,
            };
            let new = rest.mul(&Mono::atom(atom));
            return Some(([(m.clone(), k.clone()), (partner, kp)], (new, k * &sign)));
        }
    }
    None
}

fn normalise_cos(a: Angle) -> (DAtom, Q) {
    if a.is_negative() {
        (DAtom::Cos(a.negated()), Q::one())
    } else {
        (DAtom::Cos(a), Q::one())
    }
}
fn normalise_sin(a: Angle) -> (DAtom, Q) {
    if a.is_negative() {
        (DAtom::Sin(a.negated()), -Q::one())
    } else {
        (DAtom::Sin(a), Q::one())
    }
}

/// The cost that factoring minimises: arithmetic operations plus lone negations.
#[must_use]
pub fn cost(e: &Expr) -> usize {
    OpCount::of(e).operations()
}

/// Factors a presentation polynomial into a compact expression (multivariate Horner with a small search).
#[must_use]
pub fn factor(p: &DPoly) -> Expr {
    let mut memo = HashMap::new();
    group_shared_sums(factor_rec(p, &mut memo))
}

/// Terms of a sum that carry the same sum as a factor are taken together, when that costs fewer operations:
/// `wx*c1*(a2 + a3*c3) + wy*s1*(a2 + a3*c3) + wz*d4 -> (wx*c1 + wy*s1)*(a2 + a3*c3) + wz*d4` (the Horner
/// search factors one atom at a time and does not see a shared sum).
fn group_shared_sums(e: Expr) -> Expr {
    match e {
        Expr::Add(ts) => {
            let mut ts: Vec<Expr> = ts.into_iter().map(group_shared_sums).collect();
            loop {
                // (the sum factor, the terms' indices, their cofactors)
                let mut best: Option<(Expr, Vec<usize>, Vec<Expr>)> = None;
                let mut seen: Vec<&Expr> = Vec::new();
                for t in &ts {
                    for f in sum_factors(t) {
                        if seen.contains(&f) {
                            continue;
                        }
                        seen.push(f);
                        let (idx, cof): (Vec<usize>, Vec<Expr>) =
                            ts.iter().enumerate().filter_map(|(i, u)| cofactor(u, f).map(|c| (i, c))).unzip();
                        if idx.len() >= 2 && best.as_ref().is_none_or(|(_, b, _)| idx.len() > b.len()) {
                            best = Some((f.clone(), idx, cof));
                        }
                    }
                }
                let Some((f, idx, cof)) = best else { break };
                let grouped = Expr::mul(vec![positive_first(Expr::add(cof)), f]);
                let mut next: Vec<Expr> =
                    ts.iter().enumerate().filter(|(i, _)| !idx.contains(i)).map(|(_, t)| t.clone()).collect();
                next.push(grouped);
                if cost(&Expr::Add(next.clone())) >= cost(&Expr::Add(ts.clone())) {
                    break;
                }
                ts = next;
            }
            positive_first(Expr::add(ts))
        }
        Expr::Mul(fs) => Expr::mul(fs.into_iter().map(group_shared_sums).collect()),
        Expr::Neg(x) => Expr::neg(group_shared_sums(*x)),
        e => e,
    }
}

/// The sums that are factors of a term (`a*(b + c)*d`, or its negation).
fn sum_factors(t: &Expr) -> Vec<&Expr> {
    match t {
        Expr::Neg(x) => sum_factors(x),
        Expr::Mul(fs) => fs.iter().filter(|f| matches!(f, Expr::Add(_))).collect(),
        _ => Vec::new(),
    }
}

/// `t / f` when the sum `f` is a factor of the term `t` (its sign kept).
fn cofactor(t: &Expr, f: &Expr) -> Option<Expr> {
    match t {
        Expr::Neg(x) => cofactor(x, f).map(Expr::neg),
        Expr::Mul(fs) => {
            let i = fs.iter().position(|g| g == f)?;
            let rest: Vec<Expr> = fs.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, g)| g.clone()).collect();
            Some(Expr::mul(rest))
        }
        _ => None,
    }
}

fn monomial(c: &Q, m: &Mono<DAtom>) -> Expr {
    let mut fs = vec![Expr::Num(c.clone())];
    for (a, e) in m.pairs() {
        fs.push(Expr::pow(a.to_expr(), *e as i32));
    }
    Expr::mul(fs)
}

fn factor_rec(p: &DPoly, memo: &mut HashMap<DPoly, Expr>) -> Expr {
    if let Some(e) = memo.get(p) {
        return e.clone();
    }
    let result = factor_uncached(p, memo);
    memo.insert(p.clone(), result.clone());
    result
}

fn factor_uncached(p: &DPoly, memo: &mut HashMap<DPoly, Expr>) -> Expr {
    match p.len() {
        0 => return Expr::int(0),
        1 => {
            let (m, c) = p.terms().next().expect("one term");
            return monomial(c, m);
        }
        _ => {}
    }
    let (mut g, mg) = p.content();
    // a decimal scale like 1/31250000 or 3/2000000000 (from measured lengths and masses) stays inside:
    // 0.4318*c2 + 0.0203*c23 reads as measured, 0.0000000015*(288096*c5 + 92321111) does not; it comes out
    // only when it is every term's whole coefficient, 0.00004*(c23*c5 - s23*c4*s5)
    if is_decimal_scale(&g) && !p.terms().all(|(_, c)| c.abs() == g) {
        g = Q::one();
    }
    if p.terms().all(|(_, c)| c.is_negative()) {
        g = -g;
    }
    if !g.is_one() || !mg.is_one() {
        let inner = factor_rec(&p.div_term(&g, &mg), memo);
        return Expr::mul(vec![monomial(&g, &mg), inner]);
    }
    let mut counts: HashMap<&DAtom, usize> = HashMap::new();
    for (m, _) in p.terms() {
        for (a, _) in m.pairs() {
            *counts.entry(a).or_default() += 1;
        }
    }
    let mut candidates: Vec<(&DAtom, usize)> = counts.into_iter().filter(|(_, n)| *n >= 2).collect();
    candidates.sort_by(|(a, n), (b, k)| k.cmp(n).then_with(|| a.cmp(b)));
    let width = match p.len() {
        0..=16 => 3,
        17..=48 => 2,
        _ => 1,
    };
    let mut best: Option<(usize, Expr)> = None;
    for (x, _) in candidates.into_iter().take(width) {
        let unit = Mono::atom(x.clone());
        let (mut with, mut without) = (DPoly::zero(), DPoly::zero());
        for (m, c) in p.terms() {
            match m.div(&unit) {
                Some(q) => with.add_term(c.clone(), q),
                None => without.add_term(c.clone(), m.clone()),
            }
        }
        let e = positive_first(Expr::add(vec![
            Expr::mul(vec![x.to_expr(), factor_rec(&with, memo)]),
            factor_rec(&without, memo),
        ]));
        let c = cost(&e);
        if best.as_ref().is_none_or(|(b, _)| c < *b) {
            best = Some((c, e));
        }
    }
    best.map_or_else(|| positive_first(Expr::add(p.terms().map(|(m, c)| monomial(c, m)).collect())), |(_, e)| e)
}

/// A fraction that prints as a decimal (a denominator beyond 8 with no prime factor but 2 and 5).
fn is_decimal_scale(g: &Q) -> bool {
    use num_traits::{One, Zero};
    let mut d = g.parts().1;
    if g.is_integer() || d <= num_bigint::BigInt::from(8) {
        return false;
    }
    for p in [2u32, 5] {
        let p = num_bigint::BigInt::from(p);
        while (&d % &p).is_zero() {
            d /= &p;
        }
    }
    d.is_one()
}

/// Moves the first positive term of a sum to the front (`-a + b -> b - a`), as a textbook writes it.
/// A negated sum inside a sum is spread out (`a - (b + c) -> a - b - c`).
fn positive_first(e: Expr) -> Expr {
    match e {
        Expr::Add(terms) => {
            let mut ts = Vec::with_capacity(terms.len());
            for t in terms {
                match t {
                    Expr::Neg(inner) if matches!(*inner, Expr::Add(_)) => {
                        let Expr::Add(inner) = *inner else { unreachable!() };
                        ts.extend(inner.into_iter().map(Expr::neg));
                    }
                    t => ts.push(t),
                }
            }
            if let Some(i) =
                ts.iter().position(|t| !matches!(t, Expr::Neg(_)) && !matches!(t, Expr::Num(q) if q.is_negative()))
            {
                let t = ts.remove(i);
                ts.insert(0, t);
            }
            Expr::Add(ts)
        }
        e => e,
    }
}

/// The whole presentation pipeline: canonical form -> compaction -> factoring.
///
/// # Example
/// ```
/// use kingen::sym::{parse, present};
/// let expanded = parse("L2*(c1*c2 - s1*s2) + L1*c1").unwrap().to_trig().unwrap();
/// assert_eq!(kingen::sym::text(&present(&expanded)), "L1*c1 + L2*c12");
/// ```
#[must_use]
pub fn present(p: &TrigPoly) -> Expr {
    // Over cumulative angles, a form small enough is expanded first: compaction then finds the same form as from
    // the joint angles (the canonical form is unique), so a result never depends on how it was derived. A larger
    // one is presented as it is, already compact.
    if p.has_runs() && p.expanded_size() <= EXPAND_TO_PRESENT {
        return present(&p.expand_runs());
    }
    match factor(&compact(&to_display(p))) {
        // a negated sum at the top reads better spread out: -L1*s1 - L2*s12
        Expr::Neg(inner) if matches!(*inner, Expr::Add(_)) => positive_first(Expr::Add(vec![Expr::Neg(inner)])),
        e => e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;
    use crate::sym::text;

    fn show(s: &str) -> String {
        text(&present(&parse(s).unwrap().to_trig().unwrap()))
    }

    #[test]
    fn terms_sharing_a_sum_are_grouped() {
        let p = parse("wx*c1*(a2 + a3*c3 + d4*s3) + wy*s1*(a2 + a3*c3 + d4*s3) + wz*(d4*c3 - a3*s3)").unwrap();
        let p = p.to_trig().unwrap();
        let e = present(&p);
        assert_eq!(e.to_trig().unwrap(), p);
        assert_eq!(text(&e), "wz*(d4*c3 - a3*s3) + (wx*c1 + wy*s1)*(a2 + a3*c3 + d4*s3)");
    }

    #[test]
    fn compacts_sums_and_differences() {
        assert_eq!(show("c2*c3 - s2*s3"), "c23");
        assert_eq!(show("s2*c3 + c2*s3"), "s23");
        assert_eq!(show("c2*c3 + s2*s3"), "cos(q2 - q3)");
        assert_eq!(show("s2*c3 - c2*s3"), "sin(q2 - q3)");
        assert_eq!(show("c3*s2 - c2*s3"), "sin(q2 - q3)");
        assert_eq!(show("c23*c4 - s23*s4"), "c234");
        assert_eq!(show("L3*(c1*c2*c3 - s1*s2*c3 - c1*s2*s3 - s1*c2*s3)"), "L3*c123");
    }

    #[test]
    fn factors() {
        assert_eq!(show("a*x + a*y"), "a*(x + y)");
        assert_eq!(show("-a - b"), "-a - b");
        assert_eq!(show("-a*x - a*y"), "-a*(x + y)");
        assert_eq!(show("c5^2*x + c5^2*y*c4"), "c5^2*(x + y*c4)");
    }
}
