//! Throughput of the batch functions against the scalar ones on the PUMA 560: every benchmark computes the same
//! `COUNT` seeded configurations per iteration (scalar: one call each; `batch-L`: `COUNT / L` calls of
//! `f_batch::<L>` on inputs already in structure-of-arrays form; `many`: `f_many` on the slices, transposition
//! included; for `ik` also the scalar function on one pose repeated), so criterion's time per iteration divided by `COUNT` is the time per configuration, and its
//! throughput is configurations per second.

use crate::inputs::{configurations, numeric, COUNT};
use criterion::{BenchmarkId, Criterion, Throughput};
use generated_demo::{puma560, puma560_dyn};
use std::hint::black_box;
use std::time::Duration;

/// `xs` in blocks of `L`, each block's lanes the innermost index.
fn blocks<const L: usize, const N: usize>(xs: &[[f64; N]]) -> Vec<[[f64; L]; N]> {
    xs.chunks_exact(L).map(|c| std::array::from_fn(|j| std::array::from_fn(|l| c[l][j]))).collect()
}

/// Poses in blocks of `L`.
fn pose_blocks<const L: usize>(ts: &[[[f64; 4]; 4]]) -> Vec<[[[f64; L]; 4]; 4]> {
    ts.chunks_exact(L)
        .map(|c| std::array::from_fn(|i| std::array::from_fn(|j| std::array::from_fn(|l| c[l][i][j]))))
        .collect()
}

fn group<'a>(c: &'a mut Criterion, name: &str) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(COUNT as u64));
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(2));
    g.sample_size(40);
    g
}

/// One function of `q` alone: scalar, batch at 4, 8, 16 lanes, and `many`.
macro_rules! of_q {
    ($g:expr, $qs:expr, $m:ident, $scalar:ident, $batch:ident, $many:ident, $zero:expr) => {{
        let qs: &Vec<[f64; 6]> = $qs;
        $g.bench_function(BenchmarkId::new("scalar", "puma560"), |b| {
            b.iter(|| {
                for q in qs {
                    black_box($m::$scalar(black_box(q)));
                }
            })
        });
        macro_rules! lanes {
            ($l:literal) => {{
                let bs = blocks::<$l, 6>(qs);
                $g.bench_function(BenchmarkId::new(concat!("batch-", $l), "puma560"), |b| {
                    b.iter(|| {
                        for q in &bs {
                            black_box($m::$batch::<$l>(black_box(q)));
                        }
                    })
                });
            }};
        }
        lanes!(4);
        lanes!(8);
        lanes!(16);
        let mut out = vec![$zero; qs.len()];
        $g.bench_function(BenchmarkId::new("many", "puma560"), |b| {
            b.iter(|| {
                $m::$many(black_box(qs), &mut out);
                black_box(&out);
            })
        });
    }};
}

/// `fk` of the PUMA.
pub fn fk(c: &mut Criterion) {
    let qs = configurations::<6>(&numeric("puma560"), 41);
    let mut g = group(c, "batch-fk");
    of_q!(g, &qs, puma560, fk, fk_batch, fk_many, [[0.0; 4]; 4]);
    g.finish();
}

/// `jacobian` of the PUMA.
pub fn jacobian(c: &mut Criterion) {
    let qs = configurations::<6>(&numeric("puma560"), 42);
    let mut g = group(c, "batch-jacobian");
    of_q!(g, &qs, puma560, jacobian, jacobian_batch, jacobian_many, [[0.0; 6]; 6]);
    g.finish();
}

/// `inverse_dynamics` of the PUMA with its published inertias.
pub fn inverse_dynamics(c: &mut Criterion) {
    let robot = numeric("puma560-dyn");
    let (qs, qds, qdds) =
        (configurations::<6>(&robot, 43), configurations::<6>(&robot, 44), configurations::<6>(&robot, 45));
    let mut g = group(c, "batch-inverse_dynamics");
    g.bench_function(BenchmarkId::new("scalar", "puma560"), |b| {
        b.iter(|| {
            for ((q, qd), qdd) in qs.iter().zip(&qds).zip(&qdds) {
                black_box(puma560_dyn::inverse_dynamics(black_box(q), black_box(qd), black_box(qdd)));
            }
        })
    });
    macro_rules! lanes {
        ($l:literal) => {{
            let (bq, bqd, bqdd) = (blocks::<$l, 6>(&qs), blocks::<$l, 6>(&qds), blocks::<$l, 6>(&qdds));
            g.bench_function(BenchmarkId::new(concat!("batch-", $l), "puma560"), |b| {
                b.iter(|| {
                    for ((q, qd), qdd) in bq.iter().zip(&bqd).zip(&bqdd) {
                        black_box(puma560_dyn::inverse_dynamics_batch::<$l>(
                            black_box(q),
                            black_box(qd),
                            black_box(qdd),
                        ));
                    }
                })
            });
        }};
    }
    lanes!(4);
    lanes!(8);
    lanes!(16);
    let mut out = vec![[0.0; 6]; COUNT];
    g.bench_function(BenchmarkId::new("many", "puma560"), |b| {
        b.iter(|| {
            puma560_dyn::inverse_dynamics_many(black_box(&qs), black_box(&qds), black_box(&qdds), &mut out);
            black_box(&out);
        })
    });
    g.finish();
}

/// `ik` of the PUMA on the poses of random configurations.
pub fn ik(c: &mut Criterion) {
    let qs = configurations::<6>(&numeric("puma560"), 46);
    let poses: Vec<[[f64; 4]; 4]> = qs.iter().map(puma560::fk).collect();
    let mut g = group(c, "batch-ik");
    g.bench_function(BenchmarkId::new("scalar", "puma560"), |b| {
        b.iter(|| {
            for t in &poses {
                black_box(puma560::ik(black_box(t)));
            }
        })
    });
    // one pose again and again: a time that depended on the input (a mispredicted branch) would show here
    let same = vec![poses[0]; COUNT];
    g.bench_function(BenchmarkId::new("scalar-repeated-pose", "puma560"), |b| {
        b.iter(|| {
            for t in &same {
                black_box(puma560::ik(black_box(t)));
            }
        })
    });
    macro_rules! lanes {
        ($l:literal) => {{
            let bs = pose_blocks::<$l>(&poses);
            g.bench_function(BenchmarkId::new(concat!("batch-", $l), "puma560"), |b| {
                b.iter(|| {
                    for t in &bs {
                        black_box(puma560::ik_batch::<$l>(black_box(t)));
                    }
                })
            });
        }};
    }
    lanes!(4);
    lanes!(8);
    lanes!(16);
    g.finish();
}
