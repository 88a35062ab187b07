//! The canonical algebra: polynomials in symbols and in `cos`/`sin` of single angles, with `s^2 = 1 - c^2` applied.
//!
//! Every angle sum is expanded (`cos(q2+q3) = c2 c3 - s2 s3`) and every even power of a sine is replaced, so a
//! value has exactly one representation: the exponent of each `sin x` is 0 or 1. Since the polynomials
//! `s_x^2 + c_x^2 - 1` of distinct angles have coprime leading terms they form a Gröbner basis, and this normal form
//! is unique; equality of trig polynomials is therefore decided exactly by comparing term maps.
//!
//! **Cumulative angles.** Expanding every sum doubles the terms with each joint of a run of parallel axes (a
//! planar 32R arm's `p_x` would have 2^32 terms). Forward kinematics may therefore use the cumulative angles
//! `t_k = q_i + ... + q_k` of a run (i < k, [`Name::cumulative_angle`]) as angles of their own, writing
//! `q_k = t_k - t_(k-1)`: a unimodular change of variables, so the angles of one such polynomial (each run's
//! `q_i, t_(i+1), .., t_k`, and the other joints) are still independent and the normal form above is still unique
//! *among polynomials over the same angles*. Mixing the two forms of one joint (`c12` beside `c1 c2`) is not
//! canonical: [`TrigPoly::expand_runs`] maps a polynomial back to single joint angles (exactly, at the old cost),
//! which is what every consumer that compares with or substitutes into joint-angle forms takes.

use super::{Mono, Name, Poly, Q};
use std::collections::BTreeMap;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// An atom of the canonical algebra.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Atom {
    /// A symbol used polynomially: a parameter (`a2`, `L1`), a prismatic joint variable, a joint rate.
    Sym(Name),
    /// `cos` of a single angle.
    Cos(Name),
    /// `sin` of a single angle.
    Sin(Name),
}

impl Atom {
    /// The square of `cos(pi/4)` (1/2) or `cos(pi/6)` (3/4): the cosines the algebra keeps as numbers with a
    /// rational square (their sines are no atoms, see [`Name::constant_cos_square`]).
    #[must_use]
    pub fn known_square(&self) -> Option<Q> {
        match self {
            Atom::Cos(n) => n.constant_cos_square(),
            Atom::Sym(_) | Atom::Sin(_) => None,
        }
    }
}

/// A trig polynomial in canonical form. `==` is exact mathematical equality.
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct TrigPoly(Poly<Atom>);

/// The symbol standing for pi; it is a number to the evaluator and a half-turn to [`TrigPoly::cos_sin_of`].
pub fn pi_name() -> Name {
    Name::raw("pi")
}

