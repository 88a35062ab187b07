//! `kingen::fastmath::sincos_f64` vs `std`'s `f64::sin_cos` on six angles
//! (one robot pose worth of joint angles), as inlined straight-line code.

use criterion::{black_box, BenchmarkId, Criterion};
use kingen::fastmath::sincos_f64;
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
}
