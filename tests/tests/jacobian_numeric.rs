//! The closed-form Jacobian of every built-in robot (base and tool frame, through the presented forms' program)
//! equals the numeric geometric Jacobian and a central finite difference of the numeric FK; the closed-form
//! static torques equal `J^T F` of the numeric Jacobian.

use kingen::kinematics::{forward_kinematics, jacobian, presented_torques, JacobianFrame, WRENCH};
use kingen::numeric::{self, NumRobot};
use kingen::robot::{builtin, builtin_names};
use kingen::sym::{present, Name, Program};
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

const CONFIGURATIONS: usize = 1000;
const TOLERANCE: f64 = 1e-9;

/// The Jacobian by central differences of the numeric FK: the position directly, the angular velocity from the
/// skew part of `dR/dq R^T`.
fn finite_difference_jacobian(robot: &NumRobot, q: &[f64]) -> DMatrix<f64> {
    let h = 1e-5;
    let r: Matrix3<f64> = numeric::fk(robot, q).fixed_view::<3, 3>(0, 0).into_owned();
    let mut jac = DMatrix::zeros(6, q.len());
    for i in 0..q.len() {
        let at = |delta: f64| -> Matrix4<f64> {
            let mut q = q.to_vec();
            q[i] += delta;
            numeric::fk(robot, &q)
        };
        let d = (at(h) - at(-h)) / (2.0 * h);
        let w = d.fixed_view::<3, 3>(0, 0) * r.transpose();
        let omega = Vector3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) / 2.0;
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&d.fixed_view::<3, 1>(0, 3));
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&omega);
    }
    jac
}

struct Arm {
    name: &'static str,
    params: BTreeMap<Name, f64>,
    num: NumRobot,
    base: Program,
    tool: Program,
    torques: Program,
}

fn arm(name: &'static str, rng: &mut ChaCha8Rng) -> Arm {
    let robot = builtin(name).unwrap();
    let fk = forward_kinematics(&robot).unwrap();
    let program = |frame| {
        let j = jacobian(&fk, frame);
        let entries = j.named_entries().into_iter().map(|(n, p)| (n, present(&p))).collect();
        Program::build(robot.joint_names(), entries)
    };
    let torques = presented_torques(&jacobian(&fk, JacobianFrame::Base))
        .into_iter()
        .enumerate()
        .map(|(i, e)| (format!("tau{}", i + 1), e))
        .collect();
    let params: BTreeMap<Name, f64> = robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.1..1.0))).collect();
    let num = robot.numeric(&|n| params.get(&n).copied()).unwrap();
    Arm {
        name,
        params,
        num,
        base: program(JacobianFrame::Base),
        tool: program(JacobianFrame::Tool),
        torques: Program::build(robot.joint_names(), torques),
    }
}

fn eval(p: &Program, values: &BTreeMap<Name, f64>, dof: usize) -> DMatrix<f64> {
    let out = p.eval(&|n| values.get(&n).copied()).unwrap();
    DMatrix::from_row_slice(out.len() / dof, dof, &out)
}

fn max_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).abs().max()
}

#[test]
fn closed_form_jacobian_equals_numeric_and_finite_differences() {
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    for name in builtin_names() {
        let arm = arm(name, &mut rng);
        let dof = arm.num.dof();
        let mut worst = (0.0_f64, 0.0_f64, 0.0_f64);
        for _ in 0..CONFIGURATIONS {
            let q: Vec<f64> = (0..dof).map(|_| rng.gen_range(-3.2..3.2)).collect();
            let mut v = arm.params.clone();
            v.extend(q.iter().enumerate().map(|(i, x)| (Name::joint(i + 1), *x)));
            let base = eval(&arm.base, &v, dof);
            let reference = numeric::jacobian(&arm.num, &q, JacobianFrame::Base);
            let tool = eval(&arm.tool, &v, dof);
            let fd = finite_difference_jacobian(&arm.num, &q);
            let errors = (
                max_diff(&base, &reference),
                max_diff(&tool, &numeric::jacobian(&arm.num, &q, JacobianFrame::Tool)),
                max_diff(&base, &fd),
            );
            assert!(
                errors.0 < TOLERANCE && errors.1 < TOLERANCE && errors.2 < TOLERANCE,
                "{}: (numeric base, numeric tool, finite differences) errors {errors:?} at q = {q:?}",
                arm.name
            );
            worst = (worst.0.max(errors.0), worst.1.max(errors.1), worst.2.max(errors.2));
        }
        eprintln!(
            "{name}: worst |closed - numeric| base {:.1e}, tool {:.1e}; |closed - finite difference| {:.1e}",
            worst.0, worst.1, worst.2
        );
    }
}

#[test]
fn closed_form_static_torques_equal_numeric_j_transpose_f() {
    let mut rng = ChaCha8Rng::seed_from_u64(32);
    for name in builtin_names() {
        let arm = arm(name, &mut rng);
        let dof = arm.num.dof();
        for _ in 0..200 {
            let q: Vec<f64> = (0..dof).map(|_| rng.gen_range(-3.2..3.2)).collect();
            let f: Vec<f64> = (0..6).map(|_| rng.gen_range(-10.0..10.0)).collect();
            let mut v = arm.params.clone();
            v.extend(q.iter().enumerate().map(|(i, x)| (Name::joint(i + 1), *x)));
            v.extend(WRENCH.iter().zip(&f).map(|(n, x)| (Name::new(n).unwrap(), *x)));
            let tau = eval(&arm.torques, &v, 1);
            let reference =
                numeric::jacobian(&arm.num, &q, JacobianFrame::Base).transpose() * DMatrix::from_column_slice(6, 1, &f);
            assert!(max_diff(&tau, &reference) < 1e-9, "{name}: tau {tau} vs {reference} at q = {q:?}");
        }
    }
}
