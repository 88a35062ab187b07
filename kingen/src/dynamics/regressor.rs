//! The regressor `Y(q, qd, qdd)`: the joint torques are linear in the standard parameters
//! ([`super::standard_parameters`]), `tau = Y pi`, with `Y` an `n x 10n` matrix whose column `j` is the torque
//! the arm needs when parameter `j` is one and every other is zero.
//!
//! The columns are derived by a recursive Newton–Euler pass written in the standard parameters themselves (each
//! body's wrench from its mass, first moment and inertia about a point of its frame, never from a centre of
//! mass, which a unit first moment without mass does not have), one pass per column over one shared
//! [`Recorder`]: the kinematics of every pass is the same, so it is recorded once.
//!
//! Extra per-joint columns (motor inertia, friction) append after the `10n` inertial ones: the column list is
//! data ([`Regressor::parameters`]), not a fixed stride.

use super::drive_parameters::{drive_columns, drive_parameter_names, with_rate_steps};
use super::model::{model, Model};
use super::newton_euler::JointMotion;
use super::recorder::Recorder;
use super::standard_parameters::{parameter_names, StandardParameters, PER_BODY};
use super::vec3::{self, M3, V3};
use super::{qd, qdd};
use crate::kinematics::DeriveError;
use crate::robot::{JointKind, Robot};
use crate::sym::{Name, Program, TrigPoly, Q};

/// The regressor of an arm: `n` rows, one column per parameter, over shared temporaries.
#[derive(Clone, Debug)]
pub struct Regressor {
    recorder: Recorder,
    /// `columns[j][i]`: row `i` of column `j`.
    columns: Vec<Vec<TrigPoly>>,
    parameters: Vec<Name>,
    inputs: Vec<Name>,
    rows: usize,
}

/// The name of entry `(i, j)` of a regressor (0-based, printed 1-based): `Y1_10`.
#[must_use]
pub fn regressor_entry_name(i: usize, j: usize) -> String {
    format!("Y{}_{}", i + 1, j + 1)
}

impl Regressor {
    /// The parameter of each column, in order (`XX1 .. M1, XX2 ..`).
    #[must_use]
    pub fn parameters(&self) -> &[Name] {
        &self.parameters
    }

    /// The number of rows (joints).
    #[must_use]
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The straight-line program of the chosen columns (all when `None`), entries row by row
    /// ([`regressor_entry_name`], numbered by their position in `columns`); inputs `q`, `qd`, `qdd`.
    #[must_use]
    pub fn program(&self, columns: Option<&[usize]>) -> Program {
        let all: Vec<usize> = (0..self.columns.len()).collect();
        let chosen = columns.unwrap_or(&all);
        let mut outputs = Vec::with_capacity(self.rows() * chosen.len());
        for i in 0..self.rows() {
            for (k, j) in chosen.iter().enumerate() {
                outputs.push((regressor_entry_name(i, k), self.columns[*j][i].clone()));
            }
        }
        with_rate_steps(self.recorder.program(self.inputs.clone(), &outputs))
    }

    /// The exact closed form of every column (`result[j][i]`), the temporaries substituted back and expanded,
    /// over single joint angles.
    #[must_use]
    pub fn expand(&self) -> Vec<Vec<TrigPoly>> {
        let flat: Vec<TrigPoly> = self.columns.iter().flatten().cloned().collect();
        let mut expanded = self.recorder.expand(&flat).into_iter().map(|p| p.expand_runs());
        let n = self.rows();
        self.columns.iter().map(|_| (0..n).map(|_| expanded.next().expect("one per entry")).collect()).collect()
    }
}

