//! Exact fractions of trig polynomials in the arm's constant parameters (`L1`, `g`, `cos` of a constant twist):
//! the field the base-parameter elimination works in, so symbolic link lengths are handled like numbers.
//!
//! Kept in lowest terms only as far as cheap steps find them: a number, `cos(pi/4)` or `cos(pi/6)` (square roots
//! with rational squares) in a monomial denominator, a monomial and a number common to both parts, and a
//! denominator that divides the numerator (tried on small fractions only) are cleared; zero-testing is exact
//! either way (a fraction is zero when its numerator is).

use crate::sym::{present, Atom, Expr, Mono, Poly, TrigPoly, Q};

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
        if self.num.poly().terms().all(|(_, c)| c.is_negative()) {
            return Expr::Neg(Box::new(Expr::div(present(&-&self.num), present(&self.den))));
        }
        Expr::div(present(&self.num), present(&self.den))
    }

    /// The value at the given symbols' values.
    ///
    /// # Errors
    /// The first symbol without a value.
    pub fn eval(&self, values: &dyn Fn(crate::sym::Name) -> Option<f64>) -> Result<f64, crate::sym::Name> {
        Ok(self.num.eval(values)? / self.den.eval(values)?)
    }
}
