//! Presenting the equations of motion: each entry is grouped by its joint rates first (`qdd_j`, then the
//! products `qd_i qd_j`), and each coefficient, a function of `q` alone, gets the textbook presentation of
//! [`present`]. This reads like a textbook (`C1 = -2*m2*L1*lc2*s2*qd1*qd2 - ...`), and presenting many small
//! coefficients is far cheaper than presenting one large polynomial.

use crate::sym::{present, Atom, Expr, Mono, Name, Poly, TrigPoly};
use std::collections::BTreeMap;

type Pairs = Vec<(Atom, u32)>;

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
    if groups.len() <= 1 {
        return present(p);
    }
    let terms = groups
        .into_iter()
        .map(|((_, rates), coefficient)| {
            let mut factors = vec![present(&TrigPoly::reduce(coefficient))];
            for (a, e) in rates.pairs() {
                let Atom::Sym(n) = a else { unreachable!("rates are symbols") };
                factors.push(Expr::pow(Expr::Sym(*n), *e as i32));
            }
            Expr::mul(factors)
        })
        .collect();
    Expr::add(terms)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::text;
    use crate::sym::parse;

    #[test]
    fn groups_by_rates() {
        let p = parse("a*qd1*qd2 + b*qd1*qd2 + c1*qdd1 + g*c1").unwrap().to_trig().unwrap();
        assert_eq!(text(&present_by_rates(&p)), "c1*qdd1 + (a + b)*qd1*qd2 + g*c1");
        assert_eq!(present_by_rates(&p).to_trig().unwrap(), p);
    }
}
