//! The algebraic steps: given the equations of a sub-problem, repeatedly find the unknown that some equation (or
//! pair of equations of one matrix equation) gives in closed form, the way a textbook solution proceeds.
//!
//! The patterns, from the most to the least preferred (a unique solution before two branches, a constant
//! determinant before one that may vanish):
//!
//! | rank | pattern | solution |
//! |---|---|---|
//! | 0-2 | `A1 c + B1 s = P1`, `A2 c + B2 s = P2` | Cramer: `q = atan2(A1 P2 - A2 P1, P1 B2 - P2 B1)` (times the determinant `D` unless it is a number) |
//! | 0-1 | `a u + b = 0` (slide) | `u = -b / a` |
//! | 3 | `F (A1 c + B1 s) = P1`, `F (A2 c + B2 s) = P2`, `F` a product of later unknowns | `q = atan2(sigma Y, sigma X)`, `sigma = sign F` |
//! | 4 | `A c + B s = D` | `q = atan2(B D + sigma A R, A D - sigma B R)`, `R = sqrt(A^2 + B^2 - D^2)` |
//! | 5 | `a u^2 + b u + c = 0` (slide) | `u = (-b + sigma sqrt(b^2 - 4 a c)) / (2 a)` |
//!
//! Ranks 0, 1, 2 are the determinant (or slope) being a number, a function of the robot's parameters only, or
//! of the pose. Ties go to position equations before rotation ones, then to `c = d` before `a c + b s = d`, then to
//! fewer earlier joints used, then to
//! smaller formulas, then to the lower joint.

use super::derivation::Step;
use super::equation::EquationSet;
use super::pattern::{
    div_monomial, free_of, monomial_poly, names_among, shared_factor, size, split_cos_sin, split_powers,
};
use super::solution::make_step;
use crate::robot::JointKind;
use crate::sym::{Name, TrigPoly, Q};
use std::collections::{BTreeMap, BTreeSet};

/// A joint variable the sub-problem solves for.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Unknown {
    /// `q{index}`.
    pub name: Name,
    /// Revolute (solved through its cosine and sine) or prismatic (a plain symbol).
    pub kind: JointKind,
    /// 1-based joint number.
    pub index: usize,
}

/// What the solver needs to know about the robot.
pub(crate) struct Context {
    /// The robot's parameter symbols: a determinant in these alone is taken as non-zero.
    pub params: BTreeSet<Name>,
    /// Every joint variable of the robot.
    pub joints: BTreeSet<Name>,
    /// Names already in use (parameters, inputs, intermediates), which abbreviations must avoid.
    pub taken: BTreeSet<Name>,
    /// A generic point: values for the parameters, every joint, the pose they give and the intermediates. A
    /// coefficient that vanishes there vanishes on every pose the arm reaches (such as `r13` of a planar arm),
    /// so an equation needing it non-zero is not used.
    pub sample: BTreeMap<Name, f64>,
}

impl Context {
    /// True unless every polynomial of `ps` vanishes at the generic point (relative to the size of its terms).
    pub(crate) fn generic_nonzero(&self, ps: &[&TrigPoly]) -> bool {
        let get = |n: Name| self.sample.get(&n).copied();
        ps.iter().any(|p| match super::pattern::eval_with_scale(p, &get) {
            Some((v, scale)) => v.abs() > 1e-9 * scale,
            None => true,
        })
    }
    /// `{base}_{j}`, or `{base}{base}_{j}` when that is taken.
    pub(super) fn fresh(&self, base: &str, j: usize) -> Name {
        let plain = Name::new(&format!("{base}_{j}")).expect("valid name");
        if self.taken.contains(&plain) {
            Name::new(&format!("{base}{base}_{j}")).expect("valid name")
        } else {
            plain
        }
    }
}

/// How far a determinant (or slope) can be trusted to be non-zero; `None` when it is zero, or zero at the
/// generic point.
fn det_rank(d: &TrigPoly, ctx: &Context) -> Option<u8> {
    if d.is_zero() || !ctx.generic_nonzero(&[d]) {
        return None;
    }
    if d.as_constant().is_some() {
        Some(0)
    } else if d.names().iter().all(|n| ctx.params.contains(n)) {
        Some(1)
    } else {
        Some(2)
    }
}

