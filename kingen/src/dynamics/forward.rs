//! Forward dynamics `qdd = M(q)^-1 (tau - C(q, qd) qd - G(q))` as one straight-line program: Newton–Euler's
//! `M` (one pass per unit acceleration) and `C qd + G` (one pass at `qdd = 0`), then an unrolled `L D L^T` factorisation of `M` and the two triangular solves.
//!
//! `M` of a physical arm is symmetric positive definite, so every pivot `D_j` is positive (it is the effective
//! inertia of joint `j` with the joints before it locked out of the way): the program divides by nothing that can be
//! zero and takes no square root, branch-free. Zero entries of `M` (decoupled joints) are dropped at derivation
//! time, so the solve does only the work the arm's structure needs.

use super::newton_euler::mass_and_bias;
use super::{entry_name, present_by_rates, qd, Quantity};
use crate::kinematics::DeriveError;
use crate::robot::Robot;
use crate::sym::program::bind;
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
    let inverse = mass_and_bias_program(robot)?;
    let mut lets = inverse.lets.clone();
    let ldl = Ldl::of(robot, &inverse, &mut lets)?;
    let rhs = (0..n)
        .map(|i| {
            Expr::sub(
                Expr::Sym(torque_input(i + 1)),
                inverse.output(&format!("b{}", i + 1)).cloned().unwrap_or_else(|| Expr::int(0)),
            )
        })
        .collect();
    let x = ldl.solve(&mut lets, rhs);
    let mut inputs: Vec<Name> = robot.joint_names();
    inputs.extend((1..=n).map(qd));
    inputs.extend((1..=n).map(torque_input));
    let outputs =
        x.into_iter().enumerate().map(|(i, e)| crate::sym::Output { name: format!("qdd{}", i + 1), expr: e }).collect();
    let mut program = Program { inputs, lets, outputs };
    program.drop_unused();
    Ok(program)
}

/// `M(q)^-1` as a program over `q1..qn`: the same `L D L^T`, solved for each column of the identity; outputs
/// `Minv{i}{j}` row by row (`Minv{i}_{j}` past nine joints).
///
/// # Errors
/// As [`forward_dynamics_program`].
pub fn mass_matrix_inverse_program(robot: &Robot) -> Result<Program, DeriveError> {
    let n = robot.dof();
    let inverse = mass_and_bias_program(robot)?;
    let mut lets = inverse.lets.clone();
    let ldl = Ldl::of(robot, &inverse, &mut lets)?;
    let columns: Vec<Vec<Expr>> =
        (0..n).map(|j| ldl.solve(&mut lets, (0..n).map(|i| Expr::int(i64::from(i == j))).collect())).collect();
    let sep = if n > 9 { "_" } else { "" };
    let outputs = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .map(|(i, j)| crate::sym::Output { name: format!("Minv{}{sep}{}", i + 1, j + 1), expr: columns[j][i].clone() })
        .collect();
    let mut program = Program { inputs: robot.joint_names(), lets, outputs };
    program.drop_unused();
    Ok(program)
}

/// Newton–Euler's lower triangle of `M` and bias `C qd + G + F` as one program, `M` taken from its presented
/// closed forms where every entry has a short one and the whole then costs less (the PUMA: 116 mul + 92 add for
/// `M` against the composite rigid bodies' 195 + 91).
fn mass_and_bias_program(robot: &Robot) -> Result<Program, DeriveError> {
    const SHOWN_TERMS: usize = 400;
    let ne = mass_and_bias(robot)?;
    let recursive = ne.program();
    let forms: Option<Vec<(String, Expr)>> = ne
        .expand_within(SHOWN_TERMS)
        .into_iter()
        .filter(|(name, _)| name.starts_with('M'))
        .map(|(name, p)| p.map(|p| (name, present_by_rates(&p))))
        .collect();
    let Some(forms) = forms else { return Ok(recursive) };
    let combined = recursive.with_outputs_of(&Program::build(robot.joint_names(), forms));
    let cost = |p: &Program| {
        let c = p.op_count();
        (c.trig, c.arithmetic() + c.negs + c.other)
    };
    Ok(if cost(&combined) < cost(&recursive) { combined } else { recursive })
}

/// `a b`, zero when either is (decoupled joints cost nothing).
fn product(a: &Expr, b: &Expr) -> Expr {
    if a.is_zero() || b.is_zero() {
        Expr::int(0)
    } else {
        Expr::mul(vec![a.clone(), b.clone()])
    }
}

/// `M = L D L^T`, unrolled: the unit lower triangle `L` and the pivots' reciprocals, as bindings.
struct Ldl {
    l: Vec<Vec<Expr>>,
    inv_d: Vec<Expr>,
}

impl Ldl {
    /// The factorisation of the mass matrix the program `mass` computes (outputs `M{i}{j}`, `i >= j`).
    fn of(robot: &Robot, mass: &Program, lets: &mut Vec<Expr>) -> Result<Ldl, DeriveError> {
        let n = robot.dof();
        let m = |i: usize, j: usize| {
            mass.output(&entry_name(Quantity::Mass, i.max(j), Some(i.min(j)), n))
                .cloned()
                .unwrap_or_else(|| Expr::int(0))
        };
        // w_ij = L_ij D_j is kept, so that each row costs one division by D_j, shared
        let mut l = vec![vec![Expr::int(0); n]; n];
        let mut w = vec![vec![Expr::int(0); n]; n];
        let mut inv_d = Vec::with_capacity(n);
        for j in 0..n {
            let mut terms = vec![m(j, j)];
            terms.extend((0..j).map(|k| Expr::neg(product(&l[j][k], &w[j][k]))));
            let d = bind(lets, Expr::add(terms));
            if d.is_zero() {
                return Err(DeriveError::new(format!(
                    "{}: joint {} moves no inertia once the joints before it are held, so M is singular and there \
                     is no forward dynamics",
                    robot.name,
                    j + 1
                )));
            }
            inv_d.push(bind(lets, Expr::div(Expr::int(1), d)));
            for i in j + 1..n {
                let mut terms = vec![m(i, j)];
                terms.extend((0..j).map(|k| Expr::neg(product(&l[i][k], &w[j][k]))));
                w[i][j] = bind(lets, Expr::add(terms));
                l[i][j] = bind(lets, product(&w[i][j], &inv_d[j]));
            }
        }
        Ok(Ldl { l, inv_d })
    }

    /// `x` with `M x = rhs`: `L y = rhs`, `z = y / D`, `L^T x = z`.
    fn solve(&self, lets: &mut Vec<Expr>, rhs: Vec<Expr>) -> Vec<Expr> {
        let n = rhs.len();
        let mut y: Vec<Expr> = Vec::with_capacity(n);
        for (i, r) in rhs.into_iter().enumerate() {
            let mut terms = vec![r];
            terms.extend((0..i).map(|k| Expr::neg(product(&self.l[i][k], &y[k]))));
            let yi = bind(lets, Expr::add(terms));
            y.push(yi);
        }
        let mut x = vec![Expr::int(0); n];
        for i in (0..n).rev() {
            let mut terms = vec![product(&y[i], &self.inv_d[i])];
            terms.extend((i + 1..n).map(|k| Expr::neg(product(&self.l[k][i], &x[k]))));
            x[i] = bind(lets, Expr::add(terms));
        }
        x
    }
}