impl TrigPoly {
    /// Zero.
    #[must_use]
    pub fn zero() -> Self {
        TrigPoly(Poly::zero())
    }
    /// One.
    #[must_use]
    pub fn one() -> Self {
        TrigPoly(Poly::one())
    }
    /// A rational constant.
    #[must_use]
    pub fn constant(c: Q) -> Self {
        TrigPoly(Poly::constant(c))
    }
    /// An integer constant.
    #[must_use]
    pub fn int(n: i64) -> Self {
        TrigPoly::constant(Q::from(n))
    }
    /// A symbol.
    #[must_use]
    pub fn sym(n: Name) -> Self {
        TrigPoly(Poly::atom(Atom::Sym(n)))
    }
    /// `cos n`.
    #[must_use]
    pub fn cos(n: Name) -> Self {
        TrigPoly(Poly::atom(Atom::Cos(n)))
    }
    /// `sin n`.
    #[must_use]
    pub fn sin(n: Name) -> Self {
        TrigPoly(Poly::atom(Atom::Sin(n)))
    }
    /// Brings any polynomial over [`Atom`] into canonical form.
    #[must_use]
    pub fn reduce(p: Poly<Atom>) -> Self {
        let square = |a: &Atom| matches!(a, Atom::Sin(_)) || a.known_square().is_some();
        let needs = p.terms().any(|(m, _)| m.pairs().iter().any(|(a, e)| *e >= 2 && square(a)));
        if !needs {
            return TrigPoly(p);
        }
        let mut out = Poly::zero();
        for (m, c) in p.terms() {
            // s^e = s^(e mod 2) (1 - c^2)^(e div 2); cos(pi/4)^e = cos(pi/4)^(e mod 2) (1/2)^(e div 2), and so
            // for pi/6 with 3/4
            let mut keep = Vec::new();
            let mut expand: Vec<(Name, u32)> = Vec::new();
            let mut c = c.clone();
            for (a, e) in m.pairs() {
                match (a, a.known_square()) {
                    (_, _) if *e < 2 => keep.push((*a, *e)),
                    (Atom::Sin(n), _) => {
                        if e % 2 == 1 {
                            keep.push((*a, 1));
                        }
                        expand.push((*n, e / 2));
                    }
                    (_, Some(k)) => {
                        if e % 2 == 1 {
                            keep.push((*a, 1));
                        }
                        c = c * k.pow(i32::try_from(e / 2).unwrap_or(i32::MAX));
                    }
                    _ => keep.push((*a, *e)),
                }
            }
            let mut term = Poly::term(c, Mono::from_pairs(keep));
            for (n, k) in expand {
                let one_minus_c2 = Poly::one() - Poly::term(Q::one(), Mono::from_pairs(vec![(Atom::Cos(n), 2)]));
                for _ in 0..k {
                    term = &term * &one_minus_c2;
                }
            }
            out = out + term;
        }
        TrigPoly(out)
    }
    /// The underlying polynomial (canonical).
    #[must_use]
    pub fn poly(&self) -> &Poly<Atom> {
        &self.0
    }
    /// True for zero.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
    /// The constant, when it is one.
    #[must_use]
    pub fn as_constant(&self) -> Option<Q> {
        self.0.as_constant()
    }
    /// Multiplies by a rational.
    #[must_use]
    pub fn scale(&self, c: &Q) -> Self {
        TrigPoly(self.0.scale(c))
    }
    /// `self^e`.
    #[must_use]
    pub fn pow(&self, e: u32) -> Self {
        let mut out = TrigPoly::one();
        for _ in 0..e {
            out = &out * self;
        }
        out
    }
    /// Every name that occurs, as a symbol or inside a trig function.
    #[must_use]
    pub fn names(&self) -> std::collections::BTreeSet<Name> {
        self.0
            .atoms()
            .into_iter()
            .flat_map(|a| match a {
                Atom::Sym(n) | Atom::Cos(n) | Atom::Sin(n) => match n.angle_run() {
                    Some((i, k)) => (i..=k).map(Name::joint).collect(),
                    None => vec![n],
                },
            })
            .collect()
    }
    /// True when a cumulative angle occurs (see the module's doc).
    #[must_use]
    pub fn has_runs(&self) -> bool {
        self.0.atoms().iter().any(|a| matches!(a, Atom::Cos(n) | Atom::Sin(n) if n.angle_run().is_some()))
    }
    /// The same value over single joint angles: each cumulative angle's `cos`/`sin` expanded by the angle-sum
    /// formulas. Exact; the cost is that of the expanded form (2^(k-1) terms for a run of k joints), under the
    /// [`super::budget`].
    #[must_use]
    pub fn expand_runs(&self) -> Self {
        if !self.has_runs() {
            return self.clone();
        }
        self.substitute(&|_| None, &|n| {
            let (i, k) = n.angle_run()?;
            let sum = (i..=k).fold(TrigPoly::zero(), |acc, j| &acc + &TrigPoly::sym(Name::joint(j)));
            Some(TrigPoly::cos_sin_of(&sum).expect("a sum of joint variables is linear"))
        })
    }
    /// An upper bound of the number of terms of [`TrigPoly::expand_runs`] (saturating): a term with `cos^e` of a
    /// run of `k` joints expands to at most `(2^(k-1))^e` terms.
    #[must_use]
    pub fn expanded_size(&self) -> u64 {
        self.0
            .terms()
            .map(|(m, _)| {
                m.pairs().iter().fold(1u64, |acc, (a, e)| match a {
                    Atom::Cos(n) | Atom::Sin(n) => n.angle_run().map_or(acc, |(i, k)| {
                        let per = 1u64.checked_shl(u32::try_from(k - i).unwrap_or(u32::MAX)).unwrap_or(u64::MAX);
                        acc.saturating_mul(per.saturating_pow(*e))
                    }),
                    Atom::Sym(_) => acc,
                })
            })
            .fold(0u64, u64::saturating_add)
    }
    /// Replaces symbols and angles: `sym(n)` gives a replacement for the symbol `n`, `angle(n)` one for the angle
    /// `n` as the pair `(cos, sin)`; `None` keeps the atom.
    #[must_use]
    pub fn substitute(
        &self,
        sym: &dyn Fn(Name) -> Option<TrigPoly>,
        angle: &dyn Fn(Name) -> Option<(TrigPoly, TrigPoly)>,
    ) -> Self {
        // a cumulative angle none of whose joints is replaced stays; otherwise it is the sum of its joints' angles
        let run = |n: Name| -> Option<(TrigPoly, TrigPoly)> {
            if let Some(v) = angle(n) {
                return Some(v);
            }
            let (i, k) = n.angle_run()?;
            let parts: Vec<Option<(TrigPoly, TrigPoly)>> = (i..=k).map(|j| angle(Name::joint(j))).collect();
            if parts.iter().all(Option::is_none) {
                return None;
            }
            let mut z = (TrigPoly::one(), TrigPoly::zero());
            for (j, p) in (i..=k).zip(parts) {
                let (c, s) = p.unwrap_or_else(|| (TrigPoly::cos(Name::joint(j)), TrigPoly::sin(Name::joint(j))));
                z = angle_sum(&z, &(c, s));
            }
            Some(z)
        };
        let mapped = self.0.map_atoms(
            |a| match *a {
                Atom::Sym(n) => sym(n).map_or_else(|| Poly::atom(*a), |p| p.0),
                Atom::Cos(n) => run(n).map_or_else(|| Poly::atom(*a), |(c, _)| c.0),
                Atom::Sin(n) => run(n).map_or_else(|| Poly::atom(*a), |(_, s)| s.0),
            },
            |x, y| TrigPoly::reduce(x * y).0,
        );
        TrigPoly(mapped)
    }
    /// Replaces the symbol `n` by `value`.
    #[must_use]
    pub fn subs(&self, n: Name, value: &TrigPoly) -> Self {
        self.substitute(&|m| (m == n).then(|| value.clone()), &|_| None)
    }
    /// The partial derivative by `n`, which may occur as a symbol and as an angle.
    #[must_use]
    pub fn diff(&self, n: Name) -> Self {
        let mut out = Poly::zero();
        for (m, c) in self.0.terms() {
            for (i, (a, e)) in m.pairs().iter().enumerate() {
                // a cumulative angle `q_i + .. + q_k` has derivative 1 by each of its joints
                let depends = |x: Name| {
                    x == n || x.angle_run().is_some_and(|(i, k)| n.joint_index().is_some_and(|j| (i..=k).contains(&j)))
                };
                let (factor, inner): (Q, Option<Atom>) = match *a {
                    Atom::Sym(x) if x == n => (Q::one(), None),
                    Atom::Cos(x) if depends(x) => (-Q::one(), Some(Atom::Sin(x))),
                    Atom::Sin(x) if depends(x) => (Q::one(), Some(Atom::Cos(x))),
                    _ => continue,
                };
                let mut pairs: Vec<(Atom, u32)> = m.pairs().to_vec();
                pairs[i].1 -= 1;
                if let Some(inner) = inner {
                    pairs.push((inner, 1));
                }
                out.add_term(c * &(factor * Q::from(i64::from(*e))), Mono::from_pairs(pairs));
            }
        }
        TrigPoly::reduce(out)
    }
    /// `(cos, sin)` of a linear angle `sum k_j x_j + r pi` with integer `k_j`; `r` a multiple of 1/2 is applied
    /// exactly, any other constant part of the angle becomes an angle constant of its own (named `#value`).
    ///
    /// # Errors
    /// When the angle is not linear, or a symbol's coefficient is not an integer.
    pub fn cos_sin_of(angle: &TrigPoly) -> Result<(TrigPoly, TrigPoly), String> {
        let pi = pi_name();
        let mut names: BTreeMap<Name, i64> = BTreeMap::new();
        let mut pi_coef = Q::zero();
        let mut rest = Q::zero();
        for (m, c) in angle.0.terms() {
            match m.pairs() {
                [] => rest = c.clone(),
                [(Atom::Sym(x), 1)] if *x == pi => pi_coef = c.clone(),
                [(Atom::Sym(x), 1)] => {
                    let k = c.to_i64().ok_or_else(|| {
                        format!("the angle uses {c}*{x}; only whole multiples of a variable are supported")
                    })?;
                    names.insert(*x, k);
                }
                _ => return Err(format!("the angle {angle} is not a linear combination of variables")),
            }
        }
        // e^{i angle} = prod (c_x + i s_x)^k * i^(2 pi_coef) * e^{i rest}
        let mut z = (TrigPoly::one(), TrigPoly::zero());
        for (x, k) in names {
            let unit = (TrigPoly::cos(x), TrigPoly::sin(x).scale(&Q::from(k.signum())));
            for _ in 0..k.unsigned_abs() {
                z = angle_sum(&z, &unit);
            }
        }
        // angle = k * pi/2 + c: the quarter turns are applied exactly, the rest c (radians plus a multiple of pi
        // in [0, pi/2)) becomes a constant-angle atom in a normal form, so that equal constants are one atom: c is
        // taken positive (cos(-c) = cos c, sin(-c) = -sin c) and, without radians, at most pi/4
        // (cos(pi/2 - c') = sin c').
        let half_turns = pi_coef.clone() * Q::from(2);
        let quarters = half_turns.floor();
        let quarter = i64::try_from(&quarters % num_bigint::BigInt::from(4)).unwrap_or(0).rem_euclid(4);
        let unit = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter as usize];
        z = angle_sum(&z, &(TrigPoly::int(unit.0), TrigPoly::int(unit.1)));
        let frac = pi_coef - Q::from_bigint(quarters) * Q::new(1, 2);
        if let Some(constant) = constant_angle(rest, frac) {
            z = angle_sum(&z, &constant);
        }
        Ok(z)
    }
    /// Numeric value; `Err(name)` names the first symbol without a value.
    ///
    /// # Errors
    /// When a symbol has no value in `values` (pi and `#` angle constants need none).
    pub fn eval(&self, values: &dyn Fn(Name) -> Option<f64>) -> Result<f64, Name> {
        let mut cache: BTreeMap<Atom, f64> = BTreeMap::new();
        let mut total = 0.0;
        for (m, c) in self.0.terms() {
            let mut t = c.to_f64();
            for (a, e) in m.pairs() {
                let v = match cache.get(a) {
                    Some(v) => *v,
                    None => {
                        let v = match *a {
                            Atom::Sym(n) => value_of(n, values)?,
                            Atom::Cos(n) => value_of(n, values)?.cos(),
                            Atom::Sin(n) => value_of(n, values)?.sin(),
                        };
                        cache.insert(*a, v);
                        v
                    }
                };
                t *= v.powi(*e as i32);
            }
            total += t;
        }
        Ok(total)
    }
}