/// A pattern of the table above, with its coefficients.
pub(super) enum Kind {
    /// `A c + B s = D`.
    CosSin { a: TrigPoly, b: TrigPoly, d: TrigPoly },
    /// `s = y / det`, `c = x / det` (`det` `None` once a number has been divided out).
    Pair { y: TrigPoly, x: TrigPoly, det: Option<TrigPoly> },
    /// `F s = y / det`, `F c = x / det`.
    Shared { factor: TrigPoly, y: TrigPoly, x: TrigPoly, det: Option<TrigPoly> },
    /// `u = num / den`.
    Linear { num: TrigPoly, den: Option<TrigPoly> },
    /// `a u^2 + b u + c = 0`.
    Quadratic { a: TrigPoly, b: TrigPoly, c: TrigPoly },
    /// `cos(q + K) = x`, `sin(q + K) = y` for a sum `K` of solved joints (`angle`, the same as `terms`): the sum
    /// at once, `q = atan2(y, x) - K`, as a textbook reads `q4` off `c234` and `s234`.
    /// With `unknown = -1` the angle is `K - q` (`q1 + q2 - q4`), `q = K - atan2(y, x)`.
    Sum { terms: Vec<(Name, i64)>, angle: TrigPoly, unknown: i64, y: TrigPoly, x: TrigPoly },
}

impl Kind {
    fn polys(&self) -> Vec<&TrigPoly> {
        match self {
            Kind::CosSin { a, b, d } => vec![a, b, d],
            Kind::Pair { y, x, det } | Kind::Shared { y, x, det, .. } => {
                [Some(y), Some(x), det.as_ref()].into_iter().flatten().collect()
            }
            Kind::Linear { num, den } => [Some(num), den.as_ref()].into_iter().flatten().collect(),
            Kind::Quadratic { a, b, c } => vec![a, b, c],
            Kind::Sum { angle, y, x, .. } => vec![y, x, angle],
        }
    }
}

/// The ranking of a candidate, smallest first: pattern rank, joints in the determinant, uses the orientation,
/// `a c + b s` with both terms, earlier joints used, formula size, joint number.
type Key = (u8, usize, bool, bool, usize, usize, usize);

/// An unknown some equations of one set give by one pattern.
pub(super) struct Candidate {
    key: Key,
    /// The unknown it solves.
    pub unknown: Unknown,
    set: usize,
    /// The equations it uses, indices into the set's.
    pub eqs: Vec<usize>,
    /// The pattern, with its coefficients.
    pub kind: Kind,
}

/// `A1 c + B1 s + C1 = 0`, `A2 c + B2 s + C2 = 0` -> `(y, x, det)` with `s = y / det`, `c = x / det`.
fn cramer(e1: &[TrigPoly; 3], e2: &[TrigPoly; 3]) -> (TrigPoly, TrigPoly, TrigPoly) {
    let (p1, p2) = (-e1[2].clone(), -e2[2].clone());
    let det = &(&e1[0] * &e2[1]) - &(&e2[0] * &e1[1]);
    let y = &(&e1[0] * &p2) - &(&e2[0] * &p1);
    let x = &(&p1 * &e2[1]) - &(&p2 * &e1[1]);
    (y, x, det)
}

/// `Some(negative)` when the two equations' coefficients form a rotation-like matrix `[[a, b], [-b, a]]` (or
/// `[[a, b], [b, -a]]`): its determinant `a^2 + b^2` (or `-(a^2 + b^2)`) has a known sign, so atan2 needs
/// only the numerators (the PUMA's `q2`: `c2 (a2 + a3 c3 + d4 s3) + s2 (d4 c3 - a3 s3) = ..` and its pair).
fn rotation_like(e1: &[TrigPoly; 3], e2: &[TrigPoly; 3]) -> Option<bool> {
    if e2[0] == -e1[1].clone() && e2[1] == e1[0] {
        Some(false)
    } else if e2[0] == e1[1] && e2[1] == -e1[0].clone() {
        Some(true)
    } else {
        None
    }
}

/// How an angle sum was found: `sign cos(u q + K) + C1 = 0`, `sign sin(u q + K) + C2 = 0` for the unknown `q`
/// (`u` = 1 or -1, so that `q1 + q2 - q4` is read as written) and `K` a sum of solved joints.
struct AngleSum {
    terms: Vec<(Name, i64)>,
    angle: TrigPoly,
    sign: i64,
    unknown: i64,
}

