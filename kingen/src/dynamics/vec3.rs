//! Three-vectors and 3x3 matrices of canonical trig polynomials: the little linear algebra both derivations use.

use crate::sym::{TrigPoly, Q};

/// A column vector.
pub(crate) type V3 = [TrigPoly; 3];
/// A matrix, row-major.
pub(crate) type M3 = [[TrigPoly; 3]; 3];

pub(crate) fn zero() -> V3 {
    std::array::from_fn(|_| TrigPoly::zero())
}

pub(crate) fn add(a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| &a[i] + &b[i])
}

pub(crate) fn sub(a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| &a[i] - &b[i])
}

pub(crate) fn neg(a: &V3) -> V3 {
    std::array::from_fn(|i| -&a[i])
}

/// `k * a` for a polynomial `k`.
pub(crate) fn times(k: &TrigPoly, a: &V3) -> V3 {
    std::array::from_fn(|i| k * &a[i])
}

/// `k * a` for a rational `k`.
pub(crate) fn scale(k: &Q, a: &V3) -> V3 {
    std::array::from_fn(|i| a[i].scale(k))
}

/// The sum of products `sum x_k y_k`, adding the products before a single reduction-free pass.
pub(crate) fn dot(a: &V3, b: &V3) -> TrigPoly {
    sum_of_products(&[(&a[0], &b[0]), (&a[1], &b[1]), (&a[2], &b[2])])
}

pub(crate) fn cross(a: &V3, b: &V3) -> V3 {
    [
        sum_of_products(&[(&a[1], &b[2])]) - sum_of_products(&[(&a[2], &b[1])]),
        sum_of_products(&[(&a[2], &b[0])]) - sum_of_products(&[(&a[0], &b[2])]),
        sum_of_products(&[(&a[0], &b[1])]) - sum_of_products(&[(&a[1], &b[0])]),
    ]
}

/// `m v`.
pub(crate) fn mul(m: &M3, v: &V3) -> V3 {
    std::array::from_fn(|i| dot(&m[i], v))
}

/// `m^T v`.
pub(crate) fn mul_t(m: &M3, v: &V3) -> V3 {
    std::array::from_fn(|i| sum_of_products(&[(&m[0][i], &v[0]), (&m[1][i], &v[1]), (&m[2][i], &v[2])]))
}

/// `sum x_k y_k`, skipping zero factors.
pub(crate) fn sum_of_products(pairs: &[(&TrigPoly, &TrigPoly)]) -> TrigPoly {
    let mut out = TrigPoly::zero();
    for (x, y) in pairs {
        if x.is_zero() || y.is_zero() {
            continue;
        }
        out = out + (*x * *y);
    }
    out
}
