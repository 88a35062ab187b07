//! Every generated function equals kingen's numeric path (nalgebra) on 10,000 seeded random inputs: within
//! 1e-12 in `f64`, 1e-4 in `f32`. The references are built from kingen's robot files with the same values the
//! demo gives, independently of the macro's parsing (so the inline tables are checked against the files too),
//! and the generated `DH` consts are checked against them.

use generated_demo::{
    panda, planar3r, puma560, puma560_dyn, puma560_f32, puma560_std_trig, rrp, scara, sensor_head, stanford, ur5,
};
use generated_demo_no_std as no_std;
use kingen::numeric::{self, JacobianFrame, NumRobot};
use kingen::robot::{builtin, JointKind};
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const SAMPLES: usize = 10_000;

fn reference(name: &str, values: &[(&str, f64)]) -> NumRobot {
    let r = builtin(name).unwrap();
    r.numeric(&|n: Name| values.iter().find(|(k, _)| *k == n.as_str()).map(|(_, v)| *v)).unwrap()
}

const PUMA: &[(&str, f64)] = &[("a2", 0.4318), ("a3", 0.0203), ("d2", 0.15005), ("d4", 0.4318), ("d6", 0.05625)];

fn random_q<const N: usize>(rng: &mut ChaCha8Rng, num: &NumRobot) -> [f64; N] {
    std::array::from_fn(|i| match num.joints[i].kind {
        JointKind::Revolute => rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
        JointKind::Prismatic => rng.gen_range(-0.5..0.5),
    })
}

fn close(what: &str, got: f64, want: f64, tol: f64, q: &[f64]) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: generated {got} vs numeric {want} (|diff| {:e}) at q = {q:?}",
        (got - want).abs()
    );
}

/// fk, fk_all and jacobian of one f64 arm against the numeric path.
macro_rules! check_arm {
    ($m:ident, $num:expr, $seed:expr $(, $p:expr)?) => {{
        let num: NumRobot = $num;
        let mut rng = ChaCha8Rng::seed_from_u64($seed);
        for _ in 0..SAMPLES {
            let q: [f64; $m::DOF] = random_q(&mut rng, &num);
            let t = $m::fk(&q $(, $p)?);
            let r = numeric::fk(&num, &q);
            for i in 0..4 {
                for j in 0..4 {
                    close(&format!("{} fk[{i}][{j}]", stringify!($m)), t[i][j], r[(i, j)], 1e-12, &q);
                }
            }
            let all = $m::fk_all(&q $(, $p)?);
            for (k, frame) in numeric::fk_all(&num, &q).iter().enumerate() {
                for i in 0..4 {
                    for j in 0..4 {
                        close(&format!("{} fk_all[{k}][{i}][{j}]", stringify!($m)), all[k][i][j], frame[(i, j)], 1e-12, &q);
                    }
                }
            }
            let jac = $m::jacobian(&q $(, $p)?);
            let r = numeric::jacobian(&num, &q, JacobianFrame::Base);
            for i in 0..6 {
                for j in 0..$m::DOF {
                    close(&format!("{} jacobian[{i}][{j}]", stringify!($m)), jac[i][j], r[(i, j)], 1e-12, &q);
                }
            }
        }
    }};
}

/// The generated DH table holds the reference's numbers.
macro_rules! check_table {
    ($m:ident, $num:expr) => {{
        let num: NumRobot = $num;
        assert_eq!($m::DH.len(), num.dof());
        for (row, j) in $m::DH.iter().zip(&num.joints) {
            let kind = match row.kind {
                $m::JointKind::Revolute => JointKind::Revolute,
                $m::JointKind::Prismatic => JointKind::Prismatic,
            };
            assert_eq!(kind, j.kind);
            for (got, want) in
                [(row.a, j.a), (row.alpha, j.alpha), (row.d, j.d), (row.theta, j.theta), (row.offset, j.offset)]
            {
                assert!((f64::from(got) - want).abs() < 1e-6, "{} DH {row:?} vs {j:?}", stringify!($m));
            }
        }
    }};
}

#[test]
fn puma560() {
    check_table!(puma560, reference("puma560", PUMA));
    check_arm!(puma560, reference("puma560", PUMA), 1);
}