/// The [`AngleSum`] of two equations `A c + B s + C = 0` (`ec` the cosine's, `es` the sine's): their coefficients
/// are `sign (cos K, -u sin K)` and `sign (sin K, u cos K)`.
fn angle_sum(ec: &[TrigPoly; 3], es: &[TrigPoly; 3], solved: &BTreeSet<Name>) -> Vec<AngleSum> {
    let mut names = ec[0].names();
    names.extend(ec[1].names());
    let mut out = Vec::new();
    if names.is_empty() || names.len() > 4 || !names.iter().all(|n| solved.contains(n)) {
        return out;
    }
    let names: Vec<Name> = names.into_iter().collect();
    for mask in 0..1u32 << names.len() {
        let terms: Vec<(Name, i64)> =
            names.iter().enumerate().map(|(k, n)| (*n, if mask >> k & 1 == 1 { -1 } else { 1 })).collect();
        let angle = terms.iter().fold(TrigPoly::zero(), |acc, (n, k)| &acc + &TrigPoly::sym(*n).scale(&Q::from(*k)));
        let Ok((c, s)) = TrigPoly::cos_sin_of(&angle) else {
            continue;
        };
        for (sign, unknown) in [(1i64, 1i64), (1, -1), (-1, 1), (-1, -1)] {
            let (f, g) = (Q::from(sign), Q::from(sign * unknown));
            if ec[0] == c.scale(&f) && ec[1] == s.scale(&-g.clone()) && es[0] == s.scale(&f) && es[1] == c.scale(&g) {
                out.push(AngleSum { terms: terms.clone(), angle: angle.clone(), sign, unknown });
            }
        }
    }
    out
}

/// True when most coefficients of `p` are negative (`-r12` rather than `r12`).
fn mostly_negative(p: &TrigPoly) -> bool {
    2 * p.poly().terms().filter(|(_, c)| c.is_negative()).count() > p.poly().len()
}

/// Divides a numeric determinant out, or one of known sign (`negative`); `None` for a zero determinant.
fn fold_det(
    y: TrigPoly,
    x: TrigPoly,
    det: TrigPoly,
    negative: Option<bool>,
    ctx: &Context,
) -> Option<(u8, TrigPoly, TrigPoly, Option<TrigPoly>)> {
    let rank = det_rank(&det, ctx)?;
    if let Some(c) = det.as_constant() {
        let inv = Q::one() / c;
        return Some((rank, y.scale(&inv), x.scale(&inv), None));
    }
    match negative {
        Some(true) => return Some((rank, -y, -x, None)),
        Some(false) => return Some((rank, y, x, None)),
        None => {}
    }
    let (y, x, det) = cancel(y, x, det);
    Some((rank, y, x, det))
}

/// Divides the factor shared by `y`, `x` and `det` out (it cancels in `atan2(det y, det x)` as a square), and
/// drops a determinant that is then a sum of squares such as `L1^2` or `px^2 + py^2` (its sign is known).
fn cancel(y: TrigPoly, x: TrigPoly, det: TrigPoly) -> (TrigPoly, TrigPoly, Option<TrigPoly>) {
    let mut g: Option<(Q, crate::sym::Mono<crate::sym::Atom>)> = None;
    for p in [&y, &x, &det].into_iter().filter(|p| !p.is_zero()) {
        let (c, m) = p.poly().content();
        g = Some(match g {
            None => (c, m),
            Some((gc, gm)) => (gc.gcd(&c), gm.gcd(&m)),
        });
    }
    let (gc, gm) = g.expect("det is not zero");
    let div = |p: &TrigPoly| TrigPoly::reduce(p.poly().div_term(&gc, &gm));
    let (y, x, det) = (div(&y), div(&x), div(&det));
    // a sum of squares (every exponent even, every coefficient of one sign) has a known sign
    let square = {
        let even = det.poly().terms().all(|(m, _)| m.pairs().iter().all(|(_, e)| e % 2 == 0));
        let negative = det.poly().terms().filter(|(_, c)| c.is_negative()).count();
        match (even, negative) {
            (true, 0) => Some(false),
            (true, n) if n == det.poly().len() => Some(true),
            _ => None,
        }
    };
    match square {
        Some(true) => (-y, -x, None),
        Some(false) => (y, x, None),
        None => (y, x, Some(det)),
    }
}

