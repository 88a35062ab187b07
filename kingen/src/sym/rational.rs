//! Exact rational numbers of any size.
//!
//! Most coefficients in a derivation are small, so a value is kept as a pair of `i64` while it fits and moves to
//! a big rational only when an operation would overflow: nothing is ever rounded or wrapped.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::{BigRational, Ratio};
use num_traits::{CheckedAdd, CheckedDiv, CheckedMul, CheckedSub, One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// An exact rational number.
#[derive(Clone, PartialEq, Eq)]
pub struct Q(Repr);

/// Always reduced, with a positive denominator, and `Small` whenever the value fits: so equal values have equal
/// representations, and `==` and `Hash` can compare the parts directly.
#[derive(Clone, PartialEq, Eq)]
enum Repr {
    Small(Ratio<i64>),
    Big(Box<BigRational>),
}

impl std::hash::Hash for Q {
    /// The parts of the normal form. (`Ratio`'s own hash walks a continued fraction with a division per step, to
    /// agree for unreduced values, which never occur here: it was a fifth of a seven-joint dynamics derivation.)
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        match &self.0 {
            Repr::Small(r) => {
                h.write_i64(*r.numer());
                h.write_i64(*r.denom());
            }
            Repr::Big(b) => {
                b.numer().hash(h);
                b.denom().hash(h);
            }
        }
    }
}