#[test]
fn stanford() {
    let values = [("d2", 0.154), ("d6", 0.263)];
    check_table!(stanford, reference("stanford", &values));
    check_arm!(stanford, reference("stanford", &values), 2);
}

#[test]
fn planar3r_inline_table_equals_the_robot_file() {
    let values = [("L1", 0.5), ("L2", 0.4), ("L3", 0.25)];
    check_table!(planar3r, reference("planar3r", &values));
    check_arm!(planar3r, reference("planar3r", &values), 3);
}

#[test]
fn scara_dh_columns_equal_the_robot_file() {
    let values = [("a1", 0.35), ("a2", 0.3), ("d1", 0.4), ("d4", 0.1)];
    check_table!(scara, reference("scara", &values));
    check_arm!(scara, reference("scara", &values), 4);
}

#[test]
fn rrp_modified_dh_with_run_time_parameters() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..20 {
        let p = rrp::Params { L1: rng.gen_range(0.1..1.0), L2: rng.gen_range(0.1..1.0), L3: rng.gen_range(0.1..1.0) };
        let num = reference("rrp", &[("L1", p.L1), ("L2", p.L2), ("L3", p.L3)]);
        let dh = rrp::dh(&p);
        assert_eq!(dh[1].a, p.L1);
        assert_eq!(dh[2].kind, rrp::JointKind::Prismatic);
        assert_eq!(rrp::CONVENTION, rrp::Convention::Modified);
        let mut q_rng = ChaCha8Rng::seed_from_u64(rng.gen());
        for _ in 0..SAMPLES / 20 {
            let q: [f64; 3] = random_q(&mut q_rng, &num);
            let t = rrp::fk(&q, &p);
            let r = numeric::fk(&num, &q);
            let jac = rrp::jacobian(&q, &p);
            let rj = numeric::jacobian(&num, &q, JacobianFrame::Base);
            for i in 0..4 {
                for j in 0..4 {
                    close(&format!("rrp fk[{i}][{j}]"), t[i][j], r[(i, j)], 1e-12, &q);
                }
            }
            for i in 0..6 {
                for j in 0..3 {
                    close(&format!("rrp jacobian[{i}][{j}]"), jac[i][j], rj[(i, j)], 1e-12, &q);
                }
            }
            let all = rrp::fk_all(&q, &p);
            for (k, frame) in numeric::fk_all(&num, &q).iter().enumerate() {
                for i in 0..4 {
                    for j in 0..4 {
                        close(&format!("rrp fk_all[{k}][{i}][{j}]"), all[k][i][j], frame[(i, j)], 1e-12, &q);
                    }
                }
            }
        }
    }
}

#[test]
fn puma560_on_std_trig() {
    let num = reference("puma560", PUMA);
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    for _ in 0..SAMPLES {
        let q: [f64; 6] = random_q(&mut rng, &num);
        let (t, r) = (puma560_std_trig::fk(&q), numeric::fk(&num, &q));
        let (jac, rj) = (puma560_std_trig::jacobian(&q), numeric::jacobian(&num, &q, JacobianFrame::Base));
        for i in 0..4 {
            for j in 0..4 {
                close("std-trig fk", t[i][j], r[(i, j)], 1e-12, &q);
            }
        }
        for i in 0..6 {
            for j in 0..6 {
                close("std-trig jacobian", jac[i][j], rj[(i, j)], 1e-12, &q);
            }
        }
    }
}

/// `fk_all` of a 6-joint `f32` module.
type FkAll32 = fn(&[f32; 6]) -> [[[f32; 4]; 4]; 6];

/// `f32` kernels (fast sincos, and libm's in the no_std crate) within 1e-4 of the `f64` numeric path.
fn check_f32(
    name: &str,
    seed: u64,
    fk: fn(&[f32; 6]) -> [[f32; 4]; 4],
    fk_all: Option<FkAll32>,
    jacobian: fn(&[f32; 6]) -> [[f32; 6]; 6],
) {
    let num = reference("puma560", PUMA);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..SAMPLES {
        let q64: [f64; 6] = random_q(&mut rng, &num);
        let q = q64.map(|x| x as f32);
        // compare at the f32 input actually used
        let q64 = q.map(f64::from);
        let (t, r) = (fk(&q), numeric::fk(&num, &q64));
        let (jac, rj) = (jacobian(&q), numeric::jacobian(&num, &q64, JacobianFrame::Base));
        for i in 0..4 {
            for j in 0..4 {
                close(&format!("{name} fk"), f64::from(t[i][j]), r[(i, j)], 1e-4, &q64);
            }
        }
        for i in 0..6 {
            for j in 0..6 {
                close(&format!("{name} jacobian"), f64::from(jac[i][j]), rj[(i, j)], 1e-4, &q64);
            }
        }
        if let Some(fk_all) = fk_all {
            let all = fk_all(&q);
            for (k, frame) in numeric::fk_all(&num, &q64).iter().enumerate() {
                for i in 0..4 {
                    for j in 0..4 {
                        close(&format!("{name} fk_all"), f64::from(all[k][i][j]), frame[(i, j)], 1e-4, &q64);
                    }
                }
            }
        }
    }
}

