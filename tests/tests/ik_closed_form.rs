//! The closed-form inverse kinematics of every solvable built-in robot, checked against the numeric forward
//! kinematics (nalgebra) on random configurations and random parameter values: every valid branch reproduces the
//! pose, one branch is the configuration the pose came from (to 1e-7, or to what the Jacobian's smallest singular
//! value allows near a singularity), the PUMA has 8 distinct valid branches, unreachable poses have no valid
//! branch, and nothing is ever NaN.

use kingen::ik::{derive, Ik, Solution};
use kingen::numeric::{self, NumRobot};
use kingen::robot::{builtin, JointKind, Robot};
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::f64::consts::PI;

const SOLVABLE: [&str; 6] = ["puma560", "planar2r", "planar3r", "rrp", "scara", "stanford"];

struct Arm {
    robot: Robot,
    ik: Ik,
    num: NumRobot,
    params: BTreeMap<Name, f64>,
}

fn arm(name: &str, rng: &mut ChaCha8Rng) -> Arm {
    let robot = builtin(name).unwrap();
    let ik = derive(&robot).unwrap_or_else(|e| panic!("{name}: {e}"));
    let params: BTreeMap<Name, f64> = robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.2..1.0))).collect();
    let num = robot.numeric(&|n| params.get(&n).copied()).unwrap();
    Arm { robot, ik, num, params }
}

fn pose_of(a: &Arm, q: &[f64]) -> [f64; 12] {
    let m = numeric::fk(&a.num, q);
    std::array::from_fn(|k| m[(k / 4, k % 4)])
}

fn solve(a: &Arm, pose: &[f64; 12]) -> Vec<Solution> {
    a.ik.solve(pose, &|n| a.params.get(&n).copied()).unwrap()
}

fn random_q(a: &Arm, rng: &mut ChaCha8Rng) -> Vec<f64> {
    a.robot
        .joints
        .iter()
        .map(|j| match j.kind {
            JointKind::Revolute => rng.gen_range(-PI..PI),
            JointKind::Prismatic => rng.gen_range(-1.0..1.0),
        })
        .collect()
}

/// Distance between joint vectors, revolute joints modulo 2 pi.
fn joint_distance(a: &Arm, p: &[f64], q: &[f64]) -> f64 {
    a.robot
        .joints
        .iter()
        .zip(p.iter().zip(q))
        .map(|(j, (x, y))| match j.kind {
            JointKind::Revolute => ((x - y + PI).rem_euclid(2.0 * PI) - PI).abs(),
            JointKind::Prismatic => (x - y).abs(),
        })
        .fold(0.0, f64::max)
}

fn pose_error(a: &Arm, q: &[f64], pose: &[f64; 12]) -> f64 {
    pose_of(a, q).iter().zip(pose).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn round_trip(name: &str, configurations: usize, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let a = arm(name, &mut rng);
    for _ in 0..configurations {
        let q = random_q(&a, &mut rng);
        let pose = pose_of(&a, &q);
        let sols = solve(&a, &pose);
        assert_eq!(sols.len(), a.ik.branches);
        let mut nearest = f64::INFINITY;
        for s in &sols {
            assert!(s.q.iter().all(|x| x.is_finite()), "{name}: NaN or infinity in {s:?} for q = {q:?}");
            if s.valid {
                let e = pose_error(&a, &s.q, &pose);
                assert!(e < 1e-9, "{name}: a valid branch {:?} misses the pose by {e:e} (q = {q:?})", s.q);
                nearest = nearest.min(joint_distance(&a, &s.q, &q));
            }
        }
        // Near a singularity the joints are only as well determined as the Jacobian allows: a pose known to
        // 1e-9 fixes them to 1e-9 / sigma_min.
        let sigma_min =
            numeric::jacobian(&a.num, &q, numeric::JacobianFrame::Base).svd(false, false).singular_values.min();
        let tolerance = 1e-7_f64.max(1e-9 / sigma_min);
        assert!(
            nearest < tolerance,
            "{name}: no branch is q = {q:?} (nearest {nearest:e}, sigma_min {sigma_min:e}); branches {sols:?}"
        );
        if name == "puma560" {
            let valid: Vec<&Solution> = sols.iter().filter(|s| s.valid).collect();
            assert_eq!(valid.len(), 8, "{name}: {sols:?}");
            for (i, s) in valid.iter().enumerate() {
                for t in &valid[i + 1..] {
                    assert!(
                        joint_distance(&a, &s.q, &t.q) > 1e-6,
                        "{name}: two equal branches {s:?} {t:?} at q = {q:?}"
                    );
                }
            }
        }
    }
}

/// The 10,000 configurations per robot (about 2 s for all six in the test profile).
#[test]
fn every_valid_branch_reproduces_the_pose_and_one_is_the_configuration() {
    for (k, name) in SOLVABLE.iter().enumerate() {
        round_trip(name, 10_000, 200 + k as u64);
    }
}

#[test]
fn branch_counts() {
    let counts: Vec<(&str, usize)> =
        SOLVABLE.iter().map(|n| (*n, derive(&builtin(n).unwrap()).unwrap().branches)).collect();
    assert_eq!(counts, [("puma560", 8), ("planar2r", 2), ("planar3r", 2), ("rrp", 2), ("scara", 2), ("stanford", 8)]);
}

/// A pose rotated about `axis` (0 = x, 1 = y, 2 = z) by `angle`, at position `p`.
fn pose(axis: usize, angle: f64, p: [f64; 3]) -> [f64; 12] {
    let (c, s) = (angle.cos(), angle.sin());
    let r = match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    };
    std::array::from_fn(|k| if k % 4 == 3 { p[k / 4] } else { r[k / 4][k % 4] })
}