/// Derives the regressor of the arm over its `10 n` standard parameters and, for the joints with a drive, the
/// drive parameters ([`super::drive_parameters`]); the robot's own inertial and drive data are not used, only its
/// kinematics, gravity and which joints have drives.
///
/// # Errors
/// When a kinematic parameter is not a polynomial.
pub fn regressor(robot: &Robot) -> Result<Regressor, DeriveError> {
    let model = model(robot)?;
    let n = robot.dof();
    let mut rec = Recorder::default();
    let rates: Vec<TrigPoly> = (1..=n).map(|i| TrigPoly::sym(qd(i))).collect();
    let accelerations: Vec<TrigPoly> = (1..=n).map(|i| TrigPoly::sym(qdd(i))).collect();
    let mut columns = Vec::with_capacity(n * PER_BODY);
    for body in 0..n {
        for kind in 0..PER_BODY {
            let mut params: Vec<StandardParameters> = vec![Default::default(); n];
            params[body][kind] = TrigPoly::one();
            columns.push(torques(&model, &mut rec, &params, &rates, &accelerations));
        }
    }
    // the drives' columns are single entries (`qdd_i`, `qd_i`, the rate's steps): no pass needed
    let mut parameters = parameter_names(n);
    columns.extend(drive_columns(robot));
    parameters.extend(drive_parameter_names(robot));
    let mut inputs = robot.joint_names();
    inputs.extend((1..=n).map(qd));
    inputs.extend((1..=n).map(qdd));
    Ok(Regressor { recorder: rec, columns, parameters, inputs, rows: n })
}

/// The joint torques of an arm whose bodies have the given standard parameters (any polynomials: symbols give
/// `Y pi` in closed form), expanded; for checking the regressor against a derivation of its own.
///
/// # Errors
/// As [`regressor`].
pub fn torques_of_standard_parameters(
    robot: &Robot,
    params: &[StandardParameters],
) -> Result<Vec<TrigPoly>, DeriveError> {
    let model = model(robot)?;
    let n = robot.dof();
    if params.len() != n {
        return Err(DeriveError::new(format!("{} bodies' parameters for {n} joints", params.len())));
    }
    let mut rec = Recorder::default();
    let rates: Vec<TrigPoly> = (1..=n).map(|i| TrigPoly::sym(qd(i))).collect();
    let accelerations: Vec<TrigPoly> = (1..=n).map(|i| TrigPoly::sym(qdd(i))).collect();
    let tau = torques(&model, &mut rec, params, &rates, &accelerations);
    Ok(rec.expand(&tau).into_iter().map(|p| p.expand_runs()).collect())
}

/// The inertia matrix of a symmetric tensor given as `XX XY XZ YY YZ ZZ`.
fn tensor(p: &StandardParameters) -> M3 {
    let [xx, xy, xz, yy, yz, zz] = [&p[0], &p[1], &p[2], &p[3], &p[4], &p[5]];
    [[xx.clone(), xy.clone(), xz.clone()], [xy.clone(), yy.clone(), yz.clone()], [xz.clone(), yz.clone(), zz.clone()]]
}

/// The first moment and the inertia about the point `b` (from the frame's origin) of a body given about its
/// frame's origin: `MS_b = MS - m b`, `I_b = I_O + (m |b|^2 - 2 b.MS) 1 - (m b b^T - b MS^T - MS b^T)`; both
/// linear in the parameters.
fn about_point(p: &StandardParameters, b: &V3) -> (V3, M3) {
    let m = &p[9];
    let ms: V3 = [p[6].clone(), p[7].clone(), p[8].clone()];
    let ms_b = vec3::sub(&ms, &vec3::times(m, b));
    let mut inertia = tensor(p);
    let diag = &(m * &vec3::dot(b, b)) - &vec3::dot(b, &ms).scale(&Q::from(2));
    for r in 0..3 {
        for c in 0..3 {
            let outer = &(&(m * &b[r]) * &b[c]) - &(&(&b[r] * &ms[c]) + &(&ms[r] * &b[c]));
            let d = if r == c { &diag - &outer } else { -outer };
            inertia[r][c] = &inertia[r][c] + &d;
        }
    }
    (ms_b, inertia)
}

