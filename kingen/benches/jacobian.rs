//! How long deriving the Jacobian and factoring its determinant take.

use criterion::{black_box, Criterion};
use kingen::kinematics::{forward_kinematics, jacobian, singularities, JacobianFrame};
use kingen::robot::builtin;
use kingen::sym::present;

pub fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("jacobian");
    for name in ["puma560", "stanford"] {
        let robot = builtin(name).expect("built-in");
        g.bench_function(format!("{name} jacobian (fk + derive + present)"), |b| {
            b.iter(|| {
                let fk = forward_kinematics(black_box(&robot)).expect("derives");
                let j = jacobian(&fk, JacobianFrame::Base);
                j.named_entries().iter().map(|(_, p)| present(p)).collect::<Vec<_>>()
            })
        });
        g.bench_function(format!("{name} jacobian + factored det (fk + derive + factor)"), |b| {
            b.iter(|| {
                let fk = forward_kinematics(black_box(&robot)).expect("derives");
                let j = jacobian(&fk, JacobianFrame::Base);
                (j, singularities(&fk))
            })
        });
    }
    g.finish();
}