/// `(cos, sin)` of `a + b` from those of `a` and of `b` (the addition theorems).
fn angle_sum(a: &(TrigPoly, TrigPoly), b: &(TrigPoly, TrigPoly)) -> (TrigPoly, TrigPoly) {
    (&(&a.0 * &b.0) - &(&a.1 * &b.1), &(&a.0 * &b.1) + &(&a.1 * &b.0))
}

/// `(cos c, sin c)` of the constant angle `c = radians + frac * pi` (`0 <= frac < 1/2`) through a constant-angle
/// atom in normal form, or `None` when `c = 0`. The normal form is unique in the class `{+-c + n pi/2}`: positive
/// radians and a multiple of pi in `[0, 1/2)`, or, without radians, a multiple in `(0, 1/4]`; so equal constants,
/// complements and negations are one atom and cancel exactly.
fn constant_angle(radians: Q, frac: Q) -> Option<(TrigPoly, TrigPoly)> {
    if radians.is_zero() && frac.is_zero() {
        return None;
    }
    let atom = |r: Q, k: Q| {
        // sin(pi/4) = cos(pi/4) and sin(pi/6) = 1/2 exactly: one atom each (whose square the reduction knows),
        // so that `cos(pi/4)^2 + sin(pi/4)^2` is 1 and the exact algebra finds what rests on those values
        let pure = r.is_zero();
        let n = Name::constant_angle(r, k.clone());
        if pure && k == Q::new(1, 4) {
            (TrigPoly::cos(n), TrigPoly::cos(n))
        } else if pure && k == Q::new(1, 6) {
            (TrigPoly::cos(n), TrigPoly::constant(Q::new(1, 2)))
        } else {
            (TrigPoly::cos(n), TrigPoly::sin(n))
        }
    };
    if radians.is_zero() {
        let quarter = Q::new(1, 4);
        if frac > quarter {
            // c = pi/2 - c': (cos c, sin c) = (sin c', cos c')
            let (c, s) = atom(Q::zero(), Q::new(1, 2) - frac);
            return Some((s, c));
        }
        return Some(atom(Q::zero(), frac));
    }
    if radians.is_negative() {
        // the radians are taken positive, so that every angle of the class {+-c + n pi/2} is one atom:
        // without a multiple of pi, c = -c' (cos c = cos c', sin c = -sin c'); with one, c = pi/2 - c'
        // (cos c = sin c', sin c = cos c'), where c' = -radians + (1/2 - frac) pi
        if frac.is_zero() {
            let (c, s) = atom(-radians, frac);
            return Some((c, -s));
        }
        let (c, s) = atom(-radians, Q::new(1, 2) - frac);
        return Some((s, c));
    }
    Some(atom(radians, frac))
}

