//! The recursive Newton–Euler derivation (Craig, eqs 6.45–6.53; Luh, Walker and Paul): velocities and
//! accelerations outward from the base, forces and moments inward from the tip, as one straight-line program
//! whose every intermediate is a temporary of a [`Recorder`].
//!
//! Each body's quantities are kept in its own frame about a reference point `B_i` on its joint's axis (the frame
//! origin in the modified convention, the previous origin in the standard one). Only the relative pose of each
//! frame and the joint axes of the forward kinematics are used, so the convention is never consulted.
//!
//! The recursion is Khalil and Kleinfinger's customised form: each body's equations about `B_i` with its first
//! moment and its inertia there (no acceleration of the centre of mass), `w' x p + w x (w x p)` as `U p` with `U`
//! formed once per body, Euler's equation linear in the inertias, and the inertial parameters grouped
//! (`grouping.rs`), so that the products of the parameters the grouping removes are never formed. The recursion
//! runs in a unit of length of its own when that is cheaper (`units.rs`): the PUMA's `a2 =
//! d4` then multiplies nothing. For the PUMA 560 this is 304 operations for the rigid arm's `tau`, where the
//! form about the centres of mass took 403 (335 before the wrist flange was written in its frame at `q6 = 0`, see
//! [`carrying_rotations`]; 315 in metres).

use super::composite;
use super::friction::{coulomb_choice, coulomb_torque};
use super::grouping::{grouped, turn_invariant, LinkInertia};
use super::model::{model, Body, Model};
use super::recorder::Recorder;
use super::units::{in_units, length_units, spans_in};
use super::vec3::{self, M3, V3};
use super::{entry_name, qd, qdd, Quantity};
use crate::kinematics::DeriveError;
use crate::robot::{JointKind, Robot};
use crate::sym::{Expr, Name, Program, TrigPoly, Q};
use std::borrow::Cow;

/// The Newton–Euler derivation of the chosen quantities: named outputs over shared temporaries.
#[derive(Clone, Debug)]
pub struct NewtonEuler {
    recorder: Recorder,
    outputs: Vec<(String, TrigPoly)>,
    inputs: Vec<Name>,
    /// The drives' Coulomb friction, added to the program's output of that index (not a polynomial, so not
    /// in the closed forms of [`NewtonEuler::expand`]): as written (the steps) and as computed (the choices).
    coulomb: Vec<(usize, Expr, Expr)>,
    /// The program, once built (choosing the length unit builds it).
    program: std::sync::OnceLock<Program>,
}

