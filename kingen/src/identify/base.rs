//! The base parameters: the fewest combinations of the standard parameters that the torques determine.
//!
//! Every column of the regressor is a polynomial in the motion (`cos`/`sin` of the joint angles, prismatic joint
//! variables, rates, accelerations) whose coefficients are polynomials in the arm's constants (link lengths,
//! gravity). Written as a vector over the motion's monomials, the columns are compared by exact Gaussian
//! elimination over fractions of those constants ([`Fraction`]), taken one by one in the order
//! [`elimination_order`] gives: a column independent of the ones before is kept (its parameter leads a base
//! parameter), a zero column's parameter does not act at all, and any other column is an exact combination
//! `Y_k = sum_j c_kj Y_j` of kept ones, which folds its parameter into theirs: `pi_jR = pi_j + sum_k c_kj pi_k`.
//! Then `Y pi = Y_b pi_b` holds identically, with `Y_b` the kept columns.
//!
//! The order puts each body's `YY`, `MZ` and `M` after its other parameters and the bodies base to tip, so that
//! those three fold into the others and into the body before, as the grouping rules of Khalil and Dombre
//! (*Modeling, Identification and Control of Robots*, 2002, ch. 9 and 12) do for revolute joints; the program
//! finds the combinations from the columns, whatever the joints.
//!
//! The constants are taken as generic: a combination that exists only for a special value (a length of zero)
//! is found only when that value is a number in the robot.

use super::fraction::Fraction;
use crate::dynamics::drive_parameters::rate_step_of;
use crate::sym::{Atom, Mono, Name, Poly, TrigPoly, Q};
use std::collections::BTreeMap;

/// One base parameter: its leading standard parameter plus the ones folded into it.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameter {
    /// `ZZ2R` when other parameters are folded in, else the leader's own name (`MX2`).
    pub name: String,
    /// The leader's column in the regressor.
    pub leader: usize,
    /// The folded parameters' columns and coefficients: the base parameter is `pi_leader + sum c pi_k`.
    pub folded: Vec<(usize, Fraction)>,
}

/// The base parameters of a regressor.
#[derive(Clone, Debug)]
pub struct BaseParameters {
    /// The standard parameters, one per regressor column.
    pub parameters: Vec<Name>,
    /// The base parameters, in the order of their leaders' columns.
    pub base: Vec<BaseParameter>,
    /// The columns that are zero: parameters the torques do not depend on.
    pub unidentifiable: Vec<usize>,
    /// The columns that are combinations of kept ones: `(k, [(j, c_kj)])` for `Y_k = sum_j c_kj Y_j`.
    pub dependent: Vec<(usize, Vec<(usize, Fraction)>)>,
}

impl BaseParameters {
    /// The regressor columns that form `Y_b`, in the order of [`BaseParameters::base`].
    #[must_use]
    pub fn columns(&self) -> Vec<usize> {
        self.base.iter().map(|b| b.leader).collect()
    }

    /// The values of the base parameters given those of the standard ones (`pi_b = pi_j + sum c pi_k`), exact.
    #[must_use]
    pub fn values(&self, standard: &[TrigPoly]) -> Vec<Fraction> {
        self.base
            .iter()
            .map(|b| {
                b.folded.iter().fold(Fraction::from_poly(standard[b.leader].clone()), |acc, (k, c)| {
                    acc.sub(&c.mul(&Fraction::from_poly(standard[*k].clone())).neg())
                })
            })
            .collect()
    }
}

/// The position of parameter kind `k` (an index into
/// [`PARAMETER_KINDS`](crate::dynamics::standard_parameters::PARAMETER_KINDS)) within its body's turn:
/// `XX XY XZ YZ ZZ MX MY`, then `YY MZ M`, which the grouping rules fold into the others.
fn kind_rank(k: usize) -> usize {
    const ORDER: [usize; 10] = [0, 1, 2, 4, 5, 6, 7, 3, 8, 9];
    ORDER.iter().position(|x| *x == k).unwrap_or(k)
}

/// The order in which the columns are taken: body by body from the base, each body's `YY MZ M` last. Columns
/// past the `10 n` inertial ones (per-joint motor or friction columns) come after them, in their order.
#[must_use]
pub fn elimination_order(columns: usize, per_body: usize, bodies: usize) -> Vec<usize> {
    let inertial = per_body * bodies;
    let mut order: Vec<usize> = (0..inertial.min(columns)).collect();
    order.sort_by_key(|c| (c / per_body, kind_rank(c % per_body)));
    order.extend(inertial..columns);
    order
}

/// True for an atom of the motion: a joint angle's `cos`/`sin`, a joint variable, a rate, an acceleration, a
/// rate's step (the Coulomb columns').
fn is_motion(a: &Atom) -> bool {
    let name = match a {
        Atom::Sym(n) | Atom::Cos(n) | Atom::Sin(n) => n,
    };
    if name.joint_index().is_some() || name.angle_run().is_some() || rate_step_of(*name).is_some() {
        return true;
    }
    let s = name.as_str();
    let rest = s.strip_prefix("qdd").or_else(|| s.strip_prefix("qd"));
    rest.is_some_and(|r| !r.is_empty() && r.bytes().all(|b| b.is_ascii_digit()))
}

