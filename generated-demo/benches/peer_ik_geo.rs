//! The UR5's inverse kinematics beside IK-Geo (Elias & Wen, the `ik-geo` crate), the fastest published solver of
//! its class, on the same poses in one run. Built only with `--features peer-ik-geo` (`ik-geo` builds NLopt from
//! C sources with cmake, which CI does not need):
//!
//! ```text
//! cargo bench -p generated-demo --features peer-ik-geo --bench bench_main -- ik-peer/
//! ```
//!
//! IK-Geo takes the arm as joint axes `h_i` and offsets `p_{i-1,i}` at the zero configuration (product of
//! exponentials, the tool's rotation the identity there); they are read off kingen's numeric FK of the same DH
//! table, so both solve the same arm, and the setup checks that IK-Geo's FK and answers agree with kingen's.

use crate::inputs::{configurations, numeric, COUNT};
use criterion::{black_box, BenchmarkId, Criterion};
use generated_demo::ur5;
use ik_geo::inverse_kinematics::auxiliary::Matrix3x7;
use ik_geo::nalgebra::{Matrix3, Matrix3x6, Vector3};
use ik_geo::robot::{three_parallel_two_intersecting, IKSolver};
use kingen::numeric::{self as num, NumRobot};

/// IK-Geo's description of `robot` (six revolute joints): `h`, `p`, and the tool's rotation at `q = 0`, which
/// IK-Geo's poses leave out (`R_kingen = R_ikgeo * R0`).
fn ik_geo_arm(robot: &NumRobot) -> (ik_geo::robot::Robot, Matrix3<f64>) {
    let zero = [0.0; 6];
    let frames = num::fk_all(robot, &zero);
    let axes = num::joint_axes(robot, &frames);
    let tool = num::fk(robot, &zero);
    let mut h = Matrix3x6::zeros();
    let mut p = Matrix3x7::zeros();
    let mut previous = Vector3::zeros();
    for (i, axis) in axes.iter().enumerate() {
        h.set_column(i, &Vector3::new(axis.z[0], axis.z[1], axis.z[2]));
        let origin = Vector3::new(axis.origin[0], axis.origin[1], axis.origin[2]);
        p.set_column(i, &(origin - previous));
        previous = origin;
    }
    p.set_column(6, &(Vector3::new(tool[(0, 3)], tool[(1, 3)], tool[(2, 3)]) - previous));
    let r0 = Matrix3::from_fn(|i, j| tool[(i, j)]);
    (three_parallel_two_intersecting(h, p), r0)
}

/// The pose as IK-Geo takes it.
fn ik_geo_pose(t: &[[f64; 4]; 4], r0: &Matrix3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    let r = Matrix3::from_fn(|i, j| t[i][j]);
    (r * r0.transpose(), Vector3::new(t[0][3], t[1][3], t[2][3]))
}

/// Wraps an angle difference into (-pi, pi].
fn wrapped(a: f64) -> f64 {
    let w = a.rem_euclid(std::f64::consts::TAU);
    if w > std::f64::consts::PI {
        w - std::f64::consts::TAU
    } else {
        w
    }
}

/// `ik-peer`: kingen's generated `ur5::ik` (all 8 branches with validity flags) vs IK-Geo's
/// `three_parallel_two_intersecting` (every solution, allocated in `Vec`s) on the same poses.
pub fn ik_peer(c: &mut Criterion) {
    let robot = numeric("ur5");
    let (solver, r0) = ik_geo_arm(&robot);
    let qs = configurations::<6>(&robot, 26);
    let poses: Vec<[[f64; 4]; 4]> = qs.iter().map(ur5::fk).collect();
    let geo_poses: Vec<_> = poses.iter().map(|t| ik_geo_pose(t, &r0)).collect();
    // the same arm: IK-Geo's FK gives kingen's pose, and the configuration is among IK-Geo's answers
    let mut found = 0;
    for (q, (r, p)) in qs.iter().zip(&geo_poses) {
        let (rg, pg) = solver.fk(q);
        assert!((rg - r).norm() < 1e-9 && (pg - p).norm() < 1e-9, "IK-Geo's FK differs from kingen's at {q:?}");
        let answers = solver.ik(*r, *p);
        found += answers.iter().any(|(a, _)| a.iter().zip(q).all(|(x, y)| wrapped(x - y).abs() < 1e-6)) as usize;
    }
    assert!(found * 10 >= COUNT * 9, "IK-Geo found the configuration in only {found} of {COUNT} poses");

    let mut g = c.benchmark_group("ik-peer");
    let mut i = 0usize;
    g.bench_function(BenchmarkId::new("kingen-generated", "ur5"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            ur5::ik(black_box(&poses[i]))
        })
    });
    g.bench_function(BenchmarkId::new("ik-geo", "ur5"), |b| {
        b.iter(|| {
            i = (i + 1) & (COUNT - 1);
            let (r, p) = &geo_poses[i];
            solver.ik(black_box(*r), black_box(*p))
        })
    });
    g.finish();
}
