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
use criterion::{BenchmarkId, Criterion};
use generated_demo::ur5;
use ik_geo::inverse_kinematics::auxiliary::Matrix3x7;
use ik_geo::nalgebra::{Matrix3, Matrix3x6, Vector3};
use ik_geo::robot::{gen_six_dof, three_parallel_two_intersecting, two_intersecting, two_parallel, IKSolver};
use kingen::numeric::{self as num, NumRobot};
use std::hint::black_box;

/// IK-Geo's description of `robot` (six revolute joints): `h`, `p`, and the tool's rotation at `q = 0`, which
/// IK-Geo's poses leave out (`R_kingen = R_ikgeo * R0`); `solver` picks IK-Geo's solver for the arm's class.
fn ik_geo_arm_with(
    robot: &NumRobot,
    solver: fn(Matrix3x6<f64>, Matrix3x7<f64>) -> ik_geo::robot::Robot,
) -> (ik_geo::robot::Robot, Matrix3<f64>) {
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
    (solver(h, p), r0)
}

/// [`ik_geo_arm_with`] IK-Geo's solver for the UR5's class.
fn ik_geo_arm(robot: &NumRobot) -> (ik_geo::robot::Robot, Matrix3<f64>) {
    ik_geo_arm_with(robot, three_parallel_two_intersecting)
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

/// A random standard DH table of six revolute joints (seeded), changed by `shape`.
fn random_6r(seed: u64, shape: fn(&mut [[f64; 3]; 6])) -> NumRobot {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut rows: [[f64; 3]; 6] =
        std::array::from_fn(|_| [rng.gen_range(0.05..1.0), rng.gen_range(-3.1..3.1), rng.gen_range(-1.0..1.0)]);
    shape(&mut rows);
    let mut robot = numeric("puma560-dyn");
    for (j, r) in robot.joints.iter_mut().zip(rows) {
        (j.a, j.alpha, j.d, j.offset) = (r[0], r[1], r[2], 0.0);
    }
    robot.base.fill_with_identity();
    robot.tool.fill_with_identity();
    robot
}

/// `ik-general-peer`: kingen's general 6R method (`kingen::numeric::General6r`, every solution, at run time)
/// beside IK-Geo on arms without a closed form, on the same poses in one run: IK-Geo's 1D searches where the
/// arm has one (axes 2 and 3 parallel: `two_parallel`; axes 5 and 6 meeting: `two_intersecting`) and its 2D
/// search on a general arm (`gen_six_dof`). Before timing, both are checked on every pose: each returned
/// solution's pose, and how often the configuration the pose came from is among the answers (printed).
pub fn ik_general_peer(c: &mut Criterion) {
    type Solver = fn(Matrix3x6<f64>, Matrix3x7<f64>) -> ik_geo::robot::Robot;
    let arms: [(&str, NumRobot, Solver); 3] = [
        ("two-parallel", random_6r(31, |r| r[1][1] = 0.0), two_parallel),
        ("two-intersecting", random_6r(32, |r| (r[4][0], r[4][2]) = (0.0, 0.0)), two_intersecting),
        ("general", random_6r(33, |_| {}), gen_six_dof),
    ];
    let mut g = c.benchmark_group("ik-general-peer");
    for (name, robot, solver) in arms {
        let general = num::General6r::new(&robot).expect("six revolute joints");
        let (geo, r0) = ik_geo_arm_with(&robot, solver);
        let qs = configurations::<6>(&robot, 27);
        let poses: Vec<_> = qs.iter().map(|q| num::fk(&robot, q)).collect();
        let geo_poses: Vec<_> = poses
            .iter()
            .map(|t| ik_geo_pose(&std::array::from_fn(|i| std::array::from_fn(|j| t[(i, j)])), &r0))
            .collect();
        for (q, (r, p)) in qs.iter().zip(&geo_poses) {
            let (rg, pg) = geo.fk(q);
            assert!(
                (rg - r).norm() < 1e-9 && (pg - p).norm() < 1e-9,
                "{name}: IK-Geo's FK differs from kingen's at {q:?}"
            );
        }
        // IK-Geo's 1D and 2D searches return least-squares answers from a sampled search (pose errors about
        // 1e-5 .. 1e-4 here): they are counted within 1e-3 of the pose, the configuration within 1e-2 rad
        let (mut ours, mut theirs, mut ours_count, mut theirs_count, mut worst) = (0, 0, 0, 0, 0.0f64);
        for ((q, pose), (r, p)) in qs.iter().zip(&poses).zip(&geo_poses) {
            let near = |a: &[f64], tol: f64| a.iter().zip(q).all(|(x, y)| wrapped(x - y).abs() < tol);
            let found = general.solve(pose);
            ours_count += found.len();
            ours += found.iter().any(|s| near(&s.q, 1e-6)) as usize;
            for s in &found {
                worst = worst.max((num::fk(&robot, &s.q) - pose).abs().max());
            }
            let answers = geo.ik(*r, *p);
            let close: Vec<_> =
                answers.iter().filter(|(a, _)| (num::fk(&robot, a.as_slice()) - pose).abs().max() < 1e-3).collect();
            theirs_count += close.len();
            theirs += close.iter().any(|(a, _)| near(a.as_slice(), 1e-2)) as usize;
        }
        println!(
            "{name}: kingen found the source configuration in {ours} of {COUNT} poses, {ours_count} solutions, \
             largest pose error {worst:.1e}; IK-Geo in {theirs}, {theirs_count} answers within 1e-3 of the pose"
        );
        let mut i = 0usize;
        g.bench_function(BenchmarkId::new("kingen-general6r", name), |b| {
            b.iter(|| {
                i = (i + 1) & (COUNT - 1);
                general.solve(black_box(&poses[i]))
            })
        });
        g.bench_function(BenchmarkId::new("ik-geo", name), |b| {
            b.iter(|| {
                i = (i + 1) & (COUNT - 1);
                let (r, p) = &geo_poses[i];
                geo.ik(black_box(*r), black_box(*p))
            })
        });
    }
    g.finish();
}
