//! Exact fractions of trig polynomials in the arm's constant parameters (`L1`, `g`, `cos` of a constant twist):
//! the field the base-parameter elimination works in, so symbolic link lengths are handled like numbers.
//!
//! Kept in lowest terms only as far as exact division finds them: a denominator that divides the numerator, or a
//! number, is cleared; zero-testing is exact either way (a fraction is zero when its numerator is).

use crate::sym::{present, Expr, TrigPoly, Q};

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
        match num.exact_div(&den) {
            Some(q) => Fraction::from_poly(q),
            None => Fraction { num, den },
        }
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
        match self.as_poly() {
            Some(p) => present(p),
            None => Expr::div(present(&self.num), present(&self.den)),
        }
    }

    /// The value at the given symbols' values.
    ///
    /// # Errors
    /// The first symbol without a value.
    pub fn eval(&self, values: &dyn Fn(crate::sym::Name) -> Option<f64>) -> Result<f64, crate::sym::Name> {
        Ok(self.num.eval(values)? / self.den.eval(values)?)
    }
}