/// Solves the unknowns of one sub-problem from its equation sets; `first_step` numbers the steps.
///
/// # Errors
/// The unknowns no pattern reaches, when the algebra runs out.
pub(crate) fn solve(sets: &[EquationSet], unknowns: &[Unknown], ctx: &Context) -> Result<Vec<Step>, Vec<Unknown>> {
    let mut unsolved: Vec<Unknown> = unknowns.to_vec();
    let mut steps = Vec::new();
    while !unsolved.is_empty() {
        let open: BTreeSet<Name> = unsolved.iter().map(|u| u.name).collect();
        let solved: BTreeSet<Name> = ctx.joints.iter().filter(|n| !open.contains(n)).copied().collect();
        let mut best: Option<Candidate> = None;
        for (si, set) in sets.iter().enumerate() {
            let unknowns_of = set.equations.iter().map(|e| names_among(&e.zero, &open)).collect();
            let search = Search { si, set, unknowns_of, open: &open, solved: &solved, ctx };
            for c in search.candidates(&unsolved) {
                if best.as_ref().is_none_or(|b| c.key < b.key) {
                    best = Some(c);
                }
            }
        }
        let Some(best) = best else { return Err(unsolved) };
        steps.push(make_step(&best, &sets[best.set], ctx));
        unsolved.retain(|u| u.name != best.unknown.name);
    }
    Ok(steps)
}

/// One equation set as the search reads it, with the unknowns still open.
struct Search<'a> {
    /// The set's index.
    si: usize,
    set: &'a EquationSet,
    /// The open unknowns in each equation.
    unknowns_of: Vec<BTreeSet<Name>>,
    open: &'a BTreeSet<Name>,
    solved: &'a BTreeSet<Name>,
    ctx: &'a Context,
}

