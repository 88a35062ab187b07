//! What both derivations need of an arm, taken from its forward kinematics rather than from its DH table, so
//! that any chain of frames with known joint axes works: each body's pose relative to the one before, its joint
//! axis in its own coordinates, and its inertial data as exact polynomials.

use super::friction::{joint_drive, JointDrive};
use super::vec3::{self, M3, V3};
use crate::kinematics::{forward_kinematics, DeriveError, Fk, Transform};
use crate::robot::{JointKind, Robot};
use crate::sym::{Expr, TrigPoly};

/// One moving body: the link that joint `i` moves, carrying frame `i`.
#[derive(Clone, Debug)]
pub(crate) struct Body {
    pub kind: JointKind,
    /// Rotation of frame `i` in frame `i-1` (frame 0 being the world).
    pub rot: M3,
    /// Origin of frame `i` in frame `i-1`.
    pub pos: V3,
    /// Unit direction of the joint's axis, in frame `i`.
    pub axis: V3,
    /// A point on the joint's axis, in frame `i`.
    pub point: V3,
    pub mass: TrigPoly,
    /// Centre of mass, in frame `i`.
    pub com: V3,
    /// Inertia tensor about the centre of mass, in frame `i`.
    pub inertia: M3,
    /// The joint's motor inertia and friction.
    pub drive: JointDrive,
}

/// An arm ready for a dynamics derivation.
#[derive(Clone, Debug)]
pub(crate) struct Model {
    pub bodies: Vec<Body>,
    /// Gravity in world coordinates.
    pub gravity: V3,
    /// The forward kinematics the bodies were read from.
    pub fk: Fk,
}

/// `field` of joint `n`'s inertial data as a polynomial.
fn poly(e: &Expr, n: usize, field: &str) -> Result<TrigPoly, DeriveError> {
    e.to_trig().map_err(|m| DeriveError::at(n, field, m))
}

/// The rotation and translation of `to` seen from `from` (`from^-1 to`); exact, so the product cancels down to
/// the small relative form.
fn relative(from: &Transform, to: &Transform) -> Transform {
    from.inverse().then(to)
}

/// Reads the arm.
///
/// # Errors
/// When a parameter or an inertial value is not a polynomial (see [`forward_kinematics`]).
pub(crate) fn model(robot: &Robot) -> Result<Model, DeriveError> {
    let fk = forward_kinematics(robot)?;
    let mut bodies = Vec::with_capacity(robot.dof());
    let world = Transform::identity();
    for (i, kind) in robot.joint_kinds().into_iter().enumerate() {
        let n = i + 1;
        let frame = &fk.frames[i];
        let before = if i == 0 { &world } else { &fk.frames[i - 1] };
        let rel = relative(before, frame);
        let axis_world = &fk.joints[i];
        let axis = vec3::mul_t(&frame.r, &axis_world.axis);
        let point = vec3::mul_t(&frame.r, &vec3::sub(&axis_world.origin, &frame.p));
        let (mass, com, inertia) = match robot.inertial(i) {
            None => (TrigPoly::zero(), vec3::zero(), std::array::from_fn(|_| vec3::zero())),
            Some(data) => {
                let mass = poly(&data.mass, n, "mass")?;
                let mut com = vec3::zero();
                for (k, c) in data.com.iter().enumerate() {
                    com[k] = poly(c, n, &format!("com[{}]", k + 1))?;
                }
                let mut t: [TrigPoly; 6] = Default::default();
                for (k, c) in data.inertia.iter().enumerate() {
                    t[k] = poly(c, n, &format!("inertia[{}]", k + 1))?;
                }
                // [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]
                let [xx, yy, zz, xy, yz, xz] = t;
                let inertia = [[xx, xy.clone(), xz.clone()], [xy, yy, yz.clone()], [xz, yz, zz]];
                (mass, com, inertia)
            }
        };
        let drive = joint_drive(robot, i)?;
        bodies.push(Body { kind, rot: rel.r, pos: rel.p, axis, point, mass, com, inertia, drive });
    }
    let mut gravity = vec3::zero();
    for (k, g) in robot.gravity.iter().enumerate() {
        gravity[k] = g.to_trig().map_err(|m| DeriveError::new(format!("gravity[{}]: {m}", k + 1)))?;
    }
    Ok(Model { bodies, gravity, fk })
}
