//! Where a redundant arm loses rank: the 6 x n Jacobian (n > 6) of a seven-joint Panda or iiwa has no
//! determinant, and `det(J J^T)` multiplied out is a page of digits. By Cauchy–Binet `det(J J^T)` is the sum of
//! the squares of the maximal minors, the 6 x 6 Jacobians with `n - 6` joints' columns left out (one joint for a
//! seven-joint arm), so `J` loses rank
//! exactly where every minor vanishes. Each minor is the square Jacobian of a six-joint arm and is split and
//! factored like one ([`super::singularities`]); the singular set is then
//!
//! - every factor common to all non-zero minors (`s4` for the iiwa: the elbow stretched), each alone, or
//! - a set of the other factors that vanish together, one from every minor: the minimal such sets (a search over
//!   sets of growing size), a set dropped when its equations contradict (`s_i = c_i = 0`).
//!
//! A minor counts as vanishing on a set when one of its factors is in the set or lies in the ideal the set
//! generates as far as an exact test shows: the terms left when the set's single-atom factors (`s2`) are set to
//! zero are zero or an exact multiple of another member. So the statement is exact: rank drops exactly on the
//! union of the common factors' zeros and the listed sets' common zeros (a set's zeros may be empty over the
//! reals; the tests solve each one numerically).

use super::singularities::{factor_blocks, reading_order, split_square, Factor, Factored};
use super::Fk;
use crate::sym::{Atom, Poly, TrigPoly, Q};

/// One maximal minor: `J` without the columns of the joints `without` (1-based), factored.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Minor {
    /// The joints whose columns are left out (1-based; one for a seven-joint arm).
    pub without: Vec<usize>,
    /// The minor, in canonical form (zero when the six other joints cannot span every twist).
    pub det: TrigPoly,
    /// `det = constant * prod factor^exponent` (zero, with no factors, for a zero minor).
    pub constant: Q,
    /// The factors, as for a square Jacobian.
    pub factors: Vec<Factor>,
}

/// Where a 6 x n Jacobian (n > 6) loses rank.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RankConditions {
    /// Every maximal minor, by the joint left out.
    pub minors: Vec<Minor>,
    /// The factors of every non-zero minor (with the least exponent among them).
    pub common: Vec<Factor>,
    /// Sets of factors that vanish together on singular configurations besides the common ones: rank drops
    /// where a common factor vanishes or where every member of one set does. Single atoms come first in a set,
    /// by joint, then the polynomials by size. `None` when the sets are too large to enumerate: then rank
    /// drops where a common factor vanishes or where every minor does, and no more is said.
    pub sets: Option<Vec<Vec<TrigPoly>>>,
}

impl RankConditions {
    /// The number of joints (columns of `J`).
    #[must_use]
    pub fn joints(&self) -> usize {
        self.minors.first().map_or(6, |m| 6 + m.without.len())
    }
    /// How many joints each minor leaves out.
    #[must_use]
    pub fn left_out(&self) -> usize {
        self.joints() - 6
    }
    /// The factors of the sets that are not a single angle function or symbol, in order of first use: the ones
    /// a printout names `F1, F2, ...`.
    #[must_use]
    pub fn named(&self) -> Vec<TrigPoly> {
        let mut out: Vec<TrigPoly> = Vec::new();
        let minor_factors = self.minors.iter().flat_map(|m| m.factors.iter().map(|f| &f.poly));
        for p in minor_factors.chain(self.sets.iter().flatten().flatten()) {
            if p.poly().len() > 1 && !out.contains(p) && !self.common.iter().any(|c| c.poly == *p) {
                out.push(p.clone());
            }
        }
        out
    }
}

/// The most factors a condition set is searched with (the Panda needs six) ...
const MAX_SET: usize = 8;

/// ... and the most sets the search visits (the Panda's takes about a hundred).
const MAX_NODES: usize = 20_000;

