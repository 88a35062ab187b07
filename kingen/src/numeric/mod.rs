//! The plain numeric reference path: forward kinematics, Jacobians, inverse dynamics, mass matrix and
//! damped-least-squares IK in `f64` with nalgebra.
//!
//! Nothing here is clever on purpose. Every symbolic closed form is checked against these functions and every
//! generated kernel is benchmarked against them, so they favour being obviously right over being fast:
//! everything is computed in world coordinates from the frames of [`fk_all`] and the axes of [`joint_axes`],
//! which also makes the code indifferent to the DH convention, and to whether the arm is a DH table at all or
//! a general chain of elementary motions ([`NumRobot::from_chain`]).

mod chain;
mod dynamics;
pub mod general6r;
mod ik;
mod jacobian;
mod model;
mod rotation;
#[cfg(test)]
mod test_arms;

pub use chain::{fk, fk_all, joint_axes, link_transform, JointAxis};
pub use dynamics::{coriolis_torques, forward_dynamics, friction_torques, gravity_torques, mass_matrix, rnea};
pub use general6r::{General6r, General6rError, General6rSolution, POSE_TOLERANCE};
pub use ik::{dls_ik, dls_ik_from_seeds, DlsOptions, DlsResult};
pub use jacobian::{jacobian, manipulability_det, JacobianFrame};
pub use model::{NumDrive, NumElementary, NumJoint, NumRobot};
pub use rotation::{angles_from_rotation, rotation_entries, rotation_from_angles, rotation_vector, unit_axis};
