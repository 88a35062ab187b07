//! `kingen::fastmath::sincos_f64` vs `std`'s `f64::sin_cos` on six angles
//! (one robot pose worth of joint angles), and `atan2_f64` vs `f64::atan2` on
//! eight argument pairs, as inlined straight-line code.

use criterion::{black_box, BenchmarkId, Criterion};
use kingen::fastmath::{atan2_f64, sincos_f64};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Criterion group "sincos": `fast` vs `std` on six seeded random angles.
pub fn benches(c: &mut Criterion) {
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_51C0);
    let q: [f64; 6] = core::array::from_fn(|_| rng.gen_range(-core::f64::consts::PI..core::f64::consts::PI));

    let mut g = c.benchmark_group("sincos");
    g.bench_with_input(BenchmarkId::new("fast", "6 angles"), &q, |b, q| {
        b.iter(|| {
            let q = black_box(*q);
            let out: [(f64, f64); 6] = [
                sincos_f64(q[0]),
                sincos_f64(q[1]),
                sincos_f64(q[2]),
                sincos_f64(q[3]),
                sincos_f64(q[4]),
                sincos_f64(q[5]),
            ];
            black_box(out)
        })
    });
    g.bench_with_input(BenchmarkId::new("std", "6 angles"), &q, |b, q| {
        b.iter(|| {
            let q = black_box(*q);
            let out: [(f64, f64); 6] =
                [q[0].sin_cos(), q[1].sin_cos(), q[2].sin_cos(), q[3].sin_cos(), q[4].sin_cos(), q[5].sin_cos()];
            black_box(out)
        })
    });
    g.finish();

    // Criterion group "atan2": eight seeded (y, x) pairs in every quadrant and at every ratio.
    let yx: [(f64, f64); 8] = core::array::from_fn(|_| (rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)));
    let mut g = c.benchmark_group("atan2");
    g.bench_with_input(BenchmarkId::new("fast", "8 pairs"), &yx, |b, yx| {
        b.iter(|| {
            let v = black_box(*yx);
            let out: [f64; 8] = core::array::from_fn(|i| atan2_f64(v[i].0, v[i].1));
            black_box(out)
        })
    });
    g.bench_with_input(BenchmarkId::new("std", "8 pairs"), &yx, |b, yx| {
        b.iter(|| {
            let v = black_box(*yx);
            let out: [f64; 8] = core::array::from_fn(|i| v[i].0.atan2(v[i].1));
            black_box(out)
        })
    });
    g.finish();
}