/// The rank conditions of an arm with more than six joints, from its maximal minors.
#[must_use]
pub fn rank_conditions(fk: &Fk) -> RankConditions {
    let n = fk.joints.len();
    let minors: Vec<Minor> = choose(n, n - 6)
        .into_iter()
        .map(|left_out| {
            let cols: Vec<usize> = (0..n).filter(|c| !left_out.contains(c)).collect();
            let without: Vec<usize> = left_out.iter().map(|k| k + 1).collect();
            let Factored { det, constant, mut factors } = match split_square(fk, &cols) {
                Some((negative, blocks)) => factor_blocks(negative, &blocks),
                None => Factored { det: TrigPoly::zero(), constant: Q::zero(), factors: Vec::new() },
            };
            if det.is_zero() {
                return Minor { without, det, constant: Q::zero(), factors: Vec::new() };
            }
            factors.sort_by(reading_order);
            Minor { without, det, constant, factors }
        })
        .collect();
    let nonzero: Vec<&Minor> = minors.iter().filter(|m| !m.det.is_zero()).collect();
    let exponent_in = |m: &Minor, p: &TrigPoly| m.factors.iter().find(|f| f.poly == *p).map_or(0, |f| f.exponent);
    let common: Vec<Factor> = nonzero.first().map_or_else(Vec::new, |first| {
        first
            .factors
            .iter()
            .filter(|f| f.is_condition())
            .map(|f| Factor {
                poly: f.poly.clone(),
                exponent: nonzero.iter().map(|m| exponent_in(m, &f.poly)).min().unwrap_or(0),
            })
            .filter(|f| f.exponent > 0)
            .collect()
    });
    // what each minor can vanish by, besides the common factors
    let hits: Vec<Vec<TrigPoly>> = nonzero
        .iter()
        .map(|m| {
            m.factors
                .iter()
                .filter(|f| f.is_condition() && !common.iter().any(|c| c.poly == f.poly))
                .map(|f| f.poly.clone())
                .collect()
        })
        .collect();
    let sets = if hits.is_empty() || hits.iter().any(Vec::is_empty) { Some(Vec::new()) } else { minimal_sets(&hits) };
    RankConditions { minors, common, sets }
}

/// The minimal sets of factors on which every minor vanishes (see the module documentation), found by
/// branching on the factors of the first minor not yet vanishing; `None` when a set would need more than
/// [`MAX_SET`] factors or the search more than [`MAX_NODES`] steps.
fn minimal_sets(hits: &[Vec<TrigPoly>]) -> Option<Vec<Vec<TrigPoly>>> {
    let mut found: Vec<Vec<TrigPoly>> = Vec::new();
    let mut nodes = 0;
    let mut stack: Vec<Vec<TrigPoly>> = vec![Vec::new()];
    while let Some(set) = stack.pop() {
        nodes += 1;
        if nodes > MAX_NODES {
            return None;
        }
        let members: Vec<&TrigPoly> = set.iter().collect();
        let Some(open) = hits.iter().find(|minor| !minor.iter().any(|f| vanishes_on(f, &members))) else {
            found.push(set);
            continue;
        };
        if set.len() == MAX_SET {
            return None;
        }
        for f in open {
            let mut next = set.clone();
            next.push(f.clone());
            if !contradicts(&next.iter().collect::<Vec<_>>()) {
                stack.push(next);
            }
        }
    }
    // a member that a later one made unnecessary is dropped; then only the minimal sets are kept
    let hit_by = |set: &[&TrigPoly]| hits.iter().all(|minor| minor.iter().any(|f| vanishes_on(f, set)));
    for set in &mut found {
        let mut i = 0;
        while i < set.len() {
            let rest: Vec<&TrigPoly> = set.iter().enumerate().filter(|(k, _)| *k != i).map(|(_, f)| f).collect();
            if hit_by(&rest) {
                set.remove(i);
            } else {
                i += 1;
            }
        }
        set.sort_by(|a, b| a.poly().len().cmp(&b.poly().len()).then_with(|| joints(a).cmp(&joints(b))));
    }
    let mut minimal: Vec<Vec<TrigPoly>> = Vec::new();
    found.sort_by_key(Vec::len);
    for set in found {
        if !minimal.iter().any(|m| m.iter().all(|f| set.contains(f))) {
            minimal.push(set);
        }
    }
    minimal.sort_by(|a, b| a.len().cmp(&b.len()).then_with(|| order_key(a).cmp(&order_key(b))));
    Some(minimal)
}

/// Sets of equal size in reading order: by the terms and joints of their members.
fn order_key(set: &[TrigPoly]) -> Vec<(usize, Vec<usize>)> {
    set.iter().map(|f| (f.poly().len(), joints(f))).collect()
}