impl Search<'_> {
    /// A candidate with its ranking ([`Key`]).
    fn candidate(&self, rank: u8, eqs: Vec<usize>, kind: Kind, u: &Unknown) -> Candidate {
        let polys = kind.polys();
        let deps: BTreeSet<Name> = polys.iter().flat_map(|p| names_among(p, self.solved)).collect();
        // `c = d` (or `s = d`) reads simpler than `a c + b s = d`: the elbow before the shoulder
        let two_terms = matches!(&kind, Kind::CosSin { a, b, .. } if !a.is_zero() && !b.is_zero());
        // a determinant in fewer joints vanishes in fewer places (`-c1 (..)` would make q1 = 90 degrees singular)
        let det_joints = match &kind {
            Kind::Pair { det: Some(d), .. } | Kind::Shared { det: Some(d), .. } => {
                names_among(d, &self.ctx.joints).len()
            }
            _ => 0,
        };
        let rotation = eqs.iter().all(|&i| self.set.equations[i].rotation);
        let size = polys.iter().map(|p| size(p)).sum();
        let key = (rank, det_joints, rotation, two_terms, deps.len(), size, u.index);
        Candidate { key, unknown: *u, set: self.si, eqs, kind }
    }

    /// Every candidate of the set, for every open unknown.
    fn candidates(&self, unsolved: &[Unknown]) -> Vec<Candidate> {
        let mut out = Vec::new();
        for u in unsolved {
            let alone: Vec<usize> = (0..self.set.equations.len())
                .filter(|&i| self.unknowns_of[i].len() == 1 && self.unknowns_of[i].contains(&u.name))
                .collect();
            match u.kind {
                JointKind::Revolute => {
                    out.extend(self.turning(u, &alone));
                    out.extend(self.shared(u));
                }
                JointKind::Prismatic => out.extend(self.sliding(u, &alone)),
            }
        }
        out
    }

    /// A turning joint from the equations `alone` in it: `a c + b s = d`, an angle sum, a linear system.
    fn turning(&self, u: &Unknown, alone: &[usize]) -> Vec<Candidate> {
        let mut out = Vec::new();
        let split: Vec<(usize, [TrigPoly; 3])> = alone
            .iter()
            .filter_map(|&i| split_cos_sin(&self.set.equations[i].zero, u.name).map(|s| (i, s)))
            .filter(|(_, s)| self.ctx.generic_nonzero(&[&s[0], &s[1]]))
            .collect();
        for (i, [a, b, c]) in &split {
            // written with the unknown's side positive: `c1 wy - s1 wx = d2`, not `-c1 wy + s1 wx = -d2`
            let e = &self.set.equations[*i];
            let flip = e.lhs.names().contains(&u.name) && !e.rhs.names().contains(&u.name);
            let (a, b, d) = if flip { (-a.clone(), -b.clone(), c.clone()) } else { (a.clone(), b.clone(), -c.clone()) };
            out.push(self.candidate(4, vec![*i], Kind::CosSin { a, b, d }, u));
        }
        for (k, (i, e1)) in split.iter().enumerate() {
            for (j, e2) in &split[k + 1..] {
                for (ec, es, ic, is) in [(e1, e2, *i, *j), (e2, e1, *j, *i)] {
                    out.extend(self.sums(u, (ec, ic), (es, is)));
                }
                let (y, x, det) = cramer(e1, e2);
                if let Some((rank, y, x, det)) = fold_det(y, x, det, rotation_like(e1, e2), self.ctx) {
                    out.push(self.candidate(rank, vec![*i, *j], Kind::Pair { y, x, det }, u));
                }
            }
        }
        out
    }

    /// The angle sums that the cosine's equation `ec` and the sine's `es` give.
    fn sums(
        &self,
        u: &Unknown,
        (ec, ic): (&[TrigPoly; 3], usize),
        (es, is): (&[TrigPoly; 3], usize),
    ) -> Vec<Candidate> {
        let mut out = Vec::new();
        for sum in angle_sum(ec, es, self.solved) {
            let back = Q::from(-sum.sign);
            let (y, x) = (es[2].scale(&back), ec[2].scale(&back));
            // the entries as the FK gives them: `atan2(r21, r11)`, not `-atan2(r12, r11)` or `atan2(-r12, r11)`
            let penalty = 2 * (usize::from(mostly_negative(&y)) + usize::from(mostly_negative(&x)))
                + usize::from(sum.unknown < 0);
            let kind = Kind::Sum { terms: sum.terms, angle: sum.angle, unknown: sum.unknown, y, x };
            let mut c = self.candidate(0, vec![ic, is], kind, u);
            c.key.5 += penalty;
            out.push(c);
        }
        out
    }

    /// A slide from the equations `alone` in it: linear or quadratic.
    fn sliding(&self, u: &Unknown, alone: &[usize]) -> Vec<Candidate> {
        let mut out = Vec::new();
        for &i in alone {
            let Some(k) = split_powers(&self.set.equations[i].zero, u.name) else {
                continue;
            };
            match k.len() {
                2 => {
                    let Some(rank) = det_rank(&k[1], self.ctx).filter(|r| *r < 2) else {
                        continue;
                    };
                    let (num, den) = match k[1].as_constant() {
                        Some(c) => ((-k[0].clone()).scale(&(Q::one() / c)), None),
                        None => (-k[0].clone(), Some(k[1].clone())),
                    };
                    out.push(self.candidate(rank, vec![i], Kind::Linear { num, den }, u));
                }
                3 if det_rank(&k[2], self.ctx).is_some_and(|r| r < 2) => {
                    let kind = Kind::Quadratic { a: k[2].clone(), b: k[1].clone(), c: k[0].clone() };
                    out.push(self.candidate(5, vec![i], kind, u));
                }
                _ => {}
            }
        }
        out
    }

    /// Pairs `F (A c + B s) + C = 0` sharing the factor `F`, a monomial in other unknowns.
    fn shared(&self, u: &Unknown) -> Vec<Candidate> {
        let others: BTreeSet<Name> = self.open.iter().filter(|n| **n != u.name).copied().collect();
        let mut found: Vec<(usize, TrigPoly, [TrigPoly; 3])> = Vec::new();
        for (i, e) in self.set.equations.iter().enumerate() {
            if self.unknowns_of[i].len() < 2 || !self.unknowns_of[i].contains(&u.name) {
                continue;
            }
            let Some([a, b, c]) = split_cos_sin(&e.zero, u.name) else {
                continue;
            };
            if !free_of(&c, &others) {
                continue;
            }
            let Some(f) = shared_factor(&[&a, &b], &others) else {
                continue;
            };
            if f.is_one() {
                continue;
            }
            let (a, b) = (div_monomial(&a, &f), div_monomial(&b, &f));
            if !free_of(&a, &others) || !free_of(&b, &others) {
                continue;
            }
            found.push((i, monomial_poly(&f), [a, b, c]));
        }
        let mut out = Vec::new();
        for (k, (i, f1, e1)) in found.iter().enumerate() {
            for (j, f2, e2) in &found[k + 1..] {
                if f1 != f2 {
                    continue;
                }
                let (y, x, det) = cramer(e1, e2);
                if let Some((_, y, x, det)) = fold_det(y, x, det, rotation_like(e1, e2), self.ctx) {
                    let kind = Kind::Shared { factor: f1.clone(), y, x, det };
                    out.push(self.candidate(3, vec![*i, *j], kind, u));
                }
            }
        }
        out
    }
}