/// One Newton–Euler pass over the standard parameters, every body's quantities in its own frame about the
/// reference point `B_i` on its joint's axis (as [`super::newton_euler`] keeps them).
fn torques(
    model: &Model,
    rec: &mut Recorder,
    params: &[StandardParameters],
    qd: &[TrigPoly],
    qdd: &[TrigPoly],
) -> Vec<TrigPoly> {
    let bodies = &model.bodies;
    // the world accelerates upward at -g, so gravity acts on every body at once
    let mut omega = vec3::zero();
    let mut omega_dot = vec3::zero();
    let mut accel = vec3::neg(&model.gravity);
    let mut prev_point = vec3::zero();
    // per body: net force, net moment about B_i, and the span from B_{i-1} to B_i in frame i-1
    let mut wrenches: Vec<(V3, V3, V3)> = Vec::with_capacity(bodies.len());
    for (i, body) in bodies.iter().enumerate() {
        let span = rec.bind3(vec3::sub(&vec3::add(&vec3::mul(&body.rot, &body.point), &body.pos), &prev_point));
        let omega_span = rec.bind3(vec3::cross(&omega, &span));
        let at_b = rec
            .bind3(vec3::add(&vec3::add(&accel, &vec3::cross(&omega_dot, &span)), &vec3::cross(&omega, &omega_span)));
        let a = &body.axis;
        let joint = JointMotion { kind: body.kind, axis: a, qd: &qd[i], qdd: &qdd[i] };
        (omega, omega_dot, accel) = joint.propagate(rec, &body.rot, &omega, &omega_dot, &at_b);
        let (ms, inertia) = about_point(&params[i], &body.point);
        let m = &params[i][9];
        // F = m a_B + omega_dot x MS + omega x (omega x MS);  N_B = I omega_dot + omega x I omega + MS x a_B
        let omega_ms = rec.bind3(vec3::cross(&omega, &ms));
        let force = vec3::add(
            &vec3::add(&vec3::times(m, &accel), &vec3::cross(&omega_dot, &ms)),
            &vec3::cross(&omega, &omega_ms),
        );
        let spin = rec.bind3(vec3::mul(&inertia, &omega));
        let moment = vec3::add(
            &vec3::add(&vec3::mul(&inertia, &omega_dot), &vec3::cross(&omega, &spin)),
            &vec3::cross(&ms, &accel),
        );
        wrenches.push((rec.bind3(force), rec.bind3(moment), span));
        prev_point = body.point.clone();
    }
    // inward: f_i, n_i (about B_i) that body i-1 exerts on body i
    let mut tau = vec![TrigPoly::zero(); bodies.len()];
    let mut f = vec3::zero();
    let mut nm = vec3::zero();
    for i in (0..bodies.len()).rev() {
        let (rf, rn, span) = match bodies.get(i + 1) {
            Some(next) => {
                (rec.bind3(vec3::mul(&next.rot, &f)), rec.bind3(vec3::mul(&next.rot, &nm)), wrenches[i + 1].2.clone())
            }
            None => (vec3::zero(), vec3::zero(), vec3::zero()),
        };
        let (force, moment, _) = &wrenches[i];
        f = rec.bind3(vec3::add(force, &rf));
        nm = rec.bind3(vec3::add(&vec3::add(moment, &rn), &vec3::cross(&span, &rf)));
        tau[i] = match bodies[i].kind {
            JointKind::Revolute => vec3::dot(&bodies[i].axis, &nm),
            JointKind::Prismatic => vec3::dot(&bodies[i].axis, &f),
        };
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::super::standard_parameters::{standard_parameters, symbolic};
    use super::*;
    use crate::robot::builtin;

    /// `Y pi`, every column times its parameter's symbol.
    fn y_times(y: &[Vec<TrigPoly>], pi: &[TrigPoly]) -> Vec<TrigPoly> {
        let n = y[0].len();
        (0..n).map(|i| y.iter().zip(pi).fold(TrigPoly::zero(), |acc, (col, p)| &acc + &(&col[i] * p))).collect()
    }

    #[test]
    fn the_planar_arm_torques_are_the_regressor_times_the_parameters() {
        let robot = builtin("planar2r-dyn").unwrap();
        let y = regressor(&robot).unwrap().expand();
        // symbolic parameters: Y pi is the standard-parameter Newton–Euler pass itself
        let pi: Vec<TrigPoly> = (1..=2).flat_map(symbolic).collect();
        let params: Vec<StandardParameters> = (1..=2).map(symbolic).collect();
        assert_eq!(y_times(&y, &pi), torques_of_standard_parameters(&robot, &params).unwrap());
        // the robot's own parameters: the COM-based Newton–Euler
        let own = standard_parameters(&robot).unwrap();
        let pi: Vec<TrigPoly> = own.into_iter().flatten().collect();
        let tau = super::super::newton_euler(&robot, &[super::super::Quantity::Torque]).unwrap().expand();
        let tau: Vec<TrigPoly> = tau.into_iter().map(|(_, p)| p.expand_runs()).collect();
        assert_eq!(y_times(&y, &pi), tau);
    }
}
