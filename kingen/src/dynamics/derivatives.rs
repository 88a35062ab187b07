//! The derivatives of the dynamics that model-predictive control and trajectory optimisation linearise around:
//! `d tau / d q` and `d tau / d qd` of the Newton–Euler program (`d tau / d qdd` is `M`), and `d qdd / d q`,
//! `d qdd / d qd`, `d qdd / d tau` of the forward-dynamics program, each by forward mode over the program itself
//! ([`Program::with_derivatives`]): exact, and a small multiple of the program's cost.

use super::{forward_dynamics_program, newton_euler, qd, torque_input, Quantity};
use crate::kinematics::DeriveError;
use crate::robot::Robot;
use crate::sym::{Name, Program};

/// `d{output}_d{variable}`: `dtau2_dq3`, `dqdd1_dtau2`.
fn derivative_name(output: &str, variable: Name) -> String {
    format!("d{output}_d{variable}")
}

/// The inverse dynamics `tau1..taun` and their derivatives `dtau{i}_dq{j}`, then `dtau{i}_dqd{j}` (for each
/// `i`, all `q` then all `qd`); inputs `q`, `qd`, `qdd`.
///
/// # Errors
/// When a kinematic or inertial parameter is not a polynomial.
pub fn inverse_dynamics_derivatives_program(robot: &Robot) -> Result<Program, DeriveError> {
    let n = robot.dof();
    let tau = newton_euler(robot, &[Quantity::Torque])?.program();
    let wrt: Vec<Name> = (1..=n).map(Name::joint).chain((1..=n).map(qd)).collect();
    Ok(tau.with_derivatives(&wrt, &derivative_name))
}

/// The forward dynamics `qdd1..qddn` and their derivatives `dqdd{i}_dq{j}`, `dqdd{i}_dqd{j}`, `dqdd{i}_dtau{j}`;
/// inputs `q`, `qd`, `tau`.
///
/// # Errors
/// As [`inverse_dynamics_derivatives_program`].
pub fn forward_dynamics_derivatives_program(robot: &Robot) -> Result<Program, DeriveError> {
    let n = robot.dof();
    let forward = forward_dynamics_program(robot)?;
    let wrt: Vec<Name> = (1..=n).map(Name::joint).chain((1..=n).map(qd)).chain((1..=n).map(torque_input)).collect();
    Ok(forward.with_derivatives(&wrt, &derivative_name))
}