#[test]
fn puma560_f32() {
    check_table!(puma560_f32, reference("puma560", PUMA));
    check_f32("f32", 7, puma560_f32::fk, Some(puma560_f32::fk_all), puma560_f32::jacobian);
}

#[test]
fn no_std_builds() {
    check_f32(
        "no_std libm f32",
        8,
        no_std::puma560_libm_f32::fk,
        Some(no_std::puma560_libm_f32::fk_all),
        no_std::puma560_libm_f32::jacobian,
    );
    let num = reference("puma560", PUMA);
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..SAMPLES {
        let q: [f64; 6] = random_q(&mut rng, &num);
        let (t, r) = (no_std::puma560::fk(&q), numeric::fk(&num, &q));
        for i in 0..4 {
            for j in 0..4 {
                close("no_std fk", t[i][j], r[(i, j)], 1e-12, &q);
            }
        }
    }
}

/// Tolerance of the dynamics comparisons: 1e-12 relative to the torque's size (`1e-12 (1 + |want|)`); torques
/// reach tens of newton-metres, so a purely absolute 1e-12 would test the rounding of the reference.
fn dyn_tol(want: f64) -> f64 {
    1e-12 * (1.0 + want.abs())
}

#[test]
fn puma560_dyn_kinematics_and_dynamics() {
    let num = reference("puma560-dyn", &[]);
    check_arm!(puma560_dyn, reference("puma560-dyn", &[]), 11);
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let rate = |rng: &mut ChaCha8Rng| -> [f64; 6] { std::array::from_fn(|_| rng.gen_range(-2.0..2.0)) };
    for _ in 0..SAMPLES {
        let q: [f64; 6] = random_q(&mut rng, &num);
        let (qd, qdd) = (rate(&mut rng), rate(&mut rng));
        let m = puma560_dyn::mass_matrix(&q);
        let mr = numeric::mass_matrix(&num, &q);
        for i in 0..6 {
            for j in 0..6 {
                close(&format!("M[{i}][{j}]"), m[i][j], mr[(i, j)], dyn_tol(mr[(i, j)]), &q);
            }
        }
        let (g, gr) = (puma560_dyn::gravity(&q), numeric::gravity_torques(&num, &q));
        let (c, cr) = (puma560_dyn::coriolis(&q, &qd), numeric::coriolis_torques(&num, &q, &qd));
        let (tau, taur) = (puma560_dyn::inverse_dynamics(&q, &qd, &qdd), numeric::rnea(&num, &q, &qd, &qdd));
        let (f, fr) = (puma560_dyn::friction(&qd), numeric::friction_torques(&num, &qd));
        for i in 0..6 {
            close(&format!("F[{i}]"), f[i], fr[i], dyn_tol(fr[i]), &q);
            close(&format!("G[{i}]"), g[i], gr[i], dyn_tol(gr[i]), &q);
            close(&format!("C[{i}]"), c[i], cr[i], dyn_tol(cr[i]), &q);
            close(&format!("tau[{i}]"), tau[i], taur[i], dyn_tol(taur[i]), &q);
        }
    }
}

