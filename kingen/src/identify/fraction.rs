//! Exact fractions of trig polynomials in the arm's constant parameters (`L1`, `g`, `cos` of a constant twist):
//! the field the base-parameter elimination works in, so symbolic link lengths are handled like numbers.
//!
//! Kept in lowest terms only as far as cheap steps find them: a number, `cos(pi/4)` or `cos(pi/6)` (square roots
//! with rational squares) in a monomial denominator, the sines of a constant angle common to both parts (with
//! `1 - cos^2` counted as `sin^2`, which the canonical form writes out), a monomial and a number common to both
//! parts, and a denominator that divides the numerator (tried on small fractions only) are cleared; zero-testing
//! is exact either way (a fraction is zero when its numerator is). Printed, each part shows its `1 - cos^2`
//! factors as `sin^2`.

use crate::sym::{present, Atom, Expr, Mono, Name, Poly, TrigPoly, Q};
use std::collections::BTreeMap;

/// The largest product of the two parts' term counts for which a fraction tries the exact division.
const EXACT_DIVISION_LIMIT: usize = 64;

/// `num / den`, `den` never zero.
#[derive(Clone, Debug, PartialEq)]
pub struct Fraction {
    num: TrigPoly,
    den: TrigPoly,
}

impl Fraction {
    /// A polynomial.
    #[must_use]
    pub fn from_poly(p: TrigPoly) -> Fraction {
        Fraction { num: p, den: TrigPoly::one() }
    }

    /// A rational number.
    #[must_use]
    pub fn constant(q: Q) -> Fraction {
        Fraction::from_poly(TrigPoly::constant(q))
    }

    fn new(num: TrigPoly, den: TrigPoly) -> Fraction {
        debug_assert!(!den.is_zero(), "a fraction's denominator is never zero");
        if num.is_zero() {
            return Fraction::from_poly(num);
        }
        if let Some(k) = den.as_constant() {
            return Fraction::from_poly(num.scale(&(Q::one() / k)));
        }
        // a denominator's cos(pi/4) and cos(pi/6) are square roots with rational squares: multiplied out
        // (1/cos(pi/4) = 2 cos(pi/4)), so that a monomial denominator clears
        let roots: Vec<Atom> = match den.poly().terms().collect::<Vec<_>>()[..] {
            [(m, _)] => {
                m.pairs().iter().filter(|(a, e)| e % 2 == 1 && a.known_square().is_some()).map(|(a, _)| *a).collect()
            }
            _ => Vec::new(),
        };
        if !roots.is_empty() {
            let by =
                TrigPoly::reduce(Poly::term(Q::one(), Mono::from_pairs(roots.into_iter().map(|a| (a, 1)).collect())));
            return Fraction::new(&num * &by, &den * &by);
        }
        let (num, den) = sines_cancelled(num, den);
        // what divides every term of both parts is cancelled (a monomial, the denominator's numeric content), and
        // the denominator's first coefficient made positive
        let (_, in_num) = num.poly().content();
        let (content, in_den) = den.poly().content();
        let common = in_num.gcd(&in_den);
        let negative = den.poly().terms().next().is_some_and(|(_, c)| c.is_negative());
        let content = if negative { -content } else { content };
        let (num, den) = if common.is_one() && content.is_one() {
            (num, den)
        } else {
            (
                TrigPoly::reduce(num.poly().div_term(&content, &common)),
                TrigPoly::reduce(den.poly().div_term(&content, &common)),
            )
        };
        // the exact division goes through half-angle polynomials, whose size is a power of the degrees: past a
        // small size it is not tried (the fraction stays as it is, as exact), or a robot with a few constant
        // twists spent minutes there
        if num.poly().len() * den.poly().len() > EXACT_DIVISION_LIMIT {
            return Fraction { num, den };
        }
        match num.exact_div(&den) {
            Some(q) => Fraction::from_poly(q),
            None => Fraction { num, den },
        }
    }

