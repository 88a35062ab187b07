/* kingen's branch-free sincos and atan2 (kingen/src/fastmath.rs, where the method and its accuracy are
 * documented), ported to C99 line for line: Cody-Waite reduction by pi/2 with a 33/33/33/53-bit split, fdlibm's
 * minimax kernels in Estrin form, a bit-mask quadrant fix-up; no branch, no table lookup by a data-dependent
 * branch, no libm. The reduction needs IEEE double arithmetic rounded at every operation: do not compile it
 * with -ffast-math, with contraction into fused multiply-adds (-ffp-contract=fast) or for x87. The kernels'
 * polynomials are written as multiply-adds (KINGEN_MADD), fused where the target has them (__FMA__, aarch64)
 * as in the Rust original. */
#ifndef KINGEN_FASTMATH_H
#define KINGEN_FASTMATH_H

#include <stddef.h>
#include <stdint.h>

#define KINGEN_ROUND_MAGIC 6755399441055744.0
#define KINGEN_INV_PIO2 0.63661977236758138
#define KINGEN_PIO2_1 1.5707963267341256
#define KINGEN_PIO2_2 6.077100506303966e-11
#define KINGEN_PIO2_3 2.0222662487111665e-21
#define KINGEN_PIO2_3T 8.4784276603689e-32
#define KINGEN_PIO2_1T 6.077100506506192e-11
#define KINGEN_SIGN_64 ((uint64_t)1 << 63)
#define KINGEN_ATAN2_SHIFT_ABOVE 0.5463024898437905
#define KINGEN_ATAN2_TINY 1.1754943508222875e-38

/* a * b + c: one fused multiply-add where the target has them, else a product and a sum. */
#if defined(__FMA__) || defined(__aarch64__)
#define KINGEN_MADD(a, b, c) __builtin_fma((a), (b), (c))
#else
#define KINGEN_MADD(a, b, c) ((a) * (b) + (c))
#endif

/* The sine and cosine of one angle. */
typedef struct { double s, c; } kingen_sincos64;
typedef struct { float s, c; } kingen_sincos32;

static inline uint64_t kingen_bits64(double x) { union { double f; uint64_t u; } b; b.f = x; return b.u; }
static inline double kingen_from_bits64(uint64_t u) { union { double f; uint64_t u; } b; b.u = u; return b.f; }
static inline uint32_t kingen_bits32(float x) { union { float f; uint32_t u; } b; b.f = x; return b.u; }
static inline float kingen_from_bits32(uint32_t u) { union { float f; uint32_t u; } b; b.u = u; return b.f; }

/* (sin x, cos x): within 2 ulp of libm for |x| <= 1e4. */
static inline kingen_sincos64 kingen_sincos_f64(double x) {
    const double t = x * KINGEN_INV_PIO2 + KINGEN_ROUND_MAGIC;
    const uint64_t q = kingen_bits64(t);
    const double k = t - KINGEN_ROUND_MAGIC;
    const double y1 = x - k * KINGEN_PIO2_1;
    const double a2 = k * KINGEN_PIO2_2;
    const double r1 = y1 - a2;
    const double e1 = (y1 - r1) - a2;
    const double a3 = k * KINGEN_PIO2_3;
    const double r = r1 - a3;
    const double e2 = (r1 - r) - a3;
    const double y = (e1 + e2) - k * KINGEN_PIO2_3T;
    const double z = r * r;
    const double w = z * z;
    const double w2 = w * w;
    const double ps = KINGEN_MADD(w2, KINGEN_MADD(z, 1.58969099521155e-10, -2.5050760253406863e-08),
        KINGEN_MADD(w, KINGEN_MADD(z, 2.7557313707070068e-06, -0.0001984126982985795),
            KINGEN_MADD(z, 0.00833333333332249, -0.16666666666666632)));
    const double pc = KINGEN_MADD(w2, KINGEN_MADD(z, -1.1359647557788195e-11, 2.087572321298175e-09),
        KINGEN_MADD(w, KINGEN_MADD(z, -2.7557314351390663e-07, 2.480158728947673e-05),
            KINGEN_MADD(z, -0.001388888888887411, 0.0416666666666666)));
    const double hz = 0.5 * z;
    const double s = r + KINGEN_MADD(r * z, ps, y - hz * y);
    const double one_m_hz = 1.0 - hz;
    const double c = one_m_hz + KINGEN_MADD(w, pc, ((1.0 - one_m_hz) - hz) - r * y);
    const uint64_t sb = kingen_bits64(s) | (kingen_bits64(r) & KINGEN_SIGN_64);
    const uint64_t cb = kingen_bits64(c);
    const uint64_t swap = (uint64_t)0 - (q & 1);
    const uint64_t d = (sb ^ cb) & swap;
    kingen_sincos64 out;
    out.s = kingen_from_bits64((sb ^ d) ^ ((q & 2) << 62));
    out.c = kingen_from_bits64((cb ^ d) ^ (((q + 1) & 2) << 62));
    return out;
}