#[test]
fn jacobian_dot_qd_is_the_rate_of_the_jacobian() {
    // Jdot qd = d/dt (J(q(t)) qd) along q(t) = q + t qd, by central differences of the numeric Jacobian
    let num = reference("puma560-dyn", &[]);
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    for _ in 0..SAMPLES {
        let q: [f64; 6] = random_q(&mut rng, &num);
        let qd: [f64; 6] = std::array::from_fn(|_| rng.gen_range(-2.0..2.0));
        let got = puma560_dyn::jacobian_dot_qd(&q, &qd);
        let h = 1e-6;
        let at = |t: f64| -> [f64; 6] {
            let moved: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + t * b).collect();
            let j = numeric::jacobian(&num, &moved, JacobianFrame::Base);
            std::array::from_fn(|r| (0..6).map(|c| j[(r, c)] * qd[c]).sum())
        };
        let (plus, minus) = (at(h), at(-h));
        let fd: [f64; 6] = std::array::from_fn(|i| (plus[i] - minus[i]) / (2.0 * h));
        for i in 0..6 {
            close(&format!("Jdot_qd[{i}]"), got[i], fd[i], 1e-6 * (1.0 + fd[i].abs()), &q);
        }
    }
}

#[test]
fn puma560_dyn_forward_dynamics_and_derivatives() {
    let num = reference("puma560-dyn", &[]);
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let rate = |rng: &mut ChaCha8Rng, k: f64| -> [f64; 6] { std::array::from_fn(|_| rng.gen_range(-k..k)) };
    for _ in 0..SAMPLES {
        let q: [f64; 6] = random_q(&mut rng, &num);
        let (qd, qdd, tau) = (rate(&mut rng, 2.0), rate(&mut rng, 2.0), rate(&mut rng, 20.0));
        // forward dynamics against the articulated-body algorithm, and Newton–Euler of it gives tau back
        let a = puma560_dyn::forward_dynamics(&q, &qd, &tau);
        let ar = numeric::forward_dynamics(&num, &q, &qd, &tau);
        let back = numeric::rnea(&num, &q, &qd, &a);
        for i in 0..6 {
            close(&format!("qdd[{i}]"), a[i], ar[i], 1e-9 * (1.0 + ar.amax()), &q);
            close(&format!("tau[{i}]"), back[i], tau[i], 1e-9 * 20.0, &q);
        }
        // M^-1 M = 1, and d qdd / d tau = M^-1
        let (inv, m) = (puma560_dyn::mass_matrix_inverse(&q), numeric::mass_matrix(&num, &q));
        let fd_dyn = puma560_dyn::forward_dynamics_derivatives(&q, &qd, &tau);
        for i in 0..6 {
            for j in 0..6 {
                let unit: f64 = (0..6).map(|k| inv[i][k] * m[(k, j)]).sum();
                close(&format!("(Minv M)[{i}][{j}]"), unit, f64::from(u8::from(i == j)), 1e-9, &q);
                close(&format!("dqdd{i}/dtau{j}"), fd_dyn[2][i][j], inv[i][j], 1e-9 * (1.0 + inv[i][j].abs()), &q);
            }
        }
        // d qdd / d q and d qdd / d qd against central differences of forward_dynamics (itself equal to the
        // articulated-body algorithm above; the algorithm's own rounding, at the wrist's qdd of 10^5, is too coarse
        // to difference)
        let h = 1e-4;
        for part in 0..2 {
            for j in 0..6 {
                // a difference across qd_j = 0 measures the Coulomb friction's step, not a derivative
                if part == 1 && qd[j].abs() <= h {
                    continue;
                }
                let (mut qp, mut qm, mut vp, mut vm) = (q, q, qd, qd);
                if part == 0 {
                    (qp[j], qm[j]) = (q[j] + h, q[j] - h);
                } else {
                    (vp[j], vm[j]) = (qd[j] + h, qd[j] - h);
                }
                let (ap, am) =
                    (puma560_dyn::forward_dynamics(&qp, &vp, &tau), puma560_dyn::forward_dynamics(&qm, &vm, &tau));
                let size = ap.iter().chain(&am).fold(0.0f64, |m, x| m.max(x.abs()));
                for i in 0..6 {
                    let fd = (ap[i] - am[i]) / (2.0 * h);
                    let tol = 1e-6 * (1.0 + fd.abs()) + 100.0 * f64::EPSILON * size / h;
                    close(&format!("dqdd{i}/d{}{j}", ["q", "qd"][part]), fd_dyn[part][i][j], fd, tol, &q);
                }
            }
        }
        // derivatives against central differences of the numeric RNEA
        let d = puma560_dyn::inverse_dynamics_derivatives(&q, &qd, &qdd);
        let h = 1e-6;
        for half in 0..2 {
            for j in 0..6 {
                if half == 1 && qd[j].abs() <= h {
                    continue;
                }
                let (mut qp, mut qm, mut vp, mut vm) = (q, q, qd, qd);
                if half == 0 {
                    (qp[j], qm[j]) = (q[j] + h, q[j] - h);
                } else {
                    (vp[j], vm[j]) = (qd[j] + h, qd[j] - h);
                }
                let (tp, tm) = (numeric::rnea(&num, &qp, &vp, &qdd), numeric::rnea(&num, &qm, &vm, &qdd));
                for i in 0..6 {
                    let fd = (tp[i] - tm[i]) / (2.0 * h);
                    let what = format!("dtau{}/d{}{}", i + 1, ["q", "qd"][half], j + 1);
                    close(&what, d[half][i][j], fd, 1e-6 * (1.0 + fd.abs()), &q);
                }
            }
        }
    }
}

