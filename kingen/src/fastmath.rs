//! Branch-free, allocation-free, dependency-free `sincos` and `atan2` for generated kernels.
//!
//! This file is self-contained on purpose: its source text is also pasted
//! verbatim into generated `no_std` modules. It uses only `core` arithmetic and
//! bit operations (`to_bits`/`from_bits`), has no `if`/`match`/loops, and every
//! private item carries a `sincos_`/`SINCOS_` prefix to avoid name clashes.
//!
//! # Method
//!
//! 1. **Quadrant:** `k = round(x * 2/pi)` via the magic-constant trick: adding
//!    `1.5 * 2^52` forces the fraction bits out of the significand under
//!    round-to-nearest-even, so `t - 1.5*2^52` is `k` as an `f64` and the low
//!    two bits of `t.to_bits()` are `k mod 4` (two's complement for `k < 0`).
//! 2. **Cody–Waite reduction:** `x - k*pi/2` with pi/2 split as in fdlibm's
//!    `__ieee754_rem_pio2`: three 33-bit parts (so `k * part` is exact for
//!    `|k| < 2^20`) plus a 53-bit tail, ~150 bits of pi/2 in all. The
//!    subtractions are exact under heavy cancellation (Sterbenz) and otherwise
//!    satisfy the Fast2Sum precondition, so their rounding errors are
//!    recovered exactly and the reduced argument comes out as a double-double
//!    `r + y` accurate to ~2^-100 *relative to `r`*, even for the doubles
//!    closest to a multiple of pi/2 (e.g. `x = 45.553093477052`, where
//!    `|r| ~ 2^-60.5`).
//! 3. **Kernels:** on `[-pi/4, pi/4]`, the minimax polynomials of fdlibm's
//!    `__kernel_sin(r, y)` / `__kernel_cos(r, y)` (degree 13 odd / degree 14
//!    even, approximation error below 2^-58), including their first-order
//!    use of the tail `y` and the exact compensation of `1 - r^2/2` in cos,
//!    evaluated in Estrin form (shorter dependency chains than Horner, which
//!    matters in straight-line code). Result: below 0.8 ulp max error
//!    against the exact value (`std`/glibc measures 0.51-0.56), hence at most
//!    1-2 ulp from `std`. The `f32` variant uses FreeBSD's shorter
//!    `__kernel_sindf` / `__kernel_cosdf` (evaluated in `f64`, error below
//!    2^-34).
//! 4. **Quadrant fix-up:** `(sin, cos)` of `x` is
//!    `(s, c), (c, -s), (-s, -c), (-c, s)` for `k mod 4 = 0..3`: the swap is
//!    an integer bit-mask select on the bit patterns and the negations are
//!    sign-bit xors, so the whole function is straight-line code.
//!
//! `atan2` (see [`atan2_f64`]) folds the octant into the argument of one division and one
//! polynomial, then adds the octant's multiple of pi/4 from a table.
//!
//! The kernels' polynomials are written as multiply-adds ([`sincos_mul_add`]):
//! fused (one rounding, and half the dependent steps) where the target has
//! them, `a * b + c` otherwise; the error budgets above hold for both, and the
//! range reduction never fuses, so its exactness does not depend on it. Copied
//! into a `no_std` module (where `f64::mul_add` is not available) the helper is
//! always `a * b + c`.

/// `1.5 * 2^52`: adding then subtracting it rounds an `f64` of magnitude
/// `< 2^51` to the nearest integer (ties to even), leaving the integer in
/// the low significand bits.
const SINCOS_ROUND_MAGIC: f64 = 6755399441055744.0;
/// `2/pi` rounded to `f64`.
const SINCOS_INV_PIO2: f64 = core::f64::consts::FRAC_2_PI;
/// First 33 bits of pi/2 (`0x3FF921FB_54400000`).
const SINCOS_PIO2_1: f64 = 1.5707963267341256;
/// Next 33 bits of pi/2 (`0x3DD0B461_1A600000`).
const SINCOS_PIO2_2: f64 = 6.077100506303966e-11;
/// Next 33 bits of pi/2 (`0x3BA3198A_2E000000`).
const SINCOS_PIO2_3: f64 = 2.0222662487111665e-21;
/// pi/2 minus the three parts above, rounded to `f64` (`0x397B839A_252049C1`).
const SINCOS_PIO2_3T: f64 = 8.4784276603689e-32;
/// Sign bit of an `f64`.
const SINCOS_SIGN_64: u64 = 1 << 63;
/// pi/2 minus [`SINCOS_PIO2_1`], rounded to `f64` (two-part split for `f32`).
const SINCOS_PIO2_1T: f64 = 6.077100506506192e-11;

