//! A robot with every parameter a plain number: the input of the numeric reference path.

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::robot::{Convention, JointKind};

/// One row of a numeric DH table plus the inertial data of the link it moves.
///
/// The link of joint `i` carries frame `i`, the frame after `A_i`; `com` and `inertia` are given in it.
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
}

/// A serial arm with numeric parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct NumRobot {
    /// The convention of the table.
    pub convention: Convention,
    /// The rows, base to tip.
    pub joints: Vec<NumJoint>,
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
}