/// The angle `a - b` wrapped to `(-pi, pi]`.
fn angle_diff(a: f64, b: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let d = (a - b).rem_euclid(tau);
    if d > std::f64::consts::PI {
        d - tau
    } else {
        d
    }
}

/// Inverse kinematics of an `N`-joint arm with `B` branches, as `f64` arrays whatever the generated scalar.
type Ik<'a, const N: usize, const B: usize> = &'a dyn Fn(&[[f64; 4]; 4]) -> ([[f64; N]; B], [bool; B]);

/// On `SAMPLES` random configurations: every valid branch of `ik` reproduces the pose within `tol` (through
/// the numeric path's FK; f64 worst cases measured 5e-14 for the PUMA, 1.3e-12 next to the rrp's folded elbow), one branch equals q (mod 2 pi) within `q_tol` wherever the Jacobian's smallest
/// singular value is at least `sigma_min` (next to a singularity a rounding of the pose moves the joints
/// far), and all branches are valid (random poses are generic) in all but `misses` poses.
#[allow(clippy::too_many_arguments)]
fn check_ik<const N: usize, const B: usize>(
    name: &str,
    num: &NumRobot,
    seed: u64,
    ik: Ik<N, B>,
    tol: f64,
    q_tol: f64,
    sigma_min: f64,
    misses: usize,
) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut all_eight, mut worst, mut worst_q) = (0, 0f64, 0f64);
    for _ in 0..SAMPLES {
        let q: [f64; N] = random_q(&mut rng, num);
        let t = numeric::fk(num, &q);
        let pose: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| t[(i, j)]));
        let (branches, valid) = ik(&pose);
        let mut nearest = f64::INFINITY;
        for (b, qb) in branches.iter().enumerate() {
            assert!(qb.iter().all(|v| v.is_finite()), "{name}: branch {b} not finite at q = {q:?}");
            if !valid[b] {
                continue;
            }
            let t = numeric::fk(num, qb);
            for i in 0..4 {
                for j in 0..4 {
                    worst = worst.max((t[(i, j)] - pose[i][j]).abs());
                    close(&format!("{name} branch {b} fk[{i}][{j}]"), t[(i, j)], pose[i][j], tol, &q);
                }
            }
            nearest = nearest.min(qb.iter().zip(&q).map(|(a, b)| angle_diff(*a, *b).abs()).fold(0.0, f64::max));
        }
        let sigma = numeric::jacobian(num, &q, JacobianFrame::Base).singular_values().min();
        if sigma >= sigma_min {
            assert!(nearest < q_tol, "{name}: no branch equals q = {q:?} (mod 2 pi): {branches:?} {valid:?}");
            worst_q = worst_q.max(nearest);
        }
        all_eight += usize::from(valid.iter().all(|v| *v));
    }
    println!("{name}: worst pose error of a valid branch {worst:e}, worst joint error of the nearest {worst_q:e}");
    println!("{name}: {} of {SAMPLES} poses with fewer than {B} valid branches", SAMPLES - all_eight);
    assert!(all_eight + misses >= SAMPLES, "{name}: {} poses with fewer than {B} valid branches", SAMPLES - all_eight);
}