/// `a * b + c`: one fused multiply-add where the target has them (x86-64 with
/// `fma`, as `-C target-cpu=native` gives on this decade's CPUs; every
/// aarch64), else a product and a sum.
#[inline(always)]
fn sincos_mul_add(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(any(target_feature = "fma", target_arch = "aarch64"))]
    let fused = a.mul_add(b, c);
    #[cfg(not(any(target_feature = "fma", target_arch = "aarch64")))]
    let fused = a * b + c;
    fused
}

/// Sine and cosine of `x` (radians), returned as `(sin x, cos x)`.
///
/// Branch-free straight-line code (Cody–Waite reduction by pi/2 with a
/// 33/33/33/53-bit split of pi/2 into a double-double, fdlibm minimax
/// kernels, bit-mask quadrant fix-up); see the module docs.
///
/// Accuracy:
/// * `|x| <= 1e4` (documented and tested range): within 2 ulp of
///   `std`'s `f64::sin` / `f64::cos` and within `1e-15` absolute (measured:
///   max 1 ulp from `std`, < 0.8 ulp from the exact value, 1.1e-16 absolute).
///   `sincos_f64(-0.0) == (-0.0, 1.0)`; tiny and subnormal `x` give
///   `(x, 1.0)`.
/// * `|x| < 2^20 * pi/2 ~= 1.6e6`: the reduction stays exact in the same way,
///   so the same accuracy (measured max 1 ulp from `std`).
/// * `1.6e6 <= |x| <= 1e9` (and beyond, up to `~2^51 * pi/2 ~= 3.5e15`): results
///   are finite with `|sin|, |cos| <= 1`, but the absolute error grows like
///   `|x| * 2^-53` (measured `6e-8` at `1e9`) because `k * pi/2` is no longer
///   exact.
/// * `|x| >~ 3.5e15`: the quadrant rounding breaks down and the result is
///   meaningless (may be NaN or infinite). NaN or infinite `x` gives NaN.
#[inline(always)]
pub fn sincos_f64(x: f64) -> (f64, f64) {
    // Quadrant: k = round(x * 2/pi); q = k mod 4 from the low bits.
    let t = x * SINCOS_INV_PIO2 + SINCOS_ROUND_MAGIC;
    let q = t.to_bits();
    let k = t - SINCOS_ROUND_MAGIC;

    // Cody–Waite: x - k*pi/2 = r + y as a double-double. For |k| < 2^20 every
    // `k * part` below is exact and `x - k*P1` is exact (Sterbenz); each later
    // subtraction either is exact (heavy cancellation) or satisfies the
    // Fast2Sum precondition, so `e1`, `e2` are its exact rounding errors.
    let y1 = x - k * SINCOS_PIO2_1;
    let a2 = k * SINCOS_PIO2_2;
    let r1 = y1 - a2;
    let e1 = (y1 - r1) - a2;
    let a3 = k * SINCOS_PIO2_3;
    let r = r1 - a3;
    let e2 = (r1 - r) - a3;
    let y = (e1 + e2) - k * SINCOS_PIO2_3T;

    // fdlibm __kernel_sin / __kernel_cos coefficients (minimax on
    // [-pi/4, pi/4], |sin(r)/r - r*(1 + z*ps)| < 2^-58, |cos(r) - poly| <
    // 2^-58), evaluated in Estrin form (shorter dependency chains than
    // fdlibm's Horner form; same accuracy).
    let z = r * r;
    let w = z * z;
    let w2 = w * w;
    let madd = sincos_mul_add;
    let ps = madd(
        w2,
        madd(z, 1.58969099521155e-10, -2.5050760253406863e-08),
        madd(
            w,
            madd(z, 2.7557313707070068e-06, -0.0001984126982985795),
            madd(z, 0.00833333333332249, -0.16666666666666632),
        ),
    );
    let pc = madd(
        w2,
        madd(z, -1.1359647557788195e-11, 2.087572321298175e-09),
        madd(
            w,
            madd(z, -2.7557314351390663e-07, 2.480158728947673e-05),
            madd(z, -0.001388888888887411, 0.0416666666666666),
        ),
    );
    let hz = 0.5 * z;
    // sin(r + y) ~= r + y*(1 - z/2) + r^3 * ps(z).
    let s = r + madd(r * z, ps, y - hz * y);
    // cos(r + y) ~= (1 - z/2) - r*y + z^2 * pc(z), with fdlibm's exact
    // recovery of the rounding error of `1 - z/2`.
    let one_m_hz = 1.0 - hz;
    let c = one_m_hz + madd(w, pc, ((1.0 - one_m_hz) - hz) - r * y);
    // sin(r) has the sign of r; OR-ing r's sign bit only matters for r = -0.0
    // (where the polynomial alone would return +0.0).
    let sb = s.to_bits() | (r.to_bits() & SINCOS_SIGN_64);
    let cb = c.to_bits();

    // Quadrant fix-up: swap on odd q, negate sin for q in {2,3}, cos for {1,2}.
    // The swap is an xor-swap under the all-ones mask `swap`.
    let swap = 0u64.wrapping_sub(q & 1);
    let d = (sb ^ cb) & swap;
    let sin_bits = (sb ^ d) ^ ((q & 2) << 62);
    let cos_bits = (cb ^ d) ^ ((q.wrapping_add(1) & 2) << 62);
    (f64::from_bits(sin_bits), f64::from_bits(cos_bits))
}