    /// The number of terms of the numerator and the denominator: how costly it is to divide by.
    #[must_use]
    pub fn size(&self) -> usize {
        self.num.poly().len() + self.den.poly().len()
    }

    /// True for zero.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// The polynomial, when the denominator is one.
    #[must_use]
    pub fn as_poly(&self) -> Option<&TrigPoly> {
        (self.den.as_constant() == Some(Q::one())).then_some(&self.num)
    }

    /// The number, when it is one.
    #[must_use]
    pub fn as_constant(&self) -> Option<Q> {
        self.as_poly().and_then(TrigPoly::as_constant)
    }

    /// `self * other`.
    #[must_use]
    pub fn mul(&self, other: &Fraction) -> Fraction {
        Fraction::new(&self.num * &other.num, &self.den * &other.den)
    }

    /// `self - other`.
    #[must_use]
    pub fn sub(&self, other: &Fraction) -> Fraction {
        if self.den == other.den {
            return Fraction::new(&self.num - &other.num, self.den.clone());
        }
        Fraction::new(&(&self.num * &other.den) - &(&other.num * &self.den), &self.den * &other.den)
    }

    /// `self / other`; `None` when `other` is zero.
    #[must_use]
    pub fn div(&self, other: &Fraction) -> Option<Fraction> {
        (!other.is_zero()).then(|| Fraction::new(&self.num * &other.den, &self.den * &other.num))
    }

    /// `-self`.
    #[must_use]
    pub fn neg(&self) -> Fraction {
        Fraction { num: -&self.num, den: self.den.clone() }
    }

    /// The value as an expression, each part presented in textbook form.
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        if let Some(p) = self.as_poly() {
            return present(p);
        }
        // a numerator of negative terms only is written with its sign in front: `- 3/cos(0.3)^2`, not `(-3)/..`
        let negative = self.num.poly().terms().all(|(_, c)| c.is_negative()) || signed_in_front(&with_sines(&self.num));
        if negative {
            return Expr::Neg(Box::new(Expr::div(with_sines(&-&self.num), with_sines(&self.den))));
        }
        Expr::div(with_sines(&self.num), with_sines(&self.den))
    }

    /// The value at the given symbols' values.
    ///
    /// # Errors
    /// The first symbol without a value.
    pub fn eval(&self, values: &dyn Fn(crate::sym::Name) -> Option<f64>) -> Result<f64, crate::sym::Name> {
        Ok(self.num.eval(values)? / self.den.eval(values)?)
    }
}

/// The constant angles whose cosine `p` holds (the ones `1 - cos^2` may divide).
fn cosine_angles(p: &TrigPoly) -> Vec<Name> {
    p.poly()
        .atoms()
        .into_iter()
        .filter_map(|a| match a {
            Atom::Cos(n) if n.has_own_value() && a.known_square().is_none() => Some(n),
            _ => None,
        })
        .collect()
}

/// `p / (1 - cos(a)^2)` when it divides exactly, as a polynomial in `cos(a)` (the canonical form writes
/// `sin(a)^2` so): `p = sum P_k c^k = (1 - c^2) sum Q_k c^k` gives `Q_k = P_k + Q_(k-2)`, and the two
/// coefficients past the quotient's degree must vanish.
fn over_sine_square(p: &TrigPoly, a: Name) -> Option<TrigPoly> {
    let c = Atom::Cos(a);
    let mut by_power: BTreeMap<u32, Poly<Atom>> = BTreeMap::new();
    for (m, k) in p.poly().terms() {
        let e = m.exponent(&c);
        let rest = if e == 0 { m.clone() } else { m.div(&Mono::from_pairs(vec![(c, e)])).expect("c^e divides m") };
        by_power.entry(e).or_insert_with(Poly::zero).add_term(k.clone(), rest);
    }
    let degree = *by_power.keys().next_back()? as usize;
    if degree < 2 {
        return None;
    }
    let mut q: Vec<Poly<Atom>> = Vec::with_capacity(degree + 1);
    for k in 0..=degree {
        let mut qk = by_power.get(&(k as u32)).cloned().unwrap_or_else(Poly::zero);
        if k >= 2 {
            qk.add_scaled(&Q::one(), &Mono::one(), &q[k - 2]);
        }
        q.push(qk);
    }
    if !q[degree - 1].is_zero() || !q[degree].is_zero() {
        return None;
    }
    let mut out = Poly::zero();
    for (k, qk) in q.iter().enumerate().take(degree - 1) {
        let ck = if k == 0 { Mono::one() } else { Mono::from_pairs(vec![(c, k as u32)]) };
        out.add_scaled(&Q::one(), &ck, qk);
    }
    Some(TrigPoly::reduce(out))
}