#[test]
fn unreachable_poses_have_no_valid_branch_and_no_nan() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for name in SOLVABLE {
        let a = arm(name, &mut rng);
        let mut unreachable = vec![pose(2, 0.3, [50.0, -40.0, 0.0]), pose(0, 0.7, [30.0, 20.0, 10.0])];
        if name == "stanford" {
            // the slide reaches any distance; inside the cylinder of radius d2 about axis 1 it cannot
            unreachable = vec![pose(1, 0.2, [0.0, 0.0, 0.3])];
        }
        if a.ik.dof < 6 {
            // a reachable position with an orientation the arm cannot take
            let q = random_q(&a, &mut rng);
            let mut p = pose_of(&a, &q);
            let tilted = pose(0, 0.4, [p[3], p[7], p[11]]);
            p[..3].copy_from_slice(&tilted[..3]);
            p[4..7].copy_from_slice(&tilted[4..7]);
            p[8..11].copy_from_slice(&tilted[8..11]);
            unreachable.push(p);
        }
        for p in unreachable {
            let sols = solve(&a, &p);
            for s in &sols {
                assert!(!s.valid, "{name}: a valid branch {s:?} at the unreachable pose {p:?}");
                assert!(s.q.iter().all(|x| x.is_finite()), "{name}: {s:?}");
            }
        }
    }
}

#[test]
fn wrist_singularity_still_gives_valid_branches() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for name in ["puma560", "stanford"] {
        let a = arm(name, &mut rng);
        for _ in 0..20 {
            let mut q = random_q(&a, &mut rng);
            q[4] = 0.0;
            let p = pose_of(&a, &q);
            let sols = solve(&a, &p);
            let valid: Vec<&Solution> = sols.iter().filter(|s| s.valid).collect();
            assert!(!valid.is_empty(), "{name}: no valid branch at the wrist singularity");
            let (mut zero, mut pi) = (0, 0);
            for s in valid {
                assert!(s.q.iter().all(|x| x.is_finite()));
                assert!(pose_error(&a, &s.q, &p) < 1e-9, "{name}: {s:?}");
                // the convention where s5 = 0: q4 = 0 for one wrist sign and pi for the other (the other wrist is
                // q4 + pi, there as everywhere), q6 takes the whole rotation
                if s.q[4].sin().abs() < 1e-9 {
                    if s.q[3].abs() < 1e-9 {
                        zero += 1;
                    } else {
                        assert!((s.q[3].abs() - PI).abs() < 1e-9, "{name}: q4 = {} at s5 = 0", s.q[3]);
                        pi += 1;
                    }
                }
            }
            // the branches of the configuration itself are singular, both wrists among them
            assert!(zero >= 1 && pi >= 1, "{name}: {sols:?}");
        }
    }
}

#[test]
fn shoulder_and_boundary_poses_stay_finite() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for name in SOLVABLE {
        let a = arm(name, &mut rng);
        // the zero configuration is a boundary (stretched arm) or singular pose for most arms
        let q = vec![0.0; a.ik.dof];
        let p = pose_of(&a, &q);
        let sols = solve(&a, &p);
        assert!(sols.iter().all(|s| s.q.iter().all(|x| x.is_finite())), "{name}: {sols:?}");
        for s in sols.iter().filter(|s| s.valid) {
            assert!(pose_error(&a, &s.q, &p) < 1e-6, "{name}: {s:?}");
        }
        assert!(sols.iter().any(|s| s.valid), "{name}: the zero configuration has no valid branch");
    }
}