/// Sine and cosine of `x` (radians), returned as `(sin x, cos x)`.
///
/// Computed internally in `f64` (then rounded once to `f32`): on scalar
/// hardware `f64` arithmetic costs the same as `f32`, and the extra precision
/// makes a two-part (33 + 53-bit) Cody–Waite reduction exact enough and lets
/// short FreeBSD `__kernel_sindf`/`__kernel_cosdf` polynomials (error below
/// 2^-34) deliver a nearly correctly rounded `f32`, with none of the
/// cancellation headaches of an all-`f32` reduction. Same branch-free
/// structure as [`sincos_f64`].
///
/// Accuracy:
/// * `|x| <= 1e4` (documented and tested range): within 2 ulp of
///   `(x as f64).sin() as f32` / `.cos()` (measured max: 1 ulp).
///   `sincos_f32(-0.0) == (-0.0, 1.0)`; tiny and subnormal `x` give `(x, 1.0)`.
/// * `|x| < 2^20 * pi/2 ~= 1.6e6`: the same accuracy (reduction error
///   `<= 2^-67` absolute, far below the smallest `|x mod pi/2|` of an `f32`).
/// * `1.6e6 <= |x| <= 1e9` (and beyond, up to `~3.5e15`): finite results with
///   `|sin|, |cos| <= 1`, absolute error growing like `|x| * 2^-53` (about
///   one `f32` ulp at `1e9`).
/// * `|x| >~ 3.5e15`: meaningless (may be NaN or infinite); NaN/inf give NaN.
#[inline(always)]
pub fn sincos_f32(x: f32) -> (f32, f32) {
    let xd = x as f64;
    let t = xd * SINCOS_INV_PIO2 + SINCOS_ROUND_MAGIC;
    let q = t.to_bits();
    let k = t - SINCOS_ROUND_MAGIC;

    // Two-part Cody–Waite in f64: error ~ |k| * 2^-87, ample for f32.
    let r = xd - k * SINCOS_PIO2_1;
    let r = r - k * SINCOS_PIO2_1T;

    // FreeBSD __kernel_sindf: |sin(r)/r - poly| < 2^-37.5.
    let z = r * r;
    let w = z * z;
    let v = z * r;
    let madd = sincos_mul_add;
    let s = madd(
        v * w,
        madd(z, 2.718311493989822e-06, -0.00019839334836096632),
        madd(v, madd(z, 0.008333329385889463, -0.16666666641626524), r),
    );
    // FreeBSD __kernel_cosdf: |cos(r) - poly| < 2^-34.1.
    let c = madd(
        w * z,
        madd(z, 2.439044879627741e-05, -0.001388676377460993),
        madd(w, 0.04166662332373906, madd(z, -0.499999997251031, 1.0)),
    );

    // Keep sin(-0.0) = -0.0 (sin(r) has the sign of r).
    let s = f64::from_bits(s.to_bits() | (r.to_bits() & SINCOS_SIGN_64));
    let s = s as f32;
    let c = c as f32;
    let q = q as u32;
    let swap = 0u32.wrapping_sub(q & 1);
    let sb = s.to_bits();
    let cb = c.to_bits();
    let d = (sb ^ cb) & swap;
    let sin_bits = (sb ^ d) ^ ((q & 2) << 30);
    let cos_bits = (cb ^ d) ^ ((q.wrapping_add(1) & 2) << 30);
    (f32::from_bits(sin_bits), f32::from_bits(cos_bits))
}

