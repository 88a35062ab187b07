//! What the emitter tests share: seeded inputs, the numeric path's value of each generated function, and the
//! comparison of an emitted module's outputs (every kernel's values, then its flags, per sample) with it.
#![allow(dead_code)] // each test file uses a part

use kingen::emit::module::{Kernel, Scalar};
use kingen::numeric::{self, JacobianFrame, NumRobot};
use kingen::robot::{JointKind, Robot};
use kingen::sym::Name;
use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random inputs per arm.
pub const SAMPLES: usize = 10_000;

/// Parameter values for an arm: lengths between 0.1 and 1 (seeded).
pub fn parameter_values(r: &Robot, seed: u64) -> Vec<(Name, f64)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    r.parameters().into_iter().map(|p| (p, rng.gen_range(0.1..1.0))).collect()
}

/// One sample: the inputs every kernel may read.
pub struct Sample {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    pub tau: Vec<f64>,
    pub pose: [f64; 16],
}

pub fn samples(num: &NumRobot, seed: u64, count: usize) -> Vec<Sample> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = num.dof();
    (0..count)
        .map(|_| {
            let q: Vec<f64> = num
                .joints
                .iter()
                .map(|j| match j.kind {
                    JointKind::Revolute => rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
                    JointKind::Prismatic => rng.gen_range(-0.5..0.5),
                })
                .collect();
            let mut v = || (0..n).map(|_| rng.gen_range(-2.0..2.0)).collect::<Vec<f64>>();
            let (qd, qdd, tau) = (v(), v(), v());
            let t = numeric::fk(num, &q);
            let pose = std::array::from_fn(|k| t[(k / 4, k % 4)]);
            Sample { q, qd, qdd, tau, pose }
        })
        .collect()
}

pub fn close(what: &str, got: f64, want: f64, tol: f64, s: &Sample) {
    assert!(
        (got - want).abs() <= tol * (1.0 + want.abs()),
        "{what}: C {got} vs numeric {want} (|diff| {:e}) at q = {:?}",
        (got - want).abs(),
        s.q
    );
}

pub fn matrix(m: &DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)])).collect()
}

/// The numeric path's value of kernel `name` at a sample (row-major), or `None` for `ik` (checked by its poses).
pub fn reference(name: &str, num: &NumRobot, s: &Sample) -> Option<Vec<f64>> {
    let n = num.dof();
    Some(match name {
        "fk" => matrix(&DMatrix::from_column_slice(4, 4, numeric::fk(num, &s.q).as_slice())),
        "fk_all" => numeric::fk_all(num, &s.q)
            .iter()
            .flat_map(|t| matrix(&DMatrix::from_column_slice(4, 4, t.as_slice())))
            .collect(),
        "jacobian" => matrix(&numeric::jacobian(num, &s.q, JacobianFrame::Base)),
        "jacobian_dot_qd" => {
            // d/dt (J qd) at constant qd: a central difference along qd
            let h = 1e-6;
            let at = |sign: f64| {
                let q: Vec<f64> = s.q.iter().zip(&s.qd).map(|(q, v)| q + sign * h * v).collect();
                numeric::jacobian(num, &q, JacobianFrame::Base) * nalgebra::DVector::from_column_slice(&s.qd)
            };
            ((at(1.0) - at(-1.0)) / (2.0 * h)).iter().copied().collect()
        }
        "mass_matrix" => matrix(&numeric::mass_matrix(num, &s.q)),
        "mass_matrix_inverse" => matrix(&numeric::mass_matrix(num, &s.q).try_inverse().expect("M invertible")),
        "gravity" => numeric::gravity_torques(num, &s.q).iter().copied().collect(),
        "coriolis" => numeric::coriolis_torques(num, &s.q, &s.qd).iter().copied().collect(),
        "friction" => numeric::friction_torques(num, &s.qd).iter().copied().collect(),
        "inverse_dynamics" => numeric::rnea(num, &s.q, &s.qd, &s.qdd).iter().copied().collect(),
        "forward_dynamics" => numeric::forward_dynamics(num, &s.q, &s.qd, &s.tau).iter().copied().collect(),
        "ik" => return None,
        other => panic!("no numeric reference for `{other}`: add one to this test ({n} joints)"),
    })
}