impl Q {
    /// Zero.
    #[must_use]
    pub fn zero() -> Q {
        Q(Repr::Small(Ratio::from_integer(0)))
    }
    /// One.
    #[must_use]
    pub fn one() -> Q {
        Q::from(1)
    }
    /// `num / den`; panics if `den == 0` (a programming error, never reached from user input).
    #[must_use]
    pub fn new(num: i64, den: i64) -> Q {
        assert!(den != 0, "zero denominator");
        Q(Repr::Small(Ratio::new(num, den)))
    }
    fn from_big(r: BigRational) -> Q {
        match (r.numer().to_i64(), r.denom().to_i64()) {
            (Some(n), Some(d)) if n != i64::MIN && d != i64::MIN => Q(Repr::Small(Ratio::new_raw(n, d))),
            _ => Q(Repr::Big(Box::new(r))),
        }
    }
    fn big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(r) => BigRational::new_raw(BigInt::from(*r.numer()), BigInt::from(*r.denom())),
            Repr::Big(b) => (**b).clone(),
        }
    }
    /// Parses a decimal literal such as `0.4318`, `17`, `1e-3` or `2.5E2` exactly (no float rounding).
    pub fn parse_decimal(s: &str) -> Option<Q> {
        let (mantissa, exp) = match s.find(['e', 'E']) {
            Some(i) => (&s[..i], s[i + 1..].parse::<i32>().ok()?),
            None => (s, 0),
        };
        let (neg, mantissa) = match mantissa.strip_prefix('-') {
            Some(m) => (true, m),
            None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
        };
        let (int, frac) = match mantissa.split_once('.') {
            Some((i, f)) => (i, f),
            None => (mantissa, ""),
        };
        if int.is_empty() && frac.is_empty() {
            return None;
        }
        if !int.bytes().chain(frac.bytes()).all(|b| b.is_ascii_digit()) {
            return None;
        }
        let digits: BigInt = format!("{int}{frac}").parse().ok()?;
        let scale = exp - i32::try_from(frac.len()).ok()?;
        let ten = BigInt::from(10);
        let mut r = BigRational::from_integer(digits);
        if scale >= 0 {
            r *= BigRational::from_integer(num_traits::pow(ten, scale as usize));
        } else {
            r /= BigRational::from_integer(num_traits::pow(ten, (-scale) as usize));
        }
        if neg {
            r = -r;
        }
        Some(Q::from_big(r))
    }
    /// True for zero.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        match &self.0 {
            Repr::Small(r) => r.is_zero(),
            Repr::Big(b) => b.is_zero(),
        }
    }
    /// True for one.
    #[must_use]
    pub fn is_one(&self) -> bool {
        matches!(&self.0, Repr::Small(r) if r.is_one())
    }
    /// True for minus one.
    #[must_use]
    pub fn is_minus_one(&self) -> bool {
        matches!(&self.0, Repr::Small(r) if *r.numer() == -1 && *r.denom() == 1)
    }
    /// True below zero.
    #[must_use]
    pub fn is_negative(&self) -> bool {
        match &self.0 {
            Repr::Small(r) => r.is_negative(),
            Repr::Big(b) => b.is_negative(),
        }
    }
    /// True for an integer.
    #[must_use]
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(r) => r.is_integer(),
            Repr::Big(b) => b.is_integer(),
        }
    }
    /// The value as an `i64` when it is an integer that fits.
    #[must_use]
    pub fn to_i64(&self) -> Option<i64> {
        match &self.0 {
            Repr::Small(r) if r.is_integer() => Some(*r.numer()),
            _ => None,
        }
    }
    /// Absolute value.
    #[must_use]
    pub fn abs(&self) -> Q {
        if self.is_negative() {
            -self.clone()
        } else {
            self.clone()
        }
    }
    /// The nearest `f64`.
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        // exact operands give one rounding, in the division; num-rational rounds larger ones correctly
        // (`1/10^24` is `1e-24`, not `1.0000000000000001e-24`)
        const EXACT: i64 = 1 << 53;
        match &self.0 {
            Repr::Small(r) if r.numer().abs() <= EXACT && *r.denom() <= EXACT => *r.numer() as f64 / *r.denom() as f64,
            Repr::Small(r) => r.to_f64().unwrap_or(f64::NAN),
            Repr::Big(b) => b.to_f64().unwrap_or(f64::NAN),
        }
    }
    /// The exact value of a finite `f64`.
    #[must_use]
    pub fn from_f64(x: f64) -> Option<Q> {
        BigRational::from_float(x).map(Q::from_big)
    }
    /// Numerator and denominator (denominator positive).
    #[must_use]
    pub fn parts(&self) -> (BigInt, BigInt) {
        let b = self.big();
        (b.numer().clone(), b.denom().clone())
    }
    /// The integer power `self^e` (negative `e` inverts; panics on `0^-k`).
    #[must_use]
    pub fn pow(&self, e: i32) -> Q {
        let mut out = Q::one();
        let base = if e < 0 { Q::one() / self.clone() } else { self.clone() };
        for _ in 0..e.unsigned_abs() {
            out = out * base.clone();
        }
        out
    }
    /// The exact decimal expansion when the denominator is `2^a 5^b` (`0.5`, `-1.5707963267948966`), else `None`.
    #[must_use]
    pub fn decimal_text(&self) -> Option<String> {
        let (n, d) = self.parts();
        if d == BigInt::from(1) {
            return Some(n.to_string());
        }
        let (two, five) = (BigInt::from(2), BigInt::from(5));
        let mut rest = d.clone();
        let (mut twos, mut fives) = (0usize, 0usize);
        while (&rest % &two).is_zero() {
            rest /= &two;
            twos += 1;
        }
        while (&rest % &five).is_zero() {
            rest /= &five;
            fives += 1;
        }
        if !rest.is_one() {
            return None;
        }
        let digits = twos.max(fives);
        let scaled = n.magnitude() * (num_traits::pow(BigInt::from(10).magnitude().clone(), digits) / d.magnitude());
        let text = format!("{:0>width$}", scaled.to_string(), width = digits + 1);
        let (int, frac) = text.split_at(text.len() - digits);
        let sign = if self.is_negative() { "-" } else { "" };
        Some(format!("{sign}{int}.{frac}"))
    }
    /// The integer `n`.
    #[must_use]
    pub fn from_bigint(n: BigInt) -> Q {
        Q::from_big(BigRational::from_integer(n))
    }
    /// The largest integer not above `self`.
    #[must_use]
    pub fn floor(&self) -> BigInt {
        let (n, d) = self.parts();
        n.div_floor(&d)
    }
    /// Greatest common divisor of two rationals: `gcd(a/b, c/d) = gcd(a, c) / lcm(b, d)`, positive.
    #[must_use]
    pub fn gcd(&self, other: &Q) -> Q {
        let (a, b) = self.parts();
        let (c, d) = other.parts();
        Q::from_big(BigRational::new(a.gcd(&c), b.lcm(&d)))
    }
}