/// `p` as `sin(a)^k q`: the power of `sin(a)` it holds, `1 - cos(a)^2` counting twice, and the rest. A sine
/// divides `p` exactly when `1 - cos(a)^2` divides `p sin(a)` (the canonical form has no `sin(a)^2`), which finds
/// it also where a term holds it as `1 - cos(a)^2`.
fn sine_power(p: &TrigPoly, a: Name) -> (u32, TrigPoly) {
    let sine = TrigPoly::sin(a);
    let (mut power, mut rest) = (0, p.clone());
    loop {
        if let Some(q) = over_sine_square(&rest, a) {
            (power, rest) = (power + 2, q);
        } else if let Some(q) = over_sine_square(&(&rest * &sine), a) {
            (power, rest) = (power + 1, q);
        } else {
            return (power, rest);
        }
    }
}

/// The sines of a constant angle common to both parts cancelled: `(1 - cos(0.3)^2) / (cos(0.3) sin(0.3))` is
/// `sin(0.3) / cos(0.3)` (the canonical form writes `sin^2` as `1 - cos^2`, which the monomial cancellation
/// cannot see). Only angles whose sine is a factor of one part are tried, which is cheap to test.
fn sines_cancelled(mut num: TrigPoly, mut den: TrigPoly) -> (TrigPoly, TrigPoly) {
    let sine_factor = |p: &TrigPoly, a: Name| p.poly().content().1.exponent(&Atom::Sin(a)) > 0;
    let in_den = cosine_angles(&den);
    let mut angles = cosine_angles(&num);
    angles.extend(in_den.iter().copied());
    angles.sort();
    angles.dedup();
    for a in angles {
        // a sine factor of either part, or a cosine in both (`1 - cos^2` may divide each)
        let both = in_den.contains(&a) && num.poly().atoms().contains(&Atom::Cos(a));
        if !both && !sine_factor(&num, a) && !sine_factor(&den, a) {
            continue;
        }
        let ((pn, rn), (pd, rd)) = (sine_power(&num, a), sine_power(&den, a));
        let cancelled = pn.min(pd);
        if cancelled == 0 {
            continue;
        }
        let sine = TrigPoly::sin(a);
        num = &rn * &sine.pow(pn - cancelled);
        den = &rd * &sine.pow(pd - cancelled);
    }
    (num, den)
}

/// An expression that prints with a minus sign in front (`-sin(a)^2`, `-2*x`).
fn signed_in_front(e: &Expr) -> bool {
    match e {
        Expr::Neg(_) => true,
        Expr::Num(q) => q.is_negative(),
        Expr::Mul(fs) => fs.first().is_some_and(signed_in_front),
        _ => false,
    }
}

/// A part of a fraction presented, with the powers of `1 - cos(a)^2` it holds written as `sin(a)^2`.
fn with_sines(p: &TrigPoly) -> Expr {
    let mut rest = p.clone();
    let mut sines = Vec::new();
    for a in cosine_angles(p) {
        let mut k = 0;
        while let Some(q) = over_sine_square(&rest, a) {
            rest = q;
            k += 2;
        }
        if k > 0 {
            sines.push(Expr::pow(Expr::Sin(crate::sym::Angle::single(a)), k));
        }
    }
    let rest = with_sine_pairs(&rest);
    if sines.is_empty() {
        return rest;
    }
    sines.push(rest);
    Expr::mul(sines)
}