/// The value of a name: from `values`, or pi, or a constant angle's own value, or a cumulative angle's sum.
pub fn value_of(n: Name, values: &dyn Fn(Name) -> Option<f64>) -> Result<f64, Name> {
    if let Some(v) = values(n) {
        return Ok(v);
    }
    if let Some((i, k)) = n.angle_run() {
        return (i..=k).map(|j| value_of(Name::joint(j), values)).sum();
    }
    if n.as_str() == "pi" {
        return Ok(std::f64::consts::PI);
    }
    n.constant_angle_f64().ok_or(n)
}

impl Add for &TrigPoly {
    type Output = TrigPoly;
    fn add(self, rhs: &TrigPoly) -> TrigPoly {
        TrigPoly(self.0.clone() + rhs.0.clone())
    }
}
impl Sub for &TrigPoly {
    type Output = TrigPoly;
    fn sub(self, rhs: &TrigPoly) -> TrigPoly {
        TrigPoly(self.0.clone() - rhs.0.clone())
    }
}
impl Mul for &TrigPoly {
    type Output = TrigPoly;
    fn mul(self, rhs: &TrigPoly) -> TrigPoly {
        TrigPoly::reduce(&self.0 * &rhs.0)
    }
}
impl Neg for &TrigPoly {
    type Output = TrigPoly;
    fn neg(self) -> TrigPoly {
        TrigPoly(-self.0.clone())
    }
}
impl Add for TrigPoly {
    type Output = TrigPoly;
    fn add(self, rhs: TrigPoly) -> TrigPoly {
        TrigPoly(self.0 + rhs.0)
    }
}
impl Sub for TrigPoly {
    type Output = TrigPoly;
    fn sub(self, rhs: TrigPoly) -> TrigPoly {
        TrigPoly(self.0 - rhs.0)
    }
}
impl Neg for TrigPoly {
    type Output = TrigPoly;
    fn neg(self) -> TrigPoly {
        TrigPoly(-self.0)
    }
}
impl Mul for TrigPoly {
    type Output = TrigPoly;
    fn mul(self, rhs: TrigPoly) -> TrigPoly {
        &self * &rhs
    }
}

