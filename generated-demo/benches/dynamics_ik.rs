//! The dynamics and the inverse kinematics of the PUMA 560 with its published inertias (`puma560_dyn`), and the
//! inverse kinematics of the UR5 (`ur5`) and of the Panda with q7 given (`panda`): each generated function beside the numeric path on the same seeded
//! inputs.

use crate::inputs::{configurations, numeric, COUNT};
use criterion::{BenchmarkId, Criterion};
use generated_demo::{panda, puma560, puma560_dyn, puma560_std_trig, ur5};
use kingen::numeric::{self as num, DlsOptions};
use std::hint::black_box;

/// `mass_matrix`: generated (Newton–Euler, unrolled) vs the numeric CRBA.
pub fn mass_matrix(c: &mut Criterion) {
    let mut g = c.benchmark_group("mass_matrix");
    let robot = numeric("puma560-dyn");
    let qs = configurations::<6>(&robot, 21);
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("generated", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_dyn::mass_matrix(black_box(&qs[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            num::mass_matrix(&robot, black_box(&qs[i]))
        })
    });
    g.finish();
}

/// `inverse_dynamics`: generated vs the numeric RNEA.
pub fn inverse_dynamics(c: &mut Criterion) {
    let mut g = c.benchmark_group("inverse_dynamics");
    let robot = numeric("puma560-dyn");
    let (qs, qds, qdds) =
        (configurations::<6>(&robot, 22), configurations::<6>(&robot, 23), configurations::<6>(&robot, 24));
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("generated", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_dyn::inverse_dynamics(black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            num::rnea(&robot, black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]))
        })
    });
    g.finish();
}

/// `forward_dynamics`: generated (composite-rigid-body `M`, Newton–Euler bias, unrolled `L D L^T`) vs the numeric
/// articulated-body algorithm.
pub fn forward_dynamics(c: &mut Criterion) {
    let mut g = c.benchmark_group("forward_dynamics");
    let robot = numeric("puma560-dyn");
    let (qs, qds) = (configurations::<6>(&robot, 26), configurations::<6>(&robot, 27));
    let taus: Vec<[f64; 6]> = configurations::<6>(&robot, 28).iter().map(|t| t.map(|x| 10.0 * x)).collect();
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("generated", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_dyn::forward_dynamics(black_box(&qs[i]), black_box(&qds[i]), black_box(&taus[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric-aba", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            num::forward_dynamics(&robot, black_box(&qs[i]), black_box(&qds[i]), black_box(&taus[i]))
        })
    });
    g.finish();
}

/// `inverse_dynamics_derivatives`: generated (forward mode over Newton–Euler) vs central differences of the
/// numeric RNEA (24 evaluations: the numeric path has no derivatives of its own).
pub fn inverse_dynamics_derivatives(c: &mut Criterion) {
    let mut g = c.benchmark_group("inverse_dynamics_derivatives");
    let robot = numeric("puma560-dyn");
    let (qs, qds, qdds) =
        (configurations::<6>(&robot, 29), configurations::<6>(&robot, 30), configurations::<6>(&robot, 31));
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("generated", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_dyn::inverse_dynamics_derivatives(black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric-central-differences", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            let (q, qd, qdd) = (black_box(&qs[i]), black_box(&qds[i]), black_box(&qdds[i]));
            let h = 1e-6;
            let mut out = [[[0.0; 6]; 6]; 2];
            for (half, slot) in out.iter_mut().enumerate() {
                for j in 0..6 {
                    let (mut qp, mut qm, mut vp, mut vm) = (*q, *q, *qd, *qd);
                    if half == 0 {
                        (qp[j], qm[j]) = (q[j] + h, q[j] - h);
                    } else {
                        (vp[j], vm[j]) = (qd[j] + h, qd[j] - h);
                    }
                    let (tp, tm) = (num::rnea(&robot, &qp, &vp, qdd), num::rnea(&robot, &qm, &vm, qdd));
                    for (row, (a, b)) in slot.iter_mut().zip(tp.iter().zip(tm.iter())) {
                        row[j] = (a - b) / (2.0 * h);
                    }
                }
            }
            out
        })
    });
    g.finish();
}

/// `ik`: the generated closed form (all 8 branches) vs damped least squares from a seed 0.1 rad off the answer
/// (one branch).
pub fn ik(c: &mut Criterion) {
    let mut g = c.benchmark_group("ik");
    let robot = numeric("puma560-dyn");
    let qs = configurations::<6>(&robot, 25);
    let poses: Vec<[[f64; 4]; 4]> = qs.iter().map(puma560_dyn::fk).collect();
    let targets: Vec<_> = qs.iter().map(|q| num::fk(&robot, q)).collect();
    let seeds: Vec<[f64; 6]> = qs.iter().map(|q| q.map(|v| v + 0.1)).collect();
    let opts = DlsOptions::default();
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("generated", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_dyn::ik(black_box(&poses[i]))
        })
    });
    // fast vs std's sin_cos and atan2 on one arm (the robot file's geometry, `puma560` and `puma560_std_trig`)
    let fixed: Vec<[[f64; 4]; 4]> = qs.iter().map(puma560::fk).collect();
    g.bench_function(BenchmarkId::new("generated", "puma560-file"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560::ik(black_box(&fixed[i]))
        })
    });
    g.bench_function(BenchmarkId::new("generated-std-trig", "puma560-file"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            puma560_std_trig::ik(black_box(&fixed[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric", "puma560"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            num::dls_ik(&robot, black_box(&targets[i]), black_box(&seeds[i]), &opts)
        })
    });
    // the UR5 (three parallel axes): all 8 branches vs damped least squares on the same poses
    let ur = numeric("ur5");
    let ur_qs = configurations::<6>(&ur, 26);
    let ur_poses: Vec<[[f64; 4]; 4]> = ur_qs.iter().map(ur5::fk).collect();
    let ur_targets: Vec<_> = ur_qs.iter().map(|q| num::fk(&ur, q)).collect();
    let ur_seeds: Vec<[f64; 6]> = ur_qs.iter().map(|q| q.map(|v| v + 0.1)).collect();
    g.bench_function(BenchmarkId::new("generated", "ur5"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            ur5::ik(black_box(&ur_poses[i]))
        })
    });
    g.bench_function(BenchmarkId::new("numeric", "ur5"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            num::dls_ik(&ur, black_box(&ur_targets[i]), black_box(&ur_seeds[i]), &opts)
        })
    });
    // the Panda with q7 given (a wrist at the base, solved read backwards): all 8 branches
    let pa = numeric("panda");
    let pa_qs = configurations::<7>(&pa, 27);
    let pa_poses: Vec<[[f64; 4]; 4]> = pa_qs.iter().map(panda::fk).collect();
    g.bench_function(BenchmarkId::new("generated", "panda-q7-given"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            panda::ik(black_box(&pa_poses[i]), black_box(pa_qs[i][6]))
        })
    });
    g.finish();
}
