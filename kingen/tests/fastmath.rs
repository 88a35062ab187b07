//! Accuracy of `kingen::fastmath` against `std` over the documented range.

// The hard-case table legitimately contains doubles next to pi/2, pi, 2pi.
#![allow(clippy::approx_constant)]

use kingen::fastmath::{atan2_f32, atan2_f64, sincos_f32, sincos_f64};

const RANGE: f64 = 1e4;

/// Distance in ulps between two finite floats (+0.0 and -0.0 are 0 apart).
fn ulps64(a: f64, b: f64) -> u64 {
    fn key(x: f64) -> i64 {
        let i = x.to_bits() as i64;
        if i < 0 {
            i64::MIN - i
        } else {
            i
        }
    }
    (key(a) as i128 - key(b) as i128).unsigned_abs() as u64
}

fn ulps32(a: f32, b: f32) -> u32 {
    fn key(x: f32) -> i32 {
        let i = x.to_bits() as i32;
        if i < 0 {
            i32::MIN - i
        } else {
            i
        }
    }
    (key(a) as i64 - key(b) as i64).unsigned_abs() as u32
}

/// Deterministic splitmix64 in [0, 1).
fn unit(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

const HARD: [f64; 27] = [
    1.5707963267948966,
    1.5707963267948968,
    3.141592653589793,
    3.1415926535897936,
    4.71238898038469,
    6.283185307179586,
    9.42477796076938,
    10.995574287564276,
    12.566370614359172,
    18.84955592153876,
    26.703537555513243,
    29.845130209103036,
    45.553093477052,
    91.106186954104,
    182.212373908208,
    364.424747816416,
    728.849495632832,
    1457.698991265664,
    2915.397982531328,
    5830.795965062656,
    11661.591930125313,
    22743.560015663308,
    46066.74387591393,
    91553.86390724055,
    138200.2316277418,
    229174.47169039503,
    321307.9594422229,
];

fn tiny_points() -> Vec<f64> {
    let mut v = vec![
        0.0,
        5e-324,
        1e-320,
        1e-310,
        f64::MIN_POSITIVE,
        1e-300,
        1e-100,
        1e-20,
        1.4901161193847656e-8, // 2^-26
        1e-8,
        1e-5,
        1e-3,
    ];
    v.extend((0..1000).map(|i| f64::MIN_POSITIVE * (i as f64) / 1000.0)); // subnormals
    v.extend((0..1000).map(|i| 2f64.powi(-i - 1) * 1.2345)); // all scales
    let neg: Vec<f64> = v.iter().map(|x| -x).collect();
    v.extend(neg);
    v
}

/// The documented range: dense uniform sweep, a denser sweep of [-10, 10],
/// the doubles nearest to every multiple of pi/4 (+- 3 ulps), tiny values.
fn points_f64() -> Vec<f64> {
    let mut v = Vec::new();
    let n = 300_000;
    let mut st = 1u64;
    for i in 0..n {
        let u = (i as f64 + unit(&mut st)) / n as f64;
        v.push(-RANGE + 2.0 * RANGE * u);
    }
    for i in 0..100_000 {
        v.push(-10.0 + 20.0 * (i as f64 + unit(&mut st)) / 100_000.0);
    }
    let jmax = (RANGE / core::f64::consts::FRAC_PI_4) as i64;
    for j in -jmax..=jmax {
        let x0 = j as f64 * core::f64::consts::FRAC_PI_4;
        let b = x0.to_bits();
        for d in 0..=3u64 {
            v.push(f64::from_bits(b.wrapping_add(d)));
            v.push(f64::from_bits(b.wrapping_sub(d)));
        }
    }
    v.extend(tiny_points());
    // Doubles closest to multiples of pi/2 per binade (|x mod pi/2| down to
    // 2^-60.5 at 45.553...), found offline by continued fractions; +- 1 ulp.
    for x0 in HARD {
        for d in [0u64, 1, u64::MAX] {
            let x = f64::from_bits(x0.to_bits().wrapping_add(d));
            v.push(x);
            v.push(-x);
        }
    }
    v.push(RANGE);
    v.push(-RANGE);
    v.retain(|x| x.abs() <= RANGE && x.is_finite());
    v
}

#[test]
fn f64_within_2_ulp_of_std() {
    let (mut max_s, mut max_c, mut max_abs) = (0u64, 0u64, 0f64);
    let mut worst = 0.0;
    for x in points_f64() {
        let (s, c) = sincos_f64(x);
        let (es, ec) = (x.sin(), x.cos());
        let (us, uc) = (ulps64(s, es), ulps64(c, ec));
        if us.max(uc) > max_s.max(max_c) {
            worst = x;
        }
        max_s = max_s.max(us);
        max_c = max_c.max(uc);
        max_abs = max_abs.max((s - es).abs()).max((c - ec).abs());
        assert!(
            us <= 2 && uc <= 2,
            "x = {x:e} ({:#x}): got ({s:e}, {c:e}), std ({es:e}, {ec:e}), ulps ({us}, {uc})",
            x.to_bits()
        );
    }
    println!("f64 |x| <= 1e4: max ulp sin {max_s}, cos {max_c}, max abs {max_abs:e} (at x = {worst:e})");
    assert!(max_abs <= 1e-15);
}

#[test]
fn f64_signed_zero_and_tiny() {
    let (s, c) = sincos_f64(-0.0);
    assert_eq!(s.to_bits(), (-0.0f64).to_bits());
    assert_eq!(c, 1.0);
    let (s, c) = sincos_f64(0.0);
    assert_eq!(s.to_bits(), 0.0f64.to_bits());
    assert_eq!(c, 1.0);
    for x in tiny_points().into_iter().filter(|x| x.abs() < 1e-9) {
        assert_eq!(sincos_f64(x), (x, 1.0), "x = {x:e}");
        assert_eq!(sincos_f32(x as f32), (x as f32, 1.0), "x = {x:e}");
    }
    let (s, c) = sincos_f32(-0.0);
    assert_eq!(s.to_bits(), (-0.0f32).to_bits());
    assert_eq!(c, 1.0);
}

/// Outside the documented range: full accuracy up to 2^20*pi/2, then finite
/// (no NaN) with a bounded absolute error up to 1e9.
#[test]
fn f64_outside_range() {
    let mut st = 7u64;
    let mut max_u = 0u64;
    for _ in 0..50_000 {
        let x = (2.0 * unit(&mut st) - 1.0) * 1.6e6;
        let (s, c) = sincos_f64(x);
        max_u = max_u.max(ulps64(s, x.sin())).max(ulps64(c, x.cos()));
    }
    for x0 in HARD {
        for x in [x0, -x0, 2.0 * x0, 4.0 * x0] {
            let (s, c) = sincos_f64(x);
            max_u = max_u.max(ulps64(s, x.sin())).max(ulps64(c, x.cos()));
        }
    }
    println!("f64 |x| <= 1.6e6: max ulp {max_u}");
    assert!(max_u <= 2);
    let mut max_u32 = 0u32;
    for _ in 0..50_000 {
        let x = ((2.0 * unit(&mut st) - 1.0) * 1.6e6) as f32;
        let (s, c) = sincos_f32(x);
        let (es, ec) = ((x as f64).sin() as f32, (x as f64).cos() as f32);
        max_u32 = max_u32.max(ulps32(s, es)).max(ulps32(c, ec));
    }
    println!("f32 |x| <= 1.6e6: max ulp {max_u32}");
    assert!(max_u32 <= 2);
    let (mut max_abs, mut max_abs32) = (0f64, 0f32);
    for _ in 0..50_000 {
        let x = (2.0 * unit(&mut st) - 1.0) * 1e9;
        let (s, c) = sincos_f64(x);
        assert!(s.abs() <= 1.0 && c.abs() <= 1.0, "x = {x:e}: ({s}, {c})");
        max_abs = max_abs.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        let x = x as f32;
        let (s, c) = sincos_f32(x);
        assert!(s.abs() <= 1.0 && c.abs() <= 1.0, "x = {x:e}: ({s}, {c})");
        let (es, ec) = ((x as f64).sin() as f32, (x as f64).cos() as f32);
        max_abs32 = max_abs32.max((s - es).abs()).max((c - ec).abs());
    }
    println!("|x| <= 1e9: max abs err f64 {max_abs:e}, f32 {max_abs32:e}");
    assert!(max_abs <= 1e-6 && max_abs32 <= 1e-6);
}

#[test]
fn f32_within_2_ulp_of_f64_std() {
    let mut v: Vec<f32> = Vec::new();
    let n = 400_000;
    let mut st = 3u64;
    for i in 0..n {
        let u = (i as f64 + unit(&mut st)) / n as f64;
        v.push((-RANGE + 2.0 * RANGE * u) as f32);
    }
    for i in 0..100_000 {
        v.push((-10.0 + 20.0 * (i as f64 + unit(&mut st)) / 100_000.0) as f32);
    }
    let jmax = (RANGE / core::f64::consts::FRAC_PI_4) as i64;
    for j in -jmax..=jmax {
        let x0 = (j as f64 * core::f64::consts::FRAC_PI_4) as f32;
        let b = x0.to_bits();
        for d in 0..=3u32 {
            v.push(f32::from_bits(b.wrapping_add(d)));
            v.push(f32::from_bits(b.wrapping_sub(d)));
        }
    }
    v.extend(tiny_points().into_iter().map(|x| x as f32));
    v.retain(|x| (x.abs() as f64) <= RANGE && x.is_finite());

    let (mut max_s, mut max_c) = (0u32, 0u32);
    for x in v {
        let (s, c) = sincos_f32(x);
        let (es, ec) = ((x as f64).sin() as f32, (x as f64).cos() as f32);
        let (us, uc) = (ulps32(s, es), ulps32(c, ec));
        max_s = max_s.max(us);
        max_c = max_c.max(uc);
        assert!(us <= 2 && uc <= 2, "x = {x:e}: got ({s:e}, {c:e}), std ({es:e}, {ec:e}), ulps ({us}, {uc})");
    }
    println!("f32 |x| <= 1e4: max ulp sin {max_s}, cos {max_c}");
}

/// Arguments of `atan2` across the documented range: uniform in the square, every direction at
/// every scale from 1e-300 to 1e300, both sides of each octant boundary (`|y/x|` near 0,
/// tan(pi/8), tan(1/2), 1 and their inverses), axes and signed zeros.
fn atan2_points() -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    let mut st = 11u64;
    for _ in 0..200_000 {
        v.push((2.0 * unit(&mut st) - 1.0, 2.0 * unit(&mut st) - 1.0));
    }
    for _ in 0..200_000 {
        let theta = (2.0 * unit(&mut st) - 1.0) * core::f64::consts::PI;
        let r = 10f64.powf((2.0 * unit(&mut st) - 1.0) * 300.0);
        v.push((r * theta.sin(), r * theta.cos()));
    }
    let (t8, th) = (core::f64::consts::FRAC_PI_8.tan(), 0.5f64.tan());
    for ratio in [t8, th, 1.0, 1.0 / th, 1.0 / t8, 1e-9, 1e-300, 1e9] {
        for _ in 0..2_000 {
            let x = 10f64.powf((2.0 * unit(&mut st) - 1.0) * 10.0);
            let y = x * ratio;
            for d in [0u64, 1, 2, 3, u64::MAX, u64::MAX - 1, u64::MAX - 2] {
                let y = f64::from_bits(y.to_bits().wrapping_add(d));
                v.extend([(y, x), (-y, x), (y, -x), (-y, -x)]);
            }
        }
    }
    for t in tiny_points() {
        v.extend([(t, 1.0), (1.0, t), (t, -1.0), (-1.0, t), (t, t), (t, -t)]);
    }
    for z in [0.0, -0.0] {
        v.extend([(z, 1.0), (z, -1.0), (1.0, z), (-1.0, z), (z, 0.0), (z, -0.0), (1e300, z), (z, -1e300)]);
    }
    v.extend([(1e300, 1e300), (-1e300, 1e300), (1e300, -1e-300), (5e-324, -5e-324)]);
    v
}

