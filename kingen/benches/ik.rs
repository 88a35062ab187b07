//! Inverse kinematics: deriving the closed forms, evaluating the PUMA's eight branches through the program
//! evaluator, and the numeric damped-least-squares solver beside it.

use criterion::{black_box, BenchmarkId, Criterion};
use kingen::ik::derive;
use kingen::numeric::{dls_ik, fk, DlsOptions};
use kingen::robot::builtin;
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Criterion group "ik".
pub fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("ik");
    for name in ["puma560", "planar2r", "planar3r", "rrp", "scara", "stanford"] {
        let robot = builtin(name).expect("built-in");
        g.bench_with_input(BenchmarkId::new("derive", name), &robot, |b, r| {
            b.iter(|| derive(black_box(r)).expect("solvable"))
        });
    }
    let robot = builtin("puma560").expect("built-in");
    let ik = derive(&robot).expect("solvable");
    let params = |n: Name| match n.as_str() {
        "a2" => Some(0.4318),
        "a3" => Some(0.0203),
        "d2" => Some(0.1501),
        "d4" => Some(0.4318),
        "d6" => Some(0.0563),
        _ => None,
    };
    let num = robot.numeric(&params).expect("values");
    let mut rng = ChaCha8Rng::seed_from_u64(0x1c);
    let q: Vec<f64> = (0..6).map(|_| rng.gen_range(-3.0..3.0)).collect();
    let target = fk(&num, &q);
    let pose: [f64; 12] = std::array::from_fn(|k| target[(k / 4, k % 4)]);
    g.bench_function(BenchmarkId::new("program eval, 8 branches", "puma560"), |b| {
        b.iter(|| ik.solve(black_box(&pose), &params).expect("values"))
    });
    let seed: Vec<f64> = q.iter().map(|x| x + 0.2).collect();
    g.bench_function(BenchmarkId::new("numeric dls, 1 branch", "puma560"), |b| {
        b.iter(|| dls_ik(&num, black_box(&target), black_box(&seed), &DlsOptions::default()))
    });
    g.finish();
}