impl NewtonEuler {
    /// The output names (`M11 .. Mnn`, `C1 ..`, `G1 ..`, `tau1 ..`), in order.
    #[must_use]
    pub fn names(&self) -> Vec<&str> {
        self.outputs.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// The straight-line program: inputs `q`, `qd`, `qdd` (those used), parameters as free symbols.
    #[must_use]
    pub fn program(&self) -> Program {
        self.program
            .get_or_init(|| {
                let mut p = self.recorder.program(self.inputs.clone(), &self.outputs);
                for (k, _, friction) in &self.coulomb {
                    let out = &mut p.outputs[*k];
                    out.expr = Expr::add(vec![std::mem::replace(&mut out.expr, Expr::int(0)), friction.clone()]);
                }
                p
            })
            .clone()
    }

    /// The exact closed form of every output, the temporaries substituted back and expanded (without the
    /// Coulomb friction, which [`crate::dynamics::Lagrange::coulomb`] gives apart).
    #[must_use]
    pub fn expand(&self) -> Vec<(String, TrigPoly)> {
        let polys: Vec<TrigPoly> = self.outputs.iter().map(|(_, p)| p.clone()).collect();
        self.outputs.iter().map(|(n, _)| n.clone()).zip(self.recorder.expand(&polys)).collect()
    }

    /// The closed forms of the outputs whose expansion stays within `max_terms` terms at every step (`None` for
    /// the others), at a cost bounded by the limit: for documentation, where a longer form would not be shown.
    #[must_use]
    pub fn expand_within(&self, max_terms: usize) -> Vec<(String, Option<TrigPoly>)> {
        let polys: Vec<TrigPoly> = self.outputs.iter().map(|(_, p)| p.clone()).collect();
        self.outputs.iter().map(|(n, _)| n.clone()).zip(self.recorder.expand_within(&polys, max_terms)).collect()
    }

    /// The Coulomb friction that [`NewtonEuler::program`] adds to output `k`, which the closed forms of
    /// [`NewtonEuler::expand`] leave out.
    #[must_use]
    pub fn coulomb_of(&self, k: usize) -> Option<&Expr> {
        self.coulomb.iter().find(|(i, _, _)| *i == k).map(|(_, c, _)| c)
    }

    /// The number of temporaries recorded (before unused ones are dropped).
    #[must_use]
    pub fn temporaries(&self) -> usize {
        self.recorder.len()
    }
}

/// Derives `what` by recursive Newton–Euler: `tau` directly; `G` with `qd = qdd = 0`; `C qd` with `qdd = 0` and
/// no gravity; and `M` by the composite-rigid-body algorithm over the same bodies (`composite.rs`), which costs
/// less than one Newton–Euler pass per unit acceleration.
///
/// # Errors
/// When a kinematic or inertial parameter is not a polynomial.
pub fn newton_euler(robot: &Robot, what: &[Quantity]) -> Result<NewtonEuler, DeriveError> {
    let model = model(robot)?;
    let links = grouped(&model);
    Ok(cheapest(&model, |unit| derive(robot, &model, &links, what, unit)))
}

/// The derivation in the length unit that gives the shorter program: the metre, or one of [`length_units`]. The
/// closed forms are the same in both (the unit is exact arithmetic); only the program's numbers differ.
fn cheapest(model: &Model, derive: impl Fn(&Q) -> NewtonEuler) -> NewtonEuler {
    let count = |d: &NewtonEuler| d.program().op_count().operations();
    let mut best = derive(&Q::one());
    let mut best_count = count(&best);
    for unit in length_units(model) {
        let scaled = derive(&unit);
        let c = count(&scaled);
        if c < best_count {
            (best, best_count) = (scaled, c);
        }
    }
    best
}

fn derive(robot: &Robot, model: &Model, links: &[LinkInertia], what: &[Quantity], unit: &Q) -> NewtonEuler {
    let n = robot.dof();
    let mut rec = Recorder::default();
    let mut outputs = Vec::new();
    let symbols = |f: fn(usize) -> Name| (1..=n).map(|i| TrigPoly::sym(f(i))).collect::<Vec<_>>();
    let zeros = vec![TrigPoly::zero(); n];
    let no_gravity = vec3::zero();
    let (mut uses_qd, mut uses_qdd) = (false, false);
    let mut coulomb = Vec::new();
    for quantity in what {
        match quantity {
            Quantity::Mass => {
                let lower = composite::mass_matrix(model, links, &mut rec, unit);
                for i in 0..n {
                    for j in 0..n {
                        // the lower triangle, mirrored: M is symmetric
                        outputs.push((entry_name(*quantity, i, Some(j), n), lower[i.max(j)][i.min(j)].clone()));
                    }
                }
            }
            Quantity::Coriolis => {
                uses_qd = true;
                let v = torques(model, links, &mut rec, &symbols(qd), &zeros, &no_gravity, unit);
                outputs.extend(v.into_iter().enumerate().map(|(i, p)| (entry_name(*quantity, i, None, n), p)));
            }
            Quantity::Gravity => {
                let g = torques(model, links, &mut rec, &zeros, &zeros, &model.gravity, unit);
                outputs.extend(g.into_iter().enumerate().map(|(i, p)| (entry_name(*quantity, i, None, n), p)));
            }
            Quantity::Friction => {
                uses_qd = true;
                let rigid = vec![TrigPoly::zero(); n];
                let f = with_drives(model, rigid, false, outputs.len(), &mut coulomb);
                outputs.extend(f.into_iter().enumerate().map(|(i, p)| (entry_name(*quantity, i, None, n), p)));
            }
            Quantity::Torque => {
                uses_qd = true;
                uses_qdd = true;
                let t = torques(model, links, &mut rec, &symbols(qd), &symbols(qdd), &model.gravity, unit);
                let t = with_drives(model, t, true, outputs.len(), &mut coulomb);
                outputs.extend(t.into_iter().enumerate().map(|(i, p)| (entry_name(*quantity, i, None, n), p)));
            }
        }
    }
    let mut inputs: Vec<Name> = robot.joint_names();
    if uses_qd {
        inputs.extend((1..=n).map(qd));
    }
    if uses_qdd {
        inputs.extend((1..=n).map(qdd));
    }
    NewtonEuler { recorder: rec, outputs, inputs, coulomb, program: std::sync::OnceLock::new() }
}

/// What forward dynamics needs, by Newton–Euler: the lower triangle of `M` (outputs `M{i}{j}`, `i >= j`, as
/// [`entry_name`] names them) and the bias `C qd + G` in one pass with `qdd = 0` (outputs `b1 .. bn`); inputs `q`
/// and `qd`.
///
/// # Errors
/// As [`newton_euler`].
pub(crate) fn mass_and_bias(robot: &Robot) -> Result<NewtonEuler, DeriveError> {
    let model = model(robot)?;
    let links = grouped(&model);
    Ok(cheapest(&model, |unit| mass_and_bias_in(robot, &model, &links, unit)))
}

fn mass_and_bias_in(robot: &Robot, model: &Model, links: &[LinkInertia], unit: &Q) -> NewtonEuler {
    let n = robot.dof();
    let mut rec = Recorder::default();
    let mut outputs = Vec::new();
    let zeros = vec![TrigPoly::zero(); n];
    let lower = composite::mass_matrix(model, links, &mut rec, unit);
    for (i, row) in lower.iter().enumerate() {
        outputs
            .extend(row[..=i].iter().enumerate().map(|(j, m)| (entry_name(Quantity::Mass, i, Some(j), n), m.clone())));
    }
    let rates: Vec<TrigPoly> = (1..=n).map(|i| TrigPoly::sym(qd(i))).collect();
    let bias = torques(model, links, &mut rec, &rates, &zeros, &model.gravity, unit);
    let mut coulomb = Vec::new();
    let bias = with_drives(model, bias, false, outputs.len(), &mut coulomb);
    outputs.extend(bias.into_iter().enumerate().map(|(i, p)| (format!("b{}", i + 1), p)));
    let mut inputs: Vec<Name> = robot.joint_names();
    inputs.extend((1..=n).map(qd));
    NewtonEuler { recorder: rec, outputs, inputs, coulomb, program: std::sync::OnceLock::new() }
}

/// The rigid-body torques `tau` plus the drives: the rotors' `G^2 Jm qdd_i` (when `accelerating`) and the
/// viscous `G^2 B qd_i`; the Coulomb friction goes to `coulomb`, at output index `first + i`.
fn with_drives(
    model: &Model,
    tau: Vec<TrigPoly>,
    accelerating: bool,
    first: usize,
    coulomb: &mut Vec<(usize, Expr, Expr)>,
) -> Vec<TrigPoly> {
    tau.into_iter()
        .zip(&model.bodies)
        .enumerate()
        .map(|(i, (t, body))| {
            if let Some(c) = &body.drive.coulomb {
                coulomb.push((first + i, coulomb_torque(c, i), coulomb_choice(c, i)));
            }
            let t = &t + &(&body.drive.viscous * &TrigPoly::sym(qd(i + 1)));
            if accelerating {
                &t + &(&body.drive.armature * &TrigPoly::sym(qdd(i + 1)))
            } else {
                t
            }
        })
        .collect()
}

fn zero_matrix() -> M3 {
    std::array::from_fn(|_| vec3::zero())
}

/// `U = [w'] + [w]^2`, so that `w' x p + w x (w x p) = U p` (Khalil and Kleinfinger): formed once per body, it
/// serves the next body's acceleration and this body's force, where two cross products each would repeat it.
fn turning_matrix(w: &V3, w_dot: &V3) -> M3 {
    let (xx, yy, zz) = (&w[0] * &w[0], &w[1] * &w[1], &w[2] * &w[2]);
    let (xy, xz, yz) = (&w[0] * &w[1], &w[0] * &w[2], &w[1] * &w[2]);
    [
        [-&(&yy + &zz), &xy - &w_dot[2], &xz + &w_dot[1]],
        [&xy + &w_dot[2], -&(&xx + &zz), &yz - &w_dot[0]],
        [&xz - &w_dot[1], &yz + &w_dot[0], -&(&xx + &yy)],
    ]
}

/// Euler's `J w' + w x (J w)`, written linear in the six inertias with the entries of `U` (already bound) and the
/// products of the rates as coefficients (the identification model's form): five products a row for a full `J`,
/// against eight for `J w'`, `J w` and the cross product, and the inertias' differences are constants.
fn euler_moment(j: &M3, w: &V3, w_dot: &V3, u: &M3) -> V3 {
    let [[xx, xy, xz], [_, yy, yz], [_, _, zz]] = j;
    let terms = |pairs: &[(TrigPoly, TrigPoly)]| -> TrigPoly {
        vec3::sum_of_products(&pairs.iter().map(|(a, b)| (a, b)).collect::<Vec<_>>())
    };
    let (wxy, wxz, wyz) = (&w[0] * &w[1], &w[0] * &w[2], &w[1] * &w[2]);
    [
        terms(&[
            (xx.clone(), w_dot[0].clone()),
            (-xy, u[2][0].clone()),
            (xz.clone(), u[1][0].clone()),
            (yz.clone(), &u[1][1] - &u[2][2]),
            (zz - yy, wyz),
        ]),
        terms(&[
            (xy.clone(), u[2][1].clone()),
            (yy.clone(), w_dot[1].clone()),
            (-yz, u[0][1].clone()),
            (xx - zz, wxz),
            (xz.clone(), &u[2][2] - &u[0][0]),
        ]),
        terms(&[
            (-xz, u[1][2].clone()),
            (yz.clone(), u[0][2].clone()),
            (zz.clone(), w_dot[2].clone()),
            (xy.clone(), &u[0][0] - &u[1][1]),
            (yy - xx, wxy),
        ]),
    ]
}

/// The rotation each body's quantities are carried into its frame by: `rot`, except for a last body on a
/// revolute joint whose grouped parameters no turn about its axis changes (the PUMA's wrist flange): its
/// equations read the same in its frame at the joint's zero, `rot` with `q = 0` (its offset kept): `rot =
/// rot(0) R_a(q)`, and the turn `R_a` leaves the parameters and the axis alone. So they are written there and its
/// joint's sine and cosine are never needed.
fn carrying_rotations<'a>(bodies: &'a [Body], links: &[LinkInertia]) -> Vec<Cow<'a, M3>> {
    let last = bodies.len().saturating_sub(1);
    bodies
        .iter()
        .zip(links)
        .enumerate()
        .map(|(i, (body, link))| {
            let symmetric = i == last && body.kind == JointKind::Revolute && turn_invariant(link, &body.axis);
            if !symmetric {
                return Cow::Borrowed(&body.rot);
            }
            let joint = Name::joint(i + 1);
            let at_zero =
                |p: &TrigPoly| p.substitute(&|_| None, &|m| (m == joint).then(|| (TrigPoly::one(), TrigPoly::zero())));
            Cow::Owned(body.rot.each_ref().map(|row| row.each_ref().map(at_zero)))
        })
        .collect()
}

