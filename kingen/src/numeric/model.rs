//! A robot with every parameter a plain number: the input of the numeric reference path.

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::robot::{Axis, Convention, JointKind, Motion};

/// One row of a numeric DH table plus the inertial data of the link it moves.
///
/// The link of joint `i` carries frame `i`, the frame after `A_i`; `com` and `inertia` are given in it.
/// For a robot given as a [`NumRobot::chain`] the row holds the inertial data of the joint's link (whose frame
/// is then the one right after the joint's motion) and copies of the joint's kind and offset, for code that
/// asks them; the kinematics reads the chain itself, and `a`, `alpha`, `d` and `theta` are zero and unused.
#[derive(Clone, Debug, PartialEq)]
pub struct NumJoint {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Link length (`a_{i-1}` in the modified convention).
    pub a: f64,
    /// Link twist (`alpha_{i-1}` in the modified convention).
    pub alpha: f64,
    /// Link offset; ignored for a prismatic joint, whose `d` is `q_i + offset`.
    pub d: f64,
    /// Joint angle; ignored for a revolute joint, whose `theta` is `q_i + offset`.
    pub theta: f64,
    /// Constant added to the joint variable.
    pub offset: f64,
    /// Mass of the link.
    pub mass: f64,
    /// Centre of mass, in the link frame.
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in the link frame.
    pub inertia: Matrix3<f64>,
    /// The joint's motor inertia and friction, joint side.
    pub drive: NumDrive,
}

/// A joint's motor and friction as the joint sees them (see [`crate::robot::Drive`]): all zero for a rigid joint.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NumDrive {
    /// The reflected rotor inertia `G^2 Jm`, added to `M`'s diagonal.
    pub armature: f64,
    /// The viscous coefficient `G^2 B`.
    pub viscous: f64,
    /// The Coulomb torques `[|G| Tc+, |G| Tc-]` for positive and negative rates.
    pub coulomb: [f64; 2],
}

impl NumDrive {
    /// The friction torque at joint rate `qd`: `viscous qd + Tc+` when moving forwards, `+ Tc-` backwards,
    /// `0` Coulomb at rest.
    #[must_use]
    pub fn friction(&self, qd: f64) -> f64 {
        let coulomb = if qd > 0.0 {
            self.coulomb[0]
        } else if qd < 0.0 {
            self.coulomb[1]
        } else {
            0.0
        };
        self.viscous * qd + coulomb
    }
}

/// One elementary motion of a numeric general chain: `Rz(0.3)`, or joint `i`'s `Ry(q_i + offset)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumElementary {
    /// Rotation or translation.
    pub motion: Motion,
    /// About or along which axis of the frame reached so far.
    pub axis: Axis,
    /// The joint (0-based index into `q`) whose variable this motion carries, if any.
    pub joint: Option<usize>,
    /// The angle or length of a fixed motion; for a joint motion the constant added to `q_i`.
    pub amount: f64,
}

impl NumElementary {
    /// The amount at joint values `q`: `amount`, or `q_i + amount` for joint `i`'s motion.
    ///
    /// # Panics
    /// If the motion carries a joint that `q` has no value for.
    #[must_use]
    pub fn amount_at(&self, q: &[f64]) -> f64 {
        self.joint.map_or(self.amount, |i| q[i] + self.amount)
    }
}

/// A serial arm with numeric parameters.
///
/// Its geometry is either the DH table `joints` in `convention`, or, when `chain` is given, that product of
/// elementary motions (see [`NumRobot::from_chain`]).
#[derive(Clone, Debug, PartialEq)]
pub struct NumRobot {
    /// The convention of the table (unused by a chain).
    pub convention: Convention,
    /// The rows, base to tip; for a chain one per joint motion, holding its kind, offset and inertial data.
    pub joints: Vec<NumJoint>,
    /// A general chain of elementary motions in place of the DH geometry of `joints`.
    pub chain: Option<Vec<NumElementary>>,
    /// Gravity, in the coordinates `base` maps into (the world coordinates of [`fk`](super::fk)),
    /// e.g. `[0, 0, -9.81]`.
    pub gravity: Vector3<f64>,
    /// Fixed transform applied before joint 1.
    pub base: Matrix4<f64>,
    /// Fixed transform applied after the last joint.
    pub tool: Matrix4<f64>,
}

impl NumRobot {
    /// The number of joints.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The arm whose geometry is `chain`, with one [`NumJoint`] per joint motion derived from it (kind and
    /// offset; massless links, so the dynamics of a chain is zero until inertial data is put in `joints`, as
    /// [`Robot::numeric`](crate::robot::Robot::numeric) does from a chain's `[[body]]` data).
    ///
    /// # Panics
    /// If the joint motions do not carry joints `0, 1, .., n-1` in this order, each once.
    #[must_use]
    pub fn from_chain(
        chain: Vec<NumElementary>,
        gravity: Vector3<f64>,
        base: Matrix4<f64>,
        tool: Matrix4<f64>,
    ) -> NumRobot {
        let joints: Vec<NumJoint> = chain
            .iter()
            .filter_map(|e| e.joint.map(|i| (i, e)))
            .enumerate()
            .map(|(k, (i, e))| {
                assert_eq!(i, k, "the joint motions of a chain carry joints 0, 1, .. in order");
                NumJoint {
                    kind: match e.motion {
                        Motion::Rotation => JointKind::Revolute,
                        Motion::Translation => JointKind::Prismatic,
                    },
                    a: 0.0,
                    alpha: 0.0,
                    d: 0.0,
                    theta: 0.0,
                    offset: e.amount,
                    mass: 0.0,
                    com: Vector3::zeros(),
                    inertia: Matrix3::zeros(),
                    drive: NumDrive::default(),
                }
            })
            .collect();
        NumRobot { convention: Convention::Standard, joints, chain: Some(chain), gravity, base, tool }
    }
}