/// A polynomial presented with each pair of terms `k m cos(a)^2 - k m` written `-k m sin(a)^2`
/// (`0.08*cos(0.3)^2 - 0.08` is `-0.08*sin(0.3)^2`).
fn with_sine_pairs(p: &TrigPoly) -> Expr {
    let mut rest = p.poly().clone();
    let mut pairs = Vec::new();
    for a in cosine_angles(p) {
        let c2 = Mono::from_pairs(vec![(Atom::Cos(a), 2)]);
        let found: Vec<(Mono<Atom>, Q)> = rest
            .terms()
            .filter_map(|(m, k)| {
                let base = m.div(&c2)?;
                (base.exponent(&Atom::Cos(a)) == 0 && rest.coeff(&base) == -k.clone()).then(|| (base, k.clone()))
            })
            .collect();
        for (base, k) in found {
            rest.add_term(-k.clone(), base.mul(&c2));
            rest.add_term(k.clone(), base.clone());
            let sine_square = Expr::pow(Expr::Sin(crate::sym::Angle::single(a)), 2);
            pairs.push(Expr::mul(vec![present(&TrigPoly::reduce(Poly::term(-k, base))), sine_square]));
        }
    }
    if pairs.is_empty() {
        return present(p);
    }
    let rest = TrigPoly::reduce(rest);
    let mut terms = if rest.is_zero() { Vec::new() } else { vec![present(&rest)] };
    terms.extend(pairs);
    Expr::add(terms)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{text, Name};

    fn twist() -> Name {
        Name::constant_angle(Q::from(3) / Q::from(10), Q::zero())
    }

    #[test]
    fn the_sines_of_a_constant_angle_cancel() {
        let a = twist();
        let (c, s) = (TrigPoly::cos(a), TrigPoly::sin(a));
        // (1 - cos^2) / (cos sin) is sin / cos
        let f = Fraction::new(&TrigPoly::one() - &(&c * &c), &c * &s);
        assert_eq!(f, Fraction { num: s.clone(), den: c.clone() });
        // (1 - cos^2)^2 in a denominator is sin^4: 7/(cos sin (1 - cos^2)^2) keeps its value and is written so
        let square = &TrigPoly::one() - &(&c * &c);
        let g = Fraction::new(TrigPoly::int(7), &(&c * &s) * &(&square * &square));
        assert_eq!(text(&g.to_expr()), "7/(sin(0.3)^5*cos(0.3))", "{g:?}");
        let v = |_: Name| None;
        let (x, y) = (0.3f64.cos(), 0.3f64.sin());
        assert!((g.eval(&v).unwrap() - 7.0 / (x * y.powi(5))).abs() < 1e-9);
        // a sine that a term holds as 1 - cos^2 is found: (x (1 - cos^2) + y cos sin) / (cos sin) = (x sin + y cos) / cos
        let (x, y) = (TrigPoly::sym(Name::new("x").unwrap()), TrigPoly::sym(Name::new("y").unwrap()));
        let hidden = Fraction::new(&(&x * &square) + &(&(&y * &c) * &s), &c * &s);
        assert_eq!(hidden, Fraction { num: &(&x * &s) + &(&y * &c), den: c.clone() });
        // printed, k cos^2 - k is -k sin^2
        assert_eq!(text(&with_sines(&(&(&c * &c).scale(&Q::from(3)) - &TrigPoly::int(2)))), "3*cos(0.3)^2 - 2");
        assert_eq!(text(&with_sines(&(&(&c * &c) - &(&TrigPoly::one() + &x)))), "-x - sin(0.3)^2");
        // a numerator that 1 - cos^2 does not divide is left as it was
        let h = Fraction::new(&TrigPoly::one() - &c, &c * &s);
        assert_eq!(h, Fraction { num: &TrigPoly::one() - &c, den: &c * &s });
    }
}
