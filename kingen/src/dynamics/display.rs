//! Presenting the equations of motion: each entry is grouped by its joint rates first (`qdd_j`, then the
//! products `qd_i qd_j`), and each coefficient, a function of `q` alone, gets the textbook presentation of
//! [`present`]; rate monomials whose coefficients differ by a small integer factor share the coefficient. This
//! reads like a textbook (`C1 = -L1*lc2*m2*s2*(2*qd1*qd2 + qd2^2)`), and presenting many small
//! coefficients is far cheaper than presenting one large polynomial.

use crate::sym::{present, Atom, Expr, Mono, Name, Poly, TrigPoly, Q};
use std::collections::BTreeMap;

type Pairs = Vec<(Atom, u32)>;

/// Rate monomials of one rank sharing a coefficient up to a number: `(rank, unit coefficient, [(number, rates)])`.
type Shared = (u8, Poly<Atom>, Vec<(Q, Mono<Atom>)>);

fn is_rate(n: Name) -> bool {
    let s = n.as_str();
    let digits = s.strip_prefix("qdd").or_else(|| s.strip_prefix("qd"));
    digits.is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
}

fn is_acceleration(n: Name) -> bool {
    n.as_str().starts_with("qdd")
}

/// `p` as a sum over rate monomials of presented coefficients: accelerations first, then velocity products,
/// then the rate-free part.
#[must_use]
pub fn present_by_rates(p: &TrigPoly) -> Expr {
    let mut groups: BTreeMap<(u8, Mono<Atom>), Poly<Atom>> = BTreeMap::new();
    for (m, c) in p.poly().terms() {
        let (rates, rest): (Pairs, Pairs) =
            m.pairs().iter().partition(|(a, _)| matches!(a, Atom::Sym(n) if is_rate(*n)));
        let rank = match rates.first() {
            None => 2,
            Some((Atom::Sym(n), _)) if is_acceleration(*n) => 0,
            Some(_) => 1,
        };
        groups.entry((rank, Mono::from_pairs(rates))).or_default().add_term(c.clone(), Mono::from_pairs(rest));
    }
    // no rates at all (G, or a rate-free entry): the polynomial as it is
    if groups.keys().all(|(rank, _)| *rank == 2) {
        return present(p);
    }
    // rate monomials of one rank whose coefficients agree up to a number share them:
    // -2*L1*lc2*m2*s2*qd1*qd2 - L1*lc2*m2*s2*qd2^2 -> -L1*lc2*m2*s2*(2*qd1*qd2 + qd2^2)
    let mut shared: Vec<Shared> = Vec::new();
    for ((rank, rates), coefficient) in groups {
        let (scale, unit) = primitive(&coefficient);
        match shared.iter_mut().find(|(r, u, _)| *r == rank && *u == unit) {
            Some((_, _, members)) => members.push((scale, rates)),
            None => shared.push((rank, unit, vec![(scale, rates)])),
        }
    }
    let mut terms = Vec::new();
    for (_, unit, members) in shared {
        // taken together only when the numbers left beside the rates are small integers (2*qd1*qd2 + qd2^2)
        let g = members.iter().skip(1).fold(members[0].0.abs(), |g, (k, _)| g.gcd(k));
        let small = Q::from(12);
        let together = members.len() > 1
            && members
                .iter()
                .all(|(k, _)| (k.clone() / g.clone()).is_integer() && (k.clone() / g.clone()).abs() <= small);
        if !together {
            for (k, rates) in members {
                terms.push(coefficient_times(
                    present(&TrigPoly::reduce(unit.scale(&k))),
                    rate_sum(vec![(Q::one(), rates)]),
                ));
            }
            continue;
        }
        let negative = members.iter().all(|(k, _)| k.is_negative());
        let g = if negative { -g } else { g };
        let sum = rate_sum(members.into_iter().map(|(k, rates)| (k / g.clone(), rates)).collect());
        terms.push(coefficient_times(present(&TrigPoly::reduce(unit.scale(&g))), sum));
    }
    Expr::add(terms)
}

/// `k1*r1 + k2*r2 + ..` of rate monomials `r_i`.
fn rate_sum(members: Vec<(Q, Mono<Atom>)>) -> Expr {
    let sum: Vec<Expr> = members
        .into_iter()
        .map(|(k, rates)| {
            let mut factors = vec![Expr::Num(k)];
            for (a, e) in rates.pairs() {
                let Atom::Sym(n) = a else { unreachable!("rates are symbols") };
                factors.push(Expr::pow(Expr::Sym(*n), *e as i32));
            }
            Expr::mul(factors)
        })
        .collect();
    Expr::add(sum)
}

/// The coefficient first, the rates after it, as the textbooks write them (not re-sorted by `Expr::mul`).
fn coefficient_times(c: Expr, rates: Expr) -> Expr {
    match (c, rates) {
        (Expr::Num(k), rates) if k.is_one() => rates,
        (c, Expr::Num(k)) => Expr::mul(vec![c, Expr::Num(k)]),
        (Expr::Neg(c), rates) => Expr::neg(coefficient_times(*c, rates)),
        (Expr::Mul(mut fs), rates) => {
            fs.push(rates);
            Expr::Mul(fs)
        }
        (c, rates) => Expr::Mul(vec![c, rates]),
    }
}

/// `p = scale * unit` with `unit`'s coefficients coprime integers or their like and its first one positive: two
/// coefficients that agree up to a number have the same unit.
fn primitive(p: &Poly<Atom>) -> (Q, Poly<Atom>) {
    let (mut g, _) = p.content();
    if p.terms().next().is_some_and(|(_, c)| c.is_negative()) {
        g = -g;
    }
    (g.clone(), p.div_term(&g, &Mono::one()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse;
    use crate::sym::text;

    #[test]
    fn rate_monomials_with_proportional_coefficients_share_them() {
        let p = parse("-2*L1*lc2*m2*s2*qd1*qd2 - L1*lc2*m2*s2*qd2^2 + g*c1").unwrap().to_trig().unwrap();
        let e = present_by_rates(&p);
        assert_eq!(e.to_trig().unwrap(), p);
        assert_eq!(text(&e), "-L1*lc2*m2*s2*(2*qd1*qd2 + qd2^2) + g*c1");
        // far-apart multiples (measured values) stay apart
        let p = parse("0.000000032*s2*qd1*qd4 + 0.5*s2*qd1*qd5").unwrap().to_trig().unwrap();
        let e = present_by_rates(&p);
        assert_eq!(e.to_trig().unwrap(), p);
        assert!(!text(&e).contains("*("), "{}", text(&e));
    }

    #[test]
    fn groups_by_rates() {
        let p = parse("a*qd1*qd2 + b*qd1*qd2 + c1*qdd1 + g*c1").unwrap().to_trig().unwrap();
        assert_eq!(text(&present_by_rates(&p)), "c1*qdd1 + (a + b)*qd1*qd2 + g*c1");
        assert_eq!(present_by_rates(&p).to_trig().unwrap(), p);
    }
}