/// The tolerance of kernel `name`, relative to `1 + |value|`: rounding only, except the finite difference.
pub fn tolerance(name: &str, scalar: Scalar) -> f64 {
    match (name, scalar) {
        (_, Scalar::F32) => 2e-4,
        ("jacobian_dot_qd", _) => 1e-6,
        ("forward_dynamics" | "mass_matrix_inverse", _) => 1e-8,
        _ => 1e-11,
    }
}

pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// The inputs of every sample, flat: `q, qd, qdd, tau, pose` (row-major), as the harnesses read them.
#[must_use]
pub fn flat_inputs(samples: &[Sample]) -> Vec<u8> {
    let mut input = Vec::new();
    for s in samples {
        for v in s.q.iter().chain(&s.qd).chain(&s.qdd).chain(&s.tau).chain(&s.pose) {
            input.extend_from_slice(&v.to_le_bytes());
        }
    }
    input
}

/// Little-endian doubles.
#[must_use]
pub fn doubles(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().unwrap())).collect()
}

/// Checks an emitted module's outputs `out` (per sample, every kernel's values then flags) against the numeric
/// path; `label` names the build in messages.
pub fn check_outputs(
    robot: &str,
    num: &NumRobot,
    ks: &[Kernel],
    samples: &[Sample],
    out: &[f64],
    scalar: Scalar,
    label: &str,
) {
    let per_sample: usize = ks.iter().map(|k| k.shape.iter().product::<usize>() + k.flags).sum();
    assert_eq!(out.len(), per_sample * samples.len(), "{robot} ({label}): {} values written", out.len());
    let mut near = 0usize;
    for (s, chunk) in samples.iter().zip(out.chunks_exact(per_sample)) {
        let mut at = 0;
        for k in ks {
            let count: usize = k.shape.iter().product();
            let got = &chunk[at..at + count];
            match reference(&k.name, num, s) {
                Some(want) => {
                    assert_eq!(want.len(), count, "{robot} {}", k.name);
                    let tol = tolerance(&k.name, scalar);
                    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                        close(&format!("{robot} {}[{i}] ({label})", k.name), *g, *w, tol, s);
                    }
                }
                None => {
                    // every valid branch reproduces the pose; one of them is q where the arm is not singular
                    let n = k.shape[1];
                    let flags = &chunk[at + count..at + count + k.flags];
                    let mut nearest = f64::INFINITY;
                    for (b, qb) in got.chunks_exact(n).enumerate() {
                        assert!(qb.iter().all(|v| v.is_finite()), "{robot} ik branch {b} not finite at {:?}", s.q);
                        if flags[b] < 0.5 {
                            continue;
                        }
                        let tb = numeric::fk(num, qb);
                        let tol = if scalar == Scalar::F32 { 2e-3 } else { 1e-9 };
                        for (i, w) in s.pose.iter().enumerate() {
                            close(
                                &format!("{robot} ik branch {b} pose[{i}] ({label})"),
                                tb[(i / 4, i % 4)],
                                *w,
                                tol,
                                s,
                            );
                        }
                        nearest = nearest.min(qb.iter().zip(&s.q).map(|(a, b)| angle_diff(*a, *b)).fold(0.0, f64::max));
                    }
                    near += usize::from(nearest < 1e-5);
                }
            }
            at += count + k.flags;
        }
    }
    if ks.iter().any(|k| k.name == "ik") {
        println!("{robot} ({label}): ik has a branch equal to q in {near} of {} poses", samples.len());
        assert!(near * 100 >= samples.len() * 95, "{robot} ({label}): ik found q in only {near} poses");
    }
}