/// Joint `i`'s motion in the forward recursion: its kind, its axis in its frame, its rate and acceleration.
pub(super) struct JointMotion<'a> {
    pub kind: JointKind,
    pub axis: &'a V3,
    pub qd: &'a TrigPoly,
    pub qdd: &'a TrigPoly,
}

impl JointMotion<'_> {
    /// The angular velocity, angular acceleration and the acceleration of the reference point of the body the
    /// joint moves, in its frame, from the body before's (`omega`, `omega_dot`) and the acceleration `at_b` of the
    /// reference point as a point of that body, both in the frame before; `rot` turns the frame before into the
    /// body's.
    pub(super) fn propagate(
        &self,
        rec: &mut Recorder,
        rot: &M3,
        omega: &V3,
        omega_dot: &V3,
        at_b: &V3,
    ) -> (V3, V3, V3) {
        let (a, qd, qdd) = (self.axis, self.qd, self.qdd);
        let carried = rec.bind3(vec3::mul_t(rot, omega));
        let carried_dot = vec3::mul_t(rot, omega_dot);
        let at_b = vec3::mul_t(rot, at_b);
        match self.kind {
            JointKind::Revolute => {
                let omega = rec.bind3(vec3::add(&carried, &vec3::times(qd, a)));
                let spin = vec3::times(qd, &vec3::cross(&carried, a));
                let omega_dot = rec.bind3(vec3::add(&vec3::add(&carried_dot, &spin), &vec3::times(qdd, a)));
                (omega, omega_dot, rec.bind3(at_b))
            }
            JointKind::Prismatic => {
                let omega_dot = rec.bind3(carried_dot);
                let coriolis = vec3::scale(&Q::from(2), &vec3::times(qd, &vec3::cross(&carried, a)));
                let accel = rec.bind3(vec3::add(&vec3::add(&at_b, &coriolis), &vec3::times(qdd, a)));
                (carried, omega_dot, accel)
            }
        }
    }
}