impl fmt::Display for TrigPoly {
    /// The expanded canonical form in the text notation (for messages and debugging; printers give nicer forms).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return f.write_str("0");
        }
        for (i, (m, c)) in self.0.terms().enumerate() {
            let neg = c.is_negative();
            if i > 0 {
                f.write_str(if neg { " - " } else { " + " })?;
            } else if neg {
                f.write_str("-")?;
            }
            let c = c.abs();
            let mut parts: Vec<String> = Vec::new();
            if !c.is_one() || m.is_one() {
                parts.push(c.to_string());
            }
            for (a, e) in m.pairs() {
                let base = match a {
                    Atom::Sym(n) => n.to_string(),
                    Atom::Cos(n) => format!("cos({n})"),
                    Atom::Sin(n) => format!("sin({n})"),
                };
                parts.push(if *e == 1 { base } else { format!("{base}^{e}") });
            }
            f.write_str(&parts.join("*"))?;
        }
        Ok(())
    }
}
impl fmt::Debug for TrigPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(s: &str) -> Name {
        Name::new(s).unwrap()
    }

    #[test]
    fn the_cosines_and_sines_of_pi_over_4_and_pi_over_6_are_known_exactly() {
        let pi = TrigPoly::sym(pi_name());
        let of = |k: i64, d: i64| TrigPoly::cos_sin_of(&pi.scale(&Q::new(k, d))).unwrap();
        let (c4, s4) = of(1, 4);
        assert_eq!(c4, s4, "sin(pi/4) = cos(pi/4)");
        assert_eq!(&c4 * &c4, TrigPoly::constant(Q::new(1, 2)));
        let (c6, s6) = of(1, 6);
        assert_eq!(s6, TrigPoly::constant(Q::new(1, 2)));
        assert_eq!(&c6 * &c6, TrigPoly::constant(Q::new(3, 4)));
        let (c3, s3) = of(1, 3);
        assert_eq!((c3, s3), (s6, c6.clone()), "pi/3 is the complement of pi/6");
        // sin(pi/12) = sin(pi/4 - pi/6) and 2 sin(pi/12) cos(pi/12) = sin(pi/6): pi/12 keeps its own atom, with
        // only Pythagoras known of it
        let (c12, s12) = of(1, 12);
        assert_eq!(&(&c12 * &c12) + &(&s12 * &s12), TrigPoly::one());
        assert_eq!(of(3, 4), (-&c4, c4.clone()));
        assert_eq!(&(&c4 * &c6).pow(2), &TrigPoly::constant(Q::new(3, 8)));
        let value = |p: &TrigPoly| p.eval(&|_| None).unwrap();
        assert!((value(&c4) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert!((value(&c6) - 0.75f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn pythagoras_is_zero_tested_exactly() {
        let (c, s) = (TrigPoly::cos(n("q1")), TrigPoly::sin(n("q1")));
        assert_eq!(&(&c * &c) + &(&s * &s), TrigPoly::one());
    }

    #[test]
    fn angle_sums_expand() {
        let angle = &TrigPoly::sym(n("q2")) + &TrigPoly::sym(n("q3"));
        let (c23, s23) = TrigPoly::cos_sin_of(&angle).unwrap();
        let (c2, s2, c3, s3) =
            (TrigPoly::cos(n("q2")), TrigPoly::sin(n("q2")), TrigPoly::cos(n("q3")), TrigPoly::sin(n("q3")));
        assert_eq!(c23, &(&c2 * &c3) - &(&s2 * &s3));
        assert_eq!(s23, &(&s2 * &c3) + &(&c2 * &s3));
        let half_pi = TrigPoly::sym(pi_name()).scale(&Q::new(-1, 2));
        assert_eq!(TrigPoly::cos_sin_of(&half_pi).unwrap(), (TrigPoly::zero(), TrigPoly::int(-1)));
    }

    #[test]
    fn a_constant_its_negative_and_its_complement_are_one_atom() {
        let pi = TrigPoly::sym(pi_name());
        let angle = |radians: Q, pi_multiple: Q| &TrigPoly::constant(radians) + &pi.scale(&pi_multiple);
        let of = |a: &TrigPoly| TrigPoly::cos_sin_of(a).unwrap();
        let (c, s) = of(&angle(Q::new(3, 10), Q::new(1, 4)));
        // pi/4 - 0.3 = pi/2 - (0.3 + pi/4); -0.3 - pi/4 its negative; 0.3 + 3pi/4 a quarter turn on
        assert_eq!(of(&angle(Q::new(-3, 10), Q::new(1, 4))), (s.clone(), c.clone()));
        assert_eq!(of(&angle(Q::new(-3, 10), Q::new(-1, 4))), (c.clone(), -&s));
        assert_eq!(of(&angle(Q::new(3, 10), Q::new(3, 4))), (-&s, c.clone()));
        assert_eq!(c.names().len(), 1, "one atom: {c:?}");
        // so identities between them hold exactly: cos^2(0.3 + pi/4) + cos^2(pi/4 - 0.3) = 1
        let (c_complement, _) = of(&angle(Q::new(-3, 10), Q::new(1, 4)));
        assert_eq!(&(&c * &c) + &(&c_complement * &c_complement), TrigPoly::one());
    }

    #[test]
    fn cumulative_angles_keep_their_meaning() {
        let (q1, q2, q3) = (Name::joint(1), Name::joint(2), Name::joint(3));
        let (t12, t123) = (Name::cumulative_angle(1, 2), Name::cumulative_angle(1, 3));
        let c = |x| TrigPoly::cos(x);
        let s = |x| TrigPoly::sin(x);
        // c123 expanded is the angle-sum formula's
        let sum = &(&TrigPoly::sym(q1) + &TrigPoly::sym(q2)) + &TrigPoly::sym(q3);
        assert_eq!(c(t123).expand_runs(), TrigPoly::cos_sin_of(&sum).unwrap().0);
        assert_eq!(c(t123).expanded_size(), 4);
        // d/dq2 c123 = -s123, d/dq3 c12 = 0
        assert_eq!(c(t123).diff(q2), -s(t123));
        assert!(c(t12).diff(q3).is_zero());
        // substituting a joint's angle opens the run
        let half = TrigPoly::int(1).scale(&Q::new(1, 2));
        let sub = s(t12).substitute(&|_| None, &|n| (n == q2).then(|| (TrigPoly::zero(), TrigPoly::one())));
        assert_eq!(sub, c(q1), "sin(q1 + pi/2) = cos q1");
        assert!(c(t12).substitute(&|_| None, &|n| (n == q3).then(|| (half.clone(), half.clone()))) == c(t12));
        // the value is the sum's
        let v = c(t123).eval(&|n| [0.1, 0.2, 0.3].get(n.joint_index()? - 1).copied()).unwrap();
        assert!((v - 0.6f64.cos()).abs() < 1e-15);
        assert_eq!(c(t123).names().into_iter().collect::<Vec<_>>(), vec![q1, q2, q3]);
        // names order after every other name, and print as their sum
        assert!(t12 < t123 && Name::raw("zz") < t12 && t12.as_str() == "q1+q2" && t123.as_str() == "q1+..+q3");
    }

    #[test]
    fn derivative_of_trig() {
        let q = n("q1");
        let f = &TrigPoly::sin(q) * &TrigPoly::sin(q);
        // d/dq sin^2 = 2 s c
        assert_eq!(f.diff(q), (&TrigPoly::sin(q) * &TrigPoly::cos(q)).scale(&Q::from(2)));
    }
}