#[test]
fn puma560_ik_every_branch_reproduces_the_pose() {
    check_ik("ik", &reference("puma560-dyn", &[]), 13, &puma560_dyn::ik, 1e-10, 1e-6, 0.0, 0);
    check_ik("fixed-geometry ik", &reference("puma560", PUMA), 14, &puma560::ik, 1e-10, 1e-6, 0.0, 0);
    check_ik("std-trig ik", &reference("puma560", PUMA), 15, &puma560_std_trig::ik, 1e-10, 1e-6, 0.0, 0);
}

/// The `f32` build's `ik`: the same checks at `f32` precision (a pose is read to ~6e-8 relative).
#[test]
fn puma560_f32_ik() {
    let ik = |pose: &[[f64; 4]; 4]| {
        let (b, v) = puma560_f32::ik(&pose.map(|r| r.map(|x| x as f32)));
        (b.map(|r| r.map(f64::from)), v)
    };
    // a branch whose existence f32 cannot decide (the pose on the edge of its condition) may be lost
    check_ik("f32 ik", &reference("puma560", PUMA), 16, &ik, 1e-4, 1e-3, 0.02, SAMPLES / 1000);
    let ik = |pose: &[[f64; 4]; 4]| {
        let (b, v) = no_std::puma560_libm_f32::ik(&pose.map(|r| r.map(|x| x as f32)));
        (b.map(|r| r.map(f64::from)), v)
    };
    check_ik("no_std libm f32 ik", &reference("puma560", PUMA), 22, &ik, 1e-4, 1e-3, 0.02, SAMPLES / 1000);
}

#[test]
fn no_std_ik() {
    check_ik("no_std ik", &reference("puma560", PUMA), 23, &no_std::puma560::ik, 1e-10, 1e-6, 0.0, 0);
}

#[test]
fn ik_of_the_other_arms_reproduces_the_pose() {
    let stanford = reference("stanford", &[("d2", 0.154), ("d6", 0.263)]);
    check_ik("stanford ik", &stanford, 17, &stanford::ik, 1e-10, 1e-6, 0.0, 0);
    let planar3r = reference("planar3r", &[("L1", 0.5), ("L2", 0.4), ("L3", 0.25)]);
    check_ik("planar3r ik", &planar3r, 18, &planar3r::ik, 1e-10, 1e-6, 0.0, 0);
    let scara = reference("scara", &[("a1", 0.35), ("a2", 0.3), ("d1", 0.4), ("d4", 0.1)]);
    check_ik("scara ik", &scara, 19, &scara::ik, 1e-10, 1e-6, 0.0, 0);
    let p = rrp::Params { L1: 0.6, L2: 0.45, L3: 0.3 };
    let rrp_num = reference("rrp", &[("L1", p.L1), ("L2", p.L2), ("L3", p.L3)]);
    // a full pose fixes the rrp's orientation q1 + q2, so its second elbow root is flagged invalid: one branch
    check_ik("rrp ik", &rrp_num, 20, &|pose: &[[f64; 4]; 4]| rrp::ik(pose, &p), 1e-10, 1e-6, 0.0, SAMPLES);
}

/// The UR5 (three parallel axes): its `fk`, `fk_all`, `jacobian` against the numeric path, and every valid branch
/// of `ik` against the numeric FK. A random configuration often puts the other shoulder's planar arm out of reach,
/// so not every pose has 8 valid branches (the count is printed); next to a singularity (sigma_min below 1e-3) the
/// configuration itself is only found to what the Jacobian allows, so it is looked for elsewhere.
#[test]
fn ur5_kinematics_and_ik() {
    check_arm!(ur5, reference("ur5", &[]), 26);
    check_ik("ur5 ik", &reference("ur5", &[]), 27, &ur5::ik, 1e-9, 1e-6, 1e-3, SAMPLES);
}

type M4 = [[f64; 4]; 4];

fn mul4(a: &M4, b: &M4) -> M4 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The elementary motion `R{axis}(v)` or `T{axis}(v)` as a homogeneous matrix.
fn elementary(rotation: bool, axis: usize, v: f64) -> M4 {
    let mut m: M4 = std::array::from_fn(|i| std::array::from_fn(|j| f64::from(u8::from(i == j))));
    if rotation {
        let (s, c) = v.sin_cos();
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        m[i][i] = c;
        m[j][j] = c;
        m[i][j] = -s;
        m[j][i] = s;
    } else {
        m[axis][3] = v;
    }
    m
}