#[test]
fn atan2_f64_within_2_ulp_of_std() {
    let (mut max_u, mut max_abs, mut two) = (0u64, 0f64, 0usize);
    let points = atan2_points();
    for &(y, x) in &points {
        let (got, want) = (atan2_f64(y, x), y.atan2(x));
        let u = ulps64(got, want);
        two += usize::from(u == 2);
        assert!(u <= 2, "atan2({y:e}, {x:e}): got {got:e}, std {want:e}, {u} ulp");
        max_u = max_u.max(u);
        max_abs = max_abs.max((got - want).abs());
    }
    println!("atan2_f64: max {max_u} ulp ({two} of {} points at 2), max abs {max_abs:e} from std", points.len());
    assert!(max_abs <= 4.5e-16);
    // 2 ulp only where the rounded quotient's ulp is twice the result's (results just below a power of 2)
    assert!(two * 10_000 <= points.len(), "{two} points at 2 ulp");
}

#[test]
fn atan2_signed_zeros_and_nan() {
    use core::f64::consts::PI;
    for (y, x, want) in [(0.0, 0.0, 0.0), (-0.0, 0.0, -0.0), (0.0, -0.0, PI), (-0.0, -0.0, -PI), (0.0, 2.0, 0.0)] {
        assert_eq!(atan2_f64(y, x).to_bits(), want.to_bits(), "atan2({y}, {x})");
        assert_eq!(atan2_f32(y as f32, x as f32).to_bits(), (want as f32).to_bits(), "atan2f({y}, {x})");
    }
    for (y, x) in [(f64::NAN, 1.0), (1.0, f64::NAN), (f64::NAN, 0.0), (0.0, f64::NAN), (f64::NAN, f64::NAN)] {
        assert!(atan2_f64(y, x).is_nan() && atan2_f32(y as f32, x as f32).is_nan(), "atan2({y}, {x})");
    }
}

#[test]
fn atan2_f32_within_1_ulp_of_f64_std() {
    let mut max_u = 0u32;
    for (y, x) in atan2_points() {
        let (y, x) = (y as f32, x as f32);
        if !(y.is_finite() && x.is_finite()) || y.abs().max(x.abs()) > 1e30 {
            continue;
        }
        let (got, want) = (atan2_f32(y, x), (y as f64).atan2(x as f64) as f32);
        let u = ulps32(got, want);
        assert!(u <= 1, "atan2f({y:e}, {x:e}): got {got:e}, want {want:e}, {u} ulp");
        max_u = max_u.max(u);
    }
    println!("atan2_f32: max {max_u} ulp");
}
