//! The identification kernels of the PUMA 560 (`puma560_ident`): the base regressor `Y_b(q, qd, qdd)` (36 columns)
//! and the full regressor (60), beside the numeric RNEA of the same arm for scale (one torque vector, not a
//! regressor: kingen's numeric path has none).

use crate::inputs::{configurations, numeric, COUNT};
use criterion::{BenchmarkId, Criterion};
use generated_demo::puma560_ident;
use kingen::numeric as num;
use std::hint::black_box;

/// `base_regressor` and `regressor`: generated, and the numeric RNEA for scale.
pub fn base_regressor(c: &mut Criterion) {
    let mut g = c.benchmark_group("base_regressor");
    let robot = numeric("puma560-dyn");
    let (qs, qds, qdds) =
        (configurations::<6>(&robot, 41), configurations::<6>(&robot, 42), configurations::<6>(&robot, 43));
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("generated", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_ident::base_regressor(black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]))
        })
    });
    g.bench_function(BenchmarkId::new("generated-full-regressor", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_ident::regressor(black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric-rnea", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            num::rnea(&robot, black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]))
        })
    });
    g.finish();
}