/// One Newton–Euler pass: the joint torques for the given rates, accelerations and gravity. Each body's
/// Newton–Euler equations are taken about its reference point `B_i` with its parameters `links[i]` (mass `m`,
/// first moment `h`, inertia `J` about `B_i`; Khalil and Kleinfinger's form, which needs no acceleration of the
/// centre of mass): `F = m a + w' x h + w x (w x h)`, `N = J w' + w x (J w) + h x a`. Lengths are in units of
/// `unit` metres ([`in_units`]); the torques come out in newton metres (forces along prismatic joints in
/// newtons) whatever it is.
fn torques(
    model: &Model,
    links: &[LinkInertia],
    rec: &mut Recorder,
    qd: &[TrigPoly],
    qdd: &[TrigPoly],
    gravity: &V3,
    unit: &Q,
) -> Vec<TrigPoly> {
    let bodies = &model.bodies;
    let per_unit = Q::one() / unit.clone();
    let span = spans_in(bodies, unit);
    let links: Vec<LinkInertia> = links.iter().map(|l| in_units(l, unit)).collect();
    let links = &links[..];
    let gravity = &vec3::scale(&per_unit, gravity);
    // a prismatic joint's rates are lengths per second, in the unit too
    let linear = |i: usize, x: &TrigPoly| match bodies[i].kind {
        JointKind::Revolute => x.clone(),
        JointKind::Prismatic => x.scale(&per_unit),
    };
    let rot = carrying_rotations(bodies, links);
    // The world as body 0: at rest, its reference point at the origin, accelerating upward at -g so that
    // gravity acts on every link at once.
    let mut omega = vec3::zero();
    let mut omega_dot = vec3::zero();
    let mut accel = vec3::neg(gravity);
    let mut turning = zero_matrix();
    // per body: the net force and the net moment about B_i
    let mut wrench: Vec<(V3, V3)> = Vec::with_capacity(bodies.len());
    for (i, (body, link)) in bodies.iter().zip(links).enumerate() {
        // acceleration of B_i as a point of body i-1, in frame i-1
        let at_b = rec.bind3(vec3::add(&accel, &vec3::mul(&turning, &span[i])));
        let a = &body.axis;
        let (rate, acceleration) = (linear(i, &qd[i]), linear(i, &qdd[i]));
        let joint = JointMotion { kind: body.kind, axis: a, qd: &rate, qdd: &acceleration };
        (omega, omega_dot, accel) = joint.propagate(rec, &rot[i], &omega, &omega_dot, &at_b);
        turning = rec.bind_matrix(turning_matrix(&omega, &omega_dot));
        let h = &link.moment;
        let force = vec3::add(&vec3::times(&link.mass, &accel), &vec3::mul(&turning, h));
        let moment = vec3::add(&euler_moment(&link.inertia, &omega, &omega_dot, &turning), &vec3::cross(h, &accel));
        wrench.push((rec.bind3(force), rec.bind3(moment)));
    }
    // Inward: f_i, n_i (about B_i) that body i-1 exerts on body i.
    let mut tau = vec![TrigPoly::zero(); bodies.len()];
    let mut f = vec3::zero();
    let mut nm = vec3::zero();
    for i in (0..bodies.len()).rev() {
        let (rf, rn, lever) = match rot.get(i + 1) {
            Some(next) => {
                let rf = rec.bind3(vec3::mul(next, &f));
                let rn = rec.bind3(vec3::mul(next, &nm));
                let lever = vec3::cross(&span[i + 1], &rf);
                (rf, rn, lever)
            }
            None => (vec3::zero(), vec3::zero(), vec3::zero()),
        };
        let (force, moment) = &wrench[i];
        f = rec.bind3(vec3::add(force, &rf));
        nm = rec.bind3(vec3::add(&vec3::add(moment, &rn), &lever));
        tau[i] = match bodies[i].kind {
            JointKind::Revolute => vec3::dot(&bodies[i].axis, &nm),
            JointKind::Prismatic => vec3::dot(&bodies[i].axis, &f).scale(&per_unit),
        };
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{builtin, parse_robot};

    /// Lengths that repeat (0.3 twice), a prismatic joint (its rate a length too), masses and first moments off
    /// the axes: every term of the recursion meets the unit.
    const PRISMATIC_ARM: &str = r#"
        name = "rpr"
        convention = "standard"
        [[joint]]
        type = "revolute"
        d = 0.3
        alpha = "pi/2"
        mass = 2
        com = [0.01, -0.1, 0.02]
        inertia = [0.02, 0.03, 0.04, 0.001, 0, 0]
        [[joint]]
        type = "prismatic"
        a = 0.3
        alpha = "-pi/2"
        mass = 1.5
        com = [-0.05, 0.01, 0.2]
        inertia = [0.01, 0.02, 0.015, 0, 0.002, 0]
        [[joint]]
        type = "revolute"
        a = 0.12
        mass = 0.7
        com = [-0.06, 0.01, 0]
        inertia = [0.004, 0.005, 0.003, 0, 0, 0.0005]
    "#;

    #[test]
    fn the_recursion_in_another_length_unit_has_the_same_closed_forms_exactly() {
        let arm = parse_robot(PRISMATIC_ARM, "rpr.toml").unwrap();
        for robot in [builtin("puma560-dyn").unwrap(), arm] {
            let model = model(&robot).unwrap();
            let (unit, links) = (length_units(&model)[0].clone(), grouped(&model));
            let metre = derive(&robot, &model, &links, &Quantity::ALL, &Q::one());
            let other = derive(&robot, &model, &links, &Quantity::ALL, &unit);
            assert_eq!(metre.expand(), other.expand(), "{}: in units of {unit}", robot.name);
        }
    }

    #[test]
    fn the_unit_is_the_length_the_spans_repeat_most() {
        let model = model(&builtin("puma560-dyn").unwrap()).unwrap();
        // a2 = d4 = 0.4318 m, a3 = 0.0203 m and d3 = 0.15005 m once each
        assert_eq!(length_units(&model), [Q::parse_decimal("0.4318").unwrap()]);
        // the PUMA's program in that unit: the levers of a2 and d4 and the gravity's scale are multiplications
        // fewer (the choice is the cheaper program of the two)
        let cost = |d: &NewtonEuler| d.program().op_count().operations();
        let robot = builtin("puma560-dyn").unwrap();
        let metre = cost(&derive(&robot, &model, &grouped(&model), &[Quantity::Torque], &Q::one()));
        let chosen = cost(&newton_euler(&robot, &[Quantity::Torque]).unwrap());
        assert!(chosen + 8 <= metre, "{chosen} against {metre} in metres");
    }
}