/// A key of a column vector: the row, and a monomial of the motion.
type Key = (usize, Mono<Atom>);

/// A column as a sparse vector over the motion's monomials, each coefficient a polynomial in the constants.
fn vector(column: &[TrigPoly]) -> BTreeMap<Key, Fraction> {
    let mut out: BTreeMap<Key, Poly<Atom>> = BTreeMap::new();
    for (row, p) in column.iter().enumerate() {
        for (m, c) in p.poly().terms() {
            let (motion, constant): (Vec<_>, Vec<_>) = m.pairs().iter().cloned().partition(|(a, _)| is_motion(a));
            out.entry((row, Mono::from_pairs(motion)))
                .or_insert_with(Poly::zero)
                .add_term(c.clone(), Mono::from_pairs(constant));
        }
    }
    // the canonical form splits into canonical parts, so each coefficient is canonical already
    out.into_iter().filter(|(_, p)| !p.is_zero()).map(|(k, p)| (k, Fraction::from_poly(TrigPoly::reduce(p)))).collect()
}

/// `v - f w`, dropping the entries that cancel.
fn subtract_scaled<K: Ord + Clone>(v: &mut BTreeMap<K, Fraction>, f: &Fraction, w: &BTreeMap<K, Fraction>) {
    for (k, x) in w {
        let d = f.mul(x);
        match v.get(k) {
            Some(old) => {
                let new = old.sub(&d);
                if new.is_zero() {
                    v.remove(k);
                } else {
                    v.insert(k.clone(), new);
                }
            }
            None => {
                v.insert(k.clone(), d.neg());
            }
        }
    }
}

/// One row of the echelon form: a reduced vector, its pivot, and which columns it combines.
struct Echelon {
    pivot: Key,
    vector: BTreeMap<Key, Fraction>,
    combination: BTreeMap<usize, Fraction>,
}

/// The entry to eliminate the later columns by: a number where there is one, else the smallest entry (the first
/// of those). Any non-zero entry gives the same base parameters; dividing by a number leaves no fraction, and by
/// a monomial at most a monomial denominator, where a sum of products of the constants (`cos` of a constant
/// twist) leaves denominators that grow from column to column.
fn pivot_of(v: &BTreeMap<Key, Fraction>) -> Option<Key> {
    let size = |f: &Fraction| if f.as_constant().is_some() { 0 } else { f.size() };
    v.iter().min_by_key(|(_, f)| size(f)).map(|(k, _)| k.clone())
}

/// The base parameters of the regressor with columns `columns` (`columns[j][i]`, expanded, over single joint
/// angles), taken in `order` (see [`elimination_order`]).
///
/// # Errors
/// When `order` is not a permutation of the columns.
pub fn base_parameters(
    columns: &[Vec<TrigPoly>],
    parameters: &[Name],
    order: &[usize],
) -> Result<BaseParameters, String> {
    let mut seen = vec![false; columns.len()];
    for j in order {
        if *j >= columns.len() || std::mem::replace(&mut seen[*j], true) {
            return Err(format!("the elimination order is not a permutation of the {} columns", columns.len()));
        }
    }
    if seen.iter().any(|s| !s) || parameters.len() != columns.len() {
        return Err(format!("the elimination order is not a permutation of the {} columns", columns.len()));
    }
    let mut echelon: Vec<Echelon> = Vec::new();
    let mut unidentifiable = Vec::new();
    let mut dependent = Vec::new();
    let mut kept = Vec::new();
    for &j in order {
        let mut v = vector(&columns[j]);
        if v.is_empty() {
            unidentifiable.push(j);
            continue;
        }
        let mut combination = BTreeMap::from([(j, Fraction::constant(Q::one()))]);
        for e in &echelon {
            let Some(x) = v.get(&e.pivot) else { continue };
            let f = x.div(&e.vector[&e.pivot]).expect("a pivot is non-zero");
            subtract_scaled(&mut v, &f, &e.vector);
            subtract_scaled(&mut combination, &f, &e.combination);
        }
        match pivot_of(&v) {
            Some(pivot) => {
                kept.push(j);
                echelon.push(Echelon { pivot, vector: v, combination });
            }
            None => {
                // Y_j + sum_k a_k Y_k = 0 over kept k
                let terms: Vec<(usize, Fraction)> =
                    combination.into_iter().filter(|(k, _)| *k != j).map(|(k, a)| (k, a.neg())).collect();
                dependent.push((j, terms));
            }
        }
    }
    kept.sort_unstable();
    let base = kept
        .iter()
        .map(|&leader| {
            let mut folded: Vec<(usize, Fraction)> = dependent
                .iter()
                .filter_map(|(k, terms)| terms.iter().find(|(j, _)| *j == leader).map(|(_, c)| (*k, c.clone())))
                .collect();
            folded.sort_by_key(|(k, _)| *k);
            let own = parameters[leader].as_str();
            let name = if folded.is_empty() { own.to_string() } else { format!("{own}R") };
            BaseParameter { name, leader, folded }
        })
        .collect();
    unidentifiable.sort_unstable();
    dependent.sort_by_key(|(k, _)| *k);
    Ok(BaseParameters { parameters: parameters.to_vec(), base, unidentifiable, dependent })
}
