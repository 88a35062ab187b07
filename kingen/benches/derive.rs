//! How long the derivations take.

use criterion::{black_box, Criterion};
use kingen::kinematics::forward_kinematics;
use kingen::robot::builtin;
use kingen::sym::present;

pub fn benches(c: &mut Criterion) {
    let puma = builtin("puma560").expect("built-in");
    let mut g = c.benchmark_group("derive");
    g.bench_function("puma560 fk (derive + simplify)", |b| {
        b.iter(|| {
            let fk = forward_kinematics(black_box(&puma)).expect("derives");
            fk.tool.named_entries().iter().map(|(_, p)| present(p)).collect::<Vec<_>>()
        })
    });
    g.finish();
}