impl From<i64> for Q {
    fn from(n: i64) -> Q {
        Q(Repr::Small(Ratio::from_integer(n)))
    }
}

impl Default for Q {
    fn default() -> Q {
        Q::zero()
    }
}

macro_rules! binop {
    ($trait:ident, $method:ident, $checked:ident, $op:tt) => {
        impl $trait for Q {
            type Output = Q;
            fn $method(self, rhs: Q) -> Q {
                if let (Repr::Small(a), Repr::Small(b)) = (&self.0, &rhs.0) {
                    if let Some(r) = a.$checked(b) {
                        return Q(Repr::Small(r));
                    }
                }
                Q::from_big(self.big() $op rhs.big())
            }
        }
        impl<'a> $trait<&'a Q> for &'a Q {
            type Output = Q;
            fn $method(self, rhs: &Q) -> Q {
                if let (Repr::Small(a), Repr::Small(b)) = (&self.0, &rhs.0) {
                    if let Some(r) = a.$checked(b) {
                        return Q(Repr::Small(r));
                    }
                }
                Q::from_big(self.big() $op rhs.big())
            }
        }
    };
}
binop!(Add, add, checked_add, +);
binop!(Sub, sub, checked_sub, -);
binop!(Mul, mul, checked_mul, *);
binop!(Div, div, checked_div, /);

impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        match self.0 {
            Repr::Small(r) if *r.numer() != i64::MIN => Q(Repr::Small(-r)),
            _ => Q::from_big(-self.big()),
        }
    }
}

impl PartialOrd for Q {
    fn partial_cmp(&self, other: &Q) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Q {
    fn cmp(&self, other: &Q) -> Ordering {
        match (&self.0, &other.0) {
            (Repr::Small(a), Repr::Small(b)) => (i128::from(*a.numer()) * i128::from(*b.denom()))
                .cmp(&(i128::from(*b.numer()) * i128::from(*a.denom()))),
            _ => self.big().cmp(&other.big()),
        }
    }
}

impl fmt::Display for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small(r) if r.is_integer() => write!(f, "{}", r.numer()),
            Repr::Small(r) => write!(f, "{}/{}", r.numer(), r.denom()),
            Repr::Big(b) if b.is_integer() => write!(f, "{}", b.numer()),
            Repr::Big(b) => write!(f, "{}/{}", b.numer(), b.denom()),
        }
    }
}
impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_to_f64_is_correctly_rounded() {
        assert_eq!(Q::new(1, 1_000_000_000_000).pow(2).to_f64(), 1e-24);
        assert_eq!(Q::new(-7, 3).to_f64(), -7.0 / 3.0);
        assert_eq!(Q::zero().to_f64(), 0.0);
        // every finite double is a rational with a large denominator: it must come back exactly
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..2000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if v.is_finite() {
                assert_eq!(Q::from_f64(v).unwrap().to_f64(), v, "{v:e}");
            }
        }
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(Q::parse_decimal("0.4318"), Some(Q::new(4318, 10000)));
        assert_eq!(Q::parse_decimal("-1.5e2"), Some(Q::from(-150)));
        assert_eq!(Q::parse_decimal("2E-3"), Some(Q::new(2, 1000)));
        assert_eq!(Q::parse_decimal("abc"), None);
        assert_eq!(Q::parse_decimal("."), None);
    }

    #[test]
    fn overflow_moves_to_big_and_back() {
        let big = Q::from(i64::MAX) * Q::from(i64::MAX);
        assert!(big > Q::from(i64::MAX));
        let back = big / Q::from(i64::MAX);
        assert_eq!(back, Q::from(i64::MAX));
        assert!(matches!(back.0, Repr::Small(_)));
    }

    #[test]
    fn gcd_of_rationals() {
        assert_eq!(Q::new(2, 3).gcd(&Q::new(4, 9)), Q::new(2, 9));
    }
}
