//! One group per quantity: each generated function beside the numeric path on the same seeded inputs.

use crate::inputs::{configurations, numeric, COUNT};
use criterion::{BenchmarkId, Criterion};
use generated_demo::{planar3r, puma560, puma560_std_trig, rrp, scara, stanford};
use kingen::numeric::{self as num, JacobianFrame};
use std::hint::black_box;

/// Times `f` over the configurations, one per iteration.
macro_rules! bench {
    ($g:expr, $id:expr, $qs:expr, $f:expr) => {{
        let qs = $qs;
        let mut i = 0usize;
        $g.bench_function($id, |b| {
            b.iter(|| {
                i = (i + 1) & (COUNT - 1);
                $f(black_box(&qs[i]))
            })
        });
    }};
}

/// `fk`: generated vs numeric for every arm, and the PUMA on std's `sin_cos`.
pub fn fk(c: &mut Criterion) {
    let mut g = c.benchmark_group("fk");
    let params = rrp::Params { L1: 0.5, L2: 0.4, L3: 0.25 };
    macro_rules! arm {
        ($name:literal, $n:literal, $gen:expr) => {{
            let robot = numeric($name);
            let qs = configurations::<$n>(&robot, 1);
            bench!(g, BenchmarkId::new("generated", $name), &qs, $gen);
            bench!(g, BenchmarkId::new("numeric", $name), &qs, |q: &[f64; $n]| num::fk(&robot, q));
        }};
    }
    arm!("puma560", 6, |q: &[f64; 6]| puma560::fk(q));
    let puma = numeric("puma560");
    bench!(g, BenchmarkId::new("generated-std-sincos", "puma560"), &configurations::<6>(&puma, 1), |q: &[f64; 6]| {
        puma560_std_trig::fk(q)
    });
    arm!("stanford", 6, |q: &[f64; 6]| stanford::fk(q));
    arm!("scara", 4, |q: &[f64; 4]| scara::fk(q));
    arm!("planar3r", 3, |q: &[f64; 3]| planar3r::fk(q));
    arm!("rrp", 3, |q: &[f64; 3]| rrp::fk(q, &params));
    g.finish();
}

/// `fk_all`: every link frame.
pub fn fk_all(c: &mut Criterion) {
    let mut g = c.benchmark_group("fk_all");
    macro_rules! arm {
        ($name:literal, $n:literal, $gen:expr) => {{
            let robot = numeric($name);
            let qs = configurations::<$n>(&robot, 2);
            bench!(g, BenchmarkId::new("generated", $name), &qs, $gen);
            bench!(g, BenchmarkId::new("numeric", $name), &qs, |q: &[f64; $n]| num::fk_all(&robot, q));
        }};
    }
    arm!("puma560", 6, |q: &[f64; 6]| puma560::fk_all(q));
    arm!("stanford", 6, |q: &[f64; 6]| stanford::fk_all(q));
    g.finish();
}

/// `jacobian`: the geometric Jacobian in the base frame.
pub fn jacobian(c: &mut Criterion) {
    let mut g = c.benchmark_group("jacobian");
    macro_rules! arm {
        ($name:literal, $n:literal, $gen:expr) => {{
            let robot = numeric($name);
            let qs = configurations::<$n>(&robot, 3);
            bench!(g, BenchmarkId::new("generated", $name), &qs, $gen);
            bench!(g, BenchmarkId::new("numeric", $name), &qs, |q: &[f64; $n]| {
                num::jacobian(&robot, q, JacobianFrame::Base)
            });
        }};
    }
    arm!("puma560", 6, |q: &[f64; 6]| puma560::jacobian(q));
    let puma = numeric("puma560");
    bench!(g, BenchmarkId::new("generated-std-sincos", "puma560"), &configurations::<6>(&puma, 3), |q: &[f64; 6]| {
        puma560_std_trig::jacobian(q)
    });
    arm!("stanford", 6, |q: &[f64; 6]| stanford::jacobian(q));
    arm!("scara", 4, |q: &[f64; 4]| scara::jacobian(q));
    g.finish();
}