/* (sin x, cos x) in float, computed in double and rounded once. */
static inline kingen_sincos32 kingen_sincos_f32(float x) {
    const double xd = (double)x;
    const double t = xd * KINGEN_INV_PIO2 + KINGEN_ROUND_MAGIC;
    const uint32_t q = (uint32_t)kingen_bits64(t);
    const double k = t - KINGEN_ROUND_MAGIC;
    const double r = (xd - k * KINGEN_PIO2_1) - k * KINGEN_PIO2_1T;
    const double z = r * r;
    const double w = z * z;
    const double v = z * r;
    const double s = KINGEN_MADD(v * w, KINGEN_MADD(z, 2.718311493989822e-06, -0.00019839334836096632),
        KINGEN_MADD(v, KINGEN_MADD(z, 0.008333329385889463, -0.16666666641626524), r));
    const double c = KINGEN_MADD(w * z, KINGEN_MADD(z, 2.439044879627741e-05, -0.001388676377460993),
        KINGEN_MADD(w, 0.04166662332373906, KINGEN_MADD(z, -0.499999997251031, 1.0)));
    const float sf = (float)kingen_from_bits64(kingen_bits64(s) | (kingen_bits64(r) & KINGEN_SIGN_64));
    const float cf = (float)c;
    const uint32_t swap = (uint32_t)0 - (q & 1u);
    const uint32_t sb = kingen_bits32(sf);
    const uint32_t cb = kingen_bits32(cf);
    const uint32_t d = (sb ^ cb) & swap;
    kingen_sincos32 out;
    out.s = kingen_from_bits32((sb ^ d) ^ ((q & 2u) << 30));
    out.c = kingen_from_bits32((cb ^ d) ^ (((q + 1u) & 2u) << 30));
    return out;
}

/* The four-quadrant arctangent of y / x in [-pi, pi], as libm's atan2 (within 2 ulp for |x|, |y| <= 1e300). */
static inline double kingen_atan2_f64(double y, double x) {
    static const double octant_hi[8] = {
        0.0, 0.78539816339744828, 1.5707963267948966, 2.356194490192345, 3.1415926535897931, 0.0, 0.0, 0.0};
    static const double octant_lo[8] = {
        0.0, 3.061616997868383e-17, 6.123233995736766e-17, 9.184850993605148e-17, 1.2246467991473532e-16,
        0.0, 0.0, 0.0};
    static const double scales[2] = {1.0, 4.149515568880993e180};
    static const double p[13] = {
        -0.3333333333333333, 0.19999999999996643, -0.14285714285081821, 0.11111111064136008,
        -0.09090907271100702, 0.0769226553620346, -0.06666035904481361, 0.05875973123185238,
        -0.05218406610673941, 0.04541778968179476, -0.03589070329058592, 0.021850625207737295,
        -0.007211269676347181};
    const uint64_t xb = kingen_bits64(x), yb = kingen_bits64(y);
    const double ax = kingen_from_bits64(xb & ~KINGEN_SIGN_64);
    const double ay = kingen_from_bits64(yb & ~KINGEN_SIGN_64);
    const int swap = ay > ax;
    const uint64_t mask = (uint64_t)0 - (uint64_t)swap;
    const double m0 = kingen_from_bits64((kingen_bits64(ay) & mask) | (kingen_bits64(ax) & ~mask));
    const double n0 = kingen_from_bits64((kingen_bits64(ax) & mask) | (kingen_bits64(ay) & ~mask));
    const double scale = scales[m0 < KINGEN_ATAN2_TINY];
    const double m = m0 * scale;
    const double n = n0 * scale;
    const int shift = n > m * KINGEN_ATAN2_SHIFT_ABOVE;
    const double c = (double)shift;
    const double u = (n - c * m) / (m + c * n + (double)(m == 0.0));
    const double z = u * u;
    const double w = z * z;
    const double w2 = w * w;
    const double b0 = (p[0] + z * p[1]) + w * (p[2] + z * p[3]);
    const double b1 = (p[4] + z * p[5]) + w * (p[6] + z * p[7]);
    const double b2 = (p[8] + z * p[9]) + w * (p[10] + z * p[11]);
    const double zp = z * ((b0 + w2 * b1) + (w2 * w2) * (b2 + w2 * p[12]));
    const int64_t neg = (int64_t)(xb >> 63);
    const int64_t s = (int64_t)swap;
    const int64_t flip_x = 1 - 2 * neg;
    const int64_t flip_s = 1 - 2 * s;
    const int64_t k = 4 * neg + flip_x * (2 * s + flip_s * (int64_t)shift);
    const double su = (double)(flip_x * flip_s) * u;
    const size_t i = (size_t)((uint64_t)k & 7);
    const double r = octant_hi[i] + (su + (su * zp + octant_lo[i]));
    return kingen_from_bits64(kingen_bits64(r) | (yb & KINGEN_SIGN_64));
}

/* atan2 in float: the double one on the widened arguments, rounded once. */
static inline float kingen_atan2_f32(float y, float x) { return (float)kingen_atan2_f64((double)y, (double)x); }

#endif /* KINGEN_FASTMATH_H */
