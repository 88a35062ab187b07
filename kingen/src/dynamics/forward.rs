//! Forward dynamics `qdd = M(q)^-1 (tau - C(q, qd) qd - G(q))` as one straight-line program: Newton–Euler's
//! `M` (one pass per unit acceleration) and `C qd + G` (one pass at `qdd = 0`), then an unrolled `L D L^T` factorisation of `M` and the two triangular solves.
//!
//! `M` of a physical arm is symmetric positive definite, so every pivot `D_j` is positive (it is the effective
//! inertia of joint `j` with the joints before it locked out of the way): the program divides by nothing that can be
//! zero and takes no square root, branch-free. Zero entries of `M` (decoupled joints) are dropped at derivation
//! time, so the solve does only the work the arm's structure needs.

use super::newton_euler::mass_and_bias;
use super::{entry_name, qd, Quantity};
use crate::kinematics::DeriveError;
use crate::robot::Robot;
use crate::sym::{Expr, Name, Program};

/// The torque input `tau{i}` (1-based) of the forward dynamics.
#[must_use]
pub fn torque_input(i: usize) -> Name {
    Name::raw(&format!("tau{i}"))
}

/// The forward-dynamics program: inputs `q1..qn, qd1..qdn, tau1..taun` (and the robot's free parameters), outputs
/// `qdd1..qddn`.
///
/// # Errors
/// When a kinematic or inertial parameter is not a polynomial, or `M` is singular for every `q` (a pivot is
/// exactly zero: a joint that moves no inertia).
///
/// # Example
/// ```
/// use kingen::dynamics::forward_dynamics_program;
/// let arm = kingen::robot::builtin("planar2r-dyn").unwrap();
/// let program = forward_dynamics_program(&arm).unwrap();
/// assert_eq!(program.outputs.iter().map(|o| o.name.as_str()).collect::<Vec<_>>(), ["qdd1", "qdd2"]);
/// ```
pub fn forward_dynamics_program(robot: &Robot) -> Result<Program, DeriveError> {
    let n = robot.dof();
    let inverse = mass_and_bias(robot)?.program();
    let mut lets = inverse.lets.clone();
    let output = |name: String| inverse.output(&name).cloned().unwrap_or_else(|| Expr::int(0));
    // bind what is used more than once, so the program computes it once
    let bind = |lets: &mut Vec<Expr>, e: Expr| -> Expr {
        if matches!(e, Expr::Var(_) | Expr::Sym(_) | Expr::Num(_)) {
            return e;
        }
        lets.push(e);
        Expr::Var(lets.len() - 1)
    };
    let product = |a: &Expr, b: &Expr| {
        if a.is_zero() || b.is_zero() {
            Expr::int(0)
        } else {
            Expr::mul(vec![a.clone(), b.clone()])
        }
    };
    let mass: Vec<Vec<Expr>> = (0..n)
        .map(|i| (0..n).map(|j| output(entry_name(Quantity::Mass, i.max(j), Some(i.min(j)), n))).collect())
        .collect();
    // M = L D L^T with w_ij = L_ij D_j kept, so that each row costs one division by D_j, shared
    let mut l = vec![vec![Expr::int(0); n]; n];
    let mut w = vec![vec![Expr::int(0); n]; n];
    let mut inv_d = Vec::with_capacity(n);
    for j in 0..n {
        let mut terms = vec![mass[j][j].clone()];
        terms.extend((0..j).map(|k| Expr::neg(product(&l[j][k], &w[j][k]))));
        let d = bind(&mut lets, Expr::add(terms));
        if d.is_zero() {
            return Err(DeriveError(format!(
                "{}: joint {} moves no inertia once the joints before it are held, so M is singular and there is \
                 no forward dynamics",
                robot.name,
                j + 1
            )));
        }
        inv_d.push(bind(&mut lets, Expr::div(Expr::int(1), d)));
        for i in j + 1..n {
            let mut terms = vec![mass[i][j].clone()];
            terms.extend((0..j).map(|k| Expr::neg(product(&l[i][k], &w[j][k]))));
            w[i][j] = bind(&mut lets, Expr::add(terms));
            l[i][j] = bind(&mut lets, product(&w[i][j], &inv_d[j]));
        }
    }
    // L y = tau - C qd - G, then z = y / D, then L^T x = z
    let mut y = Vec::with_capacity(n);
    for (i, row) in l.iter().enumerate() {
        let mut terms = vec![Expr::Sym(torque_input(i + 1)), Expr::neg(output(format!("b{}", i + 1)))];
        terms.extend((0..i).map(|k| Expr::neg(product(&row[k], &y[k]))));
        let yi = bind(&mut lets, Expr::add(terms));
        y.push(yi);
    }
    let mut x = vec![Expr::int(0); n];
    for i in (0..n).rev() {
        let mut terms = vec![product(&y[i], &inv_d[i])];
        terms.extend((i + 1..n).map(|k| Expr::neg(product(&l[k][i], &x[k]))));
        x[i] = bind(&mut lets, Expr::add(terms));
    }
    let mut inputs: Vec<Name> = robot.joint_names();
    inputs.extend((1..=n).map(qd));
    inputs.extend((1..=n).map(torque_input));
    let outputs =
        x.into_iter().enumerate().map(|(i, e)| crate::sym::Output { name: format!("qdd{}", i + 1), expr: e }).collect();
    let mut program = Program { inputs, lets, outputs };
    program.drop_unused();
    Ok(program)
}