/// The joints a factor depends on, in order.
fn joints(p: &TrigPoly) -> Vec<usize> {
    let mut out: Vec<usize> = p.names().iter().filter_map(crate::sym::Name::joint_index).collect();
    out.sort_unstable();
    out
}

/// The `k`-subsets of `0..n`, in lexicographic order.
fn choose(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut pick: Vec<usize> = (0..k).collect();
    if k > n {
        return out;
    }
    loop {
        out.push(pick.clone());
        let Some(i) = (0..k).rev().find(|i| pick[*i] < n - k + i) else { return out };
        pick[i] += 1;
        for j in i + 1..k {
            pick[j] = pick[j - 1] + 1;
        }
    }
}

/// The single atom a one-term factor is (`s2`, `c5`, `q3`), if it is one.
fn single_atom(p: &TrigPoly) -> Option<Atom> {
    let (m, _) = p.poly().terms().next().filter(|_| p.poly().len() == 1)?;
    match m.pairs() {
        [(a, 1)] => Some(*a),
        _ => None,
    }
}

/// `sin` and `cos` of one angle cannot both vanish.
fn contradicts(set: &[&TrigPoly]) -> bool {
    let atoms: Vec<Atom> = set.iter().filter_map(|p| single_atom(p)).collect();
    atoms.iter().any(|a| matches!(a, Atom::Sin(n) if atoms.contains(&Atom::Cos(*n))))
}

/// True when `f` vanishes wherever every member of `set` does, as far as the exact test of the module
/// documentation shows.
fn vanishes_on(f: &TrigPoly, set: &[&TrigPoly]) -> bool {
    if set.contains(&f) {
        return true;
    }
    let atoms: Vec<Atom> = set.iter().filter_map(|p| single_atom(p)).collect();
    let mut rest = Poly::zero();
    for (m, c) in f.poly().terms() {
        if !atoms.iter().any(|a| m.exponent(a) > 0) {
            rest.add_term(c.clone(), m.clone());
        }
    }
    let rest = TrigPoly::reduce(rest);
    rest.is_zero() || set.iter().filter(|p| single_atom(p).is_none()).any(|g| rest.exact_div(g).is_some())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tp(s: &str) -> TrigPoly {
        crate::sym::parse(s).unwrap().to_trig().unwrap()
    }

    #[test]
    fn subsets_in_order() {
        assert_eq!(choose(4, 2), vec![vec![0, 1], vec![0, 2], vec![0, 3], vec![1, 2], vec![1, 3], vec![2, 3]]);
        assert_eq!(choose(2, 3), Vec::<Vec<usize>>::new());
    }

    #[test]
    fn a_factor_in_the_ideal_of_the_set_vanishes_on_it() {
        let f = tp("s2*(20*c4 + 21) - 20*c2*c3*s4");
        assert!(vanishes_on(&f, &[&tp("s2"), &tp("c3")]));
        assert!(!vanishes_on(&f, &[&tp("s2")]));
        let g = tp("c3 + s4");
        let h = &(&g * &tp("c2 + 2")) + &(&tp("s2") * &tp("c5"));
        assert!(vanishes_on(&h, &[&tp("s2"), &g]));
        assert!(!vanishes_on(&h, &[&g]));
    }

    #[test]
    fn the_minimal_sets_hit_every_minor_once() {
        let hits = vec![vec![tp("c3"), tp("s6")], vec![tp("s2"), tp("s6")], vec![tp("s2"), tp("c5")]];
        let sets = minimal_sets(&hits).unwrap();
        assert_eq!(sets, vec![vec![tp("s2"), tp("c3")], vec![tp("s2"), tp("s6")], vec![tp("c5"), tp("s6")]]);
        // s_i = c_i = 0 is no configuration
        assert_eq!(minimal_sets(&[vec![tp("s2")], vec![tp("c2")]]), Some(Vec::new()));
        // nine minors, each with its own factor: more than a set may hold
        let many: Vec<Vec<TrigPoly>> = (1..=9).map(|k| vec![tp(&format!("s{k}"))]).collect();
        assert_eq!(minimal_sets(&many), None);
    }
}