/// `tan(1/2)` rounded to `f64`: above it, `atan` moves its argument by pi/4. (At `tan(pi/8)` the moved
/// results would start at pi/8 < 1/2, a binade whose finer ulp the rounded reduced argument misses by 2.)
const ATAN2_SHIFT_ABOVE: f64 = 0.5463024898437905;
/// `k * pi/4` for `k = 0..=4` rounded to `f64` (padded to 8 so that `k & 7` indexes it).
const ATAN2_OCTANT_HI: [f64; 8] = [
    0.0,
    core::f64::consts::FRAC_PI_4,
    core::f64::consts::FRAC_PI_2,
    2.356194490192345,
    core::f64::consts::PI,
    0.0,
    0.0,
    0.0,
];
/// `k * pi/4` minus [`ATAN2_OCTANT_HI`]`[k]`, rounded to `f64`.
const ATAN2_OCTANT_LO: [f64; 8] =
    [0.0, 3.061616997868383e-17, 6.123233995736766e-17, 9.184850993605148e-17, 1.2246467991473532e-16, 0.0, 0.0, 0.0];
/// Below it the arguments are scaled by `2^600` (exact), so that `m * tan(1/2)` is a normal number.
const ATAN2_TINY: f64 = 1.1754943508222875e-38; // 2^-126
/// `1` and `2^600`: the scale of tiny arguments.
const ATAN2_SCALE: [f64; 2] = [1.0, 4.149515568880993e180];
/// `P_0 .. P_12` of `atan(u) ~ u + u*z*P(z)`, `z = u^2`, on `|u| <= tan(1/2)`: a Chebyshev fit of
/// `(atan(sqrt z) - sqrt z) / z^(3/2)` on `[0, 1.0001 * tan(1/2)^2]` made for kingen (mpmath, 50 digits;
/// fit error 3.0e-17, so the polynomial's share of the final error is below 2^-58 relative).
const ATAN2_P: [f64; 13] = [
    -0.3333333333333333,
    0.19999999999996643,
    -0.14285714285081821,
    0.11111111064136008,
    -0.09090907271100702,
    0.0769226553620346,
    -0.06666035904481361,
    0.05875973123185238,
    -0.05218406610673941,
    0.04541778968179476,
    -0.03589070329058592,
    0.021850625207737295,
    -0.007211269676347181,
];

