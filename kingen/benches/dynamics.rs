//! How long the equations of motion take to derive: the PUMA 560 with its published inertial parameters, and
//! with all sixty inertial parameters symbolic.

use criterion::{black_box, BenchmarkId, Criterion};
use kingen::dynamics::{lagrange, newton_euler, with_symbolic_inertia, Quantity};
use kingen::robot::{builtin, Robot};

/// Everything `kingen dynamics` derives before printing: `M`, `C`, `C qd`, `G` and `tau` by Lagrange, and the
/// Newton–Euler `tau` program.
fn full(robot: &Robot) -> usize {
    let eom = lagrange(robot).expect("derives");
    let tau = eom.torque();
    let program = newton_euler(robot, &[Quantity::Torque]).expect("derives").program();
    tau.len() + program.lets.len()
}

/// Criterion group "dynamics".
pub fn benches(c: &mut Criterion) {
    let numeric = builtin("puma560-dyn").expect("built-in");
    let symbolic = with_symbolic_inertia(&numeric);
    let mut g = c.benchmark_group("dynamics");
    g.sample_size(10);
    for (label, robot) in [("puma560-dyn", &numeric), ("puma560-dyn symbolic inertia", &symbolic)] {
        g.bench_with_input(BenchmarkId::new("full derivation", label), robot, |b, r| b.iter(|| full(black_box(r))));
        g.bench_with_input(BenchmarkId::new("lagrange", label), robot, |b, r| {
            b.iter(|| lagrange(black_box(r)).expect("derives"))
        });
        g.bench_with_input(BenchmarkId::new("newton-euler tau program", label), robot, |b, r| {
            b.iter(|| newton_euler(black_box(r), &[Quantity::Torque]).expect("derives").program())
        });
    }
    g.finish();
}