/// The sensor head's chain `Tx(x) Ty(y) Rz(yaw) Tz(h) Rz(q1) Tx(a1) Ry(q2) Tx(l) Tz(c)` multiplied out
/// numerically, with the base values the module bound.
fn sensor_head_reference(q: &[f64; 2], p: &sensor_head::Params) -> M4 {
    let (x, y, z) = (0, 1, 2);
    let motions = [
        (false, x, 1.5),
        (false, y, -0.25),
        (true, z, 0.5),
        (false, z, 1.2),
        (true, z, q[0]),
        (false, x, p.a1),
        (true, y, q[1]),
        (false, x, p.l),
        (false, z, p.c),
    ];
    motions.iter().fold(elementary(false, 0, 0.0), |t, &(r, a, v)| mul4(&t, &elementary(r, a, v)))
}

#[test]
fn sensor_head_chain_with_bound_and_run_time_parameters() {
    assert_eq!(sensor_head::CHAIN, "Tx(3/2) Ty(-1/4) Rz(1/2) Tz(6/5) Rz(q1) Tx(a1) Ry(q2) Tx(l) Tz(c)");
    assert_eq!(sensor_head::JOINTS, [sensor_head::JointKind::Revolute; 2]);
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for _ in 0..SAMPLES {
        let p = sensor_head::Params {
            a1: rng.gen_range(0.0..0.3),
            l: rng.gen_range(0.0..0.3),
            c: rng.gen_range(-0.1..0.1),
        };
        let q: [f64; 2] = std::array::from_fn(|_| rng.gen_range(-3.2..3.2));
        let (t, r) = (sensor_head::fk(&q, &p), sensor_head_reference(&q, &p));
        for i in 0..4 {
            for j in 0..4 {
                close("sensor_head fk", t[i][j], r[i][j], 1e-12, &q);
            }
        }
        // Jacobian columns by central differences of the reference: dp/dq_k, and the angular velocity from the
        // skew part of dR/dq_k R^T
        let jac = sensor_head::jacobian(&q, &p);
        let h = 1e-6;
        for k in 0..2 {
            let shifted = |d: f64| {
                let mut qq = q;
                qq[k] += d;
                sensor_head_reference(&qq, &p)
            };
            let (plus, minus) = (shifted(h), shifted(-h));
            let dt: M4 = std::array::from_fn(|i| std::array::from_fn(|j| (plus[i][j] - minus[i][j]) / (2.0 * h)));
            let w = |a: usize, b: usize| (0..3).map(|m| dt[a][m] * r[b][m]).sum::<f64>();
            let want = [dt[0][3], dt[1][3], dt[2][3], w(2, 1), w(0, 2), w(1, 0)];
            for (row, want) in want.iter().enumerate() {
                close("sensor_head jacobian", jac[row][k], *want, 1e-8, &q);
            }
        }
    }
}

/// The Panda's `ik(pose, q7)` (q7 held at the configuration's value): every valid branch reproduces the pose,
/// q7 is copied to its place, and the configuration is among the valid branches away from singularities.
#[test]
fn panda_ik_with_q7_given() {
    let num = reference("panda", &[]);
    let mut rng = ChaCha8Rng::seed_from_u64(28);
    for _ in 0..SAMPLES {
        let q: [f64; 7] = random_q(&mut rng, &num);
        let t = panda::fk(&q);
        let (branches, valid) = panda::ik(&t, q[6]);
        let mut nearest = f64::INFINITY;
        for (b, qb) in branches.iter().enumerate() {
            assert!(qb.iter().all(|v| v.is_finite()), "panda: branch {b} not finite at q = {q:?}");
            assert_eq!(qb[6], q[6], "panda: q7 is the value given");
            if !valid[b] {
                continue;
            }
            let r = numeric::fk(&num, qb);
            for i in 0..3 {
                for j in 0..4 {
                    close(&format!("panda branch {b} fk[{i}][{j}]"), r[(i, j)], t[i][j], 1e-9, &q);
                }
            }
            nearest = nearest.min(qb.iter().zip(&q).map(|(a, b)| angle_diff(*a, *b).abs()).fold(0.0, f64::max));
        }
        let j = numeric::jacobian(&num, &q, JacobianFrame::Base).remove_column(6);
        if j.singular_values().min() > 1e-3 {
            assert!(nearest < 1e-6, "panda: no branch equals q = {q:?}: {branches:?} {valid:?}");
        }
    }
}