/// The four-quadrant arctangent of `y / x`, in `[-pi, pi]`, as `f64::atan2` defines it.
///
/// Branch-free straight-line code: with `m = max(|x|, |y|)` and `n = min(|x|, |y|)`, the octant's
/// reduction `atan(n/m) = c*pi/4 + atan((n - c*m) / (m + c*n))` (`c = 1` when `n/m > tan(1/2)`, else 0)
/// costs one division either way and leaves `|u| <= tan(1/2)` for one polynomial; the quadrant's
/// `pi/2 - a` and `pi - a` only flip the polynomial's sign and pick `k` of `k*pi/4` (a table, added as
/// a hi + lo pair); `y`'s sign bit is copied onto the result.
///
/// Accuracy (tested against `std`'s `f64::atan2` on random, octant-boundary, tiny and huge arguments):
/// * finite `x`, `y` with `|x|, |y| <= 1e300`: within 2 ulp of `std` and within `4.5e-16` absolute
///   (measured: 1 ulp, except 1 of 870,000 test points at 2 ulp, a result just below a power of 2 where
///   the rounded quotient's ulp is twice the result's).
/// * signed zeros as `std`: `atan2(+-0, +0) = +-0`, `atan2(+-0, -0) = +-pi`.
/// * NaN in either argument gives NaN; infinite arguments, or both beyond `1e300` (where `m + n`
///   overflows), are outside the documented range (finite but not `std`'s value, or NaN).
#[inline(always)]
pub fn atan2_f64(y: f64, x: f64) -> f64 {
    let (xb, yb) = (x.to_bits(), y.to_bits());
    let ax = f64::from_bits(xb & !SINCOS_SIGN_64);
    let ay = f64::from_bits(yb & !SINCOS_SIGN_64);
    // Swap so that n <= m: a bit-mask select (a NaN compares false and so stays in the division).
    let swap = ay > ax;
    let mask = 0u64.wrapping_sub(swap as u64);
    let m = f64::from_bits((ay.to_bits() & mask) | (ax.to_bits() & !mask));
    let n = f64::from_bits((ax.to_bits() & mask) | (ay.to_bits() & !mask));
    let scale = ATAN2_SCALE[(m < ATAN2_TINY) as usize];
    let (m, n) = (m * scale, n * scale);
    // `shift = n > m * tan(1/2)` as the sign bit of the difference (which is 0 only when the two are equal):
    // an integer, so that the compiler does not turn the one comparison into a branch for two of its uses.
    let shift = (m * ATAN2_SHIFT_ABOVE - n).to_bits() >> 63;
    let c = shift as f64;
    // `m == 0` means x = y = 0: divide 0 by 1 instead of 0 by 0.
    let u = (n - c * m) / (m + c * n + (m == 0.0) as u8 as f64);

    let z = u * u;
    let w = z * z;
    let w2 = w * w;
    let p = &ATAN2_P;
    // Estrin form: short dependency chains for straight-line code.
    let b0 = (p[0] + z * p[1]) + w * (p[2] + z * p[3]);
    let b1 = (p[4] + z * p[5]) + w * (p[6] + z * p[7]);
    let b2 = (p[8] + z * p[9]) + w * (p[10] + z * p[11]);
    let zp = z * ((b0 + w2 * b1) + (w2 * w2) * (b2 + w2 * p[12]));

    // Result magnitude: k*pi/4 + sign * atan(u), with n_ = x negative, s = swapped:
    // k = 4 n_ + (1 - 2 n_)(2 s + (1 - 2 s) c), sign = (1 - 2 n_)(1 - 2 s).
    let neg = (xb >> 63) as i64;
    let s = swap as i64;
    let flip_x = 1 - 2 * neg;
    let flip_s = 1 - 2 * s;
    let k = 4 * neg + flip_x * (2 * s + flip_s * shift as i64);
    let su = (flip_x * flip_s) as f64 * u;
    let i = (k as usize) & 7;
    let r = ATAN2_OCTANT_HI[i] + (su + (su * zp + ATAN2_OCTANT_LO[i]));
    f64::from_bits(r.to_bits() | (yb & SINCOS_SIGN_64))
}

/// The four-quadrant arctangent of `y / x` in `f32`: [`atan2_f64`] on the widened arguments, rounded
/// once (within 1 ulp of `(y as f64).atan2(x as f64) as f32`; same branch-free code and special cases).
#[inline(always)]
pub fn atan2_f32(y: f32, x: f32) -> f32 {
    atan2_f64(y as f64, x as f64) as f32
}
